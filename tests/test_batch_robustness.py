"""`gencompile batch` against hostile folders and interruptions: symlink loops, colliding
names, files that are not files, killed runs, broken caches, concurrent runs, bugs."""
import os
import shutil
import signal
import subprocess
import sys
import time

import pytest

from conftest import ROOT, requires

pytestmark = requires(shutil.which("povray") is None, "POV-Ray is installed by `make test`")
FIG03 = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")
FIG04 = os.path.join(ROOT, "examples", "thesis", "fig04.yaml")
SMALL = ["--width", "32", "--height", "24"]


def batch(*args, cwd=ROOT, timeout=600):
    return subprocess.run([sys.executable, "-m", "gencompile.cli", "batch", *args],
                          capture_output=True, text=True, cwd=cwd, timeout=timeout)


def outputs(out):
    """Files of the batch folder, without its own state, as relative paths."""
    found = []
    for folder, dirs, files in os.walk(out):
        dirs[:] = [d for d in dirs if d != ".gencompile"]
        found += [os.path.relpath(os.path.join(folder, f), out) for f in files]
    return sorted(found)


def test_same_file_names_in_different_folders_get_their_own_outputs(tmp_path):
    scenes = tmp_path / "scenes"
    (scenes / "a").mkdir(parents=True)
    (scenes / "c" / "a").mkdir(parents=True)
    shutil.copy(FIG03, scenes / "a" / "x.yaml")
    shutil.copy(FIG04, scenes / "c" / "a" / "x.yaml")
    out = tmp_path / "out"
    r = batch(str(scenes), "--out", str(out), "--targets", "pov")
    assert r.returncode == 0, r.stderr
    assert "2 outputs: 2 made" in r.stdout
    assert outputs(out) == ["a/x.pov", "c/a/x.pov", "index.html"]
    assert "sphere" in (out / "a" / "x.pov").read_text()              # fig03's
    assert "difference" in (out / "c" / "a" / "x.pov").read_text()    # fig04's
    r = batch(str(scenes), "--out", str(out), "--targets", "pov")
    assert "2 outputs: 0 made, 2 cached" in r.stdout


def test_two_scenes_with_one_output_name_are_refused(tmp_path):
    for folder, src in (("one", FIG03), ("two", FIG04)):
        (tmp_path / folder).mkdir()
        shutil.copy(src, tmp_path / folder / "x.yaml")
    r = batch(str(tmp_path / "one"), str(tmp_path / "two"), "--out", str(tmp_path / "out"))
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "two scenes would write the same outputs 'x.*'" in r.stderr
    assert not (tmp_path / "out").exists()


def test_symlink_loops_end_and_each_real_file_is_compiled_once(tmp_path):
    scenes = tmp_path / "scenes"
    (scenes / "deep").mkdir(parents=True)
    shutil.copy(FIG03, scenes / "s.yaml")
    (scenes / "loop1").symlink_to(".")
    (scenes / "loop2").symlink_to(".")
    (scenes / "deep" / "up").symlink_to("..")
    (scenes / "alias.yaml").symlink_to("s.yaml")          # the same file under a second name
    outside = tmp_path / "outside.yaml"
    shutil.copy(FIG04, outside)
    (scenes / "escape.yaml").symlink_to(outside)          # a link out of the folder tree
    (scenes / "zero.yaml").symlink_to("/dev/zero")
    out = tmp_path / "out"
    r = batch(str(scenes), "--out", str(out), "--targets", "pov", timeout=60)
    assert r.returncode == 0, r.stderr
    assert "1 outputs: 1 made" in r.stdout
    assert "skipping" in r.stderr and "escape.yaml" in r.stderr and "zero.yaml" in r.stderr
    assert outputs(out) == ["index.html", "s.pov"]      # the file itself, not its alias


def test_a_fifo_or_device_in_the_folder_fails_alone(tmp_path):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    shutil.copy(FIG03, scenes / "good.yaml")
    os.mkfifo(scenes / "pipe.yaml")
    out = tmp_path / "out"
    r = batch(str(scenes), "--out", str(out), "--targets", "pov", timeout=60)
    assert r.returncode == 2
    assert "pipe.yaml is a FIFO, not a regular file" in r.stderr
    assert "2 outputs: 1 made, 0 cached, 1 failed" in r.stdout
    assert (out / "good.pov").exists()


