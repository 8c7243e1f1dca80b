"""DXF drawings as 2D profiles and as numbers: OpenSCAD's import() of a DXF layer,
dxf_dim() and dxf_cross().

The file is parsed by ezdxf (once per content), as OpenSCAD reads it: the model space's
LINE, LWPOLYLINE (bulges as arcs), POLYLINE, CIRCLE, ARC, ELLIPSE and SPLINE entities of
one layer (all layers when none is named), block references (INSERT) expanded, each
point p taken as (p - origin) * scale. Curves are sampled at the tessellation of the
object (segments, fa, fs) as OpenSCAD samples them at $fn, $fa, $fs: a circle of radius r
in `segments(r)` pieces from angle 0, an arc in ceil(segments(r) * angle / 360) pieces.
Points are snapped to a 0.001 grid, ends in neighbouring cells joined (OpenSCAD's grid); the pieces are chained into
closed loops, which fill even-odd; a loop left open is an error, unless `close` asks for
OpenSCAD's way (it joins an open path's last point to its first).
"""
from __future__ import annotations

import io
import math

import numpy as np

from .content_cache import ContentCache

GRID = 1e-3          # OpenSCAD's GRID_COARSE: ends this close are one point
CURVES = ("CIRCLE", "ARC", "ELLIPSE", "SPLINE", "LWPOLYLINE", "POLYLINE")
_PARSED = ContentCache()   # sha256 -> (layer names, [(layer, entity kind, data)], [dimensions])


class DxfError(ValueError):
    """What is wrong with a DXF file or the part of it asked for (a message for the user);
    `field`: the argument it is about (file, layer or name)."""

    def __init__(self, message: str, field: str = "file"):
        super().__init__(message)
        self.field = field


def parsed(source) -> tuple:
    """(layer names, entities, dimensions) of a DXF SourceFile, parsed once per content.

    An entity is (layer, kind, data) in the file's coordinates; kinds: "line" (p1, p2),
    "poly" (points, bulges, closed), "circle" (centre, r), "arc" (centre, r, start, end in
    degrees), "ellipse" (centre, major axis, ratio, start, end in radians), "spline"
    (points sampled by ezdxf). A dimension is (layer, name, type, {group code: point},
    angle)."""
    return _PARSED.get(source.sha256, lambda: _parse(source))


def _parse(source) -> tuple:
    import ezdxf
    from ezdxf import recover

    try:
        text = source.data.decode("utf-8")
    except UnicodeDecodeError:      # DXF before R2007: the drawing's ANSI code page
        text = source.data.decode("cp1252", errors="replace")
    try:
        doc = ezdxf.read(io.StringIO(text))
    except ezdxf.DXFStructureError:  # a damaged file: what ezdxf's recovery can read
        try:
            doc, _auditor = recover.read(io.BytesIO(source.data))
        except (ezdxf.DXFError, ValueError, EOFError):
            raise DxfError(f"{source.name} is not a DXF file gencompile can read") from None
    except (ezdxf.DXFError, ValueError, EOFError):
        raise DxfError(f"{source.name} is not a DXF file gencompile can read") from None
    layers = sorted({layer.dxf.name for layer in doc.layers})
    entities, dims = [], []
    for e in doc.modelspace():
        layer = e.dxf.layer
        if e.dxftype() == "INSERT":          # OpenSCAD: a block's lines take its layer
            try:
                parts = list(_flattened(e))
            except Exception:                 # a broken block reference
                raise DxfError(f"{source.name}: the block reference {e.dxf.name!r} cannot "
                               "be read") from None
            entities += [(layer, kind, data) for _, kind, data in map(_entity, parts)
                         if kind is not None]
        elif e.dxftype() == "DIMENSION":
            points = {code: tuple(e.dxf.get(attr, (0.0, 0.0, 0.0)))[:2] for code, attr in (
                (10, "defpoint"), (11, "text_midpoint"), (13, "defpoint2"),
                (14, "defpoint3"), (15, "defpoint4"), (16, "defpoint5"))}
            dims.append((layer, e.dxf.get("text", ""), int(e.dxf.get("dimtype", 0)), points,
                         float(e.dxf.get("angle", 0.0))))
        else:
            _, kind, data = _entity(e)
            if kind is not None:
                entities.append((layer, kind, data))
    layers = sorted(set(layers) | {e[0] for e in entities} | {d[0] for d in dims})
    return layers, entities, dims


