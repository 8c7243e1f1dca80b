"""Patterns, modifiers, maps and layered textures (compiler/patterns.py): every pattern of
the registry parses in POV-Ray, a scene using them renders like hand-written SDL, and the
mesh backends get the documented approximation with a warning."""
from __future__ import annotations

import json
import os
import shutil
import subprocess

import pytest

import gencompile
from gencompile import patterns as reg
from gencompile.images import load_rgb, psnr

from conftest import requires

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")

HEAD = ("camera: {location: [0, 0, -6], look_at: [0, 0, 0], right: [1.3333333, 0, 0]}\n"
        "lights: [{location: [-10, 20, -30], color: White}]\nsettings: {assumed_gamma: 1.0}\n")
ARGS = {"gradient": "direction: [1, 1, 0], ", "mandel": "iterations: 20, ",
        "julia": "complex: [0.3, 0.5], iterations: 20, ", "spiral1": "arms: 3, ",
        "spiral2": "arms: 3, ", "brick": "brick_size: [1, 0.5, 0.5], mortar: 0.1, ",
        "crackle": "form: [1, 0, 0], metric: 2, solid: true, ", "quilted": "control0: 0.5, ",
        "agate": "agate_turb: 0.5, ", "facets": "size: 0.2, "}


def _entries(p: reg.Pattern) -> str:
    n = p.entries or 2
    pos = (lambda i: i + 1) if p.name == "average" else (lambda i: round(i / max(n - 1, 1), 2))
    return ", ".join(f"[{pos(i)}, [{i / n:.2f}, 0.5, {1 - i / n:.2f}]]" for i in range(n))


def _compile(text: str, tmp_path, name="scene.yaml", target="pov"):
    scene = tmp_path / name
    scene.write_text(text, encoding="utf-8")
    out = tmp_path / ("out." + target)
    result = gencompile.compile_to_file(str(scene), str(out), target=target)
    return out, result


