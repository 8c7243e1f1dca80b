"""Looks (issue 12 items 1, 2, 5, 6, 7): finishes, transparency, interiors and media,
the environment, lights and cameras: SDL, the glTF mapping, and renders against
hand-written SDL."""
import json
import math
import os
import shutil

import pytest

import gencompile

from conftest import ROOT, requires
from test_corpus import hand_written_psnr

HEAD = "camera: {location: [0, 2, -5], look_at: [0, 0, 0]}\n"
needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")


def sdl_of(text):
    return gencompile.compile(gencompile.load_string(HEAD + text, "l.yaml"))


def sphere_with(material):
    return sdl_of(f"objects:\n  - sphere: {{radius: 1}}\n    material: {material}\n")


def test_every_finish_keyword_is_written_as_povray_has_it():
    sdl = sphere_with("{finish: {phong: 1, phong_size: 20, specular: 0.5, roughness: 0.01, "
                      "metallic: 0.4, brilliance: 2, crand: 0.1, ambient: [0.1, 0.2, 0.3], "
                      "diffuse: 0.7, emission: 0.2, conserve_energy: true, "
                      "irid: {amount: 0.3, thickness: 0.4, turbulence: 0.5}, "
                      "reflection: {min: 0.1, max: [0.8, 0.7, 0.6], fresnel: true, "
                      "falloff: 2, exponent: 0.8, metallic: 0.5}}}")
    for part in ("phong 1", "phong_size 20", "specular 0.5", "roughness 0.01",
                 "metallic 0.4", "brilliance 2", "crand 0.1", "ambient rgb <0.1, 0.2, 0.3>",
                 "diffuse 0.7", "emission 0.2", "conserve_energy",
                 "irid { 0.3 thickness 0.4 turbulence 0.5 }",
                 "reflection { rgb <0.1, 0.1, 0.1>, rgb <0.8, 0.7, 0.6> fresnel on falloff 2 "
                 "exponent 0.8 metallic 0.5 }"):
        assert part in sdl, part
    assert "metallic }" not in sdl and "finish { metallic " not in sdl
    assert "finish { emission rgb <0.5, 0.5, 0> }" in sphere_with("{finish: {emission: Yellow*0.5}}")
    assert "reflection { rgb <0.2, 0.2, 0.2> }" in sphere_with("{finish: {reflection: {min: 0.2}}}")
    assert "finish { metallic }" in sphere_with("{finish: {metallic: true}}")
    # POV-Ray has no "conserve_energy off" (a parse error): false is its default, unwritten
    assert "finish {  }" in sphere_with("{finish: {conserve_energy: false}}")


def test_finishes_may_differ_per_instance_of_a_generator():
    sdl = sdl_of("objects:\n  - repeat: {k: {from: 1, to: 3}}\n    sphere: {center: [k, 0, 0], "
                 "radius: 0.3}\n    material: {pigment: Red, finish: {phong: 1, phong_size: 10*k, "
                 "ambient: \"[k/4, 0, 0]\", reflection: {min: 0, max: k/4}}}\n")
    for k in (1, 2, 3):
        assert (f"finish {{ ambient rgb <{k / 4:g}, 0, 0> reflection {{ rgb <0, 0, 0>, rgb "
                f"<{k / 4:g}, {k / 4:g}, {k / 4:g}> }} phong 1 phong_size {10 * k} }}") in sdl


def test_filter_and_transmit_in_colour_slots_and_interiors():
    sdl = sphere_with("{pigment: {color: Red, filter: 0.5, transmit: 0.25}, "
                      "interior: {ior: 1.33, caustics: 0.5, dispersion: 1.01, "
                      "dispersion_samples: 9, fade_distance: 2, fade_power: 1001, "
                      "fade_color: [0, 0.5, 1]}}")
    assert "pigment { rgbft <1, 0, 0, 0.5, 0.25> }" in sdl
    assert ("interior { ior 1.33 caustics 0.5 dispersion 1.01 fade_distance 2 fade_power "
            "1001 dispersion_samples 9 fade_color rgb <0, 0.5, 1> }") in sdl
    sdl = sdl_of("environment: {background: {color: White, transmit: 1}}\nobjects: []\n")
    assert "background { rgbft <1, 1, 1, 0, 1> }" in sdl


