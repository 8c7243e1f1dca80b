"""Numbers, vectors, colours and transforms: YAML values and expressions -> arrays."""
from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .. import ir
from .. import materials as lib
from ..diagnostics import ExpandError, ExpressionError, Span
from ..expr import Value, evaluate
from ..lists import PerMember
from ..loader import Document
from ..values import kind_name, lst, mapping

COLOR_NAMES = {name: Value(True, np.array(rgb, dtype=float)) for name, rgb in lib.COLORS.items()}
_YAML_SPECIAL = {"nan": ".nan", "inf": ".inf", "-inf": "-.inf"}


def _literal_numbers(v: list):
    """A list of plain finite numbers as a float array (what the element-wise path gives
    for it, without the Value per element), or None for anything else."""
    if not v:
        return None
    for c in v:
        if type(c) is float:
            if c - c != 0.0:   # inf or nan
                return None
        elif type(c) is not int:
            return None
    try:
        return np.array(v, dtype=float)
    except OverflowError:   # an integer beyond float range
        return None


def described(v: Value) -> str:
    """What a value is, for an error where something else was expected."""
    if v.kind != "list":
        return kind_name(v)
    k = len(v.a)
    text = f"a list of {k} item{'s' if k != 1 else ''}"
    if k == 3:
        return text + " (a vector's three components are numbers)"
    return text + " (a vector has 3 components)"


class Scope(Mapping):
    """Names in scope: the scene's shared names (constants and params, never batched)
    under a small local layer (template arguments, loop variables). Entering a template
    or a generator copies only the local layer, however many params the scene has."""

    __slots__ = ("base", "local")

    def __init__(self, base: dict, local: dict | None = None):
        self.base = base
        self.local = {} if local is None else local

    def __getitem__(self, k):
        v = self.local.get(k)
        return self.base[k] if v is None else v

    def get(self, k, default=None):
        v = self.local.get(k)
        return self.base.get(k, default) if v is None else v

    def __contains__(self, k):
        return k in self.local or k in self.base

    def __iter__(self):
        yield from self.local
        yield from (k for k in self.base if k not in self.local)

    def __len__(self):
        return len(self.base) + sum(1 for k in self.local if k not in self.base)

    def copy(self) -> "Scope":
        return Scope(self.base, dict(self.local))

    def __setitem__(self, k, v):
        self.local[k] = v

    def update(self, names: dict) -> None:
        self.local.update(names)


class Env:
    """Names in scope and the batch size (None outside a vectorised generator)."""

    __slots__ = ("names", "n", "depth")

    def __init__(self, names: dict, n: int | None = None, depth: int = 0):
        self.names = names
        self.n = n
        self.depth = depth

    def child(self, names: dict, n=None, depth=None) -> "Env":
        return Env(names, self.n if n is None else n, self.depth if depth is None else depth)


class Column:
    """The values one number of a literal run takes, one per member (see .runs)."""

    __slots__ = ("a",)

    def __init__(self, a: np.ndarray):
        self.a = a


class NeedsLoop(Exception):
    """This batch cannot be expanded over arrays; expand it member by member."""


