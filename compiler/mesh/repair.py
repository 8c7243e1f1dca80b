"""Checking and repairing imported triangle meshes (vertices already welded).

`problem()` says why triangles are not a closed, consistently oriented, outward solid;
`repair()` makes the usual defects good: degenerate and repeated triangles, faces turned
against their neighbours, small holes (each closed by a fan), a solid inside out. It
needs no graph library (trimesh's own repair needs networkx).
"""
from __future__ import annotations

from collections import defaultdict, deque

import numpy as np


def _edges(f: np.ndarray) -> np.ndarray:
    """(3T, 2) directed edges of the triangles, three per triangle in order."""
    return f[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)


def problem(v: np.ndarray, f: np.ndarray) -> str | None:
    """Why (v, f) is not a closed manifold solid facing out, or None."""
    e = _edges(f)
    key = e[:, 0] * len(v) + e[:, 1]
    rev = e[:, 1] * len(v) + e[:, 0]
    uniq, counts = np.unique(key, return_counts=True)
    if np.any(counts > 1):
        return "its faces are not oriented consistently (or an edge has more than two faces)"
    if not np.all(np.isin(rev, uniq)):
        return "it has open edges (holes)"
    if signed_volume(v, f) < 0:
        return "it is inside out"
    return None


def signed_volume(v: np.ndarray, f: np.ndarray) -> float:
    p = v[f]
    return float(np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() / 6)


def repair(v: np.ndarray, f: np.ndarray) -> np.ndarray:
    """The triangles of (v, f) made a closed solid facing out where the defects are the
    usual ones; the result may still have a problem() (then it cannot be repaired)."""
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
    _, first = np.unique(np.sort(f, axis=1), axis=0, return_index=True)
    f = f[np.sort(first)]
    f = _orient(f)
    f = _fill_holes(f)
    if signed_volume(v, f) < 0:
        f = f[:, ::-1]
    return np.ascontiguousarray(f)


def _orient(f: np.ndarray) -> np.ndarray:
    """Faces turned to agree with their neighbours, component by component (breadth first
    from each component's first face)."""
    f = f.copy()
    by_edge = defaultdict(list)
    for t, tri in enumerate(f):
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            by_edge[(min(a, b), max(a, b))].append(t)
    seen = np.zeros(len(f), dtype=bool)
    for start in range(len(f)):
        if seen[start]:
            continue
        seen[start] = True
        todo = deque([start])
        while todo:
            t = todo.popleft()
            tri = f[t]
            for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
                for u in by_edge[(min(a, b), max(a, b))]:
                    if seen[u]:
                        continue
                    seen[u] = True
                    o = list(f[u])
                    runs_same = any(o[i] == a and o[(i + 1) % 3] == b for i in range(3))
                    if runs_same:               # a neighbour runs the edge the same way
                        f[u] = f[u][::-1]
                    todo.append(u)
    return f


def _fill_holes(f: np.ndarray) -> np.ndarray:
    """Each loop of open edges closed by a fan of triangles from its first point."""
    e = _edges(f)
    directed = set(map(tuple, e.tolist()))
    open_edges = [(a, b) for a, b in directed if (b, a) not in directed]
    if not open_edges:
        return f
    nxt = {}
    for a, b in open_edges:
        if a in nxt:              # two open edges leave one point: not a simple hole
            return f
        nxt[a] = b
    fans = []
    while nxt:
        start, loop = next(iter(nxt)), []
        p = start
        while p in nxt:
            loop.append(p)
            p = nxt.pop(p)
        if p != start or len(loop) < 3:
            return f
        # the hole runs opposite to its border's edges
        fans += [[loop[0], loop[k + 1], loop[k]] for k in range(1, len(loop) - 1)]
    return np.concatenate([f, np.asarray(fans, dtype=f.dtype)])
