"""STL for printing: every top-level object one closed manifold solid, z up, binary."""
from __future__ import annotations

import numpy as np

from . import _meshio

SUPPORTS = _meshio.SUPPORTS

NAME = "stl"
EXTENSIONS = (".stl",)
DESCRIPTION = "binary STL: watertight solids for printing (z up)"

# A binary STL: an 80-byte header (zeros), the triangle count, then per triangle its unit
# normal, its three corners (float32) and an attribute word (0).
_HEADER = np.dtype([("header", np.void, 80), ("count", "<u4")])
_TRIANGLE = np.dtype([("normal", "<f4", 3), ("corners", "<f4", (3, 3)), ("attribute", "<u2")])
# A cross product shorter than this gives a zero normal (a degenerate triangle).
_ZERO = np.finfo(np.float64).resolution * 100


def emit(scene, options: dict | None = None, result=None) -> bytes:
    """All printable objects of the scene in one binary STL (warnings, report: `result`)."""
    options = {} if options is None else options
    result = _meshio.result_of(result)
    corners = []
    for s in _meshio.solids(scene, options, result):
        v, f = _meshio.printable_arrays(s, options, result)
        corners.append(np.asarray(v, dtype=np.float64)[np.asarray(f, dtype=np.int64)])
    _meshio.finish_report(result)
    if not corners:
        from gencompile.diagnostics import BackendError
        raise BackendError("the scene has no finite solid to print")
    return binary_stl(np.concatenate(corners))


def binary_stl(triangles: np.ndarray) -> bytes:
    """A binary STL of (T, 3, 3) triangle corners: the bytes trimesh's export_stl writes
    (normals computed as trimesh computes them), without importing trimesh."""
    header = np.zeros(1, dtype=_HEADER)
    header["count"] = len(triangles)
    edges = triangles[:, 1:, :] - triangles[:, :2, :]
    cross = np.cross(edges[:, 0], edges[:, 1])
    norm = np.sqrt(np.dot(cross * cross, [1.0, 1.0, 1.0]))
    valid = norm > _ZERO
    norm[valid] **= -1          # trimesh's operations, in its order: the same float32s
    normals = np.zeros((len(triangles), 3))
    normals[valid] = (cross * norm.reshape((-1, 1)))[valid]
    packed = np.zeros(len(triangles), dtype=_TRIANGLE)
    packed["normal"] = normals
    packed["corners"] = triangles
    return header.tobytes() + packed.tobytes()
