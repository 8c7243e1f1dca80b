"""SDL handlers of the triangle kinds (mixed into PovGenerator): POV-Ray's own
`triangle`, `smooth_triangle` and `mesh2`."""
from __future__ import annotations

import numpy as np

from gencompile.triangle_meshes import is_closed


class MeshesSDL:
    """node_triangle, node_smooth_triangle, node_mesh2, node_triangle_mesh."""

    def node_triangle(self, n, depth, parent, head):
        args = ", ".join(self.vec(getattr(n, f"corner{k}")) for k in (1, 2, 3))
        self._simple("triangle", args, n, depth, head)

    def node_smooth_triangle(self, n, depth, parent, head):
        args = ", ".join(f"{self.vec(getattr(n, f'corner{k}'))}, "
                         f"{self.vec(getattr(n, f'normal{k}'))}" for k in (1, 2, 3))
        self._simple("smooth_triangle", args, n, depth, head)

    def node_mesh2(self, n, depth, parent, head):
        """POV-Ray's mesh2, with an inside_vector when one is given or the mesh is
        closed (so that it has an inside in CSG)."""
        from gencompile.backends.pov import _clean

        self._open("mesh2", head, depth)
        self._vectors("vertex_vectors", "<%.8g, %.8g, %.8g>", _clean(n.vertices), depth + 1)
        if n.normals is not None:
            self._vectors("normal_vectors", "<%.8g, %.8g, %.8g>", _clean(n.normals), depth + 1)
        self._vectors("face_indices", "<%d, %d, %d>", np.asarray(n.faces), depth + 1)
        if n.normal_indices is not None:
            self._vectors("normal_indices", "<%d, %d, %d>", np.asarray(n.normal_indices),
                          depth + 1)
        if n.inside_vector is not None:
            self.line(f"inside_vector {self.vec(n.inside_vector)}", depth + 1)
        elif is_closed(n.vertices, n.faces):
            self.line("inside_vector <0, 0, 1>", depth + 1)
        self.modifiers(n, depth + 1)
        self.line("}", depth)

    def node_triangle_mesh(self, n, depth, parent, head):
        """POV-Ray's inline mesh of its triangles, with an inside_vector when one is
        given or the triangles close."""
        from gencompile.triangle_meshes import mesh_triangles

        self._open("mesh", head, depth)
        for c in n.triangles:
            self.node(c, depth + 1, parent="mesh")
        if n.inside_vector is not None:
            self.line(f"inside_vector {self.vec(n.inside_vector)}", depth + 1)
        else:
            corners, _ = mesh_triangles(n.triangles)
            if is_closed(corners.reshape(-1, 3), np.arange(3 * len(corners)).reshape(-1, 3)):
                self.line("inside_vector <0, 0, 1>", depth + 1)
        self.modifiers(n, depth + 1)
        self.line("}", depth)

    def _vectors(self, keyword: str, fmt: str, rows: np.ndarray, depth: int):
        from gencompile.backends.pov import _rows

        self.line(f"{keyword} {{ {len(rows)},", depth)
        self.lines.append(_rows("  " * (depth + 1) + fmt + ",\n", rows)[:-2])
        self.line("}", depth)
