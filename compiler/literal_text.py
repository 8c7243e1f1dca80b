"""A text-level fast path for long literal `objects:` lists (files written object by object).

A point cloud or another program's export is a long list of items that differ only in
their numbers. Building each through libyaml's event stream costs a Python event per
value. Here the top-level `objects:` list is cut into items by indentation, every number
token is masked (the item's "skeleton", gencompile.literal_tokens), and each distinct
skeleton is parsed ONCE by the real loader. No dict is built per item: the tokens stay
positions in the text and are read as number columns (in one C pass by the compiled
core, literal_tokens.list_items, else by numpy); `checked` validates each
skeleton's representative and the columns against the schema; the literal runs read the
columns (LiteralList). An item's data is built (json.loads of its skeleton's JSON with
its own tokens put back) only when it is asked for (LiteralItems), and all of them only
when the plain validation must give a diagnostic. Positions are left lazy too: the
Document re-parses one item (with its line offset) when a diagnostic asks where
something inside it stands.

The representative parse must show an int or float value at the start of each of its
tokens, of the type and value JSON reads from the token, and no other number: then
every item of its skeleton, which differs only in such tokens, has the same structure.
JSON's grammar is the guard for the other items' tokens (checked on the columns): it
refuses `+1`, `1.`, `.5`, `010`, `1_000`, `1:30` (which YAML 1.1 reads otherwise), and a
token with an exponent must have YAML's form (`1.0e+5`; `1e5` is a string). Anything
else (comments, quotes, anchors, aliases, tags, block scalars, tabs, non-ASCII text, a
load error, more than MAX_SKELETONS skeletons) leaves the whole file to the normal path,
which then gives every diagnostic.
`ENABLED = False` (or GENCOMPILE_SLOW_LOAD=1 in the environment) turns this path off.
"""
from __future__ import annotations

import contextlib
import gc
import json
import os
import re
from array import array

import numpy as np

from .compiled import core
from .literal_tokens import MARK as _MARK, Tokens, Unfit as _Unfit, list_items, \
    number_tokens as _tokens
from .loader import LazyList

ENABLED = os.environ.get("GENCOMPILE_SLOW_LOAD", "") in ("", "0")
MIN_ITEMS = 64            # shorter lists gain nothing
MAX_SKELETONS = 256       # distinct item shapes parsed one by one before giving up
MAX_ITEM_DEPTH = 150      # nesting inside an item (the loader refuses 200 in all)

_OBJECTS = re.compile(r"^objects:[ ]*\n", re.M)
_SCAN = core("gencompile._scan")   # finds the list's end and items in C, or None
_LAZY = -2   # Document.sub of an item whose insides are placed on request


NEAR_LIMIT = object()     # load_literal's answer for a list that may hold too many values


class _NearLimit(Exception):
    """The list may hold more values than the limit allows."""


def load_literal(text: str, file: str, limits: tuple, under_limit: bool = False,
                 encoded: bytes | None = None):
    """The Document of `text` through the fast path, or None when the normal path must
    read it (it then gives every diagnostic), or NEAR_LIMIT when its values, guessed from
    its first item, are near or over the limit: the value scan then looks, and if the file
    is under it, asks again with `under_limit`. `encoded`: the bytes `text` was decoded
    from, if at hand (read in place when the text is ASCII)."""
    from .diagnostics import LoadError
    from .loader import _AskPyYAML
    import yaml
    if not under_limit and looks_far_over(text, limits[0]):
        return NEAR_LIMIT
    try:
        return _load(text, file, limits, under_limit, encoded)
    except _NearLimit:
        return NEAR_LIMIT
    except (LoadError, _AskPyYAML, yaml.YAMLError, _Unfit, RecursionError, ValueError):
        return None


def looks_far_over(text: str, max_values: int) -> bool:
    """Whether the `objects:` list's first item, as many times as the text after it has
    room for, holds more than 1.25 times `max_values` values (a guess, made without scanning
    the text: the value scan decides)."""
    found = _first_item(text)
    if found is None:
        return False
    start, indent = found
    end = text.find("\n" + " " * indent + "- ", start)
    if end < 0:
        return False
    first = text[start:end + 1]
    return (len(text) - start) / len(first) * _values_about(first) > 1.25 * max_values


