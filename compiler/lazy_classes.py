"""Dataclasses made at their first use.

Making a dataclass costs about half a millisecond of start-up (the dataclasses module
compiles generated source for its methods), and a small scene uses few of a module's
classes. A module declares its classes with a `Declarations` decorator, calls `seal()`
at its end and answers its module `__getattr__` with `make(name)`: each class is made a
dataclass (the same class object, with the same options) the first time anything asks
the module for it, by `module.Name` or `from module import Name`.

Of the methods dataclasses writes, `__init__` is made as dataclasses makes it; `__repr__`,
`__eq__` and a frozen class's `__hash__` are shared functions that give what the generated
ones give, which saves compiling two or three more pieces of source per class. `record`
is that cheaper dataclass made at once, for the classes every compile uses.
"""
from __future__ import annotations

import _thread    # the threading module's own lock, without importing threading
import reprlib
from dataclasses import dataclass, fields
from operator import attrgetter


class Declarations:
    """The classes of one module, waiting to be made dataclasses."""

    def __init__(self, module_globals: dict):
        self._globals = module_globals
        self._waiting: dict = {}      # name -> (class, dataclass options)
        self._lock = _thread.allocate_lock()

    def __call__(self, cls=None, /, **options):
        """Decorator: `cls` becomes `dataclass(**options)(cls)` at its first use."""
        def declare(cls):
            self._waiting[cls.__name__] = (cls, options)
            return cls
        return declare if cls is None else declare(cls)

    def seal(self) -> None:
        """Take the declared names out of the module, so that its __getattr__ sees them."""
        for name in self._waiting:
            del self._globals[name]

    def names(self) -> list:
        """The declared classes not made yet."""
        return list(self._waiting)

    def make(self, name: str):
        """The class `name` as a dataclass (made now if not yet); None if not declared."""
        with self._lock:
            if name in self._globals:     # made by another thread meanwhile
                return self._globals[name]
            entry = self._waiting.pop(name, None)
            if entry is None:
                return None
            cls, options = entry
            cls = record(cls, **options)
            self._globals[name] = cls
            return cls


def record(cls=None, /, **options):
    """Decorator: `dataclass(**options)` made now, with shared `__repr__`, `__eq__` and
    (frozen) `__hash__` that give what the generated ones give: one generated method
    (`__init__`; a frozen class's `__setattr__`/`__delattr__` too) instead of three to six."""
    def make(cls):
        if options.get("unsafe_hash") or options.get("order") \
                or {"__repr__", "__eq__", "__hash__"} & set(cls.__dict__):
            return dataclass(**options)(cls)     # its own methods: as dataclasses makes it
        eq, repr_ = options.get("eq", True), options.get("repr", True)
        cls = dataclass(**{**options, "eq": False, "repr": False})(cls)
        if repr_:
            cls.__repr__ = shared_repr
        if eq:
            cls.__eq__ = _eq
            # as a dataclass with eq: hashed by its fields when frozen, unhashable if not
            cls.__hash__ = _hash if options.get("frozen") else None
        return cls
    return make if cls is None else make(cls)


@reprlib.recursive_repr()
def shared_repr(self) -> str:
    """A dataclass's repr: `Name(field=value, ...)` of the fields with repr."""
    inner = ", ".join(f"{f.name}={getattr(self, f.name)!r}" for f in fields(self) if f.repr)
    return f"{type(self).__qualname__}({inner})"


_KEYS: dict = {}      # class -> (its compared fields' tuple, its hashed fields' tuple)


def _keys(cls):
    keys = _KEYS.get(cls)
    if keys is None:
        compared = tuple(f.name for f in fields(cls) if f.compare)
        hashed = tuple(f.name for f in fields(cls) if (f.compare if f.hash is None else f.hash))
        keys = _KEYS[cls] = (_getter(compared), _getter(hashed))
    return keys


def _getter(names: tuple):
    """A function: an object -> the tuple of its attributes `names` (attrgetter, in C)."""
    if len(names) > 1:
        return attrgetter(*names)
    if names:
        one = attrgetter(names[0])
        return lambda obj: (one(obj),)
    return lambda obj: ()


def _eq(self, other):
    """A dataclass's ==: the same class and equal tuples of the compared fields."""
    if other.__class__ is not self.__class__:
        return NotImplemented
    compared = _keys(self.__class__)[0]
    return compared(self) == compared(other)


def _hash(self):
    """A frozen dataclass's hash: of the tuple of its hashed fields."""
    return hash(_keys(self.__class__)[1](self))
