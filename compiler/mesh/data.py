"""Builders of the shapes made from data: text, polyhedron, mesh (imported), height_field."""
from __future__ import annotations

import io
import math
import os

import numpy as np

from ..content_cache import ContentCache
from .builders import Context, builder, m3d

MESH_FORMATS = {".stl": "stl", ".obj": "obj", ".3mf": "3mf", ".glb": "glb"}
# Each format's frame, as gencompile's writers use them: STL and 3MF z up, OBJ and glTF
# y up right-handed. Reading maps it back into POV-Ray's frame, so an exported solid
# imports where it was.
FILE_FRAMES = {".stl": "zup", ".3mf": "zup", ".obj": "gltf", ".glb": "gltf"}
_IMPORTED = ContentCache()   # (sha256, repair) -> (vertices, triangles)


def manifold_of(vertices, triangles, ctx: Context, what: str):
    """A Manifold of an outward triangle mesh, or an error naming `what`."""
    mesh = m3d.Mesh(vert_properties=np.ascontiguousarray(vertices, dtype=np.float32),
                    tri_verts=np.ascontiguousarray(triangles, dtype=np.uint32))
    man = m3d.Manifold(mesh)
    if man.status() != m3d.Error.NoError:
        ctx.fail(f"{what} is not a closed manifold solid ({man.status().name}), so it cannot "
                 "be meshed or used in CSG")
    return man


def curve_steps(ctx: Context, size: float) -> int:
    """Points per glyph curve: a font's curves span about an eighth of a turn."""
    return max(2, math.ceil(ctx.quality.circle(size / 2) / 8))


@builder("text")
def text(v, ctx: Context):
    from .. import fonts

    font = fonts.font_of(v["font"])
    size, spacing = float(v["size"]), float(v["spacing"])
    dx, dy = fonts.offset(font, v["text"], spacing, v["halign"], v["valign"])
    polys = fonts.polygons(font, v["text"], spacing, curve_steps(ctx, size), dx, dy)
    if not polys:
        ctx.fail("the text has no glyph outlines (only spaces), so it has no solid")
    section = m3d.CrossSection([np.ascontiguousarray(p * size) for p in polys],
                               m3d.FillRule.NonZero)
    return m3d.Manifold.extrude(section, float(v["depth"]))


@builder("polyhedron")
def polyhedron(v, ctx: Context):
    from ..polyhedra import signed_volume, triangles

    tris = triangles(v["points"], v["faces"])
    if signed_volume(v["points"], v["faces"]) < 0:     # faces turned inwards: the same solid
        tris = tris[:, ::-1]
    return manifold_of(v["points"], tris, ctx, "the polyhedron")


@builder("mesh")
def imported(v, ctx: Context):
    vertices, triangles = read_mesh(v["file"], v["repair"], ctx.fail)
    return manifold_of(vertices, triangles, ctx, v["file"].name)


def read_mesh(source, repair: bool, fail) -> tuple:
    """(vertices, triangles) of a mesh file (a SourceFile) in POV-Ray's frame, read once
    per content; what keeps it from being a closed manifold solid is `fail(message)`."""
    return _IMPORTED.get((source.sha256, bool(repair)),
                         lambda: _read_mesh(source, bool(repair), fail))


def _read_mesh(source, repair: bool, fail) -> tuple:
    import trimesh

    ext = os.path.splitext(source.name)[1].lower()
    if ext not in MESH_FORMATS:
        fail(f"{source.name}: a mesh is read from {', '.join(MESH_FORMATS)} files, "
                 f"not {ext or 'a file without extension'}")
    try:
        if ext == ".3mf":
            from .threemf_read import read_3mf
            mesh = trimesh.Trimesh(*read_3mf(source.data), process=True)
        else:
            mesh = trimesh.load(io.BytesIO(source.data), file_type=MESH_FORMATS[ext],
                                force="mesh", process=True)
    except Exception:       # trimesh raises many kinds for a broken file
        fail(f"{source.name} is not a {ext[1:].upper()} file gencompile can read")
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        fail(f"{source.name} holds no triangles")
    # a solid is its positions: corners split for normals or texture coordinates are one
    mesh.merge_vertices(merge_tex=True, merge_norm=True)
    v = np.asarray(mesh.vertices, dtype=float)
    f = np.asarray(mesh.faces, dtype=np.int64)
    from . import repair as fix
    if repair:
        f = fix.repair(v, f)
    problem = fix.problem(v, f)
    if problem:
        fail(f"{source.name} is not a closed manifold solid: {problem}"
             + ("; it could not be repaired" if repair else
                " (add `repair: true` to let gencompile try to close it)"))
    from .transforms import to_frame     # each frame is its own inverse
    return to_frame(v, f, FILE_FRAMES[ext])


@builder("height_field")
def height_field(v, ctx: Context):
    from .. import heightfields

    h = heightfields.heights(v["file"], v["function"], v["resolution"], ctx.node.span)
    return manifold_of(*heightfields.solid(h), ctx, "the height field")
