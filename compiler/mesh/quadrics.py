"""Quadrics on mesh targets: a quadric is mostly infinite, so it is built only inside a
finite box, as a manifold3d level set (gencompile.mesh.implicit's grid): inside an
intersection, the box of its finite members, or, with none, where the quadrics' own
terms bound each other (shapes.inc's Cylinder_X ∩ Cylinder_Y); in a difference, the
box of what it is cut from.

A quadric is the 4x4 symmetric matrix Q with inside pᵀQp < 0 (p = (x, y, z, 1)); a
transform M makes it M⁻ᵀ Q M⁻¹. Its box along an axis is finite when its quadratic
part A is positive semidefinite and the axis is orthogonal to A's null space: then the
inside is an ellipsoidal cylinder around c = -A⁺b, reaching c ± sqrt(k A⁺ᵢᵢ),
k = bᵀA⁺b - J.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import ir, kinds
from .builders import Context, builder
from .implicit import level_set


def resolved(n):
    """A half-space member (a plane or a quadric, maybe through definition uses) as its
    kind's node with the uses' transforms after its own, or None for any other node."""
    outer = []
    while isinstance(n, ir.Use):
        outer = list(n.transforms) + outer
        n = n.definition.body
    kind = kinds.of(n)
    if kind is None or not kind.half_space:
        return None
    return replace(n, transforms=list(n.transforms) + outer) if outer else n


def matrix(n, node_matrix, i=None) -> np.ndarray:
    """The quadric node's Q (instance i if batched) in its parent's frame."""
    def f(a, base):
        a = np.asarray(a, dtype=float)
        return a[i] if a.ndim > base else a
    q = coefficients(f(n.squares, 1), f(n.products, 1), f(n.linear, 1), f(n.constant, 0))
    if n.transforms:
        inv = np.linalg.inv(node_matrix(n, i))
        q = inv.T @ q @ inv
    return q


def coefficients(squares, products, linear, constant) -> np.ndarray:
    """Q of A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J."""
    (a, b, c), (d, e, g), lin = squares, products, linear
    return np.array([[a, d / 2, e / 2, lin[0] / 2],
                     [d / 2, b, g / 2, lin[1] / 2],
                     [e / 2, g / 2, c, lin[2] / 2],
                     [lin[0] / 2, lin[1] / 2, lin[2] / 2, float(constant)]], dtype=float)


def bounds(q: np.ndarray):
    """(lo, hi) of the inside of Q, ±inf along the axes where it is unbounded."""
    lo, hi = np.full(3, -np.inf), np.full(3, np.inf)
    a, b, j = q[:3, :3], q[:3, 3], q[3, 3]
    w, v = np.linalg.eigh(a)
    scale = max(float(np.max(np.abs(w))), 1e-300)
    if np.any(w < -1e-9 * scale):            # a hyperboloid, a cone, an outside
        return lo, hi
    null = v[:, np.abs(w) <= 1e-9 * scale]
    pinv = np.linalg.pinv(a, rcond=1e-9)
    if null.size and np.any(np.abs(null.T @ b) > 1e-9 * max(1.0, float(np.abs(b).max()))):
        return lo, hi                         # a paraboloid: open along its axis
    centre = -pinv @ b
    k = float(b @ pinv @ b - j)
    if k <= 0:                                # empty (or a point, a line)
        return centre, centre
    for axis in range(3):
        if null.size and np.any(np.abs(null[axis]) > 1e-9):
            continue
        r = float(np.sqrt(k * max(pinv[axis, axis], 0.0)))
        lo[axis], hi[axis] = centre[axis] - r, centre[axis] + r
    return lo, hi


def solid(q: np.ndarray, lo, hi, ctx: Context):
    """The inside of Q within the box lo..hi (a closed solid: the box closes it)."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    pad = (hi - lo) * 1e-2 + 1e-9      # the box reaches past what the solid cuts
    lo, hi = lo - pad, hi + pad

    def field(p):        # > 0 inside: inside the quadric and inside the box
        h = np.concatenate([p, np.ones((len(p), 1))], axis=1)
        grad = 2 * h @ q[:, :3]            # ∇(pᵀQp): q over it is about the distance
        norm = np.maximum(np.linalg.norm(grad, axis=1), 1e-12)
        value = -np.einsum("ni,ij,nj->n", h, q, h) / norm
        box = np.minimum(p - lo, hi - p).min(axis=1)
        return np.minimum(value, box)
    return level_set(field, lo - pad, hi + pad, ctx)   # the grid reaches past the box


def box_of(man):
    """A Manifold's bounding box as (lo, hi)."""
    bb = np.asarray(man.bounding_box(), dtype=float)
    return bb[:3], bb[3:]


@builder("quadric")
def quadric(v, ctx: Context):
    """A quadric alone: within its own bounds and those of its clipped_by / bounded_by
    solids (in its own frame); an error where that leaves it unbounded."""
    q = coefficients(*(np.asarray(v[k], dtype=float) for k in ("squares", "products",
                                                               "linear", "constant")))
    lo, hi = bounds(q)
    for o in (ctx.node.clipped_by or []) + (ctx.node.bounded_by or []):
        if resolved(o) is None:
            s = ctx.solid(o)
            if s is not None and not s.is_empty():
                a, b = box_of(s)
                lo, hi = np.maximum(lo, a), np.minimum(hi, b)
    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        ctx.fail("this quadric is unbounded, so it has no finite mesh: put it in an "
                 "intersection or difference with a finite member, or clip it "
                 "(clipped_by a box, say)")
    if np.any(hi <= lo):
        from .builders import m3d
        return m3d.Manifold()
    return solid(q, lo, hi, ctx)