def _values_about(item: str) -> int:
    return sum(item.count(c) for c in (": ", ",", "[", "{", "- "))


def _first_item(text: str):
    """(start, indent) of the top-level `objects:` block list's first item, or None."""
    m = _OBJECTS.search(text)
    if m is None:
        return None
    start = m.end()
    while True:                       # blank lines before the first item
        nl = text.find("\n", start)
        if nl < 0 or text[start:nl].strip(" "):
            break
        start = nl + 1
    line_end = text.find("\n", start)
    first = text[start:line_end if line_end >= 0 else len(text)]
    indent = len(first) - len(first.lstrip(" "))
    if not first[indent:].startswith("- "):
        return None
    return start, indent


def _region(text: str, ascii_bytes=None):
    """(start, end, indent) of the top-level `objects:` block list's items, or None.
    `ascii_bytes`: the text's bytes, when it is ASCII and the compiled core is built."""
    found = _first_item(text)
    if found is None:
        return None
    start, indent = found
    if ascii_bytes is not None:
        end = _SCAN.region_end(ascii_bytes, start, indent)
    else:
        pad = " " * indent
        end_re = re.compile(r"\n(?!%s- | %s|[ ]*\n|[ ]*\Z)" % (pad, pad))
        e = end_re.search(text, start)
        end = len(text) if e is None else e.start() + 1
    if end < len(text) and text[end] == " ":
        return None                   # a line less indented than the items, not at 0
    return start, end, indent


def _load(text: str, file: str, limits: tuple, under_limit: bool, encoded):
    from .loader import _CParser, _build

    # An ASCII file's bytes are its text's characters: the core reads them in place.
    ascii_bytes = encoded if _SCAN is not None and encoded is not None and text.isascii() \
        and len(encoded) == len(text) else None
    found = _region(text, ascii_bytes)
    if found is None:
        raise _Unfit
    start, end, indent = found
    head_text = "\n" + " " * indent + "- "
    if ascii_bytes is not None:
        count = _SCAN.count_heads(ascii_bytes, start, end, head_text.encode()) + 1
    else:
        count = text.count(head_text, start, end) + 1
    if count < MIN_ITEMS:
        raise _Unfit
    first = text[start:text.find(head_text, start, end) + 1]
    guess = _values_about(first)
    if count * guess > 0.8 * limits[0] and not under_limit:
        raise _NearLimit              # the scan finds where the limit is crossed, if it is
    if ascii_bytes is not None:
        raw = memoryview(ascii_bytes)[start:end]
    else:
        raw = text[start:end].encode("ascii")   # non-ASCII: a UnicodeError, the normal path
    kinds, group, starts, item_lines, newlines, tokens = list_items(raw, head_text.encode(),
                                                                    positions=False)
    n = len(group)
    if n < MIN_ITEMS or len(kinds) > MAX_SKELETONS:
        raise _Unfit
    holes = np.array([k.count(_MARK) for k in kinds], np.int64)
    if int(holes[group].sum()) != len(tokens):
        raise _Unfit
    objects_line = text.count("\n", 0, _OBJECTS.search(text).start())
    item_lines = item_lines + text.count("\n", 0, start)
    ends = np.empty(n, np.int64)
    ends[:-1] = starts[1:]
    ends[-1] = len(raw)
    starts = starts + start
    ends += start
    firsts = np.full(len(kinds), n, np.int64)
    np.minimum.at(firsts, group, np.arange(n))

    # The document without the list (its lines left blank, so every line keeps its number).
    rest = text[:start] + "\n" * newlines + text[end:]
    main = _build(_CParser(rest), rest, file, limits, libyaml=True)
    main.text = text
    data = main.data
    if type(data) is not dict or "objects" not in data or data["objects"] is not None:
        raise _Unfit
    j = main.root_block + 2 * list(data).index("objects") + 1
    if main.root_block <= 0 or main.pos[j - 1] != objects_line << 32:
        raise _Unfit

    reps = [_representative(text, file, int(starts[i]), int(ends[i])) for i in firsts]
    counts = np.bincount(group, minlength=len(reps))
    written = main.written + sum(int(c) * r.written for c, r in zip(counts, reps))
    if written > limits[0]:
        raise _Unfit                  # the normal path says where the limit is crossed

    tokens_as_floats, _ = tokens.values()
    items = LiteralItems(reps, group, tokens, holes[group], starts, ends, start)
    rel = np.array([r.value_pos for r in reps], np.int64)[group]
    packed = ((item_lines + (rel >> 32)) << 32) | (rel & 0xFFFFFFFF)
    block = len(main.pos)
    main.pos.frombytes(packed.tobytes())
    main.sub.frombytes(np.array([_LAZY if r.container else 0 for r in reps],
                                np.int64)[group].tobytes())
    main.pos[j] = (int(item_lines[0]) << 32) | indent     # a block list starts at its `-`
    main.sub[j] = block
    data["objects"] = items
    main.written = written
    main.lazy = LazyItems(block, starts, ends, item_lines)
    main.literal_lists = [LiteralList(items, group, firsts, tokens_as_floats, holes[group])]
    return main


