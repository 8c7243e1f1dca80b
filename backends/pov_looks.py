"""SDL of the looks (mixed into gencompile.backends.pov.PovGenerator): global settings,
fogs, sky_sphere, rainbows, the camera, lights, finishes, interiors and media."""
from __future__ import annotations

import numpy as np

from gencompile import ir
from gencompile import materials as lib


def _num(x) -> str:
    from gencompile.backends.pov import num
    return num(x)


class PovLooks:
    """The looks' SDL; needs the generator's line, vec, scalar, color, pigment, transform."""

    # ------------------------------------------------------------ environment

    def settings(self, st: ir.Settings):
        items = []
        if st.assumed_gamma is not None:
            items.append(f"assumed_gamma {_num(st.assumed_gamma)}")
        if st.max_trace_level is not None:
            items.append(f"max_trace_level {st.max_trace_level}")
        if st.ambient_light is not None:
            items.append(f"ambient_light {self.color(st.ambient_light)}")
        if st.charset is not None:
            items.append(f"charset {st.charset}")
        for k in ("max_intersections", "number_of_waves", "noise_generator"):
            if getattr(st, k) is not None:
                items.append(f"{k} {getattr(st, k)}")
        if st.irid_wavelength is not None:
            items.append(f"irid_wavelength {self.color(st.irid_wavelength)}")
        if st.hf_gray_16 is not None:   # POV-Ray 3.7 reads it from its command line only
            items.append("hf_gray_16" + ("" if st.hf_gray_16 else " off"))
        if st.mm_per_unit is not None:
            items.append(f"mm_per_unit {_num(st.mm_per_unit)}")
        if st.subsurface is not None:
            samples, rad = st.subsurface
            body = ([f"samples {samples[0]}, {samples[1]}"] if samples else []) + \
                ([f"radiosity {'on' if rad else 'off'}"] if rad is not None else [])
            items.append(f"subsurface {{ {' '.join(body)} }}")
        if not items and st.radiosity is None and st.photons is None:
            return
        self.line("global_settings {")
        for it in items:
            self.line(it, 1)
        if st.radiosity is not None:
            r = st.radiosity
            comment = f"  // {r.preset}, as rad_def.inc" if r.preset else ""
            self.line("radiosity {" + comment, 1)
            for k in lib.RADIOSITY_KEYS:
                if k in r.values:
                    v = r.values[k]
                    self.line(f"{k} {int(v) if k in ('count', 'nearest_count', 'recursion_limit') else _num(v)}", 2)
            for k in ("normal", "media", "always_sample"):
                if getattr(r, k) is not None:
                    self.line(f"{k} {'on' if getattr(r, k) else 'off'}", 2)
            self.line("}", 1)
        if st.photons is not None:
            p = st.photons
            self.line("photons {", 1)
            self.line(f"spacing {_num(p.spacing)}" if p.spacing is not None else f"count {p.count}", 2)
            for k, v in p.values.items():
                vals = v if isinstance(v, list) else [v]
                self.line(f"{k} " + ", ".join(_num(x) for x in vals), 2)
            self.line("}", 1)
        self.line("}")

    def environment(self, s: ir.Scene):
        """background, sky_sphere, fogs, rainbows and atmospheric media, in that order."""
        if s.background is not None:
            self.line(f"background {{ {self.color(s.background)} }}")
        if s.sky_sphere is not None:
            sk = s.sky_sphere
            self.line("sky_sphere {")
            for p in sk.pigments:
                self.line(self.pigment(p), 1)
            if sk.emission is not None:
                self.line(f"emission {self.color(sk.emission)}", 1)
            for t in sk.transforms:
                self.line(self.transform(t), 1)
            self.line("}")
        for f in ([s.fog] if s.fog is not None else []) + list(s.fogs):
            self.fog(f)
        for r in s.rainbows:
            self.rainbow(r)
        for m in s.media:
            self.line(self.media(m))

    def fog(self, f: ir.Fog):
        self.line("fog {")
        if f.ground:
            self.line("fog_type 2", 1)
        self.line(f"distance {_num(f.distance)}", 1)
        self.line(self.color(f.color), 1)
        if f.offset is not None:
            self.line(f"fog_offset {_num(f.offset)}", 1)
        if f.alt is not None:
            self.line(f"fog_alt {_num(f.alt)}", 1)
        if f.turbulence is not None:
            self.line(f"turbulence {self.vec(f.turbulence)}", 1)
        for k, v in (("octaves", f.octaves), ("omega", f.omega), ("lambda", f.lambda_),
                     ("turb_depth", f.turb_depth)):
            if v is not None:
                self.line(f"{k} {_num(v)}", 1)
        if f.up is not None:
            self.line(f"up {self.vec(f.up)}", 1)
        for t in f.transforms:
            self.line(self.transform(t), 1)
        self.line("}")

    def rainbow(self, r: ir.Rainbow):
        self.line("rainbow {")
        self.line(f"direction {self.vec(r.direction)}", 1)
        for k in ("angle", "width", "distance", "jitter", "arc_angle", "falloff_angle"):
            v = getattr(r, k)
            if v is not None:
                self.line(f"{k} {_num(v)}", 1)
        if r.up is not None:
            self.line(f"up {self.vec(r.up)}", 1)
        cmap = " ".join(f"[{_num(pos)} {self.color(c)}]" for pos, c in r.color_map)
        self.line(f"color_map {{ {cmap} }}", 1)
        self.line("}")

    # ------------------------------------------------------------ camera and lights

    def camera(self, c: ir.Camera):
        self.line("camera {")
        if c.kind == "cylinder":
            self.line(f"cylinder {c.cylinder_type}", 1)
        elif c.kind != "perspective":
            self.line(c.kind, 1)
        self.line(f"location {self.vec(c.location)}", 1)
        for k in ("direction", "sky", "up", "right"):
            if k in c.sdl:
                self.line(f"{k} {c.sdl[k]}", 1)
                continue
            v = getattr(c, k)
            if v is not None:
                self.line(f"{k} {self.vec(v)}", 1)
        if c.right is None:
            # POV-Ray's default right (1.33, for 4:3 images) scaled to the image's aspect
            # ratio: the same picture as the default at 4:3, the same proportions at others.
            up = 1.0 if c.up is None else float(np.linalg.norm(c.up))
            scale = "" if up == 1.0 else f"*{_num(up)}"
            self.line(f"right 1.33*x*(image_width/image_height)/(4/3){scale}", 1)
        if c.angle is not None:
            self.line(f"angle {c.sdl.get('angle') or _num(c.angle)}", 1)
        if c.look_at_given:
            self.line(f"look_at {self.vec(c.look_at)}", 1)
        if c.focal_blur is not None:
            fb = c.focal_blur
            self.line(f"aperture {_num(fb.aperture)}", 1)
            self.line(f"focal_point {self.vec(fb.focal_point)}", 1)
            lo, hi = fb.blur_samples
            if lo is not None:
                self.line(f"blur_samples {lo}" + (f", {hi}" if hi is not None else ""), 1)
            for k in ("confidence", "variance"):
                if getattr(fb, k) is not None:
                    self.line(f"{k} {_num(getattr(fb, k))}", 1)
        for t in c.transforms:
            self.line(self.transform(t), 1)
        if c.normal is not None:
            self.line(self.normal(c.normal), 1)
        self.line("}")

    def light(self, li: ir.Light):
        self.line("light_source {")
        self.line(f"{self.vec(li.location)}", 1)
        self.line(self.color(li.color), 1)
        if li.spotlight is not None:
            sp = li.spotlight
            self.line("cylinder" if sp.cylinder else "spotlight", 1)
            for k in ("radius", "falloff", "tightness"):
                v = getattr(sp, k)
                if v is not None:
                    self.line(f"{k} {_num(v)}", 1)
            self.line(f"point_at {self.vec(sp.point_at)}", 1)
        if li.parallel:
            self.line("parallel", 1)
            if li.point_at is not None:
                self.line(f"point_at {self.vec(li.point_at)}", 1)
        if li.area is not None:
            a = li.area
            self.line(f"area_light {self.vec(a.axis1)}, {self.vec(a.axis2)}, {a.size1}, {a.size2}", 1)
            if a.adaptive is not None:
                self.line(f"adaptive {a.adaptive}", 1)
            flags = [k for k in ("jitter", "circular", "orient") if getattr(a, k)]
            if flags:
                self.line(" ".join(flags), 1)
        for k in ("fade_distance", "fade_power"):
            if getattr(li, k) is not None:
                self.line(f"{k} {_num(getattr(li, k))}", 1)
        for k in ("media_interaction", "media_attenuation"):
            if getattr(li, k) is not None:
                self.line(f"{k} {'on' if getattr(li, k) else 'off'}", 1)
        if li.shadowless:
            self.line("shadowless", 1)
        if li.photons is not None:
            self.line(self.object_photons(li.photons), 1)
        for k in ("looks_like", "projected_through"):
            obj = getattr(li, k)
            if obj is not None:
                self.line(f"{k} {{", 1)
                self.node(obj, 2, parent="top")
                self.line("}", 1)
        self.line("}")

    # ------------------------------------------------------------ finishes, interiors

    def finish(self, f: ir.Finish, default: bool = False) -> str:
        items = []   # library finishes are written by value (their data: compiler/library)
        needs_full = not default and self.scene.default_finish is not None
        for k in ir.Finish.FIELDS:
            v = getattr(f, k)
            # where a scene-wide default finish is active, POV-Ray's own defaults are
            # written out, so that an explicit finish means exactly what it says
            if v is None and needs_full and k in lib.POV_DEFAULT_FINISH:
                v = lib.POV_DEFAULT_FINISH[k]
            if v is None:
                continue
            if k == "metallic":
                if isinstance(v, bool):
                    items.append("metallic" if v else "metallic 0")
                else:
                    items.append(f"metallic {_num(v)}")
            elif k == "conserve_energy":   # POV-Ray's default is off, and it has no "off"
                if v:
                    items.append("conserve_energy")
            elif k == "irid":
                extra = [f"{n} {_num(getattr(v, n))}" for n in ("thickness", "turbulence")
                         if getattr(v, n) is not None]
                items.append(f"irid {{ {' '.join([_num(v.amount)] + extra)} }}")
            elif k == "reflection" and isinstance(v, ir.Reflection):
                items.append(self.reflection(v))
            elif isinstance(v, ir.Color):
                items.append(f"{k}{' albedo' if k in f.albedo else ''} {self.color(v)}")
            else:   # one value, or a column of per-instance values inside instances()
                albedo = " albedo" if k in f.albedo else ""
                back = f", {self.scalar(f.diffuse_back)}" \
                    if k == "diffuse" and f.diffuse_back is not None else ""
                items.append(f"{k}{albedo} {self.scalar(v)}{back}")
        if f.translucency is not None:
            items.append(f"subsurface {{ translucency {self.color(f.translucency)} }}")
        items.extend(f.sdl_extra)
        return f"finish {{ {' '.join(items)} }}"

    def reflection(self, r: ir.Reflection) -> str:
        parts = [self.color(r.min)]
        if r.max is not None:
            parts[0] += ", " + self.color(r.max)
        if r.fresnel:
            parts.append("fresnel on")
        for k in ("falloff", "exponent", "metallic"):
            if getattr(r, k) is not None:
                parts.append(f"{k} {_num(getattr(r, k))}")
        return f"reflection {{ {' '.join(parts)} }}"

    def object_photons(self, p: dict) -> str:
        items = []
        for k, v in p.items():
            if k == "target" and v is not False:
                items.append("target" if v is True else f"target {_num(v)}")
            elif k == "area_light":   # a light's: a flag without on/off
                if v:
                    items.append("area_light")
            elif k != "target":
                items.append(f"{k} {'on' if v else 'off'}")
        return f"photons {{ {' '.join(items)} }}"

    def interior(self, i: ir.Interior) -> str:
        items = []
        for k in ("ior", "caustics", "dispersion", "fade_distance", "fade_power"):
            if getattr(i, k) is not None:
                items.append(f"{k} {_num(getattr(i, k))}")
        if i.dispersion_samples is not None:
            items.append(f"dispersion_samples {i.dispersion_samples}")
        if i.fade_color is not None:
            items.append(f"fade_color {self.color(i.fade_color)}")
        items.extend(self.media(m) for m in i.media)
        return f"interior {{ {' '.join(items)} }}"

    def media(self, m: ir.Media) -> str:
        items = []
        for k in ("method", "intervals", "aa_level"):
            if getattr(m, k) is not None:
                items.append(f"{k} {getattr(m, k)}")
        if m.samples is not None:
            items.append("samples " + ", ".join(str(s) for s in m.samples))
        for k in ("confidence", "variance", "ratio", "jitter", "aa_threshold"):
            if getattr(m, k) is not None:
                items.append(f"{k} {_num(getattr(m, k))}")
        for k in ("absorption", "emission"):
            if getattr(m, k) is not None:
                items.append(f"{k} {self.color(getattr(m, k))}")
        if m.scattering is not None:
            kind, col, ecc, ext = m.scattering
            extra = (f" eccentricity {_num(ecc)}" if ecc is not None else "") + \
                (f" extinction {_num(ext)}" if ext is not None else "")
            items.append(f"scattering {{ {kind}, {self.color(col)}{extra} }}")
        for d in m.density:
            items.append("density" + self.pigment(d)[len("pigment"):])
        items.extend(self.transform(t) for t in m.transforms)
        return f"media {{ {' '.join(items)} }}"

