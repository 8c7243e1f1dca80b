"""What the scene says is what POV-Ray draws: proportions at any image size, every
documented pattern, the camera's default direction (real POV-Ray renders)."""
import shutil

import numpy as np
import pytest

from gencompile.images import load_rgb

from conftest import requires, run_cli

pytestmark = requires(shutil.which("povray") is None, "POV-Ray is installed by `make test`")

ROUND = """camera: {location: [0, 0, -6], look_at: [0, 0, 0]}
lights:
  - {location: [0, 0, -20]}
settings: {ambient_light: White}
objects:
  - sphere: {radius: 1}
    material: {pigment: Red, finish: {ambient: 1, diffuse: 0}}
"""


def _silhouette(png):
    """(width, height) in pixels of the red pixels' bounding box."""
    rgb = load_rgb(png).astype(float)
    mask = (rgb[..., 0] > 128) & (rgb[..., 1] < 64)
    rows, cols = np.nonzero(mask)
    assert len(rows), "no red pixels"
    return cols.max() - cols.min() + 1, rows.max() - rows.min() + 1


@pytest.mark.parametrize("width,height,bands", [(640, 240, 1), (240, 480, 1), (320, 120, 3)])
def test_a_round_sphere_stays_round_at_any_image_size(width, height, bands, scene_file, tmp_path):
    scene = scene_file(ROUND)
    out = tmp_path / "round.png"
    r = run_cli("render", scene, "-o", str(out), "--width", str(width), "--height", str(height),
                "--bands", str(bands), "--quality", "draft")
    assert r.returncode == 0, r.stderr
    w, h = _silhouette(str(out))
    assert w / h == pytest.approx(1.0, abs=0.04), (w, h)


def test_a_scene_that_sets_right_keeps_it(scene_file, tmp_path):
    scene = scene_file(ROUND.replace("look_at: [0, 0, 0]}", "look_at: [0, 0, 0], right: [2, 0, 0]}"))
    out = tmp_path / "wide.png"
    r = run_cli("render", scene, "-o", str(out), "--width", "400", "--height", "400",
                "--quality", "draft")
    assert r.returncode == 0, r.stderr
    w, h = _silhouette(str(out))
    assert w / h == pytest.approx(0.5, abs=0.04), (w, h)   # right 2, up 1 on a square image


def test_a_camera_without_look_at_looks_along_z_as_povray_does(scene_file, tmp_path):
    # The sphere straight ahead along +z from the camera, not at the origin it would
    # face if look_at defaulted to the origin.
    scene = scene_file(ROUND.replace("camera: {location: [0, 0, -6], look_at: [0, 0, 0]}",
                                     "camera: {location: [3, 0, -6]}")
                       .replace("sphere: {radius: 1}", "sphere: {center: [3, 0, 0], radius: 1}"))
    out = tmp_path / "ahead.png"
    r = run_cli("render", scene, "-o", str(out), "--width", "160", "--height", "120",
                "--quality", "draft")
    assert r.returncode == 0, r.stderr
    rgb = load_rgb(str(out)).astype(float)
    rows, cols = np.nonzero((rgb[..., 0] > 128) & (rgb[..., 1] < 64))
    assert abs(cols.mean() - 79.5) < 2 and abs(rows.mean() - 59.5) < 2


def _schema_patterns():
    import json

    from gencompile.schema import schema_text
    text = schema_text()
    start = text.index('"pattern": {')
    return json.loads(text[text.index("[", start):text.index("]", start) + 1])


def test_every_documented_pattern_and_normal_renders(scene_file, tmp_path):
    from gencompile import materials as lib
    patterns = _schema_patterns()
    assert "gradient_x" in patterns and len(patterns) >= 17
    objects = []
    from gencompile import patterns as reg
    needed = {"gradient": "direction: x, ", "mandel": "iterations: 20, ", "spiral1": "arms: 3, ",
              "julia": "complex: [0.3, 0.5], iterations: 20, ", "spiral2": "arms: 3, "}
    for i, p in enumerate(patterns):
        n = reg.PATTERNS[p].entries or 2
        cmap = "[" + ", ".join(f"[{k + 1 if p == 'average' else k / (n - 1)}, "
                               f"{['Red', 'Blue', 'Green', 'White', 'Black', 'Gray50'][k]}]"
                               for k in range(n)) + "]"
        key = "pigment_map" if p == "average" else "color_map"
        objects.append(f"  - sphere: {{center: [{i % 6 - 2.5}, {i // 6 - 1}, 0], radius: 0.4}}\n"
                       f"    material: {{pigment: {{pattern: {p}, {needed.get(p, '')}"
                       f"{key}: {cmap}}}}}\n")
    for i, n in enumerate(lib.NORMAL_PATTERNS):
        objects.append(f"  - box: {{corner1: [{i - 2.5}, -2.4, 0], corner2: [{i - 2.1}, -2, 0.4]}}\n"
                       f"    material: {{pigment: White, normal: {{{n}: 0.5, scale: 0.1}}}}\n")
    scene = scene_file("camera: {location: [0, 0, -9], look_at: [0, 0, 0]}\n"
                       "lights:\n  - {location: [5, 5, -20]}\nobjects:\n" + "".join(objects))
    r = run_cli("render", scene, "-o", str(tmp_path / "patterns.png"), "--width", "160",
                "--height", "120", "--quality", "draft")
    assert r.returncode == 0, r.stderr
