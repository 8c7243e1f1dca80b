"""POV-Ray's standard include files as data (compiler/library_data.json).

textures.inc, woods.inc, stones.inc, glass.inc, golds.inc, metals.inc, skies.inc,
finish.inc and colors.inc, read once by tools/povray_library.py into the language's own
form: a texture is a material mapping, a pigment a pigment mapping, a finish a finish
mapping (keywords the language has no field for kept as SDL under "sdl"), a colour
[r, g, b, f, t]. Expansion reads them like a scene's own materials, so SDL writes their
values (no #include) and the mesh backends approximate them like any other material.
"""
from __future__ import annotations

import json
import os
from functools import lru_cache

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "library_data.json")


@lru_cache(maxsize=1)
def data() -> dict:
    with open(DATA, encoding="utf-8") as f:
        return json.load(f)


def textures() -> dict:
    return data()["textures"]


def pigments() -> dict:
    return data()["pigments"]


def finishes() -> dict:
    return data()["finishes"]


def include_of(name: str) -> str:
    """The include file that declares `name`."""
    return data()["include"][name]


def color_maps() -> dict:
    return data()["color_maps"]


def sky_spheres() -> dict:
    """skies.inc's sky_spheres (S_Cloud1 ... S_Cloud5): each a list of pigment layers."""
    return data()["sky_spheres"]
