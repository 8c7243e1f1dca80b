"""Fonts for `text`: glyph outlines and layout from fontTools (TrueType and OpenType).

Units are POV-Ray's: the em is 1 (font units / unitsPerEm), the baseline at y = 0, the
first glyph's outline starting at x = 0; each glyph advances by its advance width times
the spacing, with the pair kerning of the font's `kern` table, as POV-Ray's text object
places them (source/core/shape/truetype.cpp, ProcessNewTTF).
"""
from __future__ import annotations

import io
import logging
import math
from dataclasses import dataclass

import numpy as np

from .content_cache import ContentCache

# fontTools warns about the old timestamps and padding of POV-Ray's fonts; they do not
# matter here.
logging.getLogger("fontTools.ttLib").setLevel(logging.ERROR)

_FONTS = ContentCache()  # sha256 of the bytes -> Font


@dataclass(frozen=True)
class Placed:
    """One glyph of a laid-out string: its name and its origin (x, y) in em."""

    glyph: str
    x: float
    y: float


class Font:
    """A parsed font file (gencompile.sources.SourceFile)."""

    def __init__(self, source):
        from fontTools.ttLib import TTFont

        self.name = source.name
        self.tt = TTFont(io.BytesIO(source.data), lazy=True)
        if "loca" in self.tt:    # POV-Ray's timrom.ttf and cyrvetic.ttf: one entry too many
            n = self.tt["maxp"].numGlyphs + 1
            loca = self.tt["loca"]
            if len(loca.locations) > n:
                loca.locations = loca.locations[:n]
        self.cmap = self.tt.getBestCmap() or {}
        self.upm = float(self.tt["head"].unitsPerEm)
        self.glyphs = self.tt.getGlyphSet()
        self.hmtx = self.tt["hmtx"]
        self.kern = {}
        if "kern" in self.tt:
            for table in self.tt["kern"].kernTables:
                if getattr(table, "format", None) == 0:
                    self.kern.update(table.kernTable)
        self._outlines: dict = {}

    def has(self, char: str) -> bool:
        return ord(char) in self.cmap

    def xmin(self, glyph: str) -> float:
        """The left edge of a glyph's outline (its bounding box), in font units."""
        if "glyf" not in self.tt:
            return float(self.hmtx[glyph][1])
        glyf = self.tt["glyf"]
        g = glyf[glyph]
        xmin = float(getattr(g, "xMin", 0) or 0)
        if g.isComposite():
            # POV-Ray compares a composite's header xMin (font units) with its points'
            # x in em and keeps the smaller: in effect the leftmost point in em
            coords = g.getCoordinates(glyf)[0]
            if len(coords):
                xmin = min(xmin, float(min(x for x, _ in coords)) / self.upm)
        return xmin

    def _line(self, line: str, spacing: float) -> tuple:
        """([Placed], where a next glyph would start) of one line, in em, placed as
        POV-Ray places them: the first glyph's outline starts at x = 0 (its left side
        bearing dropped), each next one at the advance so far plus its own left side
        bearing and the pair's kerning (at least -1 em)."""
        out, total, prev = [], 0.0, None
        for ch in line:
            g = self.cmap[ord(ch)]
            advance, lsb = self.hmtx[g]
            if prev is None:
                out.append(Placed(g, -self.xmin(g), 0.0))
                total = advance * spacing - lsb
            else:
                kern = max(self.kern.get((prev, g), 0), -self.upm)
                out.append(Placed(g, total + lsb - self.xmin(g) + kern, 0.0))
                total += advance * spacing + kern
            prev = g
        return [Placed(p.glyph, p.x / self.upm, 0.0) for p in out], total / self.upm

    def layout(self, text: str, spacing: float = 1.0) -> list:
        """The glyphs of `text` (one line per '\n', each 1 em below the last), placed:
        Placed.x, .y is the shift of the glyph's outline (in em)."""
        out = []
        for row, line in enumerate(text.split("\n")):
            out += [Placed(p.glyph, p.x, -float(row)) for p in self._line(line, spacing)[0]]
        return out

    def advance(self, text: str, spacing: float = 1.0) -> float:
        """The width of the longest line of `text`: where a next glyph would start."""
        return max(self._line(line, spacing)[1] for line in text.split("\n"))

    def outline(self, glyph: str, steps: int) -> list:
        """The glyph's closed contours in em, curves sampled by `steps` points each."""
        key = (glyph, steps)
        if key not in self._outlines:
            pen = _SamplingPen(self.glyphs, steps)
            self.glyphs[glyph].draw(pen)
            pen.closePath()
            self._outlines[key] = [np.asarray(c) / self.upm for c in pen.contours if len(c) >= 3]
        return self._outlines[key]

    def bounds(self, text: str, spacing: float = 1.0) -> tuple:
        """(ymin, ymax) of the glyph outlines of `text` (0, 0 when it has none), in em."""
        lo, hi = math.inf, -math.inf
        for p in self.layout(text, spacing):
            for c in self.outline(p.glyph, 4):
                lo, hi = min(lo, c[:, 1].min() + p.y), max(hi, c[:, 1].max() + p.y)
        return (lo, hi) if lo <= hi else (0.0, 0.0)


