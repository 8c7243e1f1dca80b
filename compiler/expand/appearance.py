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
        if "pigment" in v:
            m.pigment = self._pigment(v["pigment"], path + ("pigment",), env)
            over.append("pigment")
        if "finish" in v:
            m.finish = self._finish(v["finish"], path + ("finish",), env)
            over.append("finish")
            m.self_lit = bool(np.all(m.finish.ambient == 1) and np.all(m.finish.diffuse == 0))
        if "normal" in v:
            m.normal = self._normal(v["normal"], path + ("normal",), env)
            over.append("normal")
        if "interior" in v:
            m.interior = self._interior(v["interior"], path + ("interior",), env)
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

    def _pigment(self, v, path, env) -> ir.Pigment:
        if not isinstance(v, dict) or "filter" in v or "transmit" in v:   # a colour
            return ir.Pigment(color=self.color(v, path, env))
        p = ir.Pigment()
        if "color" in v:
            p.color = self.color(v["color"], path + ("color",), env)
        if "pattern" in v:
            p.pattern = v["pattern"]
            if "color_map" not in v:
                raise ExpandError("a pattern pigment needs a color_map", self.span(path))
            last = -np.inf
            for i, (pos, col) in enumerate(v["color_map"]):
                ep = path + ("color_map", i)
                x = self.scalar(pos, ep + (0,), env)
                if not 0 <= x <= 1 or x < last:
                    raise ExpandError("color_map positions rise from 0 to 1", self.span(ep + (0,)))
                last = x
                p.color_map.append((x, self.color(col, ep + (1,), env)))
            if p.pattern == "checker" and len(p.color_map) != 2:
                raise ExpandError("a checker pattern takes exactly two colours",
                                  self.span(path + ("color_map",)))
            if p.color is None:
                rgbs = np.array([np.broadcast_to(c.rgb, (3,)) for _, c in p.color_map])
                p.color = ir.Color(rgbs.mean(axis=0))
        elif "color_map" in v:
            raise ExpandError("a color_map needs a pattern (e.g. pattern: bozo)", self.span(path))
        if p.color is None:
            raise ExpandError("a pigment needs a color or a pattern", self.span(path))
        if "turbulence" in v:
            p.turbulence = self.scalar(v["turbulence"], path + ("turbulence",), env)
        p.transforms = self.transforms(v, path, env)
        return p

    def _normal(self, v, path, env) -> ir.Normal:
        pats = [k for k in v if k in lib.NORMAL_PATTERNS]
        if len(pats) != 1:
            raise ExpandError("a normal has exactly one pattern: "
                              + ", ".join(lib.NORMAL_PATTERNS), self.span(path))
        k = pats[0]
        return ir.Normal(k, self.scalar(v[k], path + (k,), env), self.transforms(v, path, env))