def _flattened(insert):
    for e in insert.virtual_entities():
        if e.dxftype() == "INSERT":
            yield from _flattened(e)
        else:
            yield e


def _xy(p) -> tuple:
    return (float(p[0]), float(p[1]))


def _entity(e) -> tuple:
    t = e.dxftype()
    d = e.dxf
    if t == "LINE":
        return d.layer, "line", (_xy(d.start), _xy(d.end))
    if t == "LWPOLYLINE":
        pts = [(float(x), float(y), float(b)) for x, y, b in e.get_points("xyb")]
        return d.layer, "poly", ([p[:2] for p in pts], [p[2] for p in pts], bool(e.closed))
    if t == "POLYLINE" and not e.is_3d_polyline and not e.is_poly_face_mesh \
            and not e.is_polygon_mesh:
        vs = list(e.vertices)
        return d.layer, "poly", ([_xy(v.dxf.location) for v in vs],
                                 [float(v.dxf.get("bulge", 0.0)) for v in vs], bool(e.is_closed))
    if t == "CIRCLE":
        return d.layer, "circle", (_xy(d.center), float(d.radius))
    if t == "ARC":
        return d.layer, "arc", (_xy(d.center), float(d.radius), float(d.start_angle),
                                float(d.end_angle))
    if t == "ELLIPSE":
        return d.layer, "ellipse", (_xy(d.center), _xy(d.major_axis), float(d.ratio),
                                    float(d.start_param), float(d.end_param))
    if t == "SPLINE":
        pts = [_xy(p) for p in e.flattening(0.01)]
        return d.layer, "spline", (pts,)
    return d.layer, None, None


def _in_layer(layer: str, entity_layer: str) -> bool:
    return layer is None or layer == "" or layer == entity_layer


def _check_layer(source, layers, layer):
    if layer not in (None, "") and layer not in layers:
        raise DxfError(f"{source.name} has no layer {layer!r} (its layers: "
                       f"{', '.join(repr(n) for n in layers)})", "layer")


# ---------------------------------------------------------------- profiles


def loops(source, layer, origin, scale, segments, close=False) -> list:
    """The closed loops of a layer as (N, 2) arrays, curves sampled by `segments(r)`
    (the number of pieces of a full circle of radius r)."""
    layers, entities, _ = parsed(source)
    _check_layer(source, layers, layer)
    o = np.asarray(origin, dtype=float)
    s = float(scale)

    def at(p):
        return ((p[0] - o[0]) * s, (p[1] - o[1]) * s)

    pieces = []
    for ent_layer, kind, data in entities:
        if not _in_layer(layer, ent_layer):
            continue
        for a, b in _pieces(kind, data, segments):
            pieces.append((at(a), at(b)))
    where = f"layer {layer!r} of {source.name}" if layer else source.name
    if not pieces:
        raise DxfError(f"{where} has no lines, arcs or curves", "layer" if layer else "file")
    return _chained(pieces, where, close, "layer" if layer else "file")


