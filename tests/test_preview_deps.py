"""`gencompile preview` follows every file a scene reads: the watch list of its Sources
(files read, places looked, missing files), the watcher's changing set, and real
previews rebuilt by edits of a PNG, a DXF, an STL and an imported YAML file."""
import os
import shutil
import time

import pytest

from gencompile import preview as pv
from gencompile.diagnostics import LoadError
from gencompile.limits import Limits
from gencompile.sources import Sources, file_state

from conftest import requires, wait_for

NO_POVRAY = shutil.which("povray") is None
POLL = 0.02

SCENE = """\
import: [parts.yaml]
camera: {location: [0, 2, -6], look_at: [0, 0, 0]}
lights: [{location: [5, 10, -10], color: White}]
objects:
  - box: {corner1: [-1, -1, 0], corner2: [1, 1, 0.1]}
    material: {pigment: {image_map: {file: tex.png}}}
  - linear_extrude: {height: 1, profile: {dxf: {file: d.dxf}}}
    translate: [2, lift, 0]
  - mesh: {file: MESH}
    translate: [-2, 0, 0]
"""


def write_png(path, rgb):
    from PIL import Image
    Image.new("RGB", (4, 4), rgb).save(path)


def write_dxf(path, side):
    import ezdxf
    doc = ezdxf.new("R2010")
    doc.modelspace().add_lwpolyline([(0, 0), (side, 0), (side, side), (0, side)], close=True)
    doc.saveas(path)


def write_stl(path, size):
    import trimesh
    trimesh.creation.box((size, size, size)).export(str(path))


@pytest.fixture
def folder(tmp_path):
    write_png(tmp_path / "tex.png", (255, 0, 0))
    write_dxf(tmp_path / "d.dxf", 1)
    write_stl(tmp_path / "a.stl", 1)
    (tmp_path / "parts.yaml").write_text("params: {lift: 0}\n")
    (tmp_path / "s.yaml").write_text(SCENE.replace("MESH", "a.stl"))
    return tmp_path


# ---------------------------------------------------------------- the watch list


def test_the_watch_list_has_every_file_read_and_every_place_looked(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "s.yaml").write_text("objects: []\n")
    write_png(tmp_path / "tex.png", (1, 2, 3))
    (tmp_path / "lib" / "found.stl").write_text("solid x\nendsolid x\n")
    src = Sources(str(tmp_path / "s.yaml"), Limits(include_paths=(str(tmp_path / "lib"),)))
    src.scene()
    src.read("tex.png")
    src.read("found.stl")                   # on the --include-path: the scene's folder first
    with pytest.raises(LoadError):
        src.read("gone.png")                # missing: watched where it would be found
    with pytest.raises(LoadError):
        src.read("../outside.png")          # refused: nothing to watch
    fonts = tmp_path / "fonts"
    fonts.mkdir()
    (fonts / "f.ttf").write_bytes(b"not really a font")
    src.read_library("f.ttf", [str(tmp_path / "nofonts"), str(fonts)])
    got = src.watch_list()
    t = str(tmp_path)
    assert list(got) == [f"{t}/s.yaml", f"{t}/tex.png", f"{t}/found.stl", f"{t}/lib/found.stl",
                         f"{t}/gone.png", f"{t}/lib/gone.png", f"{t}/f.ttf",
                         f"{t}/nofonts/f.ttf", f"{t}/fonts/f.ttf"]
    assert got[f"{t}/tex.png"] == file_state(f"{t}/tex.png") is not None
    assert [p for p, state in got.items() if state is None] == [
        f"{t}/found.stl", f"{t}/gone.png", f"{t}/lib/gone.png", f"{t}/f.ttf",
        f"{t}/nofonts/f.ttf"]


def test_the_watch_list_keeps_the_state_from_before_the_first_read(tmp_path):
    (tmp_path / "s.yaml").write_text("objects: []\n")
    (tmp_path / "x.dat").write_text("1")
    src = Sources(str(tmp_path / "s.yaml"))
    src.read("x.dat")
    before = file_state(str(tmp_path / "x.dat"))
    (tmp_path / "x.dat").write_text("22")   # changed after this build read it
    src.read("x.dat")
    assert src.watch_list()[str(tmp_path / "x.dat")] == before


