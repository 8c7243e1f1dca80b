"""Builders of the operations over child objects (hull, minkowski), their triangle
estimate, and clipped_by / bounded_by on meshes."""
from __future__ import annotations

import numpy as np

from .. import ir, kinds
from ..diagnostics import BackendError
from .builders import Context, builder, m3d


def _members(v, ctx: Context, what: str) -> list:
    out = []
    for c in v["children"]:
        kind = kinds.of(c)
        if kind is not None and kind.no_mesh is not None:
            ctx.fail(f"a {what}'s members must be finite solids: {kind.no_mesh}")
        s = ctx.solid(c)
        if s is not None and not s.is_empty():
            out.append(s)
    return out


@builder("hull")
def hull(v, ctx: Context):
    members = _members(v, ctx, "hull")
    if not members:
        return m3d.Manifold()
    return m3d.Manifold.batch_hull(members)


@builder("minkowski")
def minkowski(v, ctx: Context):
    members = _members(v, ctx, "minkowski sum")
    if not members:
        return m3d.Manifold()
    from .convex import minkowski_sum
    out = members[0]
    for m in members[1:]:
        out = minkowski_sum(out, m)
    return out


def estimated_triangles(n, each) -> float:
    """A hull's or Minkowski sum's triangle estimate from its members' (`each(child)`)."""
    counts = [each(c) for c in n.children]
    return float(np.prod(counts)) if kinds.of(n).name == "minkowski" else float(sum(counts))


def clipped(ev, man, n):
    """`man` (node n in its own frame) cut to the inside of each clipped_by and
    bounded_by object: a closed solid (POV-Ray leaves a clipped surface open)."""
    from . import quadrics
    from .evaluator import nonempty, trimmed
    from .transforms import node_matrix
    for o in (n.clipped_by or []) + (n.bounded_by or []):
        kind = kinds.of(o)
        half = quadrics.resolved(o)
        if isinstance(half, ir.Plane):
            nrm, d = ev.plane(half)
            man = trimmed(man, -nrm, -d)
            continue
        if half is not None:            # a quadric: built within what it clips
            if not man.is_empty():
                lo, hi = quadrics.box_of(man)
                man = man ^ quadrics.solid(quadrics.matrix(half, node_matrix), lo, hi,
                                           Context(ev.quality, ev.warn, n, ev))
            continue
        if kind is not None and kind.no_mesh is not None:
            raise BackendError(f"a clipped_by or bounded_by object must be a solid or a "
                               f"plane: {kind.no_mesh}", o.span)
        ev.solid_needed += 1
        try:
            s = ev.solid(o)
        finally:
            ev.solid_needed -= 1
        man = m3d.Manifold() if s is None else man ^ s
    return nonempty(ev.check(man, n, "the clipped object"))
