"""Generators (`repeat`) and batches: one expansion over arrays of all the values.

A batch (a generator, or a union's sibling calls of one template) expands its body once
with every value carrying a leading axis of the batch size `env.n`. The result is a
list of Parts: a node with `count` instances and `origin`, the index of the batch member
each instance came from (None: instance i is member i). A scalar object is a batch of
one with unbatched values (`env.n` None, parts with origin None). A body that cannot go
over arrays (a non-union CSG over parts of other sizes, a per-instance value where one
value is needed) raises NeedsLoop, and the batch is expanded member by member instead:
the only other path.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import ir
from ..diagnostics import ExpandError, LimitError
from ..expr import CONSTANTS, Value
from ..lists import pick
from ..values import kind_name, take
from .values import Env, NeedsLoop, Scope

# Every backend walks the CSG tree recursively: deeper trees would exhaust the stack.
MAX_CSG_NESTING = 100
# What one object costs when a generator expands member by member (measured).
LOOP_BYTES, LOOP_SECONDS = 2000, 100e-6


class Part:
    __slots__ = ("node", "count", "origin")

    def __init__(self, node, count, origin):
        self.node, self.count, self.origin = node, count, origin


def range_count(start, stop, step):
    """How many values POV-Ray's `#while (v <= stop)` loop gives, without float drift."""
    with np.errstate(all="ignore"):
        q = (stop - start) / step
    q = np.where(np.isfinite(q), q, -1)
    return np.where(q < -1e-9, 0, np.floor(q + 1e-9 * np.maximum(1.0, np.abs(q))) + 1)


def gather(a, idx, base_ndim):
    a = np.asarray(a)
    return a if idx is None or a.ndim == base_ndim else a[idx]


def gather_env(env: Env, idx) -> Env:
    local = {k: take(v, idx) for k, v in env.names.local.items()}
    return Env(Scope(env.names.base, local), len(idx), env.depth)


def gather_material(m: ir.Material, idx) -> ir.Material:
    if idx is not None and m.finish is not None:
        f = m.finish
        fields = {k: getattr(f, k)[idx] for k in ir.Finish.FIELDS if np.ndim(getattr(f, k)) == 1}
        if fields:
            m = replace(m, finish=replace(f, **fields))
    p = m.pigment
    if idx is None or p is None:
        return m
    color = p.color
    if color is not None and np.ndim(color.rgb) == 2:
        color = replace(color, rgb=color.rgb[idx])
    cmap = [(pos, replace(c, rgb=c.rgb[idx]) if np.ndim(c.rgb) == 2 else c)
            for pos, c in p.color_map]
    return replace(m, pigment=replace(p, color=color, color_map=cmap))


def reindexed(parts, origin) -> list:
    """Parts of a sub-batch whose member j is member origin[j] of the enclosing batch."""
    return [Part(p.node, p.count, origin if p.origin is None else origin[p.origin])
            for p in parts]


