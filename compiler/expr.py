"""The expression language: a small, safe grammar, parsed once, evaluated with numpy.

Grammar (lowest precedence first)::

    expr    := or
    or      := and (('||' | 'or') and)*
    and     := not (('&&' | 'and') not)*
    not     := ('!' | 'not') not | cmp
    cmp     := sum (('<' | '<=' | '>' | '>=' | '==' | '!=') sum)?
    sum     := prod (('+' | '-') prod)*
    prod    := unary (('*' | '/' | '%') unary)*
    unary   := ('-' | '+') unary | power
    power   := postfix ('^' unary)?
    postfix := atom ('[' expr ']' | '[' expr? ':' expr? ']' | '.' NAME)*
    atom    := NUMBER | STRING | NAME | NAME '(' args ')' | '(' expr ')' | list
    list    := '[' (item (',' item)*)? ']' | '[' item clause+ ']'
    item    := 'each' expr | expr
    clause  := 'for' NAME 'in' expr | 'if' expr | 'let' NAME '=' expr (',' NAME '=' expr)*

Values are numbers, 3-vectors, strings ("..." or '...'), lists and mappings (`[a, b, c]`
of three numbers is a vector, any other bracket a list; `a[i]` an item, a vector's
component or a string's character, `a[i:j]` a slice, `m.name` a mapping's field).
`[body for x in list if cond let y = e]` is a list comprehension (OpenSCAD's
`[for (x = list) if (cond) let (y = e) body]`), and `each` splices a list's items in.
Lists of numbers (2D points) add, subtract and scale as OpenSCAD's vectors do. A loop
variable holds a whole generator range, so one evaluation computes every instance at once. Nothing here ever calls Python's eval:
text outside the grammar is an ExpressionError at its column.
"""
from __future__ import annotations

import math

import numpy as np

from .diagnostics import ExpressionError, Span, did_you_mean  # noqa: F401
from .expr_lex import _ASSIGNMENT, error_at, tokenize
from .expr_tree import (Binary, Call, Comprehension, Each, Field, Index, Name,  # noqa: F401
                        Num, Slice, Str, Unary, VecLit)
from .functions import BUILTINS, FUNCTION_NAMES, Function  # noqa: F401  (the table)
from . import lists, strings
from .values import KINDS, Value, kind_name, lst, num, string, vec  # noqa: F401

_error = error_at     # the name expr_sdl and scalar_function import

MAX_EXPR_CHARS = 4000
MAX_EXPR_DEPTH = 64
MAX_STRING_LENGTH = 1_000_000     # characters in a string a function makes
MAX_LIST_LENGTH = 1_000_000       # items in a list range(), a comprehension, ... makes


AXES = {"x": vec([1, 0, 0]), "y": vec([0, 1, 0]), "z": vec([0, 0, 1])}
CONSTANTS = {"pi": num(math.pi), "tau": num(2 * math.pi), "e": num(math.e), **AXES}


