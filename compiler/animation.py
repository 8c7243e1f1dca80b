"""`gencompile render --frames N`: an animation as numbered frames, rendered in parallel
by the batch machinery (its worker pool, its cache and its progress bar), and optionally
assembled into one animated GIF or PNG with Pillow.

Frame k of N (k = 1..N, POV-Ray's numbering) sets POV-Ray's animation names:
`frame_number` k, `initial_clock` and `final_clock` the clock range, and `clock`
initial + (final - initial)*(k - 1)/(N - 1) (the initial clock for one frame).
"""
from __future__ import annotations

import io
import os

from .diagnostics import GenCompileError

ANIMATION_FORMATS = {".gif": "GIF", ".png": "PNG", ".apng": "PNG"}


def clock_values(frames: int, clock_from: float, clock_to: float) -> list:
    """[(frame_number, clock)] for frames 1..N."""
    span = clock_to - clock_from
    return [(k, clock_from + (span * (k - 1) / (frames - 1) if frames > 1 else 0.0))
            for k in range(1, frames + 1)]


def frame_names(output: str, frames: int) -> list:
    """out.png -> [out01.png, ..., out12.png]: the frame number padded to N's width."""
    stem, ext = os.path.splitext(output)
    digits = len(str(frames))
    return [f"{stem}{k:0{digits}d}{ext or '.png'}" for k in range(1, frames + 1)]


def frame_params(params: dict, k: int, clock: float, clock_from: float, clock_to: float) -> dict:
    return dict(params, clock=repr(float(clock)), frame_number=str(k),
                initial_clock=repr(float(clock_from)), final_clock=repr(float(clock_to)))


def keyframe_scenes(doc, params: dict | None, limits, frames: int, clock_from: float,
                    clock_to: float, build) -> list:
    """[(clock, scene)]: the Document built at the clocks of N frames (the glTF
    animation's keyframes, `compile --animate-frames N`)."""
    from .diagnostics import GenCompileError

    if frames < 2 or clock_to == clock_from:
        raise GenCompileError("--animate-frames needs at least 2 keyframes and a "
                              "--clock-to other than --clock-from")
    return [(c, build(doc, frame_params(params or {}, k, c, clock_from, clock_to), limits))
            for k, c in clock_values(frames, clock_from, clock_to)]


def render_frames(scene: str, output: str, frames: int, clock_from: float = 0.0,
                  clock_to: float = 1.0, width: int = 320, height: int = 240,
                  quality: str = "normal", params: dict | None = None, jobs: int | None = None,
                  animation: str | None = None, delay_ms: int = 100, limits=None,
                  progress: bool = True) -> list:
    """Render the frames (cached: unchanged frames are not rendered again); returns their
    paths. With `animation` (a .gif or .png), also the animated image of all frames."""
    import gencompile

    from .batch import Progress, Task, execute, task_key
    from .batch_cache import Cache, FolderLock
    from .loader import read_scene_bytes
    from .output import write_atomic
    from .povray import povray_version

    if animation is not None:
        _animation_format(animation)
    params = dict(params or {})
    times = clock_values(frames, clock_from, clock_to)
    # The scene's errors at its line, before any worker starts or any file is written.
    gencompile.compile(scene, "pov", frame_params(params, 1, times[0][1], clock_from, clock_to),
                       **({"limits": limits} if limits is not None else {}))
    source = read_scene_bytes(scene)
    names = frame_names(output, frames)
    out_dir = os.path.dirname(os.path.abspath(output))
    tasks = [Task(scene, os.path.splitext(os.path.basename(n))[0], "png", out_dir, width,
                  height, quality, frame_params(params, k, c, clock_from, clock_to),
                  source=source, limits=limits) for (k, c), n in zip(times, names)]
    pv = povray_version()
    with FolderLock(out_dir):
        cache = Cache(out_dir)
        todo = []
        for t in tasks:
            t.key = task_key(t, pv)
            if not cache.current(t.output_name, t.key):
                cache.forget(t.output_name)
                todo.append(t)
        failed = []

        def store(task, r):
            if r.status != "ok":
                failed.append(r)
                return
            for rel, data in r.files.items():
                write_atomic(os.path.join(out_dir, rel), data)
            cache.record(task.output_name, task.key, r.files, seconds=r.seconds,
                         name=task.name, target=task.target)

        execute(todo, jobs, None, Progress(len(todo)) if progress and todo else None, store)
        if failed:
            raise GenCompileError(failed[0].message)
    if animation is not None:
        write_atomic(animation, assemble(names, animation, delay_ms))
    return names


def _animation_format(path: str) -> str:
    ext = os.path.splitext(path)[1].lower()
    if ext not in ANIMATION_FORMATS:
        raise GenCompileError(f"--animation {path}: an animation is a .gif or a .png "
                              "(animated PNG) file")
    return ANIMATION_FORMATS[ext]


def assemble(frames: list, path: str, delay_ms: int = 100) -> bytes:
    """The frames (PNG files) as one animated GIF or PNG that loops forever."""
    from PIL import Image

    fmt = _animation_format(path)
    images = [Image.open(f).convert("RGB") for f in frames]
    if fmt == "GIF":     # one adaptive palette per frame, no dithering: the same bytes each run
        images = [im.quantize(256, dither=Image.Dither.NONE) for im in images]
    buf = io.BytesIO()
    images[0].save(buf, format=fmt, save_all=True, append_images=images[1:],
                   duration=delay_ms, loop=0)
    return buf.getvalue()
