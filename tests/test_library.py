"""The library data (compiler/library_data.json): POV-Ray's include files as data.

The checked-in file is what tools/povray_library.py reads from POV-Ray's own include
files, and the SDL gencompile writes for a library texture renders like POV-Ray's own
`#include` of it.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

import gencompile
from gencompile import library
from gencompile.images import load_rgb, psnr

from conftest import ROOT, requires

INCLUDES = "/usr/share/povray-3.7/include"
needs_includes = requires(not os.path.exists(os.path.join(INCLUDES, "woods.inc")),
                          "povray-includes is installed with POV-Ray by `make setup`")
needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")

FILES = ("textures.inc", "woods.inc", "stones1.inc", "stones2.inc", "glass.inc", "golds.inc",
         "metals.inc", "skies.inc")


@needs_includes
def test_the_data_file_is_what_the_script_reads_from_the_include_files():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "povray_library.py")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    with open(library.DATA, encoding="utf-8") as f:
        assert f.read() == r.stdout, "regenerate: .venv/bin/python tools/povray_library.py --write"


def test_the_library_has_every_family_the_issue_names():
    tex, fin = library.textures(), library.finishes()
    assert all(f"T_Wood{i}" in tex for i in range(1, 36))
    assert all(f"T_Stone{i}" in tex for i in range(1, 45))
    assert sum(n.startswith("T_Grnt") for n in tex) >= 30
    assert {"Shiny", "Dull", "Glossy", "Phong_Glossy", "Luminous", "Mirror"} <= set(fin)
    assert {"T_Gold_1A", "T_Brass_5E", "T_Chrome_5E", "M_Glass", "Jade", "T_Cloud1"} <= \
        set(tex) | set(library.pigments())
    assert len(library.data()["sky_spheres"]) == 5
    assert library.textures()["T_Wood1"]["layers"][1]["pigment"]["lambda"] == 3.25


def _grid(names, by_value: bool, default: bool = False) -> str:
    """A grid of spheres, one per library texture: as a gencompile scene or as SDL that
    #includes POV-Ray's own files (with a scene-wide default finish after them)."""
    cols = 8
    spots = [((i % cols) - (cols - 1) / 2, (len(names) // cols) / 2 - i // cols)
             for i in range(len(names))]
    if by_value:
        objs = "".join(f"  - sphere: {{center: [{x * 1.1}, {y * 1.1}, 0], radius: 0.5}}\n"
                       f"    material: {n}\n" for n, (x, y) in zip(names, spots))
        return ("camera: {location: [0, 0, -14], look_at: [0, 0, 0], right: [1.3333333, 0, 0]}\n"
                "lights: [{location: [-20, 30, -40], color: White}]\n"
                "settings: {assumed_gamma: 1.0}\nenvironment: {background: [0.3, 0.3, 0.4]}\n"
                + ("default: {finish: {specular: 0.9, roughness: 0.002, ambient: 0.4}}\n"
                   if default else "") + "objects:\n" + objs)
    incs = "".join(f'#include "{f}"\n' for f in ("colors.inc",) + FILES)
    objs = "".join(f"sphere {{ <{x * 1.1}, {y * 1.1}, 0>, 0.5 {_keyword(n)} {{ {n} }} }}\n"
                   for n, (x, y) in zip(names, spots))
    return ("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n" + incs +
            "background { rgb <0.3, 0.3, 0.4> }\n"
            "camera { location <0, 0, -14> right <1.3333333, 0, 0> look_at <0, 0, 0> }\n"
            "light_source { <-20, 30, -40> color White }\n"
            + ("#default { finish { specular 0.9 roughness 0.002 ambient 0.4 } }\n"
               if default else "") + objs)


def _keyword(name: str) -> str:
    """A material (a texture with an interior) is used as `material`, others as texture."""
    return "material" if "sdl" in library.textures()[name] else "texture"


def _render(pov: str, png: str):
    r = subprocess.run(["povray", f"+I{os.path.basename(pov)}", f"+O{png}", "+W160", "+H120",
                        "-D", "+A0.3", "-J", "+WT1", "+FN"], cwd=os.path.dirname(pov),
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    return load_rgb(png)


# Every fourth texture of the library (each family is represented), 8 x 12 spheres each.
SAMPLE = sorted(library.textures())[::4]


@needs_povray
@needs_includes
@pytest.mark.parametrize("part", [0, 1])
def test_library_textures_render_like_povrays_own_include(part, tmp_path):
    names = SAMPLE[part::2]
    scene = tmp_path / "scene.yaml"
    scene.write_text(_grid(names, True), encoding="utf-8")
    ours = tmp_path / "ours.pov"
    gencompile.compile_to_file(str(scene), str(ours))
    assert "#include" not in ours.read_text(encoding="utf-8").replace('#include "colors.inc"', "")
    theirs = tmp_path / "theirs.pov"
    theirs.write_text(_grid(names, False), encoding="utf-8")
    a = _render(str(ours), str(tmp_path / "ours.png"))
    b = _render(str(theirs), str(tmp_path / "theirs.png"))
    assert psnr(a, b) >= 40


@needs_povray
@needs_includes
def test_library_textures_keep_their_finish_under_a_scene_default_finish(tmp_path):
    # a library texture has the finish it had when its file was included (POV-Ray's own
    # default for those that give none: T_Wood1, T_Stone1 ...), not the scene's #default
    names = ["T_Wood1", "T_Wood20", "T_Stone1", "T_Stone30", "T_Grnt5", "T_Gold_3C",
             "Chrome_Metal", "T_Cloud1"]
    scene = tmp_path / "scene.yaml"
    scene.write_text(_grid(names, True, default=True), encoding="utf-8")
    ours = tmp_path / "ours.pov"
    gencompile.compile_to_file(str(scene), str(ours))
    theirs = tmp_path / "theirs.pov"
    theirs.write_text(_grid(names, False, default=True), encoding="utf-8")
    assert psnr(_render(str(ours), str(tmp_path / "ours.png")),
                _render(str(theirs), str(tmp_path / "theirs.png"))) >= 40
