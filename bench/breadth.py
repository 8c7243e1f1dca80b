#!/usr/bin/env python3
"""Breadth features (issue 11) against their goals, measured side by side in one run.

    .venv/bin/python bench/breadth.py [--repeat 3] [--only NAME]

A table of rows (ROWS): each names a gencompile scene, how it is exported, and either a
baseline (OpenSCAD exporting the same model at the same $fn: the time ratio and the
volume difference) or an exact volume (the relative error) and a time budget. Times are
wall clock, process start to file written, the best of --repeat runs. Nothing here is
a pass/fail test: the numbers are for reading (README, "Speed").
"""
from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(ROOT, "tests", "corpus", "openscad")
HERE = os.path.join(ROOT, "bench", "breadth")


@dataclass
class Row:
    name: str
    yaml: str                      # the gencompile scene
    segments: int
    options: list = field(default_factory=list)
    scad: str | None = None        # baseline: OpenSCAD on this file at $fn = segments
    exact_volume: float | None = None
    goal: str = ""                 # what the row must show


ROWS = [
    Row("isosurface torus (R 1, r 0.25, a distance function) to STL at 1% volume error",
        os.path.join(HERE, "iso_torus.yaml"), 40, exact_volume=2 * math.pi ** 2 * 0.25 ** 2,
        goal="< 2 s, error < 1%"),
    Row("OpenSCAD's Old/example006 (hull of spheres, minus 21 spheres) to STL",
        os.path.join(CORPUS, "Old", "example006.yaml"), 16, ["--openscad-spheres"],
        scad=os.path.join(CORPUS, "Old", "example006.scad"), goal="ratio <= 0.1, volume 0.5%"),
    Row("OpenSCAD's Advanced/animation (the arm: hulls of two spheres) at its own $fn",
        os.path.join(CORPUS, "Advanced", "animation.yaml"), 30, ["--openscad-spheres"],
        scad=os.path.join(CORPUS, "Advanced", "animation.scad"), goal="ratio <= 0.1, volume 0.5%"),
    Row("a plate with rounded edges: minkowski(cube, sphere) to STL",
        os.path.join(HERE, "minkowski_plate.yaml"), 64, ["--openscad-spheres"],
        scad=os.path.join(HERE, "minkowski_plate.scad"), goal="ratio <= 0.1, volume 0.5%"),
    Row("a square frame (not convex) with rounded edges: minkowski(difference, sphere)",
        os.path.join(HERE, "minkowski_frame.yaml"), 32, ["--openscad-spheres"],
        scad=os.path.join(HERE, "minkowski_frame.scad"), goal="ratio <= 0.1, volume 0.5%"),
]


def timed(cmd) -> float:
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{r.stderr[-2000:]}")
    return time.perf_counter() - t0


def best(cmd, repeat: int) -> float:
    return min(timed(cmd) for _ in range(repeat))


def volume(stl: str) -> float:
    import trimesh
    return float(trimesh.load(stl).volume)


def measure(row: Row, repeat: int, work: str) -> dict:
    ours = os.path.join(work, "ours.stl")
    cmd = [sys.executable, "-m", "gencompile.cli", row.yaml, "-t", "stl", "--segments",
           str(row.segments), *row.options, "-o", ours]
    out = {"row": row, "ours": best(cmd, repeat)}
    v = volume(ours)
    if row.scad is not None:
        theirs = os.path.join(work, "theirs.stl")
        out["theirs"] = best(["openscad", "-D", f"$fn={row.segments}", "-o", theirs, row.scad],
                             repeat)
        out["error"] = v / volume(theirs) - 1
    else:
        out["error"] = v / row.exact_volume - 1
    return out


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--only", help="run the rows whose name contains this")
    a = ap.parse_args(argv)
    print("| what | segments | gencompile | baseline | ratio | volume | goal |")
    print("|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        for row in ROWS:
            if a.only and a.only not in row.name:
                continue
            m = measure(row, a.repeat, work)
            theirs = m.get("theirs")
            base = f"{theirs:.2f} s (OpenSCAD)" if theirs else ""
            ratio = f"{m['ours'] / theirs:.2f}" if theirs else ""
            what = "vs OpenSCAD's" if theirs else "vs exact"
            print(f"| {row.name} | {row.segments} | {m['ours']:.2f} s | {base} | {ratio} | "
                  f"{m['error'] * 100:+.3f}% {what} | {row.goal} |", flush=True)


if __name__ == "__main__":
    main()
