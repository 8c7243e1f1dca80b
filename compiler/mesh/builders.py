"""The mesh builder registry: one builder per kind, a kind's values (one instance) -> a
manifold3d Manifold in the kind's own frame (before the node's transforms).

Builders live in one module per family of kinds, listed in `FAMILIES` (primitives;
sweeps and 2D, text, imported meshes, implicit surfaces as they are added), and register
themselves with `@builder("kind")`.

A kind without a builder declares why it has no finite mesh (`Kind.no_mesh`); the
lowering pass (gencompile.lowering) leaves such nodes out before meshing.
"""
from __future__ import annotations

import numpy as np

from ..diagnostics import BackendError

try:
    import manifold3d as m3d
except ImportError:  # only the mesh targets need it; gencompile.mesh reports it
    m3d = None

BUILDERS: dict = {}
FAMILIES = ("primitives", "ops", "implicit", "sweeps", "data", "quadrics", "surfaces",
            "fractals", "scad_surface")
_loaded: list = []


def all_builders() -> dict:
    """kind name -> builder, with every family module imported (they register on import)."""
    if not _loaded:
        import importlib

        for family in FAMILIES:
            importlib.import_module(f"{__package__}.{family}")
        _loaded.append(True)
    return BUILDERS


def builder(kind: str):
    """Register the decorated function as the mesh builder of `kind`."""
    def register(fn):
        BUILDERS[kind] = fn
        return fn
    return register


def kind_name(node) -> str | None:
    """The kind of a node without children (`sphere`, `linear_extrude`, ...), else None
    (CSG, Use, InstanceSet); read off its class, so no other IR class is made."""
    kind = getattr(type(node), "KIND", None)
    return None if kind is None else kind.name


class Context:
    """What a builder may use: the tessellation, warnings, the node (for its span) and,
    for kinds with child objects, `solid(child)` (the child as a Manifold, or None)."""

    def __init__(self, quality, warn, node, evaluator=None):
        # the node's own segments, fa, fs (gencompile.tessellation) over `quality`
        self.quality, self.warn, self.node = quality.for_node(node), warn, node
        self.evaluator = evaluator

    def solid(self, child):
        self.evaluator.solid_needed += 1
        try:
            return self.evaluator.solid(child)
        finally:
            self.evaluator.solid_needed -= 1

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


