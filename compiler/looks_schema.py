"""The schema of the looks of a scene: finishes, interiors and media, lights, cameras,
the environment (sky_sphere, fogs, rainbows) and global settings.

gencompile.schema_build puts these into the generated schema (`apply`); expansion is in
gencompile.expand.looks, SDL in gencompile.backends.pov_looks.
"""
from __future__ import annotations

N = {"$ref": "#/$defs/number"}
V = {"$ref": "#/$defs/vector"}
C = {"$ref": "#/$defs/color"}
B = {"type": "boolean"}
PIGMENT = {"$ref": "#/$defs/pigment"}
TRANSFORMS = {"translate": V, "rotate": V, "scale": V,
              "transform": {"type": "array", "items": {"$ref": "#/$defs/transform_step"}}}


def _obj(props: dict, required=(), **extra) -> dict:
    out = {"type": "object", "properties": props}
    if required:
        out["required"] = list(required)
    out["additionalProperties"] = False
    out.update(extra)
    return out


def _number_or_color(title):
    return {"title": title, "anyOf": [{"type": "number"}, C]}


# A colour with filter/transmit given by name: {color: Red, filter: 0.3, transmit: 0.2}.
COLOR_WITH_ALPHA = _obj({"color": C, "filter": N, "transmit": N}, ["color"],
                        title="colour with filter and transmit")

REFLECTION = {"title": "reflection (a number, a colour, or a block {min, max, fresnel, "
                       "falloff, exponent, metallic})",
              "anyOf": [{"type": "number"}, C,
                        _obj({"min": {"anyOf": [{"type": "number"}, C]},
                              "max": {"anyOf": [{"type": "number"}, C]}, "fresnel": B, "falloff": N,
                              "exponent": N, "metallic": N})]}

# POV-Ray 3.7's `diffuse AMOUNT, BACKSIDE`: the second amount lights a surface from behind
# (thin translucent objects: paper, leaves, curtains).
DIFFUSE = {"title": "diffuse (an amount, or [amount, backside amount])",
           "anyOf": [N, {"type": "array", "items": N, "minItems": 1}]}   # two: expansion says so

FINISH = {"title": "finish (a library name such as F_MetalE, or a mapping)",
          "anyOf": [{"type": "string"},
                    _obj({"base": {"type": "string"},
                          "ambient": _number_or_color("ambient (a number or a colour)"),
                          "diffuse": DIFFUSE,
                          "specular": N, "roughness": N, "brilliance": N,
                          "phong": N, "phong_size": N,
                          "reflection": REFLECTION,
                          "metallic": {"anyOf": [B, N]},
                          "emission": _number_or_color("emission (a number or a colour)"),
                          "crand": N,
                          "irid": {"anyOf": [N, _obj({"amount": N, "thickness": N,
                                                      "turbulence": N}, ["amount"])]},
                          "conserve_energy": B,
                          "albedo": {"type": "array", "uniqueItems": True, "minItems": 1,
                                     "items": {"enum": ["diffuse", "specular", "phong"]},
                                     "description": "which of diffuse, specular and phong "
                                     "are given as albedos (POV-Ray's `diffuse albedo 0.6`)"},
                          "subsurface": _obj({"translucency": C}, ["translucency"])})]}

NC = {"anyOf": [{"type": "number"}, C]}

MEDIA = _obj({"absorption": NC, "emission": NC,
              "scattering": _obj({"type": {"enum": [1, 2, 3, 4, 5]}, "color": NC,
                                  "eccentricity": N, "extinction": N}, ["type", "color"]),
              "density": {"anyOf": [{"type": "number"}, PIGMENT,
                                    {"type": "array", "minItems": 1,
                                     "items": {"anyOf": [{"type": "number"}, PIGMENT]}}]},
              "method": {"enum": [1, 2, 3]}, "intervals": N,
              "samples": {"anyOf": [N, {"type": "array", "items": N, "minItems": 2,
                                        "maxItems": 2}]},
              "confidence": N, "variance": N, "ratio": N, "jitter": N,
              "aa_level": N, "aa_threshold": N, **TRANSFORMS},
             title="media (emission, absorption, scattering, density)")

INTERIOR = _obj({"ior": N, "caustics": N, "dispersion": N, "dispersion_samples": N,
                 "fade_distance": N, "fade_power": N, "fade_color": C,
                 "media": {"anyOf": [{"$ref": "#/$defs/media"},
                                     {"type": "array", "items": {"$ref": "#/$defs/media"}}]}},
                title="interior (ior, caustics, dispersion, fade, media)")

AREA_LIGHT = _obj({"axis1": V, "axis2": V, "size1": N, "size2": N, "adaptive": N,
                   "jitter": B, "circular": B, "orient": B},
                  ["axis1", "axis2", "size1", "size2"])

LIGHT = _obj({"location": V, "color": C, "shadowless": B,
              "spotlight": _obj({"point_at": V, "radius": N, "falloff": N, "tightness": N,
                                 "cylinder": B}, ["point_at"]),
              "area_light": AREA_LIGHT,
              "fade_distance": N, "fade_power": N,
              "parallel": B, "point_at": V,
              "looks_like": {"$ref": "#/$defs/node"},
              "projected_through": {"$ref": "#/$defs/node"},
              "media_interaction": B, "media_attenuation": B,
              "photons": _obj({"reflection": B, "refraction": B, "area_light": B})},
             ["location"])

CAMERA_KINDS = ["perspective", "orthographic", "fisheye", "ultra_wide_angle", "omnimax",
                "panoramic", "cylinder", "spherical"]

