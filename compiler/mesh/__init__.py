"""IR solids -> exact meshes with manifold3d (mesh targets only).

Two views of one scene:

* `display_parts(scene)`: what a viewer shows (glTF, OBJ), in gencompile.display.
  Unions stay their members, each with its own material; an instance set stays one
  template mesh with N placements; intersection and difference are evaluated as booleans.
* `print_solids(scene)`: what a printer gets (STL, 3MF). Each top-level object is one
  closed, manifold solid: every union, instance set and boolean evaluated.

What has no finite mesh is decided by gencompile.lowering.finite (an infinite plane
outside intersection/difference is left out with a warning; inside, it is a
half-space that trims the other members); each kind's mesh comes from its builder in
gencompile.mesh.builders, one module per family of kinds (`primitives`, ...). An `open` cylinder or cone is meshed closed, with a warning.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from .. import ir, kinds, lowering, unions
from ..diagnostics import BackendError
from ..result import Result
from . import builders
from .builders import affine

try:
    import manifold3d as m3d
except ImportError as e:  # only the mesh targets need it
    m3d = None
    _IMPORT_ERROR = e


MAX_FUSE = 0.1          # --fuse-contacts: at most 10% of a part's size
MAX_SEGMENTS = 1024     # per full circle: a sphere of 1024 segments is ~1M triangles


@dataclass(frozen=True)
class Quality:
    """Tessellation: `segments` per full circle, or OpenSCAD-style angle and edge size.

    With `segments` unset, a circle of radius r gets max(min(360/fa, 2*pi*r/fs), 8)
    segments, rounded up to a multiple of 4 (so spheres stay symmetric). Below an object
    with its own segments, fa or fs (`for_node`), OpenSCAD's count instead
    (gencompile.tessellation).
    """

    segments: int | None = None
    fa: float = 12.0          # degrees per segment at most
    fs: float = 0.0           # segment length at most, in scene units (0: off)
    min_segments: int = 8
    fuse_contacts: float = 0.0  # each union member grows by this fraction of its size
    openscad_spheres: bool = False  # spheres as OpenSCAD's polyhedra (mesh/primitives.py)
    openscad_count: bool = False    # OpenSCAD's segment count (an object's own options)

    def __post_init__(self):
        from ..diagnostics import GenCompileError
        if self.segments is not None and not 3 <= self.segments <= MAX_SEGMENTS:
            raise GenCompileError(f"--segments must be between 3 and {MAX_SEGMENTS}, not "
                                  f"{self.segments}")
        if not (math.isfinite(self.fa) and 360 / MAX_SEGMENTS <= self.fa <= 360):
            raise GenCompileError(f"--fa must be between {360 / MAX_SEGMENTS:g} and 360 "
                                  f"degrees (at most {MAX_SEGMENTS} segments), not {self.fa:g}")
        if not (math.isfinite(self.fuse_contacts) and 0 <= self.fuse_contacts <= MAX_FUSE):
            raise GenCompileError(f"--fuse-contacts must be between 0 and {MAX_FUSE:g} (a "
                                  f"fraction of each part's size), not {self.fuse_contacts:g}")
        if not (math.isfinite(self.fs) and self.fs >= 0):
            raise GenCompileError(f"--fs must be 0 (off) or a positive length, not {self.fs:g}")

    def for_node(self, node) -> "Quality":
        """The tessellation of `node`: its own (inherited) segments, fa, fs over these."""
        own = getattr(node, "tessellation", None)
        if own is None:
            return self
        segments, fa, fs = own
        return _with_options(self, self.segments if segments is None else (segments or None),
                             self.fa if fa is None else fa, self.fs if fs is None else fs)

    def circle(self, radius: float) -> int:
        if self.segments:
            return max(3, int(self.segments))
        if self.openscad_count:     # OpenSCAD's get_fragments_from_r
            if radius < 1e-8:
                return 3
            n = 360.0 / self.fa
            if self.fs > 0:
                n = min(n, 2 * math.pi * radius / self.fs)
            return int(math.ceil(max(n, 5.0)))
        n = 360.0 / self.fa
        if self.fs > 0:
            n = min(n, 2 * math.pi * radius / self.fs)
        n = max(n, self.min_segments)
        return int(math.ceil(n / 4) * 4)


@functools.lru_cache(maxsize=256)
def _with_options(q: Quality, segments, fa, fs) -> Quality:
    from dataclasses import replace
    return replace(q, segments=segments, fa=fa, fs=fs, openscad_count=True)


@dataclass
class Solid:
    """One printable object: a closed manifold mesh."""

    name: str
    manifold: object
    material: ir.Material | None
    span: object = None
    _arrays: tuple | None = None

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


def _need():
    if m3d is None:
        raise _IMPORT_ERROR


# ---------------------------------------------------------------- transforms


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


def _frames_to(d: np.ndarray) -> np.ndarray:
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


# ---------------------------------------------------------------- evaluation


class Evaluator:
    """Evaluates IR nodes into manifold3d Manifolds, checking status after each step."""

    def __init__(self, scene: ir.Scene, quality: Quality = Quality(), strict: bool = False,
                 progress=None):
        _need()
        self.scene = scene
        self.quality = quality
        self.strict = strict
        self.progress = progress      # progress(done, total, label) or None
        self._found = Result(strict=strict)
        self.warnings = self._found.warnings
        self.warn = self._found.warn  # warn(message, span): once per line; raised under strict
        self._defs: dict = {}
        self.solid_needed = 0         # > 0 inside what needs solids (CSG, hull, clips)

    def check(self, man, node: ir.Node, what: str):
        status = man.status()
        if status != m3d.Error.NoError:
            raise BackendError(f"manifold3d failed on {what}: {status.name}", node.span)
        return man

    def primitive(self, n: ir.Node, i: int | None = None):
        """A kind's node (instance i if batched) in its own frame, by its kind's builder."""
        kind = kinds.of(n)
        ctx = builders.Context(self.quality, self.warn, n, self)
        return builders.all_builders()[kind.name](kind.instance(n, i), ctx)

    def solid(self, n: ir.Node, i: int | None = None):
        """The node as a Manifold in its parent's frame, or None (nothing finite)."""
        if isinstance(n, ir.PRIMITIVES):
            man = self.primitive(n, i)
        elif isinstance(n, ir.Use):
            man = self.definition(n.definition)
        elif isinstance(n, ir.CSG):
            man = self.csg(n, i)
        elif isinstance(n, ir.InstanceSet):
            man = self.instances(n)
        else:
            raise AssertionError(type(n))
        if man is None:
            return None
        if n.clipped_by or n.bounded_by:
            from .ops import clipped
            man = clipped(self, man, n)
        if n.transforms:
            man = man.transform(affine(node_matrix(n, i)))
        return man

    def definition(self, d: ir.Definition):
        if d.name not in self._defs:
            self._defs[d.name] = self.solid(d.body)
        return self._defs[d.name]

    def _members(self, n: ir.CSG, i):
        """(finite members as Manifolds, half-spaces as (normal, d) in n's frame,
        quadrics as their matrices in n's frame: gencompile.mesh.quadrics)."""
        from . import quadrics
        solids, planes, quads = [], [], []
        for c in n.children:
            half = quadrics.resolved(c)
            if half is not None:
                if isinstance(half, ir.Plane):
                    planes.append(self.plane(half, i))
                else:
                    quads.append(quadrics.matrix(half, node_matrix, i))
            elif isinstance(c, ir.InstanceSet) and n.op in ("intersection", "difference"):
                for k in range(c.count):
                    s = self.solid(c.template, k)
                    if s is not None:
                        if c.transforms:
                            s = s.transform(affine(node_matrix(c)))
                        solids.append(s)
            else:
                s = self.solid(c, i)
                if s is not None:
                    solids.append(s)
        return solids, planes, quads

    def _quadric_solids(self, n: ir.CSG, quads: list, lo, hi) -> list:
        """Each quadric of CSG node n as a solid within lo..hi (a finite box)."""
        from . import quadrics
        lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
        if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
            raise BackendError(f"this {n.op} of quadrics is unbounded, so it has no finite "
                               "mesh: give it a finite member (a box, say) or clipped_by",
                               n.span)
        if np.any(hi <= lo):
            return [m3d.Manifold() for _ in quads]
        ctx = builders.Context(self.quality, self.warn, n, self)
        return [quadrics.solid(q, lo, hi, ctx) for q in quads]

    def plane(self, p: ir.Plane, i=None):
        """A plane node as (unit normal, distance) in its parent's frame."""
        def f(a, base):
            a = np.asarray(a, dtype=float)
            return a[i] if a.ndim > base else a
        nrm = f(p.normal, 1)
        nrm = nrm / np.linalg.norm(nrm)
        d = float(f(p.distance, 0))
        if p.transforms:
            m = node_matrix(p, i)
            point = m[:3, :3] @ (nrm * d) + m[:3, 3]
            nrm = np.linalg.inv(m[:3, :3]).T @ nrm
            nrm = nrm / np.linalg.norm(nrm)
            d = float(nrm @ point)
        return nrm, d

    def csg(self, n: ir.CSG, i=None):
        if n.op in ("union", "merge"):
            parts = self._union_parts(n, i)
            if not parts:
                return None
            tick = self._ticker(f"{n.op} of {len(parts)} parts")
            return self.check(unions.union_all(parts, tick), n, n.op)
        self.solid_needed += 1
        try:
            solids, planes, quads = self._members(n, i)
        finally:
            self.solid_needed -= 1
        if quads:
            from .quadrics import bounds, box_of
            if n.op == "intersection":   # within the finite members, or the quadrics' own
                boxes = [box_of(m) for m in solids] or [bounds(q) for q in quads]
                lo = np.max([b[0] for b in boxes], axis=0)
                hi = np.min([b[1] for b in boxes], axis=0)
            elif solids:                 # a difference: within what they are cut from
                lo, hi = box_of(solids[0])
            else:
                return None
            solids = solids + self._quadric_solids(n, quads, lo, hi)
        if n.op == "intersection":
            if not solids:   # its members were left out (lowering said why)
                return None
            man = solids[0] if len(solids) == 1 else \
                self.check(m3d.Manifold.batch_boolean(solids, m3d.OpType.Intersect), n, n.op)
            for nrm, d in planes:          # inside a POV plane: n.p <= d
                man = _trimmed(man, -nrm, -d)
            return _nonempty(self.check(man, n, n.op))
        # difference: the first member minus the rest
        if not solids:
            return None
        head, rest = solids[0], solids[1:]
        man = head if not rest else \
            self.check(m3d.Manifold.batch_boolean([head] + rest, m3d.OpType.Subtract), n, n.op)
        for nrm, d in planes:              # outside a POV plane: n.p >= d
            man = _trimmed(man, nrm, d)
        return _nonempty(self.check(man, n, n.op))

    def template_and_placements(self, n: ir.InstanceSet):
        """(template Manifold in its own frame, (count, 4, 4) placements) when the
        instances differ only by an affine map; (None, None) otherwise."""
        t = n.template
        fields = _batched_fields(t)
        mats = node_matrices(t, n.count)
        if not fields:
            base = self.solid(_without_transforms(t))
            return base, mats
        if t.clipped_by or t.bounded_by:
            return None, None
        if isinstance(t, ir.Sphere) and set(fields) <= {"center", "radius"}:
            r = np.broadcast_to(np.asarray(t.radius, dtype=float), (n.count,))
            c = np.broadcast_to(np.asarray(t.center, dtype=float), (n.count, 3))
            from .primitives import sphere_mesh
            q = self.quality.for_node(t)
            unit = sphere_mesh(1.0, q.circle(float(r.max())), q)
            place = np.zeros((n.count, 4, 4))
            place[:, 0, 0] = place[:, 1, 1] = place[:, 2, 2] = r
            place[:, :3, 3] = c
            place[:, 3, 3] = 1
            return unit, place if not t.transforms else mats @ place
        if isinstance(t, ir.Box) and set(fields) <= {"corner1", "corner2"}:
            a = np.broadcast_to(np.asarray(t.corner1, dtype=float), (n.count, 3))
            b = np.broadcast_to(np.asarray(t.corner2, dtype=float), (n.count, 3))
            lo, size = np.minimum(a, b), np.abs(b - a)
            place = np.broadcast_to(np.eye(4), (n.count, 4, 4)).copy()
            place[:, 0, 0], place[:, 1, 1], place[:, 2, 2] = size[:, 0], size[:, 1], size[:, 2]
            place[:, :3, 3] = lo
            return m3d.Manifold.cube((1, 1, 1)), mats @ place
        if isinstance(t, (ir.Cylinder, ir.Cone)) and set(fields) <= {
                "base", "cap", "radius", "base_radius", "cap_radius"}:
            return self._unit_cone(t, n.count, mats)
        return None, None

    def _unit_cone(self, t, count: int, mats: np.ndarray):
        """A cylinder or cone whose instances differ by their axis and by one common
        factor on both radii, as one unit template (height 1 along z) and placements."""
        def each(a, shape):
            return np.broadcast_to(np.asarray(a, dtype=float), (count,) + shape)
        base, cap = each(t.base, (3,)), each(t.cap, (3,))
        if isinstance(t, ir.Cylinder):
            r0 = r1 = each(t.radius, ())
        else:
            r0, r1 = each(t.base_radius, ()), each(t.cap_radius, ())
        size = np.maximum(r0, r1)
        axis = cap - base
        length = np.linalg.norm(axis, axis=1)
        if np.any(size <= 0) or np.any(length <= 0):
            return None, None
        u0, u1 = r0 / size, r1 / size
        if np.ptp(u0) > 1e-12 or np.ptp(u1) > 1e-12:
            return None, None
        if t.open:
            self.warn("an open cylinder or cone is meshed closed (a mesh must be a solid)",
                      t.span)
        unit = m3d.Manifold.cylinder(1.0, float(u0[0]), float(u1[0]),
                                     self.quality.for_node(t).circle(float(size.max())))
        place = np.broadcast_to(np.eye(4), (count, 4, 4)).copy()
        place[:, :3, :3] = _frames_to(axis / length[:, None]) * \
            np.stack([size, size, length], axis=1)[:, None, :]
        place[:, :3, 3] = base
        return unit, place if not t.transforms else mats @ place

    def instances(self, n: ir.InstanceSet):
        """All instances unioned into one Manifold (for printing and for CSG)."""
        parts = self.instance_parts(n)
        if not parts:
            return None
        return self.check(unions.union_all(parts, self._ticker(f"merging {len(parts)} parts")),
                          n, f"the union of {n.count} instances")

    def instance_parts(self, n: ir.InstanceSet) -> list:
        """Manifolds whose union is the instance set (in the set's own frame): one per
        colour of a dense chain (unions.chain_parts), else the flat batch union."""
        base, mats = self.template_and_placements(n)
        if base is not None:
            pieces = [base.transform(affine(m)) for m in mats]
        else:
            pieces = [s for k in range(n.count) if (s := self.solid(n.template, k)) is not None]
        if not _is_union(n.template):
            pieces = [self.fused(p) for p in pieces]
        if not pieces:
            return []
        if unions.is_dense_chain(pieces):
            parts = unions.chain_parts(pieces,
                                       tick=self._ticker(f"union of {n.count} instances"))
        else:
            parts = [m3d.Manifold.batch_boolean(pieces, m3d.OpType.Add)]
        return [self.check(p, n, f"the union of {n.count} instances") for p in parts]

    def _union_parts(self, n: ir.CSG, i) -> list:
        """Manifolds whose union is the union node: an instance set among its members
        contributes its parts, so all of them are unioned in one order."""
        parts = []
        for c in n.children:
            if isinstance(c, ir.InstanceSet) and i is None:
                m = affine(node_matrix(c)) if c.transforms else None
                parts += [p if m is None else p.transform(m) for p in self.instance_parts(c)]
            elif (s := self.solid(c, i)) is not None:
                parts.append(s if _is_union(c) else self.fused(s))
        return parts

    def fused(self, man):
        """`man` grown about its bounding box's centre by the fraction `fuse_contacts`
        of its size, so union members that touch only at an edge or a vertex overlap."""
        f = self.quality.fuse_contacts
        if not f:
            return man
        box = np.asarray(man.bounding_box(), dtype=float)
        centre = tuple((box[:3] + box[3:]) / 2)
        return man.translate(tuple(-c for c in centre)).scale((1 + f,) * 3).translate(centre)

    def _ticker(self, label: str):
        if self.progress is None:
            return None
        return lambda done, total: self.progress(done, total, label)