def _pieces(kind, data, segments):
    """The straight pieces ((x1, y1), (x2, y2)) of one entity, in file coordinates."""
    if kind == "line":
        yield data
    elif kind == "circle":
        (cx, cy), r = data
        n = segments(r)
        for i in range(n):
            yield _polar(cx, cy, r, 360.0 * i / n), _polar(cx, cy, r, 360.0 * (i + 1) / n)
    elif kind == "arc":
        (cx, cy), r, a0, a1 = data
        while a0 > a1:
            a1 += 360.0
        n = max(1, math.ceil(segments(r) * (a1 - a0) / 360.0))
        for i in range(n):
            yield (_polar(cx, cy, r, a0 + (a1 - a0) * i / n),
                   _polar(cx, cy, r, a0 + (a1 - a0) * (i + 1) / n))
    elif kind == "ellipse":
        (cx, cy), (mx, my), ratio, t0, t1 = data
        while t0 > t1:
            t1 += 2 * math.pi
        major = math.hypot(mx, my)
        rot = math.atan2(my, mx)
        n = max(1, math.ceil(segments(major) * (t1 - t0) / (2 * math.pi)))
        pts = []
        for i in range(n + 1):
            t = t0 + (t1 - t0) * i / n
            x, y = math.cos(t) * major, math.sin(t) * major * ratio
            pts.append((cx + math.cos(rot) * x - math.sin(rot) * y,
                        cy + math.sin(rot) * x + math.cos(rot) * y))
        yield from zip(pts, pts[1:])
    elif kind == "spline":
        pts = data[0]
        yield from zip(pts, pts[1:])
    elif kind == "poly":
        pts, bulges, closed = data
        count = len(pts) if closed else len(pts) - 1
        for i in range(count):
            a, b = pts[i], pts[(i + 1) % len(pts)]
            if bulges[i] == 0 or a == b:
                yield a, b
            else:
                yield from _bulge(a, b, bulges[i], segments)


def _polar(cx, cy, r, degrees):
    a = math.radians(degrees)
    return (cx + r * math.cos(a), cy + r * math.sin(a))


def _bulge(a, b, bulge, segments):
    """A polyline's arc from a to b (bulge: tan of a quarter of its angle, + counter-
    clockwise), in pieces as an ARC of its radius."""
    angle = 4 * math.atan(bulge)
    chord = math.hypot(b[0] - a[0], b[1] - a[1])
    r = chord / (2 * math.sin(abs(angle) / 2))
    mx, my = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
    h = r * math.cos(angle / 2)                 # centre's distance from the chord
    ux, uy = (b[0] - a[0]) / chord, (b[1] - a[1]) / chord
    cx, cy = mx - uy * h * math.copysign(1, bulge), my + ux * h * math.copysign(1, bulge)
    a0 = math.degrees(math.atan2(a[1] - cy, a[0] - cx))
    n = max(1, math.ceil(segments(r) * abs(math.degrees(angle)) / 360.0))
    pts = [a] + [_polar(cx, cy, r, a0 + math.degrees(angle) * i / n) for i in range(1, n)] + [b]
    yield from zip(pts, pts[1:])


def _chained(pieces, where, close, field) -> list:
    """Pieces joined end to end into closed loops (ends within GRID are one point); an
    open path is an error, or with `close` joined from its last point to its first."""
    points: list = []
    cells: dict = {}        # grid cell -> point index

    def index(p) -> int:
        """OpenSCAD's Grid2d.align: the point snapped to the 0.001 grid, or to the
        nearest cell around it that holds a point already."""
        kx, ky = round(p[0] / GRID), round(p[1] / GRID)
        if (kx, ky) not in cells:
            best = 10
            for jx in (kx - 1, kx, kx + 1):
                for jy in (ky - 1, ky, ky + 1):
                    d = abs(kx - jx) + abs(ky - jy)
                    if (jx, jy) in cells and d < best:
                        best, near = d, (jx, jy)
            if best < 10:
                kx, ky = near
        if (kx, ky) not in cells:
            cells[(kx, ky)] = len(points)
            points.append((kx * GRID, ky * GRID))
        return cells[(kx, ky)]

    edges = []
    for a, b in pieces:
        i, j = index(a), index(b)
        if i != j:
            edges.append((i, j))
    at: dict = {}
    for e, (i, j) in enumerate(edges):
        at.setdefault(i, []).append(e)
        at.setdefault(j, []).append(e)
    used = [False] * len(edges)

    def walk(first: int) -> list:
        """Points along unused pieces from point `first` until none goes on."""
        path, here = [first], first
        while True:
            nxt = next((e for e in at[here] if not used[e]), None)
            if nxt is None:
                return path
            used[nxt] = True
            i, j = edges[nxt]
            here = j if i == here else i
            path.append(here)

    out = []
    for k in sorted(k for k, es in at.items() if len(es) % 2):   # the ends of open paths
        if any(not used[e] for e in at[k]):
            path = walk(k)
            if not close:
                x, y = points[k]
                raise DxfError(f"{where} has a loop left open (a line ends at ({x:.6g}, "
                               f"{y:.6g}) without another starting there); a profile's "
                               "outlines must be closed, or closed by `close: true` as "
                               "OpenSCAD does", field)
            if len(path) >= 3:            # OpenSCAD joins its ends
                out.append(np.array([points[i] for i in path], dtype=float))
    for start in range(len(edges)):
        if not used[start]:
            path = walk(edges[start][0])
            if len(path) >= 4:
                out.append(np.array([points[i] for i in path[:-1]], dtype=float))
    if not out:
        raise DxfError(f"{where} has no closed outline with an area", field)
    return out


