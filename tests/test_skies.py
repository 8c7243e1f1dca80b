"""skies.inc's sky spheres (S_Cloud1 ... S_Cloud5) by name, as data: SDL writes their
values and renders as POV-Ray's own #include does."""
import shutil
import subprocess

import pytest

import gencompile
from gencompile import library
from gencompile.images import load_rgb, psnr

from conftest import requires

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
    images = []
    for label, sdl in (("ours", ours), ("theirs", theirs)):
        (tmp_path / f"{label}.pov").write_text(sdl)
        subprocess.run(["povray", f"+I{label}.pov", f"+O{label}.png", "+W160", "+H120", "-D",
                        "+WT1", "+FN"], cwd=tmp_path, capture_output=True, check=True, timeout=120)
        images.append(load_rgb(str(tmp_path / f"{label}.png")))
    assert psnr(*images) >= 40
    assert float(images[0].std()) > 5
