"""gencompile: a compiler for generative 3D scenes.

The public API::

    import gencompile
    scene = gencompile.build("scene.yaml", params={"fx": "3"})   # load, validate, expand
    sdl = gencompile.compile("scene.yaml", target="pov")          # -> SDL text
    gencompile.compile_to_file("scene.yaml", "scene.pov")
    gencompile.render("scene.yaml", "scene.png", width=640, height=480)

User errors raise gencompile.GenCompileError (with .span: file, line, column, path).
"""
from __future__ import annotations

__version__ = "0.1.0"

from .diagnostics import GenCompileError, Span
from .limits import Limits


def load(path: str, limits: Limits = Limits()):
    """Read a scene file into a Document (data plus source positions).

    Its `sources` (gencompile.sources.Sources) reads every other file the scene uses.
    """
    from .sources import Sources

    return Sources(path, limits).scene()


def load_string(text: str, file: str = "<string>"):
    """Parse scene text into a Document."""
    from .loader import load_text

    return load_text(text, file)


def build(source, params: dict | None = None, limits: Limits = Limits()):
    """Load (a path or a Document), validate and expand a scene into the IR."""
    from .expand import expand
    from .loader import Document
    from .schema import validate

    doc = source if isinstance(source, Document) else load(source, limits)
    validate(doc)
    return expand(doc, params, limits)


def compile_result(source, target: str = "pov", params: dict | None = None,
                   limits: Limits = Limits(), options: dict | None = None):
    """Compile a scene (path or Document) for `target` -> gencompile.result.Result.

    Its `output` is text (pov), bytes (glb, gltf, stl, 3mf) or a dict of file name to
    bytes (obj); `warnings` the warnings found; `report` the printability report (stl,
    3mf with option report). `options` for mesh targets: quality
    (gencompile.mesh.Quality), units, scale, strict, progress, only, report; for glb
    and gltf also animate_frames, clock_from, clock_to. `options` is only read.
    """
    from . import backends

    if target not in backends.TARGETS:
        from .diagnostics import did_you_mean
        raise GenCompileError(f"unknown target '{target}'{did_you_mean(target, backends.TARGETS)}"
                              f" (targets: {', '.join(backends.TARGETS)})")
    from .loader import Document

    doc = source if isinstance(source, Document) else load(source, limits)
    if not getattr(doc, "literal_lists", None):
        return _compile_document(doc, target, params, limits, options)
    from .literal_text import collector_frozen
    with collector_frozen():
        return _compile_document(doc, target, params, limits, options)


def _compile_document(doc, target: str, params: dict | None, limits: Limits, options):
    from . import backends
    from .result import Result

    options = dict(options or {})
    if options.get("animate_frames"):   # glTF: an animation of what moves with the clock
        if target not in ("glb", "gltf"):
            raise GenCompileError("--animate-frames is for the glb and gltf targets")
        from .animation import keyframe_scenes
        options["keyframes"] = keyframe_scenes(
            doc, params, limits, options["animate_frames"], options.get("clock_from", 0.0),
            options.get("clock_to", 1.0), build)
        scene = options["keyframes"][0][1]
    else:
        scene = build(doc, params, limits)
    options.setdefault("max_output_bytes", limits.max_output_bytes)
    options.setdefault("max_triangles", limits.max_triangles)
    result = Result(strict=bool(options.get("strict")))
    out = backends.emit(target, scene, options, result)
    size = sum(map(len, out.values())) if isinstance(out, dict) else len(out)
    if size > limits.max_output_bytes:
        from .diagnostics import LimitError
        raise LimitError(f"the output would be {size} bytes, more than the limit of "
                         f"{limits.max_output_bytes} (raise it with --max-output-bytes)")
    result.output = out
    result.sources = doc.sources
    return result


def compile(source, target: str = "pov", params: dict | None = None,
            limits: Limits = Limits(), options: dict | None = None):
    """Compile a scene (path or Document) for `target`: the output of compile_result."""
    return compile_result(source, target, params, limits, options).output


def compile_to_file(source, output: str, target: str = "pov", params: dict | None = None,
                    limits: Limits = Limits(), options: dict | None = None):
    """Compile and write `output` atomically (nothing is written when compiling fails).

    A multi-file target (obj: .obj and .mtl) writes its files beside `output`. Returns
    the Result (its warnings and report).
    """
    import os

    from .output import write_atomic

    options = dict(options or {})
    options.setdefault("stem", os.path.splitext(os.path.basename(output))[0])
    result = compile_result(source, target, params, limits, options)
    out = result.output
    if isinstance(out, dict):
        folder = os.path.dirname(output)
        for name, data in out.items():
            write_atomic(os.path.join(folder, name), data)
    else:
        write_atomic(output, out)
    return result


def render(source, output: str, width: int = 320, height: int = 240, quality: str = "normal",
           params: dict | None = None, limits: Limits = Limits()):
    """Compile a scene to SDL and render it with POV-Ray into the PNG `output`."""
    from .povray import render_sdl

    return render_sdl(compile(source, "pov", params, limits), output, width, height, quality)


__all__ = ["GenCompileError", "Limits", "Span", "build", "compile", "compile_result",
           "compile_to_file",
           "load", "load_string", "render", "__version__"]
