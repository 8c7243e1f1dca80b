"""POV-Ray's quadric: the second-degree surface A x² + B y² + C z² + D xy + E xz + F yz
+ G x + H y + I z + J = 0, whose inside is where the sum is negative. Mostly infinite
(shapes.inc's Cylinder_X/Y/Z, Cone_X/Y/Z, Paraboloid_Y ...): mesh targets build it only
inside a finite bound (gencompile.mesh.quadrics)."""
from __future__ import annotations

import numpy as np

from . import Field, Kind, register


def _quadric(v, fail):
    zero = [np.all(np.asarray(v[k]) == 0) for k in ("squares", "products", "linear")]
    if all(zero):
        fail("a quadric needs a second- or first-degree term (squares, products or linear "
             "not all 0)")


register(Kind("quadric", (
    Field("squares", "vector3", description="<A, B, C>: the x², y², z² coefficients"),
    Field("products", "vector3", default=(0, 0, 0),
          description="<D, E, F>: the xy, xz, yz coefficients"),
    Field("linear", "vector3", default=(0, 0, 0),
          description="<G, H, I>: the x, y, z coefficients"),
    Field("constant", "number", default=0, description="J"),
), doc="POV-Ray's quadric: inside where A x² + B y² + C z² + D xy + E xz + F yz + G x + "
       "H y + I z + J < 0 (mostly infinite: meshes only inside an intersection or "
       "difference with a finite member, or bounded by its own terms).",
   check=_quadric, half_space=True))
