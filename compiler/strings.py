"""Strings in expressions: comparisons and the string functions of POV-Ray (str as
`format`, vstr, concat, chr, asc, strlen, substr, strupr, strlwr, val) and OpenSCAD (str, chr,
ord; len and indexing are in gencompile.lists).

A string Value holds a numpy array of str (dtype object), 0-d or one per instance of a
generator, so a string made from a loop variable is one pass like a number. Every string a
function makes is at most the evaluator's `max_string` characters (--max-string-length).
"""
from __future__ import annotations

import math
import re

import numpy as np

from .values import Value, kind_name, num, string


def _per_member(fn, *arrays):
    """fn over the members of object/float arrays broadcast together, as an object array."""
    out = np.frompyfunc(fn, len(arrays), 1)(*arrays)
    if not isinstance(out, np.ndarray):
        a = np.empty((), dtype=object)
        a[()] = out
        return a
    return out


def bounded(ev, node, a) -> Value:
    """A string Value of array `a`, refused when a member is longer than the limit."""
    longest = max((len(x) for x in np.ravel(a)), default=0)
    if longest > ev.max_string:
        raise ev.err(f"this string of {longest} characters is longer than the limit of "
                     f"{ev.max_string} (raise it with --max-string-length)", node)
    return Value("string", a)


def need_string(ev, v: Value, node, fn: str) -> np.ndarray:
    if v.kind != "string":
        raise ev.err(f"{fn}() needs a string, not {kind_name(v)}", node)
    return v.a


def compare(ev, n, a: Value, b: Value) -> Value:
    """`==`, `!=` (a string and something else are never equal, as in OpenSCAD) and the
    orderings (by code point) between strings."""
    op = n.op
    f = {"<": lambda p, q: p < q, "<=": lambda p, q: p <= q, ">": lambda p, q: p > q,
         ">=": lambda p, q: p >= q, "==": lambda p, q: p == q, "!=": lambda p, q: p != q}.get(op)
    if f is None:
        hint = " (concat() joins strings)" if op == "+" else ""
        raise ev.err(f"'{op}' works on numbers and vectors, not a string{hint}", n)
    if a.kind != b.kind:
        if op in ("==", "!="):
            shape = np.broadcast_shapes(*(np.shape(v.a) if v.kind in ("number", "string")
                                          else () for v in (a, b)))
            return num(np.full(shape, float(op == "!=")))
        other = b if a.kind == "string" else a
        raise ev.err(f"'{op}' compares a string with a string, not {kind_name(other)}", n)
    return num(_per_member(lambda p, q: float(f(p, q)), a.a, b.a).astype(float))


# ----------------------------------------------------------------------- formatting

def openscad_number(x: float) -> str:
    """A number as OpenSCAD 2021's str() and echo write it: 6 significant digits, trailing
    zeros dropped, exponent form below 1e-5 and from 1e6 ("1e+6", "1.23457e+8", "1e-7")."""
    if x == 0:
        return "0"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if x != x:
        return "nan"
    from decimal import ROUND_HALF_UP, Decimal    # OpenSCAD's str() only: slow to import

    # 6 significant digits of the exact binary value, ties rounded up (double-conversion)
    d = Decimal(x)
    e = d.adjusted()
    d = d.quantize(Decimal(1).scaleb(e - 5), rounding=ROUND_HALF_UP)
    if d.adjusted() != e:           # 999999.5 -> 1.00000e+6
        e = d.adjusted()
    point = e + 1                   # double-conversion's decimal_point
    if -point + 1 > 5 or point - 6 > 0:
        sign, digits, _ = d.as_tuple()
        text = "".join(map(str, digits))[:6].rstrip("0") or "0"
        mantissa = text[0] + ("." + text[1:] if len(text) > 1 else "")
        return f"{'-' if sign else ''}{mantissa}e{'+' if e >= 0 else '-'}{abs(e)}"
    text = f"{d:f}"
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return text


def openscad_str(v: Value, quote=False):
    """An unbatched Value as OpenSCAD's str() writes it (strings inside lists in quotes,
    their characters as they are)."""
    if v.kind == "string":
        s = str(v.a[()])
        return '"' + s + '"' if quote else s
    if v.kind == "number":
        return openscad_number(float(v.a))
    if v.kind in ("vector3", "vector2"):
        return "[" + ", ".join(openscad_number(float(c)) for c in v.a) + "]"
    if v.kind == "list":
        return "[" + ", ".join(openscad_str(i, True) for i in v.a) + "]"
    if v.kind == "mapping":
        return "{" + ", ".join(f"{k}: {openscad_str(i, True)}" for k, i in v.a.items()) + "}"
    return f"<{kind_name(v)}>"


def _str(ev, n, args):
    """OpenSCAD's str(a, b, ...): every value written out and joined."""
    parts = []
    for a, node in zip(args, n.args):
        if a.kind in ("number", "string") and a.batched:
            parts.append(a.a if a.kind == "string" else _per_member(openscad_number, a.a))
        elif a.batched:
            raise ev.err("str() of a list or vector that differs per instance of a "
                         "generator is not supported; index it first", node)
        else:
            parts.append(string(openscad_str(a)).a)
    if not parts:
        return string("")
    return bounded(ev, n, _per_member(lambda *p: "".join(p), *parts))


