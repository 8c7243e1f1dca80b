"""The viewers' view of a scene (glTF, OBJ): meshes with normals, instances kept.

Unions stay their members, each with its own material, except a `merge` whose members
have no materials of their own: that is one surface, as POV-Ray draws it. An instance
set stays one template mesh with N placements (and N colours when its colour varies);
intersection and difference are evaluated as booleans. Vertex normals are smooth on
curved surfaces and split along sharp edges. A part whose pigment is an image_map
that viewers can show as a texture (planar, spherical or cylindrical, not `once`) has
the matrix from its vertices to the image's own space (texture_frame).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from . import ir
from .diagnostics import LimitError
from .mesh import Evaluation, Evaluator, Quality, estimated_triangles, selected
from .mesh.evaluator import batched_fields
from .mesh.solids import each_object, object_name, resolve_material
from .mesh.transforms import node_matrices, node_matrix

# Edges whose faces meet at more than this angle (degrees) keep one normal per side:
# a box's 90 degrees and the Sierpinski pyramid's 60 degrees stay sharp, while the
# 45 degrees between the facets of the coarsest curved primitive (8 segments) are smoothed.
SHARP_ANGLE = 50.0


@dataclass
class Part:
    """One mesh to draw: vertices (scene frame), triangles, material, placements."""

    name: str
    vertices: np.ndarray            # (V, 3) float64
    triangles: np.ndarray           # (T, 3) int
    material: ir.Material | None
    placements: np.ndarray | None   # (N, 4, 4) for an instance set, else None (identity)
    span: object = None
    normals: np.ndarray | None = None          # (V, 3) unit vertex normals, as vertices
    instance_colors: np.ndarray | None = None  # (N, 3) rgb per placement, when it varies
    group: str | None = None   # the top-level object's name, when it yields several parts
    # (4, 4) from the part's vertex coordinates to its image_map's space (see the module)
    texture_frame: np.ndarray | None = None
    top: int | None = None     # the index of the top-level object it comes from
    double_sided: bool = False  # an open surface (triangle, open mesh2): seen from both sides



def display_arrays(man, sphere: np.ndarray | None = None) -> tuple:
    """(vertices, triangles, unit vertex normals) of a Manifold for viewers.

    Normals are smooth across edges flatter than SHARP_ANGLE and split along sharper
    ones (manifold3d's calculate_normals), so boxes and CSG edges stay crisp. With
    `sphere` = (4, 4) local-to-parent matrix of a sphere of centre 0 in its own frame,
    the normals are the sphere's exact ones instead.
    """
    mesh = man.calculate_normals(0, SHARP_ANGLE).to_mesh64()
    if len(mesh.vert_properties) > 2 * man.num_vert():
        # manifold3d splits every corner's normal of a mirrored solid (a transform with a
        # negative determinant, as the sweeps' axis swap): a solid rebuilt from its own
        # triangles has the mirror baked in and gets its smooth normals.
        mesh = _rebuilt(man).calculate_normals(0, SHARP_ANGLE).to_mesh64()
    props = np.asarray(mesh.vert_properties, dtype=np.float64)
    v, n = props[:, :3], props[:, 3:6]
    f = np.asarray(mesh.tri_verts, dtype=np.int64)
    if sphere is not None:
        inv = np.linalg.inv(sphere)
        n = (v @ inv[:3, :3].T + inv[:3, 3]) @ inv[:3, :3]   # inverse transpose
    with np.errstate(over="ignore", invalid="ignore"):   # coordinates past float32 are
        length = np.linalg.norm(n, axis=1, keepdims=True)  # refused after this, at the line
        return v, f, n / np.where(length > 0, length, 1)


def _rebuilt(man):
    """The same solid as a new Manifold of its triangles (no transform history)."""
    import manifold3d as m3d

    mesh = man.to_mesh64()
    return m3d.Manifold(m3d.Mesh64(
        vert_properties=np.array(mesh.vert_properties, dtype=np.float64)[:, :3].copy(),
        tri_verts=np.array(mesh.tri_verts, dtype=np.uint64)))


def display_parts(scene: ir.Scene, quality: Quality = Quality(), strict: bool = False,
                  progress=None, only=None, max_triangles=None,
                  instanced: bool = True) -> Evaluation:
    """Meshes for viewers: unions kept as members, instance sets kept as placements.

    A top-level object that yields one part gives it its name; one that yields several
    puts its name on their `group`. The triangle budget counts a template shared by its
    instances once when the file is `instanced` (glTF), each instance otherwise (OBJ).
    """
    def one(ev, out, k, obj):
        name = object_name(obj, k)
        parts: list = []
        ev.display_max_triangles = max_triangles
        _display(ev, obj, np.eye(4), None, name, parts)
        if len(parts) == 1:
            parts[0].name = name
        else:
            for p in parts:
                p.group = name
        for p in parts:
            p.top = k
        out.parts.extend(parts)
    if not instanced:   # every instance written out: the full count
        return each_object(scene, quality, strict, progress, only, one, max_triangles)
    if max_triangles is not None:
        _check_display_budget(selected(scene, only), quality, max_triangles)
    return each_object(scene, quality, strict, progress, only, one, None)


# The template fields by which instances may differ and stay one shared mesh
# (Evaluator.template_and_placements).
_INSTANCED_FIELDS = {ir.Sphere: {"center", "radius"}, ir.Box: {"corner1", "corner2"},
                     ir.Cylinder: {"base", "cap", "radius"},
                     ir.Cone: {"base", "cap", "base_radius", "cap_radius"}}


def _shared_template(n: ir.InstanceSet) -> bool:
    """Whether an instance set is (likely) written as one template mesh and placements."""
    fields = set(batched_fields(n.template))
    return not fields or fields <= _INSTANCED_FIELDS.get(type(n.template), set())


def display_triangles(n: ir.Node, q: Quality, defs: dict) -> float:
    """An upper estimate of the triangles in the viewers' mesh of node `n`: an instance
    set that shares one template mesh counts it once."""
    if isinstance(n, ir.InstanceSet) and _shared_template(n):
        return estimated_triangles(n.template, q, defs)
    if isinstance(n, ir.CSG):
        return sum(display_triangles(c, q, defs) for c in n.children)
    return estimated_triangles(n, q, defs)


def _check_display_budget(objects, q: Quality, max_triangles: int) -> None:
    total, defs = 0.0, {}
    for _, obj in objects:
        total += display_triangles(obj, q, defs)
        if total > max_triangles:
            _over_budget(total, max_triangles, obj.span)


def _over_budget(total, max_triangles, span):
    raise LimitError(f"the mesh output would have about {total:.3g} triangles, more than "
                     f"the limit of {max_triangles} (lower --segments or --fa, or raise it "
                     "with --max-triangles)", span)


# The image_map projections a viewer's texture shows as POV-Ray does (backends/gltf_textures).
TEXTURED_MAP_TYPES = ("planar", "spherical", "cylindrical")


def texture_image(m: ir.Material | None):
    """The ImageMap a viewer shows as a texture for material `m`, or None."""
    p = m.pigment if m is not None and not m.layers and not m.texture_map else None
    im = p.image if p is not None else None
    if im is None or im.map_type not in TEXTURED_MAP_TYPES or im.once:
        return None
    if any(np.ndim(t.value) > (2 if t.op == "matrix" else 1) for t in p.transforms):
        return None   # per-instance pigment transforms
    return im


def _image_space(m: ir.Material | None, material_world: np.ndarray, vertex_world):
    """(4, 4) from coordinates of frame `vertex_world` to the image space of material
    `m` (attached in frame `material_world`, so it moves with that node), or None; both
    frames may be (N, 4, 4) stacks."""
    if texture_image(m) is None:
        return None
    world_to_image = np.linalg.inv(ir.compose(m.pigment.transforms)) @ \
        np.linalg.inv(material_world)
    return world_to_image @ vertex_world


def _display(ev: Evaluator, n: ir.Node, parent: np.ndarray, inherited, name, parts,
             inherited_world=None):
    """Append node `n`'s parts; `inherited_world` is the frame the inherited material
    was attached in (its pattern space, before its node's own transforms)."""
    mat = resolve_material(n, inherited)
    if _surface(ev, n, parent, mat, name, parts):
        return
    mat_world = inherited_world if n.material is None else \
        parent @ node_matrix(n) if texture_image(n.material) is not None else None
    one_surface = n.op == "merge" and not any(_has_material(c) for c in n.children) \
        if isinstance(n, ir.CSG) else False
    clipped = bool(n.clipped_by or n.bounded_by)   # shown as the one clipped solid
    if isinstance(n, ir.CSG) and n.op in ("union", "merge") and not one_surface \
            and not clipped:
        m = parent @ node_matrix(n)
        for j, c in enumerate(n.children):
            _display(ev, c, m, mat, c.name or f"{name}.{j}", parts, mat_world)
        return
    if isinstance(n, ir.InstanceSet) and not clipped:
        m = parent @ node_matrix(n)
        t = n.template
        tmat = resolve_material(t, mat)
        base, mats = ev.template_and_placements(n)
        frame = tworld = None
        if texture_image(tmat) is not None:   # each instance's material frame, as in SDL
            tworld = np.einsum("ij,njk->nik", m, node_matrices(t, n.count)) \
                if t.material is not None else np.broadcast_to(mat_world, (n.count, 4, 4))
        if base is not None and tworld is not None:
            frames = _image_space(tmat, tworld, m @ mats)
            if np.allclose(frames, frames[0], atol=1e-9):
                frame = frames[0]
            else:             # each instance sees its own part of the image: one by one
                base = None
        if base is not None and not _finish_varies(tmat):
            sphere = None
            if isinstance(t, ir.Sphere):
                sphere = np.eye(4)
                if not batched_fields(t):
                    sphere[:3, 3] = np.asarray(t.center, dtype=float)
            v, f, nrm = display_arrays(ev.check(base, n, "the instance template"), sphere)
            if not len(f):   # the template is empty (e.g. all cut away): nothing to show
                return
            colors = None
            if _material_varies(tmat):   # one colour per instance, on the placements
                colors, tmat = _instance_colors(tmat, n.count)
            if not (mats.flags.writeable and np.array_equal(m, np.eye(4))):
                mats = m @ mats             # (a set at the origin keeps its own array)
            parts.append(Part(n.name or name, v, f, tmat, mats, n.span, nrm, colors,
                              texture_frame=frame))
            return
        limit = getattr(ev, "display_max_triangles", None)
        if limit is not None:   # written out one by one after all: its full count
            total = n.count * estimated_triangles(t, ev.quality, {})
            if total > limit:
                _over_budget(total, limit, n.span)
        for k in range(n.count):
            s = ev.solid(t, k)
            if s is not None:
                v, f, nrm = display_arrays(s, _sphere_frame(t, k))
                if len(f):
                    mk = _material_at(tmat, k)
                    parts.append(Part(f"{name}[{k}]", v, f, mk, m[None], n.span, nrm,
                                      texture_frame=None if tworld is None else
                                      _image_space(mk, tworld[k], m)))
        return
    s = ev.solid(n)
    if s is None:
        return
    v, f, nrm = display_arrays(s, _sphere_frame(n))
    if len(f):
        place = parent[None] if not np.allclose(parent, np.eye(4)) else None
        parts.append(Part(n.name or name, v, f, mat, place, n.span, nrm,
                          texture_frame=_image_space(mat, mat_world, parent)))


def _surface(ev, n, parent, mat, name, parts) -> bool:
    """A triangle, smooth_triangle or mesh2 (or an instance set of them) as parts with
    their own normals, double-sided when open; False for any other node."""
    from .mesh import surfaces
    clipped = bool(n.clipped_by or n.bounded_by)
    if isinstance(n, ir.Use) and not clipped and _has_surface(n.definition.body, surfaces):
        # shown as its body's members (a definition is otherwise shown as one solid)
        _display(ev, n.definition.body, parent @ node_matrix(n), mat, name, parts)
        return True
    if isinstance(n, ir.InstanceSet) and not clipped and surfaces.is_surface_kind(n.template):
        m = parent @ node_matrix(n)
        for k in range(n.count):
            v, f, nrm, closed = surfaces.display_arrays(n.template, k)
            parts.append(Part(f"{name}[{k}]", v, f, _material_at(resolve_material(
                n.template, mat), k), m[None], n.span, nrm, double_sided=not closed))
        return True
    if clipped or not surfaces.is_surface_kind(n):
        return False
    v, f, nrm, closed = surfaces.display_arrays(n)
    place = parent[None] if not np.allclose(parent, np.eye(4)) else None
    parts.append(Part(n.name or name, v, f, mat, place, n.span, nrm, double_sided=not closed))
    return True


def _has_surface(n, surfaces) -> bool:
    """Whether a node holds a triangle, smooth_triangle, mesh2 or triangle_mesh."""
    if isinstance(n, ir.CSG):
        return n.op in ("union", "merge") and any(_has_surface(c, surfaces) for c in n.children)
    if isinstance(n, ir.InstanceSet):
        return _has_surface(n.template, surfaces)
    if isinstance(n, ir.Use):
        return _has_surface(n.definition.body, surfaces)
    return surfaces.is_surface_kind(n)


def _sphere_frame(n: ir.Node, k: int | None = None):
    """A sphere node's local-to-parent matrix with its centre at 0 (else None)."""
    if not isinstance(n, ir.Sphere):
        return None
    c = np.asarray(n.center, dtype=float)
    m = np.eye(4)
    m[:3, 3] = c[k] if c.ndim > 1 else c
    return node_matrix(n, k) @ m


def _has_material(n: ir.Node) -> bool:
    """Whether a node or anything in it has a material of its own."""
    if n.material is not None:
        return True
    if isinstance(n, ir.CSG):
        return any(_has_material(c) for c in n.children)
    if isinstance(n, ir.InstanceSet):
        return _has_material(n.template)
    if isinstance(n, ir.Use):
        return _has_material(n.definition.body)
    return False


def _instance_colors(material: ir.Material, count: int):
    """((count, 3) rgb of each instance, the material with a white pigment)."""
    rgb = np.broadcast_to(np.asarray(material.pigment.color.rgb, dtype=float), (count, 3))
    white = replace(material, pigment=replace(material.pigment, color=ir.Color(np.ones(3))))
    return np.clip(rgb, 0, 1), white


def _material_varies(m: ir.Material | None) -> bool:
    if m is None or m.pigment is None or m.pigment.color is None:
        return False
    return np.ndim(m.pigment.color.rgb) > 1


def _finish_varies(m: ir.Material | None) -> bool:
    return m is not None and m.finish is not None and \
        any(np.ndim(getattr(m.finish, k)) for k in ir.Finish.FIELDS)


def _material_at(m: ir.Material | None, k: int):
    if _finish_varies(m):   # per-instance finish values: instance k's own
        f = m.finish
        m = replace(m, finish=replace(f, **{name: float(getattr(f, name)[k])
                                             for name in ir.Finish.FIELDS
                                             if np.ndim(getattr(f, name))}))
    if not _material_varies(m):
        return m
    c = m.pigment.color
    return replace(m, pigment=replace(m.pigment, color=replace(c, rgb=c.rgb[k])))
