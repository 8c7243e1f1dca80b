"""The command line's own inputs: option values, output paths, scene files that are not
regular files. Each mistake is exit 2 with a message naming it, never a traceback, and
writes nothing."""
import os
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT, requires, run_cli

SCENE = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")
HAVE_POVRAY = shutil.which("povray") is not None


def _refused(r, *words):
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    for w in words:
        assert w in r.stderr, r.stderr


@pytest.mark.parametrize("args, words", [
    (["-t", "stl", "--fa", "0"], ["--fa", "greater than 0"]),
    (["-t", "stl", "--fa", "-5"], ["--fa"]),
    (["-t", "stl", "--fa", "nan"], ["--fa", "finite"]),
    (["-t", "stl", "--fs", "0"], ["--fs"]),
    (["-t", "stl", "--fs", "-1"], ["--fs"]),
    (["-t", "stl", "--segments", "0"], ["--segments"]),
    (["-t", "stl", "--segments", "-4"], ["--segments"]),
    (["-t", "stl", "--scale", "0"], ["--scale"]),
    (["-t", "stl", "--scale", "-2"], ["--scale"]),
    (["-t", "stl", "--scale", "inf"], ["--scale"]),
    (["--max-instances", "0"], ["--max-instances", "at least 1"]),
    (["--max-file-bytes", "-1"], ["--max-file-bytes", "at least 1"]),
])
def test_bad_compile_option_values(args, words, tmp_path):
    r = run_cli(SCENE, "-o", str(tmp_path / "out.x"), *args)
    _refused(r, *words)
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("args, words", [
    (["--width", "0"], ["--width"]), (["--height", "-3"], ["--height"]),
    (["--width", "100000"], ["--width", "at most"]), (["--bands", "0"], ["--bands"]),
    (["--bands", "50", "--height", "10"], ["--bands 50"]),
])
def test_bad_render_option_values(args, words, tmp_path):
    _refused(run_cli("render", SCENE, "-o", str(tmp_path / "o.png"), *args), *words)
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("args, words", [
    (["--jobs", "-3"], ["--jobs"]), (["--jobs", "0"], ["--jobs"]),
    (["--width", "0"], ["--width"]), (["--threshold", "nan"], ["--threshold"]),
    (["--targets", ","], ["--targets names no target"]),
])
def test_bad_batch_option_values(args, words, tmp_path):
    _refused(run_cli("batch", SCENE, "--out", str(tmp_path / "out"), *args), *words)
    assert not (tmp_path / "out").exists()


def test_output_naming_a_folder_is_refused(tmp_path):
    for cmd in (["compile"], ["compile", "-t", "stl"], ["render"]):
        _refused(run_cli(*cmd, SCENE, "-o", str(tmp_path)), "is a folder")
    _refused(run_cli("compile", SCENE, "-t", "stl", "-o", str(tmp_path / "x.stl"),
                     "--report", str(tmp_path)), "is a folder")
    assert os.listdir(tmp_path) == []


def test_output_that_cannot_be_written_is_a_clear_error(tmp_path):
    (tmp_path / "file").write_text("")
    _refused(run_cli(SCENE, "-o", str(tmp_path / "file" / "out.pov")), "cannot write")


def test_batch_refuses_dash_as_its_folder(tmp_path):
    _refused(run_cli("batch", SCENE, "--out", "-", cwd=tmp_path), "--out")
    assert os.listdir(tmp_path) == []


