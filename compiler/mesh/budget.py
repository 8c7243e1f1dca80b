"""The triangle budget (--max-triangles): an upper estimate of a mesh's triangles,
checked before any mesh is built."""
from __future__ import annotations

import numpy as np

from .. import ir, kinds
from .builders import kind_name
from .quality import Quality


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
    kind = kind_name(n)
    if kind in ("hull", "minkowski"):     # what their members make
        from .ops import estimated_triangles as of_members
        return of_members(n, lambda c: estimated_triangles(c, q, defs))
    if kind == "sphere":
        k = circle(n.radius)
        return k * k / 2.0
    if kind == "cylinder":
        return 4.0 * circle(n.radius)
    if kind == "cone":
        return 4.0 * circle(np.maximum(np.max(n.base_radius), np.max(n.cap_radius)))
    if kind == "torus":
        major = np.asarray(n.major, dtype=float) + np.asarray(n.minor, dtype=float)
        return 2.0 * circle(major) * circle(n.minor)
    if kind == "mesh2":
        return float(len(n.faces))
    if kind == "triangle_mesh":
        return float(sum(getattr(c, "count", 1) for c in n.triangles))
    from . import sweeps
    swept = sweeps.estimated_triangles(n, q) if kinds.of(n) is not None else None
    if swept is not None:
        return swept
    return 12.0     # a box; a plane trims and adds a face
