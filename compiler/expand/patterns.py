"""Patterns in pigments, normals and textures: checked against compiler/patterns.py."""
from __future__ import annotations

import numpy as np

from .. import ir
from .. import library
from .. import patterns as reg
from ..diagnostics import ExpandError, did_you_mean
from .values import NeedsLoop

_ARGS = reg.all_args()
_MODS = {a.name: a for a in reg.MODIFIERS}


class Patterns:
    """Pattern expansion (mixed into the Expander)."""

    def pattern_parts(self, target, v: dict, path, env, use: str, name: str | None = None):
        """Read the pattern of mapping `v` (its name, arguments, modifiers, warps and
        transforms) into `target` (a Pigment, Normal or a texture map's Pigment)."""
        name = v.get("pattern") if name is None else name
        stray = [k for k in v if k in _ARGS or k in _MODS or k == "warp"]
        if name is None:
            if stray:
                raise ExpandError(f"'{stray[0]}' belongs to a pattern, and this {use} has "
                                  "none (e.g. pattern: bozo)", self.span(path + (stray[0],), key=True))
            target.transforms = self.transforms(v, path, env)
            return None
        p = reg.PATTERNS.get(name)
        if p is None or use not in p.uses:
            known = reg.names_for(use)
            raise ExpandError(f"'{name}' is not a {use} pattern{did_you_mean(name, known)}",
                              self.span(path + ("pattern",)))
        own = {a.name: a for a in p.args}
        args = {}
        for k in v:
            if k in _ARGS and k not in _MODS:
                if k not in own:
                    having = ", ".join(own) if own else "none"
                    raise ExpandError(f"'{k}' is not an argument of pattern {name} (its "
                                      f"arguments: {having})", self.span(path + (k,), key=True))
                args[k] = self._pattern_value(own[k], v[k], path + (k,), env)
        for k in reg.REQUIRED.get(name, ()):
            if k not in args:
                raise ExpandError(f"pattern {name} needs '{k}'", self.span(path + ("pattern",)))
        mods = {}
        for a in reg.MODIFIERS:
            if a.name in v:
                mods[a.name] = self._pattern_value(a, v[a.name], path + (a.name,), env)
        if "poly_exponent" in mods and mods.get("waveform") != "poly_wave":
            raise ExpandError("poly_exponent goes with waveform: poly_wave",
                              self.span(path + ("poly_exponent",), key=True))
        target.pattern = name
        target.args = args
        target.modifiers = mods
        target.warps = [self._warp(w, path + ("warp", i), env)
                        for i, w in enumerate(v.get("warp", ()))]
        target.transforms = self.transforms(v, path, env)
        return p

    def _pattern_value(self, a: reg.Arg, v, path, env):
        if a.type == "bool":
            return bool(v)
        if a.type == "waveform":
            return v
        if a.type == "int":
            n = self.integer(v, path, env)
            if n < 1:
                raise ExpandError(f"{a.name} is a whole number of at least 1", self.span(path))
            return n
        if a.type == "number":
            return self.scalar(v, path, env)
        if a.type == "vector2":
            out = self.vector2(v, path, env)
        elif a.type == "turbulence":      # a number or a vector
            r = self.value(v, path, env)
            if r.a.ndim > (1 if r.vec else 0):
                if env.n is not None:
                    raise NeedsLoop
                raise ExpandError("this value cannot differ per instance of a generator",
                                  self.span(path))
            return r.a if r.vec else float(r.a)
        else:
            out = self.vector(v, path, env)
        if np.ndim(out) > 1:
            raise ExpandError("this value cannot differ per instance of a generator",
                              self.span(path))
        if a.name in ("direction", "brick_size") and not np.any(np.asarray(out) != 0):
            raise ExpandError(f"{a.name} must not be the zero vector", self.span(path))
        return out

    def _warp(self, w: dict, path, env):
        # the schema lets exactly one warp's arguments through
        kind = next(k for k in w if k in reg.WARPS and
                    set(w) <= {a.name for a in reg.WARPS[k]})
        args = {}
        for a in reg.WARPS[kind]:
            if a.name in w:
                args[a.name] = self._pattern_value(a, w[a.name], path + (a.name,), env)
        return (kind, args)

    # ------------------------------------------------------------ pigments

    def pigment_of(self, v, path, env) -> ir.Pigment:
        """A pigment: a colour, or a pattern with a colour map, pigment map or entries."""
        if isinstance(v, str) and v in library.pigments() and v not in env.names:
            saved, self.in_library = getattr(self, "in_library", False), True
            try:
                p = self.pigment_of(library.pigments()[v], path, env)
            finally:
                self.in_library = saved
            p.library = v
            return p
        if not isinstance(v, dict) or "filter" in v or "transmit" in v:   # a colour
            return ir.Pigment(color=self.color(v, path, env))
        if "base" in v:
            return self._based_pigment(v, path, env)
        p = ir.Pigment()
        if "color" in v:
            p.color = self.color(v["color"], path + ("color",), env)
        maps = [k for k in ("color_map", "pigment_map", "image_map") if k in v]
        if len(maps) > 1:
            raise ExpandError(f"a pigment has one of color_map, pigment_map and image_map, "
                              f"not {' and '.join(maps)}", self.span(path + (maps[1],), key=True))
        if "image_map" in v:
            if "pattern" in v:
                raise ExpandError("an image_map is a pigment of its own: it takes no pattern",
                                  self.span(path + ("pattern",), key=True))
            p.image, mean = self._image_map(v["image_map"], path + ("image_map",))
            self.pattern_parts(p, v, path, env, "pigment")
            p.color = p.color or ir.Color(mean)
            return p
        pat = self.pattern_parts(p, v, path, env, "pigment")
        if pat is not None:
            if pat.name == "average" and "color_map" in v:
                raise ExpandError("pattern average averages pigments: give it a pigment_map",
                                  self.span(path + ("color_map",), key=True))
            if not maps:
                raise ExpandError("a pattern pigment needs a color_map or a pigment_map",
                                  self.span(path))
            entries = self._map(v[maps[0]], path + (maps[0],), env,
                                self.color if maps[0] == "color_map" else self.pigment_of, pat)
            if maps[0] == "color_map":
                p.color_map = entries
                rgbs = [c.rgb for _, c in entries]
            else:
                p.pigment_map = entries
                rgbs = [q.color.rgb for _, q in entries]
            if p.color is None:
                p.color = ir.Color(_mean(rgbs, entries, pat.name == "average"))
        elif maps:
            raise ExpandError(f"a {maps[0]} needs a pattern (e.g. pattern: bozo)",
                              self.span(path))
        if p.color is None:
            raise ExpandError("a pigment needs a color or a pattern", self.span(path))
        if isinstance(p.modifiers.get("turbulence"), float):   # the field backends read
            p.turbulence = p.modifiers["turbulence"]
        return p

    def _image_map(self, v: dict, path):
        """The image_map's PNG, read through the scene's Sources (inside its folder tree,
        size-limited, a dependency), checked, with its mean colour."""
        import io

        from PIL import Image, UnidentifiedImageError

        sources = self.doc.sources
        name = v["file"]
        if sources is None:
            raise ExpandError("an image_map file needs a scene read from a file (its folder "
                              "holds the image)", self.span(path + ("file",)))
        span = self.span(path + ("file",))
        data = sources.read(name, span=span)
        try:
            with Image.open(io.BytesIO(data)) as im:
                if im.format != "PNG":
                    raise UnidentifiedImageError
                im.load()
                rgb = np.asarray(im.convert("RGB"), dtype=float) / 255.0
        except (UnidentifiedImageError, OSError, ValueError, Image.DecompressionBombError):
            raise ExpandError(f"'{name}' is not a PNG image", span) from None
        real = sources.resolve(name, span=span)
        if any(c in real for c in '"\\') or not real.isprintable():
            raise ExpandError(f"the path of '{name}' cannot be written in SDL (it holds a "
                              "quote, a backslash or a control character)", span)
        # POV-Ray's images are gamma-encoded (sRGB): the mean of the decoded colours
        mean = (rgb ** 2.2).reshape(-1, 3).mean(axis=0) ** (1 / 2.2)
        return ir.ImageMap(real, v.get("map_type", "planar"), v.get("interpolate"),
                           bool(v.get("once", False))), mean

    def _based_pigment(self, v: dict, path, env) -> ir.Pigment:
        """A library pigment with the scene's additions: its keys replace the library's,
        its transforms follow the library's own."""
        name = v["base"]
        known = library.pigments()
        if name not in known:
            raise ExpandError(f"unknown library pigment '{name}'{did_you_mean(name, known)}",
                              self.span(path + ("base",)))
        base = known[name]
        merged = dict(base) if isinstance(base, dict) else {"color": base}
        steps = list(merged.pop("transform", []))
        for k, x in v.items():
            if k == "base":
                continue
            if k in reg.TRANSFORM_KEYS:
                steps.extend(x if k == "transform" else [{k: x}])
            else:
                merged[k] = x
        if steps:
            merged["transform"] = steps
        p = self.pigment_of(merged, path, env)
        p.library = name
        return p

    def _map(self, items, path, env, entry, pat: reg.Pattern) -> list:
        """A map's [position, entry] pairs: positions rise within [0, 1] (an average's
        are weights, any positive numbers); a list pattern takes exactly its count."""
        weights, count = pat.name == "average", pat.entries
        if isinstance(items, str):          # a colour map of the library, by name
            known = library.color_maps()
            if items not in known:
                raise ExpandError(f"unknown library colour map '{items}'"
                                  f"{did_you_mean(items, known)}", self.span(path))
            saved, self.in_library = getattr(self, "in_library", False), True
            try:
                return self._map(known[items], path, env, entry, pat)
            finally:
                self.in_library = saved
        if count is not None and len(items) != count:
            raise ExpandError(f"pattern {pat.name} takes exactly {count} entries, "
                              f"not {len(items)}",
                              self.span(path))
        out, last = [], -np.inf
        for i, (pos, val) in enumerate(items):
            ep = path + (i,)
            x = self.scalar(pos, ep + (0,), env)
            if weights:
                if x <= 0:
                    raise ExpandError("an average's weights are positive", self.span(ep + (0,)))
            elif count is None and not getattr(self, "in_library", False) and \
                    (not 0 <= x <= 1 or x < last):   # POV-Ray's own files go past 1
                raise ExpandError(f"{path[-1]} positions rise from 0 to 1", self.span(ep + (0,)))
            last = x
            e = entry(val, ep + (1,), env)
            if entry != self.color and _varies(e):
                self._per_instance_inside(env, ep)
            out.append((x, e))
        return out

    def _per_instance_inside(self, env, path):
        """A colour that differs per instance inside a map entry or a layer: the generator
        expands one instance at a time (its colours are then single colours)."""
        if env.n is not None:
            raise NeedsLoop
        raise ExpandError("this value cannot differ per instance of a generator",
                          self.span(path))

    # ------------------------------------------------------------ normals

    def normal_of(self, v, path, env) -> ir.Normal:
        """A normal: {bumps: 0.5, ...} or {pattern: ..., amount: ..., normal_map: ...}."""
        short = [k for k in v if k in reg.PATTERNS and "normal" in reg.PATTERNS[k].uses]
        if "pattern" in v:
            if short:
                raise ExpandError(f"a normal names its pattern once: '{short[0]}' as well as "
                                  "pattern", self.span(path + (short[0],), key=True))
            name, amount = v["pattern"], v.get("amount")
        elif len(short) == 1:
            name, amount = short[0], v[short[0]]
            if "amount" in v:
                raise ExpandError(f"the amount is given twice ({name}: and amount:)",
                                  self.span(path + ("amount",), key=True))
        else:
            raise ExpandError("a normal has exactly one pattern: e.g. {bumps: 0.5} or "
                              "{pattern: gradient, direction: x, amount: 2}", self.span(path))
        n = ir.Normal(name, None)
        rest = {k: x for k, x in v.items() if k not in (name, "pattern", "amount")}
        pat = self.pattern_parts(n, rest, path, env, "normal", name=name)
        if amount is not None:
            key = "amount" if "pattern" in v else name
            n.amount = self.scalar(amount, path + (key,), env)
        if "normal_map" in v:
            n.normal_map = self._map(v["normal_map"], path + ("normal_map",), env,
                                     self.normal_of, pat)
        elif pat.name == "average":
            raise ExpandError(f"pattern {pat.name} in a normal needs a normal_map",
                              self.span(path))
        return n

    # ------------------------------------------------------------ textures

    def texture_parts(self, m: ir.Material, v: dict, path, env) -> None:
        """A material's own pattern with its texture_map, or its layers."""
        if "layers" in v:
            other = [k for k in v if k != "layers"]
            if other:
                raise ExpandError("a layered material is only its layers (give each layer "
                                  f"its own {other[0]})", self.span(path + (other[0],), key=True))
            m.layers = [self.material(x, path + ("layers", i), env)
                        for i, x in enumerate(v["layers"])]
            for i, layer in enumerate(m.layers):
                if _varies(layer):
                    self._per_instance_inside(env, path + ("layers", i))
            m.pigment = ir.Pigment(color=ir.Color(_layered_color(m.layers)))
            return
        if "pattern" not in v:
            if "texture_map" in v:
                raise ExpandError("a texture_map needs a pattern (e.g. pattern: checker)",
                                  self.span(path + ("texture_map",), key=True))
            return
        if "texture_map" not in v:
            raise ExpandError("a pattern in a material needs a texture_map (or put it in the "
                              "pigment)", self.span(path + ("pattern",), key=True))
        clash = [k for k in ("pigment", "finish", "normal", "base") if k in v]
        if clash:
            raise ExpandError(f"a texture_map material has no {clash[0]} of its own (each "
                              "entry has its own)", self.span(path + (clash[0],), key=True))
        pat_v = {k: x for k, x in v.items() if k != "texture_map"}
        m.map_pattern = ir.Pigment()
        pat = self.pattern_parts(m.map_pattern, pat_v, path, env, "texture")
        m.texture_map = self._map(v["texture_map"], path + ("texture_map",), env,
                                  self.material, pat)
        rgbs = [np.broadcast_to(_material_color(t), (3,)) for _, t in m.texture_map]
        m.pigment = ir.Pigment(color=ir.Color(_mean(rgbs, m.texture_map,
                                                    pat.name == "average")))


