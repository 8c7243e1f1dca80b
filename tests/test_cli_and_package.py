"""The command line, the schema command, the Python API and the installed package."""
import glob
import json
import os
import subprocess
import sys

import jsonschema
import pytest
import yaml

from conftest import ROOT

EXAMPLES = sorted(glob.glob("examples/**/*.yaml", root_dir=ROOT, recursive=True))


def test_schema_command_prints_the_draft_2020_12_schema(cli):
    r = cli("schema")
    assert r.returncode == 0
    schema = json.loads(r.stdout)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)
    with open(os.path.join(ROOT, "schemas", "scene.schema.json")) as f:
        assert json.load(f) == schema


@pytest.mark.parametrize("example", EXAMPLES)
def test_examples_validate_against_the_schema_and_point_editors_at_it(example):
    with open(os.path.join(ROOT, "schemas", "scene.schema.json")) as f:
        schema = json.load(f)
    path = os.path.join(ROOT, example)
    with open(path) as f:
        text = f.read()
    if "/library/" in example:   # a file scenes import: its own part of the schema
        schema = dict(schema, **{"$ref": "#/$defs/library"})
        schema.pop("required")
    jsonschema.Draft202012Validator(schema).validate(yaml.safe_load(text))
    first = text.splitlines()[0]
    assert first.startswith("# yaml-language-server: $schema=")
    ref = first.split("$schema=", 1)[1]
    assert os.path.samefile(os.path.join(os.path.dirname(path), ref),
                            os.path.join(ROOT, "schemas", "scene.schema.json"))


def test_compile_to_stdout_and_with_set(cli):
    r = cli("examples/lissajous.yaml", "--set", "fx=5", "--set", "steps=10", "-o", "-")
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("sphere {") == 11
    first = [ln for ln in r.stdout.splitlines() if "sphere {" in ln][1]
    r2 = cli("examples/lissajous.yaml", "--set", "fx=1", "--set", "steps=10", "-o", "-")
    assert [ln for ln in r2.stdout.splitlines() if "sphere {" in ln][1] != first


def test_default_output_is_next_to_the_scene(cli, tmp_path):
    src = tmp_path / "a.yaml"
    src.write_text("objects:\n  - sphere: {radius: 1}\n")
    r = cli(str(src))
    assert r.returncode == 0 and (tmp_path / "a.pov").exists()


def test_the_output_name_chooses_the_target(cli, tmp_path):
    src = tmp_path / "a.yaml"
    src.write_text("objects:\n  - box: {corner1: [0, 0, 0], corner2: [1, 2, 3]}\n")
    r = cli(str(src), "-o", str(tmp_path / "a.STL"))
    assert r.returncode == 0, r.stderr
    data = (tmp_path / "a.STL").read_bytes()
    assert len(data) == 84 + 50 * 12 and int.from_bytes(data[80:84], "little") == 12
    r = cli(str(src), "-o", str(tmp_path / "a.glb"))
    assert r.returncode == 0 and (tmp_path / "a.glb").read_bytes()[:4] == b"glTF"
    r = cli(str(src), "-o", str(tmp_path / "a.inc"))      # no target's name: SDL
    assert r.returncode == 0 and "box {" in (tmp_path / "a.inc").read_text()


def test_a_target_given_against_the_output_name_is_refused(cli, tmp_path):
    src = tmp_path / "a.yaml"
    src.write_text("objects:\n  - sphere: {radius: 1}\n")
    r = cli(str(src), "--target", "pov", "-o", str(tmp_path / "a.stl"))
    assert r.returncode == 2 and not (tmp_path / "a.stl").exists()
    assert "is a .stl file name, but --target pov writes .pov" in r.stderr
    r = cli(str(src), "--target", "stl", "-o", str(tmp_path / "b.stl"))
    assert r.returncode == 0 and (tmp_path / "b.stl").exists()


def test_targets_command(cli):
    r = cli("targets")
    assert r.returncode == 0 and r.stdout.startswith("pov")


def test_console_script_is_installed():
    exe = os.path.join(os.path.dirname(sys.executable), "gencompile")
    r = subprocess.run([exe, "--version"], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout.startswith("gencompile ")


def test_install_claims_no_generic_import_names(tmp_path):
    code = ("import importlib.util, json\n"
            "print(json.dumps({n: importlib.util.find_spec(n) is not None for n in "
            "['compiler', 'backends', 'schemas', 'gencompile', 'gencompile.backends.pov']}))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       cwd=tmp_path)
    assert json.loads(r.stdout) == {"compiler": False, "backends": False, "schemas": False,
                                    "gencompile": True, "gencompile.backends.pov": True}


def test_pov_target_does_not_load_mesh_libraries(tmp_path):
    code = ("import sys, gencompile\n"
            f"gencompile.compile({os.path.join(ROOT, 'examples/thesis/fig04.yaml')!r})\n"
            "print(sorted(m for m in ('trimesh', 'manifold3d') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert r.stdout.strip() == "[]", r.stderr
    code = ("import sys\nfrom gencompile.cli import run\n"
            f"run([{os.path.join(ROOT, 'examples/thesis/fig04.yaml')!r}, '-o', 'x.pov'])\n"
            "print(sorted(m for m in ('trimesh', 'manifold3d') if m in sys.modules))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert r.stdout.strip() == "[]", r.stderr
