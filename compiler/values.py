"""Values of the expression language: a tagged type."""
from __future__ import annotations

import numpy as np

# The kinds of value, with the axes one value has (an instance batch adds one in front).
KINDS = {"number": 0, "vector2": 1, "vector3": 1, "list": None, "string": None,
         "function": None}


class Value:
    """A tagged value: a number, a 2D or 3D vector (numpy arrays, single or one per
    instance with a leading axis N), a list of Values, a string or a Function.

    `Value(True, a)` / `Value(False, a)` are a 3-vector / a number (the common case).
    """

    __slots__ = ("kind", "a")

    def __init__(self, kind, a):
        if isinstance(kind, bool):
            kind = "vector3" if kind else "number"
        if kind not in KINDS:
            raise ValueError(f"unknown value kind {kind!r}")
        self.kind = kind
        self.a = a

    @property
    def vec(self) -> bool:
        """A 3-vector (what the expression grammar makes besides numbers)."""
        return self.kind == "vector3"

    @property
    def batched(self) -> bool:
        rank = KINDS[self.kind]
        return rank is not None and self.a.ndim == rank + 1

    def __repr__(self):
        return f"Value({self.kind}, {self.a!r})"


def num(x) -> Value:
    return Value(False, np.asarray(x, dtype=float))


def vec(x) -> Value:
    return Value(True, np.asarray(x, dtype=float))


def kind_name(v: Value) -> str:
    return {"number": "a number", "vector2": "a 2D vector", "vector3": "a vector",
            "list": "a list", "string": "a string", "function": "a function"}[v.kind]
