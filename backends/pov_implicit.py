"""SDL of the implicit surfaces (isosurface, blob) and of the clipped_by / bounded_by
modifiers: a mixin of PovGenerator (backends/pov.py)."""
from __future__ import annotations

from gencompile import ir


class ImplicitSDL:
    """node_isosurface, node_blob and the clip modifiers (mixed into PovGenerator)."""

    def node_isosurface(self, n: ir.Isosurface, depth, parent, head):
        self._open("isosurface", head, depth)
        d = depth + 1
        self.line(f"function {{ {n.function.sdl()} }}", d)
        box = n.contained_by
        if box is None:
            self.line("contained_by { box { <-1, -1, -1>, <1, 1, 1> } }", d)
        elif isinstance(box, ir.Sphere):
            self.line(f"contained_by {{ sphere {{ {self.vec(box.center)}, "
                      f"{self.scalar(box.radius)} }} }}", d)
        else:
            self.line(f"contained_by {{ box {{ {self.vec(box.corner1)}, "
                      f"{self.vec(box.corner2)} }} }}", d)
        self.line(f"threshold {self.scalar(n.threshold)}", d)
        self.line(f"max_gradient {self.scalar(n.max_gradient)}", d)
        self.line(f"accuracy {self.scalar(n.accuracy)}", d)
        if n.open:
            self.line("open", d)
        self.modifiers(n, d)
        self.line("}", depth)

    def node_blob(self, n: ir.Blob, depth, parent, head):
        self._open("blob", head, depth)
        d = depth + 1
        self.line(f"threshold {self.scalar(n.threshold)}", d)
        for tag, c in n.components:
            if tag == "sphere":
                args = f"{self.vec(c['center'])}, {self.scalar(c['radius'])}"
            else:
                args = f"{self.vec(c['base'])}, {self.vec(c['cap'])}, {self.scalar(c['radius'])}"
            self.line(f"{tag} {{ {args}, strength {self.scalar(c['strength'])} }}", d)
        if n.sturm:
            self.line("sturm", d)
        self.modifiers(n, d)
        self.line("}", depth)

    def clip_modifiers(self, n: ir.Node, depth: int):
        """clipped_by { ... } and bounded_by { ... }: their objects, each written whole."""
        for key in ("clipped_by", "bounded_by"):
            objs = getattr(n, key, None)
            if not objs:
                continue
            saved, self.lines = self.lines, []
            for o in objs:
                self.node(o, 0, parent="union")
            inner, self.lines = self.lines, saved
            if sum(len(ln) + 1 for ln in inner) <= 70 and all(ln[:1] != " " for ln in inner):
                self.line(f"{key} {{ {' '.join(inner)} }}", depth)
                continue
            self.line(f"{key} {{", depth)
            for ln in inner:
                self.line(ln, depth + 1)
            self.line("}", depth)

