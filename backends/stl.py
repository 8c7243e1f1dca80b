"""STL for printing: every top-level object one closed manifold solid, z up, binary."""
from __future__ import annotations

import numpy as np

from . import _meshio

NAME = "stl"
EXTENSIONS = (".stl",)
DESCRIPTION = "binary STL: watertight solids for printing (z up)"


def emit(scene, options: dict | None = None) -> bytes:
    """All printable objects of the scene in one binary STL."""
    import trimesh

    options = {} if options is None else options
    meshes = []
    for s in _meshio.solids(scene, options):
        v, f = _meshio.printable_arrays(s, options)
        meshes.append(trimesh.Trimesh(v, f, process=False))
    _meshio.finish_report(options)
    if not meshes:
        from gencompile.diagnostics import BackendError
        raise BackendError("the scene has no finite solid to print")
    mesh = trimesh.util.concatenate(meshes) if len(meshes) > 1 else meshes[0]
    return trimesh.exchange.stl.export_stl(mesh)
