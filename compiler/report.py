"""The printability report of printable solids: measures and warnings, as data.

Per object: volume, surface area, bounding box, genus, the number of disconnected
parts, and warnings for parts that touch only at a vertex or an edge (a slicer sees a
zero-width joint) and for walls thinner than `min_wall`.
"""
from __future__ import annotations

import math

import numpy as np

from .mesh import FRAMES
from .text import visible

MAX_WALL_SAMPLES = 600


def _touching_points(v: np.ndarray, f: np.ndarray) -> int:
    """Places where separate vertices share one position: parts meeting at a vertex or edge."""
    used = np.zeros(len(v), dtype=bool)
    used[f.ravel()] = True
    keys = np.round(v[used] / max(float(np.abs(v).max()), 1e-12) * 1e9).astype(np.int64)
    keys = keys[np.lexsort(keys.T)]
    same = np.all(keys[1:] == keys[:-1], axis=1)          # k + 1 repeats k's position
    return int(np.sum(same & ~np.r_[False, same[:-1]]))   # count where runs start


def count_parts(man, triangles: np.ndarray | None = None) -> int:
    """The number of connected parts of a Manifold: what `len(man.decompose())` says,
    found from the mesh's vertex sharing without building a Manifold per part.
    `triangles`, the manifold's own (mesh_arrays), spare a second extraction when its
    vertices carry no properties (none is then split)."""
    if triangles is not None and man.num_prop() == 0:
        return _components(int(triangles.max()) + 1 if len(triangles) else 0, triangles)
    mesh = man.to_mesh()
    f = np.asarray(mesh.tri_verts, dtype=np.int64)
    n = len(mesh.vert_properties)
    if len(f) == 0:
        return 0
    merged = np.asarray(mesh.merge_from_vert, dtype=np.int64)
    if len(merged):      # vertices split by properties (normals, uv) are one vertex
        same = np.arange(n)
        same[merged] = np.asarray(mesh.merge_to_vert, dtype=np.int64)
        f = same[f]
    return _components(n, f)


def _components(n: int, f: np.ndarray) -> int:
    """Connected components of the vertices used by triangles `f` (a vectorised
    union-find: hook each root to the smallest root across an edge, then flatten)."""
    a = np.concatenate([f[:, 0], f[:, 1]])
    b = np.concatenate([f[:, 1], f[:, 2]])
    root = np.arange(n)
    while True:
        ra, rb = root[a], root[b]
        apart = ra != rb
        if not apart.any():
            break
        ra, rb = ra[apart], rb[apart]
        np.minimum.at(root, np.maximum(ra, rb), np.minimum(ra, rb))   # root[x] <= x always
        while True:
            up = root[root]
            if np.array_equal(up, root):
                break
            root = up
    used = np.flatnonzero(np.bincount(f.ravel(), minlength=n))
    return int(np.count_nonzero(root[used] == used))


