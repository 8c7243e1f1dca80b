"""The `gencompile` command: arguments, exit codes and printing; no compiler logic.

Exit codes: 0 success, 2 a problem in the user's input, 1 an internal error (a bug).
"""
from __future__ import annotations

import argparse
import os
import sys
import traceback

from . import __version__
from .diagnostics import GenCompileError, source_of
from .limits import Limits

COMMANDS = ("compile", "render", "batch", "preview", "schema", "targets")


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="gencompile",
        description="Compile generative 3D scenes (YAML) to POV-Ray SDL and render them.",
        epilog="With no command, 'compile' is assumed: gencompile scene.yaml --target pov")
    ap.add_argument("--version", action="version", version=f"gencompile {__version__}")
    sub = ap.add_subparsers(dest="command", metavar="COMMAND")

    def common(p, output=True):
        p.add_argument("scene", help="the scene file (.yaml)")
        if output:
            p.add_argument("-o", "--output", help="output file ('-' for standard output)")
        p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                       help="override a param of the scene (repeatable)")
        if output:
            p.add_argument("--strict", action="store_true", help="treat warnings as errors")
        d = Limits()
        p.add_argument("--max-instances", type=int, default=d.max_instances)
        p.add_argument("--max-calls", type=int, default=d.max_calls)
        p.add_argument("--max-depth", type=int, default=d.max_depth)
        p.add_argument("--max-expr-chars", type=int, default=d.max_expr_chars)
        p.add_argument("--max-output-bytes", type=int, default=d.max_output_bytes)
        p.add_argument("--max-file-bytes", type=int, default=d.max_file_bytes)

    c = sub.add_parser("compile", help="compile a scene for a target")
    common(c)
    c.add_argument("-t", "--target", default="pov",
                   help="output target: pov (default), glb, gltf, obj, stl, 3mf")
    m = c.add_argument_group("mesh targets")
    m.add_argument("--segments", type=int, help="segments per full circle (overrides --fa/--fs)")
    m.add_argument("--fa", type=float, default=12.0,
                   help="largest angle per segment, degrees (default 12)")
    m.add_argument("--fs", type=float, default=0.0,
                   help="largest segment length, scene units (default: off)")
    m.add_argument("--units", default="mm", choices=["mm", "cm", "m", "in", "ft", "um"],
                   help="what one scene unit is in the 3MF file (default mm)")
    m.add_argument("--scale", type=float, default=1.0, help="scale the mesh output by this")
    m.add_argument("--objects", metavar="NAME,...",
                   help="only these top-level objects (by their name:)")
    m.add_argument("--report", metavar="FILE.json",
                   help="stl/3mf: write the printability report as JSON (also printed)")

    r = sub.add_parser("render", help="compile a scene and render it with POV-Ray")
    common(r)
    r.add_argument("--width", type=int, default=640)
    r.add_argument("--height", type=int, default=480)
    r.add_argument("--quality", default="normal", choices=["draft", "normal", "high"])
    r.add_argument("--keep-sdl", metavar="FILE", help="also write the SDL that was rendered")
    r.add_argument("--bands", type=int, default=1,
                   help="render as N row bands in parallel and stitch them")
    r.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="render the bands on this Dask cluster")

    b = sub.add_parser("batch", help="compile and render many scenes, in parallel, cached")
    b.add_argument("paths", nargs="+", metavar="PATH", help="scene files or folders")
    b.add_argument("--out", required=True, metavar="DIR", help="output folder")
    b.add_argument("--targets", default="pov,png", help="comma list: pov,png,glb,gltf,obj,stl,3mf")
    b.add_argument("--jobs", type=int, help="local worker processes (default: the cores)")
    b.add_argument("--width", type=int, default=320)
    b.add_argument("--height", type=int, default=240)
    b.add_argument("--quality", default="normal", choices=["draft", "normal", "high"])
    b.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    b.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on this Dask cluster")
    b.add_argument("--compare", metavar="REFDIR", help="compare renders with REFDIR/<name>.png")
    b.add_argument("--threshold", type=float, default=40.0, help="PSNR in dB below which a "
                   "render counts as changed (default 40)")
    b.add_argument("--update-references", action="store_true",
                   help="with --compare: write the renders into REFDIR")

    v = sub.add_parser("preview", help="serve a page that shows the scene (3D view, render, "
                       "diagnostics) and follows every save")
    common(v, output=False)
    v.add_argument("--host", default="127.0.0.1",
                   help="address to serve on (default 127.0.0.1; anything else lets other "
                   "machines see the scene)")
    v.add_argument("--port", type=int, default=8000, help="port (default 8000; 0: any free)")
    v.add_argument("--open", action="store_true", help="open the page in the web browser")
    v.add_argument("--width", type=int, default=480, help="width of the render (default 480)")
    v.add_argument("--height", type=int, default=360, help="height of the render (default 360)")

    sub.add_parser("schema", help="print the scene language's JSON Schema")
    sub.add_parser("targets", help="list the output targets")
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
    return Limits(max_instances=a.max_instances, max_calls=a.max_calls, max_depth=a.max_depth,
                  max_expr_chars=a.max_expr_chars,
                  max_output_bytes=a.max_output_bytes, max_file_bytes=a.max_file_bytes)