def _render(pov, png, size=(160, 120)):
    r = subprocess.run(["povray", f"+I{os.path.basename(pov)}", f"+O{png}", f"+W{size[0]}",
                        f"+H{size[1]}", "-D", "+A0.3", "-J", "+WT1", "+FN"],
                       cwd=os.path.dirname(pov), capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    return load_rgb(png)


@needs_povray
def test_every_registered_pattern_is_sdl_povray_parses(tmp_path):
    objs = []
    for name, p in reg.PATTERNS.items():
        args = ARGS.get(name, "")
        if "pigment" in p.uses:
            objs.append(f"  - sphere: {{radius: 0.1}}\n    material: {{pigment: {{pattern: {name}, "
                        f"{args}{'pigment' if name == 'average' else 'color'}_map: "
                        f"[{_entries(p)}], turbulence: 0.2, octaves: 3, "
                        "warp: [{repeat: x, offset: [0, 1, 0]}]}}\n")
        if "normal" in p.uses:
            nmap = ", normal_map: [[1, {bumps: 1}], [2, {dents: 1}]]" if name == "average" else ""
            amount = "" if name == "average" else ", amount: 0.5"
            objs.append(f"  - sphere: {{radius: 0.1}}\n    material: {{normal: {{pattern: {name}, "
                        f"{args.rstrip(', ')}{', ' if args else ''}frequency: 2{amount}{nmap}}}}}\n"
                        .replace(", , ", ", "))
        objs.append(f"  - sphere: {{radius: 0.1}}\n    material: {{pattern: {name}, {args}"
                    f"texture_map: [{_entries(p).replace(', 0.5, ', ', 0.4, ')}]}}\n"
                    if "texture" in p.uses else "")
    out, _ = _compile(HEAD + "objects:\n" + "".join(objs), tmp_path)
    text = out.read_text(encoding="utf-8")
    assert "bump_size 0.5" in text and "brick" in text and "julia <0.3, 0.5>, 20" in text
    _render(str(out), str(tmp_path / "out.png"), (16, 12))   # POV-Ray parses every one


SCENE = HEAD + """objects:
  - sphere: {center: [-2, 0.8, 0], radius: 0.9}
    material:
      pigment: {pattern: gradient, direction: [1, 1, 0], color_map: [[0, Navy], [1, [1, 0.9, 0.3]]],
                waveform: triangle_wave, warp: [{turbulence: [0.5, 0.3, 0.5], octaves: 4}], scale: 0.5}
      finish: {phong: 0.8, phong_size: 80}
  - sphere: {center: [0, 0.8, 0], radius: 0.9}
    material:
      pigment: {pattern: bozo, turbulence: 0.3, scale: 0.6,
                pigment_map: [[0.3, White], [0.7, {pattern: hexagon, color_map: [[0, Red], [0, White], [0, Blue]], scale: 0.15}]]}
  - sphere: {center: [2, 0.8, 0], radius: 0.9}
    material:
      pigment: White
      normal: {pattern: average, normal_map: [[1, {pattern: gradient, direction: x, amount: 3, waveform: scallop_wave, scale: 0.3}], [2, {waves: 1, frequency: 4}]]}
  - box: {corner1: [-3, -1.5, -1], corner2: [-1, -0.3, 1]}
    material: {pattern: checker, scale: 0.5, texture_map: [[0, Red], [1, {pigment: Yellow, finish: {phong: 1}}]]}
  - box: {corner1: [-0.8, -1.5, -1], corner2: [0.8, -0.3, 1]}
    material:
      layers:
        - {pigment: {pattern: brick, brick_size: [0.5, 0.25, 0.25], mortar: 0.05, color_map: [[0, Gray], [1, Brown]]}}
        - {pigment: {pattern: spotted, color_map: [[0, [0, 0.4, 0, 0, 0.3]], [1, [1, 1, 1, 0, 1]]], scale: 0.2}}
  - box: {corner1: [1, -1.5, -1], corner2: [3, -0.3, 1]}
    material: T_Wood1
"""

HANDWRITTEN = """#version 3.7;
#include "colors.inc"
#include "woods.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> right <1.3333333, 0, 0> look_at <0, 0, 0> }
light_source { <-10, 20, -30> color White }
sphere { <-2, 0.8, 0>, 0.9
  pigment { gradient <1, 1, 0> color_map { [0 color Navy] [1 rgb <1, 0.9, 0.3>] }
            triangle_wave warp { turbulence <0.5, 0.3, 0.5> octaves 4 } scale 0.5 }
  finish { phong 0.8 phong_size 80 } }
sphere { <0, 0.8, 0>, 0.9
  pigment { bozo pigment_map { [0.3 color White]
                               [0.7 hexagon color Red, color White, color Blue scale 0.15] }
            turbulence 0.3 scale 0.6 } }
sphere { <2, 0.8, 0>, 0.9 pigment { White }
  normal { average normal_map { [1 gradient x, 3 scallop_wave scale 0.3]
                                [2 waves 1 frequency 4] } } }
box { <-3, -1.5, -1>, <-1, -0.3, 1>
  texture { checker texture { pigment { Red } } texture { pigment { Yellow } finish { phong 1 } }
            scale 0.5 } }
box { <-0.8, -1.5, -1>, <0.8, -0.3, 1>
  texture { pigment { brick color Gray color Brown brick_size <0.5, 0.25, 0.25> mortar 0.05 } }
  texture { pigment { spotted color_map { [0 rgbt <0, 0.4, 0, 0.3>] [1 rgbt <1, 1, 1, 1>] }
                      scale 0.2 } } }
box { <1, -1.5, -1>, <3, -0.3, 1> texture { T_Wood1 } }
"""


@needs_povray
def test_patterns_maps_and_layers_render_like_handwritten_sdl(tmp_path):
    out, _ = _compile(SCENE, tmp_path)
    hand = tmp_path / "hand.pov"
    hand.write_text(HANDWRITTEN, encoding="utf-8")
    a = _render(str(out), str(tmp_path / "ours.png"))
    b = _render(str(hand), str(tmp_path / "hand.png"))
    assert psnr(a, b) >= 40
    # and the comparison can fail: a gradient along another vector is seen
    wrong = SCENE.replace("direction: [1, 1, 0]", "direction: [0, 1, 0]")
    assert wrong != SCENE
    out2, _ = _compile(wrong, tmp_path, "wrong.yaml")
    assert psnr(_render(str(out2), str(tmp_path / "wrong.png")), b) < 40


def test_mesh_targets_get_the_mean_colour_and_a_warning(tmp_path):
    text = HEAD + ("objects:\n  - sphere: {radius: 1}\n    material: {pigment: {pattern: bozo, "
                   "color_map: [[0, [1, 0, 0]], [1, [0, 0, 1]]]}}\n"
                   "  - sphere: {radius: 1, center: [3, 0, 0]}\n    material: {pattern: checker, "
                   "texture_map: [[0, [1, 1, 0]], [1, [0, 0, 0]]]}\n")
    scene = tmp_path / "s.yaml"
    scene.write_text(text, encoding="utf-8")
    out = tmp_path / "s.gltf"
    result = gencompile.compile_to_file(str(scene), str(out), target="gltf")
    doc = json.loads(out.read_text(encoding="utf-8"))
    colours = sorted(m["pbrMetallicRoughness"]["baseColorFactor"][:3] for m in doc["materials"])
    assert colours == [[0.5, 0.0, 0.5], [0.5, 0.5, 0.0]]
    messages = [w.message for w in result.warnings]
    assert any("pattern bozo" in m and "mean colour" in m for m in messages)
    assert any("texture_map of pattern checker" in m for m in messages)


def test_a_layered_library_texture_takes_no_override(tmp_path):
    scene = tmp_path / "s.yaml"
    scene.write_text(HEAD + "objects:\n  - sphere: {radius: 1}\n    material: {base: T_Wood1, "
                     "pigment: Red}\n", encoding="utf-8")
    with pytest.raises(gencompile.GenCompileError, match="layered or texture_map"):
        gencompile.compile_to_file(str(scene), str(tmp_path / "s.pov"))


def test_library_pigments_and_finishes_are_names_too(tmp_path):
    out, _ = _compile(HEAD + "objects:\n  - sphere: {radius: 1}\n    material: {pigment: Jade, "
                      "finish: Phong_Glossy}\n", tmp_path)
    text = out.read_text(encoding="utf-8")
    assert "marble" in text and "phong 1 phong_size 300" in text and "#include" not in \
        text.replace('#include "colors.inc"', "")


def _checker_png(path):
    from PIL import Image
    im = Image.new("RGB", (8, 8))
    for i in range(8):
        for j in range(8):
            im.putpixel((i, j), (255 * (i % 2), 128, 255 * (j % 2)))
    im.save(path)


IMAGE_SCENE = HEAD + """objects:
  - box: {corner1: [-2, -1, 0], corner2: [0, 1, 1]}
    material: {pigment: {image_map: {file: tex.png, interpolate: 2}, scale: 2, translate: [-2, -1, 0]}}
  - sphere: {radius: 0.9, center: [1.2, 0, 0]}
    material: {pigment: {image_map: {file: tex.png, map_type: spherical}, rotate: [0, 30, 0]}}
"""


@needs_povray
def test_image_map_renders_like_handwritten_sdl(tmp_path):
    _checker_png(tmp_path / "tex.png")
    out, _ = _compile(IMAGE_SCENE, tmp_path)
    hand = tmp_path / "hand.pov"
    hand.write_text(f"""#version 3.7;
global_settings {{ assumed_gamma 1.0 }}
camera {{ location <0, 0, -6> right <1.3333333, 0, 0> look_at <0, 0, 0> }}
light_source {{ <-10, 20, -30> color rgb 1 }}
box {{ <-2, -1, 0>, <0, 1, 1> pigment {{ image_map {{ png "{tmp_path}/tex.png" interpolate 2 }}
      scale 2 translate <-2, -1, 0> }} }}
sphere {{ <1.2, 0, 0>, 0.9 pigment {{ image_map {{ png "{tmp_path}/tex.png" map_type 1 }}
      rotate <0, 30, 0> }} }}
""", encoding="utf-8")
    assert psnr(_render(str(out), str(tmp_path / "ours.png")),
                _render(str(hand), str(tmp_path / "hand.png"))) >= 40


def test_image_map_files_stay_in_the_scene_folder_and_mesh_targets_get_the_mean(tmp_path):
    _checker_png(tmp_path / "tex.png")
    # a torus map (glTF and OBJ make the others textures: tests/test_gltf_textures.py)
    _, r = _compile(IMAGE_SCENE.replace("spherical", "torus"), tmp_path, target="gltf")
    assert any("image_map" in w.message for w in r.warnings)
    assert any(d[0].endswith("tex.png") for d in r.dependencies)
    for bad, message in (("../tex.png", "outside the scene's folder"),
                         ("none.png", "No such file")):
        (tmp_path / "bad.yaml").write_text(IMAGE_SCENE.replace("tex.png, interpolate",
                                                                f"{bad}, interpolate"))
        with pytest.raises(gencompile.GenCompileError, match=message) as e:
            gencompile.compile_to_file(str(tmp_path / "bad.yaml"), str(tmp_path / "bad.pov"))
        assert e.value.span.line == 6
        assert not (tmp_path / "bad.pov").exists()


@pytest.mark.parametrize("material", [
    '{pigment: {pattern: bozo, color_map: [[0, "[t/3, 0, 0]"], [1, Blue]]}}',
    '{pigment: {pattern: bozo, pigment_map: [[0, "[t/3, 0, 0]"], [1, Blue]]}}',
    '{layers: [{pigment: "[t/3, 0, 0]"}, {pigment: Blue}]}',
    '{pattern: checker, texture_map: [[0, "[t/3, 0, 0]"], [1, Blue]]}'])
def test_colours_per_instance_inside_maps_and_layers(material, tmp_path):
    text = ("objects:\n  - repeat: {t: {from: 0, to: 3}}\n    sphere: {center: [t, 0, 0], "
            f"radius: 0.3}}\n    material: {material}\n")
    out, _ = _compile(text, tmp_path)
    sdl = out.read_text(encoding="utf-8")
    assert "rgb <0.33333333, 0, 0>" in sdl and "rgb <1, 0, 0>" in sdl
    _compile(text, tmp_path, target="glb")
