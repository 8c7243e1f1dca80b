"""The number tokens of a text, found and read as columns with numpy (literal_text's
tokenizer).

A number token is a run of `0-9.eE+-` holding a digit, standing between YAML separators
(` [{,` or a line's start before it, ` ,]}` or its end after it). `number_tokens` gives
the text's skeleton (each token one byte MARK) and the tokens' positions (`Tokens`);
`Tokens.values` reads them as floats, a column at a time, and checks JSON's grammar on
each (`+1`, `1.`, `.5`, `010` are refused; an exponent must have YAML's form, `1.0e+5`).
A text outside what the fast path reads raises Unfit.

With the compiled core (gencompile._scan, see compiler/compiled.py) both are one pass in
C, which finds the same tokens and values; the numpy code is the fallback and the
reference the tests compare it with.
"""
from __future__ import annotations

import re

import numpy as np

from .compiled import core

MARK = 1   # the byte a number token becomes in a skeleton


class Unfit(Exception):
    """The text is outside what the fast path reads."""


def _flags() -> tuple:
    flags = np.zeros(256, np.uint8)
    for bit, chars in ((1, b"0123456789.eE+-"), (2, b"0123456789"), (8, b"eE"),
                       (16, b"&*!#'\"|>%@`?\\" + bytes(range(32)) + bytes(range(127, 256)))):
        flags[list(chars)] |= bit
    flags[10] = 0                     # a newline is in
    before, after = np.zeros(256, bool), np.zeros(256, bool)
    before[list(b" [{,\n")] = True
    after[list(b" ,]}\n")] = True
    return flags, before, after


_FLAGS, _BEFORE, _AFTER = _flags()
_NUMBER, _DIGIT, _EXP, _OUT = 1, 2, 8, 16   # _OUT: outside the subset


def _table(chars: bytes) -> bytes:
    """A bytes.translate table: 1 for `chars`, 0 for every other byte."""
    return bytes(int(c in chars) for c in range(256))


_ALLOWED = bytes(c for c in range(256) if not _FLAGS[c] & _OUT)   # deleted: what remains is out
_NUMBER_ALL = _table(b"0123456789.eE+-")
# The same with e and E not number characters: in text where no e or E touches a number
# character, the e and E of words such as `sphere` are in no token, and leaving them out
# of the runs makes far fewer runs.
_NUMBER_NO_EXP = _table(b"0123456789.+-")
_IS_DIGIT = _table(b"0123456789")
_IS_E = _table(b"eE")
_BEFORE_BYTES = _BEFORE.astype(np.uint8).tobytes()
_AFTER_BYTES = _AFTER.astype(np.uint8).tobytes()


def _lookup(table: bytes, values: np.ndarray) -> np.ndarray:
    """table[v] for each byte v of `values`, as bools (a translate: no index array)."""
    return np.frombuffer(values.tobytes().translate(table), bool).copy()


def _has(table: bytes, values: np.ndarray) -> bool:
    """Whether table[v] is set for some byte v of `values`."""
    return b"\x01" in values.tobytes().translate(table)
_POWERS = 10.0 ** np.arange(23)
_K_OTHER, _K_DIGIT, _K_DOT, _K_MINUS, _K_PLUS, _K_EXP = range(6)
_KIND = np.zeros(256, np.uint8)
_KIND[list(b"0123456789")] = _K_DIGIT
_KIND[ord(".")], _KIND[ord("-")], _KIND[ord("+")] = _K_DOT, _K_MINUS, _K_PLUS
_KIND[list(b"eE")] = _K_EXP
_KIND_BYTES = _KIND.tobytes()
_DIGIT_VALUE = np.where(_KIND == _K_DIGIT, np.arange(256) - 48, 0).astype(np.uint8).tobytes()
_STRICT = re.compile(rb"-?(?:0|[1-9][0-9]*)\.[0-9]+[eE][-+][0-9]+")


_SCAN = core("gencompile._scan")


def number_tokens(raw: bytes, starts: list | None = None):
    """(skeleton text, number tokens) of ASCII text: each number token (a run of
    `0-9.eE+-` holding a digit, between YAML separators) becomes one byte MARK in the
    skeleton. An int and a float may share a skeleton: JSON, like YAML, reads a token with
    a dot as a float, without as an int. Every token must have JSON's grammar (an
    exponent also YAML's form), else Unfit. `starts`, when given, gets each token's start."""
    if _SCAN is None:
        return number_tokens_numpy(raw, starts)
    try:
        masked, found = _SCAN.scan(raw)
    except ValueError:
        raise Unfit from None
    tokens = _compiled_tokens(raw, found)
    if starts is not None:
        starts.extend(tokens.s.tolist())
    return masked, tokens


def _compiled_tokens(raw: bytes, found: tuple) -> "Tokens":
    """The core's tokens; read without positions, their places are found again if asked."""
    s, e, exponents, values, integer = found
    tokens = Tokens(raw, _array(s, np.int64), _array(e, np.int64), exponents)
    tokens.read = np.frombuffer(values, np.float64), _array(integer, bool)
    return tokens


