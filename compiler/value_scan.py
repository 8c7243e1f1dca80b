"""A fast count of the values a big scene file holds, to refuse it before parsing.

Parsing costs about two microseconds a value (every YAML event is a Python object), so
a file over `--max-values` (4 000 000) took seconds to reach its limit. Files written
out by programs use a small part of YAML: block mappings and sequences, one-line flow
lists and mappings, plain scalars. For such a file this module finds, line by line and
without building events, the value that crosses the limit, at the same line:column the
parser's count gives (the loader's tests check that on many texts). Each line is reduced
to its shape (every run of scalar characters becomes one `x`) in one C pass by the
compiled core (compiler/compiled.py), else with numpy; a file has
few shapes, so each shape's tokens are worked out once; and it repeats itself, so the
scan looks up _GROUP lines at a time, learning each group's effect from its lines once.

Anything outside that part of YAML (quotes, comments, anchors, tags, empty values,
multi-line scalars or flows, tabs, non-ASCII text ...) stops the scan at that line: the
parser then reads the file and counts as before. A mistake the parser would report
earlier in such a file is not looked for: a file over the limit is refused like a file
over the byte limit, before its contents are checked.
"""
from __future__ import annotations

_CHUNK = 4 << 20          # bytes scanned at a time (the scan stops at the limit)
_MAX_SHAPES = 20_000      # distinct (state, line shape) pairs before giving up
_GROUP = 16               # lines looked up together
_MAX_GROUPS = 20_000      # distinct (state, group) pairs learnt; others go line by line
_MAX_DEPTH = 90           # block or flow nesting (the loader refuses 200 together)
_MAX_RUN = 1000           # a simple key is at most 1024 characters in YAML
_X = ord("x")

_TABLE = bytearray(b"?" * 256)   # each byte's class (see _classes)
for _c in b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._+-":
    _TABLE[_c] = ord("x")
for _c in b" \n:,[]{}":
    _TABLE[_c] = _c
_TABLE[1] = ord("-")             # a block entry, marked before translating
_TABLE = bytes(_TABLE)
_LONG_RUN = b"x" * (_MAX_RUN + 1)


def values_limit_crossed(text: str, max_values: int):
    """(line, column), 1-based, of the value that makes `text` hold more than `max_values`
    values, as the loader counts them (keys and collections too); None when the file
    holds no more or the scan cannot tell (the parser then counts)."""
    if 2 * len(text) + 10 <= max_values or not text.isascii():
        return None   # a value takes at least half a byte: this file cannot hold more
    scan = _Scan(max_values)
    start, line, size = 0, 0, len(text)
    while start < size:
        end = text.rfind("\n", start, start + _CHUNK) + 1 if start + _CHUNK < size else size
        if end <= start:          # a line longer than a chunk
            return None
        chunk = text[start:end].encode("ascii")
        found = scan.groups(line_shapes(chunk), line)
        if found is _STOP:
            return None
        if found is not None:
            index, k = found
            real = _classes(chunk).split(b"\n")[index - line]
            return index + 1, scan.event_columns(real, k) + 1
        line += chunk.count(b"\n")
        start = end
    return None


def line_shapes(chunk: bytes) -> bytes:
    """The shapes of the chunk's lines (_shapes of its _classes), by the compiled core
    when it is built (loaded here: small files never scan)."""
    from .compiled import core

    scan = core("gencompile._scan")
    return scan.line_shapes(chunk, _MAX_RUN) if scan is not None else _shapes(_classes(chunk))


def _classes(chunk: bytes) -> bytes:
    """Each byte's class: `x` a scalar character, `-` a block entry (a dash before a
    blank), the indicators ` \\n:,[]{}` themselves, `?` anything outside the subset
    (and the line of a run of scalar characters too long to be a simple key)."""
    if b"\x01" in chunk:
        chunk = chunk.replace(b"\x01", b"?")
    if not chunk.endswith(b"\n"):
        chunk += b"\n"
    classes = chunk.replace(b"- ", b"\x01 ").replace(b"-\n", b"\x01\n").translate(_TABLE)
    at = classes.find(_LONG_RUN)
    if at >= 0:                   # the scan stops at that line
        line_start = classes.rfind(b"\n", 0, at) + 1
        classes = classes[:line_start] + b"?" + classes[at:]
    return classes


