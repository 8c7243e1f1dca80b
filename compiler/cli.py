"""The `gencompile` command: arguments, exit codes and printing; no compiler logic.

Exit codes: 0 success, 2 a problem in the user's input, 1 an internal error (a bug).
"""
from __future__ import annotations

import argparse
import gc
import math
import os
import sys

from . import __version__
from .diagnostics import GenCompileError, source_of
from .limits import Limits

# Every field of Limits, with the help text of its --max-* option.
LIMIT_HELP = {
    "max_instances": "objects after expansion",
    "max_calls": "template and function calls while expanding",
    "max_depth": "nesting of template calls",
    "max_expr_chars": "characters in one expression",
    "max_output_bytes": "bytes of output",
    "max_file_bytes": "bytes of the scene file",
    "max_values": "values written in the scene file",
    "max_alias_values": "values repeated by YAML aliases",
    "max_loop_objects": "objects from generators that expand one instance at a time",
    "max_triangles": "triangles in a mesh output",
    "max_function_depth": "nesting of user function calls",
    "max_string_length": "characters in a string an expression makes",
    "max_list_length": "items in a list an expression makes (range, comprehensions)",
}

COMMANDS = ("compile", "render", "batch", "preview", "schema", "targets")
MAX_IMAGE_SIDE = 32768     # pixels; POV-Ray keeps a whole row set in memory
QUALITIES = ["draft", "normal", "high"]


def _number(kind, low, high=None, low_open=False):
    """An argparse type: a finite int or float in [low, high] (or (low, high])."""
    def parse(text: str):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected {'a whole number' if kind is int else 'a number'}, not '{text}'") \
                from None
        if kind is float and not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"expected a finite number, not '{text}'")
        if (v <= low) if low_open else (v < low):
            raise argparse.ArgumentTypeError(
                f"must be {'greater than' if low_open else 'at least'} {low:g}, not {text}")
        if high is not None and v > high:
            raise argparse.ArgumentTypeError(f"must be at most {high:g}, not {text}")
        return v
    return parse


def _terminal_columns() -> int:
    """shutil.get_terminal_size().columns ($COLUMNS, else the terminal's, else 80), asked
    of os directly: argparse makes a formatter at every add_argument, and importing
    shutil (with its compression modules) for it costs each start a few milliseconds."""
    try:
        columns = int(os.environ["COLUMNS"])
    except (KeyError, ValueError):
        columns = 0
    if columns <= 0:
        try:
            columns = os.get_terminal_size(sys.__stdout__.fileno()).columns
        except (AttributeError, ValueError, OSError):
            columns = 0
    return columns if columns > 0 else 80


class _Help(argparse.HelpFormatter):
    """Help text with each option's default, where it has one worth saying."""

    def __init__(self, prog, indent_increment=2, max_help_position=24, width=None):
        if width is None:                 # as argparse does, without shutil
            width = _terminal_columns() - 2
        super().__init__(prog, indent_increment, max_help_position, width)

    def _get_help_string(self, action):
        text = action.help or ""
        if action.default not in (None, False, [], argparse.SUPPRESS) and \
                "default" not in text and action.option_strings:
            text += " (default: %(default)s)"
        return text


_positive_int = _number(int, 1)
_positive = _number(float, 0, low_open=True)


