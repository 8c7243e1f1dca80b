"""glTF's frame for the scene's transforms: placements as 4x4 matrices in glTF's
frame and units, and their translation / rotation (quaternion) / scale parts."""
from __future__ import annotations

import numpy as np

from gencompile.mesh import FRAMES, matrix_to_frame


def node_transform(node: dict, m: np.ndarray) -> bool:
    """Put 4x4 `m` on a glTF node as TRS; False when it is not decomposable."""
    if np.allclose(m, np.eye(4)):
        return True
    t, q, s, ok = (a[0] for a in trs_batch(m[None]))
    if not ok:
        return False
    if not np.allclose(t, 0):
        node["translation"] = [float(x) for x in t]
    if not np.allclose(q, [0, 0, 0, 1]):
        node["rotation"] = [float(x) for x in q]
    if not np.allclose(s, 1):
        node["scale"] = [float(x) for x in s]
    return True


def placement_matrix(m: np.ndarray, scale: float) -> np.ndarray:
    """A placement (scene frame) as a 4x4 matrix in glTF's frame and units."""
    m = matrix_to_frame(m, "gltf")
    m[..., :3, 3] *= scale
    return m


def placements_trs(placements: np.ndarray, scale: float):
    """trs_batch of (N, 4, 4) placements in glTF's frame and units. Those that only
    scale and move (a sphere set's) keep their scales, and their translations have z
    negated, without the (N, 4, 4) matrices being converted."""
    plain = scale_and_move(placements)
    t = placements[:, :3, 3] * (np.diag(FRAMES["gltf"]) * scale)
    s = np.stack([placements[:, 0, 0], placements[:, 1, 1], placements[:, 2, 2]], axis=1)
    q = np.zeros((len(placements), 4))
    q[:, 3] = 1
    ok = np.ones(len(placements), dtype=bool)
    if not plain.all():
        rest = ~plain
        _, q[rest], s[rest], ok[rest] = trs_batch(placement_matrix(placements[rest], scale))
    return t, q, s, ok


def scale_and_move(mats: np.ndarray) -> np.ndarray:
    """Which (N, 4, 4) matrices have a 3x3 part that is diagonal and positive."""
    plain = (mats[:, 0, 0] > 0) & (mats[:, 1, 1] > 0) & (mats[:, 2, 2] > 0)
    for i, j in ((0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)):
        plain &= mats[:, i, j] == 0
    return plain


def trs_batch(mats: np.ndarray):
    """(translations, quaternions xyzw, scales, decomposable mask) of (N, 4, 4) matrices
    (polar decomposition of the columns); a matrix that shears is not decomposable."""
    t = mats[:, :3, 3]
    a = mats[:, :3, :3]
    s = np.linalg.norm(a, axis=1)                      # column norms, (N, 3)
    ok = np.all(s > 1e-12, axis=1)
    r = a / np.where(s > 1e-12, s, 1)[:, None, :]
    flip = np.linalg.det(r) < 0
    s[flip, 0] *= -1
    r[flip, :, 0] *= -1
    ok &= np.all(np.abs(np.matmul(r.transpose(0, 2, 1), r) - np.eye(3)) < 1e-6, axis=(1, 2))
    w = np.sqrt(np.maximum(0, 1 + r[:, 0, 0] + r[:, 1, 1] + r[:, 2, 2])) / 2
    x = np.copysign(np.sqrt(np.maximum(0, 1 + r[:, 0, 0] - r[:, 1, 1] - r[:, 2, 2])) / 2,
                    r[:, 2, 1] - r[:, 1, 2])
    y = np.copysign(np.sqrt(np.maximum(0, 1 - r[:, 0, 0] + r[:, 1, 1] - r[:, 2, 2])) / 2,
                    r[:, 0, 2] - r[:, 2, 0])
    z = np.copysign(np.sqrt(np.maximum(0, 1 - r[:, 0, 0] - r[:, 1, 1] + r[:, 2, 2])) / 2,
                    r[:, 1, 0] - r[:, 0, 1])
    q = np.stack([x, y, z, w], axis=1)
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    return t, q, s, ok


def look_at(eye, target, up):
    """A camera-to-world rotation (right-handed): -z looks at target, +y towards up."""
    f = target - eye
    f = f / np.linalg.norm(f)
    x = np.cross(f, up)
    if np.linalg.norm(x) < 1e-9:
        x = np.cross(f, [1.0, 0, 0]) if abs(f[0]) < 0.9 else np.cross(f, [0, 0, 1.0])
    x = x / np.linalg.norm(x)
    y = np.cross(x, f)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, y, -f, eye
    return m
