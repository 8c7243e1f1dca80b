"""Sweeps: solids made from 2D profiles (OpenSCAD's linear_extrude and rotate_extrude)
and from POV-Ray's own 2D splines (prism, lathe, sor)."""
from __future__ import annotations

import numpy as np

from .. import splines
from . import Field, Kind, register


def _linear_extrude(v, fail):
    s = v["slices"]
    if np.any(s < 0) or np.any(s != np.round(s)):
        fail("slices is a whole number >= 0 (0: as many as the twist needs)", "slices")
    if np.any(np.asarray(v["scale"]) < 0):
        fail("the top scale must be >= 0", "scale")


def _rotate_extrude(v, fail):
    a = v["angle"]
    if np.any(a == 0) or np.any(np.abs(a) > 360):
        fail("the angle of a rotate_extrude is between -360 and 360 degrees, not 0", "angle")


def _each(points):
    p = np.asarray(points, dtype=float)
    return p.reshape((-1,) + p.shape[-2:])


def _count(v, fail, what):
    n = np.asarray(v["points"]).shape[-2]
    need = splines.MIN_POINTS[v["spline"]]
    if n < need or (v["spline"] == "bezier" and n % 4):
        fail(f"a {what} with a {v['spline']} spline needs at least {need} points"
             + (" in groups of 4" if v["spline"] == "bezier" else "") + f", not {n}", "points")


def _prism(v, fail):
    _count(v, fail, "prism")
    for p in _each(v["points"]):
        try:
            splines.prism_shapes(p, v["spline"])
        except ValueError as e:
            fail(str(e), "points")
    if v["sweep"] == "conic" and (np.any(v["height1"] < 0) or np.any(v["height2"] < 0)):
        fail("a conic prism's heights are >= 0 (its apex is the origin)", "height1")
    if np.any(v["height1"] == v["height2"]):
        fail("a prism's two heights are the same", "height2")


def _lathe(v, fail):
    _count(v, fail, "lathe")
    if np.any(np.asarray(v["points"])[..., 0] < 0):
        fail("a lathe's points are [radius, height] with radius >= 0", "points")


def _sor(v, fail):
    p = np.asarray(v["points"], dtype=float)
    if p.shape[-2] < 4:
        fail(f"a sor needs at least 4 points, not {p.shape[-2]}", "points")
    if np.any(p[..., 0] < 0):
        fail("a sor's points are [radius, height] with radius >= 0", "points")
    if np.any(np.diff(p[..., 1], axis=-1) <= 0):
        fail("a sor's heights (the second numbers) must increase from point to point",
             "points")


SPLINE = Field("spline", "string", default="linear", choices=splines.SPLINES)

register(Kind("linear_extrude", (
    Field("height", "number", positive="height"),
    Field("center", "bool", default=False),
    Field("twist", "number", default=0),
    Field("slices", "number", default=0),
    Field("scale", "vector2", default=(1, 1)),
    Field("profile", "profile"),
), doc="The profile (in x-y) swept along z from 0 to `height` (about 0 with `center`), "
       "turned by `twist` degrees clockwise seen from above and scaled to `scale` at the "
       "top, in `slices` steps, as OpenSCAD's linear_extrude.", check=_linear_extrude))

register(Kind("rotate_extrude", (
    Field("angle", "number", default=360),
    Field("profile", "profile"),
), doc="The profile (x: distance from the axis, y: height) turned about the z axis by "
       "`angle` degrees from +x (counter-clockwise seen from above; negative: clockwise), as "
       "OpenSCAD's rotate_extrude. A profile on both sides of "
       "the axis is an error.", check=_rotate_extrude))

register(Kind("prism", (
    Field("points", "points2"),
    Field("height1", "number"),
    Field("height2", "number"),
    Field("sweep", "string", default="linear", choices=("linear", "conic")),
    SPLINE,
    Field("open", "bool", default=False),
), doc="POV-Ray's prism: closed sub-shapes of 2D points [x, z] (even-odd) swept along y "
       "from height1 to height2; a conic sweep scales them by the height (apex at the "
       "origin).", check=_prism))

register(Kind("lathe", (
    Field("points", "points2"),
    SPLINE,
), doc="POV-Ray's lathe: a spline of points [radius, height] turned about the y axis.",
   check=_lathe))

register(Kind("sor", (
    Field("points", "points2"),
    Field("open", "bool", default=False),
), doc="POV-Ray's surface of revolution: radius squared a cubic in the height through "
       "points [radius, height] (increasing heights; the first and last shape the ends), "
       "turned about y, closed by flat caps unless `open`.", check=_sor))