def _parser(command: str | None = None) -> argparse.ArgumentParser:
    """The command line's parser; with `command`, only that command's options are added
    (every command is still listed): a parser of all of them costs start-up time."""
    def wanted(name):
        return command is None or command == name

    ap = argparse.ArgumentParser(
        prog="gencompile",
        description="Compile generative 3D scenes (YAML) to POV-Ray SDL, glTF, OBJ, STL and "
                    "3MF, and render them with POV-Ray.",
        epilog="With no command, 'compile' is assumed: gencompile scene.yaml --target pov. "
               "Each command's options: gencompile COMMAND --help.",
        formatter_class=_Help)
    ap.add_argument("--version", action="version", version=f"gencompile {__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND")
    fmt = _Help

    def common(p, output=True):
        p.add_argument("scene", help="the scene file (.yaml)")
        if output:
            p.add_argument("-o", "--output", help="output file ('-' for standard output; "
                           "default: next to the scene, with the target's extension)")
        p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                       help="override a param of the scene (repeatable)")
        if output:
            p.add_argument("--strict", action="store_true", help="treat warnings as errors")
        p.add_argument("--include-path", action="append", default=[], metavar="DIR",
                       help="a folder imports may also be read from (repeatable)")
        d = Limits()
        g = p.add_argument_group("limits (a scene hitting one is refused at its line)")
        for field, text in LIMIT_HELP.items():
            g.add_argument("--" + field.replace("_", "-"), type=_positive_int,
                           default=getattr(d, field), help=text)

    def image(p, width, height):
        p.add_argument("--width", type=_number(int, 1, MAX_IMAGE_SIDE), default=width,
                       help="image width in pixels")
        p.add_argument("--height", type=_number(int, 1, MAX_IMAGE_SIDE), default=height,
                       help="image height in pixels")
        p.add_argument("--quality", default="normal", choices=QUALITIES,
                       help="POV-Ray quality and anti-aliasing preset")

    c = sub.add_parser("compile", help="compile a scene for a target (the default command)",
                       formatter_class=fmt)
    if wanted("compile"):
        common(c)
        c.add_argument("-t", "--target",
                       help="output target: pov, glb, gltf, obj, stl, 3mf (default: the "
                            "one -o's extension names, else pov)")
        m = c.add_argument_group("mesh targets")
        m.add_argument("--segments", type=_number(int, 3),
                       help="segments per full circle (overrides --fa/--fs)")
        m.add_argument("--fa", type=_number(float, 0, 180, low_open=True), default=12.0,
                       help="largest angle per segment, degrees")
        m.add_argument("--fs", type=_positive, default=None,
                       help="largest segment length, scene units (default: off)")
        m.add_argument("--fuse-contacts", type=_number(float, 0, 0.1), default=None,
                       metavar="FRACTION",
                       help="grow every member of a union by this fraction of its size (e.g. "
                            "0.01), so parts touching only at an edge or a vertex overlap and "
                            "fuse into one solid a slicer takes without repair (default: "
                            "stl/3mf fuse by 1e-5 or 1e-4 a solid that would not read back "
                            "watertight; 0: never)")
        m.add_argument("--openscad-spheres", action="store_true",
                       help="tessellate spheres as OpenSCAD does (rings at half steps, no "
                            "poles), to compare with OpenSCAD's output at the same $fn")
        m.add_argument("--units", default="mm", choices=["mm", "cm", "m", "in", "ft", "um"],
                       help="what one scene unit is in the 3MF file")
        m.add_argument("--scale", type=_positive, default=1.0, help="scale the mesh output by this")
        m.add_argument("--objects", metavar="NAME,...",
                       help="only these top-level objects (by their name:)")
        m.add_argument("--report", metavar="FILE.json",
                       help="stl/3mf: write the printability report as JSON ('-': standard "
                            "output; it is also printed on standard error)")
        g = c.add_argument_group("glTF animation (glb, gltf)")
        g.add_argument("--animate-frames", type=_number(int, 2, 100000), metavar="N",
                       help="animate the transforms that move with the clock: N keyframes from "
                            "--clock-from to --clock-to, keyframe k at clock_k - clock-from s")
        g.add_argument("--clock-from", type=_number(float, -1e300), default=0.0,
                       help="the clock of the first keyframe")
        g.add_argument("--clock-to", type=_number(float, -1e300), default=1.0,
                       help="the clock of the last keyframe")

    r = sub.add_parser("render", help="compile a scene and render it with POV-Ray",
                       formatter_class=fmt)
    if wanted("render"):
        common(r)
        image(r, 640, 480)
        r.add_argument("--keep-sdl", metavar="FILE", help="also write the SDL that was rendered")
        r.add_argument("--bands", type=_number(int, 1, MAX_IMAGE_SIDE), default=1,
                       help="render as N row bands in parallel and stitch them")
        r.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="render the bands on this Dask cluster (needs gencompile[cluster])")
        an = r.add_argument_group("animation (POV-Ray's clock, frame_number, initial_clock, "
                                  "final_clock)")
        an.add_argument("--frames", type=_number(int, 1, 100000),
                        help="render N numbered frames (OUT01.png ...) in parallel, cached")
        an.add_argument("--clock-from", type=_number(float, -1e300), default=0.0,
                        help="the clock of the first frame")
        an.add_argument("--clock-to", type=_number(float, -1e300), default=1.0,
                        help="the clock of the last frame")
        an.add_argument("--animation", metavar="FILE.gif|FILE.png",
                        help="also assemble the frames into an animated GIF or PNG")
        an.add_argument("--frame-delay", type=_number(int, 1, 60000), default=100, metavar="MS",
                        help="milliseconds per frame in the --animation")
        an.add_argument("--jobs", type=_number(int, 1, 1024),
                        help="frames rendered at once (default: the cores)")

    b = sub.add_parser("batch", help="compile and render many scenes, in parallel, cached",
                       formatter_class=fmt)
    if wanted("batch"):
        b.add_argument("paths", nargs="+", metavar="PATH", help="scene files or folders")
        b.add_argument("--out", required=True, metavar="DIR", help="output folder")
        b.add_argument("--targets", default="pov,png",
                       help="comma list: pov,png,glb,gltf,obj,stl,3mf")
        b.add_argument("--jobs", type=_number(int, 1, 1024),
                       help="local worker processes (default: the cores)")
        image(b, 320, 240)
        b.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                       help="override a param of every scene (repeatable)")
        b.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="run on this Dask cluster (needs gencompile[cluster])")
        b.add_argument("--compare", metavar="REFDIR", help="compare renders with REFDIR/<name>.png")
        b.add_argument("--threshold", type=_number(float, 0), default=40.0,
                       help="PSNR in dB below which a render counts as changed")
        b.add_argument("--update-references", action="store_true",
                       help="with --compare: write the renders into REFDIR")

    v = sub.add_parser("preview", help="serve a page that shows the scene (3D view, render, "
                       "diagnostics) and follows every save of it and of the files it reads",
                       formatter_class=fmt)
    if wanted("preview"):
        common(v, output=False)
        v.add_argument("--host", default="127.0.0.1",
                       help="address to serve on (default 127.0.0.1; anything else lets other "
                       "machines see the scene)")
        v.add_argument("--port", type=_number(int, 0, 65535), default=8000,
                       help="port (default 8000; 0: any free)")
        v.add_argument("--open", action="store_true", help="open the page in the web browser")
        v.add_argument("--width", type=_number(int, 1, MAX_IMAGE_SIDE), default=480,
                       help="width of the render (default 480)")
        v.add_argument("--height", type=_number(int, 1, MAX_IMAGE_SIDE), default=360,
                       help="height of the render (default 360)")

    sub.add_parser("schema", help="print the scene language's JSON Schema", formatter_class=fmt)
    sub.add_parser("targets", help="list the output targets", formatter_class=fmt)
    return ap


