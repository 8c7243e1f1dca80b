"""Limits that count what is really built, and numbers that stay finite, through every
target (the cases the bad corpus cannot express: mesh targets, nesting at the limit)."""
import pytest

from conftest import run_cli

HEAD = "camera: {location: [0, 0, -5], look_at: [0, 0, 0]}\nlights:\n  - {location: [9, 9, -9]}\n"


@pytest.mark.parametrize("target", ["stl", "3mf", "glb", "obj"])
def test_coordinates_beyond_float32_are_refused_in_mesh_targets(target, scene_file, tmp_path):
    scene = scene_file(HEAD + "objects:\n  - sphere: {radius: 1e300}\n")
    out = tmp_path / f"out.{target}"
    r = run_cli(scene, "-t", target, "-o", str(out))
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"{scene}:5:5: error: this object's mesh coordinates exceed")
    assert "Traceback" not in r.stderr
    assert not out.exists()


NESTED = HEAD + """define:
  t:
    params: [n]
    if: n > 0
    then: {intersection: [{t: {n: n - 1}}, {sphere: {radius: 1}}]}
    else: {sphere: {radius: 1}}
objects:
  - t: {n: N}
"""


@pytest.mark.parametrize("target", ["pov", "stl", "glb"])
def test_csg_nested_to_the_limit_compiles_in_every_backend(target, scene_file, tmp_path):
    scene = scene_file(NESTED.replace("N", "100"))
    r = run_cli(scene, "-t", target, "-o", str(tmp_path / f"out.{target}"), "--max-depth", "128")
    assert r.returncode == 0, r.stderr
    deeper = scene_file(NESTED.replace("N", "101"), "deeper.yaml")
    r = run_cli(deeper, "-t", target, "-o", str(tmp_path / f"out.{target}"), "--max-depth", "128")
    assert r.returncode == 2 and "CSG nests deeper than 100 levels" in r.stderr, r.stderr


def test_uses_of_definitions_count_against_max_instances(scene_file, tmp_path):
    text = HEAD + "define:\n  ball: {sphere: {radius: 0.1}}\n  row:\n    union:\n" + "".join(
        f"      - ball:\n        translate: [{j}, 0, 0]\n" for j in range(10)) + \
        "objects:\n  - row:\n  - row:\n    translate: [0, 1, 0]\n"
    scene = scene_file(text)
    assert run_cli(scene, "-o", str(tmp_path / "a.pov"), "--max-instances", "20").returncode == 0
    r = run_cli(scene, "-o", str(tmp_path / "b.pov"), "--max-instances", "19")
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"{scene}:30:5: error: 'row' stands for 10 objects"), r.stderr


def _spheres(n):
    return HEAD + "objects:\n" + "".join(
        f"  - sphere: {{center: [{i}, 0, 0], radius: 0.5}}\n    material: {{pigment: [1, 0, 0]}}\n"
        for i in range(n))


def test_values_written_in_the_file_have_their_own_raisable_limit(scene_file, tmp_path):
    scene = scene_file(_spheres(200))      # about 2000 values, no alias
    out = str(tmp_path / "out.pov")
    r = run_cli(scene, "-o", out, "--max-values", "1000")
    assert r.returncode == 2, r.stderr
    assert "the file holds more than 1000 values (raise the limit with --max-values)" in r.stderr
    assert "alias" not in r.stderr
    assert run_cli(scene, "-o", out, "--max-values", "5000").returncode == 0


def test_alias_expansions_are_counted_apart_from_written_values(scene_file, tmp_path):
    text = HEAD + "objects:\n  - &s {sphere: {center: [0, 0, 0], radius: 1}}\n" + \
        "  - *s\n" * 100                # 100 aliases repeat 7 values each
    scene = scene_file(text)
    out = str(tmp_path / "out.pov")
    r = run_cli(scene, "-o", out, "--max-alias-values", "699", "--max-values", "200")
    assert r.returncode == 2 and "aliases repeat more than 699 values" in r.stderr, r.stderr
    r = run_cli(scene, "-o", out, "--max-alias-values", "700", "--max-values", "200")
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("option", [["--segments", "20000"], ["--segments", "2"], ["--fa", "0"],
                                    ["--fa", "0.01"], ["--fs", "-1"]])
def test_tessellation_options_are_bounded(option, scene_file, tmp_path):
    scene = scene_file(HEAD + "objects:\n  - sphere: {radius: 1}\n")
    r = run_cli(scene, "-t", "stl", "-o", str(tmp_path / "out.stl"), *option)
    assert r.returncode == 2, r.stderr
    # Refused by the option's own check (argparse) or by the tessellation's bounds.
    assert f"{option[0]} must be" in r.stderr or f"argument {option[0]}: must be" in r.stderr, \
        r.stderr


def test_a_mesh_output_is_refused_before_it_is_built_when_too_many_triangles(scene_file, tmp_path):
    # 100 000 per-instance-coloured spheres of 64 segments: about 2e8 triangles in one
    # printable solid (this was a MemoryError); a glb shares one sphere mesh among them.
    scene = scene_file(HEAD + "objects:\n  - repeat: {i: {from: 1, to: 100000}}\n"
                       "    sphere: {radius: 1, center: [i, 0, 0]}\n    material: [i/100000, 0, 0]\n")
    for target in ("stl", "obj"):    # OBJ writes every instance out
        r = run_cli(scene, "-t", target, "-o", str(tmp_path / f"out.{target}"), "--segments", "64")
        assert r.returncode == 2, r.stderr
        assert r.stderr.startswith(f"{scene}:5:5: error: the mesh output would have about "
                                   "2.05e+08 triangles, more than the limit of 20000000"), r.stderr
    r = run_cli(scene, "-t", "glb", "-o", str(tmp_path / "out.glb"), "--segments", "64")
    assert r.returncode == 0, r.stderr
    # tori of 100 000 sizes are meshed one by one for a viewer too: refused
    tori = scene_file(HEAD + "objects:\n  - repeat: {i: {from: 1, to: 100000}}\n"
                      "    torus: {major: 1 + i/100000, minor: 0.5}\n", "tori.yaml")
    r = run_cli(tori, "-t", "glb", "-o", str(tmp_path / "tori.glb"), "--segments", "64")
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith(f"{tori}:5:5: error: the mesh output would have about "), r.stderr
    # the shared sphere counts once (2 048 triangles): a limit below that refuses it
    r = run_cli(scene, "-t", "glb", "-o", str(tmp_path / "small.glb"), "--segments", "64",
                "--max-triangles", "2000")
    assert r.returncode == 2 and "about 2.05e+03 triangles" in r.stderr, r.stderr
