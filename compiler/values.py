"""Values of the expression language: a tagged type."""
from __future__ import annotations

import numpy as np

# The kinds of value, with the axes one value has (an instance batch adds one in front).
KINDS = {"number": 0, "vector2": 1, "vector3": 1, "list": None, "mapping": None,
         "string": 0, "function": None, "object": None}


class Value:
    """A tagged value: a number, a 2D or 3D vector (numpy arrays, single or one per
    instance with a leading axis N), a list of Values (a tuple), a mapping of names to
    Values (a dict), a string (a numpy array of Python str, dtype object: 0-d, or one per
    instance) or a Function. A list or mapping is batched when any of its items is: its
    items then carry the batch axis, not the list.

    `Value(True, a)` / `Value(False, a)` are a 3-vector / a number (the common case).
    """

    __slots__ = ("kind", "a")

    def __init__(self, kind, a):
        if isinstance(kind, bool):
            kind = "vector3" if kind else "number"
        if kind not in KINDS:
            raise ValueError(f"unknown value kind {kind!r}")
        if kind == "string" and isinstance(a, str):
            a = string(a).a
        self.kind = kind
        self.a = a

    @property
    def vec(self) -> bool:
        """A 3-vector (what the expression grammar makes besides numbers)."""
        return self.kind == "vector3"

    @property
    def batched(self) -> bool:
        rank = KINDS[self.kind]
        if rank is not None:
            return self.a.ndim == rank + 1
        if self.kind == "list":
            return any(v.batched for v in self.a)
        if self.kind == "mapping":
            return any(v.batched for v in self.a.values())
        return False

    def __repr__(self):
        return f"Value({self.kind}, {self.a!r})"


def num(x) -> Value:
    return Value(False, np.asarray(x, dtype=float))


def vec(x) -> Value:
    return Value(True, np.asarray(x, dtype=float))


def string(s) -> Value:
    """A string Value: one str, or an array of them (one per instance)."""
    if isinstance(s, str):
        a = np.empty((), dtype=object)
        a[()] = s
        return Value("string", a)
    return Value("string", np.asarray(s, dtype=object))


def lst(items) -> Value:
    return Value("list", tuple(items))


def mapping(fields: dict) -> Value:
    return Value("mapping", dict(fields))


def take(v: Value, idx) -> Value:
    """The batch members `idx` (an index array, or one index) of a Value; unbatched parts
    are shared as they are."""
    if v.kind == "list":
        return lst(take(i, idx) for i in v.a) if v.batched else v
    if v.kind == "mapping":
        return mapping({k: take(i, idx) for k, i in v.a.items()}) if v.batched else v
    return Value(v.kind, v.a[idx]) if v.batched else v


def kind_name(v: Value) -> str:
    return {"number": "a number", "vector2": "a 2D vector", "vector3": "a vector",
            "list": "a list", "mapping": "a mapping", "string": "a string",
            "function": "a function", "object": "an object"}[v.kind]