class _Rep:
    """One skeleton's representative: its JSON pieces and where its value stands."""

    def __init__(self, value, pieces, tail, value_pos, container, written):
        self.value, self.pieces, self.tail, self.value_pos = value, pieces, tail, value_pos
        self.container, self.written = container, written


def _representative(text: str, file: str, start: int, end: int) -> _Rep:
    from .loader import _CParser, _build

    item_text = text[start:end]
    doc = _build(_CParser(item_text), item_text, file, libyaml=True)
    (value,) = doc.data
    numbers = []
    _numbers(doc, value, int(doc.pos[doc.root_block]), int(doc.sub[doc.root_block]), numbers, 0)
    lines = _line_starts(item_text)
    at = []
    _, found = _tokens(item_text.encode("ascii"), at)
    tokens = found.texts()
    if [lines[p >> 32] + (p & 0xFFFFFFFF) for p, _ in numbers] != at:
        raise _Unfit
    for (_, v), tok in zip(numbers, tokens):
        expect = json.loads(tok)      # strict: no `+`, no leading zero, digits by the dot
        if type(v) is not type(expect) or v != expect:
            raise _Unfit
    pieces, tail = [], [""]
    _json_pieces(value, pieces, tail)
    return _Rep(value, pieces, tail[0], int(doc.pos[doc.root_block]), type(value) in (list, dict),
                doc.written - 1)


def _line_starts(s: str) -> list:
    out = [0]
    i = s.find("\n")
    while i >= 0:
        out.append(i + 1)
        i = s.find("\n", i + 1)
    return out


def _numbers(doc, value, packed: int, block: int, out: list, depth: int) -> None:
    """(position, value) of every int/float value inside `value`, in document order."""
    if depth > MAX_ITEM_DEPTH:
        raise _Unfit
    t = type(value)
    if t is int or t is float:
        out.append((packed, value))
    elif t is list:
        for i, v in enumerate(value):
            _numbers(doc, v, doc.pos[block + i], doc.sub[block + i], out, depth + 1)
    elif t is dict:
        for k, (key, v) in enumerate(value.items()):
            _numbers(doc, v, doc.pos[block + 2 * k + 1], doc.sub[block + 2 * k + 1], out,
                     depth + 1)
    elif block < 0:
        raise _Unfit                  # an alias


def _json_pieces(value, pieces: list, current: list) -> None:
    """The JSON text of `value` cut at each number: pieces[k] is the text before number
    k; `current[0]` the text written since the last number."""
    t = type(value)
    if t is int or t is float:
        pieces.append(current[0])
        current[0] = ""
    elif t is list:
        current[0] += "["
        for i, v in enumerate(value):
            if i:
                current[0] += ","
            _json_pieces(v, pieces, current)
        current[0] += "]"
    elif t is dict:
        current[0] += "{"
        for i, (k, v) in enumerate(value.items()):
            current[0] += ("," if i else "") + json.dumps(k) + ":"
            _json_pieces(v, pieces, current)
        current[0] += "}"
    elif value is None or t is bool or t is str:
        current[0] += json.dumps(value)
    else:
        raise _Unfit


