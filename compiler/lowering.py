"""IR-to-IR passes, chosen by what a backend declares it supports (`SUPPORTS` in its
module): a backend gets a scene it can write entirely.

- `finite`: for mesh backends. What has no finite mesh is decided here, once: a kind
  with `no_mesh` is left out with a warning, except a half-space (a plane) as a direct
  member of an intersection or difference, where it trims the others; an intersection
  of half-spaces only, or a difference that starts with one, is infinite and left out.
- `camera`: a camera type the backend lacks becomes the nearest perspective camera,
  with a warning (glTF has no fisheye).
"""
from __future__ import annotations

from dataclasses import replace

from . import ir, kinds

FISHEYE_MAX_ANGLE = 150.0   # the widest perspective that still looks like the fisheye


def lower(scene: ir.Scene, supports: dict, result) -> ir.Scene:
    """The passes `supports` calls for, in order; warnings go to `result.warn`."""
    if supports.get("finite_only"):
        scene = finite(scene, result.warn)
    cameras = supports.get("cameras")
    if cameras is not None and scene.camera.kind not in cameras:
        scene = replace(scene, camera=perspective_camera(scene.camera, result.warn))
    return scene


def finite(scene: ir.Scene, warn) -> ir.Scene:
    """The scene without what has no finite mesh (the IR is copied, not changed)."""
    f = Finite(warn)
    objects = [o for o in map(f.object, scene.objects) if o is not None]
    definitions = [d for d in map(f.definition, scene.definitions) if d is not None]
    return replace(scene, objects=objects, definitions=definitions)


class Finite:
    """The `finite` pass, object by object (mesh evaluation runs it on what it selects)."""

    def __init__(self, warn):
        self.warn = warn
        self._defs: dict = {}

    def object(self, n):
        """A top-level object without what has no finite mesh, or None."""
        return self._node(n, False)

    def definition(self, d: ir.Definition):
        if d.name not in self._defs:
            body = self._node(d.body, False)
            self._defs[d.name] = None if body is None else replace(d, body=body)
        return self._defs[d.name]

    def _node(self, n, trims: bool):
        """n lowered, or None; `trims`: n is a direct member of intersection/difference."""
        if isinstance(n, ir.CSG):
            return self._csg(n)
        if isinstance(n, ir.InstanceSet):
            t = self._node(n.template, False)
            return None if t is None else replace(n, template=t)
        if isinstance(n, ir.Use):
            d = self.definition(n.definition)
            return None if d is None else replace(n, definition=d)
        kind = kinds.of(n)
        if kind is not None and kind.no_mesh is not None:
            if trims and kind.half_space:
                return n
            self.warn(f"{kind.no_mesh}; it is left out", n.span)
            return None
        return n

    def _csg(self, n: ir.CSG):
        inner = n.op in ("intersection", "difference")
        kept = [self._node(c, inner) for c in n.children]
        children = [c for c in kept if c is not None]
        if not inner:
            return replace(n, children=children) if children else None
        if n.op == "intersection" and all(map(_is_half_space, children)):
            if children:
                self.warn("an intersection of planes only is infinite; it is left out", n.span)
            return None
        if n.op == "difference" and (not kept or kept[0] is None or _is_half_space(kept[0])):
            if kept and kept[0] is not None:
                self.warn("a difference that starts with an infinite plane is infinite; "
                          "it is left out", n.span)
            return None
        return replace(n, children=children)


def _is_half_space(n) -> bool:
    kind = kinds.of(n)
    return kind is not None and kind.half_space


def perspective_camera(c: ir.Camera, warn) -> ir.Camera:
    """The nearest perspective camera to `c` (fisheye: its angle, at most 150 degrees)."""
    if c.kind == "fisheye":
        angle = min(c.angle if c.angle is not None else 180.0, FISHEYE_MAX_ANGLE)
        warn(f"glTF has no fisheye camera: written as the nearest perspective camera "
             f"({angle:g} degrees across)", c.span)
        return replace(c, kind="perspective", angle=angle)
    warn(f"the {c.kind} camera is written as a perspective one", c.span)
    return replace(c, kind="perspective")