def test_media_in_a_hollow_object_and_in_the_atmosphere():
    sdl = sdl_of("environment:\n  media: {scattering: {type: 5, color: 0.1, eccentricity: 0.6, "
                 "extinction: 0.5}, samples: 3}\n"
                 "objects:\n  - sphere: {radius: 1}\n    hollow: true\n"
                 "    material: {pigment: {color: White, transmit: 1}, interior: {media: "
                 "[{emission: [1, 0.5, 0], density: [{pattern: bozo, color_map: [[0, White], "
                 "[1, Black]]}, 0.5]}, {absorption: 0.3, method: 2, intervals: 4}]}}\n")
    assert ("media { samples 3 scattering { 5, rgb <0.1, 0.1, 0.1> eccentricity 0.6 "
            "extinction 0.5 } }") in sdl
    assert ("interior { media { emission rgb <1, 0.5, 0> density { bozo color_map { [0 color "
            "White] [1 color Black] } } density { rgb <0.5, 0.5, 0.5> } } media { method 2 "
            "intervals 4 absorption rgb <0.3, 0.3, 0.3> } }") in sdl
    assert "hollow" in sdl


def test_lights_area_cylinder_fade_parallel_looks_like_projected_through():
    sdl = sdl_of("lights:\n"
                 "  - location: [0, 9, 0]\n"
                 "    area_light: {axis1: x, axis2: z, size1: 5, size2: 5, adaptive: 2, "
                 "jitter: true, circular: true, orient: true}\n"
                 "    fade_distance: 4\n    fade_power: 2\n"
                 "    media_interaction: false\n"
                 "    looks_like: {sphere: {radius: 0.2}, material: White}\n"
                 "  - location: [0, 9, 0]\n    spotlight: {point_at: 0, radius: 2, cylinder: true}\n"
                 "    projected_through: {box: {corner1: -1, corner2: 1}}\n"
                 "  - {location: [5, 9, 0], parallel: true, point_at: [0, 0, 1]}\n"
                 "objects: []\n")
    assert ("light_source {\n  <0, 9, 0>\n  color White\n  area_light <1, 0, 0>, <0, 0, 1>, "
            "5, 5\n  adaptive 2\n  jitter circular orient\n  fade_distance 4\n  fade_power 2\n"
            "  media_interaction off\n  looks_like {\n    sphere { <0, 0, 0>, 1") in sdl.replace(
                "sphere { <0, 0, 0>, 0.2", "sphere { <0, 0, 0>, 1")
    assert "  cylinder\n  radius 2\n  point_at <0, 0, 0>\n  projected_through {\n    box" in sdl
    assert "  parallel\n  point_at <0, 0, 1>\n" in sdl


def test_camera_projections_direction_focal_blur_and_the_image_size():
    sdl = sdl_of("objects: []\n").split("camera {")[1]
    assert "look_at <0, 0, 0>" in sdl
    text = ("camera: {type: cylinder, cylinder_type: 3, location: [0, 1, -5], direction: "
            "[0, 0, 2], up: y*image_height/240, right: x*image_width/image_height, "
            "focal_blur: {aperture: 0.5, focal_point: [0, 0, 1], blur_samples: [10, 40], "
            "confidence: 0.9, variance: 0.01}}\nobjects: []\n")
    sdl = gencompile.compile(gencompile.load_string(text, "c.yaml"))
    assert ("camera {\n  cylinder 3\n  location <0, 1, -5>\n  direction <0, 0, 2>\n"
            "  up ((y * image_height) / 240)\n  right ((x * image_width) / image_height)\n"
            "  aperture 0.5\n  focal_point <0, 0, 1>\n  blur_samples 10, 40\n"
            "  confidence 0.9\n  variance 0.01\n}") in sdl   # no look_at: along direction
    scene = gencompile.build(gencompile.load_string(text, "c.yaml"))
    assert scene.camera.right.tolist() == pytest.approx([640 / 480, 0, 0])   # at 640x480
    assert scene.camera.up.tolist() == pytest.approx([0, 2, 0])