def test_an_output_changed_behind_the_cache_is_redone(tmp_path):
    """A run killed after writing an edited scene's output but before recording it, then
    the edit reverted: the old record must not vouch for the new file."""
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    shutil.copy(FIG03, scenes / "s.yaml")
    out = tmp_path / "out"
    assert batch(str(scenes), "--out", str(out), "--targets", "pov").returncode == 0
    original = (out / "s.pov").read_text()
    (out / "s.pov").write_text(original.replace("Red", "Green"))   # the killed run's output
    r = batch(str(scenes), "--out", str(out), "--targets", "pov")
    assert "1 outputs: 1 made, 0 cached" in r.stdout
    assert (out / "s.pov").read_text() == original


def test_an_unreadable_cache_record_is_a_warning_and_the_output_is_redone(tmp_path):
    out = tmp_path / "out"
    assert batch(FIG03, "--out", str(out), "--targets", "pov").returncode == 0
    records = list((out / ".gencompile" / "cache").iterdir())
    assert len(records) == 1
    records[0].write_bytes(b"\x00{not json")
    r = batch(FIG03, "--out", str(out), "--targets", "pov")
    assert r.returncode == 0, r.stderr
    assert "warning: ignoring the unreadable cache record" in r.stderr
    assert "1 outputs: 1 made" in r.stdout
    r = batch(FIG03, "--out", str(out), "--targets", "pov")
    assert "1 outputs: 0 made, 1 cached" in r.stdout and "warning" not in r.stderr


