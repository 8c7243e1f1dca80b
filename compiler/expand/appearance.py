"""Materials: library textures, scene materials, pigments, finishes and normals."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import ir
from .. import library
from .. import materials as lib
from ..diagnostics import ExpandError, did_you_mean
from ..expr import CONSTANTS
from .values import Env, Scope


class Appearance:
    """Material expansion (mixed into the Expander)."""

    def material(self, v, path, env) -> ir.Material:
        if isinstance(v, list):   # a colour: [r, g, b] (with filter and transmit)
            return ir.Material(pigment=ir.Pigment(color=self.color(v, path, env)))
        if isinstance(v, str):
            if v in self.mats_src:
                return self._scene_material(v, path, env)
            if v in library.textures():
                return self.library_material(v, path)
            if v in lib.TEXTURES:
                return self._library_material(v)
            if v in lib.COLORS or not v.isidentifier():
                return ir.Material(pigment=ir.Pigment(color=self.color(v, path, env)))
            if v in library.finishes():
                return ir.Material(finish=self._finish(v, path, env))
            known = list(self.mats_src) + list(library.textures()) + list(lib.TEXTURES) \
                + list(lib.COLORS)
            raise ExpandError(f"unknown material '{v}'{did_you_mean(v, known)}", self.span(path))
        base = v.get("base")
        if base is not None:
            if base in self.mats_src:
                m = self._scene_material(base, path + ("base",), env)
            elif base in library.textures():
                m = self.library_material(base, path + ("base",))
            elif base in lib.TEXTURES:
                m = self._library_material(base)
            else:
                known = list(self.mats_src) + list(library.textures()) + list(lib.TEXTURES)
                raise ExpandError(f"unknown base material '{base}'{did_you_mean(base, known)}",
                                  self.span(path + ("base",)))
            m = replace(m)          # a copy with every field; the parts below replace its own
        else:
            m = ir.Material()
        over = list(m.overrides)
        if "layers" in v or "pattern" in v or "texture_map" in v:
            self.texture_parts(m, v, path, env)
            return m
        if m.layers or m.texture_map:
            part = next((k for k in ("pigment", "finish", "normal") if k in v), None)
            if part is not None:
                raise ExpandError(f"'{base}' is a layered or texture_map material: it takes "
                                  f"no {part} on top", self.span(path + (part,), key=True))
        if "pigment" in v:
            m.pigment = self.pigment_of(v["pigment"], path + ("pigment",), env)
            over.append("pigment")
        if "finish" in v:
            m.finish = self._finish(v["finish"], path + ("finish",), env)
            over.append("finish")
            m.self_lit = bool(np.all(m.finish.ambient == 1) and np.all(m.finish.diffuse == 0))
        if "normal" in v:
            m.normal = self.normal_of(v["normal"], path + ("normal",), env)
            over.append("normal")
        if "interior" in v:
            m.interior = self._interior(v["interior"], path + ("interior",), env)
        if "sdl" in v:            # library data only: an interior, as SDL
            m.sdl_extra = tuple(v["sdl"])
        m.overrides = tuple(dict.fromkeys(over)) if m.library else ()
        return m

    def _scene_material(self, name, path, env):
        if name in self._mat_cache:
            return self._mat_cache[name]
        if name in self._mat_stack:
            raise ExpandError(f"material '{name}' is defined in terms of itself", self.span(path))
        self._mat_stack.append(name)
        m = self.material(self.mats_src[name], self.mat_origin.get(name, ()) + ("materials", name),
                          Env(Scope(dict(CONSTANTS))))
        self._mat_stack.pop()
        self._mat_cache[name] = m
        return m

    def library_material(self, name: str, path) -> ir.Material:
        """A texture of POV-Ray's include files, from the library data (compiler/library.py),
        expanded like a scene material; it keeps its name."""
        key = ("library", name)
        if key not in self._mat_cache:
            saved, self.in_library = getattr(self, "in_library", False), True
            try:
                m = self.material(library.textures()[name], path, Env(Scope(dict(CONSTANTS))))
            finally:
                self.in_library = saved
            _mark_library(m, name)
            self._mat_cache[key] = m
        return self._mat_cache[key]

    def _library_material(self, name) -> ir.Material:
        t = lib.TEXTURES[name]
        pig = ir.Pigment(color=ir.Color(np.array(t["color"], dtype=float)))
        if "pattern" in t:
            pig.pattern = t["pattern"]
            pig.turbulence = t.get("turbulence")
            pig.color_map = [(p, ir.Color(np.array(c, dtype=float))) for p, c in t["color_map"]]
        fin = t["finish"]
        finish = ir.Finish(library=fin, **lib.METAL_FINISHES[fin]) if isinstance(fin, str) \
            else ir.Finish(**fin)
        return ir.Material(library=name, pigment=pig, finish=finish,
                           self_lit=bool(t.get("self_lit")))


def _mark_library(m: ir.Material, name: str) -> None:
    """Mark a library material and every layer or map entry in it as the library's."""
    m.library = name
    for sub in m.layers + [e for _, e in m.texture_map]:
        _mark_library(sub, name)