def _forms(reps: list) -> list:
    """Each skeleton's JSON as a format: piece0 %s piece1 %s ... piece(m-1) %s tail."""
    return [b"".join(p.encode().replace(b"%", b"%%") + b"%s" for p in r.pieces)
            + r.tail.encode().replace(b"%", b"%%") for r in reps]


class LiteralItems(LazyList):
    """The items of a list the fast path read, each built (as today, by json.loads of its
    skeleton's JSON with its own number tokens) only when it is asked for: the literal
    runs read the number columns instead (LiteralList), and `checked` validates the
    items by their columns. `materialize()` builds them all, as a plain list."""

    def __init__(self, reps: list, group: np.ndarray, tokens: Tokens, holes: np.ndarray,
                 starts: np.ndarray, ends: np.ndarray, base: int):
        self.reps, self.group, self.tokens = reps, group, tokens
        self.starts, self.ends, self.base = starts, ends, base   # tokens.raw is text[base:]
        self.offsets = np.zeros(len(group) + 1, np.int64)
        np.cumsum(holes, out=self.offsets[1:])
        self.forms = _forms(reps)
        self.built: dict = {}

    def __len__(self) -> int:
        return len(self.group)

    def __getitem__(self, i):
        if isinstance(i, slice):
            return [self[k] for k in range(*i.indices(len(self)))]
        i = range(len(self))[i]              # an IndexError past the end
        item = self.built.get(i)
        if item is None:          # its tokens, found in its own text
            a, b = int(self.starts[i]) - self.base, int(self.ends[i]) - self.base
            _, found = _tokens(bytes(self.tokens.raw[a:b]))
            texts = tuple(found.texts())       # the same tokens as in the whole list's text
            item = self.built[i] = json.loads(self.forms[int(self.group[i])] % texts)
        return item

    def __iter__(self):
        return (self[i] for i in range(len(self)))

    def __eq__(self, other):
        if isinstance(other, (list, LiteralItems)):
            return len(self) == len(other) and all(a == b for a, b in zip(self, other))
        return NotImplemented

    __hash__ = None

    def materialize(self) -> list:
        """Every item, in a plain list (those already built kept)."""
        out = _items(self.reps, self.group, self.tokens.texts())
        for i, item in self.built.items():
            out[i] = item
        return out


def checked(doc, compiled_check, root: dict, quick=None) -> bool:
    """True when the whole of `doc` is valid under the schema `root`, its fast-path lists
    checked by their skeletons (each representative by `compiled_check`, in the document
    with the list cut to them) and their number columns (schema_fast.ColumnCheck, asking
    `quick`, a schema_quick.QuickCheck, before jsonschema-rs).
    Otherwise (or when that cannot be worked out) every list is made a plain list of
    its items, for the usual validation and its diagnostics, and False is returned."""
    from .schema_fast import ColumnCheck, Undecided

    lists = getattr(doc, "literal_lists", ())
    data = doc.data
    try:
        if len(lists) != 1 or type(data) is not dict or data.get("objects") is not lists[0].items:
            raise Undecided("not one fast-path list at objects")
        known = lists[0]
        items = known.items
        head = dict(data)
        head["objects"] = [r.value for r in items.reps]
        if compiled_check(head) and _columns_valid(ColumnCheck(root, quick), _items_schema(root),
                                                   known, items.reps):
            return True
    except Undecided:
        pass
    make_plain(doc)
    return False


def make_plain(doc) -> None:
    """Make each of `doc`'s fast-path lists a plain list of its items (for validation
    item by item); the literal runs still read its columns."""
    data = doc.data
    for known in getattr(doc, "literal_lists", ()):
        if isinstance(known.items, LiteralItems):
            plain = known.items.materialize()
            if type(data) is dict and data.get("objects") is known.items:
                data["objects"] = plain
            known.items = plain


def _items_schema(root):
    """The schema of every item of `objects`, when nothing else at the top level looks
    at that list, else Undecided."""
    from .schema_fast import Undecided, _ANNOTATIONS

    if not isinstance(root, dict) or set(root) - _ANNOTATIONS - {
            "$id", "type", "properties", "required", "additionalProperties"}:
        raise Undecided("the top level")
    objects = root.get("properties", {}).get("objects")
    if not isinstance(objects, dict) or set(objects) - _ANNOTATIONS - {"type", "items"} \
            or objects.get("type", "array") != "array" or "items" not in objects:
        raise Undecided("objects")
    return objects["items"]


