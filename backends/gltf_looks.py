"""The looks in glTF: transmission, ior and volume on materials, parallel lights as
directional ones, and a warning for each look glTF has no place for (README: "Looks in
glTF")."""
from __future__ import annotations

import numpy as np

from gencompile import ir


def material_extensions(entry: dict, q, extensions: set) -> None:
    """KHR_materials_transmission / _ior / _volume for one material's PBR values `q`."""
    ext = entry.setdefault("extensions", {})
    if q.transmission > 0:
        ext["KHR_materials_transmission"] = {"transmissionFactor": round(q.transmission, 6)}
    if q.ior is not None:
        ext["KHR_materials_ior"] = {"ior": round(float(q.ior), 6)}
    if q.attenuation is not None and q.transmission > 0:
        distance, color, thick = q.attenuation
        ext["KHR_materials_volume"] = {"thicknessFactor": thick,
                                       "attenuationDistance": round(distance, 6),
                                       "attenuationColor": [round(c, 6) for c in color]}
    if not ext:
        entry.pop("extensions")
    extensions.update(ext)


def thickness(vertices) -> float:
    """KHR_materials_volume's thickness of a mesh (in its own units): the smallest side of
    its bounding box, the distance light travels through a convex solid at most."""
    v = np.asarray(vertices, dtype=float)
    return float((v.max(axis=0) - v.min(axis=0)).min()) if len(v) else 0.0


def directional(li: ir.Light):
    """A parallel light's direction (POV-Ray frame), or None for any other light."""
    if not li.parallel:
        return None
    aim = li.point_at if li.point_at is not None else \
        li.spotlight.point_at if li.spotlight is not None else np.zeros(3)
    return np.asarray(aim, dtype=float) - np.asarray(li.location, dtype=float)


def warn_lost(scene: ir.Scene, warn) -> None:
    """Warn once for each look of the scene that glTF cannot carry."""
    for li in scene.lights:
        if li.area is not None:
            warn("glTF has no area lights: this one is its centre point light "
                 "(its shadows are hard)", li.span)
        if li.spotlight is not None and li.spotlight.cylinder:
            warn("glTF has no cylinder lights: this one is a spot light", li.span)
        if li.fade_distance is not None or li.fade_power is not None:
            warn("glTF lights always fade with the square of the distance: fade_distance "
                 "and fade_power are not written", li.span)
        if li.looks_like is not None:
            warn("looks_like is not written to glTF (the light's shape is not a mesh there)",
                 li.span)
        if li.projected_through is not None:
            warn("glTF has no projected_through: the light shines everywhere", li.span)
    c = scene.camera
    if c.focal_blur is not None:
        warn("glTF cameras have no focal blur: it is left out", c.span)
    for f in ([scene.fog] if scene.fog is not None else []) + list(scene.fogs):
        warn("glTF has no fog: it is left out", f.span)
    if scene.sky_sphere is not None:
        warn("glTF has no sky_sphere: it is left out", scene.sky_sphere.span)
    for r in scene.rainbows:
        warn("glTF has no rainbow: it is left out", r.span)
    if scene.media:
        warn("glTF has no atmospheric media: they are left out", None)
    for n in _nodes(scene):
        m = n.material
        if m is not None and m.interior is not None and m.interior.media:
            warn("glTF has no media: the media inside this object are left out", n.span)
            break
    for n in _nodes(scene):
        if n.material is not None and _lit_from_behind(n.material):
            warn("glTF has no backside illumination: diffuse's second (backside) amount "
                 "is left out", n.span)
            break


def _lit_from_behind(m: ir.Material) -> bool:
    """Whether a finish of material `m` (or of its layers or texture_map) has a backside
    diffuse amount."""
    f = m.finish
    if f is not None and f.diffuse_back is not None and f.diffuse_back != 0:
        return True
    return any(_lit_from_behind(sub) for sub in list(m.layers) +
               [entry for _, entry in m.texture_map])


def _nodes(scene):
    """Every node of the scene, depth first (definitions' bodies after the objects)."""
    stack = list(reversed(scene.objects)) + [d.body for d in scene.definitions]
    while stack:
        n = stack.pop()
        yield n
        stack.extend(reversed(getattr(n, "children", None) or []))
        if getattr(n, "template", None) is not None:
            stack.append(n.template)
