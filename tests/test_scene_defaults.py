"""The scene's default texture (POV-Ray's #default: pigment, finish, normal), `version`
(POV-Ray's #version line) and settings.hf_gray_16: SDL, the mesh backends, renders."""
import json
import os
import shutil


import gencompile
from gencompile.images import psnr

from conftest import ROOT, requires
from test_corpus import hand_written_psnr, render_pov

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
HEAD = "camera: {location: [0, 2, -5], look_at: [0, 0, 0]}\n"
OBJECTS = ("objects:\n"
           "  - sphere: {radius: 1}\n"                                         # no material
           "  - sphere: {radius: 1}\n    material: {finish: {phong: 1}}\n"     # a finish only
           "  - sphere: {radius: 1}\n    material: {pigment: Blue}\n"          # its own pigment
           "  - sphere: {radius: 1}\n    material: T_Gold_3C\n")               # a library texture


def compiled(text, target="pov"):
    return gencompile.compile(gencompile.load_string(HEAD + text, "d.yaml"), target)


def test_default_texture_is_written_as_povray_has_it():
    sdl = compiled("default: {pigment: Red, finish: {phong: 1, phong_size: 100}, "
                   "normal: {bumps: 0.3}}\n" + OBJECTS)
    assert "#default { pigment { color Red } finish { phong 1 phong_size 100 } " \
           "normal { bumps 0.3 } }" in sdl
    assert "sphere { <0, 0, 0>, 1 }" in sdl                    # POV-Ray gives it the default
    # the library texture, written by value, keeps its smooth surface
    assert "finish { ambient 0.1 diffuse 0.306" in sdl and "normal { bumps 0 }" in sdl
    # `texture` is the same default, given as one block
    same = compiled("default: {texture: {pigment: Red, finish: {phong: 1, phong_size: 100}, "
                    "normal: {bumps: 0.3}}}\n" + OBJECTS)
    assert same == sdl


def test_version_line_and_hf_gray_16():
    sdl = compiled("version: 3.6\nsettings: {hf_gray_16: true}\nobjects: []\n")
    assert sdl.splitlines()[1] == "#version 3.6;"
    assert "global_settings {\n  hf_gray_16\n}" in sdl
    assert "assumed_gamma" not in sdl            # POV-Ray then turns gamma correction off
    assert compiled("objects: []\n").splitlines()[1] == "#version 3.7;"


def _gltf_colours(text):
    doc = json.loads(compiled(text, "gltf"))
    out = []
    for node in doc["nodes"]:
        if "mesh" in node:
            mat = doc["materials"][doc["meshes"][node["mesh"]]["primitives"][0]["material"]]
            out.append([round(c, 4) for c in mat["pbrMetallicRoughness"]["baseColorFactor"]])
    return out


def test_mesh_targets_take_the_default_where_a_material_leaves_it_open():
    with_default = _gltf_colours("default: {pigment: Red, finish: {ambient: 0.2}}\n" + OBJECTS)
    without = _gltf_colours(OBJECTS)
    red, blue = [1, 0, 0, 1], [0, 0, 1, 1]
    assert with_default[:3] == [red, red, blue]
    assert with_default[3] == without[3]         # the library texture is its own
    assert without[:3] == [[1, 1, 1, 1], [1, 1, 1, 1], blue]
    mtl = compiled("default: {pigment: Red}\n" + OBJECTS, "obj")["scene.mtl"].decode()
    assert mtl.count("Kd 1 0 0") == 2 and "Kd 0 0 1" in mtl


@needs_povray
def test_default_texture_renders_like_hand_written_sdl(tmp_path):
    sdl = gencompile.compile(os.path.join(ROOT, "examples", "scene_defaults.yaml"))
    assert hand_written_psnr(sdl, "scene_defaults", tmp_path)[0] >= 40.0


@needs_povray
def test_version_3_6_renders_without_gamma_correction(tmp_path):
    # A 3.6 scene without assumed_gamma: POV-Ray 3.7 writes its colours uncorrected
    # (0.3 grey is 77 of 255), as the hand-written #version 3.6 scene does.
    text = ("version: 3.6\nenvironment: {background: [0.3, 0.3, 0.3]}\n"
            "lights: [{location: [5, 5, -5]}]\n"
            "objects:\n  - sphere: {radius: 1}\n    material: [0.5, 0.3, 0.1]\n")
    (tmp_path / "ours.pov").write_text(compiled(text))
    (tmp_path / "theirs.pov").write_text(
        "#version 3.6;\ncamera { location <0, 2, -5> look_at 0 }\nbackground { rgb 0.3 }\n"
        "light_source { <5, 5, -5> rgb 1 }\nsphere { 0, 1 pigment { rgb <0.5, 0.3, 0.1> } }\n")
    ours = render_pov(str(tmp_path / "ours.pov"), str(tmp_path / "ours.png"))
    theirs = render_pov(str(tmp_path / "theirs.pov"), str(tmp_path / "theirs.png"))
    assert ours[0, 0].tolist() == [77, 77, 77]
    assert psnr(theirs, ours) >= 40.0
