"""--fuse-contacts: parts of a union that touch only at an edge or a vertex become one
solid a slicer takes without repair; the report says so, and lists every warning."""
import json
import os
import re
import shutil
import subprocess
import zipfile

import numpy as np

import pytest
import trimesh

from conftest import ROOT, requires, run_cli

HEAD = "camera: {location: [0, 0, -5], look_at: [0, 0, 0]}\nlights:\n  - {location: [9, 9, -9]}\n"
# Two unit cubes sharing only the edge x = 1, y = 1, and a third meeting the first at a vertex.
EDGE_AND_VERTEX = HEAD + """objects:
  - union:
      - box: {corner1: [0, 0, 0], corner2: [1, 1, 1]}
      - box: {corner1: [1, 1, 0], corner2: [2, 2, 1]}
      - box: {corner1: [-1, -1, 1], corner2: [0, 0, 2]}
    name: part
"""


def _read_back(path):
    """The file as a slicer reads it: float32 positions, vertices merged by position."""
    if path.suffix == ".stl":
        return trimesh.load(path, force="mesh")
    with zipfile.ZipFile(path) as z:
        model = z.read("3D/3dmodel.model").decode()
    v = np.array(re.findall(r'x="([^"]+)" y="([^"]+)" z="([^"]+)"', model), dtype=np.float32)
    f = np.array(re.findall(r'v1="(\d+)" v2="(\d+)" v3="(\d+)"', model), dtype=np.int64)
    return trimesh.Trimesh(v, f)        # process=True merges vertices at one position


def _compile(scene, tmp_path, target, *extra):
    out, report = tmp_path / f"part.{target}", tmp_path / "report.json"
    r = run_cli(scene, "-t", target, "-o", str(out), "--report", str(report), *extra)
    assert r.returncode == 0, r.stderr
    return out, json.loads(report.read_text()), r.stderr


def test_without_fusing_the_report_lists_the_watertightness_warning_it_prints(scene_file,
                                                                               tmp_path):
    out, report, stderr = _compile(scene_file(EDGE_AND_VERTEX), tmp_path, "stl",
                                   "--fuse-contacts", "0")
    assert "'part' is not watertight at the file's float32 precision" in stderr
    assert any("not watertight at the file's float32 precision" in w
               for w in report["warnings"]), report
    assert any("touch only at a vertex or an edge" in w for w in report["warnings"])
    printed = [line.split("warning: ", 1)[1] for line in stderr.splitlines()
               if "warning: " in line]
    assert printed and all(any(p in w for w in report["warnings"]) for p in printed)
    assert report["fuse_contacts"] == 0
    assert not _read_back(out).is_watertight


@pytest.mark.parametrize("target", ["stl", "3mf"])
def test_fused_contacts_read_back_watertight(scene_file, tmp_path, target):
    out, report, stderr = _compile(scene_file(EDGE_AND_VERTEX), tmp_path, target,
                                   "--fuse-contacts", "0.01")
    assert "warning" not in stderr, stderr
    assert "contacts fused: every union member grown by 0.01 of its size" in stderr
    assert report["fuse_contacts"] == 0.01 and report["warnings"] == []
    (obj,) = report["objects"]
    assert obj["parts"] == 1
    # each cube grew by 1% about its centre: 0.005 on every side (z up: y and z swap)
    assert obj["bounding_box"]["size"] == pytest.approx([3.01, 2.01, 3.01], abs=1e-9)
    mesh = _read_back(out)
    assert mesh.is_watertight and mesh.is_winding_consistent and mesh.volume > 0


@pytest.mark.parametrize("target", ["stl", "3mf"])
def test_by_default_touching_parts_are_fused_just_enough_to_read_back_watertight(
        scene_file, tmp_path, target):
    out, report, stderr = _compile(scene_file(EDGE_AND_VERTEX), tmp_path, target)
    assert "watertight at the file's float32" not in stderr, stderr
    assert "contacts fused: its union members grown by 1e-05 of their size" in stderr
    (obj,) = report["objects"]
    assert obj["fused_contacts"] == 1e-5 and obj["parts"] == 1
    assert report["fuse_contacts"] == 0 and report["warnings"] == []
    mesh = _read_back(out)
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert mesh.volume == pytest.approx(3, rel=1e-4)


EXAMPLE017 = os.path.join(ROOT, "tests", "corpus", "openscad", "Old", "example017.yaml")