def _columns_valid(check, schema, known, reps) -> bool:
    order = np.argsort(known.group, kind="stable") if len(reps) > 1 else None
    counts = np.bincount(known.group, minlength=len(reps))
    at = 0
    for g, rep in enumerate(reps):
        if order is None:             # one skeleton: the numbers are its table, row by row
            table = known.numbers.reshape(len(known.group), -1)
            width = table.shape[1]
        else:
            members = order[at:at + counts[g]]
            at += counts[g]
            width = int(known.offsets[members[0] + 1] - known.offsets[members[0]])
            table = known.numbers[known.offsets[members][:, None] + np.arange(width)]
        ok = check.valid(schema, rep.value, [table[:, k] for k in range(width)])
        if ok is False or (ok is not True and not ok.all()):
            return False
    return True


def _items(reps: list, group: np.ndarray, tokens: list) -> list:
    """The items' data: each skeleton's JSON with the items' number tokens put back
    (one %-format per stretch of items of one skeleton), read by json.loads in one call."""
    forms = [f + b"," for f in _forms(reps)]
    holes = np.array([len(r.pieces) for r in reps], np.int64)
    edges = np.flatnonzero(np.diff(group)) + 1
    bounds = np.concatenate(([0], edges, [len(group)])).tolist()
    firsts = np.zeros(len(group) + 1, np.int64)
    np.cumsum(holes[group], out=firsts[1:])
    at = firsts[bounds].tolist()           # each stretch's first token
    del firsts
    parts = [(forms[g] * (b - a)) % tuple(tokens[t:u])
             for a, b, g, t, u in zip(bounds[:-1], bounds[1:], group[bounds[:-1]].tolist(),
                                      at[:-1], at[1:])]
    text = b"[" + b"".join(parts)[:-1] + b"]"
    del parts
    return _without_gc(json.loads, text)


def _without_gc(function, *args):
    """function(*args) with the cyclic garbage collector paused: building a million
    containers (none of them in a cycle) otherwise starts collections that walk every
    container built so far, again and again, and take most of the time. What it built
    goes straight to the collector's oldest generation (a freeze and an unfreeze, which
    also reset the young generations' counts), skipping the walks of the young ones."""
    was_on = gc.isenabled()
    gc.disable()
    try:
        return function(*args)
    finally:
        gc.freeze()
        gc.unfreeze()
        if was_on:
            gc.enable()


@contextlib.contextmanager
def collector_frozen():
    """A block (the compile of a fast-path Document) during which the cyclic garbage
    collector leaves alone every object alive at its start (gc.freeze): the containers
    of a long list (millions, none in a cycle) would otherwise be walked by collections
    again and again. At its end they go back to the collector's oldest generation."""
    gc.freeze()
    try:
        yield
    finally:
        gc.unfreeze()


class LiteralList:
    """What the fast path knows of a list it built: for each item its skeleton (`group`),
    each skeleton's first item, and every item's numbers in document order as floats
    (`numbers`, `holes[i]` of them for item i). The expansion's literal runs read them
    instead of walking every item."""

    def __init__(self, items, group, firsts, numbers, holes):
        self.items, self.group, self.firsts = items, group, firsts
        self.numbers = numbers
        self.offsets = np.zeros(len(group) + 1, np.int64)
        np.cumsum(holes, out=self.offsets[1:])


class LazyItems:
    """Where a fast-path list's items stand in the text; each one's insides are parsed
    (and placed) only when a position inside it is asked for."""

    def __init__(self, block: int, starts, ends, lines):
        self.block, self.starts, self.ends, self.lines = block, starts, ends, lines
        self.docs: dict = {}

    def document(self, doc, entry: int):
        """The Document of the item at `entry` of `doc.pos` ([item], placed in the file)."""
        i = entry - self.block
        if i not in self.docs:
            from .loader import load_text
            item_text = doc.text[int(self.starts[i]):int(self.ends[i])]
            d = load_text(item_text, doc.file)
            shift = int(self.lines[i]) << 32
            d.pos = array("q", (p + shift for p in d.pos))
            d.root_pos += shift
            self.docs[i] = d
        return self.docs[i]
