"""Lists and mappings in expressions: items `a[i]` (also per instance, with a batched
index), slices `a[i:j]`, fields `m.name`, list comprehensions and `each`, and the list
functions len, sum, lookup, range, concat, search, rands, norm, cross, min and max.

A 3-vector is indexed like a list of its three components. Picking items per instance
stacks them (numbers and vectors into one array; mappings and lists field by field), so
`points[i]` over a generator's `i` is one numpy gather, not a loop.
"""
from __future__ import annotations

import numpy as np

from collections import ChainMap

from .diagnostics import ExpressionError, did_you_mean
from .expr_tree import Each, Field, Index
from .values import Value, kind_name, lst, mapping, num, string


def items_of(ev, v: Value, node) -> tuple:
    """The items of a list, the components of a vector or the characters of a string; an
    error for anything else."""
    if v.kind == "list":
        return v.a
    if v.kind == "vector3":
        return tuple(num(v.a[..., j]) for j in range(3))
    if v.kind == "string":
        if v.batched:
            raise ev.err("the characters of a string that differs per instance of a "
                         "generator cannot be taken apart", node)
        return tuple(string(c) for c in v.a[()])
    raise ev.err(f"only lists, vectors and strings have items, not {kind_name(v)}", node)


def _whole(ev, v: Value, node, what="an index") -> np.ndarray:
    if v.kind != "number":
        raise ev.err(f"{what} is a number, not {kind_name(v)}", node)
    if np.any(v.a != np.round(v.a)):
        raise ev.err(f"{what} is a whole number", node)
    return v.a.astype(np.int64)


def postfix(ev, n) -> Value:
    """The value of `a[i]`, `a[i:j]` or `m.name` (nodes of gencompile.expr)."""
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
    if base.kind == "string":
        return string(base.a[()][lo:hi])
    return lst(items[lo:hi])


class PerMember(ExpressionError):
    """A value per instance that does not stack (lists of different lengths, a search per
    instance): the expander then evaluates the batch member by member."""


def per_member(ev, msg, node) -> PerMember:
    """The error to raise for such a value (outside a generator it is reported)."""
    e = PerMember(msg, ev.span.at_column(node.pos) if ev.span is not None else None)
    e.offset = node.pos
    return e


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
            raise per_member(ev, "picking mappings per instance needs the same fields in each",
                             node)
        return mapping({key: pick(ev, [v.a[key] for v in items], idx, node) for key in keys})
    if kind == "list":
        size = len(items[0].a)
        if any(len(v.a) != size for v in items):
            raise per_member(ev, "picking lists per instance needs lists of one length", node)
        return lst(pick(ev, [v.a[j] for v in items], idx, node) for j in range(size))
    if kind not in ("number", "vector3", "vector2", "string"):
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
    if v.kind == "string":
        return num(np.vectorize(len, otypes=[float])(v.a))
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


# ----------------------------------------------------------------- making lists

def bracket(ev, items: list) -> Value:
    """A bracket's value from its items: three numbers make a vector, anything else a list."""
    if len(items) == 3 and all(i.kind == "number" for i in items):
        return Value(True, np.stack(np.broadcast_arrays(*[i.a for i in items]), axis=-1))
    return lst(items)


def spliced(ev, nodes) -> list:
    """The items of a bracket, with `each` items' own items spliced in."""
    out = []
    for node in nodes:
        if isinstance(node, Each):
            out.extend(items_of(ev, ev._eval(node.arg), node.arg))
        else:
            out.append(ev._eval(node))
        _check_length(ev, len(out), node)
    return out


def _check_length(ev, k, node):
    if k > ev.max_list:
        raise ev.err(f"this list has more than {ev.max_list} items (raise the limit with "
                     "--max-list-length)", node)


def spend(ev, k: int, node):
    """Count k list items or loop steps against the expression's budget: however the
    loops nest (and through user functions), one expression makes at most
    --max-list-length of them."""
    ev.budget[0] -= k
    if ev.budget[0] < 0:
        raise ev.err(f"this expression makes more than {ev.max_list} list items and "
                     "comprehension steps (raise the limit with --max-list-length)", node)


