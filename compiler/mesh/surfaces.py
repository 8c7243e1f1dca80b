"""Builders of the triangle kinds: triangle, smooth_triangle, mesh2.

A closed mesh2 is a solid (a Manifold) everywhere. An open one, and every triangle, is a
surface: viewers get it as a double-sided part (`display_part`, with the given shading
normals), a printer nothing (left out with a warning, as a disc), and CSG, hull,
minkowski or a clip on a mesh target refuse it at its line (it has no inside).
"""
from __future__ import annotations

import numpy as np

from .. import kinds
from .builders import Context, builder

SURFACE_KINDS = ("triangle", "smooth_triangle", "mesh2", "triangle_mesh")


def triangles_of(v: dict, kind: str) -> tuple:
    """(vertices (V, 3), triangles (T, 3), corner normals (T, 3, 3) or None) of one
    instance's values."""
    if kind == "mesh2":
        from ..triangle_meshes import corner_normals
        return (np.asarray(v["vertices"], dtype=float),
                np.asarray(v["faces"], dtype=np.int64), corner_normals(v))
    if kind == "triangle_mesh":
        from ..triangle_meshes import mesh_triangles
        corners, normals = mesh_triangles(v["triangles"])
        return corners.reshape(-1, 3), np.arange(3 * len(corners)).reshape(-1, 3), normals
    corners = np.stack([np.asarray(v[f"corner{k}"], dtype=float) for k in (1, 2, 3)])
    normals = None
    if kind == "smooth_triangle":
        normals = np.stack([np.asarray(v[f"normal{k}"], dtype=float) for k in (1, 2, 3)])[None]
    return corners, np.array([[0, 1, 2]]), normals


def _open_surface(kind: str, ctx: Context):
    what = {"triangle": "a triangle", "smooth_triangle": "a smooth_triangle",
            "mesh2": "this mesh2 (its faces do not close into a solid)",
            "triangle_mesh": "this triangle_mesh (its triangles do not close into a solid)"}[kind]
    if getattr(ctx.evaluator, "solid_needed", 0):
        ctx.fail(f"{what} is an open surface with no inside, so a mesh target cannot use it "
                 "in CSG, hull, minkowski or a clip (close the mesh, or use it on its own)")
    ctx.warn(f"{what} is an open surface and has no solid to print; it is left out",
             ctx.node.span)
    return None


def _solid(v: dict, kind: str, ctx: Context):
    vertices, tris, _ = triangles_of(v, kind)
    if kind in ("mesh2", "triangle_mesh"):
        from ..triangle_meshes import as_solid
        closed = as_solid(vertices, tris)
        if closed is not None:
            from .data import manifold_of
            return manifold_of(*closed, ctx, f"the {kind}")
    return _open_surface(kind, ctx)


for _kind in SURFACE_KINDS:
    builder(_kind)(lambda v, ctx, _k=_kind: _solid(v, _k, ctx))


def is_surface_kind(n) -> bool:
    kind = kinds.of(n)
    return kind is not None and kind.name in SURFACE_KINDS


def display_arrays(n, i: int | None = None) -> tuple:
    """(vertices, triangles, unit normals, closed) of a triangle-kind node for viewers, in
    the node's parent frame: corners unshared (flat, or the given shading normals), the
    triangles turned to agree with their normals."""
    from ..triangle_meshes import as_solid
    from .transforms import node_matrix

    kind = kinds.of(n)
    vertices, tris, normals = triangles_of(kind.instance(n, i), kind.name)
    solid = as_solid(vertices, tris) if kind.name in ("mesh2", "triangle_mesh") else None
    closed = solid is not None
    if closed and normals is None:
        vertices, tris = solid
    corners = vertices[tris]                                  # (T, 3, 3)
    face = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    if normals is None:
        normals = np.repeat(face[:, None, :], 3, axis=1)
    else:       # the winding that agrees with the shading normals
        flip = np.einsum("ij,ij->i", face, normals.sum(axis=1)) < 0
        corners[flip] = corners[flip][:, ::-1]
        normals = normals.copy()
        normals[flip] = normals[flip][:, ::-1]
    m = node_matrix(n, i)
    v = corners.reshape(-1, 3) @ m[:3, :3].T + m[:3, 3]
    nrm = normals.reshape(-1, 3) @ np.linalg.inv(m[:3, :3])   # the inverse transpose
    if np.linalg.det(m[:3, :3]) < 0:                          # a mirror turns the winding
        v = v.reshape(-1, 3, 3)[:, ::-1].reshape(-1, 3)
        nrm = nrm.reshape(-1, 3, 3)[:, ::-1].reshape(-1, 3)
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    return v, np.arange(len(v)).reshape(-1, 3), nrm, closed