class Values:
    """Conversion of values at a document path (mixed into the Expander)."""

    def span(self, path, key=False) -> Span:
        """Where document path `path` stands; a path that starts with a Document (an
        imported file's) is in that file."""
        if path and isinstance(path[0], Document):
            return path[0].span(path[1:], key=key)
        return self.doc.span(path, key=key)

    def doc_of(self, path) -> Document:
        return path[0] if path and isinstance(path[0], Document) else self.doc

    def _expr_span(self, path, text) -> Span:
        span = self.span(path)
        lines = self.doc_of(path).lines
        if 1 <= span.line <= len(lines):
            line = lines[span.line - 1]
            i = line.find(text, max(span.column - 1, 0))
            if i >= 0:
                return Span(span.file, span.line, i + 1, span.path)
            if line[span.column - 1:span.column] in ("'", '"'):
                return span.at_column(1)
        return span

    def value(self, v, path, env: Env, colors=False, lists=False) -> Value:
        """Any number, vector literal or expression -> Value; with `lists`, also a YAML
        list (three numbers: a vector) or mapping (params, arguments, let, repeat)."""
        if type(v) is Column:
            return Value(False, v.a)
        if isinstance(v, bool):
            raise ExpandError("expected a number, found a boolean", self.span(path))
        if isinstance(v, (int, float)):
            try:
                f = float(v)
            except OverflowError:
                f = float("inf")
            if isinstance(v, int) and not np.isfinite(f):
                raise ExpandError(f"this {len(str(v))}-digit integer is too large (numbers "
                                  "are at most about 1.8e308)", self.span(path))
            if not np.isfinite(f):
                raise ExpandError(f"'{_YAML_SPECIAL.get(str(f), f)}' is not a finite number "
                                  "(every number must be finite)", self.span(path))
            return Value(False, np.asarray(f))
        if isinstance(v, str):
            try:
                return evaluate(v, env.names, None, COLOR_NAMES if colors else None,
                                self.limits.max_expr_chars, self.functions, self.limits)
            except PerMember:
                if env.n is None:
                    raise
                raise NeedsLoop from None
            except ExpressionError as e:
                if e.span is None:
                    e.span = self._expr_span(path, v).at_column(e.offset)
                raise
        if lists and isinstance(v, dict):
            return mapping({k: self.value(c, path + (k,), env, lists=True) for k, c in v.items()})
        if lists and isinstance(v, list):
            a = _literal_numbers(v)
            if a is not None and len(v) == 3:
                return Value(True, a)
            items = [self.value(c, path + (i,), env, lists=True) for i, c in enumerate(v)]
            if len(items) == 3 and all(i.kind == "number" for i in items):
                return Value(True, np.stack(np.broadcast_arrays(*[i.a for i in items]), axis=-1))
            return lst(items)
        if isinstance(v, list):
            if len(v) != 3:
                raise ExpandError(f"a vector has 3 components, not {len(v)}", self.span(path))
            a = _literal_numbers(v)
            if a is not None:
                return Value(True, a)
            parts = [self.number(c, path + (i,), env) for i, c in enumerate(v)]
            return Value(True, np.stack(np.broadcast_arrays(*parts), axis=-1))
        raise ExpandError(f"expected a number or an expression, found {type(v).__name__}",
                          self.span(path))

    def string(self, v, path, env) -> str:
        """A string field's {expr: ...}: an expression giving a string."""
        r = self.value(v, path, env)
        if r.kind != "string":
            raise ExpandError("expected a string here, but the expression gives "
                              + described(r), self.span(path))
        if r.batched:
            raise NeedsLoop         # a text per instance: member by member
        return str(r.a[()])

    def index_lists(self, v, path, env) -> tuple:
        """Lists of whole numbers from 0 (a polygon's paths) given by an expression."""
        r = self.value(v, path, env)
        rows = r.a if r.kind == "list" else None
        if r.batched:
            raise NeedsLoop
        if not rows or any(p.kind not in ("list", "vector3") for p in rows):
            what = "a list of numbers" if rows and rows[0].kind == "number" else described(r)
            raise ExpandError("expected a list of paths, each a list of point indices "
                              f"([[0, 1, 2], ...]), but the expression gives {what}",
                              self.span(path))
        out = []
        for p in rows:
            a = np.asarray([float(c.a) for c in p.a] if p.kind == "list" else p.a)
            if p.kind == "list" and any(c.kind != "number" for c in p.a) or \
                    np.any(a != np.round(a)) or np.any(a < 0):
                raise ExpandError("expected a list of lists of point indices (whole numbers "
                                  "from 0) here", self.span(path))
            out.append(tuple(int(k) for k in a))
        return tuple(out)

    def number(self, v, path, env) -> np.ndarray:
        r = self.value(v, path, env)
        if r.kind != "number":
            raise ExpandError("expected a number here, but the expression gives "
                              + ("a vector" if r.vec else described(r)), self.span(path))
        return r.a

    def vector(self, v, path, env) -> np.ndarray:
        r = self.value(v, path, env)
        if r.kind not in ("number", "vector3"):
            raise ExpandError(f"expected a vector here, but the expression gives {described(r)}",
                              self.span(path))
        if not r.vec:  # POV-Ray promotes a number to a vector: scale 2 = scale <2,2,2>
            return np.repeat(r.a[..., None], 3, axis=-1)
        return r.a

    def vector2(self, v, path, env) -> np.ndarray:
        """A 2D vector: a list of two numbers (or one number, promoted)."""
        if isinstance(v, list):
            if len(v) != 2:
                raise ExpandError(f"expected a 2D vector [x, y], found {len(v)} numbers",
                                  self.span(path))
            parts = [self.number(c, path + (i,), env) for i, c in enumerate(v)]
            return np.stack(np.broadcast_arrays(*parts), axis=-1)
        r = self.value(v, path, env)
        if r.kind == "list" and len(r.a) == 2 and all(c.kind == "number" for c in r.a):
            return np.stack(np.broadcast_arrays(*[c.a for c in r.a]), axis=-1)
        if r.vec:
            raise ExpandError("expected a 2D vector [x, y] here, but the expression gives "
                              "a 3D vector", self.span(path))
        if r.kind != "number":
            raise ExpandError(f"expected a 2D vector [x, y] here, but the expression gives "
                              f"{kind_name(r)}", self.span(path))
        return np.repeat(r.a[..., None], 2, axis=-1)

    def points(self, v, path, env, dim: int) -> np.ndarray:
        """A list of 2D or 3D points -> (..., k, dim)."""
        one = self.vector2 if dim == 2 else self.vector
        if isinstance(v, str):      # an expression giving a list of points
            r = self.value(v, path, env)
            if r.kind != "list" or not r.a:
                raise ExpandError(f"expected a list of {dim}D points here, but the expression "
                                  f"gives {kind_name(r)}", self.span(path))
            pts = []
            for p in r.a:
                if dim == 3 and p.kind == "vector3":
                    pts.append(p.a)
                elif dim == 2 and p.kind == "list" and len(p.a) == 2 and \
                        all(c.kind == "number" for c in p.a):
                    pts.append(np.stack(np.broadcast_arrays(*[c.a for c in p.a]), axis=-1))
                else:
                    raise ExpandError(f"expected a list of {dim}D points here, but an item "
                                      f"is {kind_name(p)}", self.span(path))
            return np.stack(np.broadcast_arrays(*pts), axis=-2)
        pts = [one(p, path + (i,), env) for i, p in enumerate(v)]
        return np.stack(np.broadcast_arrays(*pts), axis=-2)

    def color(self, v, path, env) -> ir.Color:
        if isinstance(v, dict):   # {color, filter, transmit}
            c = self.color(v["color"], path + ("color",), env)
            for k in ("filter", "transmit"):
                if k in v:
                    setattr(c, k, self.scalar(v[k], path + (k,), env))
            return c
        if isinstance(v, list):
            a = _literal_numbers(v) if len(v) >= 3 else None
            if a is not None:
                return ir.Color(a[:3], None, float(a[3]) if len(v) > 3 else 0.0,
                                float(a[4]) if len(v) > 4 else 0.0)
            parts = [self.number(c, path + (i,), env) for i, c in enumerate(v[:3])]
            rgb = np.stack(np.broadcast_arrays(*parts), axis=-1)
            f = self.scalar(v[3], path + (3,), env) if len(v) > 3 else 0.0
            t = self.scalar(v[4], path + (4,), env) if len(v) > 4 else 0.0
            return ir.Color(rgb, None, f, t)
        if isinstance(v, str) and v in lib.COLORS and v not in env.names:
            return ir.Color(np.array(lib.COLORS[v], dtype=float), v)
        r = self.value(v, path, env, colors=True)
        if r.kind not in ("number", "vector3"):
            raise ExpandError(f"expected a colour here, but the expression gives {kind_name(r)}",
                              self.span(path))
        if not r.vec:
            r = Value(True, np.repeat(r.a[..., None], 3, axis=-1))
        return ir.Color(r.a)

    def integer(self, v, path, env) -> int:
        a = self.number(v, path, env)
        if a.ndim and env.n is not None:
            raise NeedsLoop
        if a.ndim or a != np.round(a):
            raise ExpandError("expected a whole number", self.span(path))
        return int(a)

    def per_instance(self, v, path, env):
        """A number that may differ per instance of a generator (a column, as colours)."""
        a = self.number(v, path, env)
        if a.ndim and env.n is None:
            raise ExpandError("this value cannot differ per instance of a generator",
                              self.span(path))
        return a if a.ndim else float(a)

    def scalar(self, v, path, env) -> float:
        a = self.number(v, path, env)
        if a.ndim and env.n is not None:
            raise NeedsLoop
        if a.ndim:
            raise ExpandError("this value cannot differ per instance of a generator",
                              self.span(path))
        return float(a)

    def transforms(self, d, path, env) -> list:
        """The transform modifiers of mapping `d`, in the order written."""
        out = []
        for k, v in d.items():
            if k == "matrix":
                parts = [self.number(c, path + (k, i), env) for i, c in enumerate(v)]
                a = np.stack(np.broadcast_arrays(*parts), axis=-1)
                m = a.reshape(a.shape[:-1] + (4, 3))
                if np.any(np.linalg.det(m[..., :3, :]) == 0):
                    raise ExpandError("this matrix is singular (it flattens space, like a "
                                      "scale by zero)", self.span(path + (k,)))
                out.append(ir.Transform("matrix", m, path + (k,)))
            elif k in ("translate", "rotate", "scale"):
                vv = self.vector(v, path + (k,), env)
                if k == "scale" and np.any(vv == 0):
                    raise ExpandError("scale by zero", self.span(path + (k,)))
                out.append(ir.Transform(k, vv, path + (k,)))
            elif k == "transform":
                for i, step in enumerate(v):
                    out.extend(self.transforms(step, path + (k, i), env))
        return out