def _array(data, dtype):
    return None if data is None else np.frombuffer(data, dtype)


def list_items(raw: bytes, head: bytes, positions: bool = True):
    """A block list's items, cut at each `head` (a newline, the list's indent and `- `;
    `raw` starts at the first item's indent): (the distinct skeletons in the order they
    first come, each without its `- ` and the last without its final newline; each item's
    skeleton id; where each item starts in `raw`; the newlines before each; the newlines
    of `raw`; the Tokens). Unfit as number_tokens. Without `positions` the compiled core
    keeps only the tokens' values: their places are found again when asked for (Tokens.s),
    and their int/float flags are not given."""
    if _SCAN is None:
        return list_items_numpy(raw, head)
    try:
        kinds, group, starts, lines, newlines, found = _SCAN.items(raw, head, positions)
    except ValueError:
        raise Unfit from None
    return (kinds, np.frombuffer(group, np.int64), np.frombuffer(starts, np.int64),
            np.frombuffer(lines, np.int64), newlines, _compiled_tokens(raw, found))


def list_items_numpy(raw: bytes, head: bytes):
    """list_items in numpy and Python, without the compiled core."""
    masked, tokens = number_tokens_numpy(raw)
    skeletons = masked.split(head)
    skeletons[0] = skeletons[0][len(head) - 1:]
    del masked
    if skeletons[-1].endswith(b"\n"):      # the other items' newlines went with the split
        skeletons[-1] = skeletons[-1][:-1]
    n = len(skeletons)
    ids = {k: i for i, k in enumerate(dict.fromkeys(skeletons))}     # in document order
    group = np.fromiter(map(ids.__getitem__, skeletons), np.int64, n)
    del skeletons
    b = np.frombuffer(raw, np.uint8)
    newlines = np.flatnonzero(b == 10)
    after = newlines[newlines + len(head) <= len(b)]
    heads = np.ones(len(after), bool)
    for k, c in enumerate(head[1:], 1):
        heads &= b[after + k] == c
    if int(heads.sum()) != n - 1:
        raise Unfit
    starts = np.zeros(n, np.int64)
    starts[1:] = after[heads] + 1
    lines = np.zeros(n, np.int64)
    lines[1:] = np.flatnonzero(heads) + 1
    return list(ids), group, starts, lines, len(newlines), tokens


def number_tokens_numpy(raw: bytes, starts: list | None = None):
    """number_tokens in numpy, without the compiled core: the tokens' values are read
    (and their grammar checked) when Tokens.values is called."""
    if raw.translate(None, _ALLOWED):
        raise Unfit                            # a byte outside the subset
    b = np.frombuffer(raw, np.uint8)
    size = len(b)
    if not size:
        return raw, Tokens(raw, np.zeros(0, np.int64), np.zeros(0, np.int64), False)
    isnum = np.frombuffer(raw.translate(_NUMBER_NO_EXP), bool)
    scratch = np.empty(size, bool)             # fresh memory costs: one buffer, reused
    s, e = _runs(isnum, size, scratch)
    # An e or E beside a number character stands just before or after one of these runs.
    exponents = bool(_has(_IS_E, b[s[s > 0] - 1]) or _has(_IS_E, b[e[e < size]]))
    if exponents:                               # then e and E are number characters too
        isnum = np.frombuffer(raw.translate(_NUMBER_ALL), bool)
        s, e = _runs(isnum, size, scratch)
    if len(s) == 0:
        return raw, Tokens(raw, s, e, False)
    # A run is a token when it holds a digit and stands between separators.
    ok = _lookup(_IS_DIGIT, b[s])
    length = e - s
    todo = np.flatnonzero(~ok & (length > 1))
    j = 1
    while len(todo):                            # runs whose first j bytes are no digit
        hit = _lookup(_IS_DIGIT, b[s[todo] + j])
        ok[todo[hit]] = True
        j += 1
        todo = todo[~hit & (length[todo] > j)]
    ok &= _lookup(_BEFORE_BYTES, b[np.maximum(s - 1, 0)]) | (s == 0)
    ok &= _lookup(_AFTER_BYTES, b[np.minimum(e, size - 1)]) | (e == size)
    keep = np.logical_not(isnum, out=scratch)
    del isnum, scratch
    if not ok.all():                            # runs that are no token stay as they are
        rs, re_ = s[~ok], e[~ok]
        rlen = re_ - rs
        for j in range(int(rlen.max())):
            keep[rs[rlen > j] + j] = True
        s, e = s[ok], e[ok]
    if len(s) == 0:
        return raw, Tokens(raw, s, e, False)
    keep[s] = True
    tokens = Tokens(raw, s, e, exponents)
    if starts is not None:
        starts.extend(s.tolist())
    masked = b[keep]
    del keep
    dropped = e - s - 1                         # bytes of each token that go
    masked[s - (np.cumsum(dropped) - dropped)] = MARK
    return masked.tobytes(), tokens