def test_a_missing_import_is_watched_even_though_the_compile_failed(tmp_path):
    import gencompile
    (tmp_path / "s.yaml").write_text("import: [lib/parts.yaml]\nobjects: []\n")
    src = Sources(str(tmp_path / "s.yaml"))
    with pytest.raises(gencompile.GenCompileError, match="no such file"):
        gencompile.build(src.scene())
    assert src.watch_list() == {str(tmp_path / "s.yaml"): file_state(str(tmp_path / "s.yaml")),
                                str(tmp_path / "lib" / "parts.yaml"): None}


# ---------------------------------------------------------------- the watcher's set


def test_the_watcher_follows_the_set_it_is_given(tmp_path):
    a, b, c = (str(tmp_path / n) for n in "abc")
    for p in (a, b):
        with open(p, "w") as f:
            f.write("1")
    fired = []
    w = pv.Watcher([a], lambda: fired.append(1), interval=POLL)
    w.start()
    try:
        w.watch({b: file_state(b), c: None})
        with open(a, "w") as f:
            f.write("22")                    # no longer watched
        time.sleep(0.2)
        assert fired == [] and sorted(w.paths) == [b, c]
        with open(c, "w") as f:
            f.write("1")                     # a missing file appears
        assert wait_for(lambda: len(fired) == 1, 2)
        with open(b, "w") as f:
            f.write("333")
        assert wait_for(lambda: len(fired) == 2, 2)
        os.unlink(b)                         # gone for good: counts after MISSING_SECONDS
        time.sleep(pv.MISSING_SECONDS / 2)
        assert len(fired) == 2
        assert wait_for(lambda: len(fired) == 3, 2)
        time.sleep(0.1)
        assert len(fired) == 3
    finally:
        w.stopped.set()


def test_a_state_given_with_the_set_that_differs_already_counts(tmp_path):
    a = str(tmp_path / "a")
    with open(a, "w") as f:
        f.write("1")
    old = file_state(a)
    with open(a, "w") as f:
        f.write("22")                        # saved while the build that read it ran
    fired = []
    w = pv.Watcher([], lambda: fired.append(1), interval=POLL)
    w.start()
    try:
        w.watch({a: old})
        assert wait_for(lambda: fired == [1], 2)
    finally:
        w.stopped.set()


# ---------------------------------------------------------------- real previews


class Running:
    """A watching Preview of `scene` and the means to wait for its next build."""

    def __init__(self, scene):
        self.p = pv.Preview(str(scene), width=32, height=24)
        self.p.start(watch=True, interval=POLL)
        try:
            self.done = self.settled(0)
        except BaseException:
            self.p.stop()
            raise

    def settled(self, after: int, timeout: float = 20) -> dict:
        """The state once a build newer than `after` has finished (or failed)."""
        p = self.p

        def finished():
            s = p.state
            return (p.generation > after and not s["building"] and s["status"] != "starting"
                    and (s["status"] == "error" or s["render"]["build"] == p.generation)
                    and p.watched_build == p.generation)
        assert wait_for(finished, timeout), f"no new build after {after}: {p.state}"
        with p.cond:
            return {"generation": p.generation, "state": p.state, "files": dict(p.files)}

    def after_edit(self, edit) -> dict:
        edit()
        self.done = self.settled(self.done["generation"])
        return self.done

    def stop(self):
        self.p.stop()


@pytest.fixture
def running(folder):
    r = Running(folder / "s.yaml")
    yield r
    r.stop()


