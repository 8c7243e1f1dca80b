"""The scene around the objects: params, camera, lights, settings, environment."""
from __future__ import annotations

import numpy as np

from .. import ir
from .. import materials as lib
from ..diagnostics import ExpandError, did_you_mean
from ..expr import CONSTANTS, evaluate
from .values import Env, Scope


class SceneParts:
    """The document's top level (mixed into the Expander)."""

    def scene(self) -> ir.Scene:
        """Expand the whole document."""
        names = dict(CONSTANTS)
        params = self._params(names)
        self.global_names = names   # what definitions and templates see: constants, params
        env = Env(Scope(names))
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
        items = d.get("objects", [])
        objects = [p.node for p in self.items_parts(
            items, ("objects",), env, lambda i: self.parts(items[i], ("objects", i), env))]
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
                val = self.value(v["value"], ("params", name, "value"), Env(Scope(names)))
            else:
                val = self.value(v, ("params", name), Env(Scope(names)))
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
        cam.transforms = self.transforms(c, path, env)
        if "normal" in c:
            cam.normal = self.normal_of(c["normal"], path + ("normal",), env)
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

