"""Shapes made from data: text in a font, polyhedra, imported meshes, height fields."""
from __future__ import annotations

import numpy as np

from . import Field, Kind, register

POVRAY_FONTS = ("/usr/share/povray-3.7/include",)
HALIGN = ("left", "center", "right")
VALIGN = ("baseline", "bottom", "center", "top")


def _text(v, fail):
    if np.any(v["spacing"] <= 0):
        fail("the spacing must be positive", "spacing")
    beyond = [c for c in v["text"] if ord(c) > 0xFFFF or (ord(c) < 32 and c != "\n")]
    if beyond:
        fail(f"a text cannot hold {beyond[0]!r} (POV-Ray's strings take U+0020 to U+FFFF "
             "and new lines)", "text")
    from ..fonts import font_of
    font = font_of(v["font"], lambda message: fail(message, "font"))
    missing = sorted({c for c in v["text"] if c not in "\n" and not font.has(c)})
    if missing:
        fail(f"the font {v['font'].name} has no glyph for "
             + ", ".join(repr(c) for c in missing[:5]), "text")


register(Kind("text", (
    Field("text", "string"),
    Field("font", "file", library=POVRAY_FONTS,
          description="a TrueType/OpenType font: one of POV-Ray's (timrom.ttf, cyrvetic.ttf, "
                      "crystal.ttf, povlogo.ttf) or a file in the scene's folder tree"),
    Field("size", "number", default=1, positive="size", per_instance=False),
    Field("depth", "number", default=1, positive="depth", per_instance=False),
    Field("spacing", "number", default=1, per_instance=False),
    Field("halign", "string", default="left", choices=HALIGN),
    Field("valign", "string", default="baseline", choices=VALIGN),
), doc="A string in a TrueType/OpenType font, extruded from z = 0 to z = depth: the em is "
       "`size` high (POV-Ray's text at size 1; OpenSCAD's text(size = s) is size s/0.72), "
       "the baseline at y = 0, each advance times `spacing`, aligned by halign/valign.",
   check=_text))


def _polyhedron(v, fail):
    from ..polyhedra import faces_problem
    problem = faces_problem(v["points"], v["faces"])
    if problem:
        fail(problem, "faces")


register(Kind("polyhedron", (
    Field("points", "points3", per_instance=False),
    Field("faces", "faces"),
), doc="A closed polyhedron: points, and faces as lists of point indices, all listed in "
       "the same turning sense seen from outside (either sense: OpenSCAD's clockwise works); "
       "every edge is shared by exactly two faces, which run it in opposite directions.",
   check=_polyhedron))


def _mesh(v, fail):
    from ..mesh.data import read_mesh
    read_mesh(v["file"], v["repair"], lambda message: fail(message, "file"))


register(Kind("mesh", (
    Field("file", "file"),
    Field("repair", "bool", default=False),
), doc="A triangle mesh read from an STL, OBJ, 3MF or glb file in the scene's folder tree, "
       "in the frame gencompile writes each format in (STL and 3MF z up, OBJ and glb y up), "
       "so a solid exported and imported again stands where it was; it must be a closed "
       "manifold solid, or be repaired into one with `repair: true`.", check=_mesh))


def _height_field(v, fail):
    if (v["file"] is None) == (v["function"] is None):
        fail("a height_field has either a file (a grayscale PNG) or a function of x and z")
    if v["file"] is not None:            # the image's problems at its line, now
        from ..diagnostics import BackendError
        from ..heightfields import image_heights
        try:
            image_heights(v["file"], None)
        except BackendError as e:
            fail(e.message, "file")
    if np.any(v["resolution"] < 2) or np.any(v["resolution"] > 4096) \
            or np.any(v["resolution"] != np.round(v["resolution"])):
        fail("the resolution is a whole number from 2 to 4096", "resolution")


register(Kind("height_field", (
    Field("file", "file", default=None),
    Field("function", "function", default=None, variables=("x", "z")),
    Field("resolution", "number", default=64, per_instance=False),
    Field("smooth", "bool", default=False),
), doc="POV-Ray's height field over the unit square: x and z in [0, 1], y the height in "
       "[0, 1], from a grayscale PNG (its top row at z = 1) or from `function`, an "
       "expression of x and z sampled at resolution x resolution points; a closed solid "
       "down to y = 0.",
   check=_height_field))
