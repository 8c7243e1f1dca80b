"""Fast unions of many solids with manifold3d (the mesh backends' big booleans).

manifold3d's boolean costs a fixed ~0.25 ms plus ~1 us per triangle of both operands
(2 cores), and reprocesses its operands whole. Measured on fig14's 20 001 spheres
along a curve and 201 cones from it (bench/run.py --only mesh):

* `chain_parts`: pieces that overlap their neighbours in the list (spheres along a
  curve) are cut into runs of `group` consecutive pieces, and runs whose bounding
  boxes do not meet share a colour. Within a colour the k-th pieces of all runs are
  disjoint, so they are composed into one Manifold (no intersection work), and the
  `group` composites are unioned pairwise, neighbours first: each boolean does one small
  union in every run of the colour at once. The fixed cost is paid a few hundred
  times instead of 20 000 (the spheres, with `union_all`: 8.2 s, against 12.9 s for
  groups of 16 neighbours unioned level by level).
* `union_all`: the colours (and the other members of the union) are unioned smallest
  first, each result evaluated before the next boolean is built: left lazy,
  manifold3d flattens nested unions into one batch (70 s for the spheres).
* A part with long triangles (a thin cone from the curve to the centre) next to a
  dense part has a huge bounding box per triangle, and the boolean tests each one
  against every triangle of the dense part inside it: 14 s for fig14's cones. Such
  parts are refined first to edges `EDGE_FACTOR` times the dense part's typical
  edge, and the extra coplanar vertices are simplified away after the union.

What is left is per-triangle work: each of the solid's 1.47M triangles passes
through about five booleans (log2 of how many spheres overlap one point), about 8 s
for the spheres on this machine's 2 cores.
"""
from __future__ import annotations

import heapq
import math

import numpy as np

try:
    import manifold3d as m3d
except ImportError:  # only the mesh targets need it (see mesh._need)
    m3d = None

DENSE_TRIANGLES = 100_000     # a part this big makes long triangles elsewhere costly
EDGE_FACTOR = 25.0            # refine long edges to this many typical dense edges


def boxes_of(pieces: list) -> np.ndarray:
    """(N, 6) bounding boxes (min xyz, max xyz) of Manifolds."""
    return np.array([p.bounding_box() for p in pieces], dtype=float).reshape(-1, 6)


def is_dense_chain(pieces: list) -> bool:
    """Do consecutive pieces mostly overlap, like spheres along a curve? (A sample of
    up to 1000 neighbour pairs decides.) Such chains go to `chain_parts`; pieces that
    merely touch, like the Sierpinski leaves, go faster as one flat batch_boolean.
    """
    if len(pieces) < 64:
        return False
    ks = np.linspace(0, len(pieces) - 2, min(1000, len(pieces) - 1)).astype(int)
    a = boxes_of([pieces[k] for k in ks])
    b = boxes_of([pieces[k + 1] for k in ks])
    inter = np.clip(np.minimum(a[:, 3:], b[:, 3:]) - np.maximum(a[:, :3], b[:, :3]), 0,
                    None).prod(axis=1)
    vol = np.minimum((a[:, 3:] - a[:, :3]).prod(axis=1), (b[:, 3:] - b[:, :3]).prod(axis=1))
    return bool(np.median(inter / np.maximum(vol, 1e-300)) > 0.25)


def colour_disjoint(boxes: np.ndarray) -> np.ndarray:
    """Greedy colours for boxes (M, 6: min xyz, max xyz), taken in order, such that
    boxes of one colour are pairwise disjoint."""
    colours: list[list] = []          # per colour: its boxes so far
    out = np.empty(len(boxes), dtype=np.int64)
    for i, b in enumerate(boxes):
        for c, members in enumerate(colours):
            m = np.asarray(members)
            if not np.any(np.all((m[:, :3] <= b[3:]) & (b[:3] <= m[:, 3:]), axis=1)):
                members.append(b)
                out[i] = c
                break
        else:
            out[i] = len(colours)
            colours.append([b])
    return out


def chain_parts(pieces: list, group: int = 32, tick=None) -> list:
    """Manifolds whose union is the union of `pieces` (a dense chain), one per colour
    of runs of `group` consecutive pieces (see the module's docstring)."""
    n = len(pieces)
    boxes = boxes_of(pieces)
    starts = np.arange(0, n, group)
    run_boxes = np.array([np.r_[boxes[s:s + group, :3].min(axis=0),
                                boxes[s:s + group, 3:].max(axis=0)] for s in starts])
    colour = colour_disjoint(run_boxes)
    per_colour = []
    for c in range(int(colour.max()) + 1):
        runs = starts[colour == c]
        slots = []
        for k in range(group):
            members = [pieces[s + k] for s in runs if s + k < n]
            if members:
                slots.append(members[0] if len(members) == 1 else
                             m3d.Manifold.compose(members))
        per_colour.append(slots)
    total = sum(len(slots) - 1 for slots in per_colour)
    done = 0
    out = []
    for slots in per_colour:
        while len(slots) > 1:             # neighbours along the chain first
            nxt = []
            for k in range(0, len(slots) - 1, 2):
                u = slots[k] + slots[k + 1]
                u.num_tri()               # evaluate now (see union_all)
                nxt.append(u)
                done += 1
                if tick is not None:
                    tick(done, total)
            if len(slots) % 2:
                nxt.append(slots[-1])
            slots = nxt
        out.append(slots[0])
    return out


def _typical_edge(man) -> float:
    """The edge length of an equilateral triangle of the part's mean area."""
    return math.sqrt(4 * man.surface_area() / (math.sqrt(3) * max(man.num_tri(), 1)))


def _longest_edge(man) -> float:
    from .mesh import mesh_arrays      # mesh imports this module
    v, f = mesh_arrays(man)
    t = v[f]
    if len(t) == 0:
        return 0.0
    return float(np.linalg.norm(t - t[:, [1, 2, 0]], axis=2).max())


def union_all(parts: list, tick=None):
    """The union of Manifolds. With a dense part among them: smallest first, long
    triangles refined (see the module's docstring); otherwise one batch_boolean.
    Each boolean's status is left to the caller."""
    if len(parts) == 1:
        return parts[0]
    sizes = [p.num_tri() for p in parts]
    big = int(np.argmax(sizes))
    if sizes[big] < DENSE_TRIANGLES:      # small: manifold3d's own order is as good
        return m3d.Manifold.batch_boolean(parts, m3d.OpType.Add)
    parts = list(parts)
    refined = False
    limit = EDGE_FACTOR * _typical_edge(parts[big])
    for k, p in enumerate(parts):
        if sizes[k] * 10 < sizes[big] and _longest_edge(p) > 2 * limit:
            parts[k] = p.refine_to_length(limit)
            sizes[k] = parts[k].num_tri()
            refined = True
    heap = [(s, k, p) for k, (s, p) in enumerate(zip(sizes, parts))]
    heapq.heapify(heap)
    total, done, order = len(parts) - 1, 0, len(parts)
    while len(heap) > 1:
        _, _, a = heapq.heappop(heap)
        _, _, b = heapq.heappop(heap)
        u = a + b
        heapq.heappush(heap, (u.num_tri(), order, u))
        order += 1
        done += 1
        if tick is not None:
            tick(done, total)
    result = heap[0][2]
    if refined:
        lo_hi = np.asarray(result.bounding_box(), dtype=float)
        result = result.simplify(1e-9 * float(np.linalg.norm(lo_hi[3:] - lo_hi[:3])))
    return result
