"""The builder of OpenSCAD's surface kind (heights in gencompile.surfaces)."""
from __future__ import annotations

from .builders import Context, builder
from .data import manifold_of


@builder("surface")
def surface(v, ctx: Context):
    from .. import surfaces
    try:
        h = surfaces.heights(v["file"], v["invert"])
    except surfaces.SurfaceError as e:
        ctx.fail(str(e))
    return manifold_of(*surfaces.solid(h, v["center"]), ctx, "the surface")
