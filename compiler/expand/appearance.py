"""Materials: library textures, scene materials, pigments, finishes and normals."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import ir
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
            if v in lib.TEXTURES:
                return self._library_material(v)
            if v in lib.COLORS or not v.isidentifier():
                return ir.Material(pigment=ir.Pigment(color=self.color(v, path, env)))
            if v in lib.METAL_FINISHES:
                return ir.Material(finish=self._finish(v, path, env))
            known = list(self.mats_src) + list(lib.TEXTURES) + list(lib.COLORS)
            raise ExpandError(f"unknown material '{v}'{did_you_mean(v, known)}", self.span(path))
        base = v.get("base")
        if base is not None:
            if base in self.mats_src:
                m = self._scene_material(base, path + ("base",), env)
            elif base in lib.TEXTURES:
                m = self._library_material(base)
            else:
                known = list(self.mats_src) + list(lib.TEXTURES)
                raise ExpandError(f"unknown base material '{base}'{did_you_mean(base, known)}",
                                  self.span(path + ("base",)))
            m = replace(m)          # a copy with every field; the parts below replace its own
        else:
            m = ir.Material()
        over = list(m.overrides)
        if "layers" in v or "pattern" in v or "texture_map" in v:
            self.texture_parts(m, v, path, env)
            return m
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
        m.overrides = tuple(dict.fromkeys(over)) if m.library else ()
        return m

    def _scene_material(self, name, path, env):
        if name in self._mat_cache:
            return self._mat_cache[name]
        if name in self._mat_stack:
            raise ExpandError(f"material '{name}' is defined in terms of itself", self.span(path))
        self._mat_stack.append(name)
        m = self.material(self.mats_src[name], ("materials", name), Env(Scope(dict(CONSTANTS))))
        self._mat_stack.pop()
        self._mat_cache[name] = m
        return m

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

    def _finish(self, v, path, env) -> ir.Finish:
        if isinstance(v, str):
            v = {"base": v}
        f = ir.Finish()
        if "base" in v:
            name = v["base"]
            if name not in lib.METAL_FINISHES:
                raise ExpandError(f"unknown finish '{name}'{did_you_mean(name, lib.METAL_FINISHES)}",
                                  self.span(path + ("base",) if "base" in v and len(v) > 1 else path))
            f = ir.Finish(library=name, **lib.METAL_FINISHES[name])
        for k in ir.Finish.FIELDS:
            if k in v:
                setattr(f, k, bool(v[k]) if k == "metallic" else
                        self.per_instance(v[k], path + (k,), env))
        return f