def check(source, layer, origin, scale, close=False) -> None:
    """Raise DxfError when the layer is missing or its outlines are not closed loops."""
    loops(source, layer, origin, scale, lambda r: 16, close)


# ---------------------------------------------------------------- numbers


def dimension(source, name, layer=None, origin=(0, 0), scale=1.0) -> float:
    """OpenSCAD's dxf_dim: the value of the dimension called `name` (the first one of
    the layer when no name is given)."""
    layers, _, dims = parsed(source)
    _check_layer(source, layers, layer)
    o, s = np.asarray(origin, dtype=float), float(scale)
    for dim_layer, dim_name, dimtype, points, angle in dims:
        if not _in_layer(layer, dim_layer) or (name and dim_name != name):
            continue

        def c(code):      # OpenSCAD shifts the definition points by the origin except 11, 16
            p = np.asarray(points[code], dtype=float)
            return p * s if code in (11, 16) else (p - o) * s
        t = dimtype & 7
        if t == 0:        # rotated, horizontal or vertical: projected on the angle
            x, y = c(14) - c(13)
            return abs(x * math.cos(math.radians(angle)) + y * math.sin(math.radians(angle)))
        if t == 1:        # aligned
            return float(np.hypot(*(c(14) - c(13))))
        if t == 2:        # angular
            a1 = math.degrees(math.atan2(*(c(10) - c(15))))
            a2 = math.degrees(math.atan2(*(c(14) - c(13))))
            return abs(a1 - a2)
        if t in (3, 4):   # diameter, radius
            return float(np.hypot(*(c(15) - c(10))))
        if t == 6:        # ordinate
            return float(c(13)[0] if dimtype & 64 else c(13)[1])
        raise DxfError(f"the dimension {dim_name!r} of {source.name} is of a type "
                       "gencompile cannot read (3-point angular)", "name")
    what = f"dimension called {name!r}" if name else "dimension"
    raise DxfError(f"{source.name} has no {what}" + (f" in layer {layer!r}" if layer else ""),
                   "name" if name else "layer" if layer else "file")


def cross(source, layer=None, origin=(0, 0), scale=1.0) -> tuple:
    """OpenSCAD's dxf_cross: where the first two single lines of the layer cross."""
    layers, entities, _ = parsed(source)
    _check_layer(source, layers, layer)
    o, s = np.asarray(origin, dtype=float), float(scale)
    lines = [np.array(data, dtype=float) for ent_layer, kind, data in entities
             if kind == "line" and _in_layer(layer, ent_layer)]
    where = f"layer {layer!r} of {source.name}" if layer else source.name
    if len(lines) < 2:
        raise DxfError(f"{where} has fewer than two lines to cross", "layer" if layer else "file")
    (p1, p2), (p3, p4) = [(ln - o) * s for ln in lines[:2]]
    den = (p4[1] - p3[1]) * (p2[0] - p1[0]) - (p4[0] - p3[0]) * (p2[1] - p1[1])
    if den == 0:
        raise DxfError(f"the two lines of {where} are parallel: they do not cross",
                       "layer" if layer else "file")
    ua = ((p4[0] - p3[0]) * (p1[1] - p3[1]) - (p4[1] - p3[1]) * (p1[0] - p3[0])) / den
    return (float(p1[0] + ua * (p2[0] - p1[0])), float(p1[1] + ua * (p2[1] - p1[1])))
