"""Transforms that compose to nothing or to infinity are refused at the user's line.

Each transform alone is finite and not flat (expansion checks that), but a chain of
them is another matter: a recursion that scales by 1e-30 at every level composes to a
matrix whose entries underflow to zero (POV-Ray's inverse becomes infinite; a mesh has
no volume; the glTF exporter cannot invert it), and scales or translations that grow
at every level overflow to infinity (NaN where an infinity meets a zero). This module
follows every path from an object down to its primitives, through definitions (each
body once) and instance sets (all instances at once), with bounds in logarithms:

- the smallest factor by which the chain can shrink a length (the product of each
  step's smallest singular value) must stay at or above 1e-300,
- the largest factor (the product of the largest ones) at or below 1e300,
- and the coordinates it reaches (from each primitive's own numbers) must stay finite.

The error names the transform at which the composed chain first leaves those bounds.
"""
from __future__ import annotations

import math

import numpy as np

from . import ir
from .diagnostics import ExpandError

LOG_MIN_SCALE = math.log(1e-300)
LOG_MAX_SCALE = math.log(1e300)
LOG_MAX_COORDINATE = math.log(np.finfo(float).max)


def check_scene_transforms(scene: ir.Scene, span_of) -> None:
    """Raise ExpandError where a composed chain of transforms underflows or overflows;
    `span_of(path)`: the Span of a document path (where a transform was written)."""
    bounds = _Bounds(span_of)
    for obj in scene.objects:
        if obj.transforms or not _is_leaf(obj):
            bounds.of(obj)


def _is_leaf(node) -> bool:
    return not isinstance(node, (ir.CSG, ir.Use, ir.InstanceSet))


class _Bounds:
    def __init__(self, span_of):
        self.span_of = span_of
        self.bodies: dict = {}   # id(definition) -> the body's bounds

    def of(self, node) -> tuple:
        """(log smallest scale, log largest scale, log largest coordinate) of the paths
        from `node` (its own transforms applied) down to its primitives."""
        if isinstance(node, ir.CSG):
            parts = [self.of(c) for c in node.children]
            inner = (min(p[0] for p in parts), max(p[1] for p in parts),
                     max(p[2] for p in parts)) if parts else (0.0, 0.0, -math.inf)
        elif isinstance(node, ir.Use):
            key = id(node.definition)
            if key not in self.bodies:
                self.bodies[key] = self.of(node.definition.body)
            inner = self.bodies[key]
        elif isinstance(node, ir.InstanceSet) and node.literal is not None:
            try:
                inner = self.of(node.template)
            except ExpandError:           # reported at the member that holds it
                from .lowering import member
                for i in range(node.count):
                    self.of(member(node, i))
                raise
        elif isinstance(node, ir.InstanceSet):
            inner = self.of(node.template)
        else:
            inner = (0.0, 0.0, _log_extent(node))
        return _through(node.transforms, inner, node, self.span_of) if node.transforms \
            else inner


def _through(transforms, inner, node, span_of) -> tuple:
    low, high, coord = inner
    for t in transforms:
        t_low, t_high, t_shift = _factors(t)
        low, high = low + t_low, high + t_high
        coord = _log_add(coord + t_high, t_shift)
        if low < LOG_MIN_SCALE or high > LOG_MAX_SCALE or coord > LOG_MAX_COORDINATE:
            span = span_of(t.path) if t.path is not None else node.span
        if low < LOG_MIN_SCALE:
            raise ExpandError("transform is singular (scale underflows): with the transforms "
                              "it applies to, it shrinks lengths by a factor under 1e-300",
                              span)
        if high > LOG_MAX_SCALE:
            raise ExpandError("transform overflows: with the transforms it applies to, it "
                              "scales lengths by a factor over 1e300", span)
        if coord > LOG_MAX_COORDINATE:
            raise ExpandError("transform overflows: with the transforms it applies to, it "
                              "places points beyond the largest number (about 1.8e308)", span)
    return low, high, coord


def _factors(t: ir.Transform) -> tuple:
    """(log smallest singular value, log largest, log largest translation) of one
    transform, over all its instances when batched."""
    v = t.value
    if t.op == "rotate":
        return 0.0, 0.0, -math.inf
    if t.op != "matrix" and v.ndim == 1:       # one vector: plain floats are faster
        x, y, z = v.tolist()
        x, y, z = abs(x), abs(y), abs(z)
        if t.op == "translate":
            return 0.0, 0.0, _log(math.hypot(x, y, z))
        return _log(min(x, y, z)), _log(max(x, y, z)), -math.inf
    v = np.asarray(v, dtype=float)
    if t.op == "translate":
        return 0.0, 0.0, _log(np.max(_norms(v.reshape(-1, 3))))
    if t.op == "scale":
        a = np.abs(v.reshape(-1, 3))
        return _log(a.min()), _log(a.max()), -math.inf
    m = v.reshape(-1, 4, 3)
    sv = np.linalg.svd(m[:, :3, :] / _scale_of(m), compute_uv=False) * _scale_of(m)[:, 0]
    return (_log(sv[:, -1].min()), _log(sv[:, 0].max()), _log(np.max(_norms(m[:, 3, :]))))


def _scale_of(m):
    """Each matrix's largest entry (>0), to take singular values without overflow."""
    return np.maximum(np.abs(m[:, :3, :]).max(axis=(1, 2)), 1e-300)[:, None, None]


def _norms(rows):
    """Euclidean norms of rows, without overflow for entries near the largest float."""
    big = np.maximum(np.abs(rows).max(axis=1), 1e-300)
    return np.linalg.norm(rows / big[:, None], axis=1) * big


def _log_add(a: float, b: float) -> float:
    """log(exp(a) + exp(b)), without overflow."""
    if a < b:
        a, b = b, a
    return a if b == -math.inf else a + math.log1p(math.exp(b - a))


def _log(x) -> float:
    x = float(x)
    return math.log(x) if x > 0 else -math.inf


def _largest(value) -> float:
    if value.ndim == 0:
        return abs(value.item())
    if value.ndim == 1 and value.size <= 4:
        return max(map(abs, value.tolist()), default=0.0)
    return float(np.max(np.abs(value))) if value.size else 0.0


# by IR class name: the kinds' classes are made at their first use
_NUMBERS = {"Sphere": ("center", "radius"), "Box": ("corner1", "corner2"),
            "Cylinder": ("base", "cap", "radius"),
            "Cone": ("base", "cap", "base_radius", "cap_radius"),
            "Torus": ("major", "minor"), "Plane": ("distance",)}


def _log_extent(node) -> float:
    """log of the largest magnitude among a primitive's own numbers (centre, radius,
    corners ...): a bound on its coordinates before its transforms."""
    fields = _NUMBERS.get(type(node).__name__)
    if fields is not None:
        return _log(max([_largest(np.asarray(getattr(node, f))) for f in fields]))
    largest = 0.0
    for name, value in vars(node).items():
        if name in ("transforms", "span", "material") or isinstance(value, (bool, str)):
            continue
        if isinstance(value, (int, float)):
            largest = max(largest, abs(float(value)))
        elif isinstance(value, np.ndarray) and value.dtype.kind in "fi" and value.size:
            largest = max(largest, float(np.max(np.abs(value))))
    return _log(largest)
