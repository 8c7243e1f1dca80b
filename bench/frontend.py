"""Front-end benchmarks (run by bench/run.py --only frontend): scenes written out object
by object, as other programs export them, against POV-Ray's parse of the SDL
gencompile writes for them, in the same run.

1. 50,000 literal spheres, each with its own colour (`material: {pigment: [r, g, b]}`):
   compile, process start to SDL written (goal: <= 1.5x POV-Ray's parse of that SDL,
   peak memory < 300 MiB).
2. 1,000,000 literal spheres (a ~57 MB YAML file): compile (goal: < 10 s, < 2 GiB and
   <= 2x POV-Ray's parse of the SDL).
3. The first diagnostic of a 50,000-object file whose last object has an unknown key
   (goal: < 2 s).
4. Start-up: fig03 (one sphere), process start to SDL written (goal: <= 0.15 s).

The loader's value limit (2,000,000 values after alias expansion) counts nested values
once per level of nesting, so it refuses these plain files; issue 9 fixes that count.
Until then the compiles here run the CLI with the limit lifted (LIFTED below), which
changes nothing else.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
import time

from run import GENCOMPILE, ROOT, povray_parse

LIFTED = ("import sys, gencompile.loader as L; L.MAX_NODES = 10**12; "
          "from gencompile.cli import main; sys.argv[0] = 'gencompile'; main()")

HEADER = """camera: {location: [50, 50, -150], look_at: [50, 50, 0]}
lights:
  - {location: [0, 400, -500], color: White}
objects:
"""


def write_coloured(path: str, n: int, bad_last: bool = False) -> None:
    """n spheres on a 100x100 grid of layers, each with its own colour."""
    with open(path, "w") as f:
        f.write(HEADER)
        for i in range(n):
            key = "centre" if bad_last and i == n - 1 else "center"
            f.write(f"  - sphere: {{radius: 0.4, {key}: [{i % 100}, {i // 100 % 100}, "
                    f"{i // 10000}]}}\n    material: {{pigment: [{i % 7 / 7:.3f}, "
                    f"{i % 11 / 11:.3f}, {i % 13 / 13:.3f}]}}\n")


def write_cloud(path: str, n: int) -> None:
    """n small spheres of a point cloud, three decimals per coordinate."""
    with open(path, "w") as f:
        f.write(HEADER)
        for i in range(n):
            x, y, z = (i * 7919 % 100003) / 1000, (i * 104729 % 100019) / 1000, i / (n / 100)
            f.write(f"  - sphere: {{radius: 0.05, center: [{x:.3f}, {y:.3f}, {z:.3f}]}}\n")


def measured(cmd, expect=0):
    """(wall seconds, peak RSS MiB, stderr) of one child process, checking its exit code."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    code = os.waitstatus_to_exitcode(status)
    if code != expect:
        sys.exit(f"exit {code} (expected {expect}): {' '.join(cmd)}\n"
                 f"{err.decode(errors='replace')[-2000:]}")
    return wall, usage.ru_maxrss / 1024, err.decode(errors="replace")


def best(cmd, repeat, expect=0):
    runs = [measured(cmd, expect) for _ in range(repeat)]
    return min(r[0] for r in runs), max(r[1] for r in runs), runs[0][2]


def compile_cmd(scene, out, *extra):
    return [sys.executable, "-c", LIFTED, scene, "-o", out, "--max-file-bytes", str(2 ** 30),
            *extra]


def main(repeat: int = 3, big: int = 1_000_000) -> None:
    tmp = tempfile.mkdtemp(prefix="gencompile-bench-frontend-")
    print("5. literal scenes (written out object by object) vs POV-Ray's parse of the SDL "
          "gencompile writes")

    coloured = os.path.join(tmp, "coloured_50k.yaml")
    write_coloured(coloured, 50_000)
    out = os.path.join(tmp, "coloured_50k.pov")
    wall, rss, _ = best(compile_cmd(coloured, out), repeat)
    parse, _ = povray_parse(out, repeat)
    print(f"   50,000 spheres with own colours: compile {wall:6.2f} s, {rss:4.0f} MiB | POV-Ray "
          f"parse {parse:5.2f} s | ratio {wall / parse:5.2f} (goal <= 1.5, < 300 MiB)")

    cloud = os.path.join(tmp, "cloud_1m.yaml")
    write_cloud(cloud, big)
    size = os.path.getsize(cloud) / 2 ** 20
    out = os.path.join(tmp, "cloud_1m.pov")
    wall, rss, _ = best(compile_cmd(cloud, out), 1)
    parse, _ = povray_parse(out, 1)
    print(f"   {big:,} spheres ({size:.0f} MiB of YAML): compile {wall:6.2f} s, {rss:4.0f} MiB | "
          f"POV-Ray parse {parse:5.2f} s | ratio {wall / parse:5.2f} "
          "(goal < 10 s, < 2048 MiB, ratio <= 2)")

    bad = os.path.join(tmp, "bad_last_50k.yaml")
    write_coloured(bad, 50_000, bad_last=True)
    wall, rss, err = best(compile_cmd(bad, os.path.join(tmp, "bad.pov")), repeat, expect=2)
    first = err.splitlines()[0] if err else "(nothing printed)"
    first = re.sub(r"^.*?bad_last_50k", "bad_last_50k", first)
    print(f"   50,000 objects, an unknown key in the last: first diagnostic after {wall:5.2f} s, "
          f"{rss:4.0f} MiB (goal < 2 s)\n     {first}")

    fig03 = os.path.join(ROOT, "examples", "thesis", "fig03.yaml")
    out = os.path.join(tmp, "fig03.pov")
    wall, rss, _ = best([GENCOMPILE, fig03, "-o", out], max(repeat, 5))
    print(f"   fig03 start-up, process start to SDL written: {wall:5.3f} s, {rss:4.0f} MiB "
          "(goal <= 0.15 s)")


if __name__ == "__main__":
    main()
