"""The backend registry: target name -> module exposing NAME, EXTENSIONS, SUPPORTS and
emit().

`emit(scene, options, result)` is pure: it returns text, bytes, or a dict of file name
to bytes for multi-file outputs, and reports warnings (and a printability report) into
the gencompile.result.Result it is given. SUPPORTS declares what the backend writes
natively; `emit` here lowers the scene to that first (gencompile.lowering). Files are
written in one place (gencompile.output), atomically.
"""
from __future__ import annotations

import importlib

# name -> module, imported on first use so that `--target pov` never loads mesh libraries
_MODULES = {
    "pov": "gencompile.backends.pov",
    "glb": "gencompile.backends.gltf",
    "gltf": "gencompile.backends.gltf_text",
    "obj": "gencompile.backends.obj",
    "stl": "gencompile.backends.stl",
    "3mf": "gencompile.backends.threemf",
}

MESH_TARGETS = ("glb", "gltf", "obj", "stl", "3mf")

TARGETS = tuple(_MODULES)


def get(name: str):
    """The backend module for target `name` (KeyError if unknown)."""
    return importlib.import_module(_MODULES[name])


def emit(name: str, scene, options: dict, result):
    """The output of target `name` for `scene`, lowered to what the backend supports."""
    from gencompile import lowering

    module = get(name)
    scene = lowering.lower(scene, module.SUPPORTS, result, options)
    return module.emit(scene, options, result)