def _runs(isnum: np.ndarray, size: int, scratch: np.ndarray) -> tuple:
    """(starts, ends) of the runs of True in `isnum`; `scratch`: size bools to use."""
    edges = np.not_equal(isnum[1:], isnum[:-1], out=scratch[:size - 1])
    bounds = np.flatnonzero(edges)
    bounds += 1
    if isnum[0]:
        bounds = np.concatenate(([0], bounds))
    if isnum[-1]:
        bounds = np.concatenate((bounds, [size]))
    return bounds[0::2], bounds[1::2]


class Tokens:
    """The number tokens of a text: token k is raw[s[k]:e[k]] (s and e found again, by a
    second pass of the core, when it read the values only)."""

    def __init__(self, raw: bytes, s, e, exponents: bool):
        self.raw, self._s, self._e, self.exponents = raw, s, e, exponents
        self.read = None          # (values, integer), when the compiled core read them

    @property
    def s(self) -> np.ndarray:
        return self._placed()[0]

    @property
    def e(self) -> np.ndarray:
        return self._placed()[1]

    def _placed(self) -> tuple:
        if self._s is None:
            _, found = number_tokens(self.raw)
            self._s, self._e = found.s, found.e
        return self._s, self._e

    def __len__(self):
        return len(self.read[0]) if self.read is not None else len(self.s)

    def columns(self) -> np.ndarray:
        """(widest, tokens) bytes: row j holds each token's byte j, or 0 past its end."""
        b = np.frombuffer(self.raw, np.uint8)
        length = self.e - self.s
        width = int(length.max()) if len(length) else 1
        cols = np.empty((width, len(self.s)), np.uint8)
        at = self.s.copy()
        for j in range(width):
            np.take(b, at, out=cols[j], mode="clip")
            cols[j][length <= j] = 0
            at += 1
        return cols

    def texts(self) -> list:
        """Each token as bytes."""
        cols = self.columns()
        return _as_strings(cols).tolist() if cols.shape[1] else []

    def values(self):
        """(values as floats, integer: True where a token has neither dot nor exponent)
        of tokens checked for JSON's grammar (and YAML's form of an exponent), else Unfit."""
        if self.read is not None:
            return self.read
        cols = self.columns()
        width, rows = cols.shape
        if not rows:
            return np.zeros(0), np.zeros(0, bool)
        length = self.e - self.s
        text = cols.tobytes()
        kind = np.frombuffer(text.translate(_KIND_BYTES), np.uint8).reshape(cols.shape)
        digit_value = np.frombuffer(text.translate(_DIGIT_VALUE), np.uint8).reshape(cols.shape)
        neg = kind[0] == _K_MINUS
        exponents = self.exponents and (b"e" in text or b"E" in text)
        if not exponents and (b"+" in text or text.count(b"-") != int(neg.sum())):
            raise Unfit                  # a plus, or a minus after a token's start
        mantissa = np.zeros(rows, np.int64)
        scale = np.zeros(rows, np.int64)
        dots = np.zeros(rows, np.int8)
        first = np.where(neg, kind[1] if width > 1 else 0, kind[0])
        lead_zero = np.where(neg, digit_value[1] if width > 1 else 1, digit_value[0]) == 0
        lead_zero &= np.where(neg, kind[1] if width > 1 else 0, kind[0]) == _K_DIGIT
        for j in range(width):
            k = kind[j]
            is_digit = k == _K_DIGIT
            np.multiply(mantissa, 10, out=mantissa, where=is_digit)
            mantissa += digit_value[j]
            scale += is_digit & (dots > 0)
            dots += k == _K_DOT
        at = np.arange(rows)
        bad = first != _K_DIGIT
        bad |= kind[length - 1, at] != _K_DIGIT
        bad |= dots > 1
        if width > 1:                     # 0 then more: only `0.` may follow
            after = kind[np.minimum(neg + 1, width - 1), at]
            bad |= lead_zero & (length > neg + 1) & (after != _K_DOT)
        integer = dots == 0
        if exponents:
            has_exp = (kind == _K_EXP).any(axis=0)
            bad |= (kind == _K_PLUS).any(axis=0)
            if width > 1:
                bad |= (kind[1:] == _K_MINUS).any(axis=0)
            bad &= ~has_exp               # those are checked whole, below
            integer &= ~has_exp
            strings = _as_strings(cols)
            for k in np.flatnonzero(has_exp):     # only the form YAML reads
                if not _STRICT.fullmatch(strings[k]):
                    raise Unfit
        if bad.any():
            raise Unfit
        if exponents or int((length - neg - (dots > 0)).max()) > 15:
            with np.errstate(over="ignore"):         # 1.0e+999 is inf, as float() reads it
                return _as_strings(cols).astype(np.float64), integer
        # At most 15 digits: mantissa and power of ten are exact doubles, and their
        # quotient is the correctly rounded value (what float() of the text gives).
        out = mantissa.astype(np.float64)
        out /= _POWERS[scale]
        np.negative(out, out=out, where=neg)
        return out, integer


def _as_strings(cols: np.ndarray) -> np.ndarray:
    """The tokens of `Tokens.columns` as a bytes array (each without its padding)."""
    return np.ascontiguousarray(cols.T).view("S%d" % cols.shape[0]).ravel()
