"""`gencompile batch`: parallel and incremental runs, image regression, the gallery in a
real browser, and a real Dask scheduler with two workers on loopback."""
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time

import numpy as np
import pytest

from gencompile.images import load_rgb, psnr

from conftest import ROOT, requires

pytestmark = requires(shutil.which("povray") is None, "POV-Ray is installed by `make test`")


@pytest.fixture
def scenes(tmp_path):
    d = tmp_path / "scenes"
    (d / "sub").mkdir(parents=True)
    shutil.copy(os.path.join(ROOT, "examples/thesis/fig03.yaml"), d / "fig03.yaml")
    shutil.copy(os.path.join(ROOT, "examples/thesis/fig19.yaml"), d / "sub" / "fig19.yaml")
    (d / "broken.yaml").write_text("objects:\n  - spher: {radius: 1}\n")
    return d


def batch(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "gencompile.cli", "batch", *args],
                          capture_output=True, text=True, cwd=cwd, timeout=600)


def test_batch_runs_everything_reports_failures_and_summarises(scenes, tmp_path):
    out = tmp_path / "out"
    r = batch(str(scenes), "--out", str(out), "--jobs", "2", "--width", "64", "--height", "48",
              "--targets", "pov,png,glb")
    assert r.returncode == 2                        # one scene failed
    assert "broken.yaml:2:5: error: unknown object kind or definition 'spher'" in r.stderr
    assert "9 outputs: 6 made, 0 cached, 3 failed, 0 changed" in r.stdout
    for name in ("fig03", "sub/fig19"):          # names mirror the folders searched
        for ext in (".pov", ".png", ".glb"):
            assert (out / (name + ext)).exists()
    lines = [ln for ln in r.stdout.splitlines() if ln.startswith("fig03 ")]
    assert [ln.split()[1] for ln in lines] == ["pov", "png", "glb"]


def test_second_run_does_nothing_and_a_touched_scene_is_redone(scenes, tmp_path):
    out = tmp_path / "out"
    args = (str(scenes / "fig03.yaml"), str(scenes / "sub"), "--out", str(out),
            "--width", "64", "--height", "48")
    assert batch(*args).returncode == 0
    png = out / "fig03.png"
    before = png.stat().st_mtime_ns
    r = batch(*args)
    assert "4 outputs: 0 made, 4 cached" in r.stdout
    assert png.stat().st_mtime_ns == before
    text = (scenes / "fig03.yaml").read_text().replace("pigment: Red", "pigment: Green")
    (scenes / "fig03.yaml").write_text(text)
    r = batch(*args)
    assert "4 outputs: 2 made, 2 cached" in r.stdout
    made = {ln.split()[0] for ln in r.stdout.splitlines() if ln.rstrip().endswith(" ok")}
    assert made == {"fig03"}
    r = batch(*args, "--width", "80")            # a target option decides the png only
    assert "4 outputs: 2 made, 2 cached" in r.stdout


def test_compare_with_references_and_difference_images(scenes, tmp_path):
    out, refs = tmp_path / "out", tmp_path / "refs"
    args = (str(scenes / "fig03.yaml"), str(scenes / "sub"), "--out", str(out),
            "--width", "64", "--height", "48", "--targets", "png")
    assert batch(*args, "--compare", str(refs), "--update-references").returncode == 0
    assert sorted(os.listdir(refs)) == ["fig03.png", "fig19.png"]
    r = batch(*args, "--compare", str(refs))
    assert r.returncode == 0 and "same (psnr inf dB)" in r.stdout
    text = (scenes / "fig03.yaml").read_text().replace("pigment: Red", "pigment: Blue")
    (scenes / "fig03.yaml").write_text(text)
    r = batch(*args, "--compare", str(refs))
    assert r.returncode == 1 and "1 changed" in r.stdout
    assert "CHANGED" in [ln for ln in r.stdout.splitlines() if ln.startswith("fig03")][0]
    diffs = out / ".gencompile" / "diffs"
    assert (diffs / "fig03.png").exists() and not (diffs / "fig19.png").exists()


