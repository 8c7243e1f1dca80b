"""OpenSCAD's surface(): a height map (PNG or DAT file) as a solid (gencompile.surfaces)."""
from __future__ import annotations

from . import Field, Kind, register


def _surface(v, fail):
    from ..surfaces import SurfaceError, heights
    try:
        heights(v["file"], v["invert"])
    except SurfaceError as e:
        fail(str(e), "file")


register(Kind("surface", (
    Field("file", "file"),
    Field("center", "bool", default=False),
    Field("invert", "bool", default=False),
), doc="OpenSCAD's surface: a PNG image (grey by OpenSCAD's weights 0.2126 R + 0.7152 G + "
       "0.0722 B, heights 0 to 100; `invert`: 100 to 0) or a DAT file of rows of numbers, as "
       "the solid OpenSCAD makes: one unit per pixel in x and y (the image's top row at the "
       "largest y; about the origin with `center`), z the height, down to a flat bottom one "
       "unit below the lowest height (or at 0). Written in OpenSCAD's z-up frame, like the "
       "sweeps; POV-Ray gets it as mesh2.", check=_surface))
