#!/usr/bin/env python3
"""gencompile's speed against POV-Ray's own parser, measured side by side in one run.

    .venv/bin/python bench/run.py [--n 1000000] [--repeat 3]

(Section 3, the mesh targets, is bench/mesh.py; section 4, batch rendering, bench/batch.py;
section 5, the preview's save-to-view time in headless Chromium, bench/preview.py;
section 6, glTF sizes and coloured instances, bench/gltf.py; section 7, literal scenes
written out object by object, bench/frontend.py; section 8, the breadth shapes against
OpenSCAD, bench/breadth.py.)

1. A 3D Lissajous curve of N spheres from one generator (bench/lissajous_1m.yaml):
   - gencompile's whole compile, process start to SDL written, against POV-Ray 3.7's
     parse of the equivalent hand-written `#for` loop (goal: ratio <= 1.0);
   - POV-Ray's parse of gencompile's output against its parse of that loop (goal < 1.0);
   - the compile's peak memory (goal: under 1 GiB).
2. The 20001-sphere thesis figures: compile time against POV-Ray's parse of the
   thesis' own SDL.

Parse times are POV-Ray's own "Parse Time" statistic; each figure is the best of
--repeat runs. Nothing here is a pass/fail test: the numbers are for reading.
"""
from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.environ.get("GENCOMPILE_SHARED", os.path.join(os.path.dirname(ROOT), "shared"))
GENCOMPILE = os.path.join(os.path.dirname(sys.executable), "gencompile")

LOOP_SCENE = """#version 3.7;
#include "colors.inc"
background {{ color White }}
camera {{ location <5, 1, -3> look_at <0, 0, 0> }}
light_source {{ <5, 10, -5> color White }}
#declare N = {n};
union {{
  #for (I, 0, N - 1)
    sphere {{ <sin(2*I/N*pi*1)*sin(2*I/N*pi*2), sin(2*I/N*4*pi), sin(2*I/N*2*pi)>, 0.002 }}
  #end
  pigment {{ color Black }}
}}
"""


def run_measured(cmd, cwd=None):
    """(wall seconds, peak RSS in MiB, stdout+stderr) of one child process."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{out.decode(errors='replace')[-2000:]}")
    return wall, usage.ru_maxrss / 1024, out.decode(errors="replace")


def povray_parse(scene_path, repeat):
    """Best POV-Ray parse time (its own statistic) and best whole-run wall time."""
    best_parse, best_wall = float("inf"), float("inf")
    for _ in range(repeat):
        wall, _, log = run_measured(["povray", f"+I{os.path.basename(scene_path)}", "-F", "-D",
                                     "+W8", "+H6", "-A", "+V"], cwd=os.path.dirname(scene_path))
        m = re.search(r"Parse Time:.*\(\s*([\d.]+) seconds\)", log)
        if not m:
            sys.exit(f"no parse time in POV-Ray's output for {scene_path}")
        best_parse = min(best_parse, float(m.group(1)))
        best_wall = min(best_wall, wall)
    return best_parse, best_wall


def compile_time(scene, out, repeat, extra=()):
    best, peak = float("inf"), 0.0
    for _ in range(repeat):
        wall, rss, _ = run_measured([GENCOMPILE, scene, "-o", out, *extra], cwd=ROOT)
        best, peak = min(best, wall), max(peak, rss)
    return best, peak


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--only", choices=["pov", "mesh", "batch", "preview", "gltf", "frontend",
                                        "breadth"],
                    help="run one part")
    ap.add_argument("--quick", action="store_true", help="skip the slow fig14 reference run")
    a = ap.parse_args()
    if a.only == "mesh":
        import mesh
        mesh.main(a.repeat, a.quick)
        return 0
    if a.only == "batch":
        import batch
        batch.main()
        return 0
    if a.only == "preview":
        import preview
        preview.main()
        return 0
    if a.only == "gltf":
        import gltf
        gltf.main(a.repeat)
        return 0
    if a.only == "frontend":
        import frontend
        frontend.main(a.repeat)
        return 0
    if a.only == "breadth":
        import breadth
        breadth.main(a.repeat)
        return 0
    tmp = tempfile.mkdtemp(prefix="gencompile-bench-")
    version = subprocess.run(["povray", "--version"], capture_output=True, text=True)
    line = next(ln for ln in (version.stdout + version.stderr).splitlines() if ln.startswith("POV-Ray"))
    print(f"{line}")
    print(f"machine: {os.cpu_count()} cores; best of {a.repeat} runs\n")

    loop = os.path.join(tmp, "loop.pov")
    with open(loop, "w") as f:
        f.write(LOOP_SCENE.format(n=a.n))
    ours = os.path.join(tmp, "ours.pov")
    c_wall, c_rss = compile_time("bench/lissajous_1m.yaml", ours, a.repeat, ["--set", f"n={a.n}"])
    loop_parse, loop_wall = povray_parse(loop, a.repeat)
    ours_parse, ours_wall = povray_parse(ours, a.repeat)
    size = os.path.getsize(ours) / 2 ** 20
    print(f"1. {a.n} spheres on a 3D Lissajous curve")
    print(f"   gencompile compile (process start to {size:.0f} MiB of SDL written): {c_wall:7.2f} s")
    print(f"   POV-Ray parse of the hand-written #for loop:                  {loop_parse:7.2f} s")
    print(f"   POV-Ray parse of gencompile's SDL:                            {ours_parse:7.2f} s")
    print(f"   ratio compile / loop parse:        {c_wall / loop_parse:5.2f}   (goal <= 1.0)")
    print(f"   ratio our SDL parse / loop parse:  {ours_parse / loop_parse:5.2f}   (goal < 1.0)")
    print(f"   compile peak memory: {c_rss:.0f} MiB                (goal < 1024 MiB)\n")

    print("2. thesis figures (20001 spheres; fig18: 19531 recursive calls): compile vs POV-Ray's parse of the thesis SDL")
    for fig in ("fig11_1", "fig14", "fig18"):
        out = os.path.join(tmp, fig + ".pov")
        wall, rss = compile_time(f"examples/thesis/{fig}.yaml", out, a.repeat)
        ref_parse, ref_wall = povray_parse(os.path.join(SHARED, "thesis", fig + ".pov"), a.repeat)
        our_parse, _ = povray_parse(out, a.repeat)
        print(f"   {fig:8s} compile {wall:5.2f} s | thesis SDL: parse {ref_parse:5.2f} s, whole "
              f"povray run {ref_wall:5.2f} s | compile/parse {wall / ref_parse:4.2f}, "
              f"compile/run {wall / ref_wall:4.2f} | our SDL parse {our_parse:5.2f} s "
              f"({our_parse / ref_parse:4.2f} of the thesis SDL's)")
    if a.only is None:
        print()
        import mesh
        mesh.main(a.repeat, a.quick)
        print()
        import batch
        batch.main()
        print()
        import preview
        preview.main()
        print()
        import gltf
        gltf.main(a.repeat)
        print()
        import frontend
        frontend.main(a.repeat)
        print()
        import breadth
        breadth.main(a.repeat)
    return 0


if __name__ == "__main__":
    sys.exit(main())
