"""Triangles and triangle meshes as POV-Ray has them: `triangle`, `smooth_triangle`,
`mesh2` (vertices, faces, optional normals). A mesh of triangles need not be closed:
open ones are surfaces (SDL draws them, viewers show them double-sided), closed ones
are solids everywhere (CSG, printing)."""
from __future__ import annotations

import numpy as np

from . import Field, Kind, register


def _triangle(v, fail):
    a, b, c = np.broadcast_arrays(*(np.asarray(v[k], dtype=float)
                                    for k in ("corner1", "corner2", "corner3")))
    area = np.linalg.norm(np.cross(b - a, c - a), axis=-1)
    if np.any(area <= 1e-12 * max(1.0, float(np.abs(np.stack([a, b, c])).max())) ** 2):
        fail("the triangle's corners lie on one line (it has no area)")


def _smooth_triangle(v, fail):
    _triangle(v, fail)
    for k in ("normal1", "normal2", "normal3"):
        if np.any(np.linalg.norm(np.asarray(v[k], dtype=float), axis=-1) == 0):
            fail(f"{k} must not be zero", k)


register(Kind("triangle", (
    Field("corner1", "vector3"),
    Field("corner2", "vector3"),
    Field("corner3", "vector3"),
), doc="POV-Ray's flat triangle through three corners: an open surface (no inside), "
       "drawn by POV-Ray and viewers; a mesh target shows it double-sided and a printer "
       "gets nothing (it is left out with a warning); CSG on a mesh target refuses it.",
   check=_triangle))

register(Kind("smooth_triangle", (
    Field("corner1", "vector3"),
    Field("normal1", "vector3"),
    Field("corner2", "vector3"),
    Field("normal2", "vector3"),
    Field("corner3", "vector3"),
    Field("normal3", "vector3"),
), doc="POV-Ray's smooth_triangle: a triangle whose shading normal is interpolated from "
       "one normal per corner (the viewers' vertex normals); an open surface like "
       "`triangle`.",
   check=_smooth_triangle))


def _mesh2(v, fail):
    from ..triangle_meshes import mesh2_problem
    problem = mesh2_problem(v)
    if problem:
        fail(*problem)


register(Kind("mesh2", (
    Field("vertices", "points3", per_instance=False,
          description="POV-Ray's vertex_vectors"),
    Field("faces", "faces", description="POV-Ray's face_indices: three vertex indices each"),
    Field("normals", "points3", default=None, per_instance=False,
          description="POV-Ray's normal_vectors: shading normals (a smooth mesh)"),
    Field("normal_indices", "faces", default=None,
          description="three indices into `normals` per face; without them, face i's "
                      "corners take the normals of its vertices' indices"),
    Field("inside_vector", "vector3", default=None, per_instance=False,
          description="POV-Ray's inside_vector: a closed mesh has an inside for CSG in SDL "
                      "(gencompile writes <0, 0, 1> for a closed mesh when none is given)"),
), doc="POV-Ray's mesh2 (and the triangles of an inline `mesh { triangle ... }`): vertices "
       "and triangular faces, optionally with shading normals. A closed, consistently "
       "oriented mesh is a solid (CSG, printing; faces turned inward are the same solid); "
       "an open one is a surface: POV-Ray draws it, viewers show it double-sided, a printer "
       "gets nothing (left out with a warning) and CSG on a mesh target refuses it.",
   check=_mesh2))


def _triangle_mesh(v, fail):
    from .. import ir
    from ..diagnostics import ExpandError
    for c in v["triangles"]:           # each problem at the member's own line
        t = c.template if isinstance(c, ir.InstanceSet) else c
        if not isinstance(t, (ir.Triangle, ir.Smooth_triangle)):
            raise ExpandError("a triangle_mesh holds triangles and smooth_triangles only",
                              c.span)
        for n in (c, t):
            if n.transforms or n.material is not None or n.clipped_by or n.bounded_by \
                    or n.hollow or n.no_shadow:
                raise ExpandError("the triangles of a triangle_mesh take no transforms, "
                                  "materials or other modifiers (give them to the "
                                  "triangle_mesh)", c.span)


register(Kind("triangle_mesh", (
    Field("triangles", "children",
          description="triangle and smooth_triangle objects (generators too), nothing else"),
    Field("inside_vector", "vector3", default=None, per_instance=False,
          description="POV-Ray's inside_vector (written <0, 0, 1> for a closed mesh)"),
), doc="POV-Ray's inline mesh { triangle {...} smooth_triangle {...} }: one object of "
       "triangles, which is a solid when they close (welded by position) and an open "
       "surface otherwise, as a mesh2.",
   check=_triangle_mesh))
