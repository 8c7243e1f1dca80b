"""The scene around the objects: params, settings, environment (camera, lights, fogs
and the rest of the looks: .looks)."""
from __future__ import annotations

import numpy as np

from .. import ir
from .. import materials as lib
from ..diagnostics import ExpandError, did_you_mean
from ..expr import CONSTANTS, evaluate
from ..values import Value, lst
from .values import Env, Scope


def plain(v: Value):
    """A param's value as plain data (numbers, lists, mappings) for the IR."""
    if v.kind == "list":
        return [plain(i) for i in v.a]
    if v.kind == "mapping":
        return {k: plain(i) for k, i in v.a.items()}
    return v.a.tolist()


DXF_VALUES = ("dxf_dim", "dxf_cross")     # params read from a DXF drawing


class SceneParts:
    """The document's top level (mixed into the Expander)."""

    def scene(self) -> ir.Scene:
        """Expand the whole document."""
        names = dict(CONSTANTS)
        names.update({k: Value(False, np.asarray(v)) for k, v in self.clock_names().items()})
        self.global_names = names   # what definitions, templates, functions see
        params = self._params(names)
        env = Env(Scope(names))
        d = self.data
        camera = self._camera(d.get("camera", {}), ("camera",), env)
        lights = [self._light(li, ("lights", i), env) for i, li in enumerate(d.get("lights", []))]
        settings = self._settings(d.get("settings", {}), ("settings",), env)
        envd = d.get("environment", {}) or {}
        background = self.color(envd["background"], ("environment", "background"), env) \
            if "background" in envd else None
        fogs = self._fogs(envd["fog"], ("environment", "fog"), env) if "fog" in envd else [None]
        sky = self._sky_sphere(envd["sky_sphere"], ("environment", "sky_sphere"), env) \
            if "sky_sphere" in envd else None
        rainbows = self._rainbows(envd["rainbow"], ("environment", "rainbow"), env) \
            if "rainbow" in envd else []
        media = self._atmosphere(envd["media"], ("environment", "media"), env) \
            if "media" in envd else []
        defaults = self._defaults(d.get("default") or {}, ("default",), env)
        items = d.get("objects", [])
        objects = [p.node for p in self.items_parts(
            items, ("objects",), env, lambda i: self.parts(items[i], ("objects", i), env))]
        return ir.Scene(source_file=self.doc.file, camera=camera, lights=lights,
                        settings=settings, objects=objects, background=background, fog=fogs[0],
                        default_finish=defaults["finish"], fogs=fogs[1:], sky_sphere=sky,
                        rainbows=rainbows, media=media,
                        definitions=list(self.definitions.values()),
                        params=params, default_pigment=defaults["pigment"],
                        default_normal=defaults["normal"], version=d.get("version"))

    def _defaults(self, dd: dict, path, env) -> dict:
        """`default`: POV-Ray's #default texture, its parts given alone or as `texture`."""
        out = {"pigment": None, "finish": None, "normal": None}
        tex = dd.get("texture") or {}
        for k in out:
            if k in dd and k in tex:
                raise ExpandError(f"default gives {k} twice: beside texture and in it",
                                  self.span(path + ("texture", k), key=True))
        for k, where in [(k, path) for k in dd if k != "texture"] + \
                [(k, path + ("texture",)) for k in tex]:
            v = (tex if len(where) > len(path) else dd)[k]
            if k == "pigment":
                out[k] = self.pigment_of(v, where + (k,), env)
            elif k == "finish":
                out[k] = self._finish(v, where + (k,), env)
            else:
                out[k] = self.normal_of(v, where + (k,), env)
        return out

    def _params(self, names: dict) -> dict:
        src = self.param_src
        for name in self.overrides:
            if name not in src:
                raise ExpandError(f"--set {name}: the scene has no param '{name}'"
                                  f"{did_you_mean(name, src)}",
                                  self.span(("params",)) if "params" in self.data else None)
        out = {}
        for name, (prefix, v) in src.items():
            path = prefix + ("params", name)
            if name in self.overrides:
                text = self.overrides[name]
                try:
                    val = evaluate(text, names, None, functions=self.functions,
                                   limits=self.limits)
                except Exception as e:  # an ExpressionError without a file position
                    raise ExpandError(f"--set {name}={text}: {getattr(e, 'message', e)}") from None
            elif isinstance(v, dict) and len(v) == 1 and next(iter(v)) in DXF_VALUES:
                val = self._dxf_value(v, path)
            elif isinstance(v, dict):   # {value, min, max, step}: the range is the preview's
                if "min" in v and "max" in v and v["min"] >= v["max"]:
                    raise ExpandError(f"param '{name}': min must be less than max",
                                      self.span(path + ("max",)))
                val = self.value(v["value"], path + ("value",), Env(Scope(names)))
            else:
                val = self.value(v, path, Env(Scope(names)), lists=True)
            names[name] = val
            out[name] = plain(val)
        return out

    def _dxf_value(self, v, path) -> Value:
        """A param read from a DXF drawing: {dxf_dim: {file, name, layer, origin, scale}}
        (a number) or {dxf_cross: {file, layer, origin, scale}} (a list [x, y])."""
        from .. import dxf
        (what, a), = v.items()
        here = path + (what,)
        if not isinstance(a, dict) or "file" not in a:
            raise ExpandError(f"{what} takes a mapping with a file", self.span(here))
        sources = self.doc.sources
        if sources is None:
            raise ExpandError(f"'{a['file']}': a scene given as text cannot read files; load "
                              "it from a file", self.span(here + ("file",)))
        source = sources.file(str(a["file"]), relative_to=self.doc.file,
                              span=self.span(here + ("file",)))
        env = Env(Scope(dict(CONSTANTS)))
        origin = (0.0, 0.0)
        if "origin" in a:
            origin = tuple(self.vector2(a["origin"], here + ("origin",), env).tolist())
        scale = self.scalar(a["scale"], here + ("scale",), env) if "scale" in a else 1.0
        layer = str(a["layer"]) if a.get("layer") is not None else None
        try:
            if what == "dxf_dim":
                return Value(False, np.asarray(dxf.dimension(source, a.get("name"), layer,
                                                             origin, scale)))
            x, y = dxf.cross(source, layer, origin, scale)
        except dxf.DxfError as e:
            raise ExpandError(str(e), self.span(here + (e.field if e.field in a else "file",))) \
                from None
        return lst([Value(False, np.asarray(x)), Value(False, np.asarray(y))])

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
        self._settings_looks(s, path, env, out)
        return out