def _params(pairs) -> dict:
    out = {}
    for p in pairs:
        if "=" not in p:
            raise GenCompileError(f"--set expects NAME=VALUE, not '{p}'")
        k, v = p.split("=", 1)
        out[k.strip()] = v.strip()
    return out


def _limits(a) -> Limits:
    return Limits(**{field: getattr(a, field) for field in LIMIT_HELP},
                  include_paths=tuple(getattr(a, "include_path", None) or ()))


def _target(given, output, targets) -> str:
    """The compile's target: `given`, else the one whose name is the extension of
    `output` (each target's name is its file extension), else pov. A target given with
    an output named for another target is refused: the file would not be what its name
    says (an STL reader cannot read SDL)."""
    named = None
    if output and output != "-":
        ext = os.path.splitext(output)[1].lower().lstrip(".")
        named = ext if ext in targets else None
    if given is None:
        return named or "pov"
    if named is not None and named != given and given in targets:
        raise GenCompileError(f"-o {output} is a .{named} file name, but --target {given} "
                              f"writes .{given}: give --target {named}, or an -o ending "
                              f"in .{given}")
    return given


def _default_output(scene: str, ext: str) -> str:
    stem, _ = os.path.splitext(scene)
    return stem + ext


def _target_options(a, dest: str) -> dict:
    from gencompile.backends import MESH_TARGETS
    quality = None
    if a.target in MESH_TARGETS:   # imports manifold3d; `--target pov` stays light
        from .mesh_options import quality_from
        quality = quality_from(a.segments, a.fa, a.fs or 0.0, a.fuse_contacts or 0.0,
                               a.openscad_spheres)
    return {"quality": quality, "units": a.units,
            "scale": a.scale, "strict": a.strict, "progress": sys.stderr.isatty(),
            "stem": os.path.splitext(os.path.basename(dest))[0] if dest != "-" else "scene",
            "only": a.objects.split(",") if a.objects else None,
            "report": a.report is not None or a.target in ("stl", "3mf"),
            "fuse_contacts_given": a.fuse_contacts is not None,
            "animate_frames": a.animate_frames, "clock_from": a.clock_from,
            "clock_to": a.clock_to}


