"""Triangle meshes given as data (triangle, smooth_triangle, mesh2): checks, welding,
and whether they close into a solid. numpy only (no manifold3d)."""
from __future__ import annotations

import numpy as np


def mesh2_problem(v: dict):
    """(message, field) for what is wrong with a mesh2's values, or None."""
    n = len(v["vertices"])
    faces = v["faces"]
    for i, face in enumerate(faces):
        if len(face) != 3:
            return (f"face {i} has {len(face)} indices: a mesh2 face is a triangle (three "
                    "vertex indices; a polyhedron takes polygons)", "faces")
        bad = [k for k in face if k >= n]
        if bad:
            return (f"face {i} refers to vertex {bad[0]}, but there are {n} vertices "
                    f"(0 to {n - 1})", "faces")
    normals, nidx = v["normals"], v["normal_indices"]
    if nidx is not None and normals is None:
        return "normal_indices index into normals: give normals too", "normal_indices"
    if normals is not None:
        m = len(normals)
        if np.any(np.linalg.norm(np.asarray(normals, dtype=float), axis=1) == 0):
            return "a normal must not be zero", "normals"
        if nidx is None:
            if m != n:
                return (f"without normal_indices there is one normal per vertex ({n}), "
                        f"not {m}", "normals")
        else:
            if len(nidx) != len(faces):
                return (f"normal_indices has {len(nidx)} entries for {len(faces)} faces",
                        "normal_indices")
            for i, face in enumerate(nidx):
                if len(face) != 3:
                    return f"normal_indices entry {i} has {len(face)} indices, not 3", \
                        "normal_indices"
                bad = [k for k in face if k >= m]
                if bad:
                    return (f"normal_indices entry {i} refers to normal {bad[0]}, but there "
                            f"are {m} normals", "normal_indices")
    p = np.asarray(v["vertices"], dtype=float)
    t = np.asarray(faces, dtype=np.int64)
    area = np.linalg.norm(np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]), axis=1)
    flat = np.flatnonzero(area <= 1e-12 * max(1.0, float(np.abs(p).max())) ** 2)
    if len(flat):
        return f"face {int(flat[0])}'s corners lie on one line (it has no area)", "faces"
    return None


def welded(vertices: np.ndarray, triangles: np.ndarray) -> tuple:
    """(vertices, triangles) with vertices at one position made one."""
    uniq, inverse = np.unique(np.asarray(vertices, dtype=float), axis=0, return_inverse=True)
    return uniq, inverse.reshape(-1)[np.asarray(triangles, dtype=np.int64)]


def is_closed(vertices, triangles) -> bool:
    """Whether the triangles (welded by position) close into a consistently oriented
    surface: every edge run once each way."""
    v, t = welded(vertices, triangles)
    e = t[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    key = e[:, 0] * len(v) + e[:, 1]
    uniq, counts = np.unique(key, return_counts=True)
    return bool(np.all(counts == 1) and np.all(np.isin(e[:, 1] * len(v) + e[:, 0], uniq)))


def as_solid(vertices: np.ndarray, triangles: np.ndarray):
    """(vertices, outward triangles) when the triangles close into a consistently
    oriented solid (welded by position; all faces turned inward is the same solid), or
    None when they are an open surface (or not a manifold)."""
    from .mesh.repair import problem as closure_problem, signed_volume
    v, t = welded(vertices, triangles)
    if signed_volume(v, t) < 0:
        t = t[:, ::-1]
    if closure_problem(v, t) is not None or signed_volume(v, t) <= 0:
        return None
    return v, t


def corner_normals(v: dict) -> np.ndarray | None:
    """(T, 3, 3) the shading normal at each corner of each face of a mesh2, or None."""
    if v["normals"] is None:
        return None
    normals = np.asarray(v["normals"], dtype=float)
    idx = v["normal_indices"] if v["normal_indices"] is not None else v["faces"]
    return normals[np.asarray(idx, dtype=np.int64)]


def mesh_triangles(children) -> tuple:
    """(corners (T, 3, 3), corner normals (T, 3, 3) or None) of a triangle_mesh's
    triangle and smooth_triangle nodes (instance sets of them too), in order; a flat
    triangle among smooth ones takes its face normal at each corner."""
    corners, normals, smooth = [], [], False
    for c in children:
        t, count = (c.template, c.count) if hasattr(c, "template") else (c, 1)
        tri = np.stack([np.broadcast_to(np.asarray(getattr(t, f"corner{k}"), dtype=float),
                                        (count, 3)) for k in (1, 2, 3)], axis=1)
        if hasattr(t, "normal1"):
            smooth = True
            nrm = np.stack([np.broadcast_to(np.asarray(getattr(t, f"normal{k}"), dtype=float),
                                            (count, 3)) for k in (1, 2, 3)], axis=1)
        else:
            face = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
            nrm = np.repeat(face[:, None, :], 3, axis=1)
        corners.append(tri)
        normals.append(nrm)
    return np.concatenate(corners), (np.concatenate(normals) if smooth else None)
