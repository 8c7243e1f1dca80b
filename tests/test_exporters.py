"""The mesh exporters: glTF (Khronos validator, frame, materials, camera, instancing),
OBJ (golden files), STL and 3MF (reloaded, deterministic, sliced by PrusaSlicer)."""
import json
import math
import os
import shutil
import struct
import subprocess
import zipfile

import numpy as np
import pytest
import trimesh

import gencompile
from gencompile.mesh import print_solids

from conftest import EXAMPLES, ROOT, requires

VALIDATOR = os.path.join(ROOT, "tools", "validate-gltf.mjs")


def compile_text(text, target, options=None):
    return gencompile.compile(gencompile.load_string(text, "t.yaml"), target, options=options)


def glb_json(data: bytes) -> dict:
    magic, version, total = struct.unpack("<4sII", data[:12])
    assert magic == b"glTF" and version == 2 and total == len(data)
    length, kind = struct.unpack("<II", data[12:20])
    assert kind == 0x4E4F534A
    return json.loads(data[20:20 + length])


def validate(paths):
    r = subprocess.run(["node", VALIDATOR, *paths], capture_output=True, text=True,
                       cwd=ROOT, timeout=600)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


# ---------------------------------------------------------------- glTF


@pytest.fixture(scope="module")
def example_glbs(tmp_path_factory):
    out = tmp_path_factory.mktemp("glb")
    paths = []
    for ex in EXAMPLES:
        p = out / (os.path.splitext(os.path.basename(ex))[0] + ".glb")
        gencompile.compile_to_file(os.path.join(ROOT, ex), str(p), "glb")
        paths.append(str(p))
    return paths


@requires(shutil.which("node") is None or
          not os.path.isdir(os.path.join(ROOT, "node_modules", "gltf-validator")),
          "the glTF-Validator is installed by `make test`")
def test_khronos_validator_reports_nothing_for_every_example(example_glbs, tmp_path):
    gltf = tmp_path / "fig14.gltf"
    gencompile.compile_to_file(os.path.join(ROOT, "examples/thesis/fig14.yaml"), str(gltf), "gltf")
    reports = validate(example_glbs + [str(gltf)])
    assert len(reports) == len(example_glbs) + 1
    for r in reports:
        issues = r["issues"]
        assert (issues["numErrors"], issues["numWarnings"]) == (0, 0), \
            (r["path"], issues["messages"][:5])


def test_validator_is_really_checking(tmp_path):
    # The same tool flags a broken file: the test above cannot pass vacuously.
    data = bytearray(compile_text("objects:\n  - sphere: {radius: 1}\n", "glb"))
    doc = glb_json(bytes(data))
    doc["accessors"][0]["count"] += 1000     # more vertices than the buffer holds
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    old_len = struct.unpack("<I", data[12:16])[0]
    rest = bytes(data[20 + old_len:])
    out = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + len(rest)) + \
        struct.pack("<II", len(js), 0x4E4F534A) + js + rest
    p = tmp_path / "broken.glb"
    p.write_bytes(out)
    (report,) = validate([str(p)])
    assert report["issues"]["numErrors"] > 0


def test_scene_plus_z_is_gltf_minus_z_and_faces_stay_outward():
    data = compile_text("objects:\n  - sphere: {center: [0, 0, 5], radius: 1}\n", "glb")
    doc = glb_json(data)
    pos = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
    assert pos["max"][2] == pytest.approx(-4, abs=1e-6) and pos["min"][2] == pytest.approx(-6, abs=1e-6)
    mesh = trimesh.load(trimesh.util.wrap_as_stream(data), file_type="glb", force="mesh")
    assert mesh.is_watertight and mesh.volume > 0     # outward-facing triangles
    assert mesh.centroid[2] == pytest.approx(-5, abs=1e-3)


def test_instance_set_shares_one_mesh():
    data = gencompile.compile(os.path.join(ROOT, "examples/thesis/fig18.yaml"), "glb",
                              options={"only": ["pyramid"]})
    doc = glb_json(data)
    assert len(doc["meshes"]) == 1
    with_mesh = [n for n in doc["nodes"] if "mesh" in n]
    assert len(with_mesh) == 15625 and {n["mesh"] for n in with_mesh} == {0}
    assert len(data) < 3_000_000   # the pyramid is stored once


