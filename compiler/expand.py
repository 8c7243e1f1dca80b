"""Params, definitions, templates, conditionals and generators -> the IR Scene.

A generator (`repeat`) binds its loop variables to whole numpy ranges and expands its
body once, so 20 001 spheres are one InstanceSet with (20001, 3) centres. Bodies that
cannot be evaluated that way (a recursive template, a conditional that differs per
instance, a generator nested inside CSG) are expanded once per value instead; both
paths give the same scene.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

import numpy as np

from . import ir
from . import materials as lib
from .diagnostics import ExpandError, ExpressionError, LimitError, Span, did_you_mean
from .expr import CONSTANTS, Value, evaluate
from .limits import Limits
from .transform_bounds import check_scene_transforms
from .loader import Document
from .schema import validate_node

PRIMITIVE_KINDS = ("sphere", "box", "cylinder", "cone", "torus", "plane")
CSG_KINDS = ("union", "merge", "intersection", "difference")
KINDS = PRIMITIVE_KINDS + CSG_KINDS + ("if",)
MODIFIERS = ("translate", "rotate", "scale", "matrix", "transform", "material", "hollow",
             "no_shadow", "name", "repeat")
# Every backend walks the CSG tree recursively: deeper trees would exhaust the stack.
MAX_CSG_NESTING = 100
# What one object costs when a generator expands member by member (measured).
LOOP_BYTES, LOOP_SECONDS = 2000, 100e-6
TRANSFORM_KEYS = ("translate", "rotate", "scale", "matrix", "transform")

COLOR_NAMES = {name: Value(True, np.array(rgb, dtype=float)) for name, rgb in lib.COLORS.items()}


def _range_count(start, stop, step):
    """How many values POV-Ray's `#while (v <= stop)` loop gives, without float drift."""
    with np.errstate(all="ignore"):
        q = (stop - start) / step
    q = np.where(np.isfinite(q), q, -1)
    return np.where(q < -1e-9, 0, np.floor(q + 1e-9 * np.maximum(1.0, np.abs(q))) + 1)


def _literal_numbers(v: list):
    """A list of plain finite numbers as a float array (what the element-wise path gives
    for it, without the Value per element), or None for anything else."""
    if not v:
        return None
    for c in v:
        if type(c) is float:
            if c - c != 0.0:   # inf or nan
                return None
        elif type(c) is not int:
            return None
    try:
        return np.array(v, dtype=float)
    except OverflowError:   # an integer beyond float range
        return None


class Scope(Mapping):
    """Names in scope: the scene's shared names (constants and params, never batched)
    under a small local layer (template arguments, loop variables). Entering a template
    or a generator copies only the local layer, however many params the scene has."""

    __slots__ = ("base", "local")

    def __init__(self, base: dict, local: dict | None = None):
        self.base = base
        self.local = {} if local is None else local

    def __getitem__(self, k):
        v = self.local.get(k)
        return self.base[k] if v is None else v

    def get(self, k, default=None):
        v = self.local.get(k)
        return self.base.get(k, default) if v is None else v

    def __contains__(self, k):
        return k in self.local or k in self.base

    def __iter__(self):
        yield from self.local
        yield from (k for k in self.base if k not in self.local)

    def __len__(self):
        return len(self.base) + sum(1 for k in self.local if k not in self.base)

    def copy(self) -> "Scope":
        return Scope(self.base, dict(self.local))

    def __setitem__(self, k, v):
        self.local[k] = v

    def update(self, names: dict) -> None:
        self.local.update(names)


class _Env:
    """Names in scope and the batch size (None outside a vectorised generator)."""

    __slots__ = ("names", "n", "depth")

    def __init__(self, names: dict, n: int | None = None, depth: int = 0):
        self.names = names
        self.n = n
        self.depth = depth

    def child(self, names: dict, n=None, depth=None) -> "_Env":
        return _Env(names, self.n if n is None else n, self.depth if depth is None else depth)


