"""Implicit surfaces: an isosurface of a function of x, y, z, and POV-Ray's blob."""
from __future__ import annotations

import numpy as np

from . import Field, Kind, register


def _isosurface(v, fail):
    box = v["contained_by"]
    if box is None:
        return
    name = type(box).__name__
    if name not in ("Box", "Sphere") or box.transforms or box.material is not None:
        fail("an isosurface is contained by a box or a sphere, without transforms or "
             "material (transform the isosurface instead)", "contained_by")
    if name == "Box" and np.any(np.asarray(box.corner1) == np.asarray(box.corner2)):
        fail("the containing box has no volume", "contained_by")


register(Kind("isosurface", (
    Field("function", "function", description="f(x, y, z); inside is where f < threshold"),
    Field("contained_by", "child", default=None,
          description="a box or a sphere; default the box from -1 to 1"),
    Field("threshold", "number", default=0),
    Field("max_gradient", "number", default=1.1, positive="max_gradient"),
    Field("accuracy", "number", default=0.001, positive="accuracy"),
    Field("open", "bool", default=False),
), doc="The surface f(x, y, z) = threshold of a function in the expression language, "
       "inside its container (POV-Ray's isosurface; meshes: a level set).",
   check=_isosurface))


def _blob(v, fail):
    for tag, c in v["components"]:
        if tag == "cylinder" and np.all(np.asarray(c["base"]) == np.asarray(c["cap"])):
            fail("a blob cylinder's two ends are the same point", "components")


_STRENGTH = Field("strength", "number", default=1.0)

register(Kind("blob", (
    Field("threshold", "number", default=1.0, positive="threshold"),
    Field("components", "variants", variants=(
        ("sphere", (Field("center", "vector3", default=(0, 0, 0)),
                    Field("radius", "number", positive="radius"), _STRENGTH)),
        ("cylinder", (Field("base", "vector3"), Field("cap", "vector3"),
                      Field("radius", "number", positive="radius"), _STRENGTH)),
    )),
    Field("sturm", "bool", default=False),
), doc="POV-Ray's blob: the surface where the summed field of its components, each "
       "strength*(1 - (r/radius)^2)^2 within its radius, equals the threshold.",
   check=_blob))
