"""SDL for materials: pigments, normals, textures and their patterns (mixed into
PovGenerator). The pattern keywords, arguments and modifiers come from the registry in
gencompile.patterns, so a pattern added there is written here without a new branch."""
from __future__ import annotations

import numpy as np

from gencompile import ir
from gencompile import patterns as reg


class PovPatterns:
    """Pigments, normals, finishes and textures as SDL."""

    # ------------------------------------------------------------ patterns

    def _value(self, a: reg.Arg, v) -> str:
        if a.type in ("vector", "turbulence") and np.ndim(v) == 1:
            return self.vec(v)
        if a.type == "vector2":
            return f"<{self.num(v[0])}, {self.num(v[1])}>"
        if a.type == "int":
            return str(int(v))
        return self.num(v)

    def pattern_head(self, t) -> str:
        """The pattern keyword with its positional arguments (`gradient <1, 0, 0>`)."""
        p = reg.PATTERNS[t.pattern]
        pos = [self._value(a, t.args[a.name]) for a in p.args if a.positional and a.name in t.args]
        return p.keyword + (" " + ", ".join(pos) if pos else "")

    def pattern_tail(self, t) -> list:
        """The keyword arguments, modifiers, warps and transforms of a pattern, which SDL
        takes after the pattern's entries or map."""
        items = []
        for a in reg.PATTERNS[t.pattern].args:
            if not a.positional and a.name in t.args:
                v = t.args[a.name]
                if a.type == "bool":
                    if v:
                        items.append(a.sdl_name or a.name)
                else:
                    items.append(f"{a.sdl_name or a.name} {self._value(a, v)}")
        for a in reg.MODIFIERS:
            if a.name not in t.modifiers:
                continue
            v = t.modifiers[a.name]
            if a.name == "waveform":
                items.append(v)
            elif a.name == "poly_exponent":
                items[-1] += f" {self.num(v)}"           # right after poly_wave
            else:
                items.append(f"{a.name} {self._value(a, v)}")
        for kind, args in t.warps:
            spec = reg.WARPS[kind]
            main = spec[0]
            if main.type == "bool":      # a mapping warp: on, or not written
                if not args[kind]:
                    continue
                body = [kind]
            else:
                body = [f"{kind} {self._value(main, args[kind])}"]
            for a in spec[1:]:
                if a.name not in args:
                    continue
                v = args[a.name]
                if a.positional:
                    body[0] += f", {self._value(a, v)}"
                elif a.type == "bool":
                    if v:
                        body.append(a.name)
                else:
                    body.append(f"{a.name} {self._value(a, v)}")
            items.append(f"warp {{ {' '.join(body)} }}")
        items.extend(self.transform(tr) for tr in t.transforms)
        return items

    def _entries(self, t, entries, one, keyword: str) -> str:
        """A map (`keyword { [pos entry] ... }`), or a list pattern's entries."""
        if reg.PATTERNS[t.pattern].entries is not None:
            return ", ".join(one(e, True) for _, e in entries)
        body = " ".join(f"[{self.num(pos)} {one(e, False)}]" for pos, e in entries)
        return f"{keyword} {{ {body} }}"

    # ------------------------------------------------------------ pigments

    def pigment(self, p: ir.Pigment) -> str:
        return f"pigment {{ {self.pigment_body(p)} }}"

    def pigment_body(self, p: ir.Pigment) -> str:
        if p.image is not None:
            im = p.image
            items = [f'png "{im.path}"', f"map_type {reg.IMAGE_MAP_TYPES[im.map_type]}"]
            if im.interpolate is not None:
                items.append(f"interpolate {im.interpolate}")
            if im.once:
                items.append("once")
            return " ".join([f"image_map {{ {' '.join(items)} }}"] +
                            [self.transform(tr) for tr in p.transforms])
        if p.pattern is None:
            return self.color(p.color)
        items = [self.pattern_head(p)]
        if p.pigment_map:
            items.append(self._entries(p, p.pigment_map, lambda q, listed: self.pigment(q)
                                       if listed else self.pigment_body(q), "pigment_map"))
        else:
            items.append(self._entries(p, p.color_map, lambda c, listed: self.color(c),
                                       "color_map"))
        mods = dict(p.modifiers)
        if p.turbulence is not None and "turbulence" not in mods:   # library pigments
            mods["turbulence"] = p.turbulence
        saved, p.modifiers = p.modifiers, mods
        items.extend(self.pattern_tail(p))
        p.modifiers = saved
        return " ".join(items)

    # ------------------------------------------------------------ normals

    def normal(self, n: ir.Normal) -> str:
        return f"normal {{ {self.normal_body(n)} }}"

    def normal_body(self, n: ir.Normal) -> str:
        head = self.pattern_head(n)
        has_positional = any(a.positional for a in reg.PATTERNS[n.pattern].args)
        items = [head]
        if n.amount is not None:
            # after positional arguments the bump size needs its keyword
            items.append(f"bump_size {self.num(n.amount)}" if has_positional
                         else self.num(n.amount))
        if n.normal_map:
            items.append(self._entries(n, n.normal_map, lambda q, listed: self.normal(q)
                                       if listed else self.normal_body(q), "normal_map"))
        items.extend(self.pattern_tail(n))
        return " ".join(items)

    # ------------------------------------------------------------ textures

    def texture_body(self, m: ir.Material) -> str:
        """The inside of `texture { }` for one (not layered) material."""
        if m.texture_map:
            t = m.map_pattern
            items = [self.pattern_head(t),
                     self._entries(t, m.texture_map, lambda e, listed:
                                   f"texture {{ {self.texture_body(e)} }}" if listed
                                   else self.texture_body(e), "texture_map")]
            items.extend(self.pattern_tail(t))
            return " ".join(items)
        return self.plain_material(m)

    def layered(self, m: ir.Material) -> str:
        """Layered textures: one `texture { }` per layer, the bottom one first."""
        out = []
        for layer in m.layers:
            if layer.layers:
                out.append(self.layered(layer))
            else:
                out.append(f"texture {{ {self.texture_body(layer)} }}")
        return " ".join(out)
