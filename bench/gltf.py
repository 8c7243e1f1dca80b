"""glTF size and speed (run by bench/run.py, or alone with `bench/run.py --only gltf`).

1. modulated_wave.glb (14 002 spheres, each its own colour): size; goal < 3 MB.
2. 1,000,000 instances, each its own colour (bench/lissajous_1m_colours.yaml), to glb:
   time and peak memory, against the same scene without colours in the same run;
   goals: < 5 s, < 1 GiB.
3. fig18.glb (one pyramid mesh, 15 625 placements): size, and what the normals add.
4. Every example's glb: the normals' share of its size; goal <= 40%.
"""
from __future__ import annotations

import glob
import json
import os
import struct
import tempfile

from run import GENCOMPILE, ROOT, run_measured


def normals_bytes(path: str) -> tuple:
    """(file size, bytes of NORMAL accessors) of a glb."""
    data = open(path, "rb").read()
    n = struct.unpack("<I", data[12:16])[0]
    doc = json.loads(data[20:20 + n])
    views = {doc["accessors"][p["attributes"]["NORMAL"]]["bufferView"]
             for m in doc.get("meshes", []) for p in m["primitives"] if "NORMAL" in p["attributes"]}
    return len(data), sum(doc["bufferViews"][v]["byteLength"] for v in views)


def best(cmd, repeat):
    runs = [run_measured(cmd, cwd=ROOT)[:2] for _ in range(repeat)]
    return min(w for w, _ in runs), max(r for _, r in runs)


def main(repeat: int = 1) -> None:
    tmp = tempfile.mkdtemp(prefix="gencompile-bench-gltf-")
    print("glTF: sizes, 1,000,000 coloured instances, normals")
    out = os.path.join(tmp, "wave.glb")
    wall, _ = best([GENCOMPILE, "examples/modulated_wave.yaml", "-t", "glb", "-o", out], repeat)
    size, _ = normals_bytes(out)
    print(f"1. modulated_wave.glb: {size / 1e6:6.2f} MB (goal < 3 MB), compiled in {wall:.2f} s")

    plain, coloured = os.path.join(tmp, "plain.glb"), os.path.join(tmp, "coloured.glb")
    p_wall, p_rss = best([GENCOMPILE, "bench/lissajous_1m.yaml", "-t", "glb", "-o", plain], repeat)
    c_wall, c_rss = best([GENCOMPILE, "bench/lissajous_1m_colours.yaml", "-t", "glb", "-o",
                          coloured], repeat)
    print(f"2. 1,000,000 instances to glb, each its own colour: {c_wall:6.2f} s (goal < 5 s), "
          f"peak {c_rss:.0f} MiB (goal < 1024), {os.path.getsize(coloured) / 2 ** 20:.0f} MiB")
    print(f"   the same without colours:                     {p_wall:6.2f} s, "
          f"peak {p_rss:.0f} MiB, {os.path.getsize(plain) / 2 ** 20:.0f} MiB; "
          f"ratio {c_wall / p_wall:.2f}")

    out = os.path.join(tmp, "fig18.glb")
    best([GENCOMPILE, "examples/thesis/fig18.yaml", "-t", "glb", "-o", out], 1)
    size, normals = normals_bytes(out)
    print(f"3. fig18.glb: {size:,} bytes, of which normals {normals:,} "
          f"({100 * normals / size:.2f}%)")

    shares = []
    for ex in sorted(glob.glob("examples/thesis/*.yaml", root_dir=ROOT)) + \
            sorted(glob.glob("examples/*.yaml", root_dir=ROOT)):
        out = os.path.join(tmp, os.path.basename(ex) + ".glb")
        best([GENCOMPILE, ex, "-t", "glb", "-o", out], 1)
        size, normals = normals_bytes(out)
        shares.append((normals / size, os.path.basename(ex), size))
    worst = max(shares)
    print(f"4. normals' share of each example's glb: at most {100 * worst[0]:.1f}% "
          f"({worst[1]}, {worst[2]:,} bytes) (goal <= 40%)")
    for share, name, size in sorted(shares, reverse=True)[:5]:
        print(f"   {name:22s} {100 * share:5.1f}% of {size:>12,} bytes")
