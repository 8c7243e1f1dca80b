"""Height fields: the grid of heights (from a PNG or a function of x and z) and the
closed solid over it, POV-Ray's conventions: x and z in [0, 1], y the height in [0, 1],
the solid from y = 0 up to the surface."""
from __future__ import annotations

import io

import numpy as np

from .diagnostics import BackendError

MAX_PIXELS = 4096 * 4096


def heights(file, function, resolution, span) -> np.ndarray:
    """(nz, nx) heights in [0, 1]: row k at z = k/(nz-1), column i at x = i/(nx-1), from
    a PNG (a SourceFile) or a function of x and z at resolution x resolution points."""
    if file is not None:
        return image_heights(file, span)
    n = int(resolution)
    x, z = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n))
    h = function.values(np.column_stack([x.ravel(), z.ravel()])).reshape(x.shape)
    if not np.all(np.isfinite(h)):
        raise BackendError("the height_field's function is not finite everywhere on the "
                           "unit square", span)
    return np.clip(h, 0.0, 1.0)


def image_heights(source, span) -> np.ndarray:
    """A grayscale PNG's heights: gray / 255 (8 bits) or / 65535 (16 bits), a palette
    image its index / 255, as POV-Ray reads them; its top row is at z = 1."""
    from PIL import Image

    try:
        with Image.open(io.BytesIO(source.data)) as im:
            if im.width * im.height > MAX_PIXELS:
                raise BackendError(f"{source.name} has {im.width}x{im.height} pixels, more "
                                   f"than a height field takes ({MAX_PIXELS})", span)
            if im.format != "PNG":
                raise BackendError(f"{source.name} is a {im.format} image; a height field "
                                   "is read from a PNG", span)
            mode = im.mode
            a = np.asarray(im)
    except BackendError:
        raise
    except Exception:   # Pillow raises many kinds for a broken file
        raise BackendError(f"{source.name} is not a PNG image", span) from None
    if mode in ("L", "P"):
        h = a.astype(float) / 255.0
    elif mode in ("I;16", "I;16B", "I"):
        h = a.astype(float) / 65535.0
    else:
        raise BackendError(f"{source.name} is a {mode} image; a height field is read from a "
                           "grayscale (8 or 16 bits) or palette PNG", span)
    if h.shape[0] < 2 or h.shape[1] < 2:
        raise BackendError(f"{source.name} is smaller than 2x2 pixels", span)
    return np.clip(h[::-1], 0.0, 1.0)


def solid(h: np.ndarray) -> tuple:
    """(vertices (V, 3), triangles (T, 3)) of the closed solid under heights `h` (nz, nx):
    the surface on top, y = 0 below, walls around; outward (positive volume)."""
    nz, nx = h.shape
    x, z = np.meshgrid(np.linspace(0, 1, nx), np.linspace(0, 1, nz))
    top = np.stack([x, h, z], axis=-1).reshape(-1, 3)
    bottom = np.stack([x, np.zeros_like(h), z], axis=-1).reshape(-1, 3)
    v = np.concatenate([top, bottom])
    ids = np.arange(nz * nx).reshape(nz, nx)
    a, b, c, d = ids[:-1, :-1], ids[:-1, 1:], ids[1:, :-1], ids[1:, 1:]
    up = np.concatenate([np.stack([a, c, b], -1).reshape(-1, 3),
                         np.stack([b, c, d], -1).reshape(-1, 3)])
    down = up[:, ::-1] + nz * nx
    ring = np.concatenate([ids[0, :], ids[1:, -1], ids[-1, -2::-1], ids[-2:0:-1, 0]])
    nxt = np.roll(ring, -1)
    walls = np.concatenate([np.stack([ring, nxt, nxt + nz * nx], -1),
                            np.stack([ring, nxt + nz * nx, ring + nz * nx], -1)])
    t = np.concatenate([up, down, walls]).astype(np.int64)
    p = v[t]
    if np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() < 0:
        t = t[:, ::-1].copy()
    return v, t
