"""Polyhedra given as points and faces: checks (closure, orientation) and triangulation."""
from __future__ import annotations

import numpy as np


def faces_problem(points: np.ndarray, faces) -> str | None:
    """What is wrong with a polyhedron's faces, or None: indices out of range, repeated
    points in a face, an edge not shared by exactly two faces running it in opposite
    directions (not closed, or faces oriented inconsistently), or no volume. All faces
    turned the other way round is not a problem: the solid is the same."""
    n = len(points)
    runs: dict = {}
    for fi, face in enumerate(faces):
        bad = [i for i in face if i >= n]
        if bad:
            return f"face {fi} refers to point {bad[0]}, but there are {n} points (0 to {n - 1})"
        if len(set(face)) != len(face):
            return f"face {fi} lists a point twice"
        for a, b in zip(face, face[1:] + face[:1]):
            if (a, b) in runs:
                return (f"faces {runs[(a, b)]} and {fi} both run the edge {a}-{b} the same way: "
                        "their orientations disagree (list every face's points in the same "
                        "turning sense seen from outside)")
            runs[(a, b)] = fi
    for (a, b), fi in runs.items():
        if (b, a) not in runs:
            return (f"the polyhedron is not closed: the edge {a}-{b} of face {fi} belongs to no "
                    "other face")
    if abs(signed_volume(points, faces)) < 1e-12:
        return "the polyhedron has no volume"
    return None


def signed_volume(points: np.ndarray, faces) -> float:
    """The signed volume of the faces fanned into triangles (exact for planar faces)."""
    p = np.asarray(points, dtype=float)
    total = 0.0
    for face in faces:
        a = p[face[0]]
        for b, c in zip(face[1:-1], face[2:]):
            total += float(np.dot(a, np.cross(p[b], p[c])))
    return total / 6.0


def triangles(points: np.ndarray, faces) -> np.ndarray:
    """(T, 3) triangles of the faces, keeping their order of points; a face of more than
    three points is triangulated in its own plane (so a concave face is right)."""
    import manifold3d as m3d

    p = np.asarray(points, dtype=float)
    out = []
    for face in faces:
        if len(face) == 3:
            out.append(face)
            continue
        idx = np.asarray(face)
        q = p[idx]
        normal = np.zeros(3)                     # Newell's normal of the polygon
        for i in range(len(q)):
            a, b = q[i], q[(i + 1) % len(q)]
            normal += np.cross(a, b)
        axis = int(np.argmax(np.abs(normal)))
        keep = [k for k in range(3) if k != axis]
        flat = q[:, keep]
        order = np.arange(len(face))
        area = np.sum(flat[:, 0] * np.roll(flat[:, 1], -1) - np.roll(flat[:, 0], -1) * flat[:, 1])
        if area < 0:                             # manifold3d triangulates counter-clockwise
            order = order[::-1]
        try:
            tris = order[np.asarray(m3d.triangulate([np.ascontiguousarray(flat[order])]),
                                    dtype=int)].reshape(-1, 3)
        except Exception:   # a degenerate face: a fan is all that can be said of it
            tris = np.empty((0, 3), dtype=int)
        if len(tris) != len(face) - 2:
            tris = np.array([[0, k, k + 1] for k in range(1, len(face) - 1)])
        tn = np.cross(q[tris[:, 1]] - q[tris[:, 0]], q[tris[:, 2]] - q[tris[:, 0]])
        flip = tn @ normal < 0                   # keep the face's own orientation
        tris[flip] = tris[flip][:, ::-1]
        out.extend(idx[tris].tolist())
    return np.asarray(out, dtype=np.int64).reshape(-1, 3)
