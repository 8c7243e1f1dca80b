"""The functions expressions may call: a table of Functions (the builtins), which user
functions join (gencompile.expr.evaluate's `functions`)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from .values import Value, num, vec


def _hash01(a):
    """A deterministic hash of float values to [0, 1): the language's seeded `rand`."""
    bits = np.ascontiguousarray(np.asarray(a, dtype=np.float64)).view(np.uint64)
    with np.errstate(over="ignore"):
        z = bits + np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        z = z ^ (z >> np.uint64(31))
    return (z >> np.uint64(11)).astype(np.float64) / float(1 << 53)


@dataclass(frozen=True)
class Function:
    """A function expressions may call: its arity, what its arguments must be ("number",
    "vector", or "any": the implementation checks), and `impl(ev, call, args) -> Value`.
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


def _min_max(ev, n, args):
    r = args[0].a
    for a in args[1:]:
        r = np.minimum(r, a.a) if n.fn == "min" else np.maximum(r, a.a)
    return num(r)


def _vnormalize(ev, n, args):
    length = np.linalg.norm(args[0].a, axis=-1)
    if np.any(length == 0):
        raise ev.err("vnormalize() of a zero vector", n)
    return vec(args[0].a / length[..., None])


def _if(ev, n, args):
    c = args[0]
    if c.vec:
        raise ev.err("if() needs a number as its condition", n.args[0])
    if args[1].vec != args[2].vec:
        raise ev.err("if() needs both branches of the same kind", n)
    cond = c.a != 0
    if args[1].vec:
        cond = cond[..., None] if cond.ndim else cond
    return Value(args[1].vec, np.where(cond, args[1].a, args[2].a))


def _component(i):
    return lambda ev, n, args: num(args[0].a[..., i])


def _builtins() -> dict:
    table = [Function(name, 1, 1, "number", _elementwise(f)) for name, f in (
        ("sin", np.sin), ("cos", np.cos), ("tan", np.tan), ("asin", np.arcsin),
        ("acos", np.arccos), ("atan", np.arctan), ("sqrt", np.sqrt), ("exp", np.exp),
        ("log", np.log), ("ln", np.log), ("log10", np.log10), ("abs", np.abs),
        ("floor", np.floor), ("ceil", np.ceil), ("int", np.trunc), ("round", np.round),
        ("sign", np.sign), ("radians", np.radians), ("degrees", np.degrees),
        ("sinh", np.sinh), ("cosh", np.cosh), ("tanh", np.tanh))]
    table += [Function(name, 2, 2, "number", _elementwise(f)) for name, f in (
        ("atan2", np.arctan2), ("pow", np.power), ("mod", np.fmod))]
    table += [
        Function("min", 2, 64, "number", _min_max),
        Function("max", 2, 64, "number", _min_max),
        Function("clamp", 3, 3, "number",
                 lambda ev, n, a: num(np.clip(a[0].a, a[1].a, a[2].a))),
        Function("rand", 1, 1, "number", lambda ev, n, a: num(_hash01(a[0].a))),
        Function("if", 3, 3, "any", _if),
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
    return {f.name: f for f in table}


BUILTINS = _builtins()

FUNCTION_NAMES = sorted(BUILTINS)
