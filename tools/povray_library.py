#!/usr/bin/env python3
"""Reads POV-Ray 3.7's standard include files into gencompile's library data.

    .venv/bin/python tools/povray_library.py            # print the JSON
    .venv/bin/python tools/povray_library.py --write    # write compiler/library_data.json

An SDL-subset reader: the `#declare`s of colours, numbers, pigments, finishes, normals,
colour maps, textures (layered ones too), materials and sky spheres in textures.inc,
woods.inc (+ woodmaps.inc), stones.inc (stones1/2.inc), glass.inc, golds.inc, metals.inc,
skies.inc, finish.inc and colors.inc, and the colour maps of the .map files (ash.map ...
whiteash.map). Each value becomes what a scene would write in YAML
(a material mapping, a pigment mapping, a finish mapping, [r, g, b, f, t]), with every
identifier resolved, so the library is data; finish keywords and interiors the language
has no field for are kept as SDL text ("sdl"). Macros and `#if` branches for old versions
are skipped. tests/test_library.py checks that the checked-in file is this output.
"""
from __future__ import annotations

import json
import math
import os
import re
import sys

INCLUDE_DIR = "/usr/share/povray-3.7/include"
FILES = ("colors.inc", "finish.inc", "metals.inc", "golds.inc", "glass.inc", "textures.inc",
         "woods.inc", "stones.inc", "skies.inc")
# the woods' and stones' colour maps a scene #includes by itself (whiteash.map: M_WhiteAsh)
MAP_FILES = ("ash.map", "benediti.map", "bubinga.map", "cedar.map", "marbteal.map",
             "orngwood.map", "pinkmarb.map", "rdgranit.map", "teak.map", "whiteash.map")
OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                   "compiler", "library_data.json")

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from compiler import patterns as reg  # noqa: E402  (the registry, read without installing)

_TOKEN = re.compile(r"\s+|//[^\n]*|/\*.*?\*/|(\"[^\"]*\")|(\d+\.?\d*(?:[eE][-+]?\d+)?|\.\d+"
                    r"(?:[eE][-+]?\d+)?)|(#?[A-Za-z_][A-Za-z0-9_]*)|(.)", re.S)
_FUNCS = {"max": max, "min": min, "exp": math.exp, "log": math.log, "ln": math.log, "sqrt": math.sqrt, "pow": math.pow, "sin": math.sin, "cos": math.cos,
          "abs": abs, "radians": math.radians, "degrees": math.degrees, "int": int}
_AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}
_MEMBERS = {"x": 0, "y": 1, "z": 2, "red": 0, "green": 1, "blue": 2, "filter": 3,
            "transmit": 4}
_COLOR_PARTS = {"red": 0, "green": 1, "blue": 2, "filter": 3, "transmit": 4}
_FINISH_FIELDS = ("ambient", "diffuse", "specular", "roughness", "brilliance", "reflection",
                  "phong", "phong_size", "emission")
_FINISH_SDL_NUMBER = ("crand", "refraction", "ior", "caustics", "fade_distance",
                      "fade_power", "metallic")


class Vec(tuple):
    """A vector or colour (a tuple of floats) with POV-Ray's arithmetic."""

    def _op(self, other, f):
        if isinstance(other, Vec):
            n = max(len(self), len(other))
            a = tuple(self) + (0.0,) * (n - len(self))
            b = tuple(other) + (0.0,) * (n - len(other))
            return Vec(f(p, q) for p, q in zip(a, b))
        return Vec(f(p, other) for p in self)

    def __add__(self, o): return self._op(o, lambda p, q: p + q)
    def __radd__(self, o): return self._op(o, lambda p, q: q + p)
    def __sub__(self, o): return self._op(o, lambda p, q: p - q)
    def __rsub__(self, o): return self._op(o, lambda p, q: q - p)
    def __mul__(self, o): return self._op(o, lambda p, q: p * q)
    def __rmul__(self, o): return self._op(o, lambda p, q: q * p)
    def __truediv__(self, o): return self._op(o, lambda p, q: p / q)
    def __neg__(self): return Vec(-p for p in self)