def _is_union(n: ir.Node) -> bool:
    """Is `n` a union whose own members are fused (so it is not grown again)?"""
    if isinstance(n, ir.Use):
        return _is_union(n.definition.body)
    return isinstance(n, ir.InstanceSet) or (isinstance(n, ir.CSG) and n.op in ("union", "merge"))


def _batched_fields(t: ir.Node) -> list:
    """The fields of a template that vary per instance (by the kind's batch ranks)."""
    if isinstance(t, ir.CSG):
        return ["children"] if any(_batched_fields(c) or _has_batched_transforms(c)
                                   for c in t.children) else []
    kind = kinds.of(t)
    if kind is None:
        return []
    return [k for k, rank in kind.batch_fields if np.ndim(getattr(t, k)) > rank]


def _has_batched_transforms(n: ir.Node) -> bool:
    return any(np.ndim(t.value) > (2 if t.op == "matrix" else 1) for t in n.transforms)


def _without_transforms(t: ir.Node) -> ir.Node:
    from dataclasses import replace
    return replace(t, transforms=[])


def mesh_arrays(man) -> tuple:
    """(vertices float64 (V, 3), triangles int64 (T, 3)) of a Manifold."""
    mesh = man.to_mesh64() if hasattr(man, "to_mesh64") else man.to_mesh()
    v = np.asarray(mesh.vert_properties, dtype=np.float64)[:, :3]
    f = np.asarray(mesh.tri_verts, dtype=np.int64)
    return v, f