def _shapes(classes: bytes) -> bytes:
    """The classes with each run of scalar characters shortened to one `x`."""
    import numpy as np    # only files big enough to pass --max-values get here

    cls = np.frombuffer(classes, np.uint8)
    isx = cls == _X
    keep = np.ones(len(cls), bool)
    keep[1:] = ~(isx[1:] & isx[:-1])
    return cls[keep].tobytes()


class _Stop(Exception):
    pass


_STOP = _Stop()


class _Scan:
    """The block structure's state from line to line (an indentation stack, as libyaml
    keeps it) and the values counted so far."""

    def __init__(self, max_values: int):
        self.max_values = max_values
        self.total = 0
        self.state = ((), True)     # (stack of (kind, indent), a value is pending)
        self.ids = {self.state: 0}
        self.states = [self.state]
        self.moves = [{}]           # per state id: line shape -> (state id, values) or None
        self.group_moves = [{}]     # per state id: _GROUP lines' shapes -> (state id, values)
        self.shapes = 0
        self.groups_learnt = 0

    def groups(self, shapes: bytes, first: int):
        """lines() over `shapes` (the shapes of lines `first`..., joined by newlines), a
        group of _GROUP lines at a time where that group was seen from that state before."""
        import numpy as np

        ends = np.flatnonzero(np.frombuffer(shapes, np.uint8) == 10)[_GROUP - 1::_GROUP]
        cuts = [0, *(ends + 1).tolist(), len(shapes) + 1]
        sid, total, limit = self.ids[self.state], self.total, self.max_values
        moves = self.group_moves[sid]
        for g in range(len(cuts) - 1):
            group = shapes[cuts[g]:cuts[g + 1] - 1]
            move = moves.get(group)
            if move is None or total + move[1] > limit:
                self.state, self.total = self.states[sid], total
                found = self.lines(group.split(b"\n"), first + g * _GROUP)
                if found is not None:
                    return found
                if self.groups_learnt < _MAX_GROUPS:
                    self.groups_learnt += 1
                    moves[group] = (self.ids[self.state], self.total - total)
                sid, total = self.ids[self.state], self.total
            else:
                sid, total = move[0], total + move[1]
            moves = self.group_moves[sid]
        self.state, self.total = self.states[sid], total
        return None

    def lines(self, shapes: list, first: int):
        """Count `shapes` (lines `first`...): (line index, value index in that line) of
        the value crossing the limit, None if not crossed, or _STOP."""
        sid, total, limit = self.ids[self.state], self.total, self.max_values
        moves = self.moves[sid]
        for i, shape in enumerate(shapes):
            move = moves.get(shape, _STOP)
            if move is _STOP:
                self.shapes += 1
                if self.shapes > _MAX_SHAPES:
                    return _STOP
                move = moves[shape] = self._move(sid, shape)
            if move is None:
                return _STOP
            if total + move[1] > limit:
                self.state = self.states[sid]
                return first + i, limit - total
            if move[0] != sid:
                sid = move[0]
                moves = self.moves[sid]
            total += move[1]
        self.state, self.total = self.states[sid], total
        return None

    def _move(self, sid: int, shape: bytes):
        after = _advance(self.states[sid], _tokens(shape.decode("ascii")))
        if after is None:
            return None
        state, events = after
        if state not in self.ids:
            self.ids[state] = len(self.states)
            self.states.append(state)
            self.moves.append({})
            self.group_moves.append({})
        return self.ids[state], len(events)

    def event_columns(self, real_line: bytes, k: int) -> int:
        """The 0-based column of the `k`-th value (0-based) of a line, from its classes."""
        _, events = _advance(self.state, _tokens(real_line.decode("ascii")))
        return events[k]


