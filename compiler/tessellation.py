"""Per-object tessellation: OpenSCAD's $fn, $fa and $fs as `segments`, `fa` and `fs`.

Any object may carry them. Like OpenSCAD's special variables they are inherited: an
object's own values win, the rest come from the objects around it (CSG, a template's
use, a generator, a sweep around its profile), then from the command line. Expansion
ends with `resolved(scene)`, which writes the effective values on every node below one
that sets them (copying a shared definition for each distinct inherited value), so a
backend reads them from the node alone: `gencompile.mesh.Quality.for_node`.

A node's `tessellation` is (segments, fa, fs), each None when not set; segments 0 is
OpenSCAD's `$fn = 0` (use fa and fs). With any of them set, a circle of radius r gets
OpenSCAD's segment count: segments if > 0 (at least 3), else
ceil(max(min(360 / fa, 2 pi r / fs), 5)).
"""
from __future__ import annotations

from dataclasses import fields, replace

from . import ir

KEYS = ("segments", "fa", "fs")
MAX_SEGMENTS = 1024


def problem(key: str, value: float) -> str | None:
    """What is wrong with one option's value (None when it is valid)."""
    if key == "segments":
        if value != round(value) or not (value == 0 or 3 <= value <= MAX_SEGMENTS):
            return (f"segments is a whole number from 3 to {MAX_SEGMENTS}, or 0 for fa and "
                    f"fs (OpenSCAD's $fn), not {value:g}")
    elif key == "fa":
        if not 360 / MAX_SEGMENTS <= value <= 360:
            return (f"fa is an angle from {360 / MAX_SEGMENTS:g} to 360 degrees (OpenSCAD's "
                    f"$fa), not {value:g}")
    elif not value > 0:
        return f"fs is a positive length (OpenSCAD's $fs), not {value:g}"
    return None


def merged(own, outer):
    """`own` (segments, fa, fs), its unset values taken from `outer`."""
    if outer is None:
        return own
    if own is None:
        return outer
    return tuple(o if o is not None else p for o, p in zip(own, outer))


def resolved(scene: ir.Scene) -> ir.Scene:
    """The scene with every node's effective tessellation written on it (see above)."""
    copies: dict = {}          # (definition name, inherited) -> Definition
    used: list = []

    def definition(d: ir.Definition, tess) -> ir.Definition:
        key = (d.name, tess)
        if key not in copies:
            body = node(d.body, tess)
            if tess is None:
                new = d if body is d.body else replace(d, body=body)
            else:
                suffix = "_".join("x" if t is None else f"{t:g}" for t in tess)
                new = replace(d, name=f"{d.name}__{suffix}".replace(".", "p").replace("-", "m"),
                              body=body)
            copies[key] = new
            used.append(new)
        return copies[key]

    def node(n, inherited):
        tess = merged(n.tessellation, inherited)
        changes = {}
        if tess != n.tessellation:
            changes["tessellation"] = tess
        for f in fields(n):
            v = getattr(n, f.name)
            if isinstance(v, ir.Node) and f.name != "span":
                new = node(v, tess)
                if new is not v:
                    changes[f.name] = new
            elif isinstance(v, list) and v and isinstance(v[0], ir.Node):
                new = [node(c, tess) for c in v]
                if any(a is not b for a, b in zip(new, v)):
                    changes[f.name] = new
        if isinstance(n, ir.Use):
            d = definition(n.definition, tess)
            if d is not n.definition:
                changes["definition"] = d
        return replace(n, **changes) if changes else n

    objects = [node(o, None) for o in scene.objects]
    named = {name for name, _ in copies}
    for d in scene.definitions:            # definitions no object uses stay as they are
        if d.name not in named:
            definition(d, None)
    return replace(scene, objects=objects, definitions=used)

