"""Scene materials -> physically based parameters for the mesh backends.

The table (also in the README):

| scene                                   | PBR                                            |
|-----------------------------------------|------------------------------------------------|
| pigment colour (a pattern: its mean)    | base colour; alpha = 1 - transmit              |
| finish `metallic`, or a metal library   | metallic r / (r + d'): reflection r, d' = diffuse x 3 / (brilliance + 2) |
| otherwise finish `reflection` r         | metallic r (a mirror-like dielectric reads as metal) |
| finish `specular` 0 and `phong` 0       | roughness 1 and specular 0 (matte, no highlight: KHR_materials_specular) |
| otherwise finish `roughness` p          | roughness sqrt(p), clamped to [0.05, 1]        |
| a `phong` highlight only, `phong_size` n | roughness sqrt(2/(n+2)) (n = 40 by default)    |
| `metallic` with an amount m             | m times the metal's share above                |
| `reflection` block {min, max, ...}      | its max (the grazing value), as above; `fresnel` keeps it a dielectric |
| self-lit (ambient 1, diffuse 0)         | emissive = base colour, base colour black      |
| finish `emission` e (number or colour)  | emissive = base colour * e                     |
| pigment `filter` f                      | KHR_materials_transmission f (tinted by the base colour) |
| interior `ior`                          | KHR_materials_ior                              |
| interior `fade_distance`, `fade_color`  | KHR_materials_volume attenuation distance and colour |
| no material                             | white, matte (POV-Ray has no default pigment colour; white reads best) |
| layered textures                        | each layer's mean colour over the ones below, by its mean opacity |
| a texture_map                           | the mean colour of its entries (an average's: weighted) |
| an image_map                            | the image's mean colour (averaged in linear light); glTF, OBJ: a texture (backends/gltf_textures.py) |
| a normal pattern                        | dropped (the mesh's own normals), with the pattern warning |

A pattern (pigment, texture_map, layers, normal) is approximated as above, with a warning.

POV-Ray's metal finishes keep a diffuse part (F_MetalE: diffuse 0.7, brilliance 6,
reflection 0.8); a PBR material blends a diffuse and a metal part by `metallic`, so that
is the reflection's share. Brilliance b narrows the diffuse lobe to cos^b: a sphere lit
head-on then reflects 3 / (b + 2) of the light a Lambertian one does, hence d'.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import ir
from . import materials as lib

# Library textures that are metals although their finish lacks POV-Ray's `metallic`.
METAL_LIBRARY = ("Chrome_Metal",)

# POV-Ray's default finish (and the #default finish of the scene, when one is set).
POV_DEFAULT = ir.Finish(**lib.POV_DEFAULT_FINISH)


@dataclass(frozen=True)
class PBR:
    base_color: tuple      # r, g, b, a in [0, 1]
    metallic: float
    roughness: float
    emissive: tuple        # r, g, b
    specular: float = 1.0  # the dielectric highlight's weight: 0 where POV-Ray has none
    transmission: float = 0.0         # KHR_materials_transmission
    ior: float | None = None          # KHR_materials_ior
    attenuation: tuple | None = None  # KHR_materials_volume: (distance, (r, g, b))


def _get(f: ir.Finish | None, default: ir.Finish, name):
    v = getattr(f, name) if f is not None else None
    return getattr(default, name) if v is None else v


def pbr(m: ir.Material | None, default_finish: ir.Finish | None = None) -> PBR:
    """The PBR parameters of one (unbatched) material."""
    base = POV_DEFAULT if default_finish is None else default_finish
    rgb, alpha = np.ones(3), 1.0
    if m is not None and m.pigment is not None and m.pigment.color is not None:
        c = m.pigment.color
        rgb = np.clip(np.broadcast_to(np.asarray(c.rgb, dtype=float), (3,)), 0, 1)
        alpha = float(np.clip(1 - c.transmit, 0, 1))
    f = m.finish if m is not None and m.finish is not None else None
    fin = f if f is not None else base
    metallic_kw = _get(fin, POV_DEFAULT, "metallic")
    reflection = _get(fin, POV_DEFAULT, "reflection")
    fresnel = isinstance(reflection, ir.Reflection) and reflection.fresnel
    reflection = _amount(reflection)
    amount = 1.0 if metallic_kw is True or (m is not None and m.library in METAL_LIBRARY) \
        else float(metallic_kw) if not isinstance(metallic_kw, bool) and metallic_kw else 0.0
    if amount > 0:
        diffuse = _amount(_get(fin, POV_DEFAULT, "diffuse")) * 3 / (
            2 + max(float(_get(fin, POV_DEFAULT, "brilliance")), 0.0))
        share = float(np.clip(reflection / (reflection + diffuse), 0, 1)) \
            if reflection + diffuse > 0 else 1.0
        metallic = float(np.clip(amount, 0, 1)) * share
    else:
        metallic = 0.0 if fresnel else float(np.clip(reflection, 0, 1))
    spec = float(_get(fin, POV_DEFAULT, "specular"))
    phong = float(_get(fin, POV_DEFAULT, "phong"))
    highlight = 1.0
    if spec + phong <= 0 and metallic < 0.5:
        roughness, highlight = 1.0, 0.0
    elif spec <= 0 < phong:   # a Phong highlight: cos^n ~ a GGX lobe of alpha^2 = 2/(n+2)
        n = _get(fin, POV_DEFAULT, "phong_size")
        n = 40.0 if n is None else float(n)
        roughness = float(np.clip(np.sqrt(2.0 / (n + 2.0)), 0.05, 1.0))
    else:
        roughness = float(np.clip(np.sqrt(float(_get(fin, POV_DEFAULT, "roughness"))), 0.05, 1.0))
    ambient = None if f is None else f.ambient
    ambient = _amount(ambient) if ambient is not None else None
    self_lit = (m is not None and m.self_lit) or (
        ambient is not None and ambient >= 1 and _amount(f.diffuse or 0) == 0)
    emissive = (0.0, 0.0, 0.0)
    emission = None if f is None else f.emission
    if self_lit:
        emissive = tuple(float(x) for x in rgb)
        rgb = np.zeros(3)
    elif emission is not None:
        e = np.broadcast_to(emission.rgb, (3,)) if isinstance(emission, ir.Color) \
            else np.full(3, float(emission))
        emissive = tuple(float(x) for x in np.clip(rgb * e, 0, 1))
    transmission, ior, attenuation = 0.0, None, None
    if m is not None and m.pigment is not None and m.pigment.color is not None:
        transmission = float(np.clip(np.max(m.pigment.color.filter), 0, 1))
    interior = getattr(m, "interior", None) if m is not None else None
    if interior is not None:
        ior = interior.ior
        if interior.fade_distance is not None:
            col = (0.0, 0.0, 0.0) if interior.fade_color is None else \
                tuple(float(x) for x in np.clip(np.broadcast_to(interior.fade_color.rgb, (3,)), 0, 1))
            attenuation = (float(interior.fade_distance), col)
    return PBR(tuple(float(x) for x in rgb) + (alpha,), metallic, roughness, emissive, highlight,
               transmission, ior, attenuation)


def _amount(v) -> float:
    """One number for a finish value that may be a colour or a reflection block."""
    if isinstance(v, ir.Reflection):
        v = v.max if v.max is not None else v.min
    if isinstance(v, ir.Color):
        return float(np.mean(np.broadcast_to(v.rgb, (3,))))
    return float(v)


def diffuse_weight(default_finish: ir.Finish | None = None) -> float:
    """The `diffuse` of the scene's default finish (POV-Ray's 0.6 unless `default` sets
    one): how much of a light's colour a surface of the scene typically reflects."""
    return float(_get(default_finish, POV_DEFAULT, "diffuse"))


def approximated(m: ir.Material | None, textured: bool = False) -> str:
    """What of a material a one-colour PBR material loses ('' when nothing), e.g.
    "pattern bozo"; a library texture made only of a pattern counts too. `textured`:
    its image_map is written as a texture, not lost."""
    if m is None:
        return ""
    if m.layers:
        return "layered textures"
    if m.texture_map:
        return f"texture_map of pattern {m.map_pattern.pattern}"
    lost = []
    if m.pigment is not None and m.pigment.image is not None:
        if not textured:
            lost.append("image_map")
    elif m.pigment is not None and m.pigment.pattern is not None:
        lost.append(f"pattern {m.pigment.pattern}")
    if m.normal is not None:
        lost.append(f"normal {m.normal.pattern}")
    return " and ".join(lost)


def ambient_weight(default_finish: ir.Finish | None = None) -> float:
    """The `ambient` of the scene's default finish (POV-Ray's 0.1 unless `default` sets
    one): the share of the ambient light a surface of the scene reflects."""
    return max(float(_get(default_finish, POV_DEFAULT, "ambient")), 0.0)
