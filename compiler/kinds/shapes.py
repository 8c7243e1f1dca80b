"""Finite and infinite primitive shapes."""
from __future__ import annotations

import numpy as np

from . import Field, Kind, register


def distinct_ends(values, fail, a="base", b="cap"):
    """Fail at `b` when the two end points coincide (for any instance)."""
    p, q = values[a], values[b]
    if np.any(np.all(np.broadcast_to(p, np.broadcast_shapes(p.shape, q.shape)) == q, axis=-1)):
        fail("the two ends are the same point", b)


def _cylinder(v, fail):
    distinct_ends(v, fail)


def _cone(v, fail):
    distinct_ends(v, fail)
    r1, r2 = v["base_radius"], v["cap_radius"]
    if np.any(r1 < 0) or np.any(r2 < 0) or np.any((r1 == 0) & (r2 == 0)):
        fail("a cone's radii are >= 0 and not both 0")


def _plane(v, fail):
    if np.any(np.linalg.norm(v["normal"], axis=-1) == 0):
        fail("a plane's normal cannot be the zero vector", "normal")


register(Kind("sphere", (
    Field("center", "vector3", default=(0, 0, 0)),
    Field("radius", "number", positive="radius"),
), doc="A sphere."))

register(Kind("box", (
    Field("corner1", "vector3"),
    Field("corner2", "vector3"),
), doc="An axis-aligned box between two opposite corners."))

register(Kind("cylinder", (
    Field("base", "vector3"),
    Field("cap", "vector3"),
    Field("radius", "number", positive="radius"),
    Field("open", "bool", default=False),
), doc="A cylinder from base to cap; `open` leaves out the end caps.", check=_cylinder))

register(Kind("cone", (
    Field("base", "vector3"),
    Field("base_radius", "number"),
    Field("cap", "vector3"),
    Field("cap_radius", "number"),
    Field("open", "bool", default=False),
), doc="A truncated cone (one radius may be 0).", check=_cone))

register(Kind("torus", (
    Field("major", "number"),
    Field("minor", "number", positive="minor radius"),
), doc="A torus about the y axis, in the x-z plane."))

register(Kind("plane", (
    Field("normal", "vector3"),
    Field("distance", "number", default=0),
), doc="The half-space n̂·p <= d (POV-Ray's convention: the normal points outside).",
   check=_plane, half_space=True,
   no_mesh="an infinite plane outside intersection or difference has no finite mesh"))


def _disc(v, fail):
    if np.any(np.linalg.norm(v["normal"], axis=-1) == 0):
        fail("a disc's normal cannot be the zero vector", "normal")
    if np.any(v["hole_radius"] < 0) or np.any(v["hole_radius"] >= v["radius"]):
        fail("a disc's hole_radius is >= 0 and smaller than its radius", "hole_radius")


register(Kind("disc", (
    Field("center", "vector3", default=(0, 0, 0)),
    Field("normal", "vector3", default=(0, 1, 0)),
    Field("radius", "number", positive="radius"),
    Field("hole_radius", "number", default=0),
), doc="A flat, infinitely thin disc about `center` facing `normal`, with an optional "
       "hole (POV-Ray's disc).",
   check=_disc,
   no_mesh="a disc is infinitely thin and has no finite solid mesh"))
