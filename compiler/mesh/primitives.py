"""Builders of the primitive solids: sphere, box, cylinder, cone, torus."""
from __future__ import annotations

import numpy as np

from .builders import Context, affine, builder, frame_to, m3d


def sphere_mesh(r: float, segments: int, quality):
    """A sphere of `segments` per circle: manifold3d's, or with --openscad-spheres,
    OpenSCAD's polyhedron (segments // 2 rings of `segments` points at polar angles
    (i + 1/2)*180/rings, no vertex at the poles), for comparisons with OpenSCAD."""
    if not quality.openscad_spheres:
        return m3d.Manifold.sphere(r, segments)
    rings = (segments + 1) // 2
    phi = np.radians(180.0 * (np.arange(rings) + 0.5) / rings)
    theta = np.radians(360.0 * np.arange(segments) / segments)
    ring_r = r * np.sin(phi)
    pts = np.stack([np.outer(ring_r, np.cos(theta)), np.outer(ring_r, np.sin(theta)),
                    np.repeat((r * np.cos(phi))[:, None], segments, axis=1)], axis=-1)
    return m3d.Manifold.hull_points(pts.reshape(-1, 3))


@builder("sphere")
def sphere(v, ctx: Context):
    r = float(v["radius"])
    return sphere_mesh(r, ctx.quality.circle(r), ctx.quality).translate(tuple(v["center"]))


@builder("box")
def box(v, ctx: Context):
    a, b = v["corner1"], v["corner2"]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    if np.any(hi - lo <= 0):
        ctx.fail("a box with no volume has no mesh")
    return m3d.Manifold.cube(tuple(hi - lo)).translate(tuple(lo))


def _frustum(base, cap, r0, r1, is_open, ctx: Context):
    if is_open:
        ctx.warn("an open cylinder or cone is meshed closed (a mesh must be a solid)",
                 ctx.node.span)
    axis = cap - base
    length = float(np.linalg.norm(axis))
    c = m3d.Manifold.cylinder(length, r0, r1, ctx.quality.circle(max(r0, r1)))
    m = np.eye(4)
    m[:3, :3] = frame_to(axis)
    m[:3, 3] = base
    return c.transform(affine(m))


@builder("cylinder")
def cylinder(v, ctx: Context):
    r = float(v["radius"])
    return _frustum(v["base"], v["cap"], r, r, v["open"], ctx)


@builder("cone")
def cone(v, ctx: Context):
    return _frustum(v["base"], v["cap"], float(v["base_radius"]), float(v["cap_radius"]),
                    v["open"], ctx)


@builder("torus")
def torus(v, ctx: Context):
    major, minor = float(v["major"]), float(v["minor"])
    if minor >= major:
        ctx.fail("a torus whose minor radius reaches its axis has no manifold mesh")
    q = ctx.quality
    section = m3d.CrossSection.circle(minor, q.circle(minor)).translate((major, 0))
    t = m3d.Manifold.revolve(section, q.circle(major + minor))
    m = np.eye(4)
    m[:3, :3] = [[1, 0, 0], [0, 0, 1], [0, -1, 0]]  # revolve's axis z -> POV's y
    return t.transform(affine(m))