class Reader:
    def __init__(self):
        self.names: dict = {}       # identifier -> (kind, value)
        self.decls: list = []       # (identifier, include file, kind, value) as declared
        self.tokens: list = []
        self.i = 0
        self.file = ""
        self.seen_files: set = set()

    # ------------------------------------------------------------ tokens

    def load(self, name: str):
        if name in self.seen_files:
            return
        self.seen_files.add(name)
        text = open(os.path.join(INCLUDE_DIR, name), encoding="latin-1").read()
        toks = [next(g for g in m.groups() if g is not None) for m in _TOKEN.finditer(text)
                if any(g is not None for g in m.groups())]
        saved = self.tokens, self.i, self.file
        self.tokens, self.i, self.file = _drop_old_version_branches(toks), 0, name
        self.directives()
        self.tokens, self.i, self.file = saved

    def peek(self, k=0):
        j = self.i + k
        return self.tokens[j] if j < len(self.tokens) else None

    def take(self, expect=None):
        t = self.tokens[self.i]
        if expect is not None and t != expect:
            raise SyntaxError(f"{self.file}: expected {expect!r}, found {t!r} at token {self.i}")
        self.i += 1
        return t

    def accept(self, t) -> bool:
        if self.peek() == t:
            self.i += 1
            return True
        return False

    # ------------------------------------------------------------ directives

    def skip_block(self):
        """Skip to the #end (or #else) closing the block just opened."""
        depth = 0
        while True:
            t = self.take()
            if t in ("#if", "#ifdef", "#ifndef", "#while", "#macro", "#switch"):
                depth += 1
            elif t == "#end":
                if depth == 0:
                    return
                depth -= 1
            elif t == "#else" and depth == 0:
                return

    def directives(self):
        while self.i < len(self.tokens):
            t = self.take()
            if t in ("#declare", "#local"):
                name = self.take()
                if name == "deprecated":        # `deprecated [once] "message" NAME`
                    self.accept("once")
                    self.take()
                    name = self.take()
                self.take("=")
                self.names[name] = self.value()
                self.decls.append((name, self.file) + self.names[name])
                self.accept(";")
            elif t == "#include":
                self.load(self.take().strip('"'))
            elif t in ("#ifdef", "#ifndef"):
                self.take("(")
                name = self.take()
                self.take(")")
                if (name in self.names) != (t == "#ifdef"):
                    self.skip_block()
            elif t == "#macro":
                self.skip_block()
            elif t == "#else":         # the taken branch ended: skip the other one
                self.skip_block()
            elif t == "#version":
                while self.take() != ";":
                    pass
            elif t == "#debug":
                self.take()
            elif t == "#end":
                pass
            else:
                raise SyntaxError(f"{self.file}: unexpected {t!r}")

    # ------------------------------------------------------------ values

    def value(self):
        t = self.peek()
        if t == "interior":
            self.take()
            return ("interior", "interior " + self.raw())
        if t in ("texture", "pigment", "finish", "normal", "color_map", "colour_map",
                 "pigment_map", "material", "sky_sphere"):
            kind = {"colour_map": "color_map"}.get(t, t)
            if kind == "texture":
                layers = []
                while self.peek() == "texture":
                    self.take()
                    layers.append(self.block(self.texture))
                return ("texture", layers[0] if len(layers) == 1 else {"layers": layers})
            self.take()
            return (kind, self.block(getattr(self, kind)))
        if t in ("color", "colour", "rgb", "rgbf", "rgbt", "rgbft", "red", "green", "blue"):
            return ("color", self.color())
        if self.peek(1) == "{":            # an object, a function ...: not library data
            self.take()
            self.raw()
            return ("other", None)
        v = self.expr()
        if isinstance(v, Vec) and len(v) >= 3 and not self.names_vector:
            return ("color", v)
        return ("number", v) if not isinstance(v, Vec) else ("vector", v)

    names_vector = True

    def block(self, body):
        self.take("{")
        out = body()
        self.take("}")
        return out

    def ref(self, kind):
        """An identifier of `kind` at the start of a block: its value, copied."""
        t = self.peek()
        if t in self.names and self.names[t][0] == kind:
            self.take()
            return json.loads(json.dumps(self.names[t][1]))
        return None

    # expressions -----------------------------------------------------------

    def expr(self):
        v = self.term()
        while self.peek() in ("+", "-"):
            v = v + self.term() if self.take() == "+" else v - self.term()
        return v

    def term(self):
        v = self.factor()
        while self.peek() in ("*", "/"):
            v = v * self.factor() if self.take() == "*" else v / self.factor()
        return v

    def factor(self):
        if self.accept("-"):
            return -self.factor()
        if self.accept("+"):
            return self.factor()
        t = self.take()
        if t == "(":
            v = self.expr()
            self.take(")")
            return v
        if t == "<":
            parts = [self.expr()]
            while self.peek() != ">":          # commas are optional between components
                self.accept(",")
                parts.append(self.expr())
            self.take(">")
            return Vec(float(p) for p in parts)
        if t[0].isdigit() or t[0] == ".":
            return float(t)
        if t in _AXES:
            return Vec(_AXES[t])
        if t in _FUNCS:
            self.take("(")
            args = [self.expr()]
            while self.accept(","):
                args.append(self.expr())
            self.take(")")
            return float(_FUNCS[t](*args))
        if t in self.names and self.names[t][0] in ("number", "vector", "color"):
            v = self.names[t][1]
            v = Vec(v) if isinstance(v, (list, tuple)) else v
            if self.peek() == "." and self.peek(1) in _MEMBERS:
                self.take()
                v = float(tuple(v)[_MEMBERS[self.take()]])
            return v
        if t == "version":
            return 3.7
        raise SyntaxError(f"{self.file}: cannot evaluate {t!r}")

    def color(self) -> list:
        """A colour expression -> [r, g, b, f, t]."""
        self.accept("color") or self.accept("colour")
        c = [0.0] * 5
        first = True
        while True:
            t = self.peek()
            if t in ("rgb", "rgbf", "rgbt", "rgbft"):
                self.take()
                v = self.expr()
                slots = {"rgb": (0, 1, 2), "rgbf": (0, 1, 2, 3), "rgbt": (0, 1, 2, 4),
                         "rgbft": (0, 1, 2, 3, 4)}[t]
                v = Vec((v,) * len(slots)) if not isinstance(v, Vec) else v   # rgbf 1
                for s, x in zip(slots, v):
                    c[s] = float(x)
            elif t in _COLOR_PARTS:
                self.take()
                c[_COLOR_PARTS[t]] = float(self.expr())
            elif first and t is not None and (t in self.names or t in "<(" or t[0].isdigit()):
                v = self.expr()
                v = Vec((v,) * 3) if not isinstance(v, Vec) else v
                c = [float(x) for x in (tuple(v) + (0.0,) * 5)[:5]]
            else:
                return [round(x, 9) for x in c]
            first = False

    # ------------------------------------------------------------ blocks

    def transform(self, out: dict) -> bool:
        t = self.peek()
        if t in ("scale", "rotate", "translate"):
            self.take()
            v = self.expr()
            v = Vec((v,) * 3) if not isinstance(v, Vec) else v
            out.setdefault("transform", []).append({t: [round(float(x), 9) for x in v[:3]]})
            return True
        return False

    def pattern_items(self, out: dict, kind: str) -> bool:
        """A pattern keyword with its arguments, a modifier, a warp or a transform."""
        t = self.peek()
        if t in reg.PATTERNS and "pattern" not in out and kind in reg.PATTERNS[t].uses:
            self.take()
            name = t
            if t == "gradient":
                v = self.expr()
                axis = {(1.0, 0.0, 0.0): "gradient_x", (0.0, 1.0, 0.0): "gradient_y",
                        (0.0, 0.0, 1.0): "gradient_z"}.get(tuple(v))
                if axis:
                    name = axis
                else:
                    out["direction"] = [float(x) for x in v]
            else:
                for a in reg.PATTERNS[t].args:
                    if a.positional:
                        out[a.name] = self.expr()
                        self.accept(",")
            out["pattern"] = name
            return True
        args = reg.all_args()
        if t in args and "pattern" in out and t in {a.name for a in reg.PATTERNS[out["pattern"]].args}:
            self.take()
            a = args[t]
            if a.type == "bool":
                out[t] = True
            else:
                v = self.expr()
                out[t] = [float(x) for x in v] if isinstance(v, Vec) else float(v)
            return True
        if t in reg.MODIFIER_NAMES:
            self.take()
            v = self.expr()
            out[t] = [float(x) for x in v] if isinstance(v, Vec) else float(v)
            if t in ("octaves",):
                out[t] = int(out[t])
            return True
        if t in reg.WAVEFORMS:
            self.take()
            out["waveform"] = t
            return True
        if t == "warp":
            self.take()
            self.take("{")
            w = {}
            kw = self.take()
            w[kw] = [float(x) for x in self.expr()]
            while self.peek() != "}":
                k = self.take()
                v = self.expr()
                w[k] = [float(x) for x in v] if isinstance(v, Vec) else float(v)
            self.take("}")
            out.setdefault("warp", []).append(w)
            return True
        return self.transform(out)

    def color_map(self) -> list:
        base = self.ref("color_map")
        if base is not None:
            return base
        out = []
        while self.accept("["):
            a = float(self.expr())
            self.accept(",")
            if self.peek() not in ("color", "colour", "rgb", "rgbf", "rgbt", "rgbft") \
                    and not (self.peek() in self.names and self.names[self.peek()][0] == "color"):
                b = float(self.expr())          # the old [a, b color C1 color C2] form
                c1, c2 = self.color(), self.color()
                out += [[a, c1], [b, c2]]
            else:
                out.append([a, self.color()])
            self.take("]")
        return out

    def pigment_map(self) -> list:
        out = []
        while self.accept("["):
            a = float(self.expr())
            self.accept(",")
            out.append([a, self.pigment_body()])
            self.take("]")
        return out

    def pigment(self):
        return self.pigment_body()

    def pigment_body(self):
        out = self.ref("pigment")
        if out is None:
            out = {}
        elif not isinstance(out, dict):
            out = {"color": out}
        while self.peek() != "}" and self.peek() != "]":
            t = self.peek()
            if t in ("color_map", "colour_map"):
                self.take()
                out["color_map"] = self.block(self.color_map)
            elif t == "pigment_map":
                self.take()
                out["pigment_map"] = self.block(self.pigment_map)
            elif t == "quick_color" or t == "quick_colour":
                self.take()
                self.color()
            elif self.pattern_items(out, "pigment"):
                pass
            elif t in ("color", "colour", "rgb", "rgbf", "rgbt", "rgbft") or t in self.names \
                    and self.names[t][0] == "color":
                c = self.color()
                if out.get("pattern") in ("checker", "hexagon", "brick"):
                    out.setdefault("color_map", []).append([0, c])
                    self.accept(",")
                else:
                    out["color"] = c
            else:
                raise SyntaxError(f"{self.file}: pigment: unexpected {t!r} at {self.i}")
        if set(out) <= {"color", "transform"} and "color" in out:
            return out["color"] if "transform" not in out else out
        return out

    def normal(self):
        out = self.ref("normal") or {}
        while self.peek() != "}":
            if self.pattern_items(out, "normal"):
                if "pattern" in out and "amount" not in out and self.peek() not in ("}",) and \
                        (self.peek()[0].isdigit() or self.peek() in ("-", ".")):
                    out["amount"] = float(self.expr())
            elif self.accept("bump_size"):
                out["amount"] = float(self.expr())
            else:
                raise SyntaxError(f"{self.file}: normal: unexpected {self.peek()!r}")
        return out

    def finish(self):
        out = self.ref("finish") or {}
        sdl = out.pop("sdl", [])
        while self.peek() != "}":
            t = self.take()
            if t in _FINISH_FIELDS and self.peek() not in ("{", "color", "colour", "rgb") and \
                    not (self.peek() in self.names and self.names[self.peek()][0] == "color"):
                v = self.expr()
                if isinstance(v, Vec):
                    sdl.append(f"{t} {_sdl_vec(v)}")
                else:
                    out[t] = float(v)
            elif t == "metallic":
                nxt = self.peek()
                if nxt[0].isdigit() or nxt == "." or (nxt in self.names and
                                                      self.names[nxt][0] == "number"):
                    amount = float(self.expr())
                    if amount == 1:
                        out["metallic"] = True
                    else:
                        sdl.append(f"metallic {_num(amount)}")
                else:
                    out["metallic"] = True
            elif t == "conserve_energy":
                sdl.append(t)
            elif t in _FINISH_SDL_NUMBER:
                sdl.append(f"{t} {_num(float(self.expr()))}")
            elif t in ("reflection", "ambient", "diffuse", "irid"):
                sdl.append(f"{t} {self.raw()}")
            else:
                raise SyntaxError(f"{self.file}: finish: unexpected {t!r}")
        if sdl:
            out["sdl"] = sdl
        return out

    def raw(self) -> str:
        """A value or block copied as SDL, identifiers resolved."""
        if self.peek() in ("color", "colour", "rgb", "rgbf", "rgbt", "rgbft") or \
                (self.peek() in self.names and self.names[self.peek()][0] == "color"):
            return _sdl_color(self.color())
        if self.peek() != "{":
            v = self.expr()
            return _sdl_vec(v) if isinstance(v, Vec) else _num(v)
        depth, parts = 0, []
        while True:
            t = self.take()
            depth += t == "{"
            depth -= t == "}"
            if t in self.names and self.names[t][0] == "interior":
                t = self.names[t][1][len("interior {"):-1].strip()
            elif t in self.names and self.names[t][0] in ("number", "color", "vector"):
                v = self.names[t][1]
                t = _sdl_color(v) if self.names[t][0] == "color" else \
                    _num(v) if not isinstance(v, (list, tuple)) else _sdl_vec(v)
            parts.append(t)
            if depth == 0:
                return " ".join(parts)

    def texture(self):
        out = self.ref("texture") or {}
        while self.peek() != "}":
            t = self.peek()
            if t == "pigment":
                self.take()
                out["pigment"] = self.block(self.pigment)
            elif t == "finish":
                self.take()
                out["finish"] = self.block(self.finish)
            elif t == "normal":
                self.take()
                out["normal"] = self.block(self.normal)
            elif t == "texture_map":
                self.take()
                out["texture_map"] = self.block(self.texture_map)
            elif t in ("scale", "rotate", "translate"):
                tr = {}
                self.transform(tr)
                _push_transform(out, tr["transform"][0])
            elif self.pattern_items(out, "texture"):
                pass
            else:
                raise SyntaxError(f"{self.file}: texture: unexpected {t!r} at {self.i}")
        return out

    def texture_map(self) -> list:
        out = []
        while self.accept("["):
            a = float(self.expr())
            self.accept(",")
            out.append([a, self.texture()])
            self.take("]")
        return out

    def material(self):
        out = {}
        while self.peek() != "}":
            t = self.take()
            if t == "texture":
                out.update(self.block(self.texture))
            elif t == "interior":
                out.setdefault("sdl", []).append("interior " + self.raw())
            else:
                raise SyntaxError(f"{self.file}: material: unexpected {t!r}")
        return out

    def sky_sphere(self):
        layers = []
        while self.peek() != "}":
            self.take("pigment")
            layers.append(self.block(self.pigment))
        return layers