@needs_povray
def test_the_image_size_in_the_camera_fits_any_picture(tmp_path):
    # One SDL rendered at 4:3 and at 2:1 keeps a sphere round: its width in pixels over
    # its height is 1 at both (a fixed `right` would stretch it at 2:1).
    text = ("camera: {location: [0, 0, -12], right: x*image_width/image_height, angle: 30}\n"
            "lights:\n  - {location: [0, 0, -9]}\nsettings: {ambient_light: White}\n"
            "objects:\n  - sphere: {radius: 1}\n    material: {pigment: White, finish: "
            "{ambient: 1, diffuse: 0}}\n")
    pov = tmp_path / "round.pov"
    pov.write_text(gencompile.compile(gencompile.load_string(text, "r.yaml")))
    import subprocess

    import numpy as np

    from gencompile.images import load_rgb
    for w, h in ((160, 120), (200, 100)):
        png = tmp_path / f"r{w}.png"
        subprocess.run(["povray", f"+I{pov}", f"+O{png}", f"+W{w}", f"+H{h}", "-D", "+WT1"],
                       check=True, capture_output=True)
        lit = load_rgb(str(png)).mean(axis=2) > 0.5
        rows, cols = np.nonzero(lit)
        ratio = (cols.max() - cols.min() + 1) / (rows.max() - rows.min() + 1)
        assert ratio == pytest.approx(1, abs=0.06), (w, h, ratio)


def test_environment_sky_sphere_fogs_rainbow_and_settings():
    sdl = sdl_of("settings:\n  charset: utf8\n  max_intersections: 128\n"
                 "  photons: {spacing: 0.02, autostop: 0, gather: [20, 100]}\n"
                 "  radiosity: {preset: Radiosity_Fast, normal: true, media: false}\n"
                 "environment:\n"
                 "  sky_sphere: {pigment: [{pattern: gradient_y, color_map: [[0, White], "
                 "[1, Blue]]}, [1, 1, 1, 0, 0.5]], emission: 0.5, rotate: [0, 30, 0]}\n"
                 "  fog:\n    - {distance: 5, color: White, turbulence: 0.2, octaves: 3, "
                 "omega: 0.4, lambda: 1.5, turb_depth: 0.3}\n    - {distance: 9, color: Red}\n"
                 "  rainbow: {direction: z, angle: 42, width: 4, distance: 100, arc_angle: 120, "
                 "falloff_angle: 30, color_map: [[0, Red], [1, Blue]]}\n"
                 "objects: []\n")
    assert "charset utf8\n  max_intersections 128\n" in sdl
    assert "photons {\n    spacing 0.02\n    autostop 0\n    gather 20, 100\n  }" in sdl
    assert "normal on\n    media off\n" in sdl
    assert ("sky_sphere {\n  pigment { gradient y color_map { [0 color White] [1 color Blue] } }"
            "\n  pigment { rgbft <1, 1, 1, 0, 0.5> }\n  emission rgb <0.5, 0.5, 0.5>\n"
            "  rotate <0, 30, 0>\n}") in sdl
    assert sdl.count("fog {") == 2
    assert "octaves 3\n  omega 0.4\n  lambda 1.5\n  turb_depth 0.3\n" in sdl
    assert ("rainbow {\n  direction <0, 0, 1>\n  angle 42\n  width 4\n  distance 100\n"
            "  arc_angle 120\n  falloff_angle 30\n") in sdl


