"""glTF animation of what moves with the clock (`compile --animate-frames N`): three.js's
AnimationMixer at time t puts each node where the POV-Ray frame at clock t has it."""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import gencompile
from gencompile.animation import frame_params
from gencompile.backends import gltf_view
from gencompile.mesh import matrix_to_frame, node_matrix

from conftest import ROOT, requires
from test_viewer_output import glb_parts

SCENE = """camera: {location: [2*clock, 3, -8], look_at: [0, 0, 0]}
lights:
  - {location: [-10, 20, -30], color: White}
  - {location: [4*clock, 5, -5], color: White*0.3}
objects:
  - box: {corner1: [-0.5, -0.5, -0.5], corner2: [0.5, 0.5, 0.5]}
    rotate: [0, 360*clock, 0]
    translate: [-2, 0, 0]
    name: spinner
  - union:
      - sphere: {radius: 0.5}
      - cylinder: {base: [0, 0, 0], cap: [1, 0, 0], radius: 0.2}
        material: Red
    scale: [1, 1 + clock, 1]
    translate: [2*clock, 0, 0]
    name: mover
  - cylinder: {base: [0, -1, 2], cap: [0, 1, 2], radius: 0.3}
    name: still
  - sphere: {center: [0, 2, 0], radius: "0.2 + clock"}
    material: Red
    name: grower
  - repeat: {i: {from: 0, to: 2}}
    sphere: {center: "[i, 2*clock, 3]", radius: 0.2}
"""
FRAMES = 5
NODE_READY = shutil.which("node") is not None and \
    os.path.isdir(os.path.join(ROOT, "node_modules", "three"))


