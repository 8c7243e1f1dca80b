"""POV-Ray's julia_fractal: a 3D slice of a 4D Julia set of quaternions or hypercomplex
numbers (SDL: POV-Ray's own object; meshes: a level set of the escape field)."""
from __future__ import annotations

import numpy as np

from . import Field, Kind, register

ALGEBRAS = ("quaternion", "hypercomplex")
# The maps z -> f(z) + c of POV-Ray 3.7 that gencompile meshes exactly as POV-Ray decides
# inside (checked point by point against POV-Ray's inside()): quaternions take sqr and
# cube only; POV-Ray's hypercomplex exp, ln, sin ... are not in the language yet.
FUNCTIONS = ("sqr", "cube", "reciprocal")
QUATERNION_FUNCTIONS = ("sqr", "cube")


def _julia(v, fail):
    if v["algebra"] == "quaternion" and v["function"] not in QUATERNION_FUNCTIONS:
        fail(f"a quaternion julia_fractal iterates sqr or cube, not {v['function']} "
             "(hypercomplex takes reciprocal too)", "function")
    n = v["max_iteration"]
    if n < 1 or n > 1000 or n != np.round(n):
        fail("max_iteration is a whole number from 1 to 1000", "max_iteration")
    if v["precision"] < 1:
        fail("precision is at least 1 (POV-Ray's step is 1/precision)", "precision")
    s = np.asarray(v["slice"], dtype=float)
    length = np.linalg.norm(s, axis=-1)
    if np.any(length == 0):
        fail("the slice vector must not be zero", "slice")
    if np.any(np.abs(s[..., 3]) < 1e-10 * length):
        fail("the slice vector's fourth (w) component must not be zero", "slice")


register(Kind("julia_fractal", (
    Field("parameter", "vector4", per_instance=False, description="the Julia parameter c = <x, y, z, w>"),
    Field("algebra", "string", default="quaternion", choices=ALGEBRAS),
    Field("function", "string", default="sqr", choices=FUNCTIONS,
          description="the map z -> f(z) + c (quaternion: sqr or cube)"),
    Field("max_iteration", "number", default=20, per_instance=False),
    Field("precision", "number", default=20, per_instance=False,
          description="POV-Ray's ray-marching precision (SDL only)"),
    Field("slice", "vector4", default=(0, 0, 0, 1), per_instance=False,
          description="the normal of the 3D hyperplane cut through the 4D set"),
    Field("distance", "number", default=0, per_instance=False,
          description="the slice hyperplane's distance from the origin"),
), doc="POV-Ray's julia_fractal: the points <x, y, z> (w on the slice) whose orbit under "
       "z -> f(z) + parameter stays bounded for max_iteration steps, in quaternion or "
       "hypercomplex algebra. SDL writes POV-Ray's object; meshes are the level set of "
       "the escape field on a grid from the tessellation options.",
   check=_julia))