class Generators:
    """Batches and `repeat` (mixed into the Expander)."""

    def batch(self, env: Env, vectorised, per_member) -> list:
        """Parts of a batch: inside a batch, `vectorised()` directly; at scalar level,
        its parts as InstanceSets, or `per_member()`'s nodes if it needs a loop."""
        if env.n is not None:
            return vectorised()
        nodes = None
        if self.vectorise:
            saved = (self.instances, self.calls)
            try:
                nodes = [ir.InstanceSet(span=p.node.span, count=p.count, template=p.node)
                         for p in vectorised()]
            except NeedsLoop:
                self.instances, self.calls = saved
        if nodes is None:
            nodes = per_member()
        return [Part(n, None, None) for n in nodes]

    def generator(self, d, path, env) -> list:
        return self.batch(env, lambda: self._repeat(d, path, env),
                          lambda: self._repeat_each(d, path, env))

    def _loops(self, d, path, env):
        """A generator's combined values: (count, origin in env's batch, loop columns)."""
        rpath = path + ("repeat",)
        m = env.n or 1
        origin = np.arange(m)
        cols: dict = {}
        for var, spec in d["repeat"].items():
            vpath = rpath + (var,)
            if var in CONSTANTS:
                raise ExpandError(f"'{var}' is a built-in name; pick another loop variable",
                                  self.span(vpath, key=True))
            sub = gather_env(env, origin) if env.n else Env(env.names.copy(), m, env.depth)
            sub.names.update(cols)
            if isinstance(spec, (list, str)):
                items = self._items(spec, vpath, sub)
                counts = np.full(m, len(items))
                self._check_total(counts, vpath)
                idx = np.repeat(np.arange(m), counts)
                new = self._pick(items, idx, np.tile(np.arange(len(items)), m), vpath)
            else:
                start = np.broadcast_to(self.number(spec["from"], vpath + ("from",), sub), (m,))
                stop = np.broadcast_to(self.number(spec["to"], vpath + ("to",), sub), (m,))
                if "count" in spec and "step" in spec:
                    raise ExpandError("a range has a step or a count, not both", self.span(vpath))
                if "count" in spec:
                    cnt = np.broadcast_to(self.number(spec["count"], vpath + ("count",), sub), (m,))
                    if np.any(cnt < 1) or np.any(cnt != np.round(cnt)):
                        raise ExpandError("a range's count is a whole number >= 1",
                                          self.span(vpath + ("count",)))
                    self._check_total(cnt, vpath)
                    with np.errstate(all="ignore"):
                        step = np.where(cnt > 1, (stop - start) / np.maximum(cnt - 1, 1), 0.0)
                    counts = cnt.astype(np.int64)
                else:
                    step = np.broadcast_to(self.number(spec.get("step", 1), vpath + ("step",), sub), (m,))
                    if np.any(step == 0):
                        raise ExpandError("a range's step cannot be 0", self.span(vpath + ("step",)))
                    counts_f = range_count(start, stop, step)
                    self._check_total(counts_f, vpath)
                    counts = counts_f.astype(np.int64)
                idx = np.repeat(np.arange(m), counts)
                offsets = np.cumsum(counts) - counts
                local = np.arange(int(counts.sum())) - np.repeat(offsets, counts)
                with np.errstate(all="ignore"):
                    new = start[idx] + local * step[idx]
                if not np.all(np.isfinite(new)):
                    raise ExpandError("this range's values are not finite numbers (they "
                                      "overflow)", self.span(vpath))
                new = Value(False, new)
            cols = {k: take(v, idx) for k, v in cols.items()}
            cols[var] = new
            origin = origin[idx]
            m = len(idx)
        return m, origin, cols

    def _repeat(self, d, path, env) -> list:
        m, origin, cols = self._loops(d, path, env)
        if m == 0:
            return []
        body = {k: v for k, v in d.items() if k != "repeat"}
        sub = gather_env(env, origin) if env.n else Env(env.names.copy(), m, env.depth)
        sub.names.update(cols)
        return reindexed(self.parts(body, path, sub), origin)

    def _items(self, spec, vpath, env) -> list:
        """The values a loop variable takes from a list: a YAML list (numbers, vectors,
        mappings) or an expression giving a list or a vector."""
        if isinstance(spec, list):
            return [self.value(v, vpath + (i,), env, lists=True) for i, v in enumerate(spec)]
        r = self.value(spec, vpath, env, lists=True)
        if r.kind == "list":
            return list(r.a)
        if r.vec:
            return [Value(False, r.a[..., j]) for j in range(3)]
        raise ExpandError(f"a loop runs over a range or a list, and this expression gives "
                          f"{kind_name(r)}", self.span(vpath))

    def _pick(self, items, member, item, vpath) -> Value:
        """Item item[j] of batch member member[j], for every new member j, in one gather."""
        span = self.span(vpath)

        class At:       # lists.pick reports through an evaluator's err()
            @staticmethod
            def err(message, node):
                return ExpandError(message + " (in the items of this loop)", span)
        if not items:
            return Value(False, np.zeros(0))
        return pick(At, [take(v, member) for v in items], item, None)

    def _check_total(self, counts, vpath):
        total = float(np.sum(counts))
        if total + self.instances > self.limits.max_instances:
            raise LimitError(f"this generator makes {total:.0f} values, more than the limit "
                             f"of {self.limits.max_instances} objects (raise it with "
                             "--max-instances)", self.span(vpath))

    def _repeat_each(self, d, path, env) -> list:
        m, _, cols = self._loops(d, path, env)
        body = {k: v for k, v in d.items() if k != "repeat"}
        out = []
        for i in range(m):
            scope = env.names.copy()
            scope.update({k: take(v, i) for k, v in cols.items()})
            nodes = self.node(body, path, env.child(scope))
            if i == 0:
                each = max(1, sum(leaves(n, self._def_sizes) for n in nodes))
                self._check_loop_budget(m, each, path)
            out.extend(nodes)
        return out

    def _check_loop_budget(self, members, each, path):
        """Refuse a generator expanded member by member whose estimated cost (about
        LOOP_BYTES and LOOP_SECONDS per object) passes --max-loop-objects."""
        total = members * each
        if total > self.limits.max_loop_objects:
            raise LimitError(
                f"this generator cannot be evaluated over arrays (a value that must be one "
                f"number differs per instance, or CSG other than a union holds a generator) "
                f"and expands one instance at a time: {total} objects, about "
                f"{total * LOOP_BYTES / 1e9:.1f} GB and {total * LOOP_SECONDS:.0f} s, more "
                f"than the limit of {self.limits.max_loop_objects} (raise it with "
                "--max-loop-objects)", self.span(path + ("repeat",)))


def leaves(n: ir.Node, def_sizes: dict) -> int:
    """How many primitives an IR node stands for, uses of definitions expanded."""
    if isinstance(n, ir.CSG):
        return sum(leaves(c, def_sizes) for c in n.children)
    if isinstance(n, ir.InstanceSet):
        return n.count * leaves(n.template, def_sizes)
    if isinstance(n, ir.Use):
        return def_sizes[n.definition.name][0]
    return 1


def csg_depth(n: ir.Node, def_sizes: dict) -> int:
    """How deeply CSG nodes nest in an IR node, through uses of definitions."""
    if isinstance(n, ir.CSG):
        return 1 + max((csg_depth(c, def_sizes) for c in n.children), default=0)
    if isinstance(n, ir.InstanceSet):
        return csg_depth(n.template, def_sizes)
    if isinstance(n, ir.Use):
        return def_sizes[n.definition.name][1]
    return 0
