"""Section 8: the breadth shapes (issue 11), in one run.

    .venv/bin/python bench/run.py --only breadth [--repeat 3]

ROWS: one of OpenSCAD's own examples each (the copy in tests/corpus/, beside its
gencompile translation): OpenSCAD 2021 exports it to STL at `$fn = N`, gencompile at
`--segments N`, both timed from process start to the file written (the best of
--repeat runs; OpenSCAD's once, it is the slow one); the ratio is gencompile's time over
OpenSCAD's (goal: <= 0.1, i.e. 10x faster), with the two volumes (goal: within 0.5%).

TIMED: a scene compiled by gencompile alone, from process start to the file written,
against a goal in seconds.

Engineers adding shapes add rows to ROWS: (label, original .scad, translation .yaml,
segments), or to TIMED: (label, scene .yaml, target, extra arguments, goal in seconds);
paths relative to the repository.
"""
from __future__ import annotations

import os
import shutil
import tempfile

from mesh import GENCOMPILE, ROOT, best, volume_of

CORPUS = "tests/corpus/openscad"

ROWS = [
    # label, OpenSCAD original, gencompile translation, $fn / --segments
    ("LetterBlock: text, linear_extrude, difference", f"{CORPUS}/Basics/LetterBlock.scad",
     f"{CORPUS}/Basics/LetterBlock.yaml", 64),
]

TIMED = [
    # label, scene, target, extra arguments, goal (seconds, process start to file written)
    ("text of 200 characters, extruded, to STL", "bench/text_200.yaml", "stl", (), 1.0),
]


def main(repeat: int = 3) -> None:
    tmp = tempfile.mkdtemp(prefix="gencompile-breadth-")
    print("8. breadth shapes")
    for label, scene, target, extra, goal in TIMED:
        out = os.path.join(tmp, "timed." + target)
        t, _ = best([GENCOMPILE, scene, "-t", target, *extra, "-o", out], repeat, cwd=ROOT)
        print(f"   {label:58s} {t:9.2f}s (goal < {goal:g} s)")
    print("   to STL: gencompile vs OpenSCAD 2021.01 at the same $fn/--segments")
    if not shutil.which("openscad"):
        print("   (OpenSCAD not installed: `make test-tools` installs it)")
        return
    print(f"   {'what':58s} {'N':>4s} {'gencompile':>10s} {'OpenSCAD':>9s} {'ratio':>6s} "
          f"{'volume diff':>11s}")
    for label, scad, yaml_path, n in ROWS:
        theirs, ours = os.path.join(tmp, "theirs.stl"), os.path.join(tmp, "ours.stl")
        o, _ = best(["openscad", "-D", f"$fn={n}", "-o", theirs, scad], 1, cwd=ROOT)
        g, _ = best([GENCOMPILE, yaml_path, "-t", "stl", "--segments", str(n), "-o", ours],
                    repeat, cwd=ROOT)
        vo, vg = volume_of(theirs), volume_of(ours)
        print(f"   {label:58s} {n:4d} {g:9.2f}s {o:8.2f}s {g / o:6.3f} "
              f"{(vg - vo) / vo * 100:+10.4f}%")