def _format(ev, n, args):
    """POV-Ray's str(x, width, precision): C's %*.*f; a negative width pads with zeros,
    a negative precision is C's default, 6 digits (as POV-Ray 3.7 writes it)."""
    x, width, prec = args
    for a, node in ((width, n.args[1]), (prec, n.args[2])):
        if a.batched or a.a != np.round(a.a):
            raise ev.err("format()'s width and precision are whole numbers, the same for "
                         "every instance", node)
    w, p = int(width.a), int(prec.a)
    if abs(w) > ev.max_string:
        raise ev.err(f"format()'s width {abs(w)} is longer than the limit of {ev.max_string} "
                     "(raise it with --max-string-length)", n.args[1])
    if p > 100:
        raise ev.err("format()'s precision is at most 100 digits", n.args[2])
    spec = ("0" if w < 0 else "") + (str(abs(w)) if w else "")
    spec += f".{p}f" if p >= 0 else "f"

    def one(v):
        return ("%" + spec) % v
    return bounded(ev, n, _per_member(one, x.a))


def _vstr(ev, n, args):
    """POV-Ray's vstr(N, v, separator, width, precision): the first N components of v,
    each as format() writes it, joined by the separator."""
    dims, v, sep, width, prec = args
    if dims.kind != "number" or dims.batched or dims.a not in (1, 2, 3):
        raise ev.err("vstr()'s N is 1, 2 or 3 (the components of a vector)", n.args[0])
    if v.kind not in ("vector3", "number"):
        raise ev.err(f"vstr() writes a vector, not {kind_name(v)}", n.args[1])
    sep = need_string(ev, sep, n.args[2], "vstr")
    comps = v.a if v.kind == "vector3" else np.repeat(np.asarray(v.a)[..., None], 3, axis=-1)
    parts = [_format(ev, n, [num(comps[..., j]), width, prec]).a for j in range(int(dims.a))]
    joined = parts[0]
    for p in parts[1:]:
        joined = _per_member(lambda a, s, b: a + s + b, joined, sep, p)
    return bounded(ev, n, joined)


def _concat(ev, n, args):
    """POV-Ray's concat of strings; with any list (OpenSCAD's), the list one."""
    if args and all(a.kind == "string" for a in args):
        return bounded(ev, n, _per_member(lambda *p: "".join(p), *[a.a for a in args]))
    from .lists import concat
    return concat(ev, n, args)


def _chr(ev, n, args):
    """chr(code) (POV-Ray) or chr(a, b, ...), chr([a, b, ...]) (OpenSCAD): the characters."""
    codes = []
    for a, node in zip(args, n.args):
        parts = a.a if a.kind == "list" else [a]
        if a.kind == "vector3":
            parts = [num(c) for c in a.a]
        for p in parts:
            if p.kind != "number":
                raise ev.err(f"chr() needs character codes (numbers), not {kind_name(p)}", node)
            bad = (p.a != np.round(p.a)) | (p.a < 1) | (p.a > 0x10FFFF)
            if np.any(bad):
                raise ev.err(f"chr() needs whole character codes from 1 to 1114111, not "
                             f"{np.ravel(p.a)[np.ravel(bad)][0]:g}", node)
            codes.append(p.a)
    return bounded(ev, n, _per_member(lambda *c: "".join(chr(int(k)) for k in c), *codes))


def _code(ev, n, args):
    """asc(s) (POV-Ray: the first character's code) and ord(c) (OpenSCAD: one character)."""
    a = need_string(ev, args[0], n.args[0], n.fn)
    if n.fn == "ord" and any(len(s) != 1 for s in np.ravel(a)):
        raise ev.err("ord() needs a string of one character", n.args[0])
    if any(len(s) == 0 for s in np.ravel(a)):
        raise ev.err("asc() of an empty string", n.args[0])
    return num(_per_member(lambda s: float(ord(s[0])), a).astype(float))


def _strlen(ev, n, args):
    a = need_string(ev, args[0], n.args[0], "strlen")
    return num(_per_member(lambda s: float(len(s)), a).astype(float))


def _substr(ev, n, args):
    """POV-Ray's substr(s, p, l): l characters from position p (1 for the first)."""
    s = need_string(ev, args[0], n.args[0], "substr")
    for a, node in zip(args[1:], n.args[1:]):
        if a.kind != "number" or np.any(a.a != np.round(a.a)):
            raise ev.err("substr()'s position and length are whole numbers", node)

    def one(text, p, length):
        p, length = int(p), int(length)
        if p < 1 or length < 0 or p + length - 1 > len(text):
            raise ev.err(f"substr() from {p} for {length} is outside this string of "
                         f"{len(text)} characters (positions count from 1)", n)
        return text[p - 1:p - 1 + length]
    return Value("string", _per_member(one, s, args[1].a, args[2].a))


def _case(ev, n, args):
    a = need_string(ev, args[0], n.args[0], n.fn)
    return Value("string", _per_member(str.upper if n.fn == "strupr" else str.lower, a))


_NUMBER_PREFIX = r"\s*[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"   # compiled at its first use


def _val(ev, n, args):
    """POV-Ray's val(s): the number the string starts with (C's strtod), 0 when none."""
    a = need_string(ev, args[0], n.args[0], "val")

    def one(text):
        m = re.match(_NUMBER_PREFIX, text)
        return float(m.group()) if m else 0.0
    return num(_per_member(one, a).astype(float))


def string_functions(Function) -> list:
    """The string functions, as entries of the builtins table."""
    return [Function("str", 0, 64, "values", _str),
            Function("format", 3, 3, "number", _format),
            Function("vstr", 5, 5, "values", _vstr),
            Function("concat", 0, 64, "values", _concat),
            Function("chr", 1, 64, "values", _chr),
            Function("asc", 1, 1, "values", _code),
            Function("ord", 1, 1, "values", _code),
            Function("strlen", 1, 1, "values", _strlen),
            Function("substr", 3, 3, "values", _substr),
            Function("strupr", 1, 1, "values", _case),
            Function("strlwr", 1, 1, "values", _case),
            Function("val", 1, 1, "values", _val)]