def _drop_old_version_branches(toks: list) -> list:
    """Remove every `#if (version < 3.1) ... [#else ...] #end` branch for old versions
    (the only #if these files have, inside blocks too), keeping the #else part."""
    out, i = [], 0
    while i < len(toks):
        j = toks.index(")", i) if toks[i] == "#if" else i
        if toks[i] != "#if" or "version" not in toks[i:j]:   # others are inside macros
            out.append(toks[i])
            i += 1
            continue
        depth, k, keep = 0, j + 1, False
        while True:
            t = toks[k]
            if t in ("#if", "#ifdef", "#ifndef", "#while", "#macro", "#switch"):
                depth += 1
            elif t == "#end":
                if depth == 0:
                    break
                depth -= 1
            elif t == "#else" and depth == 0:
                keep = True
            elif keep:
                out.append(t)
            k += 1
        i = k + 1
    return out


def _push_transform(tex: dict, step: dict):
    """A texture's own transform: onto each of its parts (POV-Ray transforms them all)."""
    if "layers" in tex:
        for layer in tex["layers"]:
            _push_transform(layer, step)
        return
    if "texture_map" in tex:
        tex.setdefault("transform", []).append(step)
        return
    for part in ("pigment", "normal"):
        if part in tex:
            if not isinstance(tex[part], dict):
                tex[part] = {"color": tex[part]}
            tex[part].setdefault("transform", []).append(step)


