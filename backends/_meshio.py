"""Shared by the mesh backends: options, evaluation with progress, number formatting."""
from __future__ import annotations

import sys

import numpy as np

from gencompile.mesh import Quality, display_parts, print_solids

UNITS = {"mm": "millimeter", "cm": "centimeter", "m": "meter", "in": "inch",
         "ft": "foot", "um": "micron"}


def quality(options: dict) -> Quality:
    return options.get("quality") or Quality()


def progress(options: dict):
    """A progress callback printing to stderr when asked (`progress: True`)."""
    if not options.get("progress"):
        return None

    def show(i, n, label):
        width = 30
        done = int(width * i / n) if n else width
        sys.stderr.write(f"\r  meshing [{'#' * done}{'.' * (width - done)}] {i}/{n} {label:<40}")
        if i == n:
            sys.stderr.write("\n")
        sys.stderr.flush()
    return show


def solids(scene, options):
    ev = print_solids(scene, quality(options), options.get("strict", False), progress(options),
                      options.get("only"))
    options.setdefault("warnings", []).extend(ev.warnings)
    if options.get("report"):
        from gencompile.report import printability
        options["report_data"] = printability(ev.solids, options.get("scale", 1.0),
                                              options.get("min_wall", 0.8),
                                              options.get("units", "mm"))
    return ev.solids


def parts(scene, options):
    ev = display_parts(scene, quality(options), options.get("strict", False), progress(options),
                       options.get("only"))
    options.setdefault("warnings", []).extend(ev.warnings)
    return ev.parts


def rows(fmt: str, table: np.ndarray) -> str:
    """`fmt` once per row of `table`, in one formatting pass per chunk."""
    out = []
    for start in range(0, len(table), 65536):
        part = table[start:start + 65536]
        out.append((fmt * len(part)) % tuple(part.ravel().tolist()))
    return "".join(out)


def material_name(m, index: int) -> str:
    if m is None:
        return "default"
    if m.library and not m.overrides:
        return m.library
    c = m.pigment.color if m.pigment is not None and m.pigment.color is not None else None
    if c is not None and c.name and m.finish is None and m.normal is None:
        return c.name
    return f"material{index}"