def _mean(rgbs, entries, weighted: bool) -> np.ndarray:
    """The mean of the entries' colours (per instance where they vary)."""
    a = np.stack(np.broadcast_arrays(*[np.asarray(r, dtype=float) for r in rgbs]))
    if weighted:
        w = np.array([x for x, _ in entries], dtype=float).reshape((-1,) + (1,) * (a.ndim - 1))
        return (a * w).sum(axis=0) / w.sum()
    return a.mean(axis=0)


def _varies(x) -> bool:
    """Whether a pigment, normal or material holds a colour that differs per instance."""
    if isinstance(x, ir.Material):
        return any(_varies(y) for y in (x.pigment, x.normal)) or \
            any(_varies(e) for _, e in x.texture_map) or any(_varies(y) for y in x.layers)
    if isinstance(x, ir.Pigment):
        return (x.color is not None and np.ndim(x.color.rgb) > 1) or \
            any(np.ndim(c.rgb) > 1 for _, c in x.color_map) or \
            any(_varies(q) for _, q in x.pigment_map)
    if isinstance(x, ir.Normal):
        return any(_varies(q) for _, q in x.normal_map)
    return False


def _material_color(m: ir.Material) -> np.ndarray:
    if m.pigment is not None and m.pigment.color is not None:
        return np.asarray(m.pigment.color.rgb, dtype=float)
    return np.ones(3)


def _layered_color(layers) -> np.ndarray:
    """The colour a stack of layers shows: each layer over the ones below, by its mean
    opacity (1 - filter - transmit)."""
    rgb = np.zeros(3)
    for layer in layers:
        c = layer.pigment.color if layer.pigment is not None else None
        if c is None:
            continue
        clear = float(np.clip(_clearness(layer.pigment), 0, 1))
        rgb = rgb * clear + np.broadcast_to(np.asarray(c.rgb, dtype=float), (3,)) * (1 - clear)
    return rgb


def _clearness(p: ir.Pigment) -> float:
    if p.color_map:
        return float(np.mean([c.filter + c.transmit for _, c in p.color_map]))
    return float(p.color.filter + p.color.transmit)