def _thinnest_wall(man, v, f, samples: int) -> float:
    """The smallest distance from a sampled face, inwards along its normal, to the
    opposite surface (a lower bound of the wall thickness there).

    Each ray is cast over a segment that doubles until it hits (a long diagonal segment
    is slow to cast). All rays take each length in turn, and a ray is left once its
    segment is longer than the thinnest wall found so far: what it hits beyond cannot be
    thinner. A shorter probe decides that first; a ray that hits within it is cast again
    over the full segment, so every distance is the one the full segment gives.
    """
    if len(f) == 0:
        return float("inf")
    idx = np.linspace(0, len(f) - 1, min(samples, len(f))).astype(int)
    tri = v[f[idx]]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    length = np.linalg.norm(n, axis=1)
    ok = length > 1e-15
    centre = tri.mean(axis=1)[ok]
    n = n[ok] / length[ok, None]
    size = float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))
    eps = 1e-7 * size
    near = 10 * eps     # a hit this close is the face the ray starts from

    def first_far(start, d, length, near):
        """The first hit beyond `near` on the segment of `length` from `start` along -d."""
        sx, sy, sz = start
        dx, dy, dz = d
        for h in man.ray_cast(start, (sx - dx * length, sy - dy * length, sz - dz * length)):
            if h.distance * length > near:
                return h.distance * length
        return None

    # The rays as Python floats: a numpy array per step costs more than the cast itself.
    rays = list(zip(map(tuple, (centre - n * eps).tolist()), n.tolist()))
    best = float("inf")
    length = min(size, 2 * math.sqrt(man.surface_area() / len(f)))
    while rays:
        unresolved = []
        for start, d in rays:
            bound = best * (1 + 1e-6)      # beyond this, a hit cannot be the thinnest
            if bound < length and first_far(start, d, bound, near * (1 - 1e-6)) is None:
                continue
            hit = first_far(start, d, length, near)
            if hit is not None:
                best = min(best, hit)
            else:
                unresolved.append((start, d))
        if length >= size:
            break
        rays = [r for r in unresolved if length < best * (1 + 1e-6)]
        length = min(2 * length, size)
    return best


def printability(solids, scale: float = 1.0, min_wall: float = 0.8, units: str = "mm",
                 fuse_contacts: float = 0.0) -> dict:
    """The report for `solids` (gencompile.mesh.Solid), in output units (after `scale`);
    `fuse_contacts` is the fraction by which union members were grown (--fuse-contacts)."""
    objects = []
    frame = FRAMES["zup"] * scale
    for s in solids:
        man = s.manifold
        v, f = s.arrays()
        out_v = v @ frame.T
        lo, hi = out_v.min(axis=0), out_v.max(axis=0)
        parts = count_parts(man, f)
        warnings = []
        touching = _touching_points(v, f)
        if touching:
            warnings.append(f"parts touch only at a vertex or an edge in {touching} places")
        wall = _thinnest_wall(man, v, f, MAX_WALL_SAMPLES) * scale
        if wall < min_wall:
            warnings.append(f"thin wall: {wall:.3g} {units} somewhere (under {min_wall:g} {units})")
        objects.append({
            "name": s.name,
            "volume": float(man.volume()) * scale ** 3,
            "surface_area": float(man.surface_area()) * scale ** 2,
            "bounding_box": {"min": lo.tolist(), "max": hi.tolist(), "size": (hi - lo).tolist()},
            "genus": int(man.genus()),
            "parts": parts,
            "triangles": int(man.num_tri()),
            "thinnest_wall_sampled": None if not np.isfinite(wall) else wall,
            "warnings": warnings,
        })
        if getattr(s, "fused", 0):
            objects[-1]["fused_contacts"] = s.fused
    return {"units": units, "frame": "z up, right-handed", "fuse_contacts": fuse_contacts,
            "objects": objects}


def format_report(report: dict) -> str:
    """The report as a few lines of text."""
    u = report["units"]
    lines = []
    if report.get("fuse_contacts"):
        lines.append(f"contacts fused: every union member grown by {report['fuse_contacts']:g} "
                     "of its size (--fuse-contacts)")
    for o in report["objects"]:
        size = " x ".join(f"{x:.4g}" for x in o["bounding_box"]["size"])
        lines.append(f"{visible(o['name'])}: volume {o['volume']:.6g} {u}^3, area {o['surface_area']:.6g} "
                     f"{u}^2, size {size} {u}, genus {o['genus']}, {o['parts']} part"
                     f"{'s' if o['parts'] != 1 else ''}, {o['triangles']} triangles")
        if o.get("fused_contacts"):
            lines.append(f"  contacts fused: its union members grown by {o['fused_contacts']:g} "
                         "of their size to read back watertight (--fuse-contacts 0 keeps them as they are)")
        for w in o["warnings"]:
            lines.append(f"  warning: {visible(w)}")
    return "\n".join(lines)