def _num(v) -> str:
    return "%.8g" % float(v)


def _sdl_vec(v) -> str:
    return "<" + ", ".join(_num(x) for x in v) + ">"


def _sdl_color(c) -> str:
    c = list(c) + [0.0] * (5 - len(c))
    return f"rgbft <{', '.join(_num(x) for x in c[:5])}>"


def library() -> dict:
    """The library data: colours, pigments, finishes, normals, textures and sky spheres,
    each with the include file that declares it."""
    r = Reader()
    r.names_vector = False
    for f in FILES + MAP_FILES:
        r.load(f)
    out = {"source": "POV-Ray 3.7 include files (" + ", ".join(FILES + MAP_FILES) + "), read by "
                     "tools/povray_library.py",
           "colors": {}, "color_maps": {}, "pigments": {}, "finishes": {}, "normals": {},
           "textures": {}, "sky_spheres": {}, "include": {}}
    section = {"color": "colors", "color_map": "color_maps", "pigment": "pigments", "finish": "finishes",
               "normal": "normals", "texture": "textures", "material": "textures",
               "sky_sphere": "sky_spheres"}
    last = {name: i for i, (name, *_rest) in enumerate(r.decls)}
    for i, (name, origin, kind, value) in enumerate(r.decls):
        # what a scene including these files sees: the last declaration of a name
        # (metals.inc includes golds.inc, then declares its own F_MetalA..E)
        if kind not in section or name.endswith("_Inc_Temp") or last[name] != i:
            continue
        if kind == "color":
            value = [round(float(x), 9) for x in value]
        out[section[kind]][name] = value
        out["include"][name] = origin
    return out


def text() -> str:
    """The JSON file, one top-level section to a line: gencompile.library parses only the
    sections a scene uses (a scene with one colour does not parse 372 textures)."""
    lines = [json.dumps(k) + ":" + json.dumps(v, separators=(",", ":"))
             for k, v in library().items()]
    return "{\n" + ",\n".join(lines) + "\n}\n"


if __name__ == "__main__":
    if sys.argv[1:] == ["--write"]:
        with open(OUT, "w", encoding="utf-8") as f:
            f.write(text())
    else:
        sys.stdout.write(text())