def _default_output(scene: str, ext: str) -> str:
    stem, _ = os.path.splitext(scene)
    return stem + ext


def _target_options(a, dest: str) -> dict:
    from gencompile.backends import MESH_TARGETS
    quality = None
    if a.target in MESH_TARGETS:   # imports manifold3d; `--target pov` stays light
        from .mesh_options import quality_from
        quality = quality_from(a.segments, a.fa, a.fs)
    return {"quality": quality, "units": a.units,
            "scale": a.scale, "strict": a.strict, "progress": sys.stderr.isatty(),
            "stem": os.path.splitext(os.path.basename(dest))[0] if dest != "-" else "scene",
            "only": a.objects.split(",") if a.objects else None,
            "report": a.report is not None or a.target in ("stl", "3mf"),
            "warnings": []}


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
    a = _parser().parse_args(argv)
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
        results = run_batch(a.paths, a.out, [t.strip() for t in a.targets.split(",") if t.strip()],
                            a.jobs, a.width, a.height, a.quality, _params(a.set), a.scheduler,
                            a.compare, a.threshold, a.update_references)
        for r in results:
            if r.status == "failed":
                print(r.message, file=sys.stderr)
        print(summary(results))
        print(f"gallery: {os.path.join(a.out, 'index.html')}")
        failed = any(r.status == "failed" for r in results)
        return 2 if failed else (1 if any(r.changed for r in results) else 0)
    limits = _limits(a)
    params = _params(a.set)
    if a.command == "preview":
        from .preview import serve
        serve(a.scene, params, a.host, a.port, a.open, limits, a.width, a.height)
        return 0
    if a.command == "compile":
        if a.target not in backends.TARGETS:
            from .diagnostics import did_you_mean
            raise GenCompileError(f"unknown target '{a.target}'"
                                  f"{did_you_mean(a.target, backends.TARGETS)} "
                                  f"(targets: {', '.join(backends.TARGETS)})")
        dest = a.output or _default_output(a.scene, backends.get(a.target).EXTENSIONS[0])
        options = _target_options(a, dest)
        if dest == "-":
            out = gencompile.compile(a.scene, a.target, params, limits, options)
            if isinstance(out, dict):
                raise GenCompileError(f"target {a.target} writes several files; give -o FILE")
            if isinstance(out, str):
                sys.stdout.write(out)
            else:
                sys.stdout.buffer.write(out)
        else:
            gencompile.compile_to_file(a.scene, dest, a.target, params, limits, options)
        _print_warnings(options.get("warnings", []))
        if options.get("report_data") is not None:
            import json

            from .output import write_atomic
            from .report import format_report
            print(format_report(options["report_data"]), file=sys.stderr)
            if a.report:
                write_atomic(a.report, json.dumps(options["report_data"], indent=2) + "\n")
        return 0
    if a.command == "render":
        from .output import write_atomic
        from .povray import render_sdl
        sdl = gencompile.compile(a.scene, "pov", params, limits)
        dest = a.output or _default_output(a.scene, ".png")
        if a.keep_sdl:
            write_atomic(a.keep_sdl, sdl)
        if a.bands > 1 or a.scheduler:
            import time

            from .images import render_split
            t0 = time.perf_counter()
            ranges = render_split(sdl, dest, a.width, a.height, a.quality, max(a.bands, 1),
                                  a.scheduler)
            print(f"{dest}: {a.width}x{a.height} in {len(ranges)} bands in "
                  f"{time.perf_counter() - t0:.2f} s", file=sys.stderr)
            return 0
        res = render_sdl(sdl, dest, a.width, a.height, a.quality, keep_sdl=a.keep_sdl)
        print(f"{dest}: {a.width}x{a.height} in {res.seconds:.2f} s", file=sys.stderr)
        return 0
    raise AssertionError(a.command)


def main(argv=None) -> None:
    """Entry point of the `gencompile` command."""
    argv = sys.argv[1:] if argv is None else argv
    try:
        code = run(argv)
    except GenCompileError as e:
        print(e.format(source_of(e.span)), file=sys.stderr)
        code = 2
    except KeyboardInterrupt:
        print("gencompile: interrupted", file=sys.stderr)
        code = 130
    except BrokenPipeError:
        code = 0
    except Exception:  # a bug in gencompile, not the user's fault
        print("gencompile: internal error: this is a bug in gencompile, please report it "
              "with the scene and the traceback below", file=sys.stderr)
        traceback.print_exc()
        code = 1
    sys.exit(code)


if __name__ == "__main__":
    main()
