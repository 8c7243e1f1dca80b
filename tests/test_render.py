"""Rendering with the real POV-Ray: the thesis gallery against its reference SDL."""
import glob
import os
import shutil
import subprocess
import sys

import pytest

import gencompile
from gencompile.diagnostics import RenderError
from gencompile.povray import render_sdl

from conftest import ROOT, SHARED, THESIS, THESIS_FIGURES, requires

COMPARE = os.path.join(SHARED, "tools", "compare-render")

pytestmark = requires(shutil.which("povray") is None, "POV-Ray is installed by `make test`")


def test_the_shared_folder_is_there():
    # Not a skip: without the references the fidelity tests below would prove nothing.
    assert os.path.isdir(THESIS), f"{THESIS} is missing (set GENCOMPILE_SHARED)"
    assert os.access(COMPARE, os.X_OK)


@pytest.mark.parametrize("fig", THESIS_FIGURES)
def test_thesis_figure_renders_like_the_reference(fig, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    candidate = tmp_path / f"{fig}.pov"
    gencompile.compile_to_file(f"examples/thesis/{fig}.yaml", str(candidate))
    r = subprocess.run([sys.executable, COMPARE, os.path.join(THESIS, f"{fig}.pov"),
                        str(candidate)], capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith("match: psnr=")


def _png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n"
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


@pytest.mark.parametrize("example", sorted(glob.glob("examples/*.yaml", root_dir=ROOT)))
def test_own_examples_render(example, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    out = tmp_path / "x.png"
    gencompile.render(example, str(out), width=80, height=60, quality="draft")
    assert _png_size(out) == (80, 60)


def test_render_cli_writes_the_png(cli, tmp_path):
    out = tmp_path / "sub" / "fig03.png"
    r = cli("render", "examples/thesis/fig03.yaml", "-o", str(out), "--width", "64",
            "--height", "48", "--quality", "draft")
    assert r.returncode == 0, r.stderr
    assert _png_size(out) == (64, 48)


def test_render_cli_from_another_folder_writes_where_asked(cli, tmp_path):
    # POV-Ray refuses to write outside its working folder and /tmp; gencompile copes.
    dest = os.path.join(ROOT, "out", "test-render-elsewhere.png")
    try:
        r = cli("render", os.path.join(ROOT, "examples/thesis/fig03.yaml"), "-o", dest,
                "--width", "32", "--height", "24", cwd=str(tmp_path))
        assert r.returncode == 0, r.stderr
        assert _png_size(dest) == (32, 24)
    finally:
        if os.path.exists(dest):
            os.unlink(dest)


def test_povray_parse_errors_are_reported(tmp_path):
    with pytest.raises(RenderError) as e:
        render_sdl("#version 3.7;\nsphere { <0,0,0> 1 pigment { color NoSuchColour } }\n",
                   str(tmp_path / "x.png"), 32, 24)
    msg = e.value.message
    assert "POV-Ray failed" in msg and "Parse Error" in msg and "NoSuchColour" in msg
    assert not (tmp_path / "x.png").exists()


def test_missing_povray_names_the_debian_package(cli, tmp_path):
    env = dict(os.environ, PATH=os.path.dirname(sys.executable))
    r = cli("render", "examples/thesis/fig03.yaml", "-o", str(tmp_path / "x.png"), env=env)
    assert r.returncode == 2
    assert "apt-get install povray" in r.stderr
    assert not (tmp_path / "x.png").exists()