def _povrays_with(marker: str) -> list:
    pids = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                with open(f"/proc/{pid}/cmdline", "rb") as f:
                    args = f.read().split(b"\0")
            except OSError:
                continue
            if args and args[0].endswith(b"povray") and marker.encode() in args:
                pids.append(int(pid))
    return pids


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_a_killed_batch_leaves_no_povray_and_the_next_run_is_right(jobs, tmp_path):
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    shutil.copy(os.path.join(ROOT, "examples", "thesis", "fig19.yaml"), scenes / "slow.yaml")
    shutil.copy(FIG03, scenes / "quick.yaml")
    out = tmp_path / "out"
    temp = tmp_path / "tmp"          # this run's own TMPDIR, to see its work folders
    temp.mkdir()
    env = dict(os.environ, TMPDIR=str(temp))
    marker = "+W1237"                # a width no other test uses: finds this run's POV-Ray
    p = subprocess.Popen([sys.executable, "-m", "gencompile.cli", "batch", str(scenes), "--out",
                          str(out), "--targets", "png", "--width", "1237", "--height", "931",
                          "--quality", "high", "--jobs", jobs],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=tmp_path,
                         env=env)
    deadline = time.time() + 60
    while not _povrays_with(marker) and time.time() < deadline:
        time.sleep(0.05)
    assert _povrays_with(marker), "POV-Ray never started"
    time.sleep(0.3)
    p.send_signal(signal.SIGKILL)
    p.wait()
    deadline = time.time() + 10
    while _povrays_with(marker) and time.time() < deadline:
        time.sleep(0.1)
    assert _povrays_with(marker) == []               # no orphan POV-Ray
    time.sleep(2.1)                                  # abandoned work folders are swept
    r = subprocess.run([sys.executable, "-m", "gencompile.cli", "batch", str(scenes), "--out",
                        str(out), "--targets", "png", *SMALL], capture_output=True, text=True,
                       cwd=tmp_path, env=env, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "2 outputs: 2 made" in r.stdout
    assert [f for f in outputs(out) if f.endswith(".tmp")] == []
    assert os.listdir(temp) == []                    # nothing left in the temporary folder


def test_an_internal_error_in_one_scene_leaves_the_rest_of_the_batch_complete(tmp_path,
                                                                               monkeypatch):
    import gencompile
    from gencompile import batch as batch_module
    from gencompile.backends import pov

    real = pov.emit

    def buggy(scene, options=None, result=None):   # a backend's emit
        if scene.source_file.endswith("bug.yaml"):
            raise ZeroDivisionError("a bug in a backend")
        return real(scene, options, result)

    monkeypatch.setattr(pov, "emit", buggy)
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    shutil.copy(FIG03, scenes / "bug.yaml")
    shutil.copy(FIG04, scenes / "fine.yaml")
    out = tmp_path / "out"
    results = batch_module.run_batch([str(scenes)], str(out), ["pov"], jobs=1, progress=False)
    by_name = {r.name: r for r in results}
    assert by_name["bug"].status == "failed" and by_name["bug"].internal
    assert "internal error" in by_name["bug"].message and "ZeroDivisionError" in by_name["bug"].message
    assert by_name["fine"].status == "ok" and (out / "fine.pov").exists()
    assert "fine" in (out / "index.html").read_text()
    assert "1 failed" in batch_module.summary(results)
    assert len(list((out / ".gencompile" / "cache").iterdir())) == 1    # fine's record
    assert gencompile.__version__


def test_batch_exit_codes_tell_a_bug_from_a_bad_scene():
    from gencompile.batch import Result
    from gencompile.cli import _batch_exit_code

    ok = Result("a", "pov", "a.pov", "ok")
    user = Result("b", "pov", "b.pov", "failed", message="b.yaml:1:1: error")
    bug = Result("c", "pov", "c.pov", "failed", message="internal error", internal=True)
    assert _batch_exit_code([ok]) == 0
    assert _batch_exit_code([ok, user]) == 2
    assert _batch_exit_code([ok, user, bug]) == 1


def test_concurrent_batches_on_one_folder_keep_every_record_and_card(tmp_path):
    out = tmp_path / "out"
    names = []
    procs = []
    for k in range(3):
        d = tmp_path / f"set{k}"
        d.mkdir()
        for j in range(2):
            shutil.copy(FIG03 if j else FIG04, d / f"s{k}{j}.yaml")
            names.append(f"s{k}{j}")
        procs.append(subprocess.Popen([sys.executable, "-m", "gencompile.cli", "batch", str(d),
                                       "--out", str(out), "--targets", "pov,png", *SMALL],
                                      stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True))
    for p in procs:
        stdout, stderr = p.communicate(timeout=600)
        assert p.returncode == 0, stderr
    page = (out / "index.html").read_text()
    for n in names:
        assert f"<h2>{n}</h2>" in page
    assert len(list((out / ".gencompile" / "cache").iterdir())) == 12
    r = batch(*(str(tmp_path / f"set{k}") for k in range(3)), "--out", str(out),
              "--targets", "pov,png", *SMALL)
    assert "12 outputs: 0 made, 12 cached" in r.stdout


def test_a_worker_killed_mid_task_fails_that_task_alone(tmp_path, monkeypatch):
    """A worker process that dies (a segfault, the OOM killer) breaks the whole process
    pool: the tasks it took down are run again alone, and only the culprit is lost."""
    import multiprocessing

    from gencompile import batch as batch_module
    from gencompile.backends import pov

    if multiprocessing.get_start_method() != "fork":
        pytest.skip("the crash is injected into forked workers")
    real = pov.emit

    def crash(scene, options=None, result=None):   # a backend's emit
        if scene.source_file.endswith("crash.yaml"):
            os.kill(os.getpid(), signal.SIGKILL)
        return real(scene, options, result)

    monkeypatch.setattr(pov, "emit", crash)
    scenes = tmp_path / "scenes"
    scenes.mkdir()
    shutil.copy(FIG03, scenes / "crash.yaml")
    for k in range(3):
        shutil.copy(FIG04, scenes / f"fine{k}.yaml")
    out = tmp_path / "out"
    results = batch_module.run_batch([str(scenes)], str(out), ["pov"], jobs=2, progress=False)
    by_name = {r.name: r for r in results}
    assert by_name["crash"].status == "failed" and by_name["crash"].internal
    assert "worker process died" in by_name["crash"].message
    for k in range(3):
        assert by_name[f"fine{k}"].status == "ok" and (out / f"fine{k}.pov").exists()