class Expander:
    """Turns a validated Document into an ir.Scene."""

    def __init__(self, doc: Document, overrides: dict | None = None, limits: Limits = Limits()):
        self.doc = doc
        self.data = doc.data
        self.overrides = dict(overrides or {})
        self.limits = limits
        self.instances = 0
        self.calls = 0
        self.csg_depth = 0      # CSG nodes open around the one being expanded
        self.defs_src = self.data.get("define", {}) or {}
        self.mats_src = self.data.get("materials", {}) or {}
        self.definitions: dict = {}     # name -> ir.Definition, in first-use order
        self._def_sizes: dict = {}      # name -> (objects it stands for, CSG nesting)
        self._mat_cache: dict = {}
        self._mat_stack: list = []
        self._seen: dict = {}
        self.global_names: dict = dict(CONSTANTS)

    # ------------------------------------------------------------ values

    def span(self, path, key=False) -> Span:
        return self.doc.span(path, key=key)

    def _expr_span(self, path, text) -> Span:
        span = self.span(path)
        lines = self.doc.lines
        if 1 <= span.line <= len(lines):
            line = lines[span.line - 1]
            i = line.find(text, max(span.column - 1, 0))
            if i >= 0:
                return Span(span.file, span.line, i + 1, span.path)
            if line[span.column - 1:span.column] in ("'", '"'):
                return span.at_column(1)
        return span

    def value(self, v, path, env: _Env, colors=False) -> Value:
        """Any number, vector literal or expression -> Value."""
        if isinstance(v, bool):
            raise ExpandError("expected a number, found a boolean", self.span(path))
        if isinstance(v, (int, float)):
            try:
                f = float(v)
            except OverflowError:
                f = float("inf")
            if isinstance(v, int) and not np.isfinite(f):
                raise ExpandError(f"this {len(str(v))}-digit integer is too large (numbers "
                                  "are at most about 1.8e308)", self.span(path))
            if not np.isfinite(f):
                raise ExpandError(f"'{_YAML_SPECIAL.get(str(f), f)}' is not a finite number "
                                  "(every number must be finite)", self.span(path))
            return Value(False, np.asarray(f))
        if isinstance(v, str):
            try:
                return evaluate(v, env.names, None, COLOR_NAMES if colors else None,
                                self.limits.max_expr_chars)
            except ExpressionError as e:
                if e.span is None:
                    e.span = self._expr_span(path, v).at_column(e.offset)
                raise
        if isinstance(v, list):
            if len(v) != 3:
                raise ExpandError(f"a vector has 3 components, not {len(v)}", self.span(path))
            a = _literal_numbers(v)
            if a is not None:
                return Value(True, a)
            parts = [self.number(c, path + (i,), env) for i, c in enumerate(v)]
            return Value(True, np.stack(np.broadcast_arrays(*parts), axis=-1))
        raise ExpandError(f"expected a number or an expression, found {type(v).__name__}",
                          self.span(path))

    def number(self, v, path, env) -> np.ndarray:
        r = self.value(v, path, env)
        if r.vec:
            raise ExpandError("expected a number here, but the expression gives a vector",
                              self.span(path))
        return r.a

    def vector(self, v, path, env) -> np.ndarray:
        r = self.value(v, path, env)
        if not r.vec:  # POV-Ray promotes a number to a vector: scale 2 = scale <2,2,2>
            return np.repeat(r.a[..., None], 3, axis=-1)
        return r.a

    def color(self, v, path, env) -> ir.Color:
        if isinstance(v, list):
            a = _literal_numbers(v) if len(v) >= 3 else None
            if a is not None:
                return ir.Color(a[:3], None, float(a[3]) if len(v) > 3 else 0.0,
                                float(a[4]) if len(v) > 4 else 0.0)
            parts = [self.number(c, path + (i,), env) for i, c in enumerate(v[:3])]
            rgb = np.stack(np.broadcast_arrays(*parts), axis=-1)
            f = self.scalar(v[3], path + (3,), env) if len(v) > 3 else 0.0
            t = self.scalar(v[4], path + (4,), env) if len(v) > 4 else 0.0
            return ir.Color(rgb, None, f, t)
        if isinstance(v, str) and v in lib.COLORS and v not in env.names:
            return ir.Color(np.array(lib.COLORS[v], dtype=float), v)
        r = self.value(v, path, env, colors=True)
        if not r.vec:
            r = Value(True, np.repeat(r.a[..., None], 3, axis=-1))
        return ir.Color(r.a)

    def integer(self, v, path, env) -> int:
        a = self.number(v, path, env)
        if a.ndim and env.n is not None:
            raise _NeedsLoop
        if a.ndim or a != np.round(a):
            raise ExpandError("expected a whole number", self.span(path))
        return int(a)

    def scalar(self, v, path, env) -> float:
        a = self.number(v, path, env)
        if a.ndim and env.n is not None:
            raise _NeedsLoop
        if a.ndim:
            raise ExpandError("this value cannot differ per instance of a generator",
                              self.span(path))
        return float(a)

    # ------------------------------------------------------------ scene

    def scene(self) -> ir.Scene:
        """Expand the whole document."""
        names = dict(CONSTANTS)
        params = self._params(names)
        self.global_names = names   # what definitions and templates see: constants, params
        env = _Env(Scope(names))
        d = self.data
        camera = self._camera(d.get("camera", {}), ("camera",), env)
        lights = [self._light(li, ("lights", i), env) for i, li in enumerate(d.get("lights", []))]
        settings = self._settings(d.get("settings", {}), ("settings",), env)
        envd = d.get("environment", {}) or {}
        background = self.color(envd["background"], ("environment", "background"), env) \
            if "background" in envd else None
        fog = self._fog(envd["fog"], ("environment", "fog"), env) if "fog" in envd else None
        default_finish = None
        if "default" in d and "finish" in d["default"]:
            default_finish = self._finish(d["default"]["finish"], ("default", "finish"), env)
        objects = []
        for i, o in enumerate(d.get("objects", [])):
            objects.extend(self.node(o, ("objects", i), env))
        return ir.Scene(source_file=self.doc.file, camera=camera, lights=lights,
                        settings=settings, objects=objects, background=background, fog=fog,
                        default_finish=default_finish,
                        definitions=list(self.definitions.values()),
                        params=params)

    def _params(self, names: dict) -> dict:
        src = self.data.get("params", {}) or {}
        for name in self.overrides:
            if name not in src:
                raise ExpandError(f"--set {name}: the scene has no param '{name}'"
                                  f"{did_you_mean(name, src)}",
                                  self.span(("params",)) if "params" in self.data else None)
        out = {}
        for name, v in src.items():
            if name in self.overrides:
                text = self.overrides[name]
                try:
                    val = evaluate(text, names, None)
                except Exception as e:  # an ExpressionError without a file position
                    raise ExpandError(f"--set {name}={text}: {getattr(e, 'message', e)}") from None
            elif isinstance(v, dict):   # {value, min, max, step}: the range is the preview's
                if "min" in v and "max" in v and v["min"] >= v["max"]:
                    raise ExpandError(f"param '{name}': min must be less than max",
                                      self.span(("params", name, "max")))
                val = self.value(v["value"], ("params", name, "value"), _Env(names))
            else:
                val = self.value(v, ("params", name), _Env(Scope(names)))
            names[name] = val
            out[name] = val.a.tolist()
        return out

    def _camera(self, c, path, env) -> ir.Camera:
        cam = ir.Camera(span=self.span(path))
        cam.kind = c.get("type", "perspective")
        if "location" in c:
            cam.location = self.vector(c["location"], path + ("location",), env)
        if "look_at" in c:
            cam.look_at = self.vector(c["look_at"], path + ("look_at",), env)
        else:   # POV-Ray's camera looks along +z (direction <0, 0, 1>) without a look_at
            cam.look_at = cam.location + np.array([0.0, 0.0, 1.0])
        if np.allclose(cam.location, cam.look_at):
            raise ExpandError("the camera's location and look_at are the same point",
                              self.span(path + ("look_at",) if "look_at" in c else path))
        if "angle" in c:
            cam.angle = self.scalar(c["angle"], path + ("angle",), env)
        for k in ("up", "right", "sky"):
            if k in c:
                setattr(cam, k, self.vector(c[k], path + (k,), env))
        cam.transforms = self._transforms(c, path, env)
        if "normal" in c:
            cam.normal = self._normal(c["normal"], path + ("normal",), env)
        return cam

    def _light(self, li, path, env) -> ir.Light:
        color = self.color(li["color"], path + ("color",), env) if "color" in li \
            else ir.Color(np.ones(3), "White")
        spot = None
        if "spotlight" in li:
            s = li["spotlight"]
            sp = path + ("spotlight",)
            spot = ir.Spotlight(point_at=self.vector(s["point_at"], sp + ("point_at",), env))
            for k in ("radius", "falloff", "tightness"):
                if k in s:
                    setattr(spot, k, self.scalar(s[k], sp + (k,), env))
        return ir.Light(location=self.vector(li["location"], path + ("location",), env),
                        color=color, spotlight=spot, shadowless=bool(li.get("shadowless")),
                        span=self.span(path))

    def _settings(self, s, path, env) -> ir.Settings:
        out = ir.Settings()
        if "max_trace_level" in s:
            out.max_trace_level = self.integer(s["max_trace_level"], path + ("max_trace_level",), env)
            if not 1 <= out.max_trace_level <= 256:
                raise ExpandError("max_trace_level must be between 1 and 256",
                                  self.span(path + ("max_trace_level",)))
        if "assumed_gamma" in s:
            out.assumed_gamma = self.scalar(s["assumed_gamma"], path + ("assumed_gamma",), env)
        if "ambient_light" in s:
            out.ambient_light = self.color(s["ambient_light"], path + ("ambient_light",), env)
        if "radiosity" in s:
            r = s["radiosity"]
            rp = path + ("radiosity",)
            if isinstance(r, str):
                r = {"preset": r}
            preset = r.get("preset")
            values = {}
            if preset is not None:
                if preset not in lib.RADIOSITY_PRESETS:
                    raise ExpandError(f"unknown radiosity preset '{preset}'"
                                      f"{did_you_mean(preset, lib.RADIOSITY_PRESETS)}",
                                      self.span(rp + ("preset",) if isinstance(s["radiosity"], dict) else rp))
                values.update(lib.RADIOSITY_PRESETS[preset])
            for k in lib.RADIOSITY_KEYS:
                if k in r:
                    values[k] = self.scalar(r[k], rp + (k,), env)
            out.radiosity = ir.Radiosity(preset, values)
        return out

    def _fog(self, f, path, env) -> ir.Fog:
        fog = ir.Fog(distance=self.scalar(f["distance"], path + ("distance",), env),
                     color=self.color(f["color"], path + ("color",), env),
                     ground=f.get("type") == "ground")
        if fog.distance <= 0:
            raise ExpandError("fog distance must be positive", self.span(path + ("distance",)))
        for k in ("offset", "alt"):
            if k in f:
                setattr(fog, k, self.scalar(f[k], path + (k,), env))
        for k in ("turbulence", "up"):
            if k in f:
                setattr(fog, k, self.vector(f[k], path + (k,), env))
        if (fog.offset is not None or fog.alt is not None) and not fog.ground:
            raise ExpandError("fog offset and alt apply to ground fog: add 'type: ground'",
                              self.span(path))
        return fog

    # ------------------------------------------------------------ transforms

    def _transforms(self, d, path, env) -> list:
        out = []
        for k, v in d.items():
            if k == "matrix":
                m = self._matrix(v, path + (k,), env)
                if np.any(np.linalg.det(m[..., :3, :]) == 0):
                    raise ExpandError("this matrix is singular (it flattens space, like a "
                                      "scale by zero)", self.span(path + (k,)))
                out.append(ir.Transform("matrix", m, path + (k,)))
            elif k in ("translate", "rotate", "scale"):
                vv = self.vector(v, path + (k,), env)
                if k == "scale" and np.any(vv == 0):
                    raise ExpandError("scale by zero", self.span(path + (k,)))
                out.append(ir.Transform(k, vv, path + (k,)))
            elif k == "transform":
                for i, step in enumerate(v):
                    out.extend(self._transforms(step, path + (k, i), env))
        return out

    def _matrix(self, v, path, env):
        parts = [self.number(c, path + (i,), env) for i, c in enumerate(v)]
        a = np.stack(np.broadcast_arrays(*parts), axis=-1)
        return a.reshape(a.shape[:-1] + (4, 3))

    # ------------------------------------------------------------ materials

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
            m = ir.Material(library=m.library, pigment=m.pigment, finish=m.finish,
                            normal=m.normal, overrides=m.overrides, self_lit=m.self_lit)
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
        m.overrides = tuple(dict.fromkeys(over)) if m.library else ()
        return m

    def _scene_material(self, name, path, env):
        if name in self._mat_cache:
            return self._mat_cache[name]
        if name in self._mat_stack:
            raise ExpandError(f"material '{name}' is defined in terms of itself", self.span(path))
        self._mat_stack.append(name)
        m = self.material(self.mats_src[name], ("materials", name), _Env(dict(CONSTANTS)))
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
        if not isinstance(v, dict):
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
        p.transforms = self._transforms(v, path, env)
        return p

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
                setattr(f, k, bool(v[k]) if k == "metallic" else self._per_instance(v[k], path + (k,), env))
        return f

    def _per_instance(self, v, path, env):
        """A number that may differ per instance of a generator (a column, as colours)."""
        a = self.number(v, path, env)
        if a.ndim and env.n is None:
            raise ExpandError("this value cannot differ per instance of a generator",
                              self.span(path))
        return a if a.ndim else float(a)

    def _normal(self, v, path, env) -> ir.Normal:
        pats = [k for k in v if k in lib.NORMAL_PATTERNS]
        if len(pats) != 1:
            raise ExpandError("a normal has exactly one pattern: "
                              + ", ".join(lib.NORMAL_PATTERNS), self.span(path))
        k = pats[0]
        return ir.Normal(k, self.scalar(v[k], path + (k,), env), self._transforms(v, path, env))

    # ------------------------------------------------------------ objects

    def _kind(self, d, path) -> str:
        kinds = [k for k in d if k in KINDS or k in self.defs_src]
        if len(kinds) == 1:
            kind = kinds[0]
            allowed = set(MODIFIERS) | ({"then", "else"} if kind == "if" else set())
            for k in d:
                if k != kind and k not in allowed:
                    raise ExpandError(f"unknown key '{k}' in {kind}"
                                      f"{did_you_mean(k, allowed)}", self.span(path + (k,), key=True))
            return kind
        if len(kinds) > 1:
            raise ExpandError(f"an object has one kind, but this one has {len(kinds)}: "
                              f"{', '.join(kinds)} (put them in a union)",
                              self.span(path + (kinds[1],), key=True))
        others = [k for k in d if k not in MODIFIERS]
        if others:
            k = others[0]
            cands = list(KINDS) + list(self.defs_src) + list(MODIFIERS)
            raise ExpandError(f"unknown object kind or definition '{k}'{did_you_mean(k, cands)}",
                              self.span(path + (k,), key=True))
        raise ExpandError("this object has no kind: add one of " + ", ".join(KINDS)
                          + " or the name of a definition", self.span(path))

    def node(self, d, path, env: _Env) -> list:
        """Expand one object mapping into a list of IR nodes (spliced into the parent)."""
        kind = self._kind(d, path)
        if "repeat" in d:
            return self._batch_entry(lambda: self._repeat(d, path, env),
                                     lambda: self._repeat_each(d, path, env))
        if kind == "if":
            return self._if(d, path, env)
        if kind in PRIMITIVE_KINDS:
            node = self._primitive(kind, d[kind], path + (kind,), env)
        elif kind in CSG_KINDS:
            self._enter_csg(path)
            try:
                node = ir.CSG(span=self.span(path), op=kind,
                              children=self._children(d[kind], kind, path + (kind,), env))
            finally:
                self.csg_depth -= 1
        else:
            node = self._call(kind, d[kind], path, env)
            if node is None:
                return []
        self._modify(node, d, path, env)
        return [node]

    def _children(self, items, op, path, env) -> list:
        """A CSG node's members; in a union, sibling calls of one template expand together."""
        out = []
        groups = self._call_groups(items) if op == "union" else {}
        grouped = {j for g in groups.values() for j in g}
        for i, c in enumerate(items):
            if i in groups:
                g = groups[i]
                out.extend(self._batch_entry(
                    lambda g=g: self._grouped_call(items, g, path, env),
                    lambda g=g: [n for j in g for n in self.node(items[j], path + (j,), env)]))
            elif i not in grouped:
                out.extend(self.node(c, path + (i,), env))
        return out

    def _call_groups(self, items) -> dict:
        """{first index: indices} of union members that are bare calls of one template."""
        by_name: dict = {}
        for i, c in enumerate(items):
            if isinstance(c, dict) and len(c) == 1:
                (name, args), = c.items()
                if name in self.defs_src and (args is None or isinstance(args, dict)) \
                        and isinstance(self.defs_src[name], dict) and "params" in self.defs_src[name]:
                    by_name.setdefault(name, []).append(i)
        return {g[0]: g for g in by_name.values() if len(g) > 1}

    def _modify(self, node: ir.Node, d, path, env):
        own = self._transforms(d, path, env)
        if own:
            node.transforms = node.transforms + own
        if "material" in d:
            m = self.material(d["material"], path + ("material",), env)
            if node.material is None:  # an object's own material wins over an inherited one
                node.material = m
        node.hollow = node.hollow or bool(d.get("hollow"))
        node.no_shadow = node.no_shadow or bool(d.get("no_shadow"))
        if "name" in d:
            node.name = d["name"]

    def _enter_csg(self, path):
        self.csg_depth += 1
        if self.csg_depth > MAX_CSG_NESTING:
            raise LimitError(f"CSG nests deeper than {MAX_CSG_NESTING} levels (through "
                             "templates or definitions)", self.span(path))

    def _count(self, n, path):
        self.instances += n
        if self.instances > self.limits.max_instances:
            raise LimitError(f"the scene makes more than {self.limits.max_instances} objects "
                             "(raise the limit with --max-instances)", self.span(path))

    def _primitive(self, kind, a, path, env) -> ir.Node:
        span = self.span(path[:-1])
        self._count(env.n or 1, path)
        V = lambda k, default=None: self.vector(a[k], path + (k,), env) if k in a else \
            np.array(default, dtype=float)
        N = lambda k, default=None: self.number(a[k], path + (k,), env) if k in a else \
            np.asarray(default, dtype=float)
        if kind == "sphere":
            r = N("radius")
            self._positive(r, path + ("radius",), "radius")
            return ir.Sphere(span=span, center=V("center", [0, 0, 0]), radius=r)
        if kind == "box":
            return ir.Box(span=span, corner1=V("corner1"), corner2=V("corner2"))
        if kind == "cylinder":
            base, cap, r = V("base"), V("cap"), N("radius")
            self._positive(r, path + ("radius",), "radius")
            self._distinct(base, cap, path + ("cap",))
            return ir.Cylinder(span=span, base=base, cap=cap, radius=r, open=bool(a.get("open")))
        if kind == "cone":
            base, cap = V("base"), V("cap")
            r1, r2 = N("base_radius"), N("cap_radius")
            self._distinct(base, cap, path + ("cap",))
            if np.any(r1 < 0) or np.any(r2 < 0) or np.any((r1 == 0) & (r2 == 0)):
                raise ExpandError("a cone's radii are >= 0 and not both 0", self.span(path))
            return ir.Cone(span=span, base=base, base_radius=r1, cap=cap, cap_radius=r2,
                           open=bool(a.get("open")))
        if kind == "torus":
            major, minor = N("major"), N("minor")
            self._positive(minor, path + ("minor",), "minor radius")
            return ir.Torus(span=span, major=major, minor=minor)
        if kind == "plane":
            n = V("normal")
            if np.any(np.linalg.norm(n, axis=-1) == 0):
                raise ExpandError("a plane's normal cannot be the zero vector",
                                  self.span(path + ("normal",)))
            return ir.Plane(span=span, normal=n, distance=N("distance", 0))
        raise AssertionError(kind)

    def _positive(self, a, path, what):
        if np.any(a <= 0):
            raise ExpandError(f"the {what} must be positive", self.span(path))

    def _distinct(self, p, q, path):
        if np.any(np.all(np.broadcast_to(p, np.broadcast_shapes(p.shape, q.shape)) == q, axis=-1)):
            raise ExpandError("the two ends are the same point", self.span(path))

    def _branch(self, d, path, cond) -> str | None:
        branch = "then" if cond != 0 else "else"
        if "then" not in d:
            raise ExpandError("an 'if' needs a 'then'", self.span(path))
        return branch if branch in d else None

    def _if(self, d, path, env) -> list:
        cond = self.number(d["if"], path + ("if",), env)
        branch = self._branch(d, path, cond)
        if branch is None:
            return []
        nodes = self.node(d[branch], path + (branch,), env)
        if any(k in d for k in MODIFIERS):
            wrap = ir.CSG(span=self.span(path), op="union", children=nodes)
            self._modify(wrap, d, path, env)
            return [wrap]
        return nodes

    # ------------------------------------------------------------ definitions

    def _def_parts(self, name):
        """(params dict name->default or _REQUIRED, body mapping, body path) of a definition."""
        src = self.defs_src[name]
        path = ("define", name)
        if not isinstance(src, dict):
            raise ExpandError(f"definition '{name}' must be a mapping", self.span(path))
        if "params" not in src:
            return None, src, path
        p = src["params"]
        if isinstance(p, list):
            for i, pn in enumerate(p):
                if not isinstance(pn, str) or not pn.isidentifier():
                    raise ExpandError("a param is a name", self.span(path + ("params", i)))
            params = {pn: _REQUIRED for pn in p}
        elif isinstance(p, dict):
            params = dict(p)
        else:
            raise ExpandError("params is a list of names or a mapping of defaults",
                              self.span(path + ("params",)))
        body = {k: v for k, v in src.items() if k != "params"}
        if "body" in body and len(body) == 1:
            return params, body["body"], path + ("body",)
        return params, body, path

    def _bind(self, name, params, args, path, env, calls: int) -> dict:
        """Check and evaluate a template call's arguments -> the body's names."""
        args = args or {}
        if not isinstance(args, dict):
            raise ExpandError(f"the arguments of '{name}' are a mapping of param: value",
                              self.span(path + (name,)))
        for k in args:
            if k not in params:
                raise ExpandError(f"'{name}' has no param '{k}'{did_you_mean(k, params)}",
                                  self.span(path + (name, k), key=True))
        self.calls += calls
        call_span = self.span(path + (name,), key=True)
        if self.calls > self.limits.max_calls:
            raise LimitError(f"more than {self.limits.max_calls} template calls "
                             "(runaway recursion? raise the limit with --max-calls)", call_span)
        if env.depth >= self.limits.max_depth:
            raise LimitError(f"template calls nest deeper than {self.limits.max_depth} levels "
                             "(a recursion without a base case? raise with --max-depth)",
                             call_span)
        names = Scope(self.global_names)
        for pn, default in params.items():
            if pn in args:
                names[pn] = self.value(args[pn], path + (name, pn), env)
            elif default is _REQUIRED:
                raise ExpandError(f"missing argument '{pn}' in the call of '{name}'", call_span)
            else:
                names[pn] = self.value(default, ("define", name, "params", pn), env)
        return names

    def _call(self, name, args, path, env) -> ir.Node | None:
        params, body, bpath = self._def_parts(name)
        if params is None:
            if args:
                k = next(iter(args)) if isinstance(args, dict) else name
                raise ExpandError(f"definition '{name}' takes no arguments",
                                  self.span(path + (name, k), key=True))
            definition = self._definition(name, body, bpath, path)
            self._count_use(definition, path, env)
            return ir.Use(span=self.span(path), definition=definition)
        names = self._bind(name, params, args, path, env, 1)
        self._validated_body(name, body, bpath)
        nodes = self.node(body, bpath, env.child(names, depth=env.depth + 1))
        if not nodes:
            return None
        if len(nodes) == 1 and not isinstance(nodes[0], ir.InstanceSet):
            nodes[0].span = self.span(path)  # the call site is the user's line for it
            return nodes[0]
        return ir.CSG(span=self.span(path), op="union", children=nodes)

    def _validated_body(self, name, body, bpath):
        key = ("validated", name)
        if key not in self._seen:
            validate_node(self.doc, body, bpath)
            self._seen[key] = True

    def _definition(self, name, body, bpath, use_path) -> ir.Definition:
        if name in self.definitions:
            return self.definitions[name]
        if ("expanding", name) in self._seen:
            raise ExpandError(f"definition '{name}' uses itself; a recursive definition "
                              "needs params and a condition", self.span(use_path))
        self._seen[("expanding", name)] = True
        self._validated_body(name, body, bpath)
        # The body is built once but counted at every use (_count_use), so neither its
        # objects nor the CSG around the first use count here.
        saved = self.instances, self.csg_depth
        self.csg_depth = 0
        try:
            nodes = self.node(body, bpath, _Env(Scope(self.global_names)))
        finally:
            self.instances, self.csg_depth = saved
        node = nodes[0] if len(nodes) == 1 else ir.CSG(span=self.span(bpath), op="union",
                                                      children=nodes)
        d = ir.Definition(name=name, body=node, span=self.span(bpath))
        self._def_sizes[name] = (_leaves(node, self._def_sizes), _csg_depth(node, self._def_sizes))
        self.definitions[name] = d
        return d

    def _count_use(self, d: ir.Definition, path, env):
        """Count a use of a definition as all the objects it stands for, and its nesting."""
        leaves, depth = self._def_sizes[d.name]
        uses = env.n or 1
        self.instances += leaves * uses
        if self.instances > self.limits.max_instances:
            these = f"these {uses} uses bring" if uses > 1 else "this use brings"
            raise LimitError(f"'{d.name}' stands for {leaves} objects: {these} the scene to "
                             f"more than the limit of {self.limits.max_instances} objects "
                             "(raise it with --max-instances)", self.span(path))
        if self.csg_depth + depth > MAX_CSG_NESTING:
            raise LimitError(f"CSG nests deeper than {MAX_CSG_NESTING} levels here (through "
                             f"the definition '{d.name}')", self.span(path))

    # ------------------------------------------------------------ batches
    #
    # A generator, or a union's sibling calls of one template, expands its body once over
    # arrays: every value is batched with a leading axis of the batch size env.n. The
    # result is a list of _Parts: a template node with `count` instances and `origin`,
    # the index of the batch member each instance came from (None: instance i is member
    # i). A body that cannot go this way (a non-union CSG over parts of other sizes, a
    # per-instance value where one value is needed) raises _NeedsLoop, and the batch is
    # expanded member by member instead.

    def _batch_entry(self, vectorised, fallback) -> list:
        saved = (self.instances, self.calls)
        try:
            parts = vectorised()
        except _NeedsLoop:
            self.instances, self.calls = saved
            return fallback()
        return [ir.InstanceSet(span=p.node.span, count=p.count, template=p.node) for p in parts]

    def _bnode(self, d, path, env: _Env) -> list:
        kind = self._kind(d, path)
        if "repeat" in d:
            return self._repeat(d, path, env)
        if kind == "if":
            return self._bif(d, path, env)
        if kind in PRIMITIVE_KINDS:
            node = self._primitive(kind, d[kind], path + (kind,), env)
            self._modify(node, d, path, env)
            return [_Part(node, env.n, None)]
        if kind in CSG_KINDS:
            self._enter_csg(path)
            try:
                parts = self._bchildren(d[kind], kind, path + (kind,), env)
            finally:
                self.csg_depth -= 1
            if all(p.origin is None for p in parts):
                node = ir.CSG(span=self.span(path), op=kind, children=[p.node for p in parts])
                self._modify(node, d, path, env)
                return [_Part(node, env.n, None)]
            if kind != "union":
                raise _NeedsLoop
            return self._push_down(parts, d, path, env)
        params, body, bpath = self._def_parts(kind)
        if params is None:
            node = self._call(kind, d[kind], path, env)
            self._modify(node, d, path, env)
            return [_Part(node, env.n, None)]
        names = self._bind(kind, params, d[kind], path, env, env.n)
        self._validated_body(kind, body, bpath)
        parts = self._bnode(body, bpath, _Env(names, env.n, env.depth + 1))
        if len(parts) == 1 and parts[0].origin is None:
            parts[0].node.span = self.span(path)
            self._modify(parts[0].node, d, path, env)
            return parts
        return self._push_down(parts, d, path, env)

    def _bchildren(self, items, op, path, env) -> list:
        parts = []
        groups = self._call_groups(items) if op == "union" else {}
        grouped = {j for g in groups.values() for j in g}
        for i, c in enumerate(items):
            if i in groups:
                parts.extend(self._grouped_call(items, groups[i], path, env))
            elif i not in grouped:
                parts.extend(self._bnode(c, path + (i,), env))
        return parts

    def _grouped_call(self, items, group, path, env) -> list:
        """k sibling calls of one template, expanded as one batch of k*n."""
        n = env.n or 1
        name = next(iter(items[group[0]]))
        params, body, bpath = self._def_parts(name)
        bound = [self._bind(name, params, items[j][name], path + (j,), env, n) for j in group]
        names = Scope(self.global_names)
        for pn in params:
            vals = [b[pn] for b in bound]
            if any(v.vec != vals[0].vec for v in vals):
                raise _NeedsLoop  # a number here, a vector there: let each call report
            shape = (n, 3) if vals[0].vec else (n,)
            names[pn] = Value(vals[0].vec,
                              np.concatenate([np.broadcast_to(v.a, shape) for v in vals]))
        self._validated_body(name, body, bpath)
        parts = self._bnode(body, bpath, _Env(names, n * len(group), env.depth + 1))
        member = np.tile(np.arange(n), len(group))
        return [_Part(p.node, p.count, member if p.origin is None else member[p.origin])
                for p in parts]

    def _bif(self, d, path, env) -> list:
        cond = self.number(d["if"], path + ("if",), env)
        if cond.ndim == 0 or np.all(cond == cond[0]):
            branch = self._branch(d, path, cond if cond.ndim == 0 else cond[0])
            parts = self._bnode(d[branch], path + (branch,), env) if branch else []
        else:
            self._branch(d, path, 1)
            parts = []
            for branch, mask in (("then", cond != 0), ("else", cond == 0)):
                if branch in d and mask.any():
                    idx = np.nonzero(mask)[0]
                    for p in self._bnode(d[branch], path + (branch,), _gather_env(env, idx)):
                        parts.append(_Part(p.node, p.count,
                                           idx if p.origin is None else idx[p.origin]))
        if not any(k in d for k in MODIFIERS):
            return parts
        if len(parts) == 1 and parts[0].origin is None:
            self._modify(parts[0].node, d, path, env)
            return parts
        return self._push_down(parts, d, path, env)

    def _push_down(self, parts, d, path, env) -> list:
        """Apply a union's modifiers to each of its parts, per instance."""
        own = self._transforms(d, path, env)
        mat = self.material(d["material"], path + ("material",), env) if "material" in d else None
        for p in parts:
            node = p.node
            node.transforms = node.transforms + [
                ir.Transform(t.op, _gather(t.value, p.origin, 2 if t.op == "matrix" else 1),
                             t.path)
                for t in own]
            if mat is not None and node.material is None:
                node.material = _gather_material(mat, p.origin)
            node.hollow = node.hollow or bool(d.get("hollow"))
            node.no_shadow = node.no_shadow or bool(d.get("no_shadow"))
        return parts

    # ------------------------------------------------------------ generators

    def _loops(self, d, path, env):
        """A generator's combined values: (count, origin in env's batch, loop columns)."""
        rpath = path + ("repeat",)
        m = env.n or 1
        origin = np.arange(m)
        cols: dict = {}
        for var, spec in d["repeat"].items():
            vpath = rpath + (var,)
            if var in CONSTANTS:
                raise ExpandError(f"'{var}' is a built-in name; pick another loop variable",
                                  self.span(vpath, key=True))
            sub = _gather_env(env, origin) if env.n else _Env(env.names.copy(), m, env.depth)
            sub.names.update({k: Value(False, v) for k, v in cols.items()})
            if isinstance(spec, list):
                vals = np.array([self.scalar(v, vpath + (i,), sub) for i, v in enumerate(spec)])
                counts = np.full(m, len(vals))
                self._check_total(counts, vpath)
                idx = np.repeat(np.arange(m), counts)
                new = np.tile(vals, m)
            else:
                start = np.broadcast_to(self.number(spec["from"], vpath + ("from",), sub), (m,))
                stop = np.broadcast_to(self.number(spec["to"], vpath + ("to",), sub), (m,))
                if "count" in spec and "step" in spec:
                    raise ExpandError("a range has a step or a count, not both", self.span(vpath))
                if "count" in spec:
                    cnt = np.broadcast_to(self.number(spec["count"], vpath + ("count",), sub), (m,))
                    if np.any(cnt < 1) or np.any(cnt != np.round(cnt)):
                        raise ExpandError("a range's count is a whole number >= 1",
                                          self.span(vpath + ("count",)))
                    self._check_total(cnt, vpath)
                    with np.errstate(all="ignore"):
                        step = np.where(cnt > 1, (stop - start) / np.maximum(cnt - 1, 1), 0.0)
                    counts = cnt.astype(np.int64)
                else:
                    step = np.broadcast_to(self.number(spec.get("step", 1), vpath + ("step",), sub), (m,))
                    if np.any(step == 0):
                        raise ExpandError("a range's step cannot be 0", self.span(vpath + ("step",)))
                    counts_f = _range_count(start, stop, step)
                    self._check_total(counts_f, vpath)
                    counts = counts_f.astype(np.int64)
                idx = np.repeat(np.arange(m), counts)
                offsets = np.cumsum(counts) - counts
                local = np.arange(int(counts.sum())) - np.repeat(offsets, counts)
                with np.errstate(all="ignore"):
                    new = start[idx] + local * step[idx]
            if not np.all(np.isfinite(new)):
                raise ExpandError("this range's values are not finite numbers (they overflow)",
                                  self.span(vpath))
            cols = {k: v[idx] for k, v in cols.items()}
            cols[var] = new
            origin = origin[idx]
            m = len(new)
        return m, origin, cols

    def _repeat(self, d, path, env) -> list:
        m, origin, cols = self._loops(d, path, env)
        if m == 0:
            return []
        body = {k: v for k, v in d.items() if k != "repeat"}
        sub = _gather_env(env, origin) if env.n else _Env(env.names.copy(), m, env.depth)
        sub.names.update({k: Value(False, v) for k, v in cols.items()})
        parts = self._bnode(body, path, sub)
        return [_Part(p.node, p.count, origin if p.origin is None else origin[p.origin])
                for p in parts]

    def _check_total(self, counts, vpath):
        total = float(np.sum(counts))
        if total + self.instances > self.limits.max_instances:
            raise LimitError(f"this generator makes {total:.0f} values, more than the limit "
                             f"of {self.limits.max_instances} objects (raise it with "
                             "--max-instances)", self.span(vpath))

    def _repeat_each(self, d, path, env) -> list:
        m, _, cols = self._loops(d, path, env)
        body = {k: v for k, v in d.items() if k != "repeat"}
        out = []
        for i in range(m):
            scope = env.names.copy()
            scope.update({k: Value(False, np.asarray(v[i])) for k, v in cols.items()})
            nodes = self.node(body, path, env.child(scope))
            if i == 0:
                each = max(1, sum(_leaves(n, self._def_sizes) for n in nodes))
                self._check_loop_budget(m, each, path)
            out.extend(nodes)
        return out

    def _check_loop_budget(self, members, each, path):
        """Refuse a generator expanded member by member whose estimated cost (about
        LOOP_BYTES and LOOP_SECONDS per object) passes --max-loop-objects."""
        total = members * each
        if total > self.limits.max_loop_objects:
            raise LimitError(
                f"this generator cannot be evaluated over arrays (a value that must be one "
                f"number differs per instance, or CSG other than a union holds a generator) "
                f"and expands one instance at a time: {total} objects, about "
                f"{total * LOOP_BYTES / 1e9:.1f} GB and {total * LOOP_SECONDS:.0f} s, more "
                f"than the limit of {self.limits.max_loop_objects} (raise it with "
                "--max-loop-objects)", self.span(path + ("repeat",)))


