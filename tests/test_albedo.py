"""Finish albedos (`diffuse albedo 0.7`), subsurface translucency, and the subsurface
global settings (mm_per_unit, samples): SDL as POV-Ray has it, a render against
hand-written SDL, and the errors."""
import shutil

import pytest

import gencompile
from gencompile.diagnostics import ExpandError

from conftest import requires
from test_corpus import hand_written_psnr

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
SCENE = """settings: {assumed_gamma: 1.0, mm_per_unit: 20, subsurface: {samples: [20, 10]}}
camera: {location: [0, 1, -4], look_at: 0}
lights: [{location: [-5, 6, -5], color: [1, 1, 1]}]
objects:
  - plane: {normal: y, distance: -1}
    material: [0.6, 0.6, 0.6]
  - sphere: {center: [-1.1, 0, 0], radius: 0.9}
    material:
      pigment: [0.9, 0.5, 0.3]
      finish: {diffuse: 0.7, brilliance: 2, phong: 0.5, phong_size: 30, albedo: [diffuse, phong]}
  - sphere: {center: [1.1, 0, 0], radius: 0.9}
    material:
      pigment: [0.9, 0.8, 0.6]
      finish: {diffuse: 0.6, specular: 0.3, roughness: 0.02,
               subsurface: {translucency: [1, 0.6, 0.3]}}
      interior: {ior: 1.4}
"""


def sdl_of(text):
    return gencompile.compile(gencompile.load_string("camera: {location: [0, 0, -5]}\n" + text,
                                                     "a.yaml"))


def test_albedo_and_subsurface_are_written_as_povray_has_them():
    sdl = gencompile.compile(gencompile.load_string(SCENE, "a.yaml"))
    assert "finish { diffuse albedo 0.7 brilliance 2 phong albedo 0.5 phong_size 30 }" in sdl
    assert "subsurface { translucency rgb <1, 0.6, 0.3> }" in sdl
    assert "  mm_per_unit 20\n  subsurface { samples 20, 10 }\n" in sdl
    rad = sdl_of("settings: {radiosity: {count: 20, max_sample: 1.5}}\nobjects: []\n")
    assert "max_sample 1.5" in rad


def test_albedo_names_what_the_finish_gives():
    with pytest.raises(ExpandError) as e:
        sdl_of("objects:\n  - sphere: {radius: 1}\n"
               "    material: {finish: {diffuse: 0.6, albedo: [diffuse, specular]}}\n")
    assert "albedo names specular, which this finish does not give" in str(e.value)
    assert (e.value.span.line, e.value.span.column) == (4, 57)


@needs_povray
def test_albedo_and_subsurface_render_like_hand_written_sdl(tmp_path):
    sdl = gencompile.compile(gencompile.load_string(SCENE, "a.yaml"))
    assert hand_written_psnr(sdl, "albedo", tmp_path)[0] >= 40.0
