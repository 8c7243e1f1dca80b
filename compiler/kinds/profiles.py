"""2D kinds: flat regions in the x-y plane, the profiles that sweeps make solids of.

They are `dimension=2`: valid only inside a sweep's `profile` (and there inside 2D CSG,
offset), never as solids. `projection` and `slice` make a 2D region of a solid.
"""
from __future__ import annotations

import numpy as np

from .. import splines
from . import Field, Kind, register


def polygon_contours(points: np.ndarray, paths) -> list:
    """The contours of a polygon: `paths` (index lists) into `points`, or all points."""
    points = np.asarray(points, dtype=float)
    if paths is None:
        return [points]
    return [points[list(p)] for p in paths]


def _polygon(v, fail):
    pts = np.asarray(v["points"], dtype=float)
    paths = v["paths"]
    if paths is not None:
        for p in paths:
            if max(p) >= pts.shape[-2]:
                fail(f"a path refers to point {max(p)}, but the polygon has "
                     f"{pts.shape[-2]} points (numbered from 0)", "paths")
    elif pts.shape[-2] < 3:
        fail("a polygon needs at least 3 points", "points")
    for one in (pts.reshape((-1,) + pts.shape[-2:])):
        contours = polygon_contours(one, paths)
        hit = splines.crossing(contours)
        if hit is not None:
            (c1, e1), (c2, e2) = hit
            where = (f"edges {e1} and {e2}" if c1 == c2 else
                     f"edge {e1} of path {c1} and edge {e2} of path {c2}")
            fail(f"the polygon intersects itself ({where} cross)", "points")
        if all(abs(_area(c)) < 1e-15 for c in contours):
            fail("the polygon has no area (its points are on one line)", "points")


def _area(c) -> float:
    x, y = c[:, 0], c[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _square(v, fail):
    if np.any(np.asarray(v["size"]) <= 0):
        fail("a square's size must be positive in x and y", "size")


def _offset(v, fail):
    if np.any(v["r"] != 0) and np.any(v["delta"] != 0):
        fail("an offset takes r (rounded) or delta (sharp or chamfered), not both", "delta")


register(Kind("polygon", (
    Field("points", "points2"),
    Field("paths", "paths", default=None, per_instance=False),
), doc="A polygon (OpenSCAD's polygon): `points`, and optionally `paths`, lists of indices "
       "into them, the first the outline and the others holes (even-odd). A polygon that "
       "intersects itself is an error.", check=_polygon, dimension=2))

register(Kind("circle", (
    Field("radius", "number", positive="radius"),
), doc="A circle about the origin (a regular polygon of the tessellation's segments).",
   dimension=2))

register(Kind("square", (
    Field("size", "vector2"),
    Field("center", "bool", default=False),
), doc="A rectangle `size` [x, y] (a number: a square) from the origin, or about it "
       "with `center`.", check=_square, dimension=2))

register(Kind("offset", (
    Field("r", "number", default=0),
    Field("delta", "number", default=0),
    Field("chamfer", "bool", default=False),
    Field("profile", "profile"),
), doc="The profile grown (shrunk, when negative) by `r` with round corners, or by `delta` "
       "with sharp corners (`chamfer`: cut corners), as OpenSCAD's offset.",
   check=_offset, dimension=2))

register(Kind("projection", (
    Field("cut", "bool", default=False),
    Field("child", "child"),
), doc="A solid's shadow on the x-y plane (OpenSCAD's projection); `cut`: its section by "
       "the plane z = 0 instead.", dimension=2))

register(Kind("slice", (
    Field("height", "number", default=0),
    Field("child", "child"),
), doc="A solid's section by the plane z = `height`, as a 2D region in x-y.",
   dimension=2))


def _dxf(v, fail):
    from ..dxf import DxfError, check
    try:
        check(v["file"], v["layer"], v["origin"], v["scale"], v["close"])
    except DxfError as e:
        fail(str(e), e.field)


register(Kind("dxf", (
    Field("file", "file"),
    Field("layer", "string", default=None),
    Field("origin", "vector2", default=(0, 0), per_instance=False),
    Field("scale", "number", default=1, positive="scale", per_instance=False),
    Field("close", "bool", default=False),
), doc="A layer of a DXF drawing as a 2D region (OpenSCAD's import() of a DXF file): its "
       "lines, polylines, arcs, circles, ellipses and splines (all layers without `layer`), "
       "each point p at (p - origin) * scale, curves sampled by the tessellation (segments, "
       "fa, fs), chained into closed loops that fill even-odd. A loop left open is an error, "
       "or with `close` closed by a line from its end to its start (as OpenSCAD does).",
   check=_dxf, dimension=2))
