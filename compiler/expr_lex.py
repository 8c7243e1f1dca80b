"""The expression language's tokenizer: numbers, names, strings, operators; errors at
their column (gencompile.expr parses the tokens)."""
from __future__ import annotations

import re

from .diagnostics import ExpressionError, Span

# compiled at the first tokenize (re caches it): start-up compiles no regex of ours
_TOKEN = r"""
    (?P<ws>\s+)
  | (?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<str>"(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*')
  | (?P<name>[A-Za-z_][A-Za-z_0-9]*)
  | (?P<op><=|>=|==|!=|&&|\|\||[-+*/%^<>!(),\[\]:=]|\.(?=[A-Za-z_]))
"""

_WORD_OPS = {"and": "&&", "or": "||", "not": "!"}
_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"', "'": "'"}
_ASSIGNMENT = "assignment is not part of the expression language (use '==' to compare)"


def _unquote(text: str, span, pos: int) -> str:
    """The value of a string literal: \\n \\t \\r \\\\ \\" \\' and \\uXXXX escapes."""
    out, i, body = [], 1, text
    while i < len(body) - 1:
        ch = body[i]
        if ch != "\\":
            out.append(ch)
            i += 1
            continue
        nxt = body[i + 1]
        if nxt in _ESCAPES:
            out.append(_ESCAPES[nxt])
            i += 2
        elif nxt == "u" and re.fullmatch(r"[0-9A-Fa-f]{4}", body[i + 2:i + 6]):
            out.append(chr(int(body[i + 2:i + 6], 16)))
            i += 6
        else:
            raise error_at(f"unknown escape '\\{nxt}' in a string (known: \\n \\t \\r \\\\ "
                         "\\\" \\' \\uXXXX)", span, pos + i)
    return "".join(out)


_PY_KEYWORDS = {"lambda", "import", "else", "def", "class", "while",
                "yield", "return", "exec", "eval", "is", "await", "async", "with", "del",
                "global", "nonlocal", "from", "as", "try", "except", "raise", "pass"}


def tokenize(text: str, span: Span | None):
    toks = []
    i = 0
    token = re.compile(_TOKEN, re.X)
    while i < len(text):
        m = token.match(text, i)
        if not m:
            ch = text[i]
            what = {
                ".": "attribute access ('.') is not part of the expression language",
                "'": "this string has no closing quote (on its line)",
                '"': "this string has no closing quote (on its line)",
                "{": "braces are not part of the expression language",
                "}": "braces are not part of the expression language",
                "&": "use '&&' or 'and'",
                "|": "use '||' or 'or'",
            }.get(ch, f"unexpected character {ch!r}")
            raise error_at(what, span, i)
        kind = m.lastgroup
        if kind != "ws":
            val = m.group(kind)
            if kind == "name":
                if val.startswith("__") or val in _PY_KEYWORDS:
                    raise error_at(f"'{val}' is not allowed in an expression", span, i)
                if val in _WORD_OPS:
                    kind, val = "op", _WORD_OPS[val]
            elif kind == "str":
                val = _unquote(val, span, i)
            elif kind == "num":
                end = m.end()
                if end < len(text) and (text[end].isalpha() or text[end] == "_"):
                    raise error_at(f"malformed number '{text[i:end + 1]}'", span, i)
                if end < len(text) and text[end] == ".":
                    raise error_at("attribute access ('.') is not part of the "
                                 "expression language", span, end)
            toks.append((kind, val, i))
        i = m.end()
    toks.append(("end", None, len(text)))
    return toks


def _at(span: Span | None, offset: int) -> Span | None:
    return span.at_column(offset) if span is not None else None


def error_at(msg: str, span: Span | None, offset: int) -> ExpressionError:
    """An ExpressionError at `offset` characters into the expression.

    Without a span, the offset is kept so the caller can place the error later: spans
    are only worked out when something went wrong.
    """
    e = ExpressionError(msg, _at(span, offset))
    e.offset = offset
    return e
