"""skies.inc's sky spheres (S_Cloud1 ... S_Cloud5) by name, as data: SDL writes their
values and renders as POV-Ray's own #include does."""
import shutil

import pytest

import gencompile
from gencompile import library

from conftest import requires
from test_corpus import sdl_psnr

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
SCENE = ("settings: {assumed_gamma: 1.0}\n"
         "camera: {location: [0, 1, -4], look_at: [0, 2, 0], angle: 70}\n"
         "environment: {sky_sphere: NAME}\nobjects: []\n")


@pytest.mark.parametrize("name", ["S_Cloud1", "S_Cloud2", "S_Cloud3", "S_Cloud4", "S_Cloud5"])
def test_a_library_sky_sphere_is_written_by_value(name):
    sdl = gencompile.compile(gencompile.load_string(SCENE.replace("NAME", name), "s.yaml"))
    assert "sky_sphere {" in sdl and "#include \"skies.inc\"" not in sdl
    layers = library.sky_spheres()[name]
    assert sdl.split("sky_sphere {", 1)[1].count("pigment {") == len(layers)


@needs_povray
@pytest.mark.parametrize("name", ["S_Cloud1", "S_Cloud5"])
def test_a_library_sky_sphere_renders_like_povrays_include(name, tmp_path):
    ours = gencompile.compile(gencompile.load_string(SCENE.replace("NAME", name), "s.yaml"))
    theirs = ('#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n'
              '#include "colors.inc"\n#include "skies.inc"\n'
              "camera { location <0, 1, -4> right 1.33*x*(image_width/image_height)/(4/3) "
              f"angle 70 look_at <0, 2, 0> }}\nsky_sphere {{ {name} }}\n")
    value, ours_image, _ = sdl_psnr(ours, theirs, tmp_path)
    assert value >= 40
    assert float(ours_image.std()) > 5
