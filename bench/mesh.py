"""Mesh benchmarks (run by bench/run.py): gencompile against named baselines, one run.

1. fig18 Sierpinski pyramid, depth 6 (15625 leaves), to a watertight STL: against a
   plain manifold3d script doing the same booleans (bench/sierpinski_manifold.py);
   goal: ratio <= 1.25.
2. The same pyramid at depths 3 and 4: against OpenSCAD from Debian (tests/scad/).
3. fig14's 20001 spheres and 201 cones as one printable solid (--segments 8): against
   the reference way (spheres unioned, cones unioned, then the two; one flat batch is
   slower still); goal: under 10 s, volume within 0.1%.
4. The fig04 part to STL.
5. A glb of 1,000,000 instanced spheres; goal: under 5 s; the file grows with the
   instance count, not with the triangles (shown at two tessellations).
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile

from run import GENCOMPILE, ROOT, run_measured

REFERENCE_FIG14 = r"""
import sys, time, manifold3d as m3d, gencompile
from gencompile.mesh import Evaluator, Quality
from gencompile.mesh.builders import affine as _affine
s = gencompile.build("examples/thesis/fig14.yaml")
spheres, cones = s.objects[3].children
ev = Evaluator(s, Quality(segments=8))
def pieces(n):
    base, mats = ev.template_and_placements(n)
    if base is None:
        return [ev.solid(n.template, k) for k in range(n.count)]
    return [base.transform(_affine(m)) for m in mats]
a = m3d.Manifold.batch_boolean(pieces(spheres), m3d.OpType.Add)
b = m3d.Manifold.batch_boolean(pieces(cones), m3d.OpType.Add)
r = m3d.Manifold.batch_boolean([a, b], m3d.OpType.Add)
print(f"volume {r.volume():.12g}")
"""


def best(cmd, repeat, cwd=ROOT):
    t, log = float("inf"), ""
    for _ in range(repeat):
        wall, _, out = run_measured(cmd, cwd=cwd)
        if wall < t:
            t, log = wall, out
    return t, log


def volume_of(stl):
    import trimesh
    return trimesh.load(stl).volume


def main(repeat: int = 1, quick: bool = False) -> None:
    tmp = tempfile.mkdtemp(prefix="gencompile-bench-mesh-")
    py = sys.executable
    print("3. mesh targets")
    ours_stl = os.path.join(tmp, "s6.stl")
    g, _ = best([GENCOMPILE, "examples/thesis/fig18.yaml", "-t", "stl", "--objects", "pyramid",
                 "-o", ours_stl], repeat)
    b, log = best([py, "bench/sierpinski_manifold.py", "6", os.path.join(tmp, "ref6.stl")], repeat)
    print(f"   fig18 depth 6 to STL: gencompile {g:6.2f} s, plain manifold3d script {b:6.2f} s, "
          f"ratio {g / b:4.2f} (goal <= 1.25); volumes {volume_of(ours_stl):.9g} / "
          f"{volume_of(os.path.join(tmp, 'ref6.stl')):.9g}")
    if shutil.which("openscad"):
        for depth in (3, 4):
            out = os.path.join(tmp, f"o{depth}.stl")
            o, _ = best(["openscad", "-D", f"depth={depth}", "-o", out,
                         "tests/scad/sierpinski.scad"], 1)
            g, _ = best([GENCOMPILE, "examples/thesis/fig18.yaml", "--set", f"depth={depth}",
                         "-t", "stl", "--objects", "pyramid", "-o",
                         os.path.join(tmp, f"g{depth}.stl")], repeat)
            print(f"   fig18 depth {depth}: gencompile {g:6.2f} s, OpenSCAD 2021.01 {o:6.2f} s, "
                  f"ratio {g / o:5.3f}")
    else:
        print("   (OpenSCAD not installed: `make test-tools` installs it)")
    f14 = os.path.join(tmp, "f14.stl")
    g, log = best([GENCOMPILE, "examples/thesis/fig14.yaml", "-t", "stl", "--segments", "8",
                   "-o", f14], 1)
    ours_v = volume_of(f14)
    if quick:
        print(f"   fig14 as one solid: gencompile {g:6.2f} s (goal < 10 s), volume {ours_v:.9g}")
    else:
        script = os.path.join(tmp, "ref14.py")
        with open(script, "w") as fh:
            fh.write(REFERENCE_FIG14)
        r, rlog = best([py, script], 1)
        ref_v = float(re.search(r"volume ([\d.e+-]+)", rlog).group(1))
        print(f"   fig14 as one solid: gencompile {g:6.2f} s (goal < 10 s), reference "
              f"(spheres, cones, then both) {r:6.2f} s, ratio {g / r:4.2f}; volume "
              f"{ours_v:.9g} vs {ref_v:.9g} ({abs(ours_v / ref_v - 1) * 100:.4f}% apart, goal < 0.1%)")
    g, _ = best([GENCOMPILE, "examples/thesis/fig04.yaml", "-t", "stl", "--objects", "egb_part",
                 "-o", os.path.join(tmp, "f04.stl")], repeat)
    print(f"   fig04 part to STL: gencompile {g:6.2f} s (process start to file written)")
    for seg in (8, 32):
        out = os.path.join(tmp, f"m{seg}.glb")
        g, _ = best([GENCOMPILE, "bench/lissajous_1m.yaml", "-t", "glb", "--segments", str(seg),
                     "-o", out], repeat)
        print(f"   glb of 1,000,000 instanced spheres ({seg} segments): {g:5.2f} s (goal < 5 s), "
              f"{os.path.getsize(out) / 2 ** 20:6.1f} MiB")
    out = os.path.join(tmp, "m100k.glb")
    g, _ = best([GENCOMPILE, "bench/lissajous_1m.yaml", "--set", "n=100000", "-t", "glb",
                 "-o", out], repeat)
    print(f"   glb of   100,000 instanced spheres:              {g:5.2f} s,  "
          f"{os.path.getsize(out) / 2 ** 20:6.1f} MiB")
    shutil.rmtree(tmp, ignore_errors=True)
