"""The base of every IR object node (kept apart so that `kinds` can build on it)."""
from __future__ import annotations

from dataclasses import field

from .diagnostics import Span
from .lazy_classes import record


@record(eq=False)
class Node:
    """What every object has: its source span, material, transforms and flags."""

    span: Span
    material: object = None               # ir.Material | None
    transforms: list = field(default_factory=list)
    hollow: bool = False
    no_shadow: bool = False
    photons: dict | None = None           # per-object photons: target, refraction, ...
    name: str | None = None
    clipped_by: list | None = None        # objects whose common inside keeps this one's
    bounded_by: list | None = None        # objects that bound it (POV-Ray: a speed hint)
    tessellation: tuple | None = None     # (segments, fa, fs): gencompile.tessellation
