"""The peer-scene corpus: real POV-Ray and OpenSCAD sample scenes beside their gencompile
translations (tests/corpus/README.md says which, and why the others are not there yet).

A POV-Ray original and its translation are rendered the same way by the real POV-Ray
(160x120, single-threaded, anti-aliasing 0.3, jitter off) and must agree to PSNR >= 40 dB.
An OpenSCAD original is exported to STL by OpenSCAD at `$fn = N` and its translation by
gencompile at `--segments N`: volumes within 0.5%, bounding boxes within 1% of the size
(a 2D original, in FLAT, through a wrapper that extrudes it 1 unit high, as its
translation is).
Only the copies committed under tests/corpus/ are used, so no package is needed beyond the
tools `make test` installs.
"""
from __future__ import annotations

import contextlib
import fcntl
import glob
import os
import shutil
import subprocess
import sys
import threading

import numpy as np
import pytest
import trimesh

import gencompile
from gencompile.images import load_rgb, psnr

from conftest import ROOT, THESIS, requires

CORPUS = os.path.join(ROOT, "tests", "corpus")
PSNR_MIN = 40.0
VOLUME_TOLERANCE = 0.005
BBOX_TOLERANCE = 0.01
SEGMENTS = 64
# manifold3d's and OpenSCAD's spheres are different polyhedra at one segment count (at 64:
# 0.56% and 0.40% below the exact volume). example004, a cube minus a sphere, keeps 8% of
# the cube, so the spheres' difference weighs 11 times more in its volume: it is compared
# where both spheres are finer.
SEGMENTS_FOR = {"Old/example004": 128, "Old/example006": 8, "Advanced/animation": 16,
                # 41 spheres: OpenSCAD 2021's CGAL union takes minutes at 64; at 24 the
                # spheres' difference is 0.38% of the volume
                "Functions/functions": 24,
                # a twisted extrude intersected with a revolve: OpenSCAD takes 23 s at 64,
                # 3 s at 16 (volumes 0.1% apart there, 7e-5 at 64)
                "Old/example009": 16}
# OpenSCAD's spheres have no vertex at the poles, so the flat faces of a hull of spheres
# lie (1 - cos(90/rings)) of a radius inside manifold3d's (0.9% of example006's volume at
# 16 segments): such scenes are exported with OpenSCAD's sphere tessellation.
OPTIONS_FOR = {"Old/example006": ["--openscad-spheres"],
               "Advanced/animation": ["--openscad-spheres"]}
# 2D originals: gencompile exports solids, so their translations are 1 unit deep (a text's
# depth, a linear_extrude of height 1) and the original is exported through a wrapper
# that extrudes it the same way.
FLAT = {"Functions/recursion", "Functions/list_comprehensions", "Functions/polygon_areas"}
# gencompile lays out text as POV-Ray does: centred, recursion's "6! = 720" stands 0.95
# units (of 48) left of OpenSCAD's at its left end (its volume agrees to 0.02%).
BBOX_TOLERANCE_FOR = {"Functions/recursion": 0.02}
# What an original reads beside it: include files, meshes, images, fonts.
DATA_FILES = (".inc", ".stl", ".png", ".ttf", ".dxf",
              ".py")   # a converter that wrote a generated translation beside its original


def pairs(package: str, ext: str) -> list:
    """The originals under tests/corpus/<package>/ that have a translation beside them,
    as paths relative to that folder without the extension."""
    root = os.path.join(CORPUS, package)
    return sorted(os.path.relpath(p, root)[:-len(ext)]
                  for p in glob.glob(os.path.join(root, "**", "*" + ext), recursive=True)
                  if os.path.exists(p[:-len(ext)] + ".yaml"))


POVRAY_PAIRS = pairs("povray", ".pov")
OPENSCAD_PAIRS = pairs("openscad", ".scad")

needs_povray = requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
needs_openscad = requires(shutil.which("openscad") is None, "OpenSCAD is installed by `make test`")


