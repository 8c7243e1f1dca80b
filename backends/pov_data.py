"""SDL handlers of the shapes made from data (mixed into PovGenerator): POV-Ray's native
`text` and `height_field`. A polyhedron and an imported mesh have no handler: the
lowering pass writes them as mesh2."""
from __future__ import annotations

import os

from gencompile.kinds.data import POVRAY_FONTS


def sdl_string(text: str) -> str:
    """A string literal of SDL: quotes and backslashes escaped, other characters beyond
    ASCII as POV-Ray's \\uXXXX escapes."""
    out = []
    for ch in text:
        if ch in '"\\':
            out.append("\\" + ch)
        elif 32 <= ord(ch) < 127:
            out.append(ch)
        elif ord(ch) <= 0xFFFF:
            out.append(f"\\u{ord(ch):04x}")
        else:
            raise ValueError(f"POV-Ray's strings cannot hold {ch!r}")
    return '"' + "".join(out) + '"'


def file_name(source) -> str:
    """How SDL names a file: a font of POV-Ray's by its bare name (POV-Ray finds it on its
    library path); any other by its real path (POV-Ray runs in a folder of its own)."""
    if os.path.dirname(source.path) in POVRAY_FONTS:
        return sdl_string(os.path.basename(source.path))
    return sdl_string(source.path)


class DataShapes:
    """node_text, node_height_field."""

    def node_text(self, n, depth, parent, head):
        """POV-Ray's text (em 1, baseline y = 0, z from 0 to its thickness), scaled by
        `size` and moved to its alignment; with a spacing other than 1 each glyph is its
        own text object at the place gencompile's layout gives it."""
        from gencompile import fonts     # fontTools: only scenes with text import it

        font = fonts.font_of(n.font)
        size, spacing = float(n.size), float(n.spacing)
        dx, dy = fonts.offset(font, n.text, spacing, n.halign, n.valign)
        name = file_name(n.font)
        if any(ord(c) > 126 for c in n.text):
            self.utf8 = True
        thickness = self.scalar(float(n.depth) / size)
        lines = n.text.split("\n")
        if spacing == 1 and len(lines) == 1:
            glyphs = [(n.text, 0.0, 0.0)]
        else:
            chars = [c for line in lines for c in line]
            # POV-Ray puts a one-glyph text's outline at x = 0: shift it to the layout's
            glyphs = [(c, p.x + font.xmin(p.glyph) / font.upm, p.y)
                      for c, p in zip(chars, font.layout(n.text, spacing)) if c != " "]
        if len(glyphs) == 1:
            s, x, y = glyphs[0]
            self._open("text", head, depth)
            self.line(f"ttf {name} {sdl_string(s)} {thickness}, 0", depth + 1)
            if x + dx or y + dy:
                self.line(f"translate <{self.scalar(x + dx)}, {self.scalar(y + dy)}, 0>",
                          depth + 1)
        else:
            self._open("union", head, depth)
            for s, x, y in glyphs:
                self.line(f"text {{ ttf {name} {sdl_string(s)} {thickness}, 0 translate "
                          f"<{self.scalar(x + dx)}, {self.scalar(y + dy)}, 0> }}", depth + 1)
        if size != 1:
            self.line(f"scale {self.scalar(size)}", depth + 1)
        self.modifiers(n, depth + 1)
        self.line("}", depth)

    def node_height_field(self, n, depth, parent, head):
        """POV-Ray's height_field from the PNG; from a function, the solid as a mesh2
        (the expression language is not SDL's function syntax)."""
        from gencompile import heightfields

        if n.file is not None:
            heightfields.image_heights(n.file, n.span)      # its errors now, not POV-Ray's
            self._open("height_field", head, depth)
            self.line(f"png {file_name(n.file)}" + (" smooth" if n.smooth else ""), depth + 1)
            self.modifiers(n, depth + 1)
            self.line("}", depth)
            return
        v, t = heightfields.solid(heightfields.heights(None, n.function, n.resolution, n.span))
        from gencompile import ir
        mesh = ir.TriangleMesh(span=n.span, material=n.material, transforms=n.transforms,
                               hollow=n.hollow, no_shadow=n.no_shadow, name=n.name,
                               vertices=v, triangles=t, source="height_field")
        self.node_trianglemesh(mesh, depth, parent, head)

