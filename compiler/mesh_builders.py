"""One mesh builder per kind: a kind's values (one instance) -> a manifold3d Manifold in
the kind's own frame (before the node's transforms).

A kind without a builder declares why it has no finite mesh (`Kind.no_mesh`); the
lowering pass (gencompile.lowering) leaves such nodes out before meshing.
"""
from __future__ import annotations

import numpy as np

from .diagnostics import BackendError

try:
    import manifold3d as m3d
except ImportError:  # only the mesh targets need it; gencompile.mesh reports it
    m3d = None

BUILDERS: dict = {}


def builder(kind: str):
    """Register the decorated function as the mesh builder of `kind`."""
    def register(fn):
        BUILDERS[kind] = fn
        return fn
    return register


class Context:
    """What a builder may use: the tessellation, warnings and the node (for its span)."""

    def __init__(self, quality, warn, node):
        self.quality, self.warn, self.node = quality, warn, node

    def fail(self, message: str):
        raise BackendError(message, self.node.span)


def affine(m: np.ndarray):
    """A 4x4 matrix as manifold3d's 3x4."""
    return np.ascontiguousarray(m[:3, :4], dtype=np.float64)


def frame_to(direction: np.ndarray) -> np.ndarray:
    """A rotation taking +z to the unit vector `direction`."""
    d = direction / np.linalg.norm(direction)
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(z, d))
    if c > 1 - 1e-12:
        return np.eye(3)
    if c < -1 + 1e-12:
        return np.diag([1.0, -1.0, -1.0])
    axis = np.cross(z, d)
    s = np.linalg.norm(axis)
    k = axis / s
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * K + (1 - c) * (K @ K)


@builder("sphere")
def sphere(v, ctx: Context):
    r = float(v["radius"])
    return m3d.Manifold.sphere(r, ctx.quality.circle(r)).translate(tuple(v["center"]))


@builder("box")
def box(v, ctx: Context):
    a, b = v["corner1"], v["corner2"]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    if np.any(hi - lo <= 0):
        ctx.fail("a box with no volume has no mesh")
    return m3d.Manifold.cube(tuple(hi - lo)).translate(tuple(lo))


def _frustum(base, cap, r0, r1, is_open, ctx: Context):
    if is_open:
        ctx.warn("an open cylinder or cone is meshed closed (a mesh must be a solid)",
                 ctx.node.span)
    axis = cap - base
    length = float(np.linalg.norm(axis))
    c = m3d.Manifold.cylinder(length, r0, r1, ctx.quality.circle(max(r0, r1)))
    m = np.eye(4)
    m[:3, :3] = frame_to(axis)
    m[:3, 3] = base
    return c.transform(affine(m))


@builder("cylinder")
def cylinder(v, ctx: Context):
    r = float(v["radius"])
    return _frustum(v["base"], v["cap"], r, r, v["open"], ctx)


@builder("cone")
def cone(v, ctx: Context):
    return _frustum(v["base"], v["cap"], float(v["base_radius"]), float(v["cap_radius"]),
                    v["open"], ctx)


@builder("torus")
def torus(v, ctx: Context):
    major, minor = float(v["major"]), float(v["minor"])
    if minor >= major:
        ctx.fail("a torus whose minor radius reaches its axis has no manifold mesh")
    q = ctx.quality
    section = m3d.CrossSection.circle(minor, q.circle(minor)).translate((major, 0))
    t = m3d.Manifold.revolve(section, q.circle(major + minor))
    m = np.eye(4)
    m[:3, :3] = [[1, 0, 0], [0, 0, 1], [0, -1, 0]]  # revolve's axis z -> POV's y
    return t.transform(affine(m))
