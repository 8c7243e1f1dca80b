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
    """The whole library data."""
    with open(DATA, encoding="utf-8") as f:
        return json.load(f)


@lru_cache(maxsize=1)
def _section_texts() -> dict:
    """Section name -> its JSON text: the file has one top-level section to a line."""
    with open(DATA, encoding="utf-8") as f:
        lines = f.read().split("\n")[1:-2]         # between the lines "{" and "}"
    texts = {}
    for line in lines:
        key, _, value = line.partition(":")
        texts[json.loads(key)] = value.removesuffix(",")
    return texts


@lru_cache(maxsize=None)
def section(name: str):
    """One top-level section of the data, parsed at its first use (a scene with one
    colour does not pay for parsing the 372 textures)."""
    return json.loads(_section_texts()[name])


def textures() -> dict:
    return section("textures")


def pigments() -> dict:
    return section("pigments")


def finishes() -> dict:
    return section("finishes")


def include_of(name: str) -> str:
    """The include file that declares `name`."""
    return section("include")[name]


def color_maps() -> dict:
    return section("color_maps")


def sky_spheres() -> dict:
    """skies.inc's sky_spheres (S_Cloud1 ... S_Cloud5): each a list of pigment layers."""
    return section("sky_spheres")