class _Parser:
    def __init__(self, text, span):
        self.text = text
        self.span = span
        self.toks = tokenize(text, span)
        self.i = 0
        self.depth = 0

    def peek(self):
        return self.toks[self.i]

    def take(self):
        t = self.toks[self.i]
        self.i += 1
        return t

    def error(self, msg, pos):
        return error_at(msg, self.span, pos)

    def expect(self, op):
        t = self.take()
        if t[1] != op or t[0] != "op":
            found = "the end of the expression" if t[0] == "end" else f"'{t[1]}'"
            raise self.error(f"expected '{op}' but found {found}", t[2])
        return t

    def enter(self, pos):
        self.depth += 1
        if self.depth > MAX_EXPR_DEPTH:
            raise self.error(f"expression nested deeper than {MAX_EXPR_DEPTH} levels", pos)

    def parse(self):
        if self.peek()[0] == "end":
            raise self.error("empty expression", 0)
        tree = self.expr()
        t = self.peek()
        if t[0] != "end":
            if t[1] == "(":
                raise self.error("only named functions can be called", t[2])
            raise self.unexpected(t)
        return tree

    def unexpected(self, t):
        if t[1] == "=" and t[0] == "op":
            return self.error(_ASSIGNMENT, t[2])
        if t[0] == "name" and t[1] in ("for", "in", "let", "each"):
            return self.error(f"'{t[1]}' belongs in a list: [expr for x in list], "
                              "[expr for x in list let y = ...], [each list, ...]", t[2])
        return self.error(f"unexpected '{t[1]}'", t[2])

    def expr(self):
        return self.binary_level(0)

    def binary_level(self, level):
        if level == 0:
            left = self.binary_level(1)
            while self.peek()[1] == "||" and self.peek()[0] == "op":
                t = self.take()
                left = Binary("||", left, self.binary_level(1), t[2])
            return left
        if level == 1:
            left = self.not_()
            while self.peek()[1] == "&&" and self.peek()[0] == "op":
                t = self.take()
                left = Binary("&&", left, self.not_(), t[2])
            return left
        raise AssertionError(level)

    def not_(self):
        t = self.peek()
        if t[0] == "op" and t[1] == "!":
            self.take()
            self.enter(t[2])
            arg = self.not_()
            self.depth -= 1
            return Unary("!", arg, t[2])
        return self.cmp()

    def cmp(self):
        left = self.sum()
        t = self.peek()
        if t[0] == "op" and t[1] in ("<", "<=", ">", ">=", "==", "!="):
            self.take()
            right = self.sum()
            nt = self.peek()
            if nt[0] == "op" and nt[1] in ("<", "<=", ">", ">=", "==", "!="):
                raise self.error("comparisons do not chain; combine them with '&&'", nt[2])
            return Binary(t[1], left, right, t[2])
        return left

    def sum(self):
        left = self.prod()
        while self.peek()[0] == "op" and self.peek()[1] in ("+", "-"):
            t = self.take()
            left = Binary(t[1], left, self.prod(), t[2])
        return left

    def prod(self):
        left = self.unary()
        while self.peek()[0] == "op" and self.peek()[1] in ("*", "/", "%"):
            t = self.take()
            left = Binary(t[1], left, self.unary(), t[2])
        return left

    def unary(self):
        t = self.peek()
        if t[0] == "op" and t[1] in ("-", "+"):
            self.take()
            self.enter(t[2])
            arg = self.unary()
            self.depth -= 1
            return arg if t[1] == "+" else Unary("-", arg, t[2])
        return self.power()

    def power(self):
        base = self.postfix(self.atom())
        t = self.peek()
        if t[0] == "op" and t[1] == "^":
            self.take()
            self.enter(t[2])
            exp = self.unary()
            self.depth -= 1
            return Binary("^", base, exp, t[2])
        return base

    def postfix(self, base):
        """Subscripts, slices and field names after an atom: a[i], a[i:j], m.name."""
        while self.peek()[0] == "op" and self.peek()[1] in ("[", "."):
            kind, val, pos = self.take()
            if val == ".":
                t = self.take()
                if t[0] != "name":
                    raise self.error("expected a field name after '.'", t[2])
                base = Field(base, t[1], pos)
                continue
            self.enter(pos)
            lo = hi = None
            if not (self.peek()[0] == "op" and self.peek()[1] == ":"):
                lo = self.expr()
            if self.peek()[0] == "op" and self.peek()[1] == ":":
                self.take()
                if not (self.peek()[0] == "op" and self.peek()[1] == "]"):
                    hi = self.expr()
                self.expect("]")
                base = Slice(base, lo, hi, pos)
            else:
                self.expect("]")
                base = Index(base, lo, pos)
            self.depth -= 1
        return base

    def atom(self):
        t = self.take()
        kind, val, pos = t
        if kind == "num":
            return Num(float(val), pos)
        if kind == "str":
            return Str(val, pos)
        if kind == "name" and val in ("for", "in", "let", "each"):
            raise self.unexpected(t)
        if kind == "name":
            if self.peek()[1] == "(" and self.peek()[0] == "op":
                self.take()
                self.enter(pos)
                args = []
                if self.peek()[1] != ")":
                    args.append(self.expr())
                    while self.peek()[1] == ",":
                        self.take()
                        args.append(self.expr())
                self.expect(")")
                self.depth -= 1
                return Call(val, tuple(args), pos)
            return Name(val, pos)
        if kind == "op" and val == "(":
            self.enter(pos)
            inner = self.expr()
            self.expect(")")
            self.depth -= 1
            return inner
        if kind == "op" and val == "[":
            self.enter(pos)
            items = []
            if not (self.peek()[0] == "op" and self.peek()[1] == "]"):
                items.append(self.item())
                if self.peek()[:2] == ("name", "for"):
                    clauses = self.clauses()
                    self.expect("]")
                    self.depth -= 1
                    return Comprehension(items[0], clauses, pos)
                while self.peek()[1] == ",":
                    self.take()
                    items.append(self.item())
            self.expect("]")
            self.depth -= 1
            return VecLit(tuple(items), pos)
        if kind == "end":
            raise self.error("the expression ends too early", pos)
        raise self.unexpected(t)

    def item(self):
        """One item of a bracket: an expression, or `each` and a list to splice in."""
        t = self.peek()
        if t[:2] == ("name", "each") and self.toks[self.i + 1][1] not in (",", "]", ")"):
            self.take()
            return Each(self.expr(), t[2])
        return self.expr()

    def clauses(self) -> tuple:
        """A comprehension's clauses after its body: for, if and let, nested left to right."""
        out = []
        while self.peek()[0] == "name" and self.peek()[1] in ("for", "if", "let"):
            word, pos = self.take()[1:]
            if word == "for":
                name = self.loop_name("for")
                t = self.take()
                if t[:2] != ("name", "in"):
                    raise self.error(f"expected 'in' after 'for {name}'", t[2])
                out.append(("for", name, self.expr(), pos))
            elif word == "if":
                out.append(("if", self.expr(), pos))
            else:
                while True:
                    name = self.loop_name("let")
                    self.expect("=")
                    out.append(("let", name, self.expr(), pos))
                    if not (self.peek()[1] == "," and self.toks[self.i + 1][0] == "name"
                            and self.toks[self.i + 2][1] == "="):
                        break
                    self.take()
        return tuple(out)

    def loop_name(self, after) -> str:
        t = self.take()
        if t[0] != "name" or t[1] in ("for", "in", "if", "let", "each"):
            raise self.error(f"expected a name after '{after}'", t[2])
        return t[1]


