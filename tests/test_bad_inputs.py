"""The bad-scene corpus (tests/bad/): every case exits 2 with its diagnostic at its
file:line:col, prints no traceback, writes nothing, and stays within 2 s of CPU time and
512 MiB. CPU time, not wall time, is the bound: it is the work a case costs, whatever else
the machine is running (wall time is only a guard against a hang)."""
import glob
import json
import os
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT

BAD = os.path.join(ROOT, "tests", "bad")
with open(os.path.join(BAD, "expected.json")) as f:
    EXPECTED = json.load(f)


def test_every_case_has_an_expected_diagnostic():
    files = {os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(BAD, "*.yaml"))}
    assert files == set(EXPECTED)
    assert len(files) >= 80


# Runs the CLI in a child and reports its exit code, wall and CPU time, peak memory, stderr.
_MEASURE = """
import json, os, subprocess, sys, time
t0 = time.perf_counter()
p = subprocess.Popen([sys.executable, "-m", "gencompile.cli", *sys.argv[1:]],
                     stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
err = p.stderr.read()
_, status, usage = os.wait4(p.pid, 0)
print(json.dumps({"code": os.waitstatus_to_exitcode(status), "wall": time.perf_counter() - t0,
                  "cpu": usage.ru_utime + usage.ru_stime, "rss_mib": usage.ru_maxrss / 1024, "stderr": err.decode("utf-8", "replace")}))
"""


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_bad_scene(name, tmp_path):
    scene = tmp_path / f"{name}.yaml"
    shutil.copyfile(os.path.join(BAD, f"{name}.yaml"), scene)
    data = [p for p in glob.glob(os.path.join(BAD, f"{name}.*")) if not p.endswith(".yaml")]
    for path in data:             # the files the case reads (make_corpus.DATA)
        shutil.copy(path, tmp_path)
    r = subprocess.run([sys.executable, "-c", _MEASURE, str(scene), "-o", str(tmp_path / "out.pov")],
                       capture_output=True, text=True, timeout=60, cwd=tmp_path)
    m = json.loads(r.stdout)
    assert m["code"] == 2, m["stderr"]
    assert m["stderr"].splitlines()[0] == f"{scene}:{EXPECTED[name]}", m["stderr"]
    assert "Traceback" not in m["stderr"]
    assert sorted(os.listdir(tmp_path)) == sorted(   # no output, no temporary file
        [scene.name] + [os.path.basename(p) for p in data])
    assert m["cpu"] < 2.0, f"took {m['cpu']:.2f} s of CPU time"
    assert m["wall"] < 30.0, f"took {m['wall']:.2f} s (a hang?)"
    assert m["rss_mib"] < 512, f"peak memory {m['rss_mib']:.0f} MiB"
