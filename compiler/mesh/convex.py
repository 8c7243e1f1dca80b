"""Exact convex decomposition of a polyhedral solid by cuts along the planes of its
reflex edges, and the Minkowski sum built on it: A (+) B is the union of the hulls of
the pairwise vertex sums of A's and B's convex pieces."""
from __future__ import annotations

import numpy as np

from .builders import m3d

MAX_PIECES = 64          # beyond this many pairwise pieces, manifold3d's own sum
FLAT_REL = 1e-9          # below this times the size: on a plane, flat
HULL_REL = 1e-9          # a piece is convex when its volume is its hull's to this


def is_convex(man) -> bool:
    """Whether the solid is convex: one piece (genus 0) with no reflex edge (a closed,
    connected surface convex at every edge bounds a convex solid)."""
    if man.is_empty() or man.genus() != 0:
        return False
    planes = reflex_planes(man, most=0)
    return planes is not None


def _mesh(man):
    """(vertices (n, 3), triangles (m, 3)) with vertices shared between triangles."""
    mesh = man.to_mesh64()
    verts = np.asarray(mesh.vert_properties, dtype=np.float64)[:, :3]
    tris = np.asarray(mesh.tri_verts, dtype=np.int64)
    merge_from = np.asarray(mesh.merge_from_vert, dtype=np.int64)
    if merge_from.size:
        to = np.arange(len(verts))
        to[merge_from] = np.asarray(mesh.merge_to_vert, dtype=np.int64)
        tris = to[tris]
    return verts, tris


def reflex_planes(man, most: int | None = None):
    """The face planes of the solid's reflex (concave) edges, as (normals (k, 3),
    offsets (k,), reflex edges lying in each (k,)), or None when the mesh's edges do not
    pair up or there are more than `most` planes (a curved concave surface has thousands:
    counting the edges in each plane would take a table of k x k). No planes: no reflex
    edge."""
    verts, tris = _mesh(man)
    if len(tris) == 0:
        return np.zeros((0, 3)), np.zeros(0), np.zeros(0, dtype=np.int64)
    p = verts[tris]
    normals = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    length = np.linalg.norm(normals, axis=1)
    normals = normals / np.where(length > 0, length, 1.0)[:, None]
    size = float(np.ptp(verts, axis=0).max()) or 1.0
    tol = FLAT_REL * size
    # half-edges a->b of each triangle, with the triangle's third vertex
    a = tris.ravel()
    b = tris[:, [1, 2, 0]].ravel()
    third = tris[:, [2, 0, 1]].ravel()
    tri = np.repeat(np.arange(len(tris)), 3)
    key = np.minimum(a, b) * len(verts) + np.maximum(a, b)
    order = np.argsort(key, kind="stable")
    key = key[order]
    if len(key) % 2 or not np.array_equal(key[0::2], key[1::2]) or \
            (len(key) > 2 and np.any(key[2::2] == key[1:-1:2])):
        return None
    h1, h2 = order[0::2], order[1::2]
    t1, t2 = tri[h1], tri[h2]
    rise1 = np.einsum("ij,ij->i", normals[t1], verts[third[h2]] - verts[a[h1]])
    rise2 = np.einsum("ij,ij->i", normals[t2], verts[third[h1]] - verts[a[h1]])
    reflex = (rise1 > tol) & (rise2 > tol)
    if not reflex.any():
        return np.zeros((0, 3)), np.zeros(0), np.zeros(0, dtype=np.int64)
    if most is not None and 2 * int(reflex.sum()) > most:
        return None
    ends_a, ends_b = verts[a[h1][reflex]], verts[b[h1][reflex]]
    faces = np.concatenate([t1[reflex], t2[reflex]])
    nrm = normals[faces]
    off = np.einsum("ij,ij->i", nrm, p[faces, 0])
    on_a = np.abs(nrm @ ends_a.T - off[:, None]) <= tol
    on_b = np.abs(nrm @ ends_b.T - off[:, None]) <= tol
    return nrm, off, (on_a & on_b).sum(axis=1)


def _size(man) -> float:
    lo, hi = np.reshape(man.bounding_box(), (2, 3))
    return float(np.max(hi - lo))


def _components(man):
    """The connected parts of `man` but flat ones (a cut can leave slivers of no
    volume: they lie on the solid's surface and add nothing to a sum); None when a part
    is a void's surface (negative volume: a closed cavity, which no union of convex
    pieces has)."""
    if man.is_empty():
        return []
    parts, flat = [], FLAT_REL * _size(man) ** 3
    for q in man.decompose():
        volume = q.volume()
        if volume < -flat:
            return None
        if volume > flat:
            parts.append(q)
    return parts


def equals_hull(man) -> bool:
    """Whether the solid's volume is its convex hull's (within HULL_REL)."""
    vol = man.volume()
    return vol > 0 and abs(man.hull().volume() - vol) <= HULL_REL * vol


def _plane_key(normal, offset) -> tuple:
    """The same key for a plane and its flip, to the rounding FLAT_REL allows."""
    n, d = np.asarray(normal, dtype=float), float(offset)
    lead = n[np.flatnonzero(np.abs(n) > 0.5 / np.sqrt(3))[0]]
    if lead < 0:
        n, d = -n, -d
    return tuple(np.round(np.append(n, d), 7) + 0.0)