# ---------------------------------------------------------------- the two views


def _resolve_material(node: ir.Node, inherited: ir.Material | None):
    return node.material if node.material is not None else inherited


def _object_name(node: ir.Node, index: int) -> str:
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


def _each_object(scene, quality, strict, progress, only, visit, max_triangles) -> Evaluation:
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


def _trimmed(man, normal, offset):
    """man cut by a half-space; an empty solid stays empty (trimming it gives NaNs)."""
    return man if man.is_empty() else man.trim_by_plane(tuple(normal), offset)


def _nonempty(man):
    """man, or an empty Manifold when what is left has no volume (a box cut at its own
    face leaves a flat sliver whose triangles enclose nothing)."""
    if man.is_empty():
        return man
    lo = np.asarray(man.bounding_box()[:3])
    hi = np.asarray(man.bounding_box()[3:])
    size = float(np.max(hi - lo))
    if size <= 0 or abs(man.volume()) <= 1e-9 * size ** 3:
        return m3d.Manifold()
    return man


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


def display_parts(*args, **kwargs) -> Evaluation:
    """Meshes for viewers: see gencompile.display.display_parts."""
    from ..display import display_parts as view
    return view(*args, **kwargs)


def print_solids(scene: ir.Scene, quality: Quality = Quality(), strict: bool = False,
                 progress=None, only=None, max_triangles=None) -> Evaluation:
    """One closed manifold solid per top-level object (those with a finite mesh)."""
    def one(ev, out, k, obj):
        s = ev.solid(obj)
        if s is not None and s.num_tri() > 0:
            solid = Solid(_object_name(obj, k), ev.check(s, obj, "the object"),
                          obj.material, obj.span)
            out.solids.append(_without_pinches(solid))
    return _each_object(scene, quality, strict, progress, only, one, max_triangles)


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
    return Solid(solid.name, simpler, solid.material, solid.span)


