"""Images: PSNR against references, difference images, and row-band renders stitched."""
from __future__ import annotations

import math
import os

import numpy as np


def load_rgb(path: str) -> np.ndarray:
    from PIL import Image
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


def png_bytes(rgb: np.ndarray) -> bytes:
    import io

    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb, dtype=np.uint8)).save(buf, format="PNG")
    return buf.getvalue()


def save_rgb(path: str, rgb: np.ndarray) -> None:
    from .output import write_atomic
    write_atomic(path, png_bytes(rgb))


def psnr(a: np.ndarray, b: np.ndarray) -> float:
    """Peak signal-to-noise ratio in dB (inf for identical images)."""
    if a.shape != b.shape:
        return 0.0
    mse = float(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2))
    return math.inf if mse == 0 else 10 * math.log10(255 ** 2 / mse)


def compare_to_reference(image: str, reference: str, threshold: float, diff_path: str):
    """(psnr, changed) of `image` against `reference`; writes a difference image when
    they differ. A missing reference counts as changed (psnr 0)."""
    a = load_rgb(image)
    if not os.path.exists(reference):
        return 0.0, True
    try:
        b = load_rgb(reference)
    except (OSError, ValueError):    # not an image (PIL.UnidentifiedImageError is an OSError)
        return 0.0, True
    value = psnr(a, b)
    changed = value < threshold
    if changed and a.shape == b.shape:
        d = np.abs(a.astype(np.int16) - b.astype(np.int16)).max(axis=2)
        scale = 255.0 / max(int(d.max()), 1)
        heat = np.zeros_like(a)
        heat[..., 0] = np.clip(d * scale, 0, 255)
        heat[..., 1] = (a.mean(axis=2) * 0.3).astype(np.uint8)
        save_rgb(diff_path, heat)
    return value, changed


def bands(height: int, count: int) -> list:
    """(start_row, end_row), 1-based inclusive as POV-Ray's +SR/+ER, covering the image."""
    count = max(1, min(count, height))
    edges = np.linspace(0, height, count + 1).round().astype(int)
    return [(int(edges[k]) + 1, int(edges[k + 1])) for k in range(count)]


def render_band(sdl: str, width: int, height: int, quality: str, start: int, end: int) -> bytes:
    """Render rows start..end of the full image; returns the PNG bytes (other rows black)."""
    from .povray import render_sdl
    return render_sdl(sdl, None, width, height, quality,
                      extra_args=(f"+SR{start}", f"+ER{end}")).data


def stitch(pngs: list, ranges: list) -> np.ndarray:
    """The rows of each band image, put together into one image."""
    import io

    from PIL import Image
    out = None
    for data, (start, end) in zip(pngs, ranges):
        with Image.open(io.BytesIO(data)) as im:
            rgb = np.asarray(im.convert("RGB"))
        if out is None:
            out = np.zeros_like(rgb)
        out[start - 1:end] = rgb[start - 1:end]
    return out


def render_split(sdl: str, output: str | None, width: int, height: int, quality: str, count: int,
                 scheduler: str | None = None, jobs: int | None = None) -> list:
    """One image rendered as `count` row bands in parallel (local processes or Dask
    workers) and stitched; the same pixels as an unsplit render (jitter is always off;
    use quality draft or high, whose anti-aliasing does not look across band edges).
    Returns the bands' row ranges; with `output` None, (ranges, the PNG's bytes)."""
    ranges = bands(height, count)
    args = [(sdl, width, height, quality, s, e) for s, e in ranges]
    if scheduler:
        from .cluster import client as dask_client
        with dask_client(scheduler) as client:
            futures = [client.submit(render_band, *a, pure=False) for a in args]
            pngs = client.gather(futures)
    else:
        from concurrent.futures import ProcessPoolExecutor
        from .povray import _load_prctl, die_with_parent
        _load_prctl()
        with ProcessPoolExecutor(max_workers=jobs or os.cpu_count() or 1,
                                 initializer=die_with_parent) as pool:
            pngs = list(pool.map(render_band, *zip(*args)))
    if output is None:
        return ranges, png_bytes(stitch(pngs, ranges))
    save_rgb(output, stitch(pngs, ranges))
    return ranges
