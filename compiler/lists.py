"""Lists and mappings in expressions: items `a[i]` (also per instance, with a batched
index), slices `a[i:j]`, fields `m.name`, and the list functions len, sum and lookup.

A 3-vector is indexed like a list of its three components. Picking items per instance
stacks them (numbers and vectors into one array; mappings and lists field by field), so
`points[i]` over a generator's `i` is one numpy gather, not a loop.
"""
from __future__ import annotations

import numpy as np

from .diagnostics import did_you_mean
from .values import Value, kind_name, lst, mapping, num


def items_of(ev, v: Value, node) -> tuple:
    """The items of a list, or the components of a vector; an error for anything else."""
    if v.kind == "list":
        return v.a
    if v.kind == "vector3":
        return tuple(num(v.a[..., j]) for j in range(3))
    raise ev.err(f"only lists and vectors have items, not {kind_name(v)}", node)


def _whole(ev, v: Value, node, what="an index") -> np.ndarray:
    if v.kind != "number":
        raise ev.err(f"{what} is a number, not {kind_name(v)}", node)
    if np.any(v.a != np.round(v.a)):
        raise ev.err(f"{what} is a whole number", node)
    return v.a.astype(np.int64)


def postfix(ev, n) -> Value:
    """The value of `a[i]`, `a[i:j]` or `m.name` (nodes of gencompile.expr)."""
    from .expr import Field, Index

    base = ev._eval(n.base)
    if isinstance(n, Field):
        if base.kind != "mapping":
            raise ev.err(f"attribute access ('.{n.name}') works only on mappings, and this "
                         f"is {kind_name(base)}", n)
        v = base.a.get(n.name)
        if v is None:
            raise ev.err(f"this mapping has no field '{n.name}'{did_you_mean(n.name, base.a)}"
                         f" (its fields: {', '.join(base.a)})", n)
        return v
    items = items_of(ev, base, n)
    k = len(items)
    if isinstance(n, Index):
        idx = _whole(ev, ev._eval(n.index), n.index)
        bad = idx[(idx < 0) | (idx >= k)]
        if bad.size:
            raise ev.err(f"index {int(bad.flat[0])} is out of range (this has {k} item"
                         f"{'s' if k != 1 else ''}: 0 to {k - 1})", n)
        if idx.ndim == 0:
            return items[int(idx)]
        return pick(ev, items, idx, n)
    lo = 0 if n.lo is None else _whole(ev, ev._eval(n.lo), n.lo, "a slice's bound")
    hi = k if n.hi is None else _whole(ev, ev._eval(n.hi), n.hi, "a slice's bound")
    if np.ndim(lo) or np.ndim(hi):
        raise ev.err("a slice's bounds cannot differ per instance of a generator", n)
    lo, hi = int(lo), int(hi)
    if not 0 <= lo <= hi <= k:
        raise ev.err(f"the slice [{lo}:{hi}] is out of range (0 <= from <= to <= {k})", n)
    return lst(items[lo:hi])


def pick(ev, items, idx: np.ndarray, node) -> Value:
    """Item idx[j] for batch member j: one gather over the stacked items."""
    kinds = {v.kind for v in items}
    if len(kinds) != 1:
        raise ev.err("picking items per instance needs items of one kind (numbers, "
                     "vectors, lists or mappings), not a mix", node)
    kind = kinds.pop()
    n = len(idx)
    if kind == "mapping":
        keys = list(items[0].a)
        if any(list(v.a) != keys for v in items):
            raise ev.err("picking mappings per instance needs the same fields in each", node)
        return mapping({key: pick(ev, [v.a[key] for v in items], idx, node) for key in keys})
    if kind == "list":
        size = len(items[0].a)
        if any(len(v.a) != size for v in items):
            raise ev.err("picking lists per instance needs lists of one length", node)
        return lst(pick(ev, [v.a[j] for v in items], idx, node) for j in range(size))
    if kind not in ("number", "vector3", "vector2"):
        raise ev.err(f"cannot pick {kind_name(items[0])} per instance", node)
    if not any(v.batched for v in items):
        return Value(kind, np.stack([v.a for v in items])[idx])
    shape = (n,) + (() if kind == "number" else (items[0].a.shape[-1],))
    stacked = np.stack([np.broadcast_to(v.a, shape) for v in items])
    return Value(kind, stacked[idx, np.arange(n)])


def _len(ev, n, args):
    v = args[0]
    if v.kind == "mapping":
        return num(len(v.a))
    return num(len(items_of(ev, v, n.args[0])))


def _sum(ev, n, args):
    items = items_of(ev, args[0], n.args[0])
    if not items:
        return num(0.0)
    if any(v.kind not in ("number", "vector3") for v in items) or \
            len({v.kind for v in items}) != 1:
        raise ev.err("sum() adds a list of numbers or a list of vectors", n.args[0])
    total = items[0].a
    for v in items[1:]:
        total = total + v.a
    return Value(items[0].kind, np.asarray(total, dtype=float))


def _lookup(ev, n, args):
    """OpenSCAD's lookup(x, [[key, value], ...]): linear between keys, clamped at the ends."""
    x, table = args
    if x.kind != "number":
        raise ev.err(f"lookup() looks up a number, not {kind_name(x)}", n.args[0])
    rows = items_of(ev, table, n.args[1]) if table.kind == "list" else ()
    if not rows or any(r.kind != "list" or len(r.a) != 2 or r.batched
                       or any(c.kind != "number" for c in r.a) for r in rows):
        raise ev.err("lookup() needs a table: a list of [key, value] pairs of numbers",
                     n.args[1])
    keys = np.array([float(r.a[0].a) for r in rows])
    vals = np.array([float(r.a[1].a) for r in rows])
    order = np.argsort(keys, kind="stable")
    return num(np.interp(x.a, keys[order], vals[order]))


def list_functions(Function) -> list:
    """The list functions, as entries of the builtins table."""
    return [Function("len", 1, 1, "values", _len),
            Function("sum", 1, 1, "values", _sum),
            Function("lookup", 2, 2, "values", _lookup)]
