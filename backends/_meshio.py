"""Shared by the mesh backends: options, evaluation with progress, number formatting."""
from __future__ import annotations

import sys

import numpy as np

from gencompile.diagnostics import Warning_
from gencompile.mesh import Quality, print_solids, to_frame
from gencompile.result import Result

# What every mesh backend declares to gencompile.lowering: only finite solids.
SUPPORTS = {"finite_only": True}

UNITS = {"mm": "millimeter", "cm": "centimeter", "m": "meter", "in": "inch",
         "ft": "foot", "um": "micron"}


def quality(options: dict) -> Quality:
    return options.get("quality") or Quality()


def progress(options: dict):
    """A progress callback printing to stderr when asked (`progress: True`)."""
    if not options.get("progress"):
        return None

    def show(i, n, label):
        width = 30
        done = int(width * i / n) if n else width
        sys.stderr.write(f"\r  meshing [{'#' * done}{'.' * (width - done)}] {i}/{n} {label:<40}")
        if i == n:
            sys.stderr.write("\n")
        sys.stderr.flush()
    return show


def result_of(result: Result | None) -> Result:
    """The Result a backend reports into (a fresh one when the caller gave none)."""
    return Result() if result is None else result


# When a solid would not read back watertight and no --fuse-contacts was given: the
# growths tried, smallest first (1e-5 of a 100 mm part is 1 um, far below a printer's
# resolution; the float32 grid there is 8 um apart).
AUTO_FUSE = (1e-5, 1e-4)


def solids(scene, options, result: Result):
    """The printable solids; their warnings and (when asked) the report go to `result`.

    A solid whose file would not be watertight (parts that touch along an edge, or faces
    that meet within float32's precision) is made again with its contacts fused by the
    smallest of AUTO_FUSE that makes it watertight, unless the options set
    `fuse_contacts_given` (the user chose a --fuse-contacts, 0 included).
    """
    q = quality(options)
    ev = print_solids(scene, q, options.get("strict", False), progress(options),
                      options.get("only"), options.get("max_triangles"))
    result.warnings.extend(ev.warnings)
    found = ev.solids
    if not q.fuse_contacts and not options.get("fuse_contacts_given"):
        found = [_watertight(scene, s, q, options) for s in found]
    if options.get("report"):
        from gencompile.report import printability
        result.report = printability(found, options.get("scale", 1.0),
                                     options.get("min_wall", 0.8), options.get("units", "mm"),
                                     q.fuse_contacts)
    return found


def _watertight(scene, solid, q: Quality, options: dict):
    """`solid`, or it made again with fused contacts if only that reads back watertight."""
    from gencompile.mesh.solids import fusible, refused
    if solid.node is None or not fusible(solid.node) or welded(solid, options)[2] == 0:
        return solid
    for fraction in AUTO_FUSE:
        again = refused(scene, solid, q, fraction)
        if again is not None and welded(again, options)[2] == 0:
            return again
    return solid


def finish_report(result: Result) -> None:
    """Give the report its `warnings`: every warning the compile prints, the file-level
    ones (such as float32 watertightness, known only once the file is written) and each
    object's."""
    report = result.report
    if report is None:
        return
    report["warnings"] = [w.message for w in result.warnings] + \
        [f"'{o['name']}': {w}" for o in report["objects"] for w in o["warnings"]]


def printable_arrays(solid, options: dict, result: Result) -> tuple:
    """A solid's (vertices, triangles) as printers read them: z up, scaled, float32
    (`welded`); if an edge is not shared by exactly two triangles there, a warning says
    the file is not watertight. Positions stay float64 (3MF writes 9 digits)."""
    v, f, bad = welded(solid, options)
    if bad:
        result.warnings.append(Warning_(
            f"'{solid.name}' is not watertight at the file's float32 precision "
            f"({bad} edges)", solid.span))
    return v, f


def welded(solid, options: dict) -> tuple:
    """(vertices, triangles, edges not shared by exactly two triangles) of a solid as
    printers read it: z up, scaled, float32.

    STL stores float32 and slicers read 3MF into float32, so vertices that float32
    makes coincide (slivers of big unions, like fig14's) would read back as triangles
    with a zero-length edge and edges shared by four triangles. Such vertices are
    merged here and the triangles they flatten dropped.
    """
    v, f = to_frame(*solid.arrays(), "zup", options.get("scale", 1.0))
    v32 = v.astype(np.float32)
    order = np.lexsort(v32.T[::-1])
    sv = v32[order]
    first = np.r_[True, np.any(sv[1:] != sv[:-1], axis=1)]
    if first.all():
        return v, f, 0
    group = np.empty(len(v), dtype=np.int64)
    group[order] = np.cumsum(first) - 1
    keeper = np.full(int(first.sum()), len(v), dtype=np.int64)   # lowest index per group
    np.minimum.at(keeper, group, np.arange(len(v)))
    used = np.zeros(len(v), dtype=bool)
    used[keeper] = True
    new_index = np.cumsum(used) - 1
    f = new_index[keeper[group[f]]]
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 2] != f[:, 0])]
    edges = np.sort(f[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2), axis=1)
    _, uses = np.unique(edges[:, 0] * int(used.sum()) + edges[:, 1], return_counts=True)
    return v[used], f, int(np.sum(uses != 2))


