"""The per-object walk over a scene's top-level objects, and `print_solids`: what a
printer gets (STL, 3MF), each top-level object one closed, manifold solid with every
union, instance set and boolean evaluated."""
from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from .. import ir, lowering
from ..diagnostics import BackendError
from .budget import check_triangle_budget
from .evaluator import Evaluator, m3d
from .quality import Quality


@dataclass
class Solid:
    """One printable object: a closed manifold mesh."""

    name: str
    manifold: object
    material: ir.Material | None
    span: object = None
    _arrays: tuple | None = None
    node: ir.Node | None = None     # the top-level object it was made from (lowered)
    fused: float = 0.0              # its union members grew by this (see `refused`)

    def arrays(self) -> tuple:
        """(vertices, triangles) of the manifold, extracted once."""
        if self._arrays is None:
            self._arrays = mesh_arrays(self.manifold)
        return self._arrays


@dataclass
class Evaluation:
    parts: list = field(default_factory=list)
    solids: list = field(default_factory=list)
    warnings: list = field(default_factory=list)


def mesh_arrays(man) -> tuple:
    """(vertices float64 (V, 3), triangles int64 (T, 3)) of a Manifold."""
    mesh = man.to_mesh64() if hasattr(man, "to_mesh64") else man.to_mesh()
    v = np.asarray(mesh.vert_properties, dtype=np.float64)[:, :3]
    f = np.asarray(mesh.tri_verts, dtype=np.int64)
    return v, f


def resolve_material(node: ir.Node, inherited: ir.Material | None):
    return node.material if node.material is not None else inherited


def object_name(node: ir.Node, index: int) -> str:
    return node.name or f"object{index}"


def selected(scene: ir.Scene, only=None) -> list:
    """(index, object) of the top-level objects named in `only` (all when None)."""
    objs = list(enumerate(scene.objects))
    if not only:
        return objs
    names = {o.name for _, o in objs if o.name}
    for want in only:
        if want not in names:
            from ..diagnostics import GenCompileError, did_you_mean
            raise GenCompileError(f"--objects: no top-level object is named '{want}'"
                                  f"{did_you_mean(want, names)} (names: "
                                  f"{', '.join(sorted(names)) or 'none; add name: to objects'})")
    return [(k, o) for k, o in objs if o.name in only]


def each_object(scene, quality, strict, progress, only, visit, max_triangles) -> Evaluation:
    """Run visit(evaluator, evaluation, index, object) over the selected top-level objects."""
    ev = Evaluator(scene, quality, strict, progress)
    out = Evaluation()
    objs = selected(scene, only)
    finite = lowering.Finite(ev.warn)     # what has no finite mesh is left out here
    objs = [(k, lowered) for k, obj in objs if (lowered := finite.object(obj)) is not None]
    if max_triangles is not None:
        check_triangle_budget([o for _, o in objs], quality, max_triangles)
    for done, (k, obj) in enumerate(objs, 1):
        n_parts, n_solids = len(out.parts), len(out.solids)
        visit(ev, out, k, obj)
        _check_coordinates(out.parts[n_parts:], out.solids[n_solids:], obj)
        if progress:
            progress(done, len(objs), "objects")
    out.warnings = ev.warnings
    return out


# Mesh files store float32 coordinates: anything beyond its range is not a number there.
_LARGEST_COORDINATE = float(np.finfo(np.float32).max) / 16


def _check_coordinates(parts, solids, obj: ir.Node) -> None:
    """Refuse an object whose mesh coordinates overflow (e.g. a radius of 1e300)."""
    def bad(a):   # min and max are NaN if any value is (and make no temporary array)
        a = np.asarray(a)
        return a.size and not (-_LARGEST_COORDINATE <= a.min() and a.max() <= _LARGEST_COORDINATE)
    for p in parts:
        if bad(p.vertices) or (p.placements is not None and bad(p.placements)):
            break
    else:
        if not any(bad(np.asarray(s.manifold.bounding_box())) for s in solids):
            return
    raise BackendError(f"this object's mesh coordinates exceed {_LARGEST_COORDINATE:.0e} or "
                       "are not finite (a mesh file holds float32 numbers)", obj.span)


def print_solids(scene: ir.Scene, quality: Quality = Quality(), strict: bool = False,
                 progress=None, only=None, max_triangles=None) -> Evaluation:
    """One closed manifold solid per top-level object (those with a finite mesh)."""
    def one(ev, out, k, obj):
        solid = _solid_of(ev, object_name(obj, k), obj)
        if solid is not None:
            out.solids.append(solid)
    return each_object(scene, quality, strict, progress, only, one, max_triangles)


def refused(scene: ir.Scene, solid: Solid, quality: Quality, fraction: float) -> Solid | None:
    """`solid`'s object made again with its union members grown by `fraction` of their
    size (as --fuse-contacts), or None if nothing is left (its warnings were given)."""
    from dataclasses import replace
    ev = Evaluator(scene, replace(quality, fuse_contacts=fraction))
    again = _solid_of(ev, solid.name, solid.node)
    if again is not None:
        again.fused = fraction
    return again


def fusible(n) -> bool:
    """Would --fuse-contacts change node `n`'s solid (has it a union or instance set)?"""
    if isinstance(n, ir.InstanceSet) or (isinstance(n, ir.CSG) and n.op in ("union", "merge")):
        return True
    if isinstance(n, ir.Use):
        return fusible(n.definition.body)
    for f in fields(n):
        v = getattr(n, f.name)
        if isinstance(v, ir.Node):
            if fusible(v):
                return True
        elif isinstance(v, (list, tuple)) and any(isinstance(c, ir.Node) and fusible(c)
                                                   for c in v):
            return True
    return False


def _solid_of(ev: Evaluator, name: str, obj: ir.Node) -> Solid | None:
    s = ev.solid(obj)
    if s is None or s.num_tri() == 0:
        return None
    return _without_pinches(Solid(name, ev.check(s, obj, "the object"), obj.material,
                                  obj.span, node=obj))


def _without_pinches(solid: Solid) -> Solid:
    """`solid` without the zero-area triangles a boolean of coincident faces can leave.

    Where members overlap with coplanar faces and a corner of one lies on an edge of
    another (grown contacts, --fuse-contacts), manifold3d resolves the coincidence
    symbolically: two vertices at one position joined by zero-area triangles. Valid for
    manifold3d, but a file (positions alone) reads it back as an edge of four
    triangles. manifold3d's simplify at its own tolerance collapses those triangles
    without moving the surface; it runs only where distinct vertices share a position.
    """
    v, f = solid.arrays()
    if not _shared_positions(v, f):
        return solid
    simpler = solid.manifold.simplify(0.0)
    if simpler.status() != m3d.Error.NoError or simpler.num_tri() == 0:
        return solid
    return Solid(solid.name, simpler, solid.material, solid.span, node=solid.node)


def _shared_positions(v: np.ndarray, f: np.ndarray) -> bool:
    """Do two distinct vertices that triangles use sit at exactly one position?"""
    used = np.flatnonzero(np.bincount(f.ravel(), minlength=len(v)))   # np.unique, faster
    if len(used) < 2:
        return False
    p = v[used]
    p = p[np.lexsort(p.T[::-1])]
    return bool(np.any(np.all(p[1:] == p[:-1], axis=1)))
