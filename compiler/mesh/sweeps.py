"""Builders of the 2D kinds (manifold3d CrossSections) and of the sweeps that make solids
of them (linear_extrude, rotate_extrude) or of POV-Ray's splines (prism, lathe, sor).

A 2D builder returns a CrossSection in the x-y plane; `section` evaluates a whole profile
(2D kinds, 2D CSG, instance sets, definitions, transforms that keep the plane). Splines
are sampled with `spline_steps` per segment, from the tessellation options.
"""
from __future__ import annotations

import numpy as np

from .. import ir, kinds, splines
from ..kinds.profiles import polygon_contours
from .builders import Context, affine, builder, m3d

YZ_SWAP = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])
PROFILE_TOLERANCE = 1e-9


def spline_steps(quality) -> int:
    """Samples per curved spline segment: a quarter of a full circle's segments."""
    return max(2, quality.circle(1.0) // 4)


# ---------------------------------------------------------------- profiles


def section(n: ir.Node, ctx: Context, i=None):
    """A 2D node (and its transforms) as a CrossSection in its parent's frame."""
    if isinstance(n, ir.CSG):
        parts = []
        for c in n.children:
            if isinstance(c, ir.InstanceSet) and n.op in ("intersection", "difference"):
                parts += _members(c, ctx)   # each instance a member in its own right
            else:
                parts.append(section(c, ctx, i))
        if not parts:
            cs = m3d.CrossSection()
        elif n.op in ("union", "merge"):
            cs = m3d.CrossSection.batch_boolean(parts, m3d.OpType.Add)
        elif n.op == "intersection":
            cs = m3d.CrossSection.batch_boolean(parts, m3d.OpType.Intersect)
        else:
            cs = m3d.CrossSection.batch_boolean(parts, m3d.OpType.Subtract)
    elif isinstance(n, ir.InstanceSet):
        cs = m3d.CrossSection.batch_boolean(
            [section(n.template, ctx, k) for k in range(n.count)] or [m3d.CrossSection()],
            m3d.OpType.Add)
    elif isinstance(n, ir.Use):
        cs = section(n.definition.body, ctx)
    else:
        kind = kinds.of(n)
        from .builders import all_builders
        cs = all_builders()[kind.name](kind.instance(n, i), Context(ctx.quality, ctx.warn, n))
    if n.transforms:
        from .transforms import node_matrix
        m = node_matrix(n, i if not isinstance(n, ir.InstanceSet) else None)
        if abs(m[2, 0]) > 1e-12 or abs(m[2, 1]) > 1e-12 or abs(m[2, 3]) > 1e-12:
            Context(ctx.quality, ctx.warn, n).fail(
                "a 2D shape's transforms must keep it in the x-y plane (translate and scale "
                "in x and y, rotate about z)")
        cs = cs.transform(np.ascontiguousarray(m[:2, [0, 1, 3]], dtype=np.float64))
    return cs


def _members(n: ir.InstanceSet, ctx: Context) -> list:
    """The instances of a 2D instance set, each a CrossSection in the set's parent frame."""
    out = [section(n.template, ctx, k) for k in range(n.count)]
    if n.transforms:
        from .transforms import node_matrix
        m = node_matrix(n)
        out = [cs.transform(np.ascontiguousarray(m[:2, [0, 1, 3]], dtype=np.float64))
               for cs in out]
    return out


def profile_polygons(n: ir.Node, quality, warn=None) -> list:
    """The contours of a profile node: outlines counter-clockwise, holes clockwise."""
    ctx = Context(quality, warn or (lambda *a, **k: None), n)
    return [np.asarray(p, dtype=float) for p in section(n, ctx).to_polygons()]


def signed_area(c: np.ndarray) -> float:
    x, y = c[:, 0], c[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


@builder("polygon")
def polygon(v, ctx: Context):
    contours = polygon_contours(v["points"], v["paths"])
    return m3d.CrossSection([np.ascontiguousarray(c) for c in contours], m3d.FillRule.EvenOdd)


@builder("circle")
def circle(v, ctx: Context):
    r = float(v["radius"])
    return m3d.CrossSection.circle(r, ctx.quality.circle(r))


@builder("square")
def square(v, ctx: Context):
    return m3d.CrossSection.square(tuple(float(x) for x in v["size"]), bool(v["center"]))


@builder("dxf")
def dxf(v, ctx: Context):
    from ..dxf import DxfError, loops
    try:
        contours = loops(v["file"], v["layer"], v["origin"], v["scale"], ctx.quality.circle,
                         v["close"])
    except DxfError as e:
        ctx.fail(str(e))
    return m3d.CrossSection([np.ascontiguousarray(c) for c in contours], m3d.FillRule.EvenOdd)


@builder("offset")
def offset(v, ctx: Context):
    cs = section(v["profile"], ctx)
    r, delta = float(v["r"]), float(v["delta"])
    if r:
        return cs.offset(r, m3d.JoinType.Round, 2.0, ctx.quality.circle(abs(r)))
    if not delta:
        return cs
    join = m3d.JoinType.Square if v["chamfer"] else m3d.JoinType.Miter
    return cs.offset(delta, join, 1e6 if not v["chamfer"] else 2.0)


def _solid(child, ctx: Context):
    from .evaluator import Evaluator
    ev = Evaluator(None, ctx.quality)
    ev.warn = ctx.warn
    man = ev.solid(child)
    return man


@builder("projection")
def projection(v, ctx: Context):
    man = _solid(v["child"], ctx)
    if man is None:
        return m3d.CrossSection()
    if v["cut"]:
        return man.slice(0.0)
    return m3d.CrossSection(man.project().to_polygons(), m3d.FillRule.Positive)


@builder("slice")
def slice_(v, ctx: Context):
    man = _solid(v["child"], ctx)
    return m3d.CrossSection() if man is None else man.slice(float(v["height"]))


# ---------------------------------------------------------------- OpenSCAD's sweeps


def twist_slices(v, cs, quality) -> int:
    """OpenSCAD's slice count: given, or from the twist and the profile's size."""
    if v["slices"]:
        return int(v["slices"])
    twist = abs(float(v["twist"]))
    if twist == 0:
        return 1
    lo = np.asarray(cs.bounds()[:2]) if not cs.is_empty() else np.zeros(2)
    hi = np.asarray(cs.bounds()[2:]) if not cs.is_empty() else np.zeros(2)
    r = float(np.max(np.abs(np.concatenate([lo, hi]))))
    return max(1, int(np.ceil(quality.circle(r) * twist / 360.0)))


@builder("linear_extrude")
def linear_extrude(v, ctx: Context):
    cs = section(v["profile"], ctx)
    h = float(v["height"])
    scale = tuple(float(s) for s in np.broadcast_to(v["scale"], (2,)))
    slices = twist_slices(v, cs, ctx.quality)
    # OpenSCAD turns the top clockwise seen from above by a positive twist, manifold
    # counter-clockwise. A clockwise twist is made as the mirror image of a counter-
    # clockwise one, which also splits each side quad along the diagonal OpenSCAD uses.
    twist = float(v["twist"])
    if twist > 0:
        man = m3d.Manifold.extrude(cs.mirror((1.0, 0.0)), h, slices - 1, twist,
                                   scale).mirror((1.0, 0.0, 0.0))
    else:
        man = m3d.Manifold.extrude(cs, h, slices - 1, -twist, scale)
    return man.translate((0, 0, -h / 2)) if v["center"] else man


def checked_revolve_profile(cs, ctx: Context, flipped: list | None = None):
    """The profile of a revolve, on the +x side (mirrored from -x, as OpenSCAD does, which
    then starts the turn at -x: `flipped` gets True); a profile on both sides of the axis
    is an error."""
    if cs.is_empty():
        return cs
    x0, _, x1, _ = cs.bounds()
    size = max(abs(x0), abs(x1), 1.0)
    if x0 < -PROFILE_TOLERANCE * size and x1 > PROFILE_TOLERANCE * size:
        ctx.fail(f"the profile crosses the axis of revolution (its x runs from {x0:.6g} to "
                 f"{x1:.6g}; it must lie on one side of x = 0)")
    if x1 <= PROFILE_TOLERANCE * size:
        cs = cs.mirror((1.0, 0.0))
        if flipped is not None:
            flipped.append(True)
    return cs


@builder("rotate_extrude")
def rotate_extrude(v, ctx: Context):
    flipped: list = []
    cs = checked_revolve_profile(section(v["profile"], ctx), ctx, flipped)
    if cs.is_empty():
        return m3d.Manifold()
    r = max(abs(cs.bounds()[0]), abs(cs.bounds()[2]))
    angle = float(v["angle"])
    n = ctx.quality.circle(r)
    if abs(angle) < 360:     # OpenSCAD's count for a part of a turn, rounded down
        n = max(1, int(n * abs(angle) / 360.0 + 1e-9))
    man = m3d.Manifold.revolve(cs, n, abs(angle))
    if angle < 0:
        man = man.mirror((0.0, 1.0, 0.0))
    return man.rotate((0.0, 0.0, 180.0)) if flipped else man


# ---------------------------------------------------------------- POV-Ray's sweeps


def prism_contours(points, spline, steps) -> list:
    """A prism's sub-shapes as sampled closed contours (the repeated end left out)."""
    return [splines.sample(s, spline, steps)[:-1] for s in splines.prism_shapes(points, spline)]


@builder("prism")
def prism(v, ctx: Context):
    if v["open"]:
        ctx.warn("an open prism is meshed closed (a mesh must be a solid)", ctx.node.span)
    cs = m3d.CrossSection([np.ascontiguousarray(c) for c in
                           prism_contours(v["points"], v["spline"], spline_steps(ctx.quality))],
                          m3d.FillRule.EvenOdd)
    h1, h2 = float(v["height1"]), float(v["height2"])
    lo, hi = min(h1, h2), max(h1, h2)
    if v["sweep"] == "linear":
        man = m3d.Manifold.extrude(cs, hi - lo).translate((0, 0, lo))
    elif lo > 0:      # conic: the points scaled by the height, from lo to hi
        man = m3d.Manifold.extrude(cs.scale((lo, lo)), hi - lo, 0, 0.0, (hi / lo, hi / lo))
        man = man.translate((0, 0, lo))
    else:             # from the apex at the origin
        man = m3d.Manifold.extrude(cs.scale((hi, hi)), hi, 0, 0.0, (0.0, 0.0))
        man = man.mirror((0, 0, 1)).translate((0, 0, hi))
    return man.transform(affine(YZ_SWAP))     # (x, z, height) -> POV-Ray's (x, height, z)


def _revolved_about_y(cs, ctx: Context):
    r = max(abs(cs.bounds()[0]), abs(cs.bounds()[2]))
    man = m3d.Manifold.revolve(cs, ctx.quality.circle(r))
    return man.transform(affine(YZ_SWAP))


@builder("lathe")
def lathe(v, ctx: Context):
    curve = splines.sample(v["points"], v["spline"], spline_steps(ctx.quality))
    on_axis = abs(curve[0, 0]) < 1e-9 and abs(curve[-1, 0]) < 1e-9
    if not np.allclose(curve[0], curve[-1]) and not on_axis:
        ctx.warn("an open lathe is meshed closed by the line between its ends", ctx.node.span)
    cs = m3d.CrossSection([np.ascontiguousarray(curve)], m3d.FillRule.EvenOdd)
    if cs.is_empty():
        ctx.fail("the lathe's curve encloses no area")
    return _revolved_about_y(cs, ctx)


@builder("sor")
def sor(v, ctx: Context):
    if v["open"]:
        ctx.warn("an open sor is meshed closed (a mesh must be a solid)", ctx.node.span)
    curve = splines.sor_profile(v["points"], spline_steps(ctx.quality))
    outline = np.vstack([[0.0, curve[0, 1]], curve, [0.0, curve[-1, 1]]])
    cs = m3d.CrossSection([np.ascontiguousarray(outline)], m3d.FillRule.Positive)
    if cs.is_empty():
        cs = m3d.CrossSection([np.ascontiguousarray(outline[::-1])], m3d.FillRule.Positive)
    return _revolved_about_y(cs, ctx)


# ---------------------------------------------------------------- budget


def _most_segments(quality) -> int:
    """The segments of the largest circle (an upper bound where the radius is not known)."""
    return quality.circle(1e12)


def profile_vertices(n: ir.Node, quality) -> float:
    """An upper estimate of the vertices of a profile's polygons."""
    from .budget import estimated_triangles
    if isinstance(n, ir.CSG):
        return sum(profile_vertices(c, quality) for c in n.children)
    if isinstance(n, ir.InstanceSet):
        return n.count * profile_vertices(n.template, quality)
    if isinstance(n, ir.Use):
        return profile_vertices(n.definition.body, quality)
    name = kinds.of(n).name
    if name == "circle":
        return quality.circle(float(np.max(n.radius)))
    if name == "polygon":
        return np.asarray(n.points).shape[-2]
    if name == "offset":
        return 2 * profile_vertices(n.profile, quality) + _most_segments(quality)
    if name in ("projection", "slice"):
        return estimated_triangles(n.child, quality, {})
    if name == "dxf":
        from ..dxf import parsed
        return len(parsed(n.file)[1]) * _most_segments(quality.for_node(n))
    return 4.0


def estimated_triangles(n: ir.Node, quality) -> float | None:
    """An upper estimate of a sweep's triangles (None: not a sweep)."""
    name = kinds.of(n).name
    steps = spline_steps(quality)
    if name == "linear_extrude":
        v = profile_vertices(n.profile, quality)
        slices = float(np.max(n.slices)) or max(1.0, np.ceil(
            _most_segments(quality) * abs(float(np.max(np.abs(n.twist)))) / 360))
        return 2 * v * (slices + 1)
    if name == "rotate_extrude":
        return 2 * profile_vertices(n.profile, quality) * (_most_segments(quality) + 1)
    if name == "prism":
        return 4.0 * np.asarray(n.points).shape[-2] * steps
    if name in ("lathe", "sor"):
        return 2.0 * np.asarray(n.points).shape[-2] * steps * _most_segments(quality)
    return None
