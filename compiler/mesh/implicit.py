"""Builders of the implicit surfaces: isosurface and blob, both as manifold3d level sets.

The grid: the solid's box is sampled with an edge length of (its largest side) / n,
n = the segment count the tessellation gives a circle of that side's diameter (with
`--segments N`: N edges across). manifold3d calls a Python function once per grid
point; gencompile evaluates the field at every point of manifold3d's grid at once with
numpy, and that function only looks the value up.
"""
from __future__ import annotations

import numpy as np

from .builders import Context, builder, m3d

MAX_GRID_POINTS = 8_000_000


def edge_length(lo, hi, ctx: Context) -> float:
    side = float(np.max(np.asarray(hi) - np.asarray(lo)))
    return side / ctx.quality.circle(side / 2)


def grid(lo, hi, edge: float):
    """manifold3d's level-set grid for this box: n = floor(side / edge) cells per axis of
    size s = side / n; its body-centred points are lo + j*s/2, j = -1 .. 2n+1, with j
    all even or all odd. Returns (n, s/2)."""
    n = np.maximum(np.floor((hi - lo) / edge), 1).astype(int)
    return n, (hi - lo) / n / 2


def level_set(field, lo, hi, ctx: Context):
    """The solid where field(points (N, 3)) > 0, within the box lo..hi: the field is
    evaluated on the whole grid at once, manifold3d's callback only looks values up."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    edge = edge_length(lo, hi, ctx)
    n, half = grid(lo, hi, edge)
    if 2 * float(np.prod(n + 2)) > MAX_GRID_POINTS:
        ctx.fail(f"this implicit surface would be sampled at about {2 * np.prod(n + 2):.3g} "
                 f"points, more than {MAX_GRID_POINTS} (lower --segments or raise --fa)")
    tables = []
    for first, count in ((-1, n + 2), (0, n + 1)):           # odd j, even j
        axes = [lo[a] + (first + 2 * np.arange(count[a])) * half[a] for a in range(3)]
        pts = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
        tables.append(field(pts).reshape(tuple(count)).tolist())
    odd, even = tables
    (lx, ly, lz), (hx, hy, hz) = lo.tolist(), (1 / half).tolist()

    def lookup(x, y, z):    # i = j + 1 >= 0: even i is an odd j
        i = int((x - lx) * hx + 1.5)
        t = even if i & 1 else odd
        return t[i >> 1][int((y - ly) * hy + 1.5) >> 1][int((z - lz) * hz + 1.5) >> 1]
    return m3d.Manifold.level_set(lookup, [*lo.tolist(), *hi.tolist()], edge)


def _container(box):
    """(lo, hi, inside(points) -> signed distance, > 0 inside) of a box or sphere node."""
    if box is None:
        lo, hi = np.full(3, -1.0), np.full(3, 1.0)
    elif type(box).__name__ == "Sphere":
        c, r = np.asarray(box.center, dtype=float), float(box.radius)
        return c - r, c + r, lambda p: r - np.linalg.norm(p - c, axis=1)
    else:
        a, b = np.asarray(box.corner1, dtype=float), np.asarray(box.corner2, dtype=float)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
    return lo, hi, lambda p: np.minimum(p - lo, hi - p).min(axis=1)


@builder("isosurface")
def isosurface(v, ctx: Context):
    if v["open"]:
        ctx.warn("an open isosurface is meshed closed by its container (a mesh must be a "
                 "solid)", ctx.node.span)
    fn, threshold = v["function"], float(v["threshold"])
    lo, hi, inside = _container(v["contained_by"])
    pad = (hi - lo) * 1e-3

    def field(p):      # POV-Ray: inside where f < threshold, and inside the container
        return np.minimum(threshold - fn.values(p), inside(p))
    return level_set(field, lo - pad, hi + pad, ctx)


def blob_field(components, points: np.ndarray) -> np.ndarray:
    """POV-Ray's blob density at each point: the sum over components of
    strength * (1 - (d/radius)^2)^2 where d < radius (d: distance to the centre, or to
    the cylinder's axis segment, whose ends are hemispheres)."""
    total = np.zeros(len(points))
    for tag, c in components:
        r = float(c["radius"])
        if tag == "sphere":
            d2 = np.sum((points - np.asarray(c["center"], dtype=float)) ** 2, axis=1)
        else:
            a, b = np.asarray(c["base"], dtype=float), np.asarray(c["cap"], dtype=float)
            ab = b - a
            t = np.clip((points - a) @ ab / float(ab @ ab), 0.0, 1.0)
            d2 = np.sum((points - (a + t[:, None] * ab)) ** 2, axis=1)
        q = np.clip(1.0 - d2 / (r * r), 0.0, None)
        total += float(c["strength"]) * q * q
    return total


def blob_bounds(components):
    """The box holding every component of positive strength (where density can be)."""
    los, his = [], []
    for tag, c in components:
        if float(c["strength"]) <= 0:
            continue
        r = float(c["radius"])
        ends = [c["center"]] if tag == "sphere" else [c["base"], c["cap"]]
        ends = np.asarray(ends, dtype=float)
        los.append(ends.min(axis=0) - r)
        his.append(ends.max(axis=0) + r)
    if not los:
        return None
    return np.min(los, axis=0), np.max(his, axis=0)


@builder("blob")
def blob(v, ctx: Context):
    comps, threshold = v["components"], float(v["threshold"])
    box = blob_bounds(comps)
    if box is None:
        return m3d.Manifold()
    lo, hi = box
    pad = (hi - lo) * 0.02
    return level_set(lambda p: blob_field(comps, p) - threshold, lo - pad, hi + pad, ctx)
