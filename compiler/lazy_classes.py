"""Dataclasses made at their first use.

Making a dataclass costs about half a millisecond of start-up (the dataclasses module
compiles generated source for its methods), and a small scene uses few of a module's
classes. A module declares its classes with a `Declarations` decorator, calls `seal()`
at its end and answers its module `__getattr__` with `make(name)`: each class is made a
dataclass (the same class object, with the same options) the first time anything asks
the module for it, by `module.Name` or `from module import Name`.
"""
from __future__ import annotations

import _thread    # the threading module's own lock, without importing threading
from dataclasses import dataclass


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
            self._globals[name] = cls = dataclass(**options)(cls)
            return cls
