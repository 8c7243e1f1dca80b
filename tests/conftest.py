"""Shared fixtures: paths, the thesis reference folder, running the CLI."""
from __future__ import annotations

import glob
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.environ.get("GENCOMPILE_SHARED", os.path.join(os.path.dirname(ROOT), "shared"))
THESIS = os.path.join(SHARED, "thesis")
# Every example scene, thesis figures first (paths relative to ROOT).
EXAMPLES = sorted(glob.glob("examples/thesis/*.yaml", root_dir=ROOT)) + \
    sorted(glob.glob("examples/*.yaml", root_dir=ROOT))
THESIS_FIGURES = ("fig03", "fig04", "fig10", "fig11_1", "fig14", "fig18", "fig19", "fig22")


def requires(missing: bool, reason: str):
    """Skip when a tool is missing on a developer's machine; never in CI (CI=true), where
    `make test` installs it and a missing tool must fail the run."""
    return pytest.mark.skipif(missing and not os.environ.get("CI"), reason=reason)


def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true",
                     help="rewrite tests/golden/ from the current compiler output")


@pytest.fixture
def update_golden(request):
    return request.config.getoption("--update-golden")


def run_cli(*args, cwd=ROOT, env=None, timeout=120):
    """Run `gencompile ARGS` in a fresh process; returns the CompletedProcess."""
    return subprocess.run([sys.executable, "-m", "gencompile.cli", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout, env=env)


@pytest.fixture
def cli():
    return run_cli


@pytest.fixture
def scene_file(tmp_path):
    """Write YAML text to a scene file in a temporary folder and return its path."""
    def make(text: str, name: str = "scene.yaml") -> str:
        p = tmp_path / name
        p.write_text(text, encoding="utf-8")
        return str(p)
    return make