def _cut(piece, planes, used: frozenset, size: float):
    """(the two sides, the plane's key) of piece cut by the first plane, most reflex
    edges first, not cut along already (a cut along a plane holding other faces can
    leave a flat flap there; its edges look reflex) that leaves something on both."""
    normals, offsets, through = planes
    for k in np.argsort(-through, kind="stable"):
        key = _plane_key(normals[k], offsets[k] / size)
        if key in used:
            continue
        # facing the face's inside: faces in the plane facing the same way leave no flap
        above, below = piece.split_by_plane((-normals[k]).tolist(), -float(offsets[k]))
        if not (above.is_empty() or below.is_empty()):
            return (above, below), key
        used = used | {key}
    return None, None


def convex_pieces(man, cap: int = MAX_PIECES):
    """Convex solids whose union is `man` (they meet only on their cut faces), found by
    cutting along the face plane through the most reflex edges, recursively; None when
    that would take more than `cap` pieces (or cuts) or the mesh is not cut cleanly."""
    size = _size(man) or 1.0
    parts = _components(man)
    if parts is None:
        return None
    done, todo = [], [(q, frozenset()) for q in parts]
    cuts = 0
    while todo:
        if len(done) + len(todo) > cap or cuts > 2 * cap:
            return None
        piece, used = todo.pop()
        planes = reflex_planes(piece, most=8 * cap)
        if planes is None:
            return None
        sides, key = None, None
        if len(planes[1]):
            sides, key = _cut(piece, planes, used, size)
            cuts += 1
        if sides is None:        # no reflex edge, or none that a plane cuts through
            if piece.genus() != 0 or not equals_hull(piece):
                return None
            done.append(piece)
            continue
        used = used | {key}
        for side in sides:
            parts = _components(side)
            if parts is None:
                return None
            todo += [(q, used) for q in parts]
    return done


def _vertices(man):
    return np.asarray(man.to_mesh64().vert_properties, dtype=np.float64)[:, :3]


def minkowski_sum(a, b, cap: int = MAX_PIECES):
    """A (+) B, exactly: the checked hull of the vertex sums when both are convex;
    manifold3d's own sum when the pieces would exceed `cap`; otherwise the union of the
    hulls of the pairwise vertex sums of their convex pieces."""
    a_convex, b_convex = is_convex(a), is_convex(b)
    if a_convex and b_convex:
        return hull_of_sum(_vertices(a), _vertices(b))
    a_convex = a_convex and equals_hull(a)
    b_convex = b_convex and equals_hull(b)
    pieces_a = [a] if a_convex else convex_pieces(a, cap)
    if pieces_a is None:
        return a.minkowski_sum(b)
    pieces_b = [b] if b_convex else convex_pieces(b, max(1, cap // len(pieces_a)))
    if pieces_b is None or len(pieces_a) * len(pieces_b) > cap:
        return a.minkowski_sum(b)
    return sum_of_pieces(pieces_a, pieces_b)


def sum_of_pieces(pieces_a: list, pieces_b: list):
    """The union of the hulls of the pairwise vertex sums of convex pieces."""
    verts_b = [_vertices(q) for q in pieces_b]
    hulls = [hull_of_sum(_vertices(qa), vb) for qa in pieces_a for vb in verts_b]
    return m3d.Manifold.batch_boolean(hulls, m3d.OpType.Add)


def hull_of_sum(va, vb):
    """The convex hull of the points a + b. manifold3d's hull can come out wrong on
    large coplanar clusters (elalish/manifold#1785: a face turned inwards, or too
    small), so a hull that leaves a point outside a face's plane is made again from the
    points in other orders; the one that leaves the least outside is kept."""
    pts = (va[:, None, :] + vb[None, :, :]).reshape(-1, 3)
    best, least = None, np.inf
    for attempt in (lambda: pts, lambda: np.unique(pts, axis=0), lambda: pts[::-1]):
        hull = m3d.Manifold.hull_points(attempt())
        out = _outside(hull, va, vb)
        if out <= FLAT_REL:
            return hull
        if out < least:
            best, least = hull, out
    return best


def _outside(hull, va, vb) -> float:
    """How far (over the hull's size) the farthest a + b lies outside a face plane of
    the hull (the support of the sum in a direction is the sum of the supports)."""
    verts, tris = _mesh(hull)
    if len(tris) == 0:
        return np.inf
    p = verts[tris]
    normals = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    length = np.linalg.norm(normals, axis=1)
    keep = length > 0
    normals = normals[keep] / length[keep, None]
    reach = support(va, normals) + support(vb, normals)
    rise = reach - np.einsum("ij,ij->i", normals, p[keep, 0])
    return float(rise.max()) / (float(np.ptp(verts, axis=0).max()) or 1.0)


def support(points, directions, block: int = 1 << 18):
    """max over `points` of p . d, for each of `directions`: a block of directions at a
    time, at most `block` products in memory (a fine sphere's 4,000 points against a
    hull's 9,000 faces would otherwise make a 300 MB table, slow to fault in)."""
    step = max(1, block // max(len(points), 1))
    out = np.empty(len(directions))
    for i in range(0, len(directions), step):
        out[i:i + step] = (points @ directions[i:i + step].T).max(axis=0)
    return out