def _shared_positions(v: np.ndarray, f: np.ndarray) -> bool:
    """Do two distinct vertices that triangles use sit at exactly one position?"""
    used = np.flatnonzero(np.bincount(f.ravel(), minlength=len(v)))   # np.unique, faster
    if len(used) < 2:
        return False
    p = v[used]
    p = p[np.lexsort(p.T[::-1])]
    return bool(np.any(np.all(p[1:] == p[:-1], axis=1)))


# ---------------------------------------------------------------- budget


def check_triangle_budget(objects, quality: Quality, max_triangles: int) -> None:
    """Refuse, before any mesh is built, objects whose tessellation would make more than
    `max_triangles` triangles (an upper estimate: every primitive meshed in full)."""
    from ..diagnostics import LimitError
    defs: dict = {}
    total = 0
    for obj in objects:
        total += estimated_triangles(obj, quality, defs)
        if total > max_triangles:
            raise LimitError(f"the mesh output would have about {total:.3g} triangles, more "
                             f"than the limit of {max_triangles} (lower --segments or --fa, "
                             "or raise it with --max-triangles)", obj.span)


def estimated_triangles(n: ir.Node, q: Quality, defs: dict) -> float:
    """An upper estimate of the triangles meshing node `n` makes."""
    q = q.for_node(n)

    def circle(r):
        return q.circle(float(np.max(np.abs(np.asarray(r, dtype=float)))))
    if isinstance(n, ir.CSG):
        return sum(estimated_triangles(c, q, defs) for c in n.children)
    if isinstance(n, ir.InstanceSet):
        return n.count * estimated_triangles(n.template, q, defs)
    if isinstance(n, ir.Use):
        name = n.definition.name
        if name not in defs:
            defs[name] = estimated_triangles(n.definition.body, q, defs)
        return defs[name]
    if isinstance(n, (ir.Hull, ir.Minkowski)):     # what their members make
        from .ops import estimated_triangles as of_members
        return of_members(n, lambda c: estimated_triangles(c, q, defs))
    if isinstance(n, ir.Sphere):
        k = circle(n.radius)
        return k * k / 2.0
    if isinstance(n, ir.Cylinder):
        return 4.0 * circle(n.radius)
    if isinstance(n, ir.Cone):
        return 4.0 * circle(np.maximum(np.max(n.base_radius), np.max(n.cap_radius)))
    if isinstance(n, ir.Torus):
        major = np.asarray(n.major, dtype=float) + np.asarray(n.minor, dtype=float)
        return 2.0 * circle(major) * circle(n.minor)
    if isinstance(n, ir.Mesh2):
        return float(len(n.faces))
    if isinstance(n, ir.Triangle_mesh):
        return float(sum(getattr(c, "count", 1) for c in n.triangles))
    from . import sweeps
    swept = sweeps.estimated_triangles(n, q) if kinds.of(n) is not None else None
    if swept is not None:
        return swept
    return 12.0     # a box; a plane trims and adds a face


# ---------------------------------------------------------------- frames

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
