"""The looks of a scene: finishes, interiors and media, camera, lights, fogs, sky_sphere,
rainbows and global settings beyond the basics (mixed into the Expander)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import ir, library
from .. import materials as lib
from ..diagnostics import ExpandError, did_you_mean
from ..expr import CONSTANTS
from ..expr_sdl import DEFAULT_IMAGE, to_sdl, uses_image_size
from .values import Env, NeedsLoop, Scope


class Looks:
    """Finish, interior, media, camera, lights and environment expansion."""

    # ------------------------------------------------------------ finishes

    def _finish(self, v, path, env) -> ir.Finish:
        if isinstance(v, str):
            v = {"base": v}
        f = ir.Finish()
        if "base" in v:   # a library finish (POV-Ray's include files, as data)
            name = v["base"]
            known = library.finishes()
            if name not in known:
                raise ExpandError(f"unknown finish '{name}'{did_you_mean(name, known)}",
                                  self.span(path + ("base",) if len(v) > 1 else path))
            f = replace(self._finish(known[name], path, Env(Scope(dict(CONSTANTS)))),
                        library=name)
        if "sdl" in v:            # library data only: keywords without a field, as SDL
            f.sdl_extra = tuple(v["sdl"])
        if "diffuse" in v:   # a new diffuse resets the backside amount, as in POV-Ray
            d = v["diffuse"]
            p = path + ("diffuse",)
            if isinstance(d, list) and len(d) != 2:
                raise ExpandError(f"diffuse is an amount or [amount, backside amount] "
                                  f"(POV-Ray's `diffuse 0.6, 0.3`), not a list of {len(d)}",
                                  self.span(p))
            front, back = d if isinstance(d, list) else (d, None)
            f.diffuse = self.per_instance(front, p + ((0,) if back is not None else ()), env)
            f.diffuse_back = None if back is None else self.scalar(back, p + (1,), env)
        for k in ("specular", "roughness", "brilliance", "phong", "phong_size", "crand"):
            if k in v:
                setattr(f, k, self.per_instance(v[k], path + (k,), env))
        for k in ("ambient", "emission"):
            if k in v:
                setattr(f, k, self._number_or_color(v[k], path + (k,), env))
        if "reflection" in v:
            f.reflection = self._reflection(v["reflection"], path + ("reflection",), env)
        if "metallic" in v:
            m = v["metallic"]
            f.metallic = m if isinstance(m, bool) else self.scalar(m, path + ("metallic",), env)
        if "irid" in v:
            ir_ = v["irid"]
            ip = path + ("irid",)
            if isinstance(ir_, dict):
                f.irid = ir.Irid(self.scalar(ir_["amount"], ip + ("amount",), env),
                                 *(self.scalar(ir_[k], ip + (k,), env) if k in ir_ else None
                                   for k in ("thickness", "turbulence")))
            else:
                f.irid = ir.Irid(self.scalar(ir_, ip, env))
        if "conserve_energy" in v:
            f.conserve_energy = bool(v["conserve_energy"])
        if "albedo" in v:
            for i, k in enumerate(v["albedo"]):
                if getattr(f, k) is None:
                    raise ExpandError(f"albedo names {k}, which this finish does not give",
                                      self.span(path + ("albedo", i)))
            f.albedo = tuple(v["albedo"])
        if "subsurface" in v:
            f.translucency = self.color(v["subsurface"]["translucency"],
                                        path + ("subsurface", "translucency"), env)
        if f.roughness is not None and np.any(np.asarray(f.roughness) <= 0):
            raise ExpandError("roughness must be positive (POV-Ray divides by it)",
                              self.span(path + ("roughness",)))
        if f.phong_size is not None and np.any(np.asarray(f.phong_size) <= 0):
            raise ExpandError("phong_size must be positive", self.span(path + ("phong_size",)))
        return f

    def _number_or_color(self, v, path, env):
        """A finish value that is a number (may differ per instance) or a colour (the
        same for every instance)."""
        if isinstance(v, (list, dict)) or (isinstance(v, str) and v in lib.COLORS):
            return self._one_color(self.color(v, path, env), path, env)
        if isinstance(v, str):
            r = self.value(v, path, env, colors=True)
            if r.vec:
                return self._one_color(ir.Color(r.a), path, env)
        return self.per_instance(v, path, env)

    def _one_color(self, c: ir.Color, path, env) -> ir.Color:
        if np.ndim(c.rgb) > 1 or np.ndim(c.filter) or np.ndim(c.transmit):
            if env.n is not None:
                raise NeedsLoop   # expanded member by member instead
            raise ExpandError("this colour cannot differ per instance of a generator",
                              self.span(path))
        return c

    def _reflection(self, v, path, env):
        if not isinstance(v, dict):
            r = self._number_or_color(v, path, env)
            return ir.Reflection(min=r) if isinstance(r, ir.Color) else r
        if "min" not in v and "max" not in v:
            raise ExpandError("a reflection block needs min (and optionally max), e.g. "
                              "{min: 0, max: 1, fresnel: true}", self.span(path))
        lo = self._gray(v.get("min", 0), path + ("min",), env)
        hi = self._gray(v["max"], path + ("max",), env) if "max" in v else None
        out = ir.Reflection(min=lo, max=hi, fresnel=bool(v.get("fresnel", False)))
        for k in ("falloff", "exponent", "metallic"):
            if k in v:
                setattr(out, k, self.scalar(v[k], path + (k,), env))
        if out.exponent is not None and out.exponent <= 0:
            raise ExpandError("reflection exponent must be positive", self.span(path + ("exponent",)))
        return out

    def _gray(self, v, path, env) -> ir.Color:
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            return ir.Color(np.full(3, float(v)))
        c = self._number_or_color(v, path, env)
        if isinstance(c, ir.Color):
            return c
        if np.ndim(c):
            raise ExpandError("this value cannot differ per instance of a generator", self.span(path))
        return ir.Color(np.full(3, float(c)))

    # ------------------------------------------------------------ interiors, media

    def _interior(self, v, path, env) -> ir.Interior:
        out = ir.Interior()
        for k in ("ior", "caustics", "dispersion", "fade_distance", "fade_power"):
            if k in v:
                setattr(out, k, self.scalar(v[k], path + (k,), env))
        for k in ("ior", "dispersion", "fade_distance"):
            if getattr(out, k) is not None and getattr(out, k) <= 0:
                raise ExpandError(f"{k} must be positive", self.span(path + (k,)))
        if "dispersion_samples" in v:
            out.dispersion_samples = self._whole_count(v["dispersion_samples"],
                                                 path + ("dispersion_samples",), env, 2)
        if "fade_color" in v:
            out.fade_color = self._one_color(self.color(v["fade_color"], path + ("fade_color",),
                                                        env), path + ("fade_color",), env)
        media = v.get("media", [])
        if isinstance(media, dict):
            out.media = [self._media(media, path + ("media",), env)]
        else:
            out.media = [self._media(m, path + ("media", i), env) for i, m in enumerate(media)]
        return out

    def _whole_count(self, v, path, env, least=1) -> int:
        n = self.integer(v, path, env)
        if n < least:
            raise ExpandError(f"expected a whole number of at least {least}", self.span(path))
        return n

    def _media(self, v, path, env) -> ir.Media:
        m = ir.Media()
        for k in ("absorption", "emission"):
            if k in v:
                setattr(m, k, self._gray(v[k], path + (k,), env))
        if "scattering" in v:
            s, sp = v["scattering"], path + ("scattering",)
            ecc = self.scalar(s["eccentricity"], sp + ("eccentricity",), env) \
                if "eccentricity" in s else None
            if ecc is not None and (s["type"] != 5 or not -1 < ecc < 1):
                raise ExpandError("eccentricity belongs to scattering type 5 (Henyey-"
                                  "Greenstein) and lies strictly between -1 and 1",
                                  self.span(sp + ("eccentricity",)))
            ext = self.scalar(s["extinction"], sp + ("extinction",), env) \
                if "extinction" in s else None
            m.scattering = (s["type"], self._gray(s["color"], sp + ("color",), env), ecc, ext)
        if m.absorption is None and m.emission is None and m.scattering is None:
            raise ExpandError("a media needs absorption, emission or scattering",
                              self.span(path))
        dens = v.get("density", [])
        if not isinstance(dens, list) or (len(dens) in (3, 4, 5) and not isinstance(dens[0], (dict, list))):
            dens = [dens]
        listed = isinstance(v.get("density"), list) and dens is v["density"]
        for i, d in enumerate(dens):
            dp = path + ("density",) + ((i,) if listed else ())
            m.density.append(ir.Pigment(color=self._gray(d, dp, env))
                             if isinstance(d, (int, float)) else self.pigment_of(d, dp, env))
        m.method = v.get("method")
        if "intervals" in v:
            m.intervals = self._whole_count(v["intervals"], path + ("intervals",), env)
        if "samples" in v:
            s = v["samples"] if isinstance(v["samples"], list) else [v["samples"]]
            m.samples = tuple(self._whole_count(x, path + ("samples", i), env) for i, x in enumerate(s))
            if len(m.samples) == 2 and m.samples[0] > m.samples[1]:
                raise ExpandError("media samples: the minimum is more than the maximum",
                                  self.span(path + ("samples",)))
        for k in ("confidence", "variance", "ratio", "jitter", "aa_threshold"):
            if k in v:
                setattr(m, k, self.scalar(v[k], path + (k,), env))
        if m.confidence is not None and not 0 < m.confidence < 1:
            raise ExpandError("confidence lies strictly between 0 and 1",
                              self.span(path + ("confidence",)))
        if "aa_level" in v:
            m.aa_level = self._whole_count(v["aa_level"], path + ("aa_level",), env)
        m.transforms = self.transforms(v, path, env)
        return m

    # ------------------------------------------------------------ camera

    def _camera_vector(self, c, k, path, env, cam):
        """A camera vector (or angle); with image_width/height, also its SDL text."""
        v = c[k]
        if uses_image_size(v):
            cam.sdl[k] = to_sdl(v, env.names, self._expr_span(path + (k,), v))
            scope = {n: env.names[n] for n in env.names}
            scope.update(DEFAULT_IMAGE)
            r = self.value(v, path + (k,), env.child(scope))
        else:
            r = self.value(v, path + (k,), env)
        if k == "angle":
            if r.vec:
                raise ExpandError("expected a number here, but the expression gives a vector",
                                  self.span(path + (k,)))
            return float(r.a)
        return r.a if r.vec else np.repeat(r.a[..., None], 3, axis=-1)

    def _camera(self, c, path, env) -> ir.Camera:
        cam = ir.Camera(span=self.span(path))
        cam.kind = c.get("type", "perspective")
        if "location" in c:
            cam.location = self.vector(c["location"], path + ("location",), env)
        for k in ("up", "right", "sky", "direction", "angle"):
            if k in c:
                setattr(cam, k, self._camera_vector(c, k, path, env, cam))
        if cam.direction is not None and not np.any(cam.direction):
            raise ExpandError("the camera's direction is zero", self.span(path + ("direction",)))
        if "look_at" in c:
            cam.look_at = self.vector(c["look_at"], path + ("look_at",), env)
        else:   # POV-Ray's camera looks along its direction (+z) without a look_at
            ahead = np.array([0.0, 0.0, 1.0]) if cam.direction is None else cam.direction
            cam.look_at = cam.location + ahead
            cam.look_at_given = cam.direction is None   # the old SDL: a look_at along +z
        if np.allclose(cam.location, cam.look_at):
            raise ExpandError("the camera's location and look_at are the same point",
                              self.span(path + ("look_at",) if "look_at" in c else path))
        if cam.kind == "cylinder":
            if "cylinder_type" not in c:
                raise ExpandError("a cylinder camera needs cylinder_type (1 to 4: vertical, "
                                  "horizontal, vertical with fixed viewpoint, horizontal with "
                                  "fixed viewpoint)", self.span(path))
            cam.cylinder_type = c["cylinder_type"]
        elif "cylinder_type" in c:
            raise ExpandError("cylinder_type belongs to a camera of type: cylinder",
                              self.span(path + ("cylinder_type",)))
        if "focal_blur" in c:
            cam.focal_blur = self._focal_blur(c["focal_blur"], path + ("focal_blur",), env)
        cam.transforms = self.transforms(c, path, env)
        if "normal" in c:
            cam.normal = self.normal_of(c["normal"], path + ("normal",), env)
        return cam

    def _focal_blur(self, f, path, env) -> ir.FocalBlur:
        ap = self.scalar(f["aperture"], path + ("aperture",), env)
        if ap <= 0:
            raise ExpandError("aperture must be positive", self.span(path + ("aperture",)))
        fb = ir.FocalBlur(ap, self.vector(f["focal_point"], path + ("focal_point",), env))
        if "blur_samples" in f:
            s = f["blur_samples"] if isinstance(f["blur_samples"], list) else [f["blur_samples"]]
            n = tuple(self._whole_count(x, path + ("blur_samples", i), env) for i, x in enumerate(s))
            fb.blur_samples = n if len(n) == 2 else (n[0], None)
        for k in ("confidence", "variance"):
            if k in f:
                setattr(fb, k, self.scalar(f[k], path + (k,), env))
        if fb.confidence is not None and not 0 < fb.confidence < 1:
            raise ExpandError("confidence lies strictly between 0 and 1",
                              self.span(path + ("confidence",)))
        return fb

    # ------------------------------------------------------------ lights

    def _light(self, li, path, env) -> ir.Light:
        color = self.color(li["color"], path + ("color",), env) if "color" in li \
            else ir.Color(np.ones(3), "White")
        spot = None
        if "spotlight" in li:
            s = li["spotlight"]
            sp = path + ("spotlight",)
            spot = ir.Spotlight(point_at=self.vector(s["point_at"], sp + ("point_at",), env),
                                cylinder=bool(s.get("cylinder", False)))
            for k in ("radius", "falloff", "tightness"):
                if k in s:
                    setattr(spot, k, self.scalar(s[k], sp + (k,), env))
        light = ir.Light(location=self.vector(li["location"], path + ("location",), env),
                         color=color, spotlight=spot, shadowless=bool(li.get("shadowless")),
                         span=self.span(path), parallel=bool(li.get("parallel", False)))
        if "point_at" in li:
            if not light.parallel:
                raise ExpandError("point_at outside a spotlight gives a parallel light's "
                                  "direction: add 'parallel: true'", self.span(path + ("point_at",)))
            light.point_at = self.vector(li["point_at"], path + ("point_at",), env)
        if light.parallel:
            aim = light.point_at if light.point_at is not None else \
                spot.point_at if spot is not None else np.zeros(3)
            if np.allclose(aim, light.location):
                raise ExpandError("a parallel light points at its own location: give point_at",
                                  self.span(path))
        if "area_light" in li:
            light.area = self._area_light(li["area_light"], path + ("area_light",), env)
        for k in ("fade_distance", "fade_power"):
            if k in li:
                setattr(light, k, self.scalar(li[k], path + (k,), env))
        if light.fade_distance is not None and light.fade_distance <= 0:
            raise ExpandError("fade_distance must be positive", self.span(path + ("fade_distance",)))
        for k in ("looks_like", "projected_through"):
            if k in li:
                setattr(light, k, self._one_object(li[k], path + (k,), env))
        for k in ("media_interaction", "media_attenuation"):
            if k in li:
                setattr(light, k, bool(li[k]))
        if "photons" in li:
            light.photons = dict(li["photons"])
        return light

    def _area_light(self, a, path, env) -> ir.AreaLight:
        out = ir.AreaLight(self.vector(a["axis1"], path + ("axis1",), env),
                           self.vector(a["axis2"], path + ("axis2",), env),
                           self._whole_count(a["size1"], path + ("size1",), env),
                           self._whole_count(a["size2"], path + ("size2",), env),
                           jitter=bool(a.get("jitter")), circular=bool(a.get("circular")),
                           orient=bool(a.get("orient")))
        if "adaptive" in a:
            out.adaptive = self._whole_count(a["adaptive"], path + ("adaptive",), env, 0)
        if out.orient and not (out.circular and out.size1 == out.size2):
            raise ExpandError("orient needs a circular area light with size1 equal to size2",
                              self.span(path + ("orient",)))
        if not np.any(out.axis1) or not np.any(out.axis2):
            raise ExpandError("an area light's axes must not be zero", self.span(path))
        return out

    def _one_object(self, d, path, env):
        nodes = self.node(d, path, env)
        if len(nodes) == 1:
            return nodes[0]
        from ..kinds import get
        return get("union").node(span=self.span(path), op="union", children=nodes)

    # ------------------------------------------------------------ environment

    def _fogs(self, f, path, env) -> list:
        if isinstance(f, list):
            return [self._fog(x, path + (i,), env) for i, x in enumerate(f)]
        return [self._fog(f, path, env)]

    def _fog(self, f, path, env) -> ir.Fog:
        fog = ir.Fog(distance=self.scalar(f["distance"], path + ("distance",), env),
                     color=self.color(f["color"], path + ("color",), env),
                     ground=f.get("type") == "ground", span=self.span(path))
        if fog.distance <= 0:
            raise ExpandError("fog distance must be positive", self.span(path + ("distance",)))
        for k in ("offset", "alt", "omega", "turb_depth"):
            if k in f:
                setattr(fog, k, self.scalar(f[k], path + (k,), env))
        if "lambda" in f:
            fog.lambda_ = self.scalar(f["lambda"], path + ("lambda",), env)
        if "octaves" in f:
            fog.octaves = self._whole_count(f["octaves"], path + ("octaves",), env)
            if fog.octaves > 10:
                raise ExpandError("octaves is at most 10 (POV-Ray's limit)",
                                  self.span(path + ("octaves",)))
        for k in ("turbulence", "up"):
            if k in f:
                setattr(fog, k, self.vector(f[k], path + (k,), env))
        if (fog.offset is not None or fog.alt is not None) and not fog.ground:
            raise ExpandError("fog offset and alt apply to ground fog: add 'type: ground'",
                              self.span(path))
        if fog.turbulence is None:
            for k in ("octaves", "omega", "lambda", "turb_depth"):
                if k in f:
                    raise ExpandError(f"fog {k} shapes its turbulence: add turbulence",
                                      self.span(path + (k,)))
        fog.transforms = self.transforms(f, path, env)
        return fog

    def _sky_sphere(self, s, path, env) -> ir.SkySphere:
        if isinstance(s, str) and s in library.sky_spheres() and s not in env.names:
            saved, self.in_library = getattr(self, "in_library", False), True
            try:
                return self._sky_sphere(library.sky_spheres()[s], path, env)
            finally:
                self.in_library = saved
        body = s if isinstance(s, dict) and "pigment" in s else {"pigment": s}
        pigs = body["pigment"]
        pp = path + ("pigment",) if body is s else path
        if isinstance(pigs, list) and not (len(pigs) in (3, 4, 5) and not isinstance(pigs[0], (dict, list))):
            layers = [self.pigment_of(p, pp + (i,), env) for i, p in enumerate(pigs)]
        else:
            layers = [self.pigment_of(pigs, pp, env)]
        out = ir.SkySphere(layers, span=self.span(path))
        if body is s:
            if "emission" in s:
                out.emission = self._gray(s["emission"], path + ("emission",), env)
            out.transforms = self.transforms(s, path, env)
        return out

    def _atmosphere(self, m, path, env) -> list:
        """Media filling the whole scene (outside every object)."""
        if isinstance(m, list):
            return [self._media(x, path + (i,), env) for i, x in enumerate(m)]
        return [self._media(m, path, env)]

    def _rainbows(self, r, path, env) -> list:
        if isinstance(r, list):
            return [self._rainbow(x, path + (i,), env) for i, x in enumerate(r)]
        return [self._rainbow(r, path, env)]

    def _rainbow(self, r, path, env) -> ir.Rainbow:
        vals = {k: self.scalar(r[k], path + (k,), env) for k in ("angle", "width", "distance")}
        if vals["width"] <= 0 or vals["distance"] <= 0:
            raise ExpandError("a rainbow's width and distance must be positive", self.span(path))
        cmap = self.pigment_of({"pattern": "bozo", "color_map": r["color_map"]}, path, env).color_map
        out = ir.Rainbow(self.vector(r["direction"], path + ("direction",), env),
                         color_map=cmap, span=self.span(path), **vals)
        for k in ("jitter", "arc_angle", "falloff_angle"):
            if k in r:
                setattr(out, k, self.scalar(r[k], path + (k,), env))
        if "up" in r:
            out.up = self.vector(r["up"], path + ("up",), env)
        return out

    def _object_photons(self, p, path, env) -> dict:
        """An object's photons block: {target: True or a spacing multiplier, flags...}."""
        out = {}
        for k, v in p.items():
            out[k] = v if isinstance(v, bool) else self.scalar(v, path + (k,), env)
        if isinstance(out.get("target"), float) and out["target"] <= 0:
            raise ExpandError("a photon target's spacing multiplier must be positive",
                              self.span(path + ("target",)))
        return out

    def _settings_looks(self, s, path, env, out: ir.Settings) -> None:
        """The global settings of this module: photons, charset, max_intersections, ..."""
        if "photons" in s:
            p, pp = s["photons"], path + ("photons",)
            if ("spacing" in p) == ("count" in p):
                raise ExpandError("photons take either spacing or count", self.span(pp))
            ph = ir.Photons()
            if "spacing" in p:
                ph.spacing = self.scalar(p["spacing"], pp + ("spacing",), env)
                if ph.spacing <= 0:
                    raise ExpandError("photon spacing must be positive", self.span(pp + ("spacing",)))
            else:
                ph.count = self._whole_count(p["count"], pp + ("count",), env)
            for k, v in p.items():
                if k in ("spacing", "count"):
                    continue
                ph.values[k] = [self.scalar(x, pp + (k, i), env) for i, x in enumerate(v)] \
                    if isinstance(v, list) else self.scalar(v, pp + (k,), env)
            out.photons = ph
        if "charset" in s:
            out.charset = s["charset"]
        for k in ("max_intersections", "number_of_waves"):
            if k in s:
                setattr(out, k, self._whole_count(s[k], path + (k,), env))
        if "noise_generator" in s:
            out.noise_generator = s["noise_generator"]
        if "hf_gray_16" in s:
            out.hf_gray_16 = bool(s["hf_gray_16"])
        if "mm_per_unit" in s:
            out.mm_per_unit = self.scalar(s["mm_per_unit"], path + ("mm_per_unit",), env)
            if out.mm_per_unit <= 0:
                raise ExpandError("mm_per_unit must be positive", self.span(path + ("mm_per_unit",)))
        if "subsurface" in s:
            ss, sp = s["subsurface"], path + ("subsurface",)
            samples = tuple(self._whole_count(x, sp + ("samples", i), env)
                            for i, x in enumerate(ss["samples"])) if "samples" in ss else None
            out.subsurface = (samples, bool(ss["radiosity"]) if "radiosity" in ss else None)
        if "irid_wavelength" in s:
            out.irid_wavelength = self.color(s["irid_wavelength"], path + ("irid_wavelength",), env)
        r = s.get("radiosity")
        if isinstance(r, dict) and out.radiosity is not None:
            for k in ("normal", "media", "always_sample"):
                if k in r:
                    setattr(out.radiosity, k, bool(r[k]))

