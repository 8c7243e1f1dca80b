"""Builders of the operations over child objects: hull and minkowski."""
from __future__ import annotations

from .. import kinds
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
    out = members[0]
    for m in members[1:]:
        out = out.minkowski_sum(m)
    return out