def _with(names, new: dict):
    """`names` with `new` on top (a loop variable, a let name), without copying them."""
    if hasattr(names, "local") and hasattr(names, "base"):   # expand.values.Scope
        return type(names)(names.base, {**names.local, **new})
    return ChainMap(new, names)


def comprehension(ev, n) -> Value:
    """[body for x in list if cond let y = e ...]: the clauses nest left to right."""
    out = []

    def run(sub, k):
        if k == len(n.clauses):
            v = sub._eval(n.body.arg if isinstance(n.body, Each) else n.body)
            if isinstance(n.body, Each):
                out.extend(items_of(sub, v, n.body.arg))
            else:
                out.append(v)
            _check_length(ev, len(out), n)
            return
        clause = n.clauses[k]
        if clause[0] == "for":
            _, name, expr, _pos = clause
            for item in items_of(sub, sub._eval(expr), expr):
                spend(ev, 1, n)
                run(sub.sub(_with(sub.names, {name: item})), k + 1)
        elif clause[0] == "if":
            c = sub._eval(clause[1])
            if c.kind == "string" and not c.batched:
                keep = len(c.a[()]) > 0
            elif c.kind == "number" and not c.batched:
                keep = bool(c.a != 0)
            else:
                raise ev.err("a comprehension's 'if' needs a number (or a string) that is "
                             "the same for every instance, not " + (
                                 "one that differs per instance" if c.batched
                                 else kind_name(c)), clause[1])
            if keep:
                run(sub, k + 1)
        else:
            _, name, expr, _pos = clause
            run(sub.sub(_with(sub.names, {name: sub._eval(expr)})), k + 1)

    run(ev, 0)
    return bracket(ev, out)


def _range(ev, n, args):
    """range(from, to[, step]): from, from + step, ... up to `to` included, as repeat's
    {from, to, step} counts (POV-Ray's #while (v <= to))."""
    for a, node in zip(args, n.args):
        if a.batched:
            raise ev.err("range()'s bounds cannot differ per instance of a generator", node)
    start, stop = float(args[0].a), float(args[1].a)
    step = float(args[2].a) if len(args) > 2 else 1.0
    if step == 0:
        raise ev.err("range()'s step cannot be 0", n.args[2])
    q = (stop - start) / step
    count = 0 if q < -1e-9 else int(np.floor(q + 1e-9 * max(1.0, abs(q)))) + 1
    _check_length(ev, count, n)
    spend(ev, count, n)
    return lst(num(start + i * step) for i in range(count))


def concat(ev, n, args):
    """OpenSCAD's concat(a, b, ...): the items of each list (a vector's components), and
    any other value as one item."""
    out = []
    for a in args:
        if a.kind in ("list", "vector3"):
            out.extend(items_of(ev, a, n))
        else:
            out.append(a)
        _check_length(ev, len(out), n)
    spend(ev, len(out), n)
    return bracket(ev, out)