_cache: dict = {}


def parse(text: str, span: Span | None = None, max_chars: int = MAX_EXPR_CHARS):
    """Parse an expression string into a tree (cached per text); errors point into `span`."""
    if len(text) > max_chars:
        raise error_at(f"expression of {len(text)} characters is longer than the "
                     f"limit of {max_chars} (raise it with --max-expr-chars)", span, 0)
    hit = _cache.get(text)
    if hit is not None:
        return hit
    tree = _Parser(text, span).parse()
    _check_depth(tree, span)
    if len(_cache) < 100_000:
        _cache[text] = tree
    return tree


MAX_TREE_DEPTH = 200


def _check_depth(tree, span):
    """Refuse trees deeper than MAX_TREE_DEPTH (a chain like 1+1+...+1 is as deep as it
    is long), so that evaluation, which recurses, can never exhaust the stack."""
    stack = [(tree, 1)]
    while stack:
        n, d = stack.pop()
        if d > MAX_TREE_DEPTH:
            raise error_at(f"expression nested deeper than {MAX_TREE_DEPTH} levels "
                         "(a chain of that many operators counts as nesting)", span, n.pos)
        if isinstance(n, Binary):
            stack.extend(((n.left, d + 1), (n.right, d + 1)))
        elif isinstance(n, Unary):
            stack.append((n.arg, d + 1))
        elif isinstance(n, (Call, VecLit)):
            stack.extend((c, d + 1) for c in (n.args if isinstance(n, Call) else n.items))
        elif isinstance(n, (Index, Field)):
            stack.append((n.base, d + 1))
            if isinstance(n, Index):
                stack.append((n.index, d + 1))
        elif isinstance(n, Slice):
            stack.extend((c, d + 1) for c in (n.base, n.lo, n.hi) if c is not None)
        elif isinstance(n, Each):
            stack.append((n.arg, d + 1))
        elif isinstance(n, Comprehension):
            stack.append((n.body, d + 1))
            stack.extend((c[-2], d + 1) for c in n.clauses)


# ---------------------------------------------------------------- evaluation


