"""Scene materials -> physically based parameters for the mesh backends.

The table (also in the README):

| scene                                   | PBR                                            |
|-----------------------------------------|------------------------------------------------|
| pigment colour (a pattern: its mean)    | base colour; alpha = 1 - transmit              |
| finish `metallic`, or a metal library   | metallic r / (r + d'): reflection r, d' = diffuse x 3 / (brilliance + 2) |
| otherwise finish `reflection` r         | metallic r (a mirror-like dielectric reads as metal) |
| finish `specular` 0 and `phong` 0       | roughness 1 and specular 0 (matte, no highlight: KHR_materials_specular) |
| otherwise finish `roughness` p          | roughness sqrt(p), clamped to [0.05, 1]        |
| self-lit (ambient 1, diffuse 0)         | emissive = base colour, base colour black      |
| no material                             | white, matte (POV-Ray has no default pigment colour; white reads best) |
| layered textures                        | each layer's mean colour over the ones below, by its mean opacity |
| a texture_map                           | the mean colour of its entries (an average's: weighted) |
| an image_map                            | the image's mean colour (averaged in linear light) |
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
    metallic_kw = bool(_get(fin, POV_DEFAULT, "metallic"))
    reflection = float(_get(fin, POV_DEFAULT, "reflection"))
    if metallic_kw or (m is not None and m.library in METAL_LIBRARY):
        diffuse = float(_get(fin, POV_DEFAULT, "diffuse")) * 3 / (
            2 + max(float(_get(fin, POV_DEFAULT, "brilliance")), 0.0))
        metallic = float(np.clip(reflection / (reflection + diffuse), 0, 1)) \
            if reflection + diffuse > 0 else 1.0
    else:
        metallic = float(np.clip(reflection, 0, 1))
    specular = float(_get(fin, POV_DEFAULT, "specular")) + float(_get(fin, POV_DEFAULT, "phong"))
    highlight = 1.0
    if specular <= 0 and metallic < 0.5:
        roughness, highlight = 1.0, 0.0
    else:
        roughness = float(np.clip(np.sqrt(float(_get(fin, POV_DEFAULT, "roughness"))), 0.05, 1.0))
    self_lit = (m is not None and m.self_lit) or (
        f is not None and f.ambient is not None and f.ambient >= 1 and (f.diffuse or 0) == 0)
    emissive = (0.0, 0.0, 0.0)
    if self_lit:
        emissive = tuple(float(x) for x in rgb)
        rgb = np.zeros(3)
    return PBR(tuple(float(x) for x in rgb) + (alpha,), metallic, roughness, emissive, highlight)


def diffuse_weight(default_finish: ir.Finish | None = None) -> float:
    """The `diffuse` of the scene's default finish (POV-Ray's 0.6 unless `default` sets
    one): how much of a light's colour a surface of the scene typically reflects."""
    return float(_get(default_finish, POV_DEFAULT, "diffuse"))


def approximated(m: ir.Material | None) -> str:
    """What of a material a one-colour PBR material loses ('' when nothing), e.g.
    "pattern bozo"; a library texture made only of a pattern counts too."""
    if m is None:
        return ""
    if m.layers:
        return "layered textures"
    if m.texture_map:
        return f"texture_map of pattern {m.map_pattern.pattern}"
    lost = []
    if m.pigment is not None and m.pigment.image is not None:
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
