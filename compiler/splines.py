"""POV-Ray's 2D splines (prism, lathe, sor), as POV-Ray 3.7 evaluates them: numpy only.

A spline is a list of 2D points and a type. Each segment is a cubic in t in [0, 1],
P(t) = A t^3 + B t^2 + C t + D, with POV-Ray's coefficients (lathe.cpp, prism.cpp):

- linear: one segment per pair of points;
- quadratic: segment i runs from P[i+1] to P[i+2], P[i] shaping it (the first point is a
  control point);
- cubic: Catmull-Rom, segment i from P[i+1] to P[i+2] (first and last points are control
  points);
- bezier: four points per segment.

A sor's radius squared is a cubic in the height through each pair of its points, with
slopes from their neighbours (sor.cpp). Meshes sample each segment (`sample`); SDL keeps
the points and the spline type.
"""
from __future__ import annotations

import numpy as np

SPLINES = ("linear", "quadratic", "cubic", "bezier")
MIN_POINTS = {"linear": 2, "quadratic": 3, "cubic": 4, "bezier": 4}


def coefficients(p: np.ndarray, spline: str) -> np.ndarray:
    """(segments, 4, 2): A, B, C, D of each segment of one open spline through `p`."""
    p = np.asarray(p, dtype=float)
    n = len(p)
    if spline == "linear":
        a, b = p[:-1], p[1:]
        z = np.zeros_like(a)
        return np.stack([z, z, b - a, a], axis=1)
    if spline == "quadratic":
        p0, p1, p2 = p[:-2], p[1:-1], p[2:]
        z = np.zeros_like(p0)
        return np.stack([z, 0.5 * p0 - p1 + 0.5 * p2, -0.5 * p0 + 0.5 * p2, p1], axis=1)
    if spline == "cubic":
        p0, p1, p2, p3 = p[:-3], p[1:-2], p[2:-1], p[3:]
        return np.stack([-0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3,
                         p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3,
                         -0.5 * p0 + 0.5 * p2, p1], axis=1)
    if spline == "bezier":
        q = p[:n // 4 * 4].reshape(-1, 4, 2)
        p0, p1, p2, p3 = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
        return np.stack([p3 - 3 * p2 + 3 * p1 - p0, 3 * p2 - 6 * p1 + 3 * p0,
                         3 * p1 - 3 * p0, p0], axis=1)
    raise ValueError(spline)


def sample(p: np.ndarray, spline: str, per_segment: int) -> np.ndarray:
    """The curve through `p` as points: `per_segment` steps per curved segment (one per
    linear segment), the segments' shared ends once."""
    coef = coefficients(p, spline)
    steps = 1 if spline == "linear" else max(1, int(per_segment))
    t = np.arange(steps) / steps
    powers = np.stack([t ** 3, t ** 2, t, np.ones_like(t)], axis=1)     # (steps, 4)
    body = np.einsum("sk,nkd->nsd", powers, coef).reshape(-1, 2)
    end = coef[-1].sum(axis=0)                                          # P(1) of the last
    return np.vstack([body, end])


def prism_shapes(p: np.ndarray, spline: str) -> list:
    """A prism's points split into its closed sub-shapes, each as the points of one spline
    (POV-Ray's rules: a sub-shape ends where its first on-curve point comes again; a
    quadratic one starts with a control point, a cubic one starts and ends with one, a
    bezier one is whole groups of four). Raises ValueError with a message."""
    p = np.asarray(p, dtype=float)
    n = len(p)
    lead = {"linear": 0, "quadratic": 1, "cubic": 1}.get(spline, 0)
    tail = 1 if spline == "cubic" else 0
    shapes, i = [], 0
    while i < n:
        if spline == "bezier":
            j = i
            while j + 4 <= n and not np.array_equal(p[j + 3], p[i]):
                j += 4
            if j + 4 > n:
                raise ValueError(f"the bezier sub-shape starting at point {i} does not come "
                                 "back to its first point (each segment is 4 points; the "
                                 "last point of a closed sub-shape is its first)")
            shapes.append(p[i:j + 4])
            i = j + 4
            continue
        first = i + lead
        later = [j for j in range(first + 1, n) if np.array_equal(p[j], p[first])]
        if not later or later[0] + tail >= n:
            if spline == "linear" and n - i >= 3:      # POV-Ray closes it (with a warning)
                shapes.append(np.vstack([p[i:], p[i]]))
                break
            raise ValueError(f"the {spline} sub-shape starting at point {i} does not close: "
                             f"point {first} must come again"
                             + (" and be followed by a control point" if tail else ""))
        end = later[0] + tail
        shapes.append(p[i:end + 1])
        i = end + 1
    for s in shapes:
        if len(s) - lead - tail < 4 - (spline == "bezier"):
            raise ValueError("a prism's sub-shape needs at least three distinct points")
    return shapes


def sor_coefficients(p: np.ndarray) -> np.ndarray:
    """(len(p) - 3, 4): A, B, C, D of r^2 = A y^3 + B y^2 + C y + D per segment, segment i
    from p[i+1] to p[i+2] (POV-Ray's sor)."""
    p = np.asarray(p, dtype=float)
    out = []
    for i in range(len(p) - 3):
        (x0, y0), (x1, y1), (x2, y2), (x3, y3) = p[i], p[i + 1], p[i + 2], p[i + 3]
        k = [x1 * x1, x2 * x2, 2 * x1 * (x2 - x0) / (y2 - y0), 2 * x2 * (x3 - x1) / (y3 - y1)]
        m = [[y1 ** 3, y1 ** 2, y1, 1], [y2 ** 3, y2 ** 2, y2, 1],
             [3 * y1 ** 2, 2 * y1, 1, 0], [3 * y2 ** 2, 2 * y2, 1, 0]]
        out.append(np.linalg.solve(np.array(m, dtype=float), np.array(k)))
    return np.array(out)


def sor_profile(p: np.ndarray, per_segment: int) -> np.ndarray:
    """(M, 2) points (r, y) of a sor's curve from p[1] to p[-2], `per_segment` per segment."""
    p = np.asarray(p, dtype=float)
    coef = sor_coefficients(p)
    rows = []
    steps = max(1, int(per_segment))
    for i, (a, b, c, d) in enumerate(coef):
        y = p[i + 1, 1] + (p[i + 2, 1] - p[i + 1, 1]) * np.arange(steps) / steps
        rows.append(np.stack([np.sqrt(np.maximum(((a * y + b) * y + c) * y + d, 0)), y], 1))
    y = p[-2, 1]
    a, b, c, d = coef[-1]
    rows.append([[np.sqrt(max(((a * y + b) * y + c) * y + d, 0)), y]])
    return np.vstack(rows)


def crossing(contours: list) -> tuple | None:
    """The first pair of edges (contour, edge) that cross or touch among closed contours
    (adjacent edges of one contour share only their corner), or None."""
    edges, owner = [], []
    for c, pts in enumerate(contours):
        pts = np.asarray(pts, dtype=float)
        edges.append(np.stack([pts, np.roll(pts, -1, axis=0)], axis=1))
        owner += [(c, k, len(pts)) for k in range(len(pts))]
    if not edges:
        return None
    e = np.concatenate(edges)                 # (E, 2, 2)
    a, b = e[:, 0], e[:, 1]
    n = len(e)

    def orient(p, q, r):      # sign of the turn p -> q -> r, over all pairs
        return np.sign((q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1])
                       - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0]))
    for start in range(0, n, 512):
        sl = slice(start, min(n, start + 512))
        A, B = a[sl, None], b[sl, None]
        C, D = a[None], b[None]
        o1, o2 = orient(A, B, C), orient(A, B, D)
        o3, o4 = orient(C, D, A), orient(C, D, B)
        hit = (o1 * o2 < 0) & (o3 * o4 < 0)
        i_idx = np.arange(sl.start, sl.stop)[:, None]
        j_idx = np.arange(n)[None]
        hit &= j_idx > i_idx
        if hit.any():
            i, j = np.argwhere(hit)[0]
            i += sl.start
            return owner[i][:2], owner[j][:2]
    return None
