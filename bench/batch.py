"""Batch benchmarks (run by bench/run.py --only batch), measured side by side:

1. `gencompile batch examples --jobs 2` against a sequential shell-style loop of
   `gencompile render` calls on the same scenes and size;
2. the same batch again, cached (nothing changed);
3. one large image rendered as 4 row bands on 2 local processes and stitched, against
   the unsplit render (and the pixels compared).
"""
from __future__ import annotations

import glob
import os
import shutil
import tempfile
import time

from run import GENCOMPILE, ROOT, run_measured


def main(width: int = 320, height: int = 240) -> None:
    tmp = tempfile.mkdtemp(prefix="gencompile-bench-batch-")
    scenes = sorted(glob.glob(os.path.join(ROOT, "examples", "**", "*.yaml"), recursive=True))
    print(f"4. batch rendering ({len(scenes)} scenes, {width}x{height}, pov+png)")
    t0 = time.perf_counter()
    for s in scenes:
        name = os.path.splitext(os.path.basename(s))[0]
        run_measured([GENCOMPILE, "render", s, "-o", os.path.join(tmp, "loop", name + ".png"),
                      "--width", str(width), "--height", str(height)])
    loop = time.perf_counter() - t0
    out = os.path.join(tmp, "batch")
    args = [GENCOMPILE, "batch", os.path.join(ROOT, "examples"), "--out", out, "--jobs", "2",
            "--width", str(width), "--height", str(height)]
    first, _, _ = run_measured(args)
    cached, _, _ = run_measured(args)
    print(f"   sequential loop of gencompile render: {loop:6.2f} s")
    print(f"   gencompile batch --jobs 2:            {first:6.2f} s  (ratio {first / loop:4.2f})")
    print(f"   the same batch again, cached:         {cached:6.2f} s  (ratio {cached / loop:4.3f})")
    scene = os.path.join(ROOT, "examples", "thesis", "fig19.yaml")
    size = ["--width", "1280", "--height", "960", "--quality", "high"]
    whole = os.path.join(tmp, "whole.png")
    split = os.path.join(tmp, "split.png")
    w, _, _ = run_measured([GENCOMPILE, "render", scene, "-o", whole, *size])
    s, _, _ = run_measured([GENCOMPILE, "render", scene, "-o", split, *size, "--bands", "4"])
    from gencompile.images import load_rgb, psnr
    same = psnr(load_rgb(whole), load_rgb(split))
    print(f"   fig19 at 1280x960: unsplit {w:6.2f} s, 4 bands on 2 processes {s:6.2f} s "
          f"(ratio {s / w:4.2f}); psnr between them {same} dB")
    shutil.rmtree(tmp, ignore_errors=True)
