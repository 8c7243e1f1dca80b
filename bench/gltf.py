"""glTF size and speed (run by bench/run.py, or alone with `bench/run.py --only gltf`).

1. modulated_wave.glb (14 002 spheres, each its own colour): size; goal < 3 MB.
2. 1,000,000 instances, each its own colour (bench/lissajous_1m_colours.yaml), to glb:
   time (wall and CPU) and peak memory, against the same scene without colours in the
   same run; goals: < 5 s, < 1 GiB.
3. fig18.glb (one pyramid mesh, 15 625 placements): size, and its normals' bytes.
4. Every example's glb: what its normals add to its size (their bytes, and positions
   written twice along creases, against the rest); goal <= 40%.
"""
from __future__ import annotations

import glob
import json
import os
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np

from run import GENCOMPILE, ROOT

_TYPES = {5126: np.float32, 5125: np.uint32, 5120: np.int8}


def _accessor(doc, blob, k) -> np.ndarray:
    a = doc["accessors"][k]
    view = doc["bufferViews"][a["bufferView"]]
    dtype = _TYPES[a["componentType"]]
    width = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}[a["type"]]
    stride = view.get("byteStride", width * np.dtype(dtype).itemsize) // np.dtype(dtype).itemsize
    return np.frombuffer(blob, dtype, a["count"] * stride, view["byteOffset"]).reshape(
        a["count"], stride)[:, :width]


def normals_cost(path: str) -> tuple:
    """(file size, bytes of NORMAL accessors, bytes of positions written more than once
    for the normals' sake) of a glb: what the normals add is the last two together."""
    data = open(path, "rb").read()
    n = struct.unpack("<I", data[12:16])[0]
    doc, blob = json.loads(data[20:20 + n]), data[28 + n:]
    views, seen, repeated = set(), set(), 0
    for m in doc.get("meshes", []):
        positions = tuple(dict.fromkeys(   # a shared accessor is written once
            p["attributes"]["POSITION"] for p in m["primitives"]))
        views |= {doc["accessors"][p["attributes"]["NORMAL"]]["bufferView"]
                  for p in m["primitives"] if "NORMAL" in p["attributes"]}
        if positions not in seen:
            seen.add(positions)
            p = np.concatenate([_accessor(doc, blob, k) for k in positions])
            repeated += 12 * (len(p) - len(np.unique(p, axis=0)))
    return len(data), sum(doc["bufferViews"][v]["byteLength"] for v in views), repeated


def measured(cmd) -> tuple:
    """(wall seconds, CPU seconds (user + system), peak RSS in MiB) of one child."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = p.stdout.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{out.decode(errors='replace')[-2000:]}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024


def best(cmd, repeat):
    """(best wall, best CPU, highest peak RSS) of `repeat` runs."""
    runs = [measured(cmd) for _ in range(repeat)]
    return min(r[0] for r in runs), min(r[1] for r in runs), max(r[2] for r in runs)


def main(repeat: int = 1) -> None:
    tmp = tempfile.mkdtemp(prefix="gencompile-bench-gltf-")
    print("glTF: sizes, 1,000,000 coloured instances, normals")
    out = os.path.join(tmp, "wave.glb")
    wall, _, _ = best([GENCOMPILE, "examples/modulated_wave.yaml", "-t", "glb", "-o", out], repeat)
    print(f"1. modulated_wave.glb: {os.path.getsize(out) / 1e6:6.2f} MB (goal < 3 MB), "
          f"compiled in {wall:.2f} s")

    plain, coloured = os.path.join(tmp, "plain.glb"), os.path.join(tmp, "coloured.glb")
    p_wall, p_cpu, p_rss = best([GENCOMPILE, "bench/lissajous_1m.yaml", "-t", "glb", "-o", plain],
                                repeat)
    c_wall, c_cpu, c_rss = best([GENCOMPILE, "bench/lissajous_1m_colours.yaml", "-t", "glb",
                                 "-o", coloured], repeat)
    print(f"2. 1,000,000 instances to glb, each its own colour: {c_wall:6.2f} s "
          f"({c_cpu:.2f} s CPU) (goal < 5 s), peak {c_rss:.0f} MiB (goal < 1024), "
          f"{os.path.getsize(coloured) / 2 ** 20:.0f} MiB")
    print(f"   the same without colours:                     {p_wall:6.2f} s "
          f"({p_cpu:.2f} s CPU), peak {p_rss:.0f} MiB, "
          f"{os.path.getsize(plain) / 2 ** 20:.0f} MiB; ratio {c_wall / p_wall:.2f}")

    out = os.path.join(tmp, "fig18.glb")
    best([GENCOMPILE, "examples/thesis/fig18.yaml", "-t", "glb", "-o", out], 1)
    size, normals, repeated = normals_cost(out)
    print(f"3. fig18.glb: {size:,} bytes, of which normals {normals:,} "
          f"({100 * normals / size:.2f}%)")

    costs = []
    for ex in sorted(glob.glob("examples/thesis/*.yaml", root_dir=ROOT)) + \
            sorted(glob.glob("examples/*.yaml", root_dir=ROOT)):
        out = os.path.join(tmp, os.path.basename(ex) + ".glb")
        best([GENCOMPILE, ex, "-t", "glb", "-o", out], 1)
        size, normals, repeated = normals_cost(out)
        added = normals + repeated
        costs.append((added / (size - added), normals / size, os.path.basename(ex), size))
    worst = max(costs)
    print(f"4. what normals add to each example's glb (normals, and positions repeated "
          f"along creases): at most {100 * worst[0]:.1f}% ({worst[2]}, {worst[3]:,} bytes; "
          f"normals {100 * worst[1]:.1f}% of the file) (goal <= 40%)")
    for added, share, name, size in sorted(costs, reverse=True):
        print(f"   {name:22s} +{100 * added:5.1f}% (normals {100 * share:4.1f}% of "
              f"{size:>11,} bytes)")