@pytest.fixture
def scene(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(SCENE)
    return str(path)


def animated(path, frames=FRAMES, **options):
    return gencompile.compile_result(path, "glb", options={"animate_frames": frames, **options})


def frame_scene(path, clock):
    return gencompile.build(path, frame_params({}, 1, clock, 0.0, 1.0))


def expected_world(path, clock, index):
    """The glTF-frame matrix of top-level object `index`'s transforms in the POV-Ray
    frame at `clock`."""
    return matrix_to_frame(node_matrix(frame_scene(path, clock).objects[index]), "gltf")


def test_channels_only_for_what_moves_and_a_warning_for_the_rest(scene):
    r = animated(scene)
    (warning,) = [w.message for w in r.warnings]
    assert "'grower' changes with the clock in more than where its parts are" in warning
    doc, _ = glb_parts(r.output)
    (anim,) = doc["animations"]
    names = {doc["nodes"][c["target"]["node"]]["name"]: [] for c in anim["channels"]}
    for c in anim["channels"]:
        names[doc["nodes"][c["target"]["node"]]["name"]].append(c["target"]["path"])
    assert names == {"spinner": ["rotation"], "mover": ["translation", "scale"],
                     "camera": ["translation", "rotation"], "light1": ["translation"],
                     "object4[0]": ["translation"],
                     "object4[1]": ["translation"], "object4[2]": ["translation"]}
    assert {s["interpolation"] for s in anim["samplers"]} == {"LINEAR"}
    times = doc["accessors"][anim["samplers"][0]["input"]]
    assert (times["count"], times["min"], times["max"]) == (FRAMES, [0], [1])


def test_a_scene_without_clock_writes_no_animation(scene, tmp_path):
    still = tmp_path / "still.yaml"
    still.write_text(SCENE.replace("clock", "0.5"))
    r = animated(str(still))
    assert r.warnings == [] and "animations" not in glb_parts(r.output)[0]
    assert r.output == gencompile.compile(str(still), "glb")   # the same bytes


@requires(not NODE_READY, "three.js is installed by `make test`")
def test_three_js_mixer_puts_nodes_where_the_povray_frame_has_them(scene, tmp_path):
    glb = tmp_path / "s.glb"
    glb.write_bytes(animated(scene).output)
    times = [0.0, 0.25, 0.6, 1.0]     # 0.6 between keyframes: exact for these motions
    out = subprocess.run(["node", os.path.join(ROOT, "tests", "threejs", "animation.mjs"),
                          str(glb), *map(str, times)], capture_output=True, text=True,
                         cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    doc, _ = glb_parts(glb.read_bytes())
    by_index = json.loads(out.stdout)["nodes"]
    nodes = {n["name"]: by_index[str(i)] for i, n in enumerate(doc["nodes"])}
    for j, t in enumerate(times):
        for index, name in ((0, "spinner"), (1, "mover"), (2, "still")):
            world = np.array(nodes[name][j]).reshape(4, 4).T   # three.js: column-major
            assert np.allclose(world, expected_world(scene, t, index), atol=1e-5), (name, t)
        # the camera's look-at rotation is not linear in the clock: exact at the
        # keyframes, sampled between them
        camera = np.array(nodes["camera"][j]).reshape(4, 4).T
        keyframe = float(t * (FRAMES - 1)).is_integer()
        assert np.allclose(camera, gltf_view.camera_matrix(frame_scene(scene, t), 1.0),
                           atol=1e-5 if keyframe else 1e-3), t
        # the static glb of that frame has the same solids where the animated one has them
        doc, blob = glb_parts(gencompile.compile(scene, "glb", params={"clock": str(t)}))
        for k in range(3):   # instances placed by their centres
            (node,) = [n for n in doc["nodes"] if n["name"] == f"object4[{k}]"]
            world = np.array(nodes[f"object4[{k}]"][j]).reshape(4, 4).T
            assert np.allclose(world[:3, 3], node["translation"], atol=1e-6)
        (light,) = [n for n in doc["nodes"] if n["name"] == "light1"]
        assert np.allclose(np.array(nodes["light1"][j])[12:15], light["translation"])
        box_at_t = _positions(doc, blob, "spinner")
        doc, blob = glb_parts(glb.read_bytes())
        local = _positions(doc, blob, "spinner")
        world = np.array(nodes["spinner"][j]).reshape(4, 4).T
        placed = local @ world[:3, :3].T + world[:3, 3]
        assert np.abs(np.sort(placed, axis=0) - np.sort(box_at_t, axis=0)).max() < 1e-5


def _positions(doc, blob, name):
    from test_viewer_output import accessor
    (node,) = [n for n in doc["nodes"] if n["name"] == name]
    return np.concatenate([accessor(doc, blob, p["attributes"]["POSITION"])
                           for p in doc["meshes"][node["mesh"]]["primitives"]]).astype(float)


VALIDATOR = os.path.join(ROOT, "tools", "validate-gltf.mjs")


@requires(shutil.which("node") is None or
          not os.path.isdir(os.path.join(ROOT, "node_modules", "gltf-validator")),
          "the glTF-Validator is installed by `make test`")
def test_the_animated_glb_and_gltf_validate(scene, tmp_path):
    paths = []
    for target in ("glb", "gltf"):
        p = str(tmp_path / f"s.{target}")
        gencompile.compile_to_file(scene, p, target, options={"animate_frames": FRAMES})
        paths.append(p)
    r = subprocess.run(["node", VALIDATOR, *paths], capture_output=True, text=True, cwd=ROOT,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    for report in json.loads(r.stdout):
        issues = report["issues"]
        assert (issues["numErrors"], issues["numWarnings"]) == (0, 0), issues["messages"][:5]


def test_cli_option_and_its_errors(scene, tmp_path):
    run = [os.path.join(ROOT, ".venv", "bin", "gencompile"), scene]
    out = tmp_path / "a.glb"
    r = subprocess.run(run + ["-t", "glb", "-o", str(out), "--animate-frames", "3",
                              "--clock-from", "0", "--clock-to", "0.5"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    doc, _ = glb_parts(out.read_bytes())
    assert doc["accessors"][doc["animations"][0]["samplers"][0]["input"]]["max"] == [0.5]
    for args, message in ((["-t", "pov", "--animate-frames", "3"], "for the glb and gltf"),
                          (["-t", "glb", "--animate-frames", "3", "--clock-to", "0"],
                           "other than --clock-from"),
                          (["-t", "glb", "--animate-frames", "1"], "animate-frames")):
        bad = tmp_path / "bad.out"
        r = subprocess.run(run + args + ["-o", str(bad)], capture_output=True, text=True)
        assert r.returncode == 2 and message in r.stderr and not bad.exists(), r.stderr


def test_a_shear_of_the_clock_stays_static_with_one_warning(tmp_path):
    path = tmp_path / "shear.yaml"
    path.write_text("objects:\n  - box: {corner1: [0, 0, 0], corner2: [1, 1, 1]}\n"
                    '    matrix: [1, 0, 0, "clock", 1, 0, 0, 0, 1, 0, 0, 0]\n')
    r = animated(str(path), 3)
    assert [w.message for w in r.warnings] == [
        "'object0' shears at some clock, which a glTF animation channel cannot: it stays "
        "as it is at clock-from"]
    assert "animations" not in glb_parts(r.output)[0]
