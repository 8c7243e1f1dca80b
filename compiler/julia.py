"""The julia_fractal's escape field, vectorised with numpy: POV-Ray 3.7's iterations
(quaternion sqr and cube; hypercomplex sqr, cube and reciprocal, the last through the
duplex form), its exit values and bounding radius."""
from __future__ import annotations

import numpy as np

TOLERANCE = 1e-7        # POV-Ray's Fractal_Tolerance


def bounds(algebra: str, c) -> tuple:
    """(bounding radius, exit value of |z|^2) as POV-Ray computes them."""
    if algebra == "quaternion":
        r = min(1.0 + float(np.linalg.norm(c)) + TOLERANCE, 2.0)
        return r, r * r + TOLERANCE
    return 4.0, 16.0


def _duplex(x, y, z, w):
    return (x - w) + 1j * (y + z), (x + w) + 1j * (y - z)


def _from_duplex(a, b):
    return (0.5 * (a.real + b.real), 0.5 * (a.imag + b.imag), 0.5 * (a.imag - b.imag),
            0.5 * (b.real - a.real))


def _step(algebra, function, x, y, z, w):
    """f(q) for quaternions or hypercomplex numbers, component arrays in and out."""
    if algebra == "quaternion":
        d = y * y + z * z + w * w
        x2 = x * x
        if function == "sqr":
            return x2 - d, 2 * x * y, 2 * x * z, 2 * x * w
        t = 3 * x2 - d                                        # cube
        return x * (x2 - 3 * d), y * t, z * t, w * t
    if function in ("sqr", "cube"):       # POV-Ray 3.7 iterates z^2 for hypercomplex cube too
        return (x * x + w * w - y * y - z * z, 2 * (x * y - z * w), 2 * (x * z - w * y),
                2 * (x * w + y * z))
    a, b = _duplex(x, y, z, w)                               # reciprocal
    with np.errstate(divide="ignore", invalid="ignore"):
        return _from_duplex(1 / a, 1 / b)


def escape_field(points: np.ndarray, v: dict) -> np.ndarray:
    """log(exit value) - log(the largest |z|^2 the orbit reaches before it escapes or
    max_iteration steps end): > 0 exactly at the points POV-Ray counts inside."""
    c = np.asarray(v["parameter"], dtype=float)
    s = np.asarray(v["slice"], dtype=float)
    s = s / np.linalg.norm(s)
    _, exit_value = bounds(v["algebra"], c)
    x, y, z = (points[:, k].astype(float) for k in range(3))
    w = (float(v["distance"]) - s[0] * x - s[1] * y - s[2] * z) / s[3]
    reached = np.zeros(len(points))
    live = np.ones(len(points), dtype=bool)
    for _ in range(int(v["max_iteration"])):
        norm = x * x + y * y + z * z + w * w
        reached = np.where(live, np.maximum(reached, norm), reached)
        live &= norm <= exit_value
        if not live.any():
            break
        xs, ys, zs, ws = (a[live] for a in (x, y, z, w))
        fx, fy, fz, fw = _step(v["algebra"], v["function"], xs, ys, zs, ws)
        x, y, z, w = (a.copy() for a in (x, y, z, w))
        x[live], y[live], z[live], w[live] = fx + c[0], fy + c[1], fz + c[2], fw + c[3]
    reached = np.nan_to_num(reached, nan=np.inf, posinf=np.inf)
    with np.errstate(divide="ignore"):
        return np.log(exit_value) - np.log(np.maximum(reached, 1e-300))
