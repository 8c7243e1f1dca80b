"""STL for printing: every top-level object one closed manifold solid, z up, binary."""
from __future__ import annotations

import numpy as np

from . import _meshio

SUPPORTS = _meshio.SUPPORTS

NAME = "stl"
EXTENSIONS = (".stl",)
DESCRIPTION = "binary STL: watertight solids for printing (z up)"


def emit(scene, options: dict | None = None, result=None) -> bytes:
    """All printable objects of the scene in one binary STL (warnings, report: `result`)."""
    import trimesh

    options = {} if options is None else options
    result = _meshio.result_of(result)
    meshes = []
    for s in _meshio.solids(scene, options, result):
        v, f = _meshio.printable_arrays(s, options, result)
        meshes.append(trimesh.Trimesh(v, f, process=False))
    _meshio.finish_report(result)
    if not meshes:
        from gencompile.diagnostics import BackendError
        raise BackendError("the scene has no finite solid to print")
    mesh = trimesh.util.concatenate(meshes) if len(meshes) > 1 else meshes[0]
    return trimesh.exchange.stl.export_stl(mesh)