def test_materials_map_to_pbr_and_names_come_from_the_yaml():
    doc = glb_json(gencompile.compile(os.path.join(ROOT, "examples/thesis/fig04.yaml"), "glb"))
    (chrome,) = [m for m in doc["materials"] if m["name"] == "Chrome_Metal"]
    # metallic: the reflection's share, r / (r + diffuse x 3 / (brilliance + 2))
    assert chrome["pbrMetallicRoughness"]["metallicFactor"] == pytest.approx(
        0.15 / (0.15 + 0.7 * 3 / 10), abs=1e-6)
    assert chrome["pbrMetallicRoughness"]["baseColorFactor"][:3] == [0.658824] * 3
    assert any(n.get("name") == "egb_part" for n in doc["nodes"])
    doc = glb_json(gencompile.compile(os.path.join(ROOT, "examples/thesis/fig03.yaml"), "glb"))
    (red,) = doc["materials"]
    assert red["name"] == "Red" and red["pbrMetallicRoughness"]["baseColorFactor"] == [1, 0, 0, 1]
    assert red["pbrMetallicRoughness"]["roughnessFactor"] == 1   # no highlight: matte
    doc = glb_json(compile_text("objects:\n  - sphere: {radius: 1}\n    material: T_Chrome_5E\n"
                                "  - sphere: {radius: 1}\n    material: {pigment: White, "
                                "finish: {ambient: 1, diffuse: 0}}\n", "glb"))
    t5e, lit = doc["materials"]
    assert t5e["pbrMetallicRoughness"]["metallicFactor"] == pytest.approx(   # F_MetalE
        0.8 / (0.8 + 0.7 * 3 / 8), abs=1e-6)
    assert t5e["pbrMetallicRoughness"]["roughnessFactor"] == pytest.approx(math.sqrt(1 / 120), abs=1e-6)
    assert lit["emissiveFactor"] == [1, 1, 1]


def test_camera_has_povrays_field_of_view_and_lights_are_punctual():
    doc = glb_json(gencompile.compile(os.path.join(ROOT, "examples/thesis/fig04.yaml"), "glb"))
    cam = doc["cameras"][0]["perspective"]
    assert cam["yfov"] == pytest.approx(2 * math.atan(0.5))        # POV-Ray's default view
    assert "aspectRatio" not in cam      # the viewport's, as the SDL follows the image's
    wide = glb_json(compile_text("camera: {location: [0, 0, -5], look_at: [0, 0, 0], "
                                 "right: [2, 0, 0]}\nobjects:\n  - sphere: {radius: 1}\n", "glb"))
    assert wide["cameras"][0]["perspective"]["aspectRatio"] == pytest.approx(2)
    (node,) = [n for n in doc["nodes"] if "camera" in n]
    assert node["translation"] == pytest.approx([40, 40, 70])       # z negated
    lights = doc["extensions"]["KHR_lights_punctual"]["lights"]
    assert [li["type"] for li in lights] == ["point", "spot", "spot", "spot"]
    assert lights[1]["spot"]["outerConeAngle"] == pytest.approx(math.radians(7))
    assert lights[1]["color"] == [0, 1, 1]       # Cyan


def test_glb_is_deterministic():
    path = os.path.join(ROOT, "examples/thesis/fig14.yaml")
    assert gencompile.compile(path, "glb") == gencompile.compile(path, "glb")


# ---------------------------------------------------------------- OBJ


@pytest.mark.parametrize("name", ["fig03", "fig04", "fig19"])
def test_obj_golden(name, update_golden, monkeypatch):
    monkeypatch.chdir(ROOT)
    out = gencompile.compile(f"examples/thesis/{name}.yaml", "obj", options={"stem": name})
    folder = os.path.join(ROOT, "tests", "golden", "obj")
    for fname, data in out.items():
        path = os.path.join(folder, fname)
        if update_golden:
            os.makedirs(folder, exist_ok=True)
            with open(path, "wb") as f:
                f.write(data)
        with open(path, "rb") as f:
            assert data == f.read(), f"{fname} differs from its golden file"


def test_obj_reloads_with_its_materials(tmp_path):
    gencompile.compile_to_file(os.path.join(ROOT, "examples/thesis/fig19.yaml"),
                               str(tmp_path / "w.obj"), "obj")
    assert (tmp_path / "w.mtl").exists()
    s = trimesh.load(str(tmp_path / "w.obj"), group_material=False)
    geoms = list(s.geometry.values()) if hasattr(s, "geometry") else [s]
    assert len(geoms) == 4
    kd = sorted(tuple(np.round(g.visual.material.diffuse[:3] / 255, 2)) for g in geoms)
    assert (1.0, 0.0, 0.0) in kd and (0.0, 0.0, 1.0) in kd


# ---------------------------------------------------------------- STL and 3MF


def test_stl_is_a_closed_outward_solid_with_scale():
    data = gencompile.compile(os.path.join(ROOT, "examples/thesis/fig04.yaml"), "stl",
                              options={"only": ["egb_part"], "scale": 2})
    mesh = trimesh.load(trimesh.util.wrap_as_stream(data), file_type="stl")
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0
    assert mesh.volume == pytest.approx(283.568453 * 8, rel=1e-5)
    # z up for printing: the part's height (scene y from 9 to 18) is along z
    assert mesh.bounds[:, 2] == pytest.approx([21, 39], abs=1e-4)   # y 10.5..19.5, x2


SLIVER = """objects:
  - union:
      - box: {corner1: [1, 1, 1], corner2: [2, 2, 2]}
      - box: {corner1: [1.0000000001, 1.5, 1.5], corner2: [3, 2.5, 2.5]}
"""


