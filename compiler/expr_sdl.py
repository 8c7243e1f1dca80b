"""Expressions that stay expressions in SDL: the camera's `right`, `up`, `direction` and
`angle` may use `image_width` and `image_height`, which only POV-Ray knows (the render's
size). Such an expression is evaluated at the default 640x480 for the other backends and
written as the equivalent SDL expression, params and constants replaced by their values.
"""
from __future__ import annotations

import numpy as np

from .diagnostics import Span
from .expr import Binary, Call, Name, Num, Unary, VecLit, _error, evaluate, parse
from .values import num

IMAGE_NAMES = ("image_width", "image_height")
DEFAULT_IMAGE = {"image_width": num(640.0), "image_height": num(480.0)}

# Functions POV-Ray has under the same name and with the same meaning.
_SAME = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt", "pow", "exp", "log",
         "abs", "min", "max", "floor", "ceil", "int", "radians", "degrees", "vlength",
         "vnormalize", "vdot", "vcross", "mod"}
_OPS = {"+": "+", "-": "-", "*": "*", "/": "/", "<": "<", "<=": "<=", ">": ">",
        ">=": ">=", "==": "=", "!=": "!=", "&&": "&", "||": "|"}


def uses_image_size(text) -> bool:
    """Whether an expression (a string) names image_width or image_height."""
    if not isinstance(text, str) or not any(n in text for n in IMAGE_NAMES):
        return False
    return any(isinstance(n, Name) and n.id in IMAGE_NAMES for n in _walk(parse(text)))


def _walk(n):
    yield n
    for child in getattr(n, "items", ()) or ():
        yield from _walk(child)
    for k in ("arg", "left", "right"):
        if hasattr(n, k):
            yield from _walk(getattr(n, k))
    for child in getattr(n, "args", ()) or ():
        yield from _walk(child)


def _number(x: float) -> str:
    s = "%.10g" % float(x)
    return f"({s})" if s.startswith("-") else s


def _value(v) -> str:
    a = np.asarray(v.a, dtype=float)
    if a.ndim:
        return "<" + ", ".join(_number(c) for c in a) + ">"
    return _number(a)


def to_sdl(text: str, names: dict, span: Span | None = None) -> str:
    """The SDL expression of `text`; every name but image_width/height is replaced by its
    value from `names` (params, constants); x, y and z stay POV-Ray's axis vectors."""
    def sdl(n) -> str:
        if isinstance(n, Num):
            return _number(n.value)
        if isinstance(n, Name):
            if n.id in IMAGE_NAMES or n.id in ("x", "y", "z"):
                return n.id
            return _value(evaluate(n.id, names, span))
        if isinstance(n, VecLit):
            return "<" + ", ".join(sdl(i) for i in n.items) + ">"
        if isinstance(n, Unary):
            return f"(-{sdl(n.arg)})" if n.op == "-" else f"(!{sdl(n.arg)})"
        if isinstance(n, Binary):
            if n.op == "^":
                return f"pow({sdl(n.left)}, {sdl(n.right)})"
            if n.op == "%":
                return f"mod({sdl(n.left)}, {sdl(n.right)})"
            return f"({sdl(n.left)} {_OPS[n.op]} {sdl(n.right)})"
        if isinstance(n, Call):
            if n.fn not in _SAME:
                raise _error(f"'{n.fn}' cannot be written as SDL in an expression "
                             "that uses the image size", span, n.pos)
            return f"{n.fn}(" + ", ".join(sdl(a) for a in n.args) + ")"
        raise _error("this cannot be written as SDL in an expression that uses the image "
                     "size (numbers, vectors, names and operators can)", span, n.pos)
    evaluate(text, names, span, DEFAULT_IMAGE)   # the same checks as any expression
    return sdl(parse(text, span))