# ----------------------------------------------------------------------------- POV-Ray

def render_pov(pov: str, png: str) -> np.ndarray:
    """Render a .pov in its own folder (its #includes beside it) at 160x120, one thread."""
    cmd = ["povray", f"+I{os.path.basename(pov)}", f"+O{png}", "+W160", "+H120", "-D",
           "+A0.3", "-J", "+WT1", "+FN"]
    r = subprocess.run(cmd, cwd=os.path.dirname(os.path.abspath(pov)), capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0 and os.path.exists(png), f"POV-Ray failed on {pov}:\n{r.stderr[-2000:]}"
    return load_rgb(png)


def sdl_psnr(ours_sdl: str, theirs_sdl: str, tmp_path):
    """(PSNR, ours, theirs): two SDL texts rendered by render_pov in tmp_path."""
    (tmp_path / "theirs.pov").write_text(theirs_sdl)
    return _psnr_against_theirs(ours_sdl, tmp_path)


def hand_written_psnr(ours_sdl: str, name: str, tmp_path):
    """(PSNR, ours, theirs): gencompile's SDL rendered against the hand-written
    tests/looks/<name>.pov, both by render_pov."""
    shutil.copy(os.path.join(ROOT, "tests", "looks", name + ".pov"), tmp_path / "theirs.pov")
    return _psnr_against_theirs(ours_sdl, tmp_path)


def _psnr_against_theirs(ours_sdl: str, tmp_path):
    (tmp_path / "ours.pov").write_text(ours_sdl)
    ours = render_pov(str(tmp_path / "ours.pov"), str(tmp_path / "ours.png"))
    theirs = render_pov(str(tmp_path / "theirs.pov"), str(tmp_path / "theirs.png"))
    return psnr(theirs, ours), ours, theirs


def render_psnr(original_pov: str, translation_yaml: str, tmp_path) -> float:
    """PSNR between the render of the original and that of the translation's SDL, both in
    a copy of the original's folder so that both find the same files."""
    work = tmp_path / "scene"
    shutil.copytree(os.path.dirname(os.path.abspath(original_pov)), work)
    sdl = work / "translation-by-gencompile.pov"
    gencompile.compile_to_file(translation_yaml, str(sdl))
    ours = render_pov(str(sdl), str(tmp_path / "translation.png"))
    theirs = render_pov(str(work / os.path.basename(original_pov)), str(tmp_path / "original.png"))
    return psnr(theirs, ours)


if POVRAY_PAIRS:   # the POV-Ray scenes translated so far (README)
    @needs_povray
    @pytest.mark.parametrize("name", POVRAY_PAIRS)
    def test_povray_translation_renders_like_the_original(name, tmp_path):
        base = os.path.join(CORPUS, "povray", name)
        assert render_psnr(base + ".pov", base + ".yaml", tmp_path) >= PSNR_MIN


@needs_povray
def test_the_render_comparison_tells_a_wrong_translation(tmp_path):
    # The harness on a pair that exists today, the thesis' fig03 and its translation; a
    # sphere 5% larger must fail it.
    original = os.path.join(THESIS, "fig03.pov")
    good = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")
    assert render_psnr(original, good, tmp_path / "good") >= PSNR_MIN
    text = open(good, encoding="utf-8").read()
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(text.replace("radius: 1}", "radius: 1.05}"), encoding="utf-8")
    assert wrong.read_text(encoding="utf-8") != text
    assert render_psnr(original, str(wrong), tmp_path / "wrong") < PSNR_MIN


# ----------------------------------------------------------------------------- OpenSCAD

def openscad_stl(scad: str, out: str, segments: int, flat=False, started=None) -> str:
    """Export `scad` to the STL `out` with OpenSCAD at `$fn = segments`; `started` is
    called with the OpenSCAD process (so a session can end it)."""
    if flat:        # a 2D scene, extruded 1 unit high
        wrapper = out[:-4] + "-extruded.scad"
        with open(wrapper, "w", encoding="utf-8") as f:
            f.write(f"module original_2d() {{ include <{os.path.abspath(scad)}> }}\n"
                    "linear_extrude(height = 1) original_2d();\n")
        scad = wrapper
    p = subprocess.Popen(["openscad", "-D", f"$fn={segments}", "-o", out, scad],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if started:
        started(p)
    try:
        _, stderr = p.communicate(timeout=900)
    finally:
        p.kill()
        p.wait()
    assert p.returncode == 0 and os.path.exists(out), f"OpenSCAD failed on {scad}:\n{stderr[-2000:]}"
    return out


def gencompile_stl(yaml_path: str, out: str, segments: int, options=()) -> str:
    r = subprocess.run([sys.executable, "-m", "gencompile.cli", yaml_path, "-t", "stl",
                        "--segments", str(segments), *options, "-o", out],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, f"gencompile failed on {yaml_path}:\n{r.stderr[-2000:]}"
    return out


def mesh_mismatch(ours: str, theirs: str, bbox_tolerance=BBOX_TOLERANCE) -> list:
    """What differs beyond the tolerances between two STL files (empty when they agree)."""
    a, b = trimesh.load(ours), trimesh.load(theirs)
    size = float((b.bounds[1] - b.bounds[0]).max())
    problems = []
    if abs(a.volume - b.volume) > VOLUME_TOLERANCE * abs(b.volume):
        problems.append(f"volume {a.volume:.6g} vs OpenSCAD's {b.volume:.6g}")
    off = float(np.abs(a.bounds - b.bounds).max())
    if off > bbox_tolerance * size:
        problems.append(f"bounding box {a.bounds.tolist()} vs OpenSCAD's {b.bounds.tolist()}")
    return problems


class OpenSCADExports:
    """The OpenSCAD originals' STL exports of one test run, each made once: in the
    background from the session's start (OpenSCAD is single-threaded and slow: the Menger
    sponge takes over a minute), or by the test that needs it first. A file lock per
    export shares them between the run's xdist workers, which all see one folder."""

    def __init__(self, folder):
        self.folder = folder
        self.stopping = threading.Event()
        self.running = []           # OpenSCAD processes of the background threads
        self.threads = []

    def get(self, name: str) -> str:
        """The STL of original `name`, made now if no one has made it yet."""
        return self._make(name, wait=True)

    def start(self, names, threads: int) -> None:
        """Export `names` in the background, `threads` at a time."""
        queue = list(names)
        mutex = threading.Lock()

        def work():
            while not self.stopping.is_set():
                with mutex:
                    if not queue:
                        return
                    name = queue.pop(0)
                try:
                    self._make(name, wait=False, started=self.running.append)
                except Exception:   # the test that needs it exports it again and says why
                    pass
        self.threads = [threading.Thread(target=work, daemon=True) for _ in range(threads)]
        for t in self.threads:
            t.start()

    def stop(self) -> None:
        self.stopping.set()
        for p in self.running:
            p.kill()
        for t in self.threads:
            t.join()

    def _make(self, name: str, wait: bool, started=None):
        stem = self.folder / name.replace("/", "_")
        out = stem.with_suffix(".stl")
        fd = os.open(stem.with_suffix(".lock"), os.O_RDWR | os.O_CREAT, 0o600)
        try:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
            except BlockingIOError:
                return None         # another thread or worker is exporting it
            if not out.exists():
                part = f"{stem}-{os.getpid()}-{threading.get_ident()}.stl"
                openscad_stl(os.path.join(CORPUS, "openscad", name + ".scad"), part,
                             SEGMENTS_FOR.get(name, SEGMENTS), name in FLAT, started)
                os.replace(part, out)
            return str(out)
        finally:
            os.close(fd)


# The slowest exports, started first (CPU seconds measured, OpenSCAD 2021: 34, 32, 28, 20,
# 12, 7; all of them take 160 s).
SLOWEST_EXPORTS = ["Old/example019", "Old/example022", "Functions/functions", "Old/example024",
                   "Advanced/surface_image", "Parametric/sign"]


def wanted_exports(items) -> list:
    """The originals the selected tests compare with, the slowest first."""
    wanted = set()
    for item in items:
        if "openscad_exports" in getattr(item, "fixturenames", ()):
            params = getattr(getattr(item, "callspec", None), "params", {})
            wanted.add(params.get("name", "Old/example004"))
    rank = {n: i for i, n in enumerate(SLOWEST_EXPORTS)}
    return sorted(wanted, key=lambda n: (rank.get(n, len(rank)), n))


def _exports_folder(tmp_path_factory):
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent          # the run's folder, above each worker's own
    folder = base / "openscad-exports"
    folder.mkdir(exist_ok=True)
    return folder


@contextlib.contextmanager
def background_work(items, tmp_path_factory):
    """Started by conftest at the session's start: the selected tests' OpenSCAD exports,
    two at a time (one per worker under xdist, whose two workers share them)."""
    exports = OpenSCADExports(_exports_folder(tmp_path_factory))
    if shutil.which("openscad"):
        exports.start(wanted_exports(items), 1 if os.environ.get("PYTEST_XDIST_WORKER") else 2)
    try:
        yield
    finally:
        exports.stop()


@pytest.fixture(scope="session")
def openscad_exports(tmp_path_factory):
    """The run's OpenSCAD exports: `.get(name)` waits for one or makes it."""
    return OpenSCADExports(_exports_folder(tmp_path_factory))


@needs_openscad
@pytest.mark.parametrize("name", OPENSCAD_PAIRS)
def test_openscad_translation_exports_like_the_original(name, openscad_exports, tmp_path):
    ours = gencompile_stl(os.path.join(CORPUS, "openscad", name + ".yaml"),
                          str(tmp_path / "ours.stl"), SEGMENTS_FOR.get(name, SEGMENTS),
                          OPTIONS_FOR.get(name, ()))
    assert mesh_mismatch(ours, openscad_exports.get(name),
                         BBOX_TOLERANCE_FOR.get(name, BBOX_TOLERANCE)) == []


@needs_openscad
def test_the_mesh_comparison_tells_a_wrong_translation(openscad_exports, tmp_path):
    text = open(os.path.join(CORPUS, "openscad", "Old", "example004.yaml"),
                encoding="utf-8").read()
    wrong = tmp_path / "wrong.yaml"
    wrong.write_text(text.replace("radius: 20", "radius: 20.2"), encoding="utf-8")
    ours = gencompile_stl(str(wrong), str(tmp_path / "wrong.stl"), 128)
    assert any("volume" in p for p in mesh_mismatch(ours, openscad_exports.get("Old/example004")))
    moved = tmp_path / "moved.yaml"
    moved.write_text(text.replace("  - example004:\n", "  - example004:\n    translate: [0, 0, 1]\n"),
                     encoding="utf-8")
    ours = gencompile_stl(str(moved), str(tmp_path / "moved.stl"), 128)
    assert any("bounding box" in p for p in mesh_mismatch(ours, openscad_exports.get("Old/example004")))


# ----------------------------------------------------------------------------- the folder

def test_every_corpus_file_is_an_original_with_its_translation():
    files = [os.path.relpath(p, CORPUS) for p in glob.glob(os.path.join(CORPUS, "**", "*"),
                                                           recursive=True) if os.path.isfile(p)]
    originals = {f"povray/{n}" for n in POVRAY_PAIRS} | {f"openscad/{n}" for n in OPENSCAD_PAIRS}
    for f in files:
        stem, ext = os.path.splitext(f)
        if f == "README.md" or ext in DATA_FILES:      # an original's own files
            continue
        assert stem in originals, f"{f} has no original or no translation beside it"
    assert len(OPENSCAD_PAIRS) >= 1
