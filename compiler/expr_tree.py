"""The expression language's syntax tree: the nodes gencompile.expr's parser makes (each
with `pos`, its column in the expression text).

Each node is an immutable value, as a frozen dataclass is (equal and hashed by its
fields, `Num(value=1.0, pos=0)` as its repr), written as a plain class with `__slots__`:
a dozen frozen dataclasses cost several milliseconds at every start."""
from __future__ import annotations

from dataclasses import FrozenInstanceError


class _Tree:
    """The behaviour every node shares; a subclass lists its fields in `__slots__`."""

    __slots__ = ()

    def __init__(self, *args, **kwargs):
        names = self.__slots__
        if kwargs or len(args) != len(names):
            args = self._arguments(args, kwargs)
        for name, value in zip(names, args):
            object.__setattr__(self, name, value)

    def _arguments(self, args, kwargs) -> tuple:
        """The field values of a call with keywords (TypeError as a dataclass gives)."""
        names, cls = self.__slots__, type(self).__name__
        if len(args) > len(names):
            raise TypeError(f"{cls}() takes {len(names)} arguments, {len(args)} given")
        values = dict(zip(names, args))
        for name, value in kwargs.items():
            if name not in names or name in values:
                raise TypeError(f"{cls}() got an unexpected or repeated argument {name!r}")
            values[name] = value
        missing = [n for n in names if n not in values]
        if missing:
            raise TypeError(f"{cls}() is missing {', '.join(missing)}")
        return tuple(values[n] for n in names)

    def _fields(self) -> tuple:
        return tuple(getattr(self, n) for n in self.__slots__)

    def __eq__(self, other):
        if other.__class__ is not self.__class__:
            return NotImplemented
        return self._fields() == other._fields()

    def __hash__(self):
        return hash(self._fields())

    def __repr__(self):
        inner = ", ".join(f"{n}={getattr(self, n)!r}" for n in self.__slots__)
        return f"{type(self).__name__}({inner})"

    def __setattr__(self, name, value):
        raise FrozenInstanceError(f"cannot assign to field {name!r}")

    def __delattr__(self, name):
        raise FrozenInstanceError(f"cannot delete field {name!r}")

    def __reduce__(self):
        return type(self), self._fields()


class Num(_Tree):
    __slots__ = ('value', 'pos')


class Str(_Tree):
    __slots__ = ('value', 'pos')


class Each(_Tree):
    __slots__ = ('arg', 'pos')


class Comprehension(_Tree):
    """[body clause...]: clauses ("for", name, expr), ("if", expr), ("let", name, expr)."""
    __slots__ = ('body', 'clauses', 'pos')


class Name(_Tree):
    __slots__ = ('id', 'pos')


class VecLit(_Tree):
    __slots__ = ('items', 'pos')


class Unary(_Tree):
    __slots__ = ('op', 'arg', 'pos')


class Binary(_Tree):
    __slots__ = ('op', 'left', 'right', 'pos')


class Index(_Tree):
    __slots__ = ('base', 'index', 'pos')


class Slice(_Tree):
    __slots__ = ('base', 'lo', 'hi', 'pos')


class Field(_Tree):
    __slots__ = ('base', 'name', 'pos')


class Call(_Tree):
    __slots__ = ('fn', 'args', 'pos')
