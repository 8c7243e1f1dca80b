"""What a scene brings in besides its objects: imported files (`import`), user functions
(`functions`), local names (`let`) and the animation clock.

An imported file is a library: its `define`, `materials`, `functions` and `params` join
the scene's, imports first (in the order listed, an import's own imports before it),
the scene's own entries last, so a later entry of one name replaces an earlier one. Its
paths are relative to the importing file and stay inside the scene's folder tree or an
--include-path folder (gencompile.sources); a document path into an imported file starts
with that file's Document, so every diagnostic names the file it is in.
"""
from __future__ import annotations

import os
import sys

from ..diagnostics import ExpandError, ExpressionError
from ..expr import CONSTANTS, Evaluator, Num, parse
from ..functions import BUILTINS, Function
from ..schema import validate_library
from .values import Env, Scope

# POV-Ray's animation names, usable anywhere; `gencompile render --frames` sets them.
CLOCK_DEFAULTS = {"clock": 0.0, "frame_number": 0.0, "initial_clock": 0.0, "final_clock": 1.0}
# Python frames one level of user-function recursion may take (a deep expression tree).
FRAMES_PER_CALL = 600


class _Calls:
    __slots__ = ("depth", "count")

    def __init__(self):
        self.depth = 0
        self.count = 0


class Library:
    """Imports, functions, let and the clock (mixed into the Expander)."""

    def load_library(self) -> None:
        """Merge the imported files' and the scene's define, materials, functions, params."""
        self.defs_src, self.def_origin = {}, {}
        self.mats_src, self.mat_origin = {}, {}
        self.param_src = {}            # name -> (path prefix, value)
        funcs = {}                     # name -> (path prefix, spec)
        for doc in self._imported() + [self.doc]:
            prefix = () if doc is self.doc else (doc,)
            data = doc.data
            for name, body in (data.get("define") or {}).items():
                self.defs_src[name], self.def_origin[name] = body, prefix
            for name, m in (data.get("materials") or {}).items():
                self.mats_src[name], self.mat_origin[name] = m, prefix
            for name, spec in (data.get("functions") or {}).items():
                funcs[name] = (prefix, spec)
            for name, v in (data.get("params") or {}).items():
                self.param_src.pop(name, None)     # a later file's param comes after
                self.param_src[name] = (prefix, v)
        self._calls = _Calls()
        self.functions = dict(BUILTINS)
        for name, (prefix, spec) in funcs.items():
            self.functions[name] = self._user_function(name, spec, prefix + ("functions", name))

    def _imported(self) -> list:
        """The imported Documents, each once, an import's own imports before it."""
        order, done = [], set()
        sources = self.doc.sources

        def visit(doc, chain):
            prefix = () if doc is self.doc else (doc,)
            for i, name in enumerate(doc.data.get("import") or []):
                span = self.span(prefix + ("import", i))
                if sources is None:
                    raise ExpandError("this scene was not read from a file, so it cannot "
                                      "import files", span)
                real = sources.resolve(name, getattr(doc, "real_path", None), span)
                if real in chain:
                    files = list(chain.values()) + [name]
                    raise ExpandError("import cycle: " + " -> ".join(files), span)
                if not os.path.isfile(real):
                    raise ExpandError(f"cannot import '{name}': there is no such file", span)
                sub = sources.document(name, getattr(doc, "real_path", None), span, importer=doc.file)
                if real in done:
                    continue
                validate_library(sub)
                visit(sub, {**chain, real: name})
                done.add(real)
                order.append(sub)

        if self.doc.data.get("import"):
            visit(self.doc, {getattr(self.doc, "real_path", None):
                             os.path.basename(self.doc.file)})
        return order

    # ------------------------------------------------------------------ functions

    def _parsed(self, v, path):
        """A function's expression, parsed, with errors at its place in its file."""
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            return Num(float(v), 0), str(v)
        try:
            return parse(v, None, self.limits.max_expr_chars), v
        except ExpressionError as e:
            if e.span is None:
                e.span = self._expr_span(path, v).at_column(e.offset)
            raise

    def _user_function(self, name, spec, path) -> Function:
        if name in BUILTINS:
            raise ExpandError(f"'{name}' is a built-in function: give yours another name",
                              self.span(path, key=True))
        params = list(spec.get("params") or [])
        for i, p in enumerate(params):
            if p in params[:i]:
                raise ExpandError(f"param '{p}' appears twice", self.span(path + ("params", i)))
        lets = [(k, *self._parsed(v, path + ("let", k)), path + ("let", k))
                for k, v in (spec.get("let") or {}).items()]
        body = (*self._parsed(spec["value"], path + ("value",)), path + ("value",))
        limits, calls, expander = self.limits, self._calls, self

        def run(ev, tree, text, where):
            try:
                return ev.eval(tree)
            except ExpressionError as e:
                if e.span is None:
                    e.span = expander._expr_span(where, text).at_column(e.offset)
                raise

        def impl(ev, n, args):
            if calls.depth >= limits.max_function_depth:
                raise ev.err(f"{name}() calls nest deeper than {limits.max_function_depth} "
                             "levels (a recursion without a base case? raise the limit with "
                             "--max-function-depth)", n)
            calls.count += 1
            if calls.count > limits.max_calls:
                raise ev.err(f"more than {limits.max_calls} function and template calls "
                             "(runaway recursion? raise the limit with --max-calls)", n)
            need = 1000 + FRAMES_PER_CALL * (calls.depth + 2)
            if sys.getrecursionlimit() < need:
                sys.setrecursionlimit(need)
            names = Scope(expander.global_names, dict(zip(params, args)))
            sub = Evaluator(names, None, None, ev.functions, ev.limits, ev.budget)
            calls.depth += 1
            try:
                for let_name, tree, text, where in lets:
                    names[let_name] = run(sub, tree, text, where)
                return run(sub, *body)
            finally:
                calls.depth -= 1

        return Function(name, len(params), len(params), "values", impl)

    # ------------------------------------------------------------------ let

    def with_let(self, d, path, env: Env):
        """(d without `let`, env with its names): each name may use the ones before it."""
        lets = d["let"]
        scope = env.names.copy()
        inner = env.child(scope)
        for k, v in lets.items():
            if k in CONSTANTS:
                raise ExpandError(f"'{k}' is a built-in name; pick another name",
                                  self.span(path + ("let", k), key=True))
            scope[k] = self.value(v, path + ("let", k), inner, lists=True)
        return {k: v for k, v in d.items() if k != "let"}, inner

    # ------------------------------------------------------------------ clock

    def clock_names(self) -> dict:
        """clock, frame_number, initial_clock, final_clock: from --set, or POV-Ray's defaults."""
        out = {}
        for name, default in CLOCK_DEFAULTS.items():
            v = default
            if name in self.overrides and name not in self.param_src:
                text = self.overrides.pop(name)
                try:
                    v = float(text)
                except ValueError:
                    raise ExpandError(f"--set {name}={text}: expected a number") from None
                if v != v or v in (float("inf"), float("-inf")):
                    raise ExpandError(f"--set {name}={text}: expected a finite number")
            out[name] = v
        return out

