"""Runs of literal objects -> instance sets.

Files that other programs write (point clouds, layouts, converted scenes) hold long runs
of objects that differ only in their numbers: `- sphere: {radius: 1, center: [3, 0, 0]}`
fifty thousand times. A run of such siblings (same kind, same keys in the same order, the
same strings, only numbers differing) is expanded once over arrays, as a generator is:
each number that differs becomes a column. The result is an InstanceSet marked with its
`LiteralRun`, which the SDL writer writes exactly as it writes the members one by one, and
which the lowering pass gives every other backend as the members one by one
(tests/test_literal_runs.py compares the bytes). A run that cannot be expanded over arrays,
or that holds an error, is expanded member by member, so diagnostics are unchanged.
A list the loader built from its text (gencompile.literal_text) comes with each item's
skeleton and numbers: the shapes are then worked out once per skeleton.
"""
from __future__ import annotations

from ..lazy_classes import record

import numpy as np

from .. import ir, kinds
from ..diagnostics import GenCompileError
from .generators import Part
from .values import Column, Env, NeedsLoop

MIN_RUN = 16          # shorter runs gain nothing from arrays
RUN_KEYS = frozenset(("translate", "rotate", "scale", "matrix", "transform", "material",
                      "hollow", "no_shadow"))
_HOLE = object()      # where a number stands in an object's shape


@record(eq=False)
class LiteralRun:
    """Where the members of a literal run stand: items `first`.. of the list at `path`,
    on `lines` (and `columns`) of `file`."""

    file: str
    path: tuple
    first: int
    lines: np.ndarray
    columns: np.ndarray

    def member_path(self, path, i: int):
        """A document path inside the run's first member, moved to member i."""
        k = len(self.path)
        if path is None or tuple(path[:k]) != self.path or len(path) <= k:
            return path
        return self.path + (self.first + i,) + tuple(path[k + 1:])

    def span(self, i: int):
        from ..diagnostics import Span
        return Span(self.file, int(self.lines[i]), int(self.columns[i]),
                    self.path + (self.first + i,))


def _shape(v, numbers: list):
    """A hashable shape of a YAML value, each number replaced by a hole (appended to
    `numbers`); None for what a run cannot hold."""
    t = type(v)
    if t is float or t is int:
        numbers.append(v)
        return _HOLE
    if t is str:
        return v
    if t is list:
        return ("[",) + tuple(_shape(x, numbers) for x in v)
    if t is dict:
        return ("{",) + tuple((k, _shape(x, numbers)) for k, x in v.items())
    if t is bool:
        return ("b", v)
    return ("?", t.__name__, repr(v))


def _signature(d, primitives: frozenset, numbers: list):
    """The shape of object mapping `d` when it may join a run, else None."""
    if type(d) is not dict:
        return None
    kind = None
    for k in d:
        if k in primitives:
            if kind is not None:
                return None
            kind = k
        elif k not in RUN_KEYS:
            return None
    if kind is None:
        return None
    return _shape(d, numbers)


def _template(v, it):
    """The first member's value with each number replaced by its Column or constant."""
    t = type(v)
    if t is float or t is int:
        return next(it)
    if t is list:
        return [_template(x, it) for x in v]
    if t is dict:
        return {k: _template(x, it) for k, x in v.items()}
    return v


def runs(items, defined, known=None) -> list:
    """[(start, stop, numbers)] of the runs of at least MIN_RUN literal siblings in
    `items`; `numbers` is an (members, holes) float array. `known`: the loader's
    literal_text.LiteralList of `items`, when it built them from their text."""
    primitives = frozenset(k.name for k in kinds.KINDS.values()
                           if not k.list_form and k.name not in defined)
    if known is not None:
        return _known_runs(items, primitives, known)
    out, n = [], len(items)
    last, start, rows = None, 0, []
    for i in range(n + 1):
        numbers: list = []
        sig = _signature(items[i], primitives, numbers) if i < n else None
        if sig is not None and sig == last:
            rows.append(numbers)
            continue
        if last is not None and len(rows) >= MIN_RUN:
            try:
                table = np.array(rows, dtype=float)
            except OverflowError:     # an integer beyond float range: its own error
                table = None
            if table is not None and np.all(np.isfinite(table)):
                out.append((start, start + len(rows), table))
        last, start, rows = sig, i, [numbers]
    return out


def _known_runs(items, primitives, known) -> list:
    """`runs` from the loader's skeletons: items of one skeleton have one shape, so each
    skeleton's shape is worked out once, on its first item, and the numbers come from
    the text's number columns."""
    shape_ids: dict = {}
    of_group = np.array([shape_ids.setdefault(_signature(items[int(i)], primitives, []),
                                              len(shape_ids)) for i in known.firsts])
    none = shape_ids.get(None, -1)
    shapes = of_group[known.group]
    n = len(items)
    change = np.flatnonzero(np.diff(shapes)) + 1
    bounds = np.concatenate(([0], change, [n]))
    out = []
    for start, stop in zip(bounds[:-1].tolist(), bounds[1:].tolist()):
        if stop - start < MIN_RUN or shapes[start] == none:
            continue
        a, b = known.offsets[start], known.offsets[stop]
        table = known.numbers[a:b].reshape(stop - start, -1) if b > a else \
            np.zeros((stop - start, 0))
        if np.all(np.isfinite(table)):
            out.append((start, stop, table))
    return out


def _known_list(doc, items):
    for known in getattr(doc, "literal_lists", ()):
        if known.items is items and len(known.group) == len(items):
            return known
    return None


class Runs:
    """Literal runs (mixed into the Expander)."""

    def items_parts(self, items, path, env, expand_one) -> list:
        """Parts of a list of sibling objects at `path`, runs of literal objects as
        instance sets; `expand_one(i)` expands item i alone."""
        found = []
        if self.vectorise and env.n is None:
            found = runs(items, self.defs_src, _known_list(self.doc_of(path), items))
        out, i = [], 0
        for start, stop, table in found:
            while i < start:
                out.extend(expand_one(i))
                i += 1
            out.extend(self._run(items, path, start, stop, table, env, expand_one))
            i = stop
        while i < len(items):
            out.extend(expand_one(i))
            i += 1
        return out

    def _run(self, items, path, start, stop, table, env, expand_one) -> list:
        doc = self.doc_of(path)          # an imported file's path starts with its Document
        rel = tuple(path[1:]) if doc is not self.doc else tuple(path)
        positions = doc.item_positions(rel)
        saved = (self.instances, self.calls)
        if positions is not None:
            first = items[start]
            numbers: list = []
            _shape(first, numbers)
            varies = np.any(table != table[0], axis=0)
            template = _template(first, iter([Column(table[:, j]) if varies[j] else x
                                              for j, x in enumerate(numbers)]))
            try:
                parts = self.parts(template, path + (start,), Env(env.names.copy(),
                                                                  stop - start, env.depth))
                if len(parts) == 1 and parts[0].origin is None:
                    lines, columns = positions
                    run = LiteralRun(doc.file, rel, start, lines[start:stop],
                                     columns[start:stop])
                    node = ir.InstanceSet(span=parts[0].node.span, count=stop - start,
                                          template=parts[0].node, literal=run)
                    return [Part(node, None, None)]
            except (NeedsLoop, GenCompileError):
                pass
            self.instances, self.calls = saved
        return [p for i in range(start, stop) for p in expand_one(i)]