CAMERA = _obj({"type": {"enum": CAMERA_KINDS},
               "cylinder_type": {"enum": [1, 2, 3, 4]},
               "location": V, "look_at": V, "angle": N, "up": V, "right": V, "sky": V,
               "direction": V,
               "focal_blur": _obj({"aperture": N, "focal_point": V,
                                   "blur_samples": {"anyOf": [N, {"type": "array", "items": N,
                                                                  "minItems": 2,
                                                                  "maxItems": 2}]},
                                   "confidence": N, "variance": N},
                                  ["aperture", "focal_point"]),
               "rotate": V, "translate": V,
               "transform": {"type": "array", "items": {"$ref": "#/$defs/transform_step"}},
               "normal": {"$ref": "#/$defs/normal"}})

FOG = _obj({"distance": N, "color": C, "type": {"enum": ["constant", "ground"]},
            "offset": N, "alt": N, "turbulence": V, "up": V,
            "octaves": N, "omega": N, "lambda": N, "turb_depth": N, **TRANSFORMS},
           ["distance", "color"])

SKY_SPHERE = {"title": "sky_sphere (a pigment, a list of pigment layers, or a mapping)",
              "anyOf": [PIGMENT, {"type": "array", "items": PIGMENT, "minItems": 1},
                        _obj({"pigment": {"anyOf": [PIGMENT, {"type": "array",
                                                              "items": PIGMENT,
                                                              "minItems": 1}]},
                              "emission": {"anyOf": [{"type": "number"}, C]},
                              **TRANSFORMS}, ["pigment"])]}

RAINBOW = _obj({"direction": V, "angle": N, "width": N, "distance": N,
                "color_map": {"type": "array", "minItems": 1,
                              "items": {"type": "array", "minItems": 2, "maxItems": 2,
                                        "prefixItems": [N, C]}},
                "jitter": N, "up": V, "arc_angle": N, "falloff_angle": N},
               ["direction", "angle", "width", "distance", "color_map"])

ENVIRONMENT = _obj({"background": C,
                    "fog": {"anyOf": [FOG, {"type": "array", "items": FOG, "minItems": 1}]},
                    "sky_sphere": SKY_SPHERE,
                    "media": {"anyOf": [{"$ref": "#/$defs/media"},
                                        {"type": "array", "items": {"$ref": "#/$defs/media"},
                                         "minItems": 1}]},
                    "rainbow": {"anyOf": [RAINBOW, {"type": "array", "items": RAINBOW,
                                                    "minItems": 1}]}})

PHOTONS = _obj({"spacing": N, "count": N, "gather": {"type": "array", "items": N,
                                                     "minItems": 2, "maxItems": 2},
                "media": N, "jitter": N, "max_trace_level": N, "adc_bailout": N,
                "autostop": N, "expand_thresholds": {"type": "array", "items": N,
                                                     "minItems": 2, "maxItems": 2},
                "radius": N})


OBJECT_PHOTONS = _obj({"target": {"anyOf": [B, N]}, "refraction": B, "reflection": B,
                       "collect": B, "pass_through": B},
                      title="photons of an object (target, refraction, reflection, collect, "
                            "pass_through)")


def apply(doc: dict, defs_before: dict, defs_after: dict, modifiers: dict) -> None:
    """Put the looks' schema into the generated document's parts (in place)."""
    modifiers["photons"] = OBJECT_PHOTONS
    color = defs_before["color"]
    if COLOR_WITH_ALPHA not in color["anyOf"]:
        color["anyOf"].append(COLOR_WITH_ALPHA)
    defs_before["finish"] = FINISH
    defs_before["media"] = MEDIA
    defs_before["interior"] = INTERIOR
    defs_after["camera"] = CAMERA
    defs_after["light"] = LIGHT
    props = doc["properties"]
    props["environment"] = ENVIRONMENT
    settings = props["settings"]["properties"]
    settings["photons"] = PHOTONS
    settings["charset"] = {"enum": ["ascii", "utf8", "sys"]}
    settings["max_intersections"] = N
    settings["irid_wavelength"] = C
    settings["number_of_waves"] = N
    settings["noise_generator"] = {"enum": [1, 2, 3]}
    settings["hf_gray_16"] = B
    settings["mm_per_unit"] = N
    settings["subsurface"] = _obj({"samples": {"type": "array", "items": N, "minItems": 2,
                                               "maxItems": 2}, "radiosity": B})
    parts = {"pigment": PIGMENT, "finish": {"$ref": "#/$defs/finish"},
             "normal": {"$ref": "#/$defs/normal"}}
    props["default"] = _obj(dict(parts, texture=_obj(dict(parts))),
                            description="POV-Ray's #default: the texture of objects that "
                            "give none, merged into the materials that leave parts open")
    props["version"] = {"type": "number", "minimum": 3.0, "maximum": 3.7,
                        "description": "POV-Ray's #version line (3.7 unless given); below "
                        "3.7 without assumed_gamma, POV-Ray turns gamma correction off"}
    rad = settings["radiosity"]["anyOf"][1]["properties"]
    for k in ("normal", "media", "always_sample"):
        rad[k] = B
    rad["max_sample"] = N      # save_file/load_file are not taken: a scene writes no files


def apply_to_material(defs: dict) -> None:
    """A material mapping's `interior` (after the patterns' material schema is in)."""
    defs["material"]["anyOf"][2]["properties"]["interior"] = {"$ref": "#/$defs/interior"}
