"""IR nodes -> manifold3d Manifolds: primitives by their builders, CSG, instance sets.

Every step's status is checked (a failure is a BackendError at the node's line). What
has no finite mesh was left out before (gencompile.lowering.finite); inside an
intersection or difference an infinite plane is a half-space that trims the other
members, a quadric a solid within the finite members' bounds (gencompile.mesh.quadrics).
"""
from __future__ import annotations

import numpy as np

from .. import ir, kinds, unions
from ..diagnostics import BackendError
from ..result import Result
from . import builders
from .builders import affine, kind_name
from .quality import Quality
from .transforms import frames_to, node_matrices, node_matrix

try:
    import manifold3d as m3d
except ImportError as e:  # only the mesh targets need it
    m3d = None
    _IMPORT_ERROR = e


def _need():
    if m3d is None:
        raise _IMPORT_ERROR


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
        if kind_name(n) is not None:       # a kind without children: its builder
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
                man = trimmed(man, -nrm, -d)
            return nonempty(self.check(man, n, n.op))
        # difference: the first member minus the rest
        if not solids:
            return None
        head, rest = solids[0], solids[1:]
        man = head if not rest else \
            self.check(m3d.Manifold.batch_boolean([head] + rest, m3d.OpType.Subtract), n, n.op)
        for nrm, d in planes:              # outside a POV plane: n.p >= d
            man = trimmed(man, nrm, d)
        return nonempty(self.check(man, n, n.op))

    def template_and_placements(self, n: ir.InstanceSet):
        """(template Manifold in its own frame, (count, 4, 4) placements) when the
        instances differ only by an affine map; (None, None) otherwise."""
        t = n.template
        fields = batched_fields(t)
        mats = node_matrices(t, n.count)
        if not fields:
            base = self.solid(_without_transforms(t))
            return base, mats
        if t.clipped_by or t.bounded_by:
            return None, None
        kind = kind_name(t)
        if kind == "sphere" and set(fields) <= {"center", "radius"}:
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
        if kind == "box" and set(fields) <= {"corner1", "corner2"}:
            a = np.broadcast_to(np.asarray(t.corner1, dtype=float), (n.count, 3))
            b = np.broadcast_to(np.asarray(t.corner2, dtype=float), (n.count, 3))
            lo, size = np.minimum(a, b), np.abs(b - a)
            place = np.broadcast_to(np.eye(4), (n.count, 4, 4)).copy()
            place[:, 0, 0], place[:, 1, 1], place[:, 2, 2] = size[:, 0], size[:, 1], size[:, 2]
            place[:, :3, 3] = lo
            return m3d.Manifold.cube((1, 1, 1)), mats @ place
        if kind in ("cylinder", "cone") and set(fields) <= {
                "base", "cap", "radius", "base_radius", "cap_radius"}:
            return self._unit_cone(t, n.count, mats)
        return None, None

    def _unit_cone(self, t, count: int, mats: np.ndarray):
        """A cylinder or cone whose instances differ by their axis and by one common
        factor on both radii, as one unit template (height 1 along z) and placements."""
        def each(a, shape):
            return np.broadcast_to(np.asarray(a, dtype=float), (count,) + shape)
        base, cap = each(t.base, (3,)), each(t.cap, (3,))
        if kind_name(t) == "cylinder":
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
        place[:, :3, :3] = frames_to(axis / length[:, None]) * \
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


def batched_fields(t: ir.Node) -> list:
    """The fields of a template that vary per instance (by the kind's batch ranks)."""
    if isinstance(t, ir.CSG):
        return ["children"] if any(batched_fields(c) or _has_batched_transforms(c)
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


def trimmed(man, normal, offset):
    """man cut by a half-space; an empty solid stays empty (trimming it gives NaNs)."""
    return man if man.is_empty() else man.trim_by_plane(tuple(normal), offset)


def nonempty(man):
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