def _leaves(n: ir.Node, def_sizes: dict) -> int:
    """How many primitives an IR node stands for, uses of definitions expanded."""
    if isinstance(n, ir.CSG):
        return sum(_leaves(c, def_sizes) for c in n.children)
    if isinstance(n, ir.InstanceSet):
        return n.count * _leaves(n.template, def_sizes)
    if isinstance(n, ir.Use):
        return def_sizes[n.definition.name][0]
    return 1


def _csg_depth(n: ir.Node, def_sizes: dict) -> int:
    """How deeply CSG nodes nest in an IR node, through uses of definitions."""
    if isinstance(n, ir.CSG):
        return 1 + max((_csg_depth(c, def_sizes) for c in n.children), default=0)
    if isinstance(n, ir.InstanceSet):
        return _csg_depth(n.template, def_sizes)
    if isinstance(n, ir.Use):
        return def_sizes[n.definition.name][1]
    return 0


_YAML_SPECIAL = {"nan": ".nan", "inf": ".inf", "-inf": "-.inf"}


class _Part:
    __slots__ = ("node", "count", "origin")

    def __init__(self, node, count, origin):
        self.node, self.count, self.origin = node, count, origin


class _NeedsLoop(Exception):
    """This batch cannot be expanded over arrays; expand it member by member."""