def arithmetic(ev, n, a: Value, b: Value, op=None, shown=None) -> Value:
    """OpenSCAD's vector arithmetic on lists of numbers (a 2D point [x, y] is one): `+` and
    `-` item by item between lists of one length, `*` and `/` by a number, as a 3-vector
    does. (A list times a list, OpenSCAD's dot product, is vdot's job here.)"""
    op = op or n.op

    def numbers(v):
        if v.kind == "list" and not all(i.kind == "number" for i in v.a):
            raise ev.err(f"'{shown or op}' on a list needs a list of numbers (a point), not "
                         "a list of other things", n)
        return v.a if v.kind == "list" else None
    pa, pb = numbers(a), numbers(b)
    if pa is not None and pb is not None:
        if op not in ("+", "-"):
            raise ev.err(f"'{op}' between two lists is not defined (vdot() is the dot "
                         "product of vectors)", n)
        if len(pa) != len(pb):
            raise ev.err(f"cannot {'add' if op == '+' else 'subtract'} lists of {len(pa)} "
                         f"and {len(pb)} numbers", n)
        pairs = list(zip(pa, pb))
    else:
        other = b if pa is not None else a
        if other.kind != "number":
            raise ev.err(f"'{op}' between a list and {kind_name(other)}: a list of numbers "
                         "adds a list of as many, and multiplies or divides by a number", n)
        if op in ("+", "-"):
            raise ev.err(f"cannot {'add' if op == '+' else 'subtract'} a number and a list",
                         n)
        if op == "/" and pa is None:
            raise ev.err("cannot divide a number by a list", n)
        if op == "/" and np.any(b.a == 0):
            raise ev.err("division by zero", n)
        pairs = [(i, b) for i in pa] if pa is not None else [(a, i) for i in pb]
    f = {"+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide}[op]
    out = []
    for x, y in pairs:
        with np.errstate(all="ignore"):
            r = f(x.a, y.a)
        if not np.all(np.isfinite(r)):
            raise ev.err("the result is not a finite number (it overflows)", n)
        out.append(num(r))
    return lst(out)


def _min_max(ev, n, args):
    """min/max of numbers (per instance), or of one list of numbers (OpenSCAD's)."""
    if len(args) == 1:
        if args[0].kind not in ("list", "vector3"):
            raise ev.err(f"{n.fn}() of one value needs a list of numbers, not "
                         f"{kind_name(args[0])}", n.args[0])
        args = list(items_of(ev, args[0], n.args[0]))
        nodes = [n.args[0]] * len(args)
        if not args:
            raise ev.err(f"{n.fn}() of an empty list", n.args[0])
    else:
        nodes = n.args
    for a, node in zip(args, nodes):
        if a.kind != "number":
            raise ev.err(f"{n.fn}() needs numbers, not {kind_name(a)}", node)
    r = args[0].a
    for a in args[1:]:
        r = np.minimum(r, a.a) if n.fn == "min" else np.maximum(r, a.a)
    return num(r)


def _numbers(ev, v: Value, node, fn: str, sizes=None) -> np.ndarray:
    """A vector, or a list of numbers, as an array (..., k)."""
    if v.kind == "vector3":
        a = v.a
    elif v.kind == "list" and all(i.kind == "number" for i in v.a) and v.a:
        a = np.stack(np.broadcast_arrays(*[i.a for i in v.a]), axis=-1)
    else:
        raise ev.err(f"{fn}() needs a vector or a list of numbers, not {kind_name(v)}", node)
    if sizes and a.shape[-1] not in sizes:
        raise ev.err(f"{fn}() needs {' or '.join(map(str, sizes))} numbers, not "
                     f"{a.shape[-1]}", node)
    return a


def _norm(ev, n, args):
    return num(np.linalg.norm(_numbers(ev, args[0], n.args[0], "norm"), axis=-1))


def _cross(ev, n, args):
    """OpenSCAD's cross: of two 3-vectors a vector, of two 2D vectors a number."""
    a, b = (_numbers(ev, v, node, "cross", (2, 3)) for v, node in zip(args, n.args))
    if a.shape[-1] != b.shape[-1]:
        raise ev.err("cross() needs two vectors of one size", n)
    a, b = np.broadcast_arrays(a, b)
    if a.shape[-1] == 2:
        return num(a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0])
    return Value(True, np.cross(a, b))


def list_functions(Function) -> list:
    """The list functions, as entries of the builtins table."""
    from .search import rands, search
    return [Function("len", 1, 1, "values", _len),
            Function("sum", 1, 1, "values", _sum),
            Function("lookup", 2, 2, "values", _lookup),
            Function("range", 2, 3, "number", _range),
            Function("search", 2, 4, "values", search),
            Function("rands", 3, 4, "number", rands),
            Function("norm", 1, 1, "values", _norm),
            Function("cross", 2, 2, "values", _cross),
            Function("min", 1, 64, "values", _min_max),
            Function("max", 1, 64, "values", _min_max)]
