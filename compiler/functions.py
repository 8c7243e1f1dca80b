"""The functions expressions may call: a table of Functions (the builtins), which user
functions join (gencompile.expr.evaluate's `functions`)."""
from __future__ import annotations

from typing import Callable

import numpy as np

from .lazy_classes import record
from .values import Value, kind_name, num, take, vec


def _mix64(bits):
    """splitmix64's finaliser over uint64 arrays."""
    with np.errstate(over="ignore"):
        z = bits + np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        return z ^ (z >> np.uint64(31))


def _bits(a):
    return np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)


def _hash01(a, seed=None):
    """A deterministic hash of float values to [0, 1): the language's `rand(k)`, and with
    a seed `rand(k, seed)`, another stream for each seed (the same on every run)."""
    shape = np.broadcast_shapes(np.shape(a), np.shape(seed))
    bits = _bits(np.broadcast_to(a, shape))
    if seed is not None:
        bits = bits ^ _mix64(_bits(np.broadcast_to(seed, shape)) ^ np.uint64(0xD1B54A32D192ED03))
    r = (_mix64(bits) >> np.uint64(11)).astype(np.float64) / float(1 << 53)
    return r.reshape(shape)


def list_functions(Function):
    from .lists import list_functions as table
    return table(Function)


@record(frozen=True)
class Function:
    """A function expressions may call: its arity, what its arguments must be ("number",
    "vector", "any": numbers or vectors, "values": anything, the implementation checks;
    "lazy": `impl(ev, call, None)` evaluates the arguments it needs itself), and
    `impl(ev, call, args) -> Value`.
    The builtins are a table of these; user functions join it (Evaluator `functions`)."""

    name: str
    min_args: int
    max_args: int
    args: str
    impl: Callable


def _elementwise(np_fn):
    def impl(ev, n, args):
        with np.errstate(all="ignore"):
            r = np_fn(*[a.a for a in args])
        if not np.all(np.isfinite(r)):
            raise ev.err(f"{n.fn}() has no finite value here (argument out of its domain)", n)
        return num(r)
    return impl


def _vnormalize(ev, n, args):
    length = np.linalg.norm(args[0].a, axis=-1)
    if np.any(length == 0):
        raise ev.err("vnormalize() of a zero vector", n)
    return vec(args[0].a / length[..., None])


def _if_lazy(ev, n, _):
    """if(c, a, b): only the branch a member takes is evaluated (so a recursive function
    ends at its base case, and 1/x is safe where x == 0 is the other branch)."""
    c = ev._eval(n.args[0])
    if c.kind == "string":      # OpenSCAD's: a string is true unless it is empty
        c = num(np.vectorize(len, otypes=[float])(c.a))
    if c.kind != "number":
        raise ev.err("if() needs a number (or a string) as its condition", n.args[0])
    cond = c.a != 0
    if cond.ndim == 0 or cond.all() or not cond.any():
        taken = bool(cond) if cond.ndim == 0 else bool(cond.all())
        r = ev._eval(n.args[1] if taken else n.args[2])
        if cond.ndim and r.kind in ("number", "vector3", "string") and not r.batched:
            r = Value(r.kind, np.broadcast_to(r.a, cond.shape + r.a.shape).copy())
        return r
    out = None
    for branch, mask in ((n.args[1], cond), (n.args[2], ~cond)):
        idx = np.nonzero(mask)[0]
        r = ev.sub(_members(ev.names, idx))._eval(branch)
        if r.kind not in ("number", "vector3", "string"):
            raise ev.err(f"if() over members that differ picks numbers, vectors or strings, "
                         f"not {kind_name(r)}", branch)
        if out is None:
            out = Value(r.kind, np.empty(cond.shape + ((3,) if r.kind == "vector3" else ()),
                                         dtype=object if r.kind == "string" else float))
        elif r.kind != out.kind:
            raise ev.err("if() needs both branches of the same kind", n)
        out.a[idx] = r.a
    return out


def _members(names, idx):
    """The name table restricted to batch members idx (unbatched values shared)."""
    if hasattr(names, "local") and hasattr(names, "base"):   # expand.values.Scope
        return type(names)(names.base, {k: take(v, idx) for k, v in names.local.items()})
    return {k: take(v, idx) for k, v in names.items()}


def _component(i):
    return lambda ev, n, args: num(args[0].a[..., i])


def _builtins() -> dict:
    table = [Function(name, 1, 1, "number", _elementwise(f)) for name, f in (
        ("sin", np.sin), ("cos", np.cos), ("tan", np.tan), ("asin", np.arcsin),
        ("acos", np.arccos), ("atan", np.arctan), ("sqrt", np.sqrt), ("exp", np.exp),
        ("log", np.log), ("ln", np.log), ("log10", np.log10), ("abs", np.abs),
        # POV-Ray's int() and div() are C's (int) casts: int(-0.5) is 0, not -0
        ("floor", np.floor), ("ceil", np.ceil), ("int", lambda a: np.trunc(a) + 0.0),
        ("round", np.round),
        ("sign", np.sign), ("radians", np.radians), ("degrees", np.degrees),
        ("sinh", np.sinh), ("cosh", np.cosh), ("tanh", np.tanh))]
    table += [Function(name, 2, 2, "number", _elementwise(f)) for name, f in (
        ("atan2", np.arctan2), ("pow", np.power), ("mod", np.fmod),
        ("div", lambda a, b: np.trunc(a / b) + 0.0))]   # POV-Ray's: the whole part of a/b
    table += [
        Function("clamp", 3, 3, "number",
                 lambda ev, n, a: num(np.clip(a[0].a, a[1].a, a[2].a))),
        Function("rand", 1, 2, "number",
                 lambda ev, n, a: num(_hash01(a[0].a, a[1].a if len(a) > 1 else None))),
        Function("if", 3, 3, "lazy", _if_lazy),
        Function("vlength", 1, 1, "vector",
                 lambda ev, n, a: num(np.linalg.norm(a[0].a, axis=-1))),
        Function("vnormalize", 1, 1, "vector", _vnormalize),
        Function("vdot", 2, 2, "vector",
                 lambda ev, n, a: num(np.sum(a[0].a * a[1].a, axis=-1))),
        Function("vcross", 2, 2, "vector",
                 lambda ev, n, a: vec(np.cross(*np.broadcast_arrays(a[0].a, a[1].a)))),
        Function("vx", 1, 1, "vector", _component(0)),
        Function("vy", 1, 1, "vector", _component(1)),
        Function("vz", 1, 1, "vector", _component(2)),
        Function("vec", 3, 3, "any", lambda ev, n, a: ev.vector_of(a, n.args)),
    ]
    table += list_functions(Function)
    from .strings import string_functions
    table += string_functions(Function)
    return {f.name: f for f in table}


BUILTINS = _builtins()

FUNCTION_NAMES = sorted(BUILTINS)
