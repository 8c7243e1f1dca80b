"""Strings a scene controls (its file and folder names, `name:`, definition and material
names) never become syntax of an output: SDL run by the real POV-Ray, OBJ read back by
trimesh, 3MF parsed as XML, text printed on a terminal."""
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import pytest

import gencompile
from gencompile import backends

from conftest import ROOT, requires, run_cli

SCENE = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")
SDL_PAYLOAD = '\n#fopen F "p.txt" write #write(F,"x") #fclose F\n'
HOSTILE_NAMES = [f"x{SDL_PAYLOAD}", f"x\r{SDL_PAYLOAD.strip()}\r", "x\u2028#declare A=1;",
                 "x\x85#fopen F \"p.txt\" write"]


def _povray_writes_nothing(sdl_path, tmp_path):
    """Run the real POV-Ray on an SDL file in a clean folder; return what it created."""
    work = tmp_path / "povray-work"
    work.mkdir()
    shutil.copy(sdl_path, work / "scene.pov")
    r = subprocess.run(["povray", "+Iscene.pov", "+Oimage.png", "+W16", "+H12", "-D", "+FN"],
                       cwd=work, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    return sorted(set(os.listdir(work)) - {"scene.pov", "image.png"})


@requires(shutil.which("povray") is None, "POV-Ray is installed by `make test`")
@pytest.mark.parametrize("where", ["folder", "file"])
@pytest.mark.parametrize("hostile", HOSTILE_NAMES, ids=["newline", "cr", "u2028", "nel"])
def test_a_hostile_path_never_becomes_sdl(where, hostile, tmp_path):
    folder = tmp_path / (hostile if where == "folder" else "scenes")
    folder.mkdir()
    scene = folder / ((hostile if where == "file" else "s") + ".yaml")
    shutil.copy(SCENE, scene)
    out = tmp_path / "out.pov"
    r = run_cli(str(scene), "-o", str(out))
    assert r.returncode == 0, r.stderr
    sdl = out.read_text()
    assert sdl.splitlines()[1] == "#version 3.7;"            # the header is one line
    assert not any(ln.lstrip().startswith("#fopen") for ln in sdl.splitlines())
    assert _povray_writes_nothing(out, tmp_path) == []


def test_the_same_scene_in_two_folders_gives_the_same_bytes(tmp_path):
    outs = []
    for folder in ("one", "two/deeper"):
        (tmp_path / folder).mkdir(parents=True)
        shutil.copy(SCENE, tmp_path / folder / "fig03.yaml")
        outs.append(gencompile.compile(str(tmp_path / folder / "fig03.yaml")))
    assert outs[0] == outs[1]
    assert str(tmp_path) not in outs[0]


def _with_hostile_names(path, name):
    """The IR of a scene with every object's name (and the file name) set to `name`:
    what a writer must survive even if the loader's grammar ever let such a name in."""
    scene = gencompile.build(path)
    for node in scene.objects:
        node.name = name
    scene.source_file = name + ".yaml"
    return scene


OBJ_INJECTION = "cube\nmtllib ../evil.mtl\nv 1e9 1e9 1e9\n# "


def test_obj_names_cannot_add_lines(tmp_path):
    import trimesh

    path = os.path.join(ROOT, "examples", "thesis", "fig04.yaml")
    plain = backends.get("obj").emit(gencompile.build(path), {"stem": "plain"})
    hostile = backends.get("obj").emit(_with_hostile_names(path, OBJ_INJECTION), {"stem": "out"})
    for files in (plain, hostile):
        for name, data in files.items():
            (tmp_path / name).write_bytes(data)
    obj = hostile["out.obj"].decode().splitlines()
    assert [ln for ln in obj if ln.startswith("mtllib")] == ["mtllib out.mtl"]
    assert not any(ln.startswith("v 1e9") for ln in obj)
    assert not any(ln.startswith("newmtl") for ln in hostile["out.mtl"].decode().splitlines()[1:]
                   if "evil" in ln)
    a = trimesh.load(tmp_path / "plain.obj", force="mesh")
    b = trimesh.load(tmp_path / "out.obj", force="mesh")
    assert len(b.vertices) == len(a.vertices)
    assert abs(b.vertices).max() < 1e6


def test_an_obj_file_name_that_cannot_be_an_mtllib_line_is_refused(tmp_path):
    r = run_cli(SCENE, "-t", "obj", "-o", str(tmp_path / "a\nv 1 2 3.obj"))
    assert r.returncode == 2 and "mtllib" in r.stderr and "Traceback" not in r.stderr
    assert os.listdir(tmp_path) == []


def test_3mf_with_control_characters_in_names_is_well_formed_xml(tmp_path):
    path = os.path.join(ROOT, "examples", "thesis", "fig04.yaml")
    data = backends.get("3mf").emit(_with_hostile_names(path, "a\x01<b>&\"\x1b[2J\x00"), {})
    with zipfile.ZipFile(__import__("io").BytesIO(data)) as z:
        root = ET.fromstring(z.read("3D/3dmodel.model"))
    names = [o.get("name") for o in root.iter("{http://schemas.microsoft.com/3dmanufacturing/core/2015/02}object")]
    assert names and all(n == 'a\\x01<b>&"\\x1b[2J\\x00' for n in names)


def test_gltf_names_stay_json_strings():
    import json

    path = os.path.join(ROOT, "examples", "thesis", "fig04.yaml")
    text = backends.get("gltf").emit(_with_hostile_names(path, '"}\n,"x":1'), {})
    doc = json.loads(text)
    assert doc["scenes"][0]["name"] == '"}\\x0a,"x":1.yaml'


def test_diagnostics_print_scene_bytes_escaped(scene_file):
    # U+202E (right-to-left override) is allowed by YAML; printed raw it reorders the line
    path = scene_file("objects:\n  - sphere: {radius: 1, centre: 0}  # \u202eevil\n")
    r = run_cli(path, "-o", "-")
    assert r.returncode == 2
    assert "\u202e" not in r.stderr and "\\u202e" in r.stderr
    lines = r.stderr.splitlines()
    caret = next(ln for ln in lines if ln.strip().endswith("^"))
    assert caret.index("^") == lines[2].index("centre")       # caret still under the key


def test_printability_report_escapes_names():
    from gencompile.report import format_report

    text = format_report({"units": "mm", "objects": [{
        "name": "p\x1b]0;pwned\x07", "volume": 1.0, "surface_area": 1.0, "genus": 0,
        "parts": 1, "triangles": 4, "bounding_box": {"size": [1, 1, 1]},
        "warnings": ["'p\x1b[2J' is thin"]}]})
    assert "\x1b" not in text and "\x07" not in text and "p\\x1b]0;pwned\\x07" in text
