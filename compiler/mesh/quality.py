"""Tessellation options: how many segments a circle of a mesh gets."""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass


MAX_FUSE = 0.1          # --fuse-contacts: at most 10% of a part's size
MAX_SEGMENTS = 1024     # per full circle: a sphere of 1024 segments is ~1M triangles


@dataclass(frozen=True)
class Quality:
    """Tessellation: `segments` per full circle, or OpenSCAD-style angle and edge size.

    With `segments` unset, a circle of radius r gets max(min(360/fa, 2*pi*r/fs), 8)
    segments, rounded up to a multiple of 4 (so spheres stay symmetric). Below an object
    with its own segments, fa or fs (`for_node`), OpenSCAD's count instead
    (gencompile.tessellation).
    """

    segments: int | None = None
    fa: float = 12.0          # degrees per segment at most
    fs: float = 0.0           # segment length at most, in scene units (0: off)
    min_segments: int = 8
    fuse_contacts: float = 0.0  # each union member grows by this fraction of its size
    openscad_spheres: bool = False  # spheres as OpenSCAD's polyhedra (mesh/primitives.py)
    openscad_count: bool = False    # OpenSCAD's segment count (an object's own options)

    def __post_init__(self):
        from ..diagnostics import GenCompileError
        if self.segments is not None and not 3 <= self.segments <= MAX_SEGMENTS:
            raise GenCompileError(f"--segments must be between 3 and {MAX_SEGMENTS}, not "
                                  f"{self.segments}")
        if not (math.isfinite(self.fa) and 360 / MAX_SEGMENTS <= self.fa <= 360):
            raise GenCompileError(f"--fa must be between {360 / MAX_SEGMENTS:g} and 360 "
                                  f"degrees (at most {MAX_SEGMENTS} segments), not {self.fa:g}")
        if not (math.isfinite(self.fuse_contacts) and 0 <= self.fuse_contacts <= MAX_FUSE):
            raise GenCompileError(f"--fuse-contacts must be between 0 and {MAX_FUSE:g} (a "
                                  f"fraction of each part's size), not {self.fuse_contacts:g}")
        if not (math.isfinite(self.fs) and self.fs >= 0):
            raise GenCompileError(f"--fs must be 0 (off) or a positive length, not {self.fs:g}")

    def for_node(self, node) -> "Quality":
        """The tessellation of `node`: its own (inherited) segments, fa, fs over these."""
        own = getattr(node, "tessellation", None)
        if own is None:
            return self
        segments, fa, fs = own
        return _with_options(self, self.segments if segments is None else (segments or None),
                             self.fa if fa is None else fa, self.fs if fs is None else fs)

    def circle(self, radius: float) -> int:
        if self.segments:
            return max(3, int(self.segments))
        if self.openscad_count:     # OpenSCAD's get_fragments_from_r
            if radius < 1e-8:
                return 3
            n = 360.0 / self.fa
            if self.fs > 0:
                n = min(n, 2 * math.pi * radius / self.fs)
            return int(math.ceil(max(n, 5.0)))
        n = 360.0 / self.fa
        if self.fs > 0:
            n = min(n, 2 * math.pi * radius / self.fs)
        n = max(n, self.min_segments)
        return int(math.ceil(n / 4) * 4)


@functools.lru_cache(maxsize=256)
def _with_options(q: Quality, segments, fa, fs) -> Quality:
    from dataclasses import replace
    return replace(q, segments=segments, fa=fa, fs=fs, openscad_count=True)
