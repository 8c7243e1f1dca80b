"""User errors: compiler-style diagnostics at file:line:col, exit 2, nothing written."""
import os

import pytest

GOOD_HEAD = """camera: {location: [0, 0, -5], look_at: [0, 0, 0]}
lights:
  - {location: [10, 10, -10]}
"""

CASES = [
    # (scene text, expected "line:col", expected message fragment)
    ("camera: {location: [0, 0, -5], look_at_: [0, 0, 0]}\nobjects: []\n",
     "1:32", "unknown key 'look_at_' in camera (did you mean 'look_at'?)"),
    (GOOD_HEAD + "objects:\n  - spher: {radius: 1}\n",
     "5:5", "unknown object kind or definition 'spher' (did you mean 'sphere'?)"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: 1}\n    materail: Red\n",
     "6:5", "did you mean 'material'?"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: 1}\n    material: Chrome_Metl\n",
     "6:15", "unknown material 'Chrome_Metl' (did you mean 'Chrome_Metal'?)"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: 'sin(t'}\n",
     "5:28", "expected ')'"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: '__import__(\"os\")'}\n",
     "5:23", "'__import__' is not allowed"),
    (GOOD_HEAD + "objects:\n  - sphere: {center: [0, 0, 0]}\n",
     "5:13", "missing key 'radius' in sphere"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: [1, 2, 3]}\n",
     "5:22", "expected a number or expression in radius"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: 1}\n    translate: [1, 2]\n",
     "6:16", "translate"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: 1/0}\n",
     "5:23", "division by zero"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: radius*2}\n",
     "5:22", "unknown name 'radius'"),
    (GOOD_HEAD + "define:\n  dot: {params: [r], sphere: {radius: r}}\n"
     "objects:\n  - dot: {rr: 1}\n",
     "7:11", "'dot' has no param 'rr' (did you mean 'r'?)"),
    (GOOD_HEAD + "define:\n  dot: {params: [r], sphere: {radius: r}}\n"
     "objects:\n  - dot: {}\n",
     "7:5", "missing argument 'r'"),
    (GOOD_HEAD + "define:\n  loop: {params: [n], loop: {n: n + 1}}\n"
     "objects:\n  - loop: {n: 0}\n",
     "5:23", "nest deeper than 64 levels"),
    (GOOD_HEAD + "objects:\n  - repeat: {t: {from: 0, to: 1e12}}\n    sphere: {radius: 1}\n",
     "5:17", "more than the limit"),
    ("objects:\n  - sphere: {radius: 1\n", "3:1", "YAML syntax error"),
    ("objects: [1, 2\n", "2:1", "YAML syntax error"),
    ("", "1:1", "the file is empty"),
    ("- just\n- a list\n", "1:1", "expected a mapping here"),
    ("a: &a [1]\nobjects: *b\n", "2:10", "unknown alias"),
    ("objects: []\nobjects: []\n", "2:1", "duplicate key 'objects'"),
    (GOOD_HEAD + "settings: {max_trace_level: 300}\nobjects: []\n",
     "4:29", "out of range"),
    (GOOD_HEAD + "objects:\n  - sphere: {radius: 1}\n    box: {corner1: 0, corner2: 1}\n",
     "6:5", "an object has one kind"),
]


@pytest.mark.parametrize("text, where, message", CASES)
def test_diagnostic(cli, scene_file, tmp_path, text, where, message):
    path = scene_file(text)
    out = tmp_path / "out.pov"
    r = cli(path, "-o", str(out))
    assert r.returncode == 2, r.stderr
    first = r.stderr.splitlines()[0]
    assert first.startswith(f"{path}:{where}: error: "), r.stderr
    assert message in first, r.stderr
    assert "Traceback" not in r.stderr
    assert not out.exists()
    assert os.listdir(tmp_path) == ["scene.yaml"]  # no temporary file left either


def test_diagnostic_shows_source_line_and_caret(cli, scene_file):
    path = scene_file("camera: {location: [0, 0, -5], look_at_: [0, 0, 0]}\nobjects: []\n")
    r = cli(path, "-o", "-")
    lines = r.stderr.splitlines()
    assert lines[1] == "  in camera.look_at_"
    assert lines[2] == "    1 | camera: {location: [0, 0, -5], look_at_: [0, 0, 0]}"
    assert lines[3] == "      |                                " + "^"


def test_failed_compile_keeps_the_previous_output(cli, scene_file, tmp_path):
    good = scene_file("objects:\n  - sphere: {radius: 1}\n", "good.yaml")
    out = tmp_path / "out.pov"
    assert cli(good, "-o", str(out)).returncode == 0
    before = out.read_bytes()
    bad = scene_file("objects:\n  - sphere: {radius: -1}\n", "bad.yaml")
    r = cli(bad, "-o", str(out))
    assert r.returncode == 2 and "radius must be positive" in r.stderr
    assert out.read_bytes() == before


def test_alias_bomb_is_refused(cli, scene_file):
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 9):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i-1}"] * 10) + "]")
    lines.append("objects: *a8")
    r = cli(scene_file("\n".join(lines) + "\n"))
    assert r.returncode == 2 and "alias bomb" in r.stderr


def test_deep_nesting_is_refused(cli, scene_file):
    r = cli(scene_file("objects: " + "[" * 10000 + "]" * 10000 + "\n"))
    assert r.returncode == 2 and "nesting deeper than" in r.stderr
    assert "Traceback" not in r.stderr


def test_non_utf8_is_reported_at_its_line(cli, tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_bytes(b"objects:\n  - sphere: {radius: 1}\n# caf\xe9\n")
    r = cli(str(p))
    assert r.returncode == 2
    assert r.stderr.startswith(f"{p}:3:6: error: the file is not valid UTF-8")


def test_unknown_set_param(cli, scene_file):
    path = scene_file("params: {fx: 1}\nobjects: []\n")
    r = cli(path, "--set", "fz=2", "-o", "-")
    assert r.returncode == 2 and "no param 'fz' (did you mean 'fx'?)" in r.stderr


def test_unknown_target(cli, scene_file):
    r = cli(scene_file("objects: []\n"), "--target", "povv")
    assert r.returncode == 2 and "did you mean 'pov'" in r.stderr


def test_internal_error_is_marked_as_a_bug(tmp_path):
    # A bug (not the user's fault) exits 1 with a request to report it and a traceback.
    import subprocess
    import sys
    code = ("import gencompile.cli as c, gencompile\n"
            "gencompile.compile_result = lambda *a, **k: 1/0\n"
            "c.main(['x.yaml'])\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 1
    assert "internal error" in r.stderr and "Traceback" in r.stderr
