"""POV-Ray SDL of the sweeps (a mixin of PovGenerator): prism, lathe and sor as POV-Ray's
own objects with their splines; linear_extrude as a prism and rotate_extrude as lathes
where POV-Ray has the object. The rest (a twisted or scaled linear_extrude, a partial
rotate_extrude or one of a profile with holes) becomes mesh2 in gencompile.lowering, as
`NATIVE_IF` says.

A linear_extrude's or rotate_extrude's profile is evaluated to polygons by manifold3d
(circles at the tessellation of `options["quality"]`, by default the mesh targets'
default), so only scenes with such a sweep import it.
"""
from __future__ import annotations

import numpy as np

from gencompile.diagnostics import BackendError

# POV-Ray's prism and lathe stand along y with points in x-z (prism) or r-y (lathe); the
# profile's frame has its sweep axis z: this matrix swaps y and z.
SWAP_YZ = "matrix <1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0>"
_PER_LINE = 4


def _quality(options):
    from gencompile.mesh import Quality
    return options.get("quality") or Quality()


def _polygons(n, options):
    from gencompile.mesh.sweeps import profile_polygons
    return profile_polygons(n.profile, _quality(options))


def _revolve_polygons(n, options):
    """The rotate_extrude's profile contours on the +x side (the axis check applied)."""
    from gencompile.mesh import builders, sweeps
    ctx = builders.Context(_quality(options), lambda *a, **k: None, n)
    cs = sweeps.checked_revolve_profile(sweeps.section(n.profile, ctx), ctx)
    return [np.asarray(p, dtype=float) for p in cs.to_polygons()]


def _linear_extrude_native(n, options) -> bool:
    return float(n.twist) == 0 and bool(np.all(np.asarray(n.scale) == 1))


def _rotate_extrude_native(n, options) -> bool:
    from gencompile.mesh.sweeps import signed_area
    return abs(float(n.angle)) == 360 and all(signed_area(c) > 0 for c in _revolve_polygons(n, options))


# kind -> predicate(node, options): POV-Ray writes the node natively when it is true
NATIVE_IF = {"linear_extrude": _linear_extrude_native, "rotate_extrude": _rotate_extrude_native}


class SweepsSDL:
    """node_<kind> handlers of the sweeps, mixed into PovGenerator."""

    def vec2_list(self, pts) -> list:
        """2D points as SDL vectors; per-instance points (inside instances()) as holes."""
        a = np.asarray(pts, dtype=float)
        if self.cols is not None and a.ndim == 3:
            out = []
            for j in range(a.shape[1]):
                self.cols.extend((a[:, j, 0], a[:, j, 1]))
                out.append(f"<{self.HOLE}, {self.HOLE}>")
            return out
        from gencompile.backends.pov import num
        return [f"<{num(x)}, {num(y)}>" for x, y in a]

    def _point_lines(self, items, depth):
        for k in range(0, len(items), _PER_LINE):
            last = k + _PER_LINE >= len(items)
            self.line(", ".join(items[k:k + _PER_LINE]) + ("" if last else ","), depth)

    def _spline_object(self, keyword, head_args, points, n, depth, head, tail=()):
        self._open(keyword, head, depth)
        items = self.vec2_list(points)
        self.line(f"{head_args}{len(items)},", depth + 1)
        self._point_lines(items, depth + 2)
        for t in tail:
            self.line(t, depth + 1)
        self.modifiers(n, depth + 1)
        self.line("}", depth)

    def node_prism(self, n, depth, parent, head):
        args = (f"{n.sweep}_sweep {n.spline}_spline "
                f"{self.scalar(n.height1)}, {self.scalar(n.height2)}, ")
        self._spline_object("prism", args, n.points, n, depth, head, ["open"] if n.open else [])

    def node_lathe(self, n, depth, parent, head):
        self._spline_object("lathe", f"{n.spline}_spline ", n.points, n, depth, head)

    def node_sor(self, n, depth, parent, head):
        self._spline_object("sor", "", n.points, n, depth, head, ["open"] if n.open else [])

    def node_linear_extrude(self, n, depth, parent, head):
        """An untwisted, unscaled linear_extrude: a prism of the profile's polygons."""
        polys = _polygons(n, self.options)
        h = float(n.height)
        lo, hi = (-h / 2, h / 2) if n.center else (0.0, h)
        if not polys:
            raise BackendError("the profile of this linear_extrude is empty", n.span)
        from gencompile.backends.pov import num
        self._open("prism", head, depth)
        self.line("// linear_extrude of the profile's polygons, along z", depth + 1)
        total = sum(len(p) + 1 for p in polys)
        self.line(f"linear_sweep linear_spline {num(lo)}, {num(hi)}, {total},", depth + 1)
        items = [it for p in polys for it in self.vec2_list(np.vstack([p, p[:1]]))]
        self._point_lines(items, depth + 2)
        self.line(SWAP_YZ, depth + 1)
        self.modifiers(n, depth + 1)
        self.line("}", depth)

    def node_rotate_extrude(self, n, depth, parent, head):
        """A full rotate_extrude of outlines without holes: one lathe per outline."""
        polys = _revolve_polygons(n, self.options)
        if not polys:
            raise BackendError("the profile of this rotate_extrude is empty", n.span)
        several = len(polys) > 1
        if several:
            self._open("union", head, depth)
        inner = depth + 1 if several else depth
        for p in polys:
            self._open("lathe", None if several else head, inner)
            items = self.vec2_list(np.vstack([p, p[:1]]))
            self.line(f"linear_spline {len(items)},", inner + 1)
            self._point_lines(items, inner + 2)
            self.line(SWAP_YZ, inner + 1)
            if not several:
                self.modifiers(n, inner + 1)
            self.line("}", inner)
        if several:
            self.modifiers(n, depth + 1)
            self.line("}", depth)
