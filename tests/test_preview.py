"""`gencompile preview`: the watcher, the builds (cancelled renders), the server's rules
(tokens, paths) and the page in real headless Chromium with the real POV-Ray."""
import http.client
import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time

import pytest

from gencompile import preview as pv
from gencompile.povray import RenderCancelled, render_sdl

from conftest import ROOT, requires, wait_for
from test_exporters import validate

NO_POVRAY = shutil.which("povray") is None
NO_BROWSER = (shutil.which("node") is None or shutil.which("chromium") is None
              or not os.path.isdir(os.path.join(ROOT, "node_modules", "playwright-core")))
DRIVER = os.path.join(ROOT, "tools", "drive-preview.mjs")

SCENE = """\
params: {size: {value: 1, min: 0.25, max: 2, step: 0.25}, lift: 0}
camera: {location: [0, 2, -5], look_at: [0, 0.5, 0]}
lights:
  - {location: [5, 10, -10], color: White}
objects:
  - sphere: {center: [0, "1 + lift", 0], radius: size}
    material: {pigment: Red, finish: {ambient: 0.3}}
  - box: {corner1: [-2, -0.5, -2], corner2: [2, 0, 2]}
    material: {pigment: Red, finish: {ambient: 0.3}}
"""

# A render slow enough to be interrupted: radiosity at a large size.
SLOW = """\
camera: {location: [0, 2, -5], look_at: [0, 0, 0]}
lights:
  - {location: [5, 10, -10], color: White}
settings: {radiosity: {preset: Radiosity_Final}}
objects:
  - sphere: {center: [0, 0, 0], radius: 1}
    material: {pigment: Red, normal: {bumps: 0.5, scale: 0.05}}
  - box: {corner1: [-2, -1.5, -2], corner2: [2, -1, 2]}
"""


# ---------------------------------------------------------------- params, watcher


def test_slider_ranges_come_from_the_scene_or_from_the_value():
    raw = {"fx": {"value": 3, "min": 1, "max": 12}, "r": 0.5, "n": 4, "z": 0, "v": "[1, 2, 3]"}
    values = {"fx": 5.0, "r": 0.5, "n": 4.0, "z": 0.0, "v": [1.0, 2.0, 3.0]}
    got = {c["name"]: c for c in pv.param_controls(raw, values, {"fx": "5"})}
    assert (got["fx"]["min"], got["fx"]["max"], got["fx"]["value"], got["fx"]["set"]) == \
        (1, 12, 5.0, "5")
    assert (got["r"]["min"], got["r"]["max"], got["r"]["step"]) == (0, 1.0, 0.01)
    assert (got["n"]["min"], got["n"]["max"], got["n"]["step"]) == (0, 8.0, 1.0)
    assert (got["z"]["min"], got["z"]["max"]) == (-1, 1)
    assert got["v"]["kind"] == "text"


def test_a_value_set_outside_the_range_widens_the_slider():
    [c] = pv.param_controls({"fx": {"value": 3, "min": 1, "max": 12}}, {"fx": 20.0}, {})
    assert (c["min"], c["max"]) == (1, 20.0)


