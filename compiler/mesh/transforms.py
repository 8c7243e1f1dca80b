"""Node transforms as 4x4 matrices, and the output frames of the mesh files."""
from __future__ import annotations

import numpy as np

from .. import ir


def node_matrix(node: ir.Node, index: int | None = None) -> np.ndarray:
    """The 4x4 matrix of a node's own transforms (instance `index` if batched)."""
    m = np.eye(4)
    for t in node.transforms:
        v = np.asarray(t.value)
        base = 2 if t.op == "matrix" else 1
        if v.ndim > base:
            v = v[index]
        m = ir.transform_matrix(ir.Transform(t.op, v)) @ m
    return m


def node_matrices(node: ir.Node, count: int) -> np.ndarray:
    """(count, 4, 4): a node's transforms for every instance, vectorised (a read-only
    view of one identity when the node has none)."""
    if not node.transforms:
        return np.broadcast_to(np.eye(4), (count, 4, 4))
    out = np.broadcast_to(np.eye(4), (count, 4, 4)).copy()
    for t in node.transforms:
        v = np.asarray(t.value, dtype=float)
        base = 2 if t.op == "matrix" else 1
        if v.ndim == base:
            out = ir.transform_matrix(ir.Transform(t.op, v)) @ out
            continue
        mats = np.broadcast_to(np.eye(4), (count, 4, 4)).copy()
        if t.op == "translate":
            mats[:, :3, 3] = v
        elif t.op == "scale":
            mats[:, 0, 0], mats[:, 1, 1], mats[:, 2, 2] = v[:, 0], v[:, 1], v[:, 2]
        elif t.op == "matrix":
            mats[:, :3, :3] = np.transpose(v[:, :3, :], (0, 2, 1))
            mats[:, :3, 3] = v[:, 3, :]
        else:
            mats = np.stack([ir.transform_matrix(ir.Transform("rotate", r)) for r in v])
        out = mats @ out
    return out


def frames_to(d: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotations taking +z to each unit vector of `d` (N, 3), as _frame_to."""
    c = d[:, 2]
    k = np.zeros((len(d), 3, 3))           # cross(z, d) as a matrix, unnormalised
    k[:, 0, 2], k[:, 1, 2] = d[:, 0], d[:, 1]
    k[:, 2, 0], k[:, 2, 1] = -d[:, 0], -d[:, 1]
    near = c < -1 + 1e-12
    w = 1 / np.where(near, 1.0, 1 + c)
    r = np.eye(3) + k + (k @ k) * w[:, None, None]
    r[near] = np.diag([1.0, -1.0, -1.0])
    return r


# POV-Ray's frame is left-handed, y up. Both output frames are right-handed: each map
# is a reflection, so triangle winding is reversed to keep faces outward.
FRAMES = {
    "gltf": np.diag([1.0, 1.0, -1.0]),               # y up, as glTF and OBJ expect
    "zup": np.array([[1.0, 0, 0], [0, 0, 1.0], [0, 1.0, 0]]),   # z up, for printing
}


def to_frame(vertices: np.ndarray, triangles: np.ndarray, frame: str, scale: float = 1.0):
    """Vertices and triangles mapped from POV-Ray's frame into `frame`."""
    r = FRAMES[frame] * scale
    return vertices @ r.T, triangles[:, ::-1]


def matrix_to_frame(m: np.ndarray, frame: str) -> np.ndarray:
    """A 4x4 (or (N, 4, 4)) transform of POV-Ray's frame, expressed in `frame`."""
    f = FRAMES[frame]
    if np.count_nonzero(f - np.diag(np.diag(f))) == 0:   # a diagonal map: flip signs
        d = np.append(np.diag(f), 1.0)
        return m * (d[:, None] * d[None, :])
    s = np.eye(4)
    s[:3, :3] = f
    return s @ m @ s
