"""The expression language's syntax tree: the nodes gencompile.expr's parser makes (each
with `pos`, its column in the expression text)."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Num:
    value: float
    pos: int


@dataclass(frozen=True)
class Str:
    value: str
    pos: int


@dataclass(frozen=True)
class Each:
    arg: object
    pos: int


@dataclass(frozen=True)
class Comprehension:
    """[body clause...]: clauses ("for", name, expr), ("if", expr), ("let", name, expr)."""
    body: object
    clauses: tuple
    pos: int


@dataclass(frozen=True)
class Name:
    id: str
    pos: int


@dataclass(frozen=True)
class VecLit:
    items: tuple
    pos: int


@dataclass(frozen=True)
class Unary:
    op: str
    arg: object
    pos: int


@dataclass(frozen=True)
class Binary:
    op: str
    left: object
    right: object
    pos: int


@dataclass(frozen=True)
class Index:
    base: object
    index: object
    pos: int


@dataclass(frozen=True)
class Slice:
    base: object
    lo: object
    hi: object
    pos: int


@dataclass(frozen=True)
class Field:
    base: object
    name: str
    pos: int


@dataclass(frozen=True)
class Call:
    fn: str
    args: tuple
    pos: int