@requires(shutil.which("chromium") is None, "Chromium is installed by `make test`")
def test_gallery_loads_in_headless_chromium(scenes, tmp_path):
    out = tmp_path / "out"
    batch(str(scenes), "--out", str(out), "--width", "64", "--height", "48",
          "--targets", "pov,png,stl")
    profile = tempfile.mkdtemp()
    try:
        r = subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu",
                            "--disable-quic", "--no-first-run", "--disable-background-networking",
                            "--disable-component-update", "--disable-sync",
                            f"--user-data-dir={profile}", "--virtual-time-budget=10000",
                            "--dump-dom", (out / "index.html").as_uri()],
                           capture_output=True, text=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    dom = r.stdout
    assert 'data-images="2/2"' in dom, dom[-2000:]      # every image loaded
    assert 'src=".gencompile/thumbs/fig03.png"' in dom
    assert (out / ".gencompile" / "thumbs" / "sub" / "fig19.png").exists()
    assert dom.count('class="card"') == 3                # broken scene listed too
    assert 'href="fig03.stl"' in dom and "png failed" in dom
    assert "render " in dom


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def dask_cluster(tmp_path):
    """A real Dask scheduler and two workers, as separate processes on loopback."""
    dask = os.path.join(os.path.dirname(sys.executable), "dask")
    port = _free_port()
    elsewhere = tmp_path / "workers-run-here"     # not where the client runs
    elsewhere.mkdir()
    address = f"tcp://127.0.0.1:{port}"
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", str(port),
                               "--no-dashboard"], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL, cwd=elsewhere)]
    try:
        deadline = time.time() + 60
        while time.time() < deadline:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(0.2)
        for k in range(2):
            procs.append(subprocess.Popen([dask, "worker", address, "--nthreads", "1",
                                           "--no-dashboard", "--name", f"w{k}"],
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                          cwd=elsewhere))
        from distributed import Client
        with Client(address, timeout="60s") as c:
            c.wait_for_workers(2, timeout=60)
            assert len(c.scheduler_info()["workers"]) == 2
        yield address
    finally:
        for p in procs[::-1]:
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def test_batch_and_split_render_on_a_dask_cluster(dask_cluster, scenes, tmp_path):
    out = tmp_path / "out"
    r = batch(str(scenes / "fig03.yaml"), str(scenes / "sub"), "--out", str(out),
              "--width", "64", "--height", "48", "--scheduler", dask_cluster)
    assert r.returncode == 0, r.stderr
    assert "4 outputs: 4 made" in r.stdout
    whole, split = tmp_path / "whole.png", tmp_path / "split.png"
    scene = os.path.join(ROOT, "examples/thesis/fig19.yaml")
    common = ["--width", "160", "--height", "120", "--quality", "high"]
    subprocess.run([sys.executable, "-m", "gencompile.cli", "render", scene, "-o", str(whole),
                    *common], check=True, capture_output=True, timeout=300)
    r = subprocess.run([sys.executable, "-m", "gencompile.cli", "render", scene, "-o", str(split),
                        *common, "--bands", "4", "--scheduler", dask_cluster],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "in 4 bands" in r.stderr
    a, b = load_rgb(str(whole)), load_rgb(str(split))
    assert a.shape == (120, 160, 3) and np.array_equal(a, b)
    assert a.std() > 5          # a real picture, not an empty one


def test_cluster_batch_with_relative_paths_from_another_folder(dask_cluster, scenes, tmp_path):
    """The workers run in another folder: the client sends the scenes' bytes and writes
    the outputs it gets back, so relative paths mean the client's folder."""
    r = batch("scenes", "--out", "out", "--width", "48", "--height", "36",
              "--targets", "pov,png,obj", "--scheduler", dask_cluster, cwd=tmp_path)
    assert r.returncode == 2, r.stderr                  # broken.yaml, as diagnosed locally
    assert "scenes/broken.yaml:2:5: error: unknown object kind" in r.stderr
    assert "Traceback" not in r.stderr
    out = tmp_path / "out"
    for f in ("fig03.pov", "fig03.png", "fig03.obj", "fig03.mtl", "sub/fig19.png",
              "sub/fig19.obj", "sub/fig19.mtl", "index.html"):
        assert (out / f).is_file(), f
    assert not os.path.exists(tmp_path / "workers-run-here" / "out")
    assert (out / ".gencompile" / "thumbs" / "fig03.png").exists()


def test_split_render_locally_matches_unsplit(tmp_path):
    from gencompile.images import bands, render_split
    from gencompile.povray import render_sdl
    import gencompile
    assert bands(120, 4) == [(1, 30), (31, 60), (61, 90), (91, 120)]
    sdl = gencompile.compile(os.path.join(ROOT, "examples/thesis/fig04.yaml"))
    render_sdl(sdl, str(tmp_path / "w.png"), 96, 72, "draft")
    render_split(sdl, str(tmp_path / "s.png"), 96, 72, "draft", 3, jobs=2)
    assert psnr(load_rgb(str(tmp_path / "w.png")), load_rgb(str(tmp_path / "s.png"))) == float("inf")


JS_NAME = "javascript:parent.postMessage('pwned','*');var a={x:1}"

_HARNESS = """<!DOCTYPE html><html><body>
<iframe id="g" src="index.html" width="800" height="600"></iframe>
<script>
window.addEventListener("message", e => { document.body.dataset.ran = String(e.data); });
const g = document.getElementById("g");
g.addEventListener("load", () => {
  const doc = g.contentDocument;
  if (!doc || !doc.body.dataset.images) return;     // a later load: a link was followed
  document.body.dataset.images = doc.body.dataset.images;
  const links = [...doc.querySelectorAll("a")].filter(a => a.getAttribute("href").includes("postMessage"));
  document.body.dataset.links = String(links.length);
  for (const a of links) a.click();
  setTimeout(() => { document.body.dataset.done = "yes"; }, 1500);
}, {once: false});
</script></body></html>
"""


@requires(shutil.which("chromium") is None, "Chromium is installed by `make test`")
def test_gallery_names_are_text_and_links_in_headless_chromium(tmp_path):
    d = tmp_path / "scenes"
    d.mkdir()
    names = [JS_NAME, "hash#tag", "what?now", "per%41cent",
             "<img src=x onerror=parent.postMessage('tag','*')> & q"]
    for n in names:
        shutil.copy(os.path.join(ROOT, "examples/thesis/fig03.yaml"), d / (n + ".yaml"))
    out = tmp_path / "out"
    r = batch(str(d), "--out", str(out), "--width", "32", "--height", "24", "--targets", "png")
    assert r.returncode == 0, r.stderr
    (out / "harness.html").write_text(_HARNESS)
    profile = tempfile.mkdtemp()
    try:
        r = subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu",
                            "--allow-file-access-from-files", "--no-first-run",
                            "--disable-background-networking", "--disable-component-update",
                            "--disable-sync", f"--user-data-dir={profile}",
                            "--virtual-time-budget=15000", "--dump-dom",
                            (out / "harness.html").as_uri()],
                           capture_output=True, text=True, timeout=120)
    finally:
        shutil.rmtree(profile, ignore_errors=True)
    dom = r.stdout
    assert 'data-done="yes"' in dom, dom[-3000:]
    assert 'data-images="5/5"' in dom, dom[-3000:]     # '#', '?', '%' thumbnails load
    assert 'data-links="4"' in dom                       # image and png link of two cards
    assert "data-ran" not in dom                         # clicking them ran no script
    page = (out / "index.html").read_text()
    assert "<img src=x" not in page and "&lt;img src=x onerror" in page
