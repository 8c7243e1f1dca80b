"""Lowering passes: chosen by what each backend declares it supports."""
import os
import shutil
import subprocess
import sys

import pytest

import gencompile
from gencompile import ir, lowering
from gencompile.backends import pov
from gencompile.result import Result

from conftest import SHARED, requires

TORI = """camera: {location: [0, 3, -4], look_at: [0, 0, 0]}
lights:
  - {location: [5, 8, -6], color: White}
objects:
  - torus: {major: 1, minor: 0.4}
    material: {pigment: [0.9, 0.4, 0.2]}
  - repeat: {k: {from: 0, to: 2}}
    torus: {major: 0.3, minor: "0.05 + 0.03*k"}
    translate: [-1.5 + 1.5*k, 0.8, 0]
    material: {pigment: "[k/2, 0.5, 1 - k/2]"}
  - difference:
      - box: {corner1: [-2, -0.2, 1], corner2: [2, 0.2, 1.4]}
      - torus: {major: 0.5, minor: 0.3}
        rotate: [90, 0, 0]
        translate: [0, 0, 1.2]
"""


def doc(text):
    return gencompile.load_string(text, "low.yaml")


def test_a_kind_without_native_sdl_becomes_mesh2(monkeypatch):
    native = gencompile.compile(doc(TORI))
    assert native.count("torus {") == 5 and "mesh2" not in native
    monkeypatch.setitem(pov.SUPPORTS, "kinds", tuple(k for k in pov.SUPPORTS["kinds"]
                                                     if k != "torus"))
    sdl = gencompile.compile(doc(TORI))
    assert "torus {" not in sdl and sdl.count("mesh2 {") == 5   # 1 + 3 instances + 1 in CSG
    assert sdl.count("inside_vector") == 5


@requires(shutil.which("povray") is None, "POV-Ray is installed by `make test`")
def test_mesh2_renders_like_the_native_object(tmp_path):
    from gencompile.mesh import Quality
    native, meshed = tmp_path / "native.pov", tmp_path / "meshed.pov"
    native.write_text(gencompile.compile(doc(TORI)))
    meshed.write_text(gencompile.compile(doc(TORI), options={
        "lower_to_mesh": ["torus"], "quality": Quality(segments=64)}))
    assert "torus {" not in meshed.read_text()
    r = subprocess.run([sys.executable, os.path.join(SHARED, "tools", "compare-render"),
                        str(native), str(meshed)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_pov_target_imports_manifold3d_only_for_a_mesh2():
    code = ("import sys, gencompile\n"
            "d = gencompile.load_string(open(sys.argv[1]).read(), 'x.yaml')\n"
            "gencompile.compile(d)\n"
            "print('manifold3d' in sys.modules)\n"
            "gencompile.compile(d, options={'lower_to_mesh': ['torus']})\n"
            "print('manifold3d' in sys.modules)\n")
    path = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"tori-{os.getpid()}.yaml")
    with open(path, "w") as f:
        f.write(TORI)
    r = subprocess.run([sys.executable, "-c", code, path], capture_output=True, text=True)
    os.unlink(path)
    assert r.stdout.split() == ["False", "True"], r.stderr


INFINITE = """camera: {location: [0, 2, -5], look_at: [0, 0, 0]}
define:
  floor: {plane: {normal: y, distance: -1}}
objects:
  - floor:
  - union:
      - plane: {normal: y, distance: 0}
      - sphere: {radius: 1}
  - intersection:
      - plane: {normal: y, distance: 0}
      - plane: {normal: x, distance: 0}
  - difference:
      - plane: {normal: y, distance: 0}
      - sphere: {radius: 1}
  - intersection:
      - sphere: {radius: 1}
      - plane: {normal: y, distance: 0}
"""


def test_what_has_no_finite_mesh_is_decided_once():
    scene = gencompile.build(doc(INFINITE))
    result = Result()
    low = lowering.lower(scene, {"finite_only": True}, result)
    # the plane by a definition's name is warned about at its use (a plane or quadric
    # definition may also be used where it trims: inside an intersection or difference)
    assert [w.span.line for w in result.warnings] == [5, 7, 9, 12]
    assert "no finite mesh" in result.warnings[0].message
    assert "planes only" in result.warnings[2].message
    assert "starts with an infinite plane" in result.warnings[3].message
    # the union keeps its sphere; the intersection keeps its half-space; what is left
    # out keeps its place as an empty union (names by index, --objects)
    assert [len(o.children) for o in low.objects] == [0, 1, 0, 0, 2]
    assert [type(c).__name__ for c in low.objects[1].children] == ["Sphere"]
    assert [type(c).__name__ for c in low.objects[4].children] == ["Sphere", "Plane"]
    assert len(scene.objects) == 5 and len(scene.objects[1].children) == 2   # not changed
    assert low.definitions == []
    strict = Result(strict=True)
    with pytest.raises(gencompile.GenCompileError, match="no finite mesh"):
        lowering.lower(scene, {"finite_only": True}, strict)


def test_a_fisheye_becomes_the_nearest_perspective_camera_for_gltf():
    scene = gencompile.build(doc("camera: {type: fisheye, location: [0, 0, -5], "
                                 "look_at: [0, 0, 0], angle: 200}\nobjects: []\n"))
    result = Result()
    from gencompile.backends import gltf
    low = lowering.lower(scene, gltf.SUPPORTS, result)
    assert (low.camera.kind, low.camera.angle) == ("perspective", 150)
    assert scene.camera.kind == "fisheye"
    assert "no fisheye camera" in result.warnings[0].message
    assert lowering.lower(scene, pov.SUPPORTS, Result()).camera.kind == "fisheye"
