"""Section 8: the breadth shapes (issue 11) against OpenSCAD, in one run.

    .venv/bin/python bench/run.py --only breadth [--repeat 3]

Each row is one of OpenSCAD's own examples (the copy in tests/corpus/, beside its
gencompile translation): OpenSCAD 2021 exports it to STL at `$fn = N`, gencompile at
`--segments N`, both timed from process start to the file written, as wall-clock and as
CPU seconds (user + system of the process: the fairer figure on a shared machine), the
best of --repeat runs (OpenSCAD's once, it is the slow one); the ratios are gencompile's
over OpenSCAD's (goal: <= 0.1, i.e. 10x faster), with the two volumes (goal: within
0.5%).

Engineers adding shapes add rows to ROWS: (label, original .scad, translation .yaml,
segments), paths relative to the repository.
"""
from __future__ import annotations

import os
import shutil
import tempfile

import subprocess
import sys
import time

from mesh import GENCOMPILE, ROOT, volume_of

CORPUS = "tests/corpus/openscad"

ROWS = [
    # label, OpenSCAD original, gencompile translation, $fn / --segments
    ("linear_extrude (Basics)", f"{CORPUS}/Basics/linear_extrude.scad",
     f"{CORPUS}/Basics/linear_extrude.yaml", 64),
    ("linear_extrude (Basics), $fn 256", f"{CORPUS}/Basics/linear_extrude.scad",
     f"{CORPUS}/Basics/linear_extrude.yaml", 256),
    ("offset + linear_extrude (Advanced)", f"{CORPUS}/Advanced/offset.scad",
     f"{CORPUS}/Advanced/offset.yaml", 64),
    ("example017: 2D CSG, linear_extrude", f"{CORPUS}/Old/example017.scad",
     f"{CORPUS}/Old/example017.yaml", 64),
    ("example017, $fn 128", f"{CORPUS}/Old/example017.scad",
     f"{CORPUS}/Old/example017.yaml", 128),
    ("twist, scale, offset, part turns (tests/scad/sweeps.scad)", "tests/scad/sweeps.scad",
     "tests/scad/sweeps.yaml", 96),
]


def timed(cmd, repeat: int) -> tuple:
    """(best wall seconds, best CPU seconds) of `repeat` runs of cmd in the repository."""
    wall, cpu = float("inf"), float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        err = p.stderr.read()
        _, status, usage = os.wait4(p.pid, 0)
        if os.waitstatus_to_exitcode(status) != 0:
            sys.exit(f"failed: {' '.join(cmd)}\n{err.decode(errors='replace')[-2000:]}")
        wall = min(wall, time.perf_counter() - t0)
        cpu = min(cpu, usage.ru_utime + usage.ru_stime)
    return wall, cpu


def main(repeat: int = 3) -> None:
    print("8. breadth shapes to STL: gencompile vs OpenSCAD 2021.01 at the same $fn/--segments")
    if not shutil.which("openscad"):
        print("   (OpenSCAD not installed: `make test-tools` installs it)")
        return
    tmp = tempfile.mkdtemp(prefix="gencompile-breadth-")
    print(f"   {'what':56s} {'N':>4s} {'gencompile':>15s} {'OpenSCAD':>15s} "
          f"{'ratio':>11s} {'volume diff':>11s}")
    print(f"   {'':56s} {'':4s} {'wall / CPU s':>15s} {'wall / CPU s':>15s} {'wall / CPU':>11s}")
    for label, scad, yaml_path, n in ROWS:
        theirs, ours = os.path.join(tmp, "theirs.stl"), os.path.join(tmp, "ours.stl")
        o, oc = timed(["openscad", "-D", f"$fn={n}", "-o", theirs, scad], 1)
        g, gc = timed([GENCOMPILE, yaml_path, "-t", "stl", "--segments", str(n), "-o", ours],
                      repeat)
        vo, vg = volume_of(theirs), volume_of(ours)
        print(f"   {label:56s} {n:4d} {g:7.2f} /{gc:6.2f} {o:7.2f} /{oc:6.2f} "
              f"{g / o:5.3f}/{gc / oc:5.3f} {(vg - vo) / vo * 100:+10.4f}%")
