"""Diffuse backside illumination (issue 12 item 1): POV-Ray 3.7's `diffuse AMOUNT,
BACKSIDE` as `diffuse: [amount, backside]`: SDL as POV-Ray has it, a render against
hand-written SDL, the glTF warning, and the errors."""
import os
import shutil

import pytest

import gencompile
from gencompile.diagnostics import ExpandError
from gencompile.images import psnr

from conftest import ROOT, requires
from test_corpus import hand_written_psnr, render_pov

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
EXAMPLE = os.path.join(ROOT, "examples", "diffuse_back.yaml")


def sdl_of(material, extra=""):
    return gencompile.compile(gencompile.load_string(
        "camera: {location: [0, 0, -5]}\nobjects:\n" + extra +
        f"  - sphere: {{radius: 1}}\n    material: {material}\n", "b.yaml"))


def test_the_backside_amount_is_written_after_the_diffuse_amount():
    assert "finish { diffuse 0.6, 0.3 }" in sdl_of("{finish: {diffuse: [0.6, 0.3]}}")
    assert "finish { diffuse albedo 0.7, 0.2 brilliance 2 }" in \
        sdl_of("{finish: {diffuse: [0.7, 0.2], brilliance: 2, albedo: [diffuse]}}")
    assert "finish { diffuse 0.6 }" in sdl_of("{finish: {diffuse: 0.6}}")
    # as in POV-Ray (`finish { F_MetalE diffuse 0.5 }`), a new diffuse amount resets the
    # backside one; a library finish keeps its own
    sdl = sdl_of("{finish: {base: F_MetalE, diffuse: [0.5, 0.25]}}")
    assert "diffuse 0.5, 0.25" in sdl and "brilliance 6" in sdl


def test_the_amounts_may_differ_per_instance_of_a_generator():
    sdl = gencompile.compile(gencompile.load_string(
        "camera: {location: [0, 0, -5]}\nobjects:\n  - repeat: {i: {from: 0, to: 2}}\n"
        "    sphere: {center: [i, 0, 0], radius: 0.3}\n"
        "    material: {finish: {diffuse: [0.5 + i/10, i*0.3]}}\n", "b.yaml"))
    for i in range(3):
        assert f"finish {{ diffuse {0.5 + i / 10:g}, {i * 0.3:g} }}" in sdl


def test_a_diffuse_list_has_two_amounts():
    with pytest.raises(ExpandError) as e:
        sdl_of("{finish: {diffuse: [0.6, 0.3, 0.1]}}")
    assert "diffuse is an amount or [amount, backside amount]" in str(e.value)
    assert "not a list of 3" in str(e.value)
    assert (e.value.span.line, e.value.span.column) == (4, 34)


def test_gltf_warns_that_the_backside_amount_is_lost():
    scene = ("camera: {location: [0, 0, -5]}\nobjects:\n"
             "  - triangle: {corner1: [0, 0, 0], corner2: [1, 0, 0], corner3: [0, 1, 0]}\n"
             "    material: {finish: {diffuse: [0.6, 0.4]}}\n")
    res = gencompile.compile_result(gencompile.load_string(scene, "b.yaml"), "glb")
    lost = [w for w in res.warnings if "backside illumination" in w.message]
    assert [w.message for w in lost] == [
        "glTF has no backside illumination: diffuse's second (backside) amount is left out"]
    assert lost[0].span.line == 3
    plain = gencompile.compile_result(gencompile.load_string(
        scene.replace("[0.6, 0.4]", "0.6"), "b.yaml"), "glb")
    assert not [w for w in plain.warnings if "backside" in w.message]


def test_a_gltf_of_a_scene_with_nothing_to_mesh_has_no_buffer():
    # the example's discs have no mesh: the .gltf once failed on its missing buffer
    res = gencompile.compile_result(EXAMPLE, "gltf")
    assert b'"buffers"' not in res.output and b'"asset"' in res.output


@needs_povray
def test_backside_illumination_renders_like_hand_written_sdl(tmp_path):
    value, ours, theirs = hand_written_psnr(gencompile.compile(EXAMPLE), "diffuse_back", tmp_path)
    assert value >= 40.0
    theirs_pov = os.path.join(ROOT, "tests", "looks", "diffuse_back.pov")
    # and the backside amounts are what the picture shows: without them it differs
    with open(theirs_pov) as f:
        unlit = f.read().replace(", 0.3 }", " }").replace(", 0.6 }", " }")
    (tmp_path / "unlit.pov").write_text(unlit)
    dark = render_pov(str(tmp_path / "unlit.pov"), str(tmp_path / "unlit.png"))
    assert psnr(theirs, dark) < 30.0
    assert ours.astype(float).mean() > dark.astype(float).mean()
