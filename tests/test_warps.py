"""The mapping warps (planar, cylindrical, spherical, toroidal, cubic): SDL as POV-Ray
has it, and a render against hand-written SDL."""
import shutil

import pytest

import gencompile
from gencompile.diagnostics import GenCompileError

from conftest import requires
from test_corpus import hand_written_psnr

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
SCENE = """settings: {assumed_gamma: 1.0}
camera: {location: [0, 0.5, -5], look_at: 0}
lights: [{location: [5, 5, -5], color: [1, 1, 1]}]
objects:
  - sphere: {center: [-1.3, 0, 0], radius: 1}
    material:
      pigment: {pattern: checker, color_map: [[0, White], [1, Black]], scale: 0.2,
                warp: [{spherical: true, orientation: y, dist_exp: 1}]}
  - cylinder: {base: [1.3, -1, 0], cap: [1.3, 1, 0], radius: 0.9}
    material:
      pigment: {pattern: checker, color_map: [[0, Red], [1, White]], scale: 0.25,
                warp: [{cylindrical: true, orientation: y}]}
  - torus: {major: 0.7, minor: 0.25}
    rotate: -60*x
    translate: -1.5*y
    material:
      pigment: {pattern: checker, color_map: [[0, Blue], [1, Yellow]], scale: [0.5, 0.1, 1],
                warp: [{toroidal: true, orientation: y, major_radius: 0.7}]}
  - plane: {normal: z, distance: 2}
    material:
      pigment: {pattern: hexagon, color_map: [[0, Gray], [0, White], [0, Orange]], scale: 0.3,
                warp: [{planar: z, distance: 0.3}, {cubic: true}]}
"""


def test_mapping_warps_are_written_as_povray_has_them():
    sdl = gencompile.compile(gencompile.load_string(SCENE, "w.yaml"))
    assert "warp { spherical orientation <0, 1, 0> dist_exp 1 }" in sdl
    assert "warp { cylindrical orientation <0, 1, 0> }" in sdl
    assert "warp { toroidal orientation <0, 1, 0> major_radius 0.7 }" in sdl
    assert "warp { planar <0, 0, 1>, 0.3 } warp { cubic }" in sdl


def test_a_warp_is_one_kind_of_warp():
    bad = SCENE.replace("{cylindrical: true, orientation: y}", "{cylindrical: true, planar: y}")
    with pytest.raises(GenCompileError):
        gencompile.compile(gencompile.load_string(bad, "w.yaml"))


@needs_povray
def test_mapping_warps_render_like_hand_written_sdl(tmp_path):
    sdl = gencompile.compile(gencompile.load_string(SCENE, "w.yaml"))
    assert hand_written_psnr(sdl, "warps", tmp_path)[0] >= 40.0