def _batch_exit_code(results) -> int:
    """1 when a scene hit a bug in gencompile, else 2 when one failed, else 1 when
    --compare found a change, else 0."""
    if any(r.internal for r in results):
        return 1
    if any(r.status == "failed" for r in results):
        return 2
    return 1 if any(r.changed for r in results) else 0


def _check_destinations(output: str, other: str | None) -> None:
    """Refuse, before any work, an output that is a folder or two outputs on stdout."""
    for path in (output, other):
        if path and path != "-" and os.path.isdir(path):
            raise GenCompileError(f"{path} is a folder: give an output file name")
    if output == "-" and other == "-":
        raise GenCompileError("only one output can go to standard output ('-')")


def _write(path: str, text: str) -> None:
    """A secondary output (report, kept SDL): a file written atomically, or stdout for '-'."""
    if path == "-":
        sys.stdout.write(text)
        return
    from .output import write_atomic
    write_atomic(path, text)


def _print_warnings(warnings) -> None:
    texts: dict = {}
    for w in warnings:
        print(w.format(source_of(w.span, texts)), file=sys.stderr)


def run(argv) -> int:
    """Run the CLI with `argv` (without the program name); returns the exit code."""
    import gencompile
    from gencompile import backends

    argv = list(argv)
    if argv and argv[0] not in COMMANDS and not argv[0].startswith("-"):
        argv.insert(0, "compile")
    if argv in (["-h"], ["--help"]):     # the default command's options belong here too
        parser = _parser()
        parser.print_help()
        compile_help = parser._subparsers._group_actions[0].choices["compile"].format_help()
        print("\nThe default command, compile:\n\n" + compile_help)
        return 0
    a = _parser(argv[0] if argv and argv[0] in COMMANDS else None).parse_args(argv)
    if a.command is None:
        _parser().print_help()
        return 2
    if a.command == "schema":
        from .schema import schema_text
        sys.stdout.write(schema_text())
        return 0
    if a.command == "targets":
        for name in backends.TARGETS:
            m = backends.get(name)
            print(f"{name:6s} {', '.join(m.EXTENSIONS):12s} {m.DESCRIPTION}")
        return 0
    if a.command == "batch":
        from .batch import run_batch, summary
        if a.out == "-":
            raise GenCompileError("batch writes many files: --out is a folder, not '-'")
        results = run_batch(a.paths, a.out, [t.strip() for t in a.targets.split(",") if t.strip()],
                            a.jobs, a.width, a.height, a.quality, _params(a.set), a.scheduler,
                            a.compare, a.threshold, a.update_references)
        for r in results:
            if r.status == "failed":
                print(r.message, file=sys.stderr)
        print(summary(results))
        from .text import visible
        print(f"gallery: {visible(os.path.join(a.out, 'index.html'))}")
        return _batch_exit_code(results)
    limits = _limits(a)
    params = _params(a.set)
    if a.command in ("compile", "render"):
        from .allocator import tune_for
        tune_for(a.scene)
    if a.command == "preview":
        from .preview import serve
        serve(a.scene, params, a.host, a.port, a.open, limits, a.width, a.height)
        return 0
    if a.command == "compile":
        a.target = _target(a.target, a.output, backends.TARGETS)
        if a.target not in backends.TARGETS:
            from .diagnostics import did_you_mean
            raise GenCompileError(f"unknown target '{a.target}'"
                                  f"{did_you_mean(a.target, backends.TARGETS)} "
                                  f"(targets: {', '.join(backends.TARGETS)})")
        dest = a.output or _default_output(a.scene, backends.get(a.target).EXTENSIONS[0])
        _check_destinations(dest, a.report)
        options = _target_options(a, dest)
        if dest == "-":
            result = gencompile.compile_result(a.scene, a.target, params, limits, options)
            out = result.output
            if isinstance(out, dict):
                raise GenCompileError(f"target {a.target} writes several files; give -o FILE")
            if isinstance(out, str):
                sys.stdout.write(out)
            else:
                sys.stdout.buffer.write(out)
        else:
            result = gencompile.compile_to_file(a.scene, dest, a.target, params, limits, options)
        _print_warnings(result.warnings)
        if result.report is not None:
            import json

            from .report import format_report
            print(format_report(result.report), file=sys.stderr)
            if a.report:
                _write(a.report, json.dumps(result.report, indent=2) + "\n")
        return 0
    if a.command == "render":
        from .povray import render_sdl
        from .text import visible
        dest = a.output or _default_output(a.scene, ".png")
        _check_destinations(dest, a.keep_sdl)
        if a.scheduler:
            from .cluster import require_dask
            require_dask()
        if a.bands > a.height:
            raise GenCompileError(f"--bands {a.bands} is more than the image's {a.height} rows")
        if a.frames is None and a.animation:
            raise GenCompileError("--animation needs --frames N")
        if a.frames is not None:
            from .animation import render_frames
            if dest == "-" or a.animation == "-":
                raise GenCompileError("--frames writes many files: give -o FILE.png, not '-'")
            if a.bands > 1 or a.scheduler or a.keep_sdl:
                raise GenCompileError("--frames renders whole frames: it does not take "
                                      "--bands, --scheduler or --keep-sdl")
            names = render_frames(a.scene, dest, a.frames, a.clock_from, a.clock_to, a.width,
                                  a.height, a.quality, params, a.jobs, a.animation,
                                  a.frame_delay, limits)
            print(f"{visible(names[0])} ... {visible(names[-1])}: {len(names)} frames "
                  f"{a.width}x{a.height}" + (f", {visible(a.animation)}" if a.animation else ""),
                  file=sys.stderr)
            return 0
        sdl = gencompile.compile(a.scene, "pov", params, limits)
        if a.keep_sdl:
            _write(a.keep_sdl, sdl)
        target = None if dest == "-" else dest       # None: the PNG's bytes come back
        if a.bands > 1 or a.scheduler:
            import time

            from .images import render_split
            t0 = time.perf_counter()
            got = render_split(sdl, target, a.width, a.height, a.quality, a.bands, a.scheduler)
            ranges, data = got if target is None else (got, None)
            took = f"in {len(ranges)} bands in {time.perf_counter() - t0:.2f} s"
        else:
            res = render_sdl(sdl, target, a.width, a.height, a.quality, keep_sdl=a.keep_sdl)
            data, took = res.data, f"in {res.seconds:.2f} s"
        if target is None:
            sys.stdout.buffer.write(data)
            sys.stdout.flush()
        print(f"{visible(dest)}: {a.width}x{a.height} {took}", file=sys.stderr)
        return 0
    raise AssertionError(a.command)


