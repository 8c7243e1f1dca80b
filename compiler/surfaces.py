"""OpenSCAD's surface(): a height map from a PNG image or a DAT file of numbers, as the
solid OpenSCAD makes of it.

A PNG's pixels become grey by OpenSCAD's weights, 0.2126 R + 0.7152 G + 0.0722 B (of
8-bit RGB; alpha ignored), and heights 100/255 * grey in [0, 100] (`invert`:
100/255 * (255 - grey), the documented meaning; OpenSCAD 2021.01 puts it 99.6 lower, its
issue 6949). The image's top row is at y = rows - 1. A DAT file holds rows of numbers
(lines starting with # are comments), row k at y = k, missing numbers 0.

The solid, as OpenSCAD builds it: column i at x = i, row k at y = k (about the origin
with `center`), z the height; each cell four triangles about its centre at the mean of
its corners; walls down to a flat bottom at min(lowest height - 1, 0).
"""
from __future__ import annotations

import io

import numpy as np

from .content_cache import ContentCache

MAX_SAMPLES = 2048 * 2048
GREY = np.array([0.2126, 0.7152, 0.0722])
_READ = ContentCache()   # (sha256, invert) -> heights


class SurfaceError(ValueError):
    """What keeps a file from being a surface (a message for the user)."""


def heights(source, invert: bool) -> np.ndarray:
    """(rows, columns) heights of a PNG or DAT SourceFile, row k at y = k."""
    def read() -> np.ndarray:
        data = source.data
        h = _png(source, invert) if data[:8] == b"\x89PNG\r\n\x1a\n" else _dat(source)
        if h.shape[0] < 2 or h.shape[1] < 2:
            raise SurfaceError(f"{source.name} has {h.shape[1]}x{h.shape[0]} values; a "
                               "surface needs at least 2x2")
        return h
    return _READ.get((source.sha256, bool(invert)), read)


def _png(source, invert: bool) -> np.ndarray:
    from PIL import Image

    try:
        with Image.open(io.BytesIO(source.data)) as im:
            if im.width * im.height > MAX_SAMPLES:
                raise SurfaceError(f"{source.name} has {im.width}x{im.height} pixels, more "
                                   f"than a surface takes ({MAX_SAMPLES})")
            if im.mode in ("I;16", "I;16B", "I;16L", "I"):   # 16 bits: the high byte,
                a = np.asarray(im).astype(np.int64) >> 8      # as lodepng converts them
                rgb = np.repeat(a[..., None].astype(np.float64), 3, axis=-1)
            else:
                rgb = np.asarray(im.convert("RGB"), dtype=np.float64)
    except SurfaceError:
        raise
    except Exception:      # Pillow raises many kinds for a broken file
        raise SurfaceError(f"{source.name} is not a PNG image") from None
    grey = rgb @ GREY
    z = 100.0 / 255.0 * (255.0 - grey if invert else grey)
    return z[::-1]


def _dat(source) -> np.ndarray:
    try:
        text = source.data.decode("utf-8")
    except UnicodeDecodeError:
        raise SurfaceError(f"{source.name} is neither a PNG image nor a text file of "
                           "numbers") from None
    rows = []
    for number, line in enumerate(text.splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        try:
            values = [float(t) for t in line.split()]
        except ValueError:
            raise SurfaceError(f"{source.name}, line {number}: not a row of numbers") from None
        if not all(np.isfinite(values)):
            raise SurfaceError(f"{source.name}, line {number}: a number is not finite")
        rows.append(values)
        if len(rows) * max(len(r) for r in rows) > MAX_SAMPLES:
            raise SurfaceError(f"{source.name} holds more than {MAX_SAMPLES} numbers")
    if not rows:
        raise SurfaceError(f"{source.name} holds no numbers")
    out = np.zeros((len(rows), max(len(r) for r in rows)))
    for k, r in enumerate(rows):
        out[k, :len(r)] = r
    return out


def solid(h: np.ndarray, center: bool) -> tuple:
    """(vertices (V, 3), triangles (T, 3)) of OpenSCAD's solid of heights `h`, outward."""
    rows, cols = h.shape
    ox = -(cols - 1) / 2.0 if center else 0.0
    oy = -(rows - 1) / 2.0 if center else 0.0
    floor = min(float(h.min()) - 1.0, 0.0)
    y, x = np.mgrid[0:rows, 0:cols].astype(float)
    corners = np.stack([x + ox, y + oy, h], axis=-1).reshape(-1, 3)
    mid = np.stack([x[:-1, :-1] + 0.5 + ox, y[:-1, :-1] + 0.5 + oy,
                    (h[:-1, :-1] + h[:-1, 1:] + h[1:, :-1] + h[1:, 1:]) / 4], axis=-1)
    ring_ids = np.concatenate([np.arange(cols), np.arange(1, rows) * cols + cols - 1,
                               (rows - 1) * cols + np.arange(cols - 2, -1, -1),
                               np.arange(rows - 2, 0, -1) * cols])
    bottom = corners[ring_ids].copy()
    bottom[:, 2] = floor
    n_c, n_m = len(corners), mid.shape[0] * mid.shape[1]
    centre = [[ox + (cols - 1) / 2.0, oy + (rows - 1) / 2.0, floor]]
    v = np.concatenate([corners, mid.reshape(-1, 3), bottom, centre])
    ids = np.arange(n_c).reshape(rows, cols)
    a, b, c, d = ids[:-1, :-1], ids[:-1, 1:], ids[1:, :-1], ids[1:, 1:]
    m = n_c + np.arange(n_m).reshape(rows - 1, cols - 1)
    top = np.concatenate([np.stack(t, -1).reshape(-1, 3) for t in
                          ((a, b, m), (b, d, m), (d, c, m), (c, a, m))])
    ring = np.arange(len(ring_ids))
    nxt = np.roll(ring, -1)
    low = n_c + n_m
    walls = np.concatenate([np.stack([ring_ids[nxt], ring_ids[ring], low + ring], -1),
                            np.stack([ring_ids[nxt], low + ring, low + nxt], -1)])
    # the flat bottom: a fan about its centre
    fan = np.stack([np.full(len(ring), low + len(ring)), low + nxt, low + ring], -1)
    t = np.concatenate([top, walls, fan]).astype(np.int64)
    p = v[t]
    if np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() < 0:
        t = t[:, ::-1].copy()
    return v, t
