"""What a compile gives back: the output, its warnings and (for print targets) a report."""
from __future__ import annotations

from dataclasses import field

from .diagnostics import BackendError, Warning_
from .lazy_classes import record


@record
class Result:
    """output: text, bytes, or {file name: bytes}; warnings: Warning_s in the order found;
    report: the printability report (stl, 3mf) or None; dependencies: the files the scene
    read (gencompile.sources). Under `strict` a warning is raised as an error instead."""

    output: object = None
    warnings: list = field(default_factory=list)
    report: dict | None = None
    strict: bool = False
    sources: object = field(default=None, repr=False)   # the files read (gencompile.sources)
    _seen: set = field(default_factory=set, repr=False)

    @property
    def dependencies(self) -> list:
        """[(path, sha256)] of the files the scene read, the scene file first."""
        return self.sources.dependencies() if self.sources is not None else []

    def warn(self, message: str, span=None) -> None:
        """Record a warning once per (message, line); raise it under strict."""
        key = (message, getattr(span, "line", None))
        if key in self._seen:
            return
        self._seen.add(key)
        if self.strict:
            raise BackendError(message, span)
        self.warnings.append(Warning_(message, span))