def _gather(a, idx, base_ndim):
    a = np.asarray(a)
    return a if idx is None or a.ndim == base_ndim else a[idx]


def _gather_env(env: _Env, idx) -> _Env:
    local = {k: (Value(v.vec, v.a[idx]) if v.batched else v) for k, v in env.names.local.items()}
    return _Env(Scope(env.names.base, local), len(idx), env.depth)


def _gather_material(m: ir.Material, idx) -> ir.Material:
    if idx is not None and m.finish is not None:
        f = m.finish
        fields = {k: getattr(f, k)[idx] for k in ir.Finish.FIELDS if np.ndim(getattr(f, k)) == 1}
        if fields:
            m = replace(m, finish=replace(f, **fields))
    p = m.pigment
    if idx is None or p is None:
        return m
    color = p.color
    if color is not None and np.ndim(color.rgb) == 2:
        color = replace(color, rgb=color.rgb[idx])
    cmap = [(pos, replace(c, rgb=c.rgb[idx]) if np.ndim(c.rgb) == 2 else c)
            for pos, c in p.color_map]
    return replace(m, pigment=replace(p, color=color, color_map=cmap))


class _Required:
    def __repr__(self):
        return "<required>"


_REQUIRED = _Required()


def expand(doc: Document, overrides: dict | None = None, limits: Limits = Limits()) -> ir.Scene:
    """Expand a validated Document into an ir.Scene (params overridden by `overrides`)."""
    ex = Expander(doc, overrides, limits)
    scene = ex.scene()
    check_scene_transforms(scene, ex.span)
    return scene