@needs_povray
def test_povray_parses_the_sdl_of_every_looks_keyword(tmp_path):
    # One scene with every key of finishes, interiors, media, lights, cameras, the
    # environment and settings: POV-Ray must parse it and render without a parse error
    # (it rejected `conserve_energy off`, a light's `area_light on` and `split_union`).
    import subprocess
    pov = tmp_path / "every.pov"
    gencompile.compile_to_file(os.path.join(ROOT, "tests", "looks", "every_keyword.yaml"), str(pov))
    r = subprocess.run(["povray", f"+I{pov}", f"+O{tmp_path / 'every.png'}", "+W16", "+H12",
                        "-D", "+WT1"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "Parse Error" not in r.stderr, r.stderr[-2000:]
    assert "Parse Warning" not in r.stderr.replace(
        "Parse Warning: 'max_intersections' is no longer needed", "")


# ---------------------------------------------------------------- glTF


def gltf_of(name):
    res = gencompile.compile_result(os.path.join(ROOT, "examples", name + ".yaml"), "gltf")
    return json.loads(res.output), [w.message for w in res.warnings]


def test_gltf_materials_map_finishes_transmission_ior_and_volume():
    doc, warnings = gltf_of("finishes")
    mats = doc["materials"]
    plastic = next(m for m in mats if m["pbrMetallicRoughness"]["baseColorFactor"][:3] == [0.85, 0.15, 0.1])
    assert plastic["pbrMetallicRoughness"]["roughnessFactor"] == pytest.approx(math.sqrt(2 / 62), abs=1e-6)
    metal = next(m for m in mats if m["pbrMetallicRoughness"]["baseColorFactor"][:3] == [0.9, 0.7, 0.3])
    share = (1.6 / 3) / (1.6 / 3 + 0.3 * 3 / (3 + 2))   # reflection's max over it + d'
    assert metal["pbrMetallicRoughness"]["metallicFactor"] == pytest.approx(0.8 * share, abs=1e-6)
    glow = next(m for m in mats if m["pbrMetallicRoughness"]["baseColorFactor"][:3] == [1, 0.85, 0.4])
    assert glow["emissiveFactor"] == pytest.approx([0.5, 0.2975, 0.04])
    glass = next(m for m in mats if "KHR_materials_transmission" in m.get("extensions", {}))
    ext = glass["extensions"]
    assert ext["KHR_materials_transmission"] == {"transmissionFactor": 0.9}
    assert ext["KHR_materials_ior"] == {"ior": 1.5}
    assert ext["KHR_materials_volume"]["attenuationDistance"] == 1.5
    assert ext["KHR_materials_volume"]["attenuationColor"] == [0.2, 0.8, 0.5]
    assert ext["KHR_materials_volume"]["thicknessFactor"] == pytest.approx(1.6, abs=0.01)   # its diameter
    assert glass["pbrMetallicRoughness"]["metallicFactor"] == 0   # a Fresnel reflection: dielectric
    assert {"KHR_materials_transmission", "KHR_materials_ior",
            "KHR_materials_volume"} <= set(doc["extensionsUsed"])
    assert "glTF has no area lights: this one is its centre point light (its shadows are hard)" in warnings
    assert "glTF has no media: the media inside this object are left out" in warnings
    light = doc["extensions"]["KHR_lights_punctual"]["lights"][0]
    assert light["type"] == "point"
    assert doc["nodes"][-2]["translation"] == [-4, 8, 6]       # the area light's centre


def test_gltf_lights_and_what_glTF_cannot_carry():
    doc, warnings = gltf_of("sky_and_lights")
    lights = doc["extensions"]["KHR_lights_punctual"]["lights"]
    assert [li["type"] for li in lights] == ["directional", "spot", "spot"]
    assert sorted(warnings) == sorted([
        "glTF has no fog: it is left out", "glTF has no sky_sphere: it is left out",
        "glTF has no rainbow: it is left out",
        "glTF has no cylinder lights: this one is a spot light",
        "glTF lights always fade with the square of the distance: fade_distance and "
        "fade_power are not written",
        "looks_like is not written to glTF (the light's shape is not a mesh there)",
        "an infinite plane outside intersection or difference has no finite mesh; it is left out"])


# ---------------------------------------------------------------- renders


@needs_povray
@pytest.mark.parametrize("name", ["finishes", "sky_and_lights"])
def test_example_renders_like_hand_written_sdl(name, tmp_path):
    sdl = gencompile.compile(os.path.join(ROOT, "examples", name + ".yaml"))
    assert hand_written_psnr(sdl, name, tmp_path)[0] >= 40.0