def font_of(source, fail=None) -> Font:
    """The Font of a SourceFile, parsed once per file content; an unreadable font is
    `fail(message)` (or a ValueError)."""
    def read() -> Font:
        try:
            font = Font(source)
            font.tt["hmtx"], font.tt["glyf" if "glyf" in font.tt else "CFF "]
        except Exception as e:       # fontTools raises many kinds for a broken file
            message = f"{source.name} is not a TrueType or OpenType font fontTools can read ({e})"
            if fail:
                fail(message)
            raise ValueError(message) from None
        return font
    return _FONTS.get(source.sha256, read)


def offset(font: Font, text: str, spacing: float, halign: str, valign: str) -> tuple:
    """(dx, dy) in em moving the laid-out text to its alignment (OpenSCAD's rules: the
    advance for halign, the outlines' extent for valign)."""
    dx = {"left": 0.0, "center": -0.5, "right": -1.0}[halign] * font.advance(text, spacing)
    dy = 0.0
    if valign != "baseline":
        lo, hi = font.bounds(text, spacing)
        dy = {"bottom": -lo, "top": -hi, "center": -(lo + hi) / 2}[valign]
    return dx, dy


def polygons(font: Font, text: str, spacing: float, steps: int, dx: float, dy: float) -> list:
    """Every contour of the laid-out text, moved by (dx, dy), in em."""
    out = []
    for p in font.layout(text, spacing):
        for c in font.outline(p.glyph, steps):
            out.append(c + (p.x + dx, p.y + dy))
    return out


def _sample_quadratic(p0, p1, p2, steps):
    t = np.linspace(0, 1, steps + 1)[1:, None]
    return ((1 - t) ** 2) * p0 + 2 * (1 - t) * t * p1 + t ** 2 * p2


def _sample_cubic(p0, p1, p2, p3, steps):
    t = np.linspace(0, 1, steps + 1)[1:, None]
    return ((1 - t) ** 3) * p0 + 3 * (1 - t) ** 2 * t * p1 + 3 * (1 - t) * t ** 2 * p2 \
        + t ** 3 * p3


def _pen_base():
    from fontTools.pens.basePen import BasePen
    return BasePen


class _SamplingPen(_pen_base()):
    """Records contours as point lists, each curve sampled by `steps` points."""

    def __init__(self, glyphset, steps):
        super().__init__(glyphset)
        self.steps = steps
        self.contours: list = []
        self.current: list | None = None

    def _moveTo(self, pt):
        self._finish()
        self.current = [np.asarray(pt, dtype=float)]

    def _lineTo(self, pt):
        self.current.append(np.asarray(pt, dtype=float))

    def _qCurveToOne(self, pt1, pt2):
        p0 = self.current[-1]
        self.current.extend(_sample_quadratic(p0, np.asarray(pt1, float),
                                              np.asarray(pt2, float), self.steps))

    def _curveToOne(self, pt1, pt2, pt3):
        p0 = self.current[-1]
        self.current.extend(_sample_cubic(p0, np.asarray(pt1, float), np.asarray(pt2, float),
                                          np.asarray(pt3, float), self.steps))

    def _closePath(self):
        self._finish()

    def _endPath(self):
        self._finish()

    def _finish(self):
        if self.current:
            pts = self.current
            if len(pts) > 1 and np.allclose(pts[0], pts[-1]):
                pts = pts[:-1]
            self.contours.append(np.asarray(pts))
        self.current = None