def _tokens(s: str):
    """A line's tokens: ([(kind, column)], pending) with kinds `D` (a block entry), `K`
    (a key), `V` (a value: a scalar or a flow collection's start); pending when it ends
    with a key whose value comes on later lines. () for a blank line; None outside the
    subset."""
    n = len(s)
    i = _skip(s, 0)
    if i == n:
        return ()
    tokens = []
    while i < n and s[i] == "-":
        tokens.append(("D", i))
        i = _skip(s, i + 1)
        if i == n:
            return None           # `-` with nothing after: an empty value
    if s[i] == "x":
        j = i
        while j < n and s[j] == "x":
            j += 1
        if j < n and s[j] == ":":
            if j + 1 < n and s[j + 1] != " ":
                return None
            tokens.append(("K", i))
            i = _skip(s, j + 1)
            if i == n:
                return tokens, True
    if not tokens:
        return None               # a line that is only a value
    if s[i] in "[{":
        i = _flow(s, i, tokens, 0)
        if i < 0:
            return None
    elif s[i] == "x":
        tokens.append(("V", i))
        while i < n and s[i] in "x ":
            i += 1
    else:
        return None
    return (tokens, False) if i == n else None


def _skip(s: str, i: int) -> int:
    n = len(s)
    while i < n and s[i] == " ":
        i += 1
    return i


def _flow(s: str, i: int, tokens: list, depth: int) -> int:
    """Tokens of the flow value at `i`; the index of what follows it (blanks skipped),
    or -1 outside the subset."""
    n = len(s)
    if depth > _MAX_DEPTH or i >= n:
        return -1
    c = s[i]
    tokens.append(("V", i))
    if c == "x":                  # a plain scalar, maybe of several words
        while True:
            while i < n and s[i] == "x":
                i += 1
            i = _skip(s, i)
            if i >= n or s[i] != "x":
                return i
    if c not in "[{":
        return -1
    close = "]" if c == "[" else "}"
    i = _skip(s, i + 1)
    if i < n and s[i] == close:
        return _skip(s, i + 1)
    while True:
        if c == "{":              # key: one run of scalar characters, ': '
            if i >= n or s[i] != "x":
                return -1
            tokens.append(("V", i))
            while i < n and s[i] == "x":
                i += 1
            if i + 1 >= n or s[i] != ":" or s[i + 1] != " ":
                return -1
            i = _skip(s, i + 1)
        i = _flow(s, i, tokens, depth + 1)
        if i < 0 or i >= n:
            return -1
        if s[i] == close:
            return _skip(s, i + 1)
        if s[i] != ",":
            return -1
        i = _skip(s, i + 1)
        if i >= n or s[i] == close:
            return -1             # a trailing comma


def _advance(state, line):
    """(state after the line, column of each value it adds, in the parser's order), or
    None where the block structure leaves the subset (or is a YAML error)."""
    stack, pending = state
    if line == ():
        return state, []
    if line is None:
        return None
    tokens, ends_pending = line
    stack = list(stack)
    events = []
    kind, col = tokens[0]
    if pending:
        indent = stack[-1][1] if stack else -1
        if kind == "D" and col == indent and stack and stack[-1][0] == "M":
            stack.append(("I", col))           # an indentless sequence under a key
            events.append(col)
            rest = tokens[1:]
        elif col > indent:
            rest = tokens
        else:
            return None                        # the key's value is empty
    else:
        while stack and stack[-1][1] > col:
            stack.pop()
        if not stack or stack[-1][1] != col:
            return None
        top = stack[-1][0]
        if top == "I" and kind == "K":
            stack.pop()
            top = "M"
        if (top == "M") != (kind == "K"):
            return None
        if kind == "K":
            events.append(col)
        rest = tokens[1:]
    for kind, col in rest:
        if kind == "V":
            events.append(col)
            continue
        stack.append(("M" if kind == "K" else "S", col))
        events.append(col)                     # the block collection's start
        if kind == "K":
            events.append(col)                 # its first key
    if len(stack) > _MAX_DEPTH:
        return None
    return (tuple(stack), ends_pending), events