@requires(NO_POVRAY, "POV-Ray is installed by `make test`")
def test_editing_a_png_a_dxf_a_mesh_or_an_import_rebuilds_the_preview(folder, running):
    first = running.done
    assert first["state"]["status"] == "ok", first["state"]["diagnostics"]
    watched = set(running.p.watcher.paths)
    assert {str(folder / n) for n in ("s.yaml", "parts.yaml", "tex.png", "d.dxf", "a.stl")} \
        <= watched
    before = first["files"]
    now = running.after_edit(lambda: write_png(folder / "tex.png", (0, 0, 255)))
    assert now["files"]["render.png"] != before["render.png"]      # POV-Ray reads the PNG
    assert now["files"]["view.glb"] != before["view.glb"]          # the glb embeds it
    for edit in (lambda: write_dxf(folder / "d.dxf", 2),
                 lambda: write_stl(folder / "a.stl", 1.5),
                 lambda: (folder / "parts.yaml").write_text("params: {lift: 1.5}\n")):
        before = now
        now = running.after_edit(edit)
        assert now["state"]["status"] == "ok", now["state"]["diagnostics"]
        assert now["files"]["view.glb"] != before["files"]["view.glb"]
        assert now["files"]["render.png"] != before["files"]["render.png"]


@requires(NO_POVRAY, "POV-Ray is installed by `make test`")
def test_a_scene_that_reads_another_file_stops_watching_the_old_one(folder, running):
    write_stl(folder / "b.stl", 0.5)
    now = running.after_edit(
        lambda: (folder / "s.yaml").write_text(SCENE.replace("MESH", "b.stl")))
    assert now["state"]["status"] == "ok", now["state"]["diagnostics"]
    watched = running.p.watcher.paths
    assert str(folder / "b.stl") in watched and str(folder / "a.stl") not in watched
    write_stl(folder / "a.stl", 2)                               # no longer read: no build
    time.sleep(0.3)
    assert running.p.generation == now["generation"]
    running.after_edit(lambda: write_stl(folder / "b.stl", 2))   # the new one is followed


@requires(NO_POVRAY, "POV-Ray is installed by `make test`")
def test_a_missing_file_is_watched_its_creation_rebuilds_its_deletion_is_an_error(folder):
    (folder / "s.yaml").write_text(SCENE.replace("MESH", "later.stl"))
    r = Running(folder / "s.yaml")
    try:
        assert r.done["state"]["status"] == "error"
        assert "later.stl" in r.done["state"]["diagnostics"]
        assert str(folder / "later.stl") in r.p.watcher.paths
        made = r.after_edit(lambda: write_stl(folder / "later.stl", 1))
        assert made["state"]["status"] == "ok", made["state"]["diagnostics"]
        gone = r.after_edit(lambda: os.unlink(folder / "later.stl"))
        assert gone["state"]["status"] == "error" and "later.stl" in gone["state"]["diagnostics"]
        assert gone["files"]["view.glb"] == made["files"]["view.glb"]   # the last good view
        back = r.after_edit(lambda: write_stl(folder / "later.stl", 0.5))
        assert back["state"]["status"] == "ok", back["state"]["diagnostics"]
        assert back["files"]["view.glb"] != made["files"]["view.glb"]
    finally:
        r.stop()


@requires(NO_POVRAY, "POV-Ray is installed by `make test`")
def test_the_preview_command_follows_the_files_the_scene_reads(tmp_path):
    import re
    import urllib.request

    from test_preview import start_preview
    write_png(tmp_path / "tex.png", (255, 0, 0))
    (tmp_path / "s.yaml").write_text(
        "objects:\n  - box: {corner1: [-1, -1, 0], corner2: [1, 1, 0.1]}\n"
        "    material: {pigment: {image_map: {file: tex.png}}}\n")
    proc, url = start_preview(tmp_path / "s.yaml", "--width", "32", "--height", "24")

    def get(path):
        try:
            with urllib.request.urlopen(url + path, timeout=10) as r:
                return r.read()
        except OSError:
            return None
    try:
        token = re.search(rb'name="gencompile-token" content="([^"]+)"', get("")).group(1)
        view = f"file/view.glb?token={token.decode()}"
        assert wait_for(lambda: get(view), 20)
        first = get(view)
        write_png(tmp_path / "tex.png", (0, 0, 255))
        assert wait_for(lambda: get(view) not in (None, first), 10)
    finally:
        proc.terminate()
        assert proc.wait(30) == 0
