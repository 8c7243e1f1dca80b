"""Section 8: the breadth shapes (issue 11) against OpenSCAD, in one run.

    .venv/bin/python bench/run.py --only breadth [--repeat 3]

Each row is one of OpenSCAD's own examples (the copy in tests/corpus/, beside its
gencompile translation): OpenSCAD 2021 exports it to STL at `$fn = N`, gencompile at
`--segments N`, both timed from process start to the file written, as wall-clock and as
CPU seconds (user + system of the process: the fairer figure on a shared machine), the
best of --repeat runs (OpenSCAD's once, it is the slow one); the ratios are gencompile's
over OpenSCAD's (goal: <= 0.1, i.e. 10x faster), with the two volumes (goal: within
0.5%). gencompile runs with its bytecode cached, as an installed package's is
(frontend.cached_bytecode).

Rows without an OpenSCAD original compare the volume with an exact value instead, and
give the time alone (an isosurface: under 2 s at 1% error); a row with neither gives
the time alone (200 characters of text: under 1 s).

Engineers adding shapes add rows to ROWS (paths relative to the repository).
"""
from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from typing import NamedTuple

from frontend import cached_bytecode
from mesh import GENCOMPILE, ROOT, volume_of

CORPUS = "tests/corpus/openscad"

class Row(NamedTuple):
    label: str
    scad: str | None          # OpenSCAD's original (the baseline), or None
    yaml: str                 # the gencompile translation
    segments: int             # $fn / --segments
    options: tuple = ()       # more gencompile options
    exact_volume: float | None = None   # without an original: the exact volume


HERE = "bench/breadth"
ROWS = [
    Row("linear_extrude (Basics)", f"{CORPUS}/Basics/linear_extrude.scad",
        f"{CORPUS}/Basics/linear_extrude.yaml", 64),
    Row("linear_extrude (Basics), $fn 256", f"{CORPUS}/Basics/linear_extrude.scad",
        f"{CORPUS}/Basics/linear_extrude.yaml", 256),
    Row("offset + linear_extrude (Advanced)", f"{CORPUS}/Advanced/offset.scad",
        f"{CORPUS}/Advanced/offset.yaml", 64),
    Row("example017: 2D CSG, linear_extrude", f"{CORPUS}/Old/example017.scad",
        f"{CORPUS}/Old/example017.yaml", 64),
    Row("example017, $fn 128", f"{CORPUS}/Old/example017.scad",
        f"{CORPUS}/Old/example017.yaml", 128),
    Row("twist, scale, offset, part turns (tests/scad/sweeps.scad)", "tests/scad/sweeps.scad",
        "tests/scad/sweeps.yaml", 96),
    Row("example006: hull of spheres minus 21 spheres", f"{CORPUS}/Old/example006.scad",
        f"{CORPUS}/Old/example006.yaml", 16, ("--openscad-spheres",)),
    Row("animation (Advanced): hulls of two spheres", f"{CORPUS}/Advanced/animation.scad",
        f"{CORPUS}/Advanced/animation.yaml", 30, ("--openscad-spheres",)),
    Row("minkowski(cube, sphere): a plate with rounded edges", f"{HERE}/minkowski_plate.scad",
        f"{HERE}/minkowski_plate.yaml", 64, ("--openscad-spheres",)),
    Row("minkowski of a non-convex frame and a sphere", f"{HERE}/minkowski_frame.scad",
        f"{HERE}/minkowski_frame.yaml", 32, ("--openscad-spheres",)),
    Row("isosurface torus (R 1, r 0.25) vs its exact volume", None, f"{HERE}/iso_torus.yaml",
        40, exact_volume=2 * math.pi ** 2 * 0.25 ** 2),
    Row("LetterBlock: text, difference (Basics)", f"{CORPUS}/Basics/LetterBlock.scad",
        f"{CORPUS}/Basics/LetterBlock.yaml", 64),
    Row("text of 200 characters, extruded (goal: under 1 s)", None, "bench/text_200.yaml", 64),
]


def timed(cmd, repeat: int, env=None) -> tuple:
    """(best wall seconds, best CPU seconds) of `repeat` runs of cmd in the repository."""
    wall, cpu = float("inf"), float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             env=env)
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
    env = cached_bytecode(tmp)
    print(f"   {'what':56s} {'N':>4s} {'gencompile':>15s} {'OpenSCAD':>15s} "
          f"{'ratio':>11s} {'volume diff':>11s}")
    print(f"   {'':56s} {'':4s} {'wall / CPU s':>15s} {'wall / CPU s':>15s} {'wall / CPU':>11s}")
    for row in ROWS:
        theirs, ours = os.path.join(tmp, "theirs.stl"), os.path.join(tmp, "ours.stl")
        n = row.segments
        g, gc = timed([GENCOMPILE, row.yaml, "-t", "stl", "--segments", str(n), *row.options,
                       "-o", ours], repeat, env)
        vg = volume_of(ours)
        if row.scad is None and row.exact_volume is None:    # a time alone
            print(f"   {row.label:56s} {n:4d} {g:7.2f} /{gc:6.2f}")
            continue
        if row.scad is None:
            print(f"   {row.label:56s} {n:4d} {g:7.2f} /{gc:6.2f} {'':>15s} {'':>11s} "
                  f"{(vg / row.exact_volume - 1) * 100:+10.4f}% (vs exact)")
            continue
        o, oc = timed(["openscad", "-D", f"$fn={n}", "-o", theirs, row.scad], 1)
        vo = volume_of(theirs)
        print(f"   {row.label:56s} {n:4d} {g:7.2f} /{gc:6.2f} {o:7.2f} /{oc:6.2f} "
              f"{g / o:5.3f}/{gc / oc:5.3f} {(vg - vo) / vo * 100:+10.4f}%")