def test_watcher_fires_once_per_save(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text("a")
    fired = []
    w = pv.Watcher([str(path)], lambda: fired.append(time.monotonic()), interval=0.02)
    w.start()
    try:
        time.sleep(0.1)
        assert fired == []
        path.write_text("bb")
        deadline = time.monotonic() + 2
        while not fired and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(0.2)
        assert len(fired) == 1
        path.unlink()             # an editor's rename-save: missing for a moment
        time.sleep(0.1)
        path.write_text("ccc")
        time.sleep(0.3)
        assert len(fired) == 2
    finally:
        w.stopped.set()


# ---------------------------------------------------------------- cancelling a render


def povray_children(parent=None) -> set:
    """Pids of the POV-Ray processes that `parent` (default: this process) started."""
    parent = os.getpid() if parent is None else parent
    return {int(pid) for pid in filter(str.isdigit, os.listdir("/proc"))
            if _parent_and_name(pid) == (parent, "povray")}


def _parent_and_name(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            comm, rest = f.read().rsplit(")", 1)
        return int(rest.split()[1]), comm.split("(", 1)[1][:6]
    except OSError:
        return None


@requires(NO_POVRAY, "POV-Ray is installed by `make test`")
def test_render_sdl_cancel_ends_povray_and_writes_nothing(tmp_path):
    import gencompile
    sdl = gencompile.compile(gencompile.load_string(SLOW, "slow.yaml"), "pov")
    cancel = threading.Event()
    threading.Timer(0.5, cancel.set).start()
    t0 = time.monotonic()
    with pytest.raises(RenderCancelled):
        render_sdl(sdl, str(tmp_path / "x.png"), 1600, 1200, "high", cancel=cancel)
    assert time.monotonic() - t0 < 2
    assert povray_children() == set()
    assert not (tmp_path / "x.png").exists()


@requires(NO_POVRAY, "POV-Ray is installed by `make test`")
def test_a_save_during_a_render_ends_its_povray_and_starts_the_new_build(tmp_path):
    scene = tmp_path / "slow.yaml"
    scene.write_text(SLOW)
    p = pv.Preview(str(scene), width=1600, height=1200)
    w = pv.Watcher([str(scene)], p.rebuild, interval=0.02)
    p.start()
    w.start()
    try:
        assert wait_for(lambda: p.state["status"] == "rendering" and povray_children(), 20)
        first = povray_children()
        old_build = p.state["view"]["build"]
        scene.write_text(SLOW.replace("Red", "Blue"))
        assert wait_for(lambda: not (first & povray_children()), 3), "POV-Ray still runs"
        # the render thread counts the cancel once render_sdl has reaped its POV-Ray
        assert wait_for(lambda: p.cancelled_renders == 1, 3)
        assert wait_for(lambda: p.state["view"]["build"] != old_build, 5)
        assert b"Blue" not in p.files["view.glb"]   # the glb has numbers, not names
        # the view is published before the SDL is compiled: wait for the new build's SDL
        assert wait_for(lambda: "Blue" in p.files.get("scene.pov", b"").decode(), 5)
    finally:
        w.stopped.set()
        p.stop()
    assert wait_for(lambda: not povray_children(), 3)


# ---------------------------------------------------------------- the server's rules


@pytest.fixture
def server(tmp_path):
    scene = tmp_path / "scene.yaml"
    scene.write_text(SCENE)
    (tmp_path / "secret.txt").write_text("not for the page")
    p = pv.Preview(str(scene), width=80, height=60)
    s = pv.PreviewServer(p, "127.0.0.1", 0)
    threading.Thread(target=s.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True).start()
    p.start()
    wait_for(lambda: p.state["view"] is not None, 20)
    yield s
    s.shutdown()
    p.stop()
    s.server_close()


def request(server, path, method="GET", host=None, body=None):
    conn = http.client.HTTPConnection(*server.server_address[:2], timeout=10)
    conn.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
    conn.putheader("Host", host or f"127.0.0.1:{server.server_address[1]}")
    if body is not None:
        conn.putheader("Content-Length", str(len(body)))
    conn.endheaders(body)
    r = conn.getresponse()
    data = r.read()
    conn.close()
    return r.status, r.headers, data


def page_token(server) -> str:
    status, _, html = request(server, "/")
    assert status == 200
    return re.search(rb'name="gencompile-token" content="([^"]+)"', html).group(1).decode()


def test_each_page_load_gets_its_own_token(server):
    a, b = page_token(server), page_token(server)
    assert a != b and len(a) >= 32
    assert request(server, f"/file/view.glb?token={a}")[0] == 200
    assert request(server, f"/file/view.glb?token={b}")[0] == 200


@pytest.mark.parametrize("path", ["/events", "/events?token=", "/events?token=guess",
                                  "/file/view.glb", "/export/glb", "/export/pov?token=x"])
def test_event_stream_outputs_and_exports_need_the_token(server, path):
    status, _, body = request(server, path)
    assert status == 403 and b"token" in body


def test_params_cannot_be_posted_without_the_token(server):
    status, _, _ = request(server, "/params", "POST", body=b'{"size": "2"}')
    assert status == 403
    assert server.preview.overrides == {}


@pytest.mark.parametrize("path", [
    "/static/../preview.py", "/static/%2e%2e/preview.py", "/static/..%2fpreview.py",
    "/static/three/../../preview.py", "/file/../secret.txt", "/../secret.txt",
    "//etc/passwd", "/static//etc/passwd", "/file//etc/passwd", "/static/%2fetc%2fpasswd",
    "http://127.0.0.1/static/preview.js", "/static/..\\preview.py", "/static/./preview.js",
])
def test_paths_with_dot_dot_or_absolute_are_refused(server, path):
    token = page_token(server)
    sep = "&" if "?" in path else "?"
    status, _, body = request(server, f"{path}{sep}token={token}")
    assert status in (403, 404)
    assert b"not for the page" not in body and b"import" not in body


def test_only_the_pages_own_files_and_the_outputs_it_made_are_served(server):
    token = page_token(server)
    assert request(server, "/static/preview.js")[0] == 200
    assert request(server, "/static/three/build/three.module.js")[0] == 200
    assert request(server, f"/file/secret.txt?token={token}")[0] == 404
    assert request(server, f"/file/scene.yaml?token={token}")[0] == 404
    assert request(server, f"/export/yaml?token={token}")[0] == 404


def test_page_files_skip_symlinks(tmp_path):
    (tmp_path / "index.html").write_text("x")
    (tmp_path / "outside.txt").write_text("secret")
    page = tmp_path / "page"
    page.mkdir()
    (page / "a.js").write_text("a")
    os.symlink(tmp_path / "outside.txt", page / "link.js")
    os.symlink(tmp_path, page / "dir")
    assert pv.page_files(str(page)) == {"a.js": str(page / "a.js")}


def test_another_host_name_is_refused(server):
    # DNS rebinding: a page of evil.example resolving to 127.0.0.1 must not read the scene
    status, _, _ = request(server, "/", host="evil.example:80")
    assert status == 403


def test_exports_are_the_scene_with_the_pages_params(server, tmp_path):
    token = page_token(server)
    status, _, _ = request(server, f"/params?token={token}", "POST", body=b'{"size": "2"}')
    assert status == 200
    status, headers, pov = request(server, f"/export/pov?token={token}")
    assert status == 200 and headers["Content-Disposition"] == 'attachment; filename="scene.pov"'
    assert b"sphere {" in pov and b"2" in pov
    assert "--set size=2" in server.preview.command_line()
    for kind in ("stl", "3mf", "glb"):
        status, headers, data = request(server, f"/export/{kind}?token={token}")
        assert status == 200 and len(data) > 100, kind
    bad = request(server, f"/params?token={token}", "POST", body=b'{"nope": "1"}')
    assert bad[0] == 400


# ---------------------------------------------------------------- the CLI


def test_preview_of_a_missing_file_is_an_error(cli, tmp_path):
    r = cli("preview", str(tmp_path / "nope.yaml"))
    assert r.returncode == 2 and "no such file" in r.stderr and "Traceback" not in r.stderr


# ---------------------------------------------------------------- the page in Chromium


def start_preview(scene, *args):
    """`gencompile preview SCENE --port 0 ARGS`; returns (process, url)."""
    proc = subprocess.Popen([sys.executable, "-m", "gencompile.cli", "preview", str(scene),
                             "--port", "0", *args], cwd=ROOT, stderr=subprocess.PIPE, text=True)
    line = proc.stderr.readline()
    m = re.search(r"(http://\S+/)", line)
    assert m, line
    return proc, m.group(1)


def drive(url, scene, steps, downloads):
    spec = downloads / "steps.json"
    spec.write_text(json.dumps({"scene": str(scene), "downloads": str(downloads),
                                "steps": steps}))
    r = subprocess.run(["node", DRIVER, url, str(spec)], cwd=ROOT, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["errors"] == []
    return out["results"]


def redness(rgb):
    return rgb[0] - rgb[2]


@requires(NO_POVRAY or NO_BROWSER, "POV-Ray, node, playwright-core and Chromium are "
          "installed by `make test`")
def test_the_page_follows_saves_params_and_errors_in_chromium(tmp_path):
    scene = tmp_path / "scene.yaml"
    scene.write_text(SCENE)
    downloads = tmp_path / "downloads"
    downloads.mkdir()
    proc, url = start_preview(scene, "--width", "160", "--height", "120")
    try:
        broken = SCENE.replace("radius: size}", "radius: size")
        load, orbit, reset, studio, own, blue, error, fixed, slider, glb, png = drive(url, scene, [
            {"drag": [150, 40]},
            {"click": "#reset-camera"},
            {"click": "#environment"},
            {"click": "#environment"},
            {"write": SCENE.replace("Red", "Blue"), "until": "render"},
            {"write": broken, "until": "error"},
            {"write": SCENE, "until": "render"},
            {"slider": "size", "value": 2, "until": "render"},
            {"download": "glb"},
            {"download": "png"},
        ], downloads)
    finally:
        proc.terminate()
        proc.wait(10)
    # the 3D view draws the scene, the POV-Ray image appears, both red
    assert load["view"]["fraction"] > 0.05
    assert redness(load["view"]["fgMean"]) > 40
    assert load["render"]["stage"] == "full" and load["render"]["width"] == 160
    assert redness(load["render"]["mean"]) > 40
    assert "--set" not in load["command"]
    # orbiting moves the view; the button puts the scene's camera back
    assert abs(orbit["view"]["fraction"] - load["view"]["fraction"]) > 0.01 or \
        orbit["view"]["mean"] != load["view"]["mean"]
    assert reset["view"]["fraction"] == pytest.approx(load["view"]["fraction"], abs=1e-3)
    assert reset["view"]["mean"] == pytest.approx(load["view"]["mean"], abs=0.5)
    # the studio environment lights the view more than the scene's own ambient light
    assert sum(studio["view"]["fgMean"]) > sum(own["view"]["fgMean"]) + 30
    assert own["view"]["mean"] == pytest.approx(load["view"]["mean"], abs=0.5)
    # a save turns both views blue within 2 s
    assert blue["viewMs"] < 2000
    assert redness(blue["view"]["fgMean"]) < -40 and redness(blue["render"]["mean"]) < -40
    # a syntax error shows the diagnostic with its line; the last (blue) view stays
    assert re.search(r"scene\.yaml:\d+:\d+: error:", error["diagnostics"]), error["diagnostics"]
    line = int(re.search(r"scene\.yaml:(\d+):", error["diagnostics"]).group(1))
    assert f"{line} | " in error["diagnostics"]
    assert error["view"]["build"] == blue["view"]["build"]
    assert redness(error["view"]["fgMean"]) < -40 and redness(error["render"]["mean"]) < -40
    assert "error" in error["status"]
    scene.write_text(broken)
    by_hand = subprocess.run([sys.executable, "-m", "gencompile.cli", str(scene)], cwd=ROOT,
                             capture_output=True, text=True)
    assert by_hand.returncode == 2 and error["diagnostics"] == by_hand.stderr.rstrip("\n")
    # fixed again: red; the slider makes the sphere bigger (more of the canvas drawn)
    assert redness(fixed["view"]["fgMean"]) > 40
    size = next(p for p in fixed["params"] if p["name"] == "size")
    assert (size["type"], size["min"], size["max"], size["step"]) == ("range", "0.25", "2", "0.25")
    assert slider["view"]["fraction"] > fixed["view"]["fraction"] + 0.02
    assert slider["render"]["mean"] != fixed["render"]["mean"]
    assert "--set size=2" in slider["command"]
    # downloads: a valid glb and the PNG of the render
    assert glb["download"].endswith("scene.glb")
    [report] = validate([glb["download"]])
    assert report["issues"]["numErrors"] == 0, report["issues"]
    with open(png["download"], "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"


@requires(not os.path.isdir(os.path.join(ROOT, "node_modules", "three")),
          "three is installed into node_modules by `make test`")
def test_vendored_three_is_the_npm_package_pinned_in_package_json():
    sys.path.insert(0, os.path.join(ROOT, "tools"))
    from vendor_three import DEST, FILES, SOURCE
    with open(os.path.join(ROOT, "package.json")) as f:
        pinned = json.load(f)["dependencies"]["three"]
    with open(os.path.join(SOURCE, "package.json")) as f:
        assert json.load(f)["version"] == pinned
    assert sorted(pv.page_files(DEST)) == sorted(FILES)
    for rel in FILES:
        with open(os.path.join(SOURCE, rel), "rb") as a, open(os.path.join(DEST, rel), "rb") as b:
            assert a.read() == b.read(), f"{rel}: run tools/vendor_three.py"


def test_a_port_in_use_is_an_error_not_a_traceback(cli, server, tmp_path):
    scene = tmp_path / "scene.yaml"
    r = cli("preview", str(scene), "--port", str(server.server_address[1]))
    assert r.returncode == 2 and "cannot serve on 127.0.0.1 port" in r.stderr
    assert "Traceback" not in r.stderr


def test_ctrl_c_stops_the_preview_cleanly(tmp_path):
    import signal
    scene = tmp_path / "scene.yaml"
    scene.write_text(SCENE)
    proc, url = start_preview(scene)
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    # stopping waits for a build in progress (compiles are not interrupted, renders are):
    # generous, since a loaded machine makes that build slow; a hang still fails
    assert proc.wait(60) == 0
    assert "stopped" in proc.stderr.read()


@requires(NO_POVRAY, "POV-Ray is installed by `make test`")
def test_stopping_the_preview_ends_its_povray(tmp_path):
    scene = tmp_path / "slow.yaml"
    scene.write_text(SLOW)
    proc, url = start_preview(scene, "--width", "1600", "--height", "1200")
    try:
        assert wait_for(lambda: povray_children(proc.pid), 30)
        renders = povray_children(proc.pid)
    finally:
        proc.terminate()
        assert proc.wait(10) == 0
    assert wait_for(lambda: not any(alive(pid) for pid in renders), 3)


def alive(pid) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_the_page_may_load_only_this_servers_files(server):
    status, headers, html = request(server, "/")
    policy = headers["Content-Security-Policy"]
    assert "default-src 'none'" in policy and "http" not in policy
    nonce = re.search(r"'nonce-([^']+)'", policy).group(1)
    assert f'nonce="{nonce}"'.encode() in html
    assert b"http" not in html
