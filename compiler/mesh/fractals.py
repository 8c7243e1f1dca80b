"""The julia_fractal's builder: the level set of its escape field (gencompile.julia)
over POV-Ray's bounding sphere, on the implicit surfaces' grid (mesh/implicit.py)."""
from __future__ import annotations

import numpy as np

from .builders import Context, builder
from .implicit import level_set


@builder("julia_fractal")
def julia_fractal(v, ctx: Context):
    from ..julia import bounds, escape_field

    radius, _ = bounds(v["algebra"], v["parameter"])
    lo, hi = np.full(3, -radius * 1.01), np.full(3, radius * 1.01)
    # clipped: the field's huge values deep inside would pull the linear interpolation
    # of the surface between two samples towards the inside one
    return level_set(lambda p: np.clip(escape_field(p, v), -1.0, 1.0), lo, hi, ctx)
