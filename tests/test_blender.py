"""glTF and OBJ as Blender reads them: Blender 5 as a Python module (`bpy` from PyPI, in
its own venv `.venv-blender`, which `make test` makes: its wheel pins a numpy that the
project's does not match) imports every example's glb and obj (but the OBJ_TOO_BIG ones) with no warning and the
objects, meshes, materials, cameras and lights the file holds; a Cycles render of fig03
(its world a uniform light of the file's extras.ambient, POV-Ray's ambient term) is
within a factor of 1.5 of POV-Ray's brightness.
"""
import json
import os
import re
import subprocess

import numpy as np
import pytest
from PIL import Image

import gencompile

from conftest import EXAMPLES, ROOT, requires

BLENDER_PY = os.path.join(ROOT, ".venv-blender", "bin", "python")
SCRIPT = os.path.join(ROOT, "tests", "blender", "inspect_imports.py")

# OBJ has no instancing: these scenes' instance sets are written out one by one (2 000 to
# 20 001 objects, 17 to 900 MB), which Blender takes minutes to import; their glb (the
# same meshes, instanced) is imported instead, and the OBJ writer is checked on the rest.
OBJ_TOO_BIG = {
    "fig10": "2 001 spheres written out: 84 MB",
    "fig11_1": "20 001 spheres written out: 900 MB",
    "fig14": "20 202 meshes written out: 900 MB",
    "fig18": "15 625 pyramids written out as 15 625 objects",
    "lissajous": "20 001 spheres written out: 900 MB",
    "mirrored_box": "4 001 spheres written out: 190 MB",
    "modulated_wave": "14 002 spheres written out: 700 MB",
}

pytestmark = requires(not os.path.exists(BLENDER_PY), "bpy is installed by `make test`")


def _stem(path):
    return os.path.splitext(os.path.basename(path))[0]


def _glb_json(path):
    data = open(path, "rb").read()
    return json.loads(data[20:20 + int.from_bytes(data[12:16], "little")])


def expected_from_glb(path) -> dict:
    """What Blender should make of a glb: one object per mesh node, one per instance of
    an EXT_mesh_gpu_instancing node; one Blender mesh per glTF mesh (instances linked)."""
    doc = _glb_json(path)
    objects = 0
    for n in doc["nodes"]:
        if "mesh" not in n:
            continue
        ext = n.get("extensions", {}).get("EXT_mesh_gpu_instancing")
        objects += doc["accessors"][ext["attributes"]["TRANSLATION"]]["count"] if ext else 1
    return {"mesh_objects": objects, "meshes": len(doc.get("meshes", [])),
            "materials": len(doc.get("materials", [])), "cameras": len(doc.get("cameras", [])),
            "lights": len(doc.get("extensions", {}).get("KHR_lights_punctual", {})
                          .get("lights", []))}


def expected_from_obj(path) -> dict:
    text = open(path).read()
    mtl = open(os.path.splitext(path)[0] + ".mtl").read()
    objects = len(re.findall(r"^o ", text, re.M))
    return {"mesh_objects": objects, "meshes": objects,
            "materials": len(re.findall(r"^newmtl ", mtl, re.M)), "cameras": 0, "lights": 0}


def run_blender(*args, timeout=1200):
    r = subprocess.run([BLENDER_PY, SCRIPT, *args], capture_output=True, text=True,
                       timeout=timeout, cwd=ROOT)
    assert r.returncode == 0, r.stderr[-3000:]
    return [json.loads(ln) for ln in r.stdout.splitlines() if ln.startswith("{")]


@pytest.fixture(scope="module")
def imports(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("blender")
    files = []
    for ex in EXAMPLES:
        for target in ("glb",) if _stem(ex) in OBJ_TOO_BIG else ("glb", "obj"):
            out = str(tmp / f"{_stem(ex)}.{target}")
            gencompile.compile_to_file(os.path.join(ROOT, ex), out, target)
            files.append(out)
    return {r["file"]: r for r in run_blender(*files)}, files


def _quiet(messages):
    """The importer's lines other than its progress notes (INFO, timings)."""
    return [m for m in messages if " | INFO: " not in m and not m.startswith("OBJ import of")]


@pytest.mark.parametrize("name", [_stem(e) for e in EXAMPLES])
def test_blender_imports_glb_and_obj_as_written(imports, name):
    results, files = imports
    mine = [f for f in files if _stem(f) == name]
    assert len(mine) == (1 if name in OBJ_TOO_BIG else 2)
    for f in mine:
        r = results[f]
        assert r["result"] == ["FINISHED"] and _quiet(r["messages"]) == [], (f, r["messages"])
        want = expected_from_glb(f) if f.endswith(".glb") else expected_from_obj(f)
        got = {k: r[k] for k in want}
        assert got == want, f


@pytest.fixture(scope="module")
def fig03_renders(tmp_path_factory):
    from gencompile.povray import render_sdl
    tmp = tmp_path_factory.mktemp("blender_fig03")
    path = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")
    glb, pov, cycles = str(tmp / "fig03.glb"), str(tmp / "pov.png"), str(tmp / "cycles.png")
    gencompile.compile_to_file(path, glb, "glb")
    render_sdl(gencompile.compile(path, "pov"), pov, 160, 120, "draft", extra_args=["+UA"])
    run_blender("--render", cycles, glb)
    return pov, cycles


def test_cycles_render_of_fig03_is_as_bright_as_povrays(fig03_renders):
    # Object pixels: alpha above half (POV-Ray +UA, Cycles' transparent film); brightness:
    # the mean of (R + G + B) / 3 over the pixels both hold.
    pov, cycles = (np.asarray(Image.open(p).convert("RGBA"), dtype=float) for p in fig03_renders)
    both = (pov[..., 3] > 127) & (cycles[..., 3] > 127)
    assert both.sum() > 0.9 * (pov[..., 3] > 127).sum()
    p, c = (img[..., :3].mean(axis=2)[both].mean() for img in (pov, cycles))
    print(f"fig03: brightness POV-Ray {p:.1f}, Cycles {c:.1f} ({c / p:.2f}x)")
    assert p / 1.5 <= c <= p * 1.5, f"POV-Ray {p:.1f}, Cycles {c:.1f}: {c / p:.2f}x (at most 1.5x)"