def test_example017_reads_back_watertight(tmp_path):
    """OpenSCAD's example017: the tripods fill the discs' slots exactly, face to face;
    rotated by 120 and 240 degrees those faces miss each other by 1e-9, and one tripod's
    edge touches the disc. Unfused, float32 leaves 16 edges of four triangles (OpenSCAD's
    own STL of it has 17, and OpenSCAD warns it may not be a valid 2-manifold)."""
    reports = {}
    for fuse in ("0", None):
        out = tmp_path / f"x{fuse}.stl"
        extra = ["--fuse-contacts", fuse] if fuse else []
        r = run_cli(EXAMPLE017, "-t", "stl", "--segments", "16", "-o", str(out),
                    "--report", str(tmp_path / "r.json"), *extra)
        assert r.returncode == 0, r.stderr
        reports[fuse] = json.loads((tmp_path / "r.json").read_text())["objects"][0]
        watertight = _read_back(out).is_watertight
        assert watertight == (fuse is None), r.stderr
        assert ("not watertight at the file's float32 precision" in r.stderr) == (fuse == "0")
    assert reports[None]["fused_contacts"] == 1e-5 and reports[None]["parts"] == 1
    assert reports[None]["volume"] == pytest.approx(reports["0"]["volume"], rel=1e-4)


def _fig18_part():
    """fig18's scene with its pyramid cut down to the level-4 sub-pyramid at (-2, 0.5, -2):
    two of its leaves overlap with coplanar faces and a corner of one on an edge of the
    other, which manifold3d's union left as a pinched vertex (4 edges in the file),
    fused or not."""
    text = open(os.path.join(ROOT, "examples", "thesis", "fig18.yaml")).read()
    part = text.replace("  - sierpinski: {s: 4, c: [0, 0.5, 0], n: depth}",
                        "  - sierpinski: {s: 2, c: [-2, 0.5, -2], n: 4}")
    assert part != text
    return part


@pytest.mark.parametrize("fuse", ["0", "0.01"])
@pytest.mark.parametrize("target", ["stl", "3mf"])
def test_pyramid_has_no_pinched_vertex(scene_file, tmp_path, target, fuse):
    out, report, stderr = _compile(scene_file(_fig18_part()), tmp_path, target,
                                   "--objects", "pyramid", "--scale", "10",
                                   "--fuse-contacts", fuse)
    assert "watertight" not in stderr and "touch only" not in stderr, stderr
    assert not any("watertight" in w or "touch only" in w for w in report["warnings"])
    mesh = _read_back(out)
    assert mesh.is_watertight and mesh.is_winding_consistent
    assert report["objects"][0]["volume"] == pytest.approx(mesh.volume, rel=1e-6)


@requires(shutil.which("prusa-slicer") is None, "PrusaSlicer is installed by `make test`")
def test_prusaslicer_slices_the_fused_pyramid_without_repair(scene_file, tmp_path):
    out, _, _ = _compile(scene_file(_fig18_part()), tmp_path, "stl", "--objects", "pyramid",
                         "--scale", "10", "--fuse-contacts", "0.01")
    gcode = tmp_path / "out.gcode"
    r = subprocess.run(["prusa-slicer", "--export-gcode", str(out), "--output", str(gcode)],
                       capture_output=True, text=True, timeout=600)
    log = (r.stdout + r.stderr).lower()
    assert r.returncode == 0, log[-2000:]
    assert "error" not in log and "repair" not in log and "manifold" not in log, log[-2000:]
    assert gcode.read_text(errors="replace").count("\nG1 ") > 1000


def test_fuse_contacts_is_bounded(scene_file, tmp_path):
    for value in ("-0.01", "0.5", "nan"):
        r = run_cli(scene_file(EDGE_AND_VERTEX), "-t", "stl", "-o", str(tmp_path / "x.stl"),
                    "--fuse-contacts", value)
        assert r.returncode == 2 and "argument --fuse-contacts: " in r.stderr, r.stderr
        assert not (tmp_path / "x.stl").exists()


@requires(shutil.which("prusa-slicer") is None, "PrusaSlicer is installed by `make test`")
def test_prusaslicer_slices_fused_contacts_without_repair(scene_file, tmp_path):
    out, _, _ = _compile(scene_file(EDGE_AND_VERTEX), tmp_path,
                         "stl", "--fuse-contacts", "0.01", "--scale", "10")
    gcode = tmp_path / "out.gcode"
    r = subprocess.run(["prusa-slicer", "--export-gcode", str(out), "--output", str(gcode)],
                       capture_output=True, text=True, timeout=600)
    log = (r.stdout + r.stderr).lower()
    assert r.returncode == 0, log[-2000:]
    assert "error" not in log and "repair" not in log and "manifold" not in log, log[-2000:]
