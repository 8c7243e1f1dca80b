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

What 10x can mean here: two rows time the floor, `python -c pass` and `python -c "import
numpy, manifold3d"` (the libraries the design mandates; OPENBLAS_NUM_THREADS=1, as the
CLI sets it), and each OpenSCAD row gives `floor/OS`, that import's CPU over OpenSCAD's:
above 0.1, no program importing them can be 10x faster than OpenSCAD on that row.
`in-proc` is the CPU of the same compile (the CLI's own `main`, the file and report
written) in a process already started, as the Python API or a run of several scenes in
one process pays it: the cost of the scene itself, after the start-up.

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


FLOOR = [("python -c pass", "pass"),
         ("python -c 'import numpy, manifold3d' (the floor)", "import numpy, manifold3d")]
WARM_UP = "tests/scad/sweeps.yaml"     # compiled first, so the in-process rows start warm


def gencompile_args(row: Row, out: str) -> list:
    """The gencompile command line of a row, after the program name."""
    return [row.yaml, "-t", "stl", "--segments", str(row.segments), *row.options, "-o", out]


def in_process(repeat: int, env: dict, out: str) -> list:
    """CPU seconds of each row's compile in one already started process (best of
    `repeat`, each after another scene's compile, so none is the process's first)."""
    script = (
        "import contextlib, io, json, sys, time\n"
        "from gencompile import cli\n"
        "def run(argv):\n"
        "    with contextlib.redirect_stderr(io.StringIO()):\n"
        "        try: cli.main(argv)\n"
        "        except SystemExit as e:\n"
        "            if e.code: sys.exit(f'failed ({e.code}): {argv}')\n"
        "rows, warm, repeat = json.loads(sys.argv[1])\n"
        "run(warm)\n"
        "best = [float('inf')] * len(rows)\n"
        "for _ in range(repeat):\n"
        "    for k, argv in enumerate(rows):\n"
        "        run(warm)\n"
        "        t = time.process_time()\n"
        "        run(argv)\n"
        "        best[k] = min(best[k], time.process_time() - t)\n"
        "print(json.dumps(best))\n")
    import json
    warm = [WARM_UP, "-t", "stl", "--segments", "32", "-o", out]
    rows = [gencompile_args(r, out) for r in ROWS]
    p = subprocess.run([sys.executable, "-c", script, json.dumps([rows, warm, repeat])],
                       cwd=ROOT, env=env, capture_output=True, text=True, check=True)
    return json.loads(p.stdout)


def main(repeat: int = 3) -> None:
    print("8. breadth shapes to STL: gencompile vs OpenSCAD 2021.01 at the same $fn/--segments")
    if not shutil.which("openscad"):
        print("   (OpenSCAD not installed: `make test-tools` installs it)")
        return
    tmp = tempfile.mkdtemp(prefix="gencompile-breadth-")
    env = cached_bytecode(tmp)
    floor_env = dict(env, OPENBLAS_NUM_THREADS="1")
    floors = [timed([sys.executable, "-c", code], repeat, floor_env) for _, code in FLOOR]
    for (label, _), (w, c) in zip(FLOOR, floors):
        print(f"   {label:61s} {w:7.2f} /{c:6.2f}")
    floor = floors[-1][1]
    warm = in_process(repeat, env, os.path.join(tmp, "warm.stl"))
    print(f"   {'what':56s} {'N':>4s} {'gencompile':>15s} {'OpenSCAD':>15s} "
          f"{'ratio':>11s} {'volume diff':>11s} {'floor/OS':>8s} {'in-proc':>7s}")
    print(f"   {'':56s} {'':4s} {'wall / CPU s':>15s} {'wall / CPU s':>15s} {'wall / CPU':>11s}"
          f" {'':>11s} {'CPU':>8s} {'CPU s':>7s}")
    for row, gw in zip(ROWS, warm):
        theirs, ours = os.path.join(tmp, "theirs.stl"), os.path.join(tmp, "ours.stl")
        n = row.segments
        g, gc = timed([GENCOMPILE, *gencompile_args(row, ours)], repeat, env)
        vg = volume_of(ours)
        if row.scad is None and row.exact_volume is None:    # a time alone
            print(f"   {row.label:56s} {n:4d} {g:7.2f} /{gc:6.2f} {'':>15s} {'':>11s} "
                  f"{'':>11s} {'':>8s} {gw:7.3f}")
            continue
        if row.scad is None:
            print(f"   {row.label:56s} {n:4d} {g:7.2f} /{gc:6.2f} {'':>15s} {'':>11s} "
                  f"{(vg / row.exact_volume - 1) * 100:+10.4f}% {'':>8s} {gw:7.3f}  (vs exact)")
            continue
        o, oc = timed(["openscad", "-D", f"$fn={n}", "-o", theirs, row.scad], 1)
        vo = volume_of(theirs)
        print(f"   {row.label:56s} {n:4d} {g:7.2f} /{gc:6.2f} {o:7.2f} /{oc:6.2f} "
              f"{g / o:5.3f}/{gc / oc:5.3f} {(vg - vo) / vo * 100:+10.4f}% "
              f"{floor / oc:8.3f} {gw:7.3f}")
