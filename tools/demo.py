#!/usr/bin/env python3
"""`make demo`: compile every example (the thesis gallery first) and render it.

Writes OUT/<name>.pov and OUT/<name>.png and shows progress while it works.
"""
from __future__ import annotations

import argparse
import glob
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def progress(i: int, n: int, label: str, width: int = 30) -> None:
    done = int(width * i / n)
    sys.stderr.write(f"\r[{'#' * done}{'.' * (width - done)}] {i}/{n} {label:<24}")
    sys.stderr.flush()


def main() -> int:
    import gencompile
    from gencompile.output import write_atomic
    from gencompile.povray import render_sdl

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/gallery")
    ap.add_argument("--width", type=int, default=320)
    ap.add_argument("--height", type=int, default=240)
    a = ap.parse_args()
    scenes = sorted(glob.glob(os.path.join(ROOT, "examples", "thesis", "*.yaml"))) + \
        sorted(glob.glob(os.path.join(ROOT, "examples", "*.yaml")))
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for i, path in enumerate(scenes):
        name = os.path.splitext(os.path.basename(path))[0]
        progress(i, len(scenes), name)
        t0 = time.perf_counter()
        sdl = gencompile.compile(os.path.relpath(path, ROOT) if path.startswith(ROOT) else path)
        t1 = time.perf_counter()
        write_atomic(os.path.join(a.out, name + ".pov"), sdl)
        res = render_sdl(sdl, os.path.join(a.out, name + ".png"), a.width, a.height)
        rows.append((name, t1 - t0, res.seconds))
    progress(len(scenes), len(scenes), "done")
    sys.stderr.write("\n")
    print(f"{'scene':<16} {'compile s':>10} {'render s':>10}")
    for name, c, r in rows:
        print(f"{name:<16} {c:>10.3f} {r:>10.2f}")
    print(f"wrote {len(rows)} scenes to {a.out}/")
    return 0


if __name__ == "__main__":
    os.chdir(ROOT)
    sys.exit(main())