def parts(scene, options, result: Result, instanced: bool = True, textures: bool = False):
    """The display parts; their warnings go to `result`. `instanced`: the file shares a
    template mesh among its instances (glTF), so the triangle budget counts it once
    (OBJ writes each out). `textures`: the file shows the image_maps display gives a
    texture_frame as textures."""
    from gencompile.display import display_parts    # the viewers' meshes: not for print
    from gencompile.pbr import approximated
    ev = display_parts(scene, quality(options), options.get("strict", False), progress(options),
                       options.get("only"), options.get("max_triangles"), instanced)
    result.warnings.extend(ev.warnings)
    for p in ev.parts:
        lost = approximated(p.material, textures and p.texture_frame is not None)
        if lost:
            result.warn(f"'{p.name}': {lost}: a mesh material has one colour, so it gets "
                        "the mean colour of its map (POV-Ray's SDL keeps the pattern)", p.span)
    return ev.parts


def rows(fmt: str, table: np.ndarray) -> str:
    """`fmt` once per row of `table`, in one formatting pass per chunk."""
    out = []
    for start in range(0, len(table), 65536):
        part = table[start:start + 65536]
        out.append((fmt * len(part)) % tuple(part.ravel().tolist()))
    return "".join(out)


def material_name(m, index: int) -> str:
    if m is None:
        return "default"
    if m.library and not m.overrides:
        return m.library
    c = m.pigment.color if m.pigment is not None and m.pigment.color is not None else None
    if c is not None and c.name and m.finish is None and m.normal is None:
        return c.name
    return f"material{index}"


def placed_bounds(parts) -> tuple | None:
    """(low, high) corners of the box around every part as placed, or None."""
    lows, highs = [], []
    for p in parts:
        lo, hi = p.vertices.min(axis=0), p.vertices.max(axis=0)
        if p.placements is None:
            lows.append(lo)
            highs.append(hi)
            continue
        low, high = _placed_boxes(p)
        lows.append(low.min(axis=0))
        highs.append(high.max(axis=0))
    if not lows:
        return None
    return np.min(lows, axis=0), np.max(highs, axis=0)


def _placed_boxes(p):
    """(low, high) (N, 3) corners of the box around each placement of part p (kept on
    the part: the bounds and the camera test both ask)."""
    if getattr(p, "_placed_boxes", None) is None:
        p._placed_boxes = _boxes(p)
    return p._placed_boxes


def _boxes(p):
    lo, hi = p.vertices.min(axis=0), p.vertices.max(axis=0)
    c, h = (lo + hi) / 2, (hi - lo) / 2
    m = p.placements
    centre = m[:, :3, 3].copy()
    half = np.zeros_like(centre)
    for j in range(3):             # column by column: cheaper than a batched matmul
        centre += m[:, :3, j] * c[j]
        half += np.abs(m[:, :3, j]) * h[j]
    return centre - half, centre + half


def contains_point(part, point: np.ndarray) -> bool:
    """Whether `point` (scene frame) is inside the closed mesh of `part`, or of any of
    its placements: the winding number of the triangles around it is 1."""
    v, f = part.vertices, part.triangles
    if part.placements is None:
        local = point[None]
    else:
        lo, hi = _placed_boxes(part)
        near = np.nonzero(np.all((point >= lo) & (point <= hi), axis=1))[0]
        inv = np.linalg.inv(part.placements[near])
        local = np.einsum("nij,j->ni", inv[:, :3, :3], point) + inv[:, :3, 3]
    lo, hi = v.min(axis=0), v.max(axis=0)
    for q in local[np.all((local >= lo) & (local <= hi), axis=1)]:
        a, b, c = (v[f[:, k]] - q for k in range(3))
        la, lb, lc = (np.linalg.norm(x, axis=1) for x in (a, b, c))
        det = np.einsum("ij,ij->i", a, np.cross(b, c))
        div = la * lb * lc + np.einsum("ij,ij->i", a, b) * lc + \
            np.einsum("ij,ij->i", a, c) * lb + np.einsum("ij,ij->i", b, c) * la
        winding = np.sum(2 * np.arctan2(det, div)) / (4 * np.pi)
        if abs(winding) > 0.5:
            return True
    return False