def test_vertices_float32_merges_leave_the_stl_and_3mf_watertight():
    # the union's sliver has vertices 1e-10 apart: one float32 position in the file
    (s,) = print_solids(gencompile.build(gencompile.load_string(
        SLIVER, "t.yaml"))).solids
    v, _ = s.arrays()
    assert len(np.unique(v.astype(np.float32), axis=0)) < len(v)
    mesh = trimesh.load(trimesh.util.wrap_as_stream(compile_text(SLIVER, "stl")),
                        file_type="stl")
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume == pytest.approx(2.75, rel=1e-9)
    with zipfile.ZipFile(trimesh.util.wrap_as_stream(compile_text(SLIVER, "3mf"))) as z:
        model = z.read("3D/3dmodel.model").decode()
    import re
    v = np.array(re.findall(r'x="([^"]+)" y="([^"]+)" z="([^"]+)"', model), dtype=np.float32)
    f = np.array(re.findall(r'v1="(\d+)" v2="(\d+)" v3="(\d+)"', model), dtype=np.int64)
    assert len(np.unique(v, axis=0)) == len(v)           # no two vertices at one position
    assert trimesh.Trimesh(v, f, process=False).is_watertight


def test_3mf_names_colours_units_and_determinism():
    path = os.path.join(ROOT, "examples/thesis/fig04.yaml")
    a = gencompile.compile(path, "3mf", options={"units": "cm"})
    assert a == gencompile.compile(path, "3mf", options={"units": "cm"})
    with zipfile.ZipFile(trimesh.util.wrap_as_stream(a)) as z:
        model = z.read("3D/3dmodel.model").decode()
        assert all(i.date_time == (1980, 1, 1, 0, 0, 0) for i in z.infolist())
    assert 'unit="centimeter"' in model and 'name="egb_part"' in model
    assert 'displaycolor="#A8A8A8"' in model       # Chrome_Metal's rgb 0.658824
    assert "UUID" not in model
    # read back with the standard library's XML parser (trimesh's 3MF reader needs lxml
    # and networkx; PrusaSlicer reads these files for real in the slicing test below)
    import xml.etree.ElementTree as ET
    ns = {"m": "http://schemas.microsoft.com/3dmanufacturing/core/2015/02"}
    root = ET.fromstring(model)
    (obj,) = root.findall("m:resources/m:object", ns)
    v = np.array([[float(e.get(k)) for k in "xyz"] for e in obj.iter(f"{{{ns['m']}}}vertex")])
    f = np.array([[int(e.get(k)) for k in ("v1", "v2", "v3")]
                  for e in obj.iter(f"{{{ns['m']}}}triangle")])
    mesh = trimesh.Trimesh(v, f, process=False)
    assert mesh.is_watertight and mesh.volume == pytest.approx(283.568453, rel=1e-5)
    assert [e.get("objectid") for e in root.findall("m:build/m:item", ns)] == [obj.get("id")]


def test_printability_report(tmp_path, cli):
    report = tmp_path / "r.json"
    r = cli("examples/thesis/fig04.yaml", "-t", "3mf", "-o", str(tmp_path / "p.3mf"),
            "--objects", "egb_part", "--report", str(report))
    assert r.returncode == 0, r.stderr
    assert "egb_part: volume 283.568 mm^3" in r.stderr
    (obj,) = json.loads(report.read_text())["objects"]
    assert obj["name"] == "egb_part" and obj["genus"] == 4 and obj["parts"] == 1
    assert obj["bounding_box"]["size"] == pytest.approx([12, 9, 9], abs=1e-6)
    assert obj["surface_area"] > 0 and obj["warnings"] == []


def test_report_warns_of_touching_parts_and_thin_walls(tmp_path):
    def report(text):
        doc = gencompile.load_string(text, "t.yaml")
        return gencompile.compile_result(doc, "stl", options={"report": True}).report

    (obj,) = report("objects:\n  - union:\n      - box: {corner1: 0, corner2: 1}\n"
                    "      - box: {corner1: 1, corner2: 2}\n")["objects"]
    assert obj["parts"] == 2
    assert any("touch only at a vertex or an edge" in w for w in obj["warnings"])
    (obj,) = report("objects:\n  - box: {corner1: [0, 0, 0], corner2: [10, 10, 0.2]}\n")["objects"]
    assert any(w.startswith("thin wall: 0.2 mm") for w in obj["warnings"])


needs_slicer = requires(shutil.which("prusa-slicer") is None,
                        "PrusaSlicer is installed by `make test`")


@needs_slicer
@pytest.mark.parametrize("example, obj, scale", [("fig04", "egb_part", 3), ("fig18", "pyramid", 10)])
@pytest.mark.parametrize("target", ["stl", "3mf"])
def test_prusaslicer_slices_it(tmp_path, example, obj, scale, target):
    model = tmp_path / f"{example}.{target}"
    gencompile.compile_to_file(os.path.join(ROOT, f"examples/thesis/{example}.yaml"), str(model),
                               target, options={"only": [obj], "scale": scale})
    gcode = tmp_path / "out.gcode"
    r = subprocess.run(["prusa-slicer", "--export-gcode", str(model), "--output", str(gcode)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    log = (r.stdout + r.stderr).lower()
    assert "error" not in log and "repair" not in log and "manifold" not in log, log[-2000:]
    text = gcode.read_text(errors="replace")
    assert text.count("\nG1 ") > 1000       # real extrusion moves
