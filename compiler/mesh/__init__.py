"""IR solids -> exact meshes with manifold3d (mesh targets only).

Two views of one scene:

* `display_parts(scene)`: what a viewer shows (glTF, OBJ), in gencompile.display.
  Unions stay their members, each with its own material; an instance set stays one
  template mesh with N placements; intersection and difference are evaluated as booleans.
* `print_solids(scene)`: what a printer gets (STL, 3MF). Each top-level object is one
  closed, manifold solid: every union, instance set and boolean evaluated.

The package, one module per job:

* `quality`: the tessellation options (`Quality`: segments, fa, fs, fuse_contacts).
* `evaluator`: IR nodes -> Manifolds (`Evaluator`: CSG, instance sets, half-spaces).
* `solids`: the walk over a scene's top-level objects and `print_solids`.
* `budget`: the triangle estimate behind --max-triangles.
* `transforms`: node transforms as matrices, the output frames (`to_frame`).
* `builders`: the builder registry, one kind's mesh each, in one module per family of
  kinds (`primitives`, `sweeps`, `data`, `implicit`, ...: `builders.FAMILIES`).

What has no finite mesh is decided by gencompile.lowering.finite (an infinite plane
outside intersection/difference is left out with a warning; inside, it is a half-space
that trims the other members). An `open` cylinder or cone is meshed closed, with a
warning.
"""
from __future__ import annotations

from . import builders
from .budget import check_triangle_budget, estimated_triangles
from .evaluator import Evaluator
from .quality import MAX_FUSE, MAX_SEGMENTS, Quality
from .solids import Evaluation, Solid, mesh_arrays, print_solids, selected
from .transforms import FRAMES, matrix_to_frame, node_matrices, node_matrix, to_frame

__all__ = ["FRAMES", "MAX_FUSE", "MAX_SEGMENTS", "Evaluation", "Evaluator", "Quality",
           "Solid", "builders", "check_triangle_budget", "display_parts",
           "estimated_triangles", "matrix_to_frame", "mesh_arrays", "node_matrices",
           "node_matrix", "print_solids", "selected", "to_frame"]


def display_parts(*args, **kwargs) -> Evaluation:
    """Meshes for viewers: see gencompile.display.display_parts."""
    from ..display import display_parts as view
    return view(*args, **kwargs)
