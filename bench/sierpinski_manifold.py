#!/usr/bin/env python3
"""Baseline for bench/mesh.py: the fig18 Sierpinski pyramid to STL in plain manifold3d.

    python bench/sierpinski_manifold.py DEPTH OUT.stl

What a careful user would write by hand: the leaf (a cube trimmed by four planes) built
once, the 5^DEPTH placements computed directly, one batch_boolean union, written with
trimesh like gencompile's STL.
"""
import math
import sys

import manifold3d as m3d
import numpy as np
import trimesh


def placements(depth):
    s, c = np.array([4.0]), np.array([[0.0, 0.5, 0.0]])
    offsets = np.array([[0, 1, 0], [-1, 0, -1], [-1, 0, 1], [1, 0, -1], [1, 0, 1]], float)
    for _ in range(depth):
        c = (c[:, None, :] + (s[:, None, None] / 2) * offsets[None]).reshape(-1, 3)
        s = np.repeat(s / 2, 5)
    return s * 1.5, c


def main():
    depth, out = int(sys.argv[1]), sys.argv[2]
    leaf = m3d.Manifold.cube((2, 1, 2)).translate((-1, 0, -1))
    h = math.sqrt(2) / 2
    for n in ((1, -1, 0), (-1, -1, 0), (0, -1, 1), (0, -1, -1)):
        leaf = leaf.trim_by_plane(n, -h)     # keep the outside of POV-Ray's plane
    scale, centre = placements(depth)
    parts = []
    for sc, c in zip(scale, centre):
        m = np.zeros((3, 4))
        m[0, 0], m[1, 1], m[2, 2] = sc * 0.8, sc, sc * 0.8
        m[:, 3] = c * (0.8, 1, 0.8)
        parts.append(leaf.transform(m))
    solid = m3d.Manifold.batch_boolean(parts, m3d.OpType.Add)
    assert solid.status() == m3d.Error.NoError
    mesh = solid.to_mesh()
    v = np.asarray(mesh.vert_properties)[:, :3][:, [0, 2, 1]]   # z up, as gencompile
    f = np.asarray(mesh.tri_verts)[:, ::-1]
    with open(out, "wb") as fh:
        fh.write(trimesh.exchange.stl.export_stl(trimesh.Trimesh(v, f, process=False)))
    print(f"volume {solid.volume():.9g} genus {solid.genus()}")


if __name__ == "__main__":
    main()