def main(argv=None) -> None:
    """Entry point of the `gencompile` command."""
    argv = sys.argv[1:] if argv is None else argv
    # Before numpy loads: OpenBLAS's thread pool, started with it, spins for a while on
    # another core; that costs a short run more than its matrices (4x4, 3x3) ever gain.
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    # Before numpy loads: numpy asks for huge pages for its big arrays; with the kernel's
    # usual `defrag = madvise` each first touch then waits for memory compaction, a
    # quarter of a million-object file's CPU time, for arrays that live a second.
    os.environ.setdefault("NUMPY_MADVISE_HUGEPAGE", "0")
    # Start-up makes ~100,000 objects that live to the end (modules, functions, classes,
    # the kind registry) and almost no cycles: at Python's default threshold (700) the
    # collector runs ~80 times over them, about 7 ms of a small scene's compile. Cyclic
    # garbage is still collected, after 100,000 allocations instead of 700.
    gc.set_threshold(100_000, 10, 10)
    try:
        code = run(argv)
    except GenCompileError as e:
        source = e.source_text if e.source_text is not None else source_of(e.span)
        print(e.format(source), file=sys.stderr)
        code = 2
    except KeyboardInterrupt:
        print("gencompile: interrupted", file=sys.stderr)
        code = 130
    except BrokenPipeError:
        code = 0
    except Exception:  # a bug in gencompile, not the user's fault
        print("gencompile: internal error: this is a bug in gencompile, please report it "
              "with the scene and the traceback below", file=sys.stderr)
        import traceback

        traceback.print_exc()
        code = 1
    # The process ends here. The interpreter's shutdown would collect and free every
    # object start-up made (numpy's alone ~15 ms; ~25 ms of fig03's 0.15 s); frozen, they
    # are left to the operating system. atexit handlers and the flushing of files still run.
    gc.freeze()
    sys.exit(code)


if __name__ == "__main__":
    main()
