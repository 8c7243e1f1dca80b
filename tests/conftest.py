"""Shared fixtures: paths, the thesis reference folder, running the CLI; how the suite
runs on two xdist workers (`make test`)."""
from __future__ import annotations

import contextlib
import glob
import inspect
import os
import subprocess
import sys
import time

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


def run_python(code: str, cwd, env=None) -> str:
    """Run `code` in a fresh interpreter (python -c) in `cwd`; its stdout, after checking
    it exited 0."""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       cwd=cwd, env=env)
    assert r.returncode == 0, r.stderr
    return r.stdout


def wait_for(cond, timeout, step=0.02):
    """Whether `cond()` holds within `timeout` seconds, asked every `step`."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cond():
            return True
        time.sleep(step)
    return cond()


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


# ------------------------------------------------- the suite on xdist workers (`make test`)

TESTS = os.path.dirname(os.path.abspath(__file__))
# Tests that wait for background work (started at the session's start) run last, when it
# is most likely done.
WAITS_FOR_BACKGROUND = {"openscad_exports"}


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Under `--dist loadgroup`, tests sharing one of our module-scoped fixtures (a file's
    expensive set-up) go to one worker, so that it is built once, not once per worker: an
    `xdist_group` mark per set of such tests. Tests that wait for background work go last."""
    parent = {}

    def root(key):
        while parent.setdefault(key, key) != key:
            key = parent[key]
        return key

    shared = {}
    for item in items:
        keys = [f"{d.baseid}::{name}"
                for name, defs in getattr(item, "_fixtureinfo", None).name2fixturedefs.items()
                for d in defs[-1:]
                if d.scope in ("module", "class", "package") and _ours(d.func)] \
            if getattr(item, "_fixtureinfo", None) else []
        for k in keys[1:]:
            parent[root(k)] = root(keys[0])
        if keys:
            shared[item] = keys[0]
    for item, key in shared.items():
        item.add_marker(pytest.mark.xdist_group(root(key)))
    items.sort(key=lambda item: bool(WAITS_FOR_BACKGROUND & set(getattr(item, "fixturenames", ()))))


def _ours(func) -> bool:
    try:
        return os.path.abspath(inspect.getsourcefile(func)).startswith(TESTS + os.sep)
    except TypeError:
        return False


@pytest.fixture(scope="session", autouse=True)
def _background_work(request, tmp_path_factory):
    """Slow inputs the selected tests need, started before the first test so that they
    overlap the others: each test module may define a context manager
    `background_work(items, tmp_path_factory)` (its selected tests) that starts them."""
    modules = {}
    for item in request.session.items:
        module = getattr(item, "module", None)
        if hasattr(module, "background_work"):
            modules.setdefault(module, []).append(item)
    with contextlib.ExitStack() as stack:
        for module, items in modules.items():
            stack.enter_context(module.background_work(items, tmp_path_factory))
        yield
