"""Functions of x, y, z written in the expression language (an isosurface's function):
parsed and checked once in expansion, evaluated over arrays of points for meshes, and
translated to POV-Ray's function syntax for SDL. Never Python's eval.

Inside such a function, x, y and z are numbers (a point's coordinates), not the axis
vectors; every other name must have one number (a param, pi, e, tau); only builtins
with a POV-Ray spelling may be called.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .diagnostics import Span
from .expr import (BUILTINS, Binary, Call, Comprehension, Evaluator, Name, Num, Str, Unary,
                   VecLit, _error, parse)
from .values import num

# builtin -> POV-Ray function spelling: a name, or a format over the arguments
SDL_FUNCTIONS = {
    "sin": "sin", "cos": "cos", "tan": "tan", "asin": "asin", "acos": "acos",
    "atan": "atan", "sqrt": "sqrt", "exp": "exp", "abs": "abs", "floor": "floor",
    "ceil": "ceil", "int": "int", "radians": "radians", "degrees": "degrees",
    "sinh": "sinh", "cosh": "cosh", "tanh": "tanh", "atan2": "atan2", "pow": "pow",
    "mod": "mod", "min": "min", "max": "max",
    "log": "ln({0})", "ln": "ln({0})", "log10": "log({0})",
    "sign": "select({0}, -1, 0, 1)",
    "clamp": "min(max({0}, {1}), {2})",
    "if": "select(-abs({0}), {1}, {2})",
}
_NO_SDL = {"round": "round() has no POV-Ray function spelling that rounds halves as it "
                    "does; write floor(a + 0.5)",
           "rand": "rand() has no POV-Ray function spelling (a function is evaluated "
                   "anew at every point)"}
_SDL_OPS = {"||": "|", "&&": "&", "==": "="}


@dataclass(frozen=True, eq=False)
class ScalarFunction:
    """A checked function: its text, tree, variable names and the other names' numbers."""

    text: str
    tree: object
    variables: tuple
    bound: tuple            # ((name, float), ...)
    span: Span | None

    def values(self, points: np.ndarray) -> np.ndarray:
        """f at each of the (N, 3) points (ExpressionError where it has no finite value)."""
        names = {v: num(points[:, i]) for i, v in enumerate(self.variables)}
        names.update((k, num(b)) for k, b in self.bound)
        r = Evaluator(names, self.span).eval(self.tree)
        return np.broadcast_to(r.a, (len(points),)).astype(np.float64)

    def sdl(self) -> str:
        """The function in POV-Ray's function syntax."""
        return _sdl(self.tree, dict(self.bound))


def checked(text: str, span: Span | None, names, variables=("x", "y", "z")) -> ScalarFunction:
    """Parse `text` and check it as a function of `variables`; `names` is the scope."""
    tree = parse(text, span)
    bound: dict = {}
    stack = [tree]
    while stack:
        n = stack.pop()
        if isinstance(n, Name) and n.id not in variables and n.id not in bound:
            v = names.get(n.id)
            if v is None:
                from .diagnostics import did_you_mean
                raise _error(f"unknown name '{n.id}' (a function of {', '.join(variables)})"
                             f"{did_you_mean(n.id, list(variables) + list(names))}", span, n.pos)
            if v.kind != "number" or np.ndim(v.a) != 0:
                raise _error(f"'{n.id}' must be one number inside a function of "
                             f"{', '.join(variables)} (it is "
                             f"{'one value per instance' if v.kind == 'number' else 'not a number'})",
                             span, n.pos)
            bound[n.id] = float(v.a)
        elif isinstance(n, VecLit):
            raise _error("a function of x, y, z has numbers only, not vectors", span, n.pos)
        elif isinstance(n, (Str, Comprehension)):
            raise _error("a function of x, y, z has numbers only, not "
                         + ("strings" if isinstance(n, Str) else "lists"), span, n.pos)
        elif isinstance(n, Call):
            if n.fn in _NO_SDL:
                raise _error(_NO_SDL[n.fn], span, n.pos)
            if n.fn not in SDL_FUNCTIONS:
                raise _error(f"{n.fn}() cannot be used in a function of x, y, z (it works on "
                             "vectors, or is not a builtin with a POV-Ray spelling)", span, n.pos)
            f = BUILTINS[n.fn]
            if not f.min_args <= len(n.args) <= f.max_args:
                want = str(f.min_args) if f.min_args == f.max_args else \
                    f"{f.min_args} to {f.max_args}"
                raise _error(f"{n.fn}() takes {want} argument{'s' if f.max_args > 1 else ''}, "
                             f"not {len(n.args)}", span, n.pos)
            stack.extend(n.args)
        elif isinstance(n, Binary):
            stack.extend((n.left, n.right))
        elif isinstance(n, Unary):
            stack.append(n.arg)
    # every value is a number (no vectors, only number builtins): nothing else to check
    return ScalarFunction(text, tree, tuple(variables), tuple(sorted(bound.items())), span)


def _number(x: float) -> str:
    s = "%.17g" % x
    return f"({s})" if x < 0 else s


def _sdl(n, bound: dict) -> str:
    if isinstance(n, Num):
        return _number(n.value)
    if isinstance(n, Name):
        if n.id in bound:
            return "pi" if n.id == "pi" else _number(bound[n.id])
        return n.id
    if isinstance(n, Unary):
        a = _sdl(n.arg, bound)
        return f"(-{a})" if n.op == "-" else f"({a} = 0)"
    if isinstance(n, Binary):
        a, b = _sdl(n.left, bound), _sdl(n.right, bound)
        if n.op == "^":
            return f"pow({a}, {b})"
        if n.op == "%":
            return f"mod({a}, {b})"
        if n.op in ("&&", "||"):      # POV-Ray's & and | on truth values, as ours
            return f"((({a}) != 0) {_SDL_OPS[n.op]} (({b}) != 0))"
        return f"({a} {_SDL_OPS.get(n.op, n.op)} {b})"
    if isinstance(n, Call):
        args = [_sdl(a, bound) for a in n.args]
        spelling = SDL_FUNCTIONS[n.fn]
        if "{" in spelling:
            return spelling.format(*args)
        return f"{spelling}({', '.join(args)})"
    raise AssertionError(type(n))