class Evaluator:
    """Evaluates parsed trees against a name table of Values."""

    def __init__(self, names: dict, span: Span | None = None, extra_names: dict | None = None,
                 functions: dict | None = None, limits=None, budget=None):
        self.names = names
        self.extra = extra_names or {}
        self.span = span
        self.functions = BUILTINS if functions is None else functions
        self.limits = limits
        self.max_string = getattr(limits, "max_string_length", MAX_STRING_LENGTH)
        self.max_list = getattr(limits, "max_list_length", MAX_LIST_LENGTH)
        # list items and comprehension steps one expression may still make, shared with
        # the evaluators of the user functions it calls (a nested loop is bounded too)
        self.budget = [self.max_list] if budget is None else budget

    def err(self, msg, node):
        return error_at(msg, self.span, node.pos)

    def eval(self, node) -> Value:
        v = self._eval(node)
        return v

    def _eval(self, n) -> Value:
        if isinstance(n, Str):
            return string(n.value)
        if isinstance(n, Num):
            if not math.isfinite(n.value):
                raise self.err("this number is too large (numbers are at most about 1.8e308)", n)
            return num(n.value)
        if isinstance(n, Name):
            v = self.names.get(n.id)
            if v is None:
                v = self.extra.get(n.id)
            if v is None:
                if n.id in self.functions:
                    raise self.err(f"'{n.id}' is a function: call it as {n.id}(...)", n)
                if n.id in ("image_width", "image_height"):
                    raise self.err(f"'{n.id}' is known only in the camera's right, up, "
                                   "direction and angle (the SDL keeps it there, so the "
                                   "picture fits any image size)", n)
                known = list(self.names) + list(self.extra)
                raise self.err(f"unknown name '{n.id}'{did_you_mean(n.id, known)}", n)
            return v
        if isinstance(n, VecLit):
            if any(isinstance(i, Each) for i in n.items):
                return lists.bracket(self, lists.spliced(self, n.items))
            items = [self._eval(i) for i in n.items]
            if len(items) == 3 and all(i.kind == "number" for i in items):
                return self.vector_of(items, n.items)
            return lst(items)
        if isinstance(n, Comprehension):
            return lists.comprehension(self, n)
        if isinstance(n, (Index, Slice, Field)):
            return lists.postfix(self, n)
        if isinstance(n, Unary):
            a = self._eval(n.arg)
            if a.kind == "list" and n.op == "-":
                return lists.arithmetic(self, n, num(-1.0), a, "*", "-")
            if a.kind not in ("number", "vector3"):
                raise self.err(f"'{n.op}' works on numbers and vectors, not {kind_name(a)}", n)
            if n.op == "-":
                return Value(a.vec, -a.a)
            if a.vec:
                raise self.err("'!' needs a number, not a vector", n)
            return num((a.a == 0).astype(float))
        if isinstance(n, Binary):
            return self._binary(n)
        if isinstance(n, Call):
            return self._call(n)
        raise AssertionError(type(n))

    def sub(self, names) -> "Evaluator":
        """An evaluator of the same functions over other names (a user function's body,
        a branch of `if` on some members of the batch)."""
        return Evaluator(names, self.span, self.extra, self.functions, self.limits,
                         self.budget)

    def _binary(self, n: Binary) -> Value:
        a, b = self._eval(n.left), self._eval(n.right)
        op = n.op
        if a.kind == "string" or b.kind == "string":
            return strings.compare(self, n, a, b)
        if (a.kind == "list" or b.kind == "list") and op in ("+", "-", "*", "/"):
            return lists.arithmetic(self, n, a, b)
        for v in (a, b):
            if v.kind not in ("number", "vector3"):
                raise self.err(f"'{op}' works on numbers and vectors, not {kind_name(v)}", n)
        if op in ("+", "-"):
            if a.vec != b.vec:
                raise self.err(f"cannot {'add' if op == '+' else 'subtract'} a number and a "
                               "vector (write the number as a vector, e.g. 2*x)", n)
            with np.errstate(all="ignore"):
                r = a.a + b.a if op == "+" else a.a - b.a
            return self._finite(Value(a.vec, r), n)
        if op == "*":
            with np.errstate(all="ignore"):
                # vector * vector is componentwise, as POV-Ray does
                r = a.a * b.a if a.vec and b.vec else _mul(a, b)
            return self._finite(Value(a.vec or b.vec, r), n)
        if op in ("/", "%"):
            if b.vec and not a.vec:
                raise self.err("cannot divide a number by a vector", n)
            if np.any(b.a == 0):
                raise self.err("division by zero" if op == "/" else "modulo by zero", n)
            with np.errstate(all="ignore"):
                if a.vec and not b.vec:
                    bb = b.a[..., None] if b.a.ndim else b.a
                    r = a.a / bb if op == "/" else np.fmod(a.a, bb)
                else:
                    r = a.a / b.a if op == "/" else np.fmod(a.a, b.a)
            return self._finite(Value(a.vec, r), n)
        if op == "^":
            if a.vec or b.vec:
                raise self.err("'^' needs numbers, not vectors", n)
            with np.errstate(all="ignore"):
                r = np.power(a.a, b.a)
            return self._finite(num(r), n, "the power has no real value")
        if op in ("<", "<=", ">", ">=", "==", "!=", "&&", "||"):
            if a.vec or b.vec:
                raise self.err(f"'{op}' compares numbers, not vectors", n)
            f = {"<": np.less, "<=": np.less_equal, ">": np.greater, ">=": np.greater_equal,
                 "==": np.equal, "!=": np.not_equal,
                 "&&": lambda p, q: (p != 0) & (q != 0),
                 "||": lambda p, q: (p != 0) | (q != 0)}[op]
            return num(f(a.a, b.a).astype(float))
        raise AssertionError(op)

    def _finite(self, v: Value, node, what="the result is not a finite number (it overflows)"):
        if not np.all(np.isfinite(v.a)):
            raise self.err(what, node)
        return v

    def vector_of(self, parts, nodes) -> Value:
        """A vector from component Values (each a number), as `[a, b, c]` makes it."""
        for p, item in zip(parts, nodes):
            if p.kind != "number":
                raise self.err("a vector component must be a number, not "
                               + ("a vector" if p.vec else kind_name(p)), item)
        return vec(np.stack(np.broadcast_arrays(*[p.a for p in parts]), axis=-1))

    def _call(self, n: Call) -> Value:
        f = self.functions.get(n.fn)
        if f is None:
            raise self.err(f"unknown function '{n.fn}'{did_you_mean(n.fn, self.functions)}", n)
        lo, hi = f.min_args, f.max_args
        if not lo <= len(n.args) <= hi:
            want = str(lo) if lo == hi else f"{lo} to {hi}"
            raise self.err(f"{n.fn}() takes {want} argument{'s' if hi > 1 else ''}, "
                           f"not {len(n.args)}", n)
        if f.args == "lazy":      # if(): only the branch each member takes is evaluated
            return f.impl(self, n, None)
        args = [self._eval(a) for a in n.args]
        for a, node in zip(args, n.args):
            if f.args == "values":
                break
            if f.args == "vector" and not a.vec:
                raise self.err(f"{n.fn}() needs a vector argument", node)
            if f.args == "number" and a.kind != "number":
                raise self.err(f"{n.fn}() needs a number, not {kind_name(a)}", node)
            if f.args == "any" and a.kind not in ("number", "vector3"):
                raise self.err(f"{n.fn}() needs numbers or vectors, not {kind_name(a)}", node)
        with np.errstate(all="ignore"):
            r = f.impl(self, n, args)
        if KINDS[r.kind] is None or r.kind == "string":
            return r
        return self._finite(r, n, f"{n.fn}() has no finite value here")


def _mul(a: Value, b: Value):
    if a.vec and not b.vec:
        return a.a * (b.a[..., None] if b.a.ndim else b.a)
    if b.vec and not a.vec:
        return (a.a[..., None] if a.a.ndim else a.a) * b.a
    return a.a * b.a


def evaluate(text: str, names: dict, span: Span | None = None, extra: dict | None = None,
             max_chars: int = MAX_EXPR_CHARS, functions: dict | None = None,
             limits=None) -> Value:
    """Parse (cached) and evaluate `text` with `names` bound; raises ExpressionError.

    `functions` is the table of callable functions (BUILTINS by default; user functions
    join it: dict(BUILTINS, **mine)). Every result is finite: an overflow or an
    undefined value is an error at the operation that made it. `limits` (a Limits) bounds
    the strings and lists functions make.
    """
    return Evaluator(names, span, extra, functions, limits).eval(parse(text, span, max_chars))
