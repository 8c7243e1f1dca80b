"""The camera, the lights (KHR_lights_punctual, in candela by light_intensity's rule)
and the surroundings (background, ambient light: the scene's extras) in glTF."""
from __future__ import annotations

import math

import numpy as np

from gencompile import ir
from gencompile.mesh import matrix_to_frame
from gencompile.pbr import ambient_weight, diffuse_weight

from . import gltf_looks
from .gltf_frames import look_at, node_transform


def camera_matrix(scene, scale) -> np.ndarray:
    """The camera node's 4x4 matrix (glTF frame and units)."""
    c = scene.camera
    up = c.sky if c.sky is not None else (c.up if c.up is not None else np.array([0.0, 1, 0]))
    s = np.diag([1.0, 1.0, -1.0])
    world = look_at(s @ c.location * scale, s @ c.look_at * scale, s @ up)
    post = matrix_to_frame(ir.compose(c.transforms), "gltf")
    post[:3, 3] *= scale
    return post @ world


def camera(scene, doc, roots, scale):
    """The perspective camera (gencompile.lowering made any other kind perspective)."""
    c = scene.camera
    # Without `right`, the SDL fits the image's aspect ratio (POV-Ray's 1.33 at 4:3), so
    # the glTF camera leaves aspectRatio to the viewport; an `angle` (POV-Ray's
    # horizontal view) is turned into yfov at the default 640x480.
    up_len = float(np.linalg.norm(c.up)) if c.up is not None else 1.0
    right_len = float(np.linalg.norm(c.right)) if c.right is not None else 1.33 * up_len
    aspect = right_len / up_len
    if c.angle is not None:
        hfov = c.angle
    else:
        hfov = math.degrees(2 * math.atan(right_len / 2))   # POV-Ray's direction length 1
    yfov = 2 * math.atan(math.tan(math.radians(hfov) / 2) / aspect)
    node = {"name": "camera", "camera": 0}
    node_transform(node, camera_matrix(scene, scale))
    perspective = {"yfov": yfov, "znear": 0.01 * scale}
    if c.right is not None:
        perspective["aspectRatio"] = aspect
    doc["cameras"] = [{"type": "perspective", "name": "camera", "perspective": perspective}]
    roots.append(len(doc["nodes"]))
    doc["nodes"].append(node)


def light_intensity(light: ir.Light, bounds, scale: float = 1.0,
                    diffuse: float = 0.6) -> float:
    """A POV-Ray light's KHR_lights_punctual intensity in candela (see the README).

    POV-Ray's lights do not fade with distance: a surface facing a light of colour c
    reflects pigment * c * diffuse whatever the distance. A punctual light's
    illuminance falls off as I/d^2, and viewers shade a Lambertian surface of albedo
    `pigment` with illuminance/pi, so the light gets I = c * diffuse * pi * d^2, with d
    the distance from the light to the centre of the box around the scene's meshes (in
    output units) and `diffuse` the scene's default finish's: the objects there are
    lit as brightly as in POV-Ray, nearer ones more, farther ones less.
    """
    peak = float(np.max(np.clip(np.broadcast_to(light.color.rgb, (3,)), 0, None)))
    if bounds is None:
        return peak
    centre = (bounds[0] + bounds[1]) / 2
    d = float(np.linalg.norm(np.asarray(light.location, dtype=float) - centre)) * scale
    return peak * diffuse * math.pi * max(d, 1e-3 * scale) ** 2


def lights(scene, doc, roots, scale, extensions, bounds):
    lights = []
    s = np.diag([1.0, 1.0, -1.0])
    diffuse = diffuse_weight(scene.default_finish)
    for k, li in enumerate(scene.lights):
        rgb = np.clip(np.broadcast_to(li.color.rgb, (3,)), 0, None)
        peak = float(rgb.max())
        entry = {"name": f"light{k}", "type": "point",
                 "color": [float(x) for x in (rgb / peak if peak > 0 else rgb)],
                 "intensity": round(light_intensity(li, bounds, scale, diffuse), 6)}
        node = {"name": f"light{k}", "extensions": {"KHR_lights_punctual": {"light": k}}}
        loc = s @ li.location * scale
        aim = gltf_looks.directional(li)
        if aim is not None:   # a parallel light: glTF's directional light shines along -z
            entry["type"] = "directional"
            entry["intensity"] = round(peak * diffuse * math.pi, 6)   # lux: no distance
            node_transform(node, look_at(loc, loc + s @ aim, np.array([0.0, 1, 0])))
        elif li.spotlight is not None:
            sp = li.spotlight
            outer = math.radians(min(sp.falloff if sp.falloff is not None else 45, 90))
            inner = math.radians(sp.radius if sp.radius is not None else 30)
            inner = min(inner, outer * 0.999)
            entry["type"] = "spot"
            entry["spot"] = {"innerConeAngle": inner, "outerConeAngle": outer}
            node_transform(node, look_at(loc, s @ sp.point_at * scale, np.array([0.0, 1, 0])))
        else:
            node["translation"] = [float(x) for x in loc]
        lights.append(entry)
        roots.append(len(doc["nodes"]))
        doc["nodes"].append(node)
    if lights:
        extensions.add("KHR_lights_punctual")
        doc["extensions"] = {"KHR_lights_punctual": {"lights": lights}}


def surroundings(scene, doc):
    """The background and ambient light, which glTF has no place for, kept as the
    scene's `extras` for tools that want them (viewers ignore them). `ambient` is the
    uniform light POV-Ray's ambient term adds: the default finish's ambient times the
    ambient light (0.1 x white unless set), which a viewer's environment of that radiance
    reproduces."""
    extras = {}
    if scene.background is not None:
        extras["background"] = [round(float(x), 6) for x in
                                np.broadcast_to(scene.background.rgb, (3,))]
    ambient = scene.settings.ambient_light if scene.settings is not None else None
    if ambient is not None:
        extras["ambient_light"] = [round(float(x), 6) for x in np.broadcast_to(ambient.rgb, (3,))]
    light = np.broadcast_to(ambient.rgb, (3,)) if ambient is not None else np.ones(3)
    extras["ambient"] = [round(float(x), 6) for x in
                         np.clip(light, 0, None) * ambient_weight(scene.default_finish)]
    doc["scenes"][0]["extras"] = extras
