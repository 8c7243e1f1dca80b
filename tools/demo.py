#!/usr/bin/env python3
"""`make demo`: compile every example (the thesis gallery first), render it, export meshes.

Writes OUT/<name>.pov, OUT/<name>.png and OUT/<name>.glb for every scene (no glb over
32 MiB), and
OUT/<part>.stl, .3mf and .report.json for the thesis' two printable parts (the fig04 CSG
part and the fig18 Sierpinski pyramid). Shows progress while it works.
"""
from __future__ import annotations

import argparse
import glob
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


GLB_LIMIT = 32 * 1024 * 1024   # bytes: keep the demo's folder small
FUSE_PYRAMID = 0.01            # --fuse-contacts for the printable Sierpinski pyramid


def progress(i: int, n: int, label: str, width: int = 30) -> None:
    """A bar on a terminal; one line per step in a log (stderr not a terminal)."""
    if sys.stderr.isatty():
        done = int(width * i / n)
        sys.stderr.write(f"\r[{'#' * done}{'.' * (width - done)}] {i}/{n} {label:<24}")
        if i == n:
            sys.stderr.write("\n")
    else:
        sys.stderr.write(f"[{i}/{n}] {label}\n")
    sys.stderr.flush()


def main() -> int:
    import json

    import gencompile
    from gencompile.output import write_atomic
    from gencompile.povray import render_sdl
    from gencompile.diagnostics import source_of
    from gencompile.mesh_options import quality_from
    from gencompile.report import format_report

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="out/gallery")
    ap.add_argument("--width", type=int, default=320)
    ap.add_argument("--height", type=int, default=240)
    a = ap.parse_args()
    scenes = sorted(glob.glob(os.path.join(ROOT, "examples", "thesis", "*.yaml"))) + \
        sorted(glob.glob(os.path.join(ROOT, "examples", "*.yaml")))
    os.makedirs(a.out, exist_ok=True)
    # (figure, object, scale, --fuse-contacts): the pyramid's leaves touch at edges
    prints = [("fig04", "egb_part", 3.0, 0.0), ("fig18", "pyramid", 10.0, FUSE_PYRAMID)]
    steps = len(scenes) + len(prints)
    rows, skipped = [], []
    for i, path in enumerate(scenes):
        name = os.path.splitext(os.path.basename(path))[0]
        progress(i, steps, name)
        rel = os.path.relpath(path, ROOT)
        t0 = time.perf_counter()
        sdl = gencompile.compile(rel)
        t1 = time.perf_counter()
        write_atomic(os.path.join(a.out, name + ".pov"), sdl)
        res = render_sdl(sdl, os.path.join(a.out, name + ".png"), a.width, a.height)
        t2 = time.perf_counter()
        try:
            gencompile.compile_to_file(rel, os.path.join(a.out, name + ".glb"), "glb",
                                       limits=gencompile.Limits(max_output_bytes=GLB_LIMIT))
            glb = f"{time.perf_counter() - t2:8.2f}"
        except gencompile.GenCompileError:
            glb = "skipped"   # over GLB_LIMIT: per-instance colours baked into one mesh
            skipped.append(name)
        rows.append((name, t1 - t0, res.seconds, glb))
    reports = []
    for j, (fig, part, scale, fuse) in enumerate(prints):
        progress(len(scenes) + j, steps, f"{fig} {part}")
        rel = f"examples/thesis/{fig}.yaml"
        printed = []
        for target in ("stl", "3mf"):
            options = {"only": [part], "scale": scale, "report": True,
                       "quality": quality_from(None, 12.0, 0.0, fuse)}
            result = gencompile.compile_to_file(rel, os.path.join(a.out, f"{part}.{target}"),
                                                target, options=options)
            for w in result.warnings:
                text = f"{part}.{target}: " + w.format(source_of(w.span, {}))
                if text not in printed:
                    printed.append(text)
        write_atomic(os.path.join(a.out, f"{part}.report.json"),
                     json.dumps(result.report, indent=2) + "\n")
        reports.append("\n".join(printed + [format_report(result.report)]))
    progress(steps, steps, "done")
    print(f"{'scene':<16} {'compile s':>10} {'render s':>10} {'glb s':>8}")
    for name, c, r, g in rows:
        print(f"{name:<16} {c:>10.3f} {r:>10.2f} {g:>8}")
    if skipped:
        print(f"\nno .glb for {', '.join(skipped)}: it would be over "
              f"{GLB_LIMIT // 2 ** 20} MiB")
    print("\nprintable parts (mm):")
    print("\n".join(reports))
    print(f"\nwrote {len(rows)} scenes and {len(prints)} printable parts to {a.out}/")
    return 0


if __name__ == "__main__":
    os.chdir(ROOT)
    sys.exit(main())