@requires(not HAVE_POVRAY, "POV-Ray is installed by `make test`")
def test_dash_means_standard_output_for_every_single_file_target(tmp_path):
    for target, magic in (("pov", b"// Generated"), ("glb", b"glTF"), ("gltf", b"{"),
                          ("stl", None), ("3mf", b"PK")):
        r = subprocess.run([sys.executable, "-m", "gencompile.cli", SCENE, "-t", target,
                            "-o", "-", "--segments", "8"], capture_output=True, cwd=tmp_path)
        assert r.returncode == 0, r.stderr
        assert len(r.stdout) > 80 and (magic is None or r.stdout.startswith(magic))
    r = subprocess.run([sys.executable, "-m", "gencompile.cli", "render", SCENE, "-o", "-",
                        "--width", "16", "--height", "12"], capture_output=True, cwd=tmp_path)
    assert r.returncode == 0 and r.stdout.startswith(b"\x89PNG\r\n\x1a\n")
    r = subprocess.run([sys.executable, "-m", "gencompile.cli", SCENE, "-t", "stl", "-o",
                        str(tmp_path / "a.stl"), "--report", "-", "--segments", "8"],
                       capture_output=True, cwd=tmp_path, text=True)
    assert r.returncode == 0 and '"objects"' in r.stdout
    _refused(run_cli(SCENE, "-t", "obj", "-o", "-", cwd=tmp_path), "several files")
    assert sorted(os.listdir(tmp_path)) == ["a.stl"]          # never a file named '-'


def test_scheduler_without_dask_names_the_extra(tmp_path):
    # A Python whose `distributed` cannot be imported, as on an install without the extra
    stub = tmp_path / "stub"
    stub.mkdir()
    (stub / "distributed.py").write_text("raise ImportError('No module named distributed')\n")
    env = dict(os.environ, PYTHONPATH=str(stub))
    for cmd in (["batch", SCENE, "--out", str(tmp_path / "o")],
                ["render", SCENE, "-o", str(tmp_path / "o.png"), "--bands", "2"]):
        r = run_cli(*cmd, "--scheduler", "tcp://127.0.0.1:9", env=env)
        _refused(r, "gencompile[cluster]")


@pytest.mark.parametrize("kind", ["dev_zero", "fifo", "folder"])
def test_scene_that_is_not_a_regular_file_is_refused_without_reading(kind, tmp_path):
    scene = tmp_path / "scene.yaml"
    if kind == "dev_zero":
        scene.symlink_to("/dev/zero")
    elif kind == "fifo":
        os.mkfifo(scene)
    else:
        scene.mkdir()
    r = run_cli(str(scene), "-o", str(tmp_path / "out.pov"), timeout=20)
    _refused(r, "not a regular file")
    assert not (tmp_path / "out.pov").exists()


def test_help_shows_every_option_with_its_default():
    top = run_cli("--help")
    assert top.returncode == 0
    for opt in ("--target", "--segments", "--max-instances", "(default: 12.0)"):
        assert opt in top.stdout
    r = " ".join(run_cli("render", "--help").stdout.split())
    for text in ("--width", "(default: 640)", "(default: 480)", "(default: normal)",
                 "(default: 10000000)", "--max-calls"):
        assert text in r
    b = " ".join(run_cli("batch", "--help").stdout.split())
    assert "(default: 320)" in b and "(default: 40.0)" in b


def test_a_temporary_left_by_a_killed_write_is_removed_by_the_next(tmp_path):
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    out = tmp_path / "out.pov"
    left = tmp_path / f".out.pov.{dead.pid}.tmp"      # a kill between link and rename
    left.write_text("partial")
    assert run_cli(SCENE, "-o", str(out)).returncode == 0
    assert sorted(os.listdir(tmp_path)) == ["out.pov"]


def test_every_limit_has_its_option():
    from dataclasses import fields

    from gencompile.cli import LIMIT_HELP, _parser
    from gencompile.limits import Limits
    # every numeric limit is a --max-* option; include_paths (where files may be read
    # from) is the repeatable --include-path
    assert set(LIMIT_HELP) == {f.name for f in fields(Limits)} - {"include_paths"}
    a = _parser().parse_args(["compile", "x.yaml", "--max-triangles", "7",
                              "--include-path", "lib", "--include-path", "more"])
    assert a.max_triangles == 7 and a.max_values == Limits().max_values
    from gencompile.cli import _limits
    assert _limits(a).include_paths == ("lib", "more")
