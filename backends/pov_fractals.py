"""SDL of POV-Ray's julia_fractal (mixed into PovGenerator)."""
from __future__ import annotations

import numpy as np


class FractalsSDL:
    """node_julia_fractal."""

    def vec4(self, a) -> str:
        from gencompile.backends.pov import num
        a = np.asarray(a, dtype=float)
        return "<" + ", ".join(num(a[k]) for k in range(4)) + ">"

    def node_julia_fractal(self, n, depth, parent, head):
        from gencompile.backends.pov import num
        d = depth + 1
        self._open("julia_fractal", head, depth)
        self.line(self.vec4(n.parameter), d)
        self.line(f"{n.algebra} {n.function}", d)
        self.line(f"max_iteration {int(n.max_iteration)}", d)
        self.line(f"precision {num(n.precision)}", d)
        self.line(f"slice {self.vec4(n.slice)}, {num(n.distance)}", d)
        self.modifiers(n, d)
        self.line("}", depth)
