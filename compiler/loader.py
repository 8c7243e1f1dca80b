"""YAML text -> plain Python data plus a map of where every value came from.

The document is built from PyYAML's event stream with an explicit stack rather than
PyYAML's recursive composer, so that nesting depth, the size of alias expansions
("billion laughs") and the file size are bounded and reported at the user's line
instead of exhausting the stack or memory.

The events come from libyaml's C parser when PyYAML has it (the same events and marks
as PyYAML's own parser, many times faster); when libyaml finds the text malformed, the
pure-Python parser reads it again so the message is worded as it always was.
Positions are kept compactly (two integer arrays, not a dict per value), so a file of
a million objects costs tens of bytes per value.
"""
from __future__ import annotations

from array import array
from dataclasses import field

import yaml
from yaml import events as ev

from .diagnostics import LoadError, Span
from .lazy_classes import record
from .value_scan import values_limit_crossed

try:
    from yaml._yaml import CParser as _CParser
except ImportError:  # PyYAML built without libyaml: the pure-Python parser does it all
    _CParser = None

MAX_FILE_BYTES = 16 * 1024 * 1024
MAX_DEPTH = 200
MAX_VALUES = 4_000_000        # values written in the file (raised with --max-values)
MAX_ALIAS_VALUES = 1_000_000  # values that aliases repeat (raised with --max-alias-values)
_PLAIN_CACHE = 65536  # distinct plain scalars remembered while loading
_LITERAL_MIN_CHARS = 2048   # smaller files go straight to the parser (literal_text: long lists)

_resolver = yaml.resolver.Resolver()
_constructor = yaml.constructor.SafeConstructor()


class LazyList:
    """A list whose items are built when asked for (literal_text.LiteralItems): a
    Document's positions treat it as a list."""


@record
class Document:
    """A loaded scene file: its data, its text and the source position of each value.

    Positions live in two parallel arrays: `pos` holds a packed (line, column) per entry
    and `sub` where a container's own entries start (0: a scalar, -1: an alias, whose
    insides are placed at the alias, -2: an item of a list read by `literal_text`,
    whose insides are parsed when asked for: `lazy`). A list's entries are its items;
    a mapping's are key, value, key, value, ... in the order written.
    """

    file: str
    text: str
    data: object
    pos: array = field(default_factory=lambda: array("q", [0]))
    sub: array = field(default_factory=lambda: array("q", [0]))
    root_pos: int = 0
    root_block: int = 0
    sources: object = None      # the gencompile.sources.Sources it was read through, if any
    lazy: object = None         # literal_text.LazyItems: items placed on request (sub -2)

    @property
    def lines(self) -> list:
        """The source text split into lines (computed once)."""
        if not hasattr(self, "_lines"):
            from .text import source_lines
            self._lines = source_lines(self.text)
        return self._lines

    def span(self, path, key: bool = False) -> Span:
        """Where `path` stands in the file; falls back to the nearest enclosing value."""
        path = tuple(path)
        node, packed, block = self.data, self.root_pos, self.root_block
        last = len(path) - 1
        for i, step in enumerate(path):
            if block <= 0:
                break
            if type(node) is list or isinstance(node, LazyList):
                if not isinstance(step, int) or not 0 <= step < len(node):
                    break
                j = block + step
                node = node[step]
            elif type(node) is dict:
                if not isinstance(step, str) or step not in node:
                    break
                j = block + 2 * self._key_index(node, step) + 1
                if key and i == last:
                    packed = self.pos[j - 1]
                    break
                node = node[step]
            else:
                break
            packed, block = self.pos[j], self.sub[j]
            if block == _LAZY and i < last:
                s = self.lazy.document(self, j).span((0,) + path[i + 1:], key)
                return Span(self.file, s.line, s.column, path)
        return Span(self.file, (packed >> 32) + 1, (packed & 0xFFFFFFFF) + 1, path)

    def item_positions(self, path):
        """(lines, columns), 1-based, of every item of the list at `path` (two arrays),
        or None when `path` is not a list the file holds item by item."""
        import numpy as np

        node, block = self.data, self.root_block
        path = tuple(path)
        for i, step in enumerate(path):
            if block == _LAZY:
                return self.lazy.document(self, j).item_positions((0,) + path[i:])
            if block <= 0:
                return None
            if (type(node) is list or isinstance(node, LazyList)) and isinstance(step, int) \
                    and 0 <= step < len(node):
                j = block + step
            elif type(node) is dict and isinstance(step, str) and step in node:
                j = block + 2 * self._key_index(node, step) + 1
            else:
                return None
            node, block = node[step], self.sub[j]
        if not (type(node) is list or isinstance(node, LazyList)) or block <= 0:
            return None
        packed = np.frombuffer(self.pos, dtype=np.int64)[block:block + len(node)]
        return (packed >> 32) + 1, (packed & 0xFFFFFFFF) + 1

    def _key_index(self, mapping: dict, key: str) -> int:
        if len(mapping) < 16:
            for i, k in enumerate(mapping):
                if k == key:
                    return i
        cache = self.__dict__.setdefault("_key_indexes", {})
        index = cache.get(id(mapping))
        if index is None:
            index = cache[id(mapping)] = {k: i for i, k in enumerate(mapping)}
        return index[key]

    @property
    def spans(self) -> dict:
        """Every value's path -> (line, column): the whole table, built on request."""
        return self._table(False)

    @property
    def key_spans(self) -> dict:
        """Every mapping key's path -> (line, column), built on request."""
        return self._table(True)

    def _table(self, keys: bool) -> dict:
        out = {}
        todo = [((), self.data, self.root_pos, self.root_block)]
        if not keys:
            out[()] = _unpack(self.root_pos)
        while todo:
            path, node, packed, block = todo.pop()
            if block <= 0:
                continue
            if type(node) is list or isinstance(node, LazyList):
                items = [(i, block + i) for i in range(len(node))]
            else:
                if keys:
                    for k, name in enumerate(node):
                        out[path + (name,)] = _unpack(self.pos[block + 2 * k])
                items = [(name, block + 2 * k + 1) for k, name in enumerate(node)]
            for step, j in items:
                p = path + (step,)
                if not keys:
                    out[p] = _unpack(self.pos[j])
                if self.sub[j] == _LAZY:
                    inner = self.lazy.document(self, j)._table(keys)
                    out.update((p + q[1:], v) for q, v in inner.items() if len(q) > 1)
                    continue
                todo.append((p, node[step], self.pos[j], self.sub[j]))
        return out


_LAZY = -2   # `sub` of an item whose own entries are parsed on request (Document.lazy)


def _unpack(packed: int) -> tuple:
    return ((packed >> 32) + 1, (packed & 0xFFFFFFFF) + 1)


_SCALAR_TAGS = ("tag:yaml.org,2002:str", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
                "tag:yaml.org,2002:bool", "tag:yaml.org,2002:null")
_COLLECTION_TAGS = (None, "!", "tag:yaml.org,2002:map", "tag:yaml.org,2002:seq")
_STR, _INT, _FLOAT, _BOOL, _NULL = _SCALAR_TAGS
# The resolver's own table, consulted directly (PyYAML's `resolve` does exactly this
# for a plain scalar when no path resolvers are registered, as in the safe loader).
_IMPLICIT = dict(_resolver.yaml_implicit_resolvers)
_FAST_RESOLVE = not _resolver.yaml_path_resolvers and None not in _IMPLICIT


def _scalar(event: ev.ScalarEvent, file: str):
    tag = event.tag
    if tag is None or tag == "!":
        tag = _resolver.resolve(yaml.ScalarNode, event.value, event.implicit)
    if tag not in _SCALAR_TAGS:
        raise _bad_tag(event, file)
    node = yaml.ScalarNode(tag, event.value, event.start_mark, event.end_mark, event.style)
    try:
        return _constructor.construct_object(node, deep=True)
    except yaml.constructor.ConstructorError as e:
        raise LoadError(f"YAML error: {e.problem}", _mark_span(event.start_mark, file)) from None
    except ValueError:  # Python refuses integers of more than 4300 digits
        raise LoadError("this integer is too large (numbers are at most about 1.8e308)",
                        _mark_span(event.start_mark, file)) from None


def _fast_scalar(event: ev.ScalarEvent, file: str):
    """`_scalar` for the common untagged scalars, without building a node; else `_scalar`."""
    value = event.value
    if event.tag is not None or not _FAST_RESOLVE:
        return _scalar(event, file)
    if not event.implicit[0]:
        return value
    tag = _STR
    for t, regexp in _IMPLICIT.get(value[:1], ()):
        if regexp.match(value):
            tag = t
            break
    if tag is _STR:
        return value
    digits = value[1:] if value[:1] in "+-" else value
    if tag == _INT:
        if digits.isdigit() and len(digits) < 19 and (digits[0] != "0" or digits == "0"):
            return int(value)
    elif tag == _FLOAT:
        if "_" not in value and ":" not in value and digits[:1] != ".":
            return float(value)
    elif tag == _NULL:
        return None
    elif tag == _BOOL:
        return _constructor.bool_values[value.lower()]
    return _scalar(event, file)


def _bad_tag(event, file: str) -> LoadError:
    return LoadError(f"YAML tag '{event.tag}' is not allowed in a scene (only plain values)",
                     _mark_span(event.start_mark, file))


def _mark_span(mark, file: str) -> Span:
    return Span(file, mark.line + 1, mark.column + 1)


def load_text(text: str, file: str = "<string>", max_values: int = MAX_VALUES,
              max_alias_values: int = MAX_ALIAS_VALUES, encoded: bytes | None = None) -> Document:
    """Parse YAML `text` into a Document; raises LoadError at the offending line.

    Values written in the file and values that aliases repeat are counted apart, so a
    big plain file and an alias bomb each meet their own limit. `encoded`: the UTF-8
    bytes `text` was decoded from, when at hand (the fast path then reads them).
    """
    limits = (max_values, max_alias_values)
    near_limit = False
    if _CParser is not None and len(text) >= _LITERAL_MIN_CHARS and "\ufeff" not in text:
        from . import literal_text   # it counts the values exactly, and leaves a file near
        if literal_text.ENABLED:     # or over the limit to the scan below
            doc = literal_text.load_literal(text, file, limits, encoded=encoded)
            if doc is literal_text.NEAR_LIMIT:
                near_limit = True
            elif doc is not None:
                return doc
    crossed = values_limit_crossed(text, max_values)
    if crossed is not None:       # a big file refused before it is parsed
        err = _too_many_values(max_values, Span(file, *crossed))
        err.source_text = text    # the diagnostic quotes its line without reading it again
        raise err
    if near_limit:                # it looked near or over the limit, but is under it
        doc = literal_text.load_literal(text, file, limits, under_limit=True, encoded=encoded)
        if doc is not None:
            return doc
    if _CParser is not None and "\ufeff" not in text:   # libyaml skips a BOM anywhere
        try:
            return _build(_CParser(text), text, file, limits, libyaml=True)
        except (yaml.YAMLError, UnicodeError, _AskPyYAML):
            pass   # libyaml words its messages differently: PyYAML's parser says it below
    try:
        return _build(yaml.SafeLoader(text), text, file, limits)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        msg = (e.problem or e.context or "invalid YAML").strip()
        if e.context and e.problem:
            msg = f"{e.context.strip()}: {e.problem.strip()}" if "while" not in e.context else msg
        raise LoadError(f"YAML syntax error: {msg}",
                        _at(file, mark) if mark else Span(file, 1, 1)) from None
    except yaml.reader.ReaderError as e:
        raise LoadError(f"the file holds a control character (U+{e.character:04X}), which "
                        "YAML does not allow", _position_span(text, e.position, file)) from None
    except yaml.YAMLError as e:
        raise LoadError(f"YAML error: {e}", Span(file, 1, 1)) from None


def _at(file, mark, path=()) -> Span:
    return Span(file, mark.line + 1, mark.column + 1, tuple(path))


def _too_many_values(max_values: int, span: Span) -> LoadError:
    return LoadError(f"the file holds more than {max_values} values (raise the limit with "
                     "--max-values)", span)


class _AskPyYAML(Exception):
    """libyaml and PyYAML place this value differently: PyYAML's parser must read it."""


def _build(parser, text: str, file: str, limits: tuple = (MAX_VALUES, MAX_ALIAS_VALUES),
           libyaml: bool = False) -> Document:
    """Run a parser's events (libyaml's or PyYAML's) into a Document; `limits`: the
    values the file may hold, and the values its aliases may repeat."""
    max_values, max_alias_values = limits
    doc = Document(file=file, text=text, data=None)
    pos, sub = doc.pos, doc.sub
    # The open container's state lives in local variables (the hot loop reads them for
    # every value); `stack` keeps its parents' states, the outermost being "no container".
    cont = None          # the open list or dict
    is_map = False
    key = _NO_KEY        # a mapping's key waiting for its value
    size = 0             # values in the container so far, aliases expanded
    ents: list = []      # packed positions of its entries (a mapping's: key, value, ...)
    blks: list = []      # (entry, block) of its entries that are containers or aliases
    c_mark = c_anchor = None
    stack: list = []
    anchors: dict = {}   # anchor -> (value, expanded size)
    written = 0          # values in the file's own text (keys too)
    repeated = 0         # values that aliases repeat
    root = None
    root_set = False
    documents = 0
    plain: dict = {}     # plain scalar text -> its value (scalars repeat: keys, 0, 1, ...)

    def too_many(mark):
        return _too_many_values(max_values, _at(file, mark))

    get_event = parser.get_event
    ScalarEvent, AliasEvent = ev.ScalarEvent, ev.AliasEvent
    MappingStart, SequenceStart = ev.MappingStartEvent, ev.SequenceStartEvent
    MappingEnd, SequenceEnd = ev.MappingEndEvent, ev.SequenceEndEvent
    while True:
        event = get_event()
        kind = type(event)
        if kind is ScalarEvent:
            text_value = event.value
            mark = event.start_mark
            if libyaml and (event.tag is not None or not text_value):
                if event.tag is not None:   # tags are rare: PyYAML reads them
                    raise _AskPyYAML
                # An empty value: libyaml places some at the next token ({a: }), PyYAML
                # right after the indicator before it. They agree when it follows one.
                if event.implicit[0] and event.anchor is None and \
                        (mark.column == 0 or text[mark.index - 1] not in ":-?"):
                    raise _AskPyYAML
            written += 1
            if written > max_values:
                raise too_many(mark)
            if event.tag is None and event.implicit[0]:
                value = plain.get(text_value, _NO_KEY)
                if value is _NO_KEY:
                    value = _fast_scalar(event, file)
                    if len(plain) < _PLAIN_CACHE:
                        plain[text_value] = value
            else:
                value = _fast_scalar(event, file)
            if cont is None:
                root, root_set = value, True
                doc.root_pos = (mark.line << 32) | mark.column
                continue
            if is_map:
                if key is _NO_KEY:
                    if type(value) is str and value not in cont:
                        key = value
                    else:
                        key = _plain_key(value, mark, file, cont,
                                         _path_of(stack, cont, is_map, key, False))
                    ents.append((mark.line << 32) | mark.column)
                    continue
                cont[key] = value
                key = _NO_KEY
            else:
                cont.append(value)
            ents.append((mark.line << 32) | mark.column)
            size += 1
            if event.anchor is not None:
                anchors[event.anchor] = (value, 1)
        elif kind is MappingEnd or kind is SequenceEnd:
            value, vsize, mark, anchor = cont, size, c_mark, c_anchor
            block = len(pos)
            pos.extend(ents)
            sub.frombytes(bytes(8 * len(ents)))
            for entry, b in blks:
                sub[block + entry] = b
            cont, is_map, key, size, ents, blks, c_mark, c_anchor = stack.pop()
            packed = (mark.line << 32) | mark.column
            if cont is None:
                root, root_set = value, True
                doc.root_pos, doc.root_block = packed, block
            else:
                if is_map:
                    cont[key] = value
                    key = _NO_KEY
                else:
                    cont.append(value)
                blks.append((len(ents), block))
                ents.append(packed)
                size += vsize
            if anchor is not None:
                anchors[anchor] = (value, vsize)
        elif kind is MappingStart or kind is SequenceStart:
            if libyaml and event.tag is not None:
                raise _AskPyYAML
            if event.tag not in _COLLECTION_TAGS:
                raise _bad_tag(event, file)
            if len(stack) >= MAX_DEPTH:
                raise LoadError(f"nesting deeper than {MAX_DEPTH} levels",
                                _at(file, event.start_mark))
            written += 1
            if written > max_values:
                raise too_many(event.start_mark)
            if cont is not None and is_map and key is _NO_KEY:
                raise LoadError("a mapping key must be a plain name",
                                _at(file, event.start_mark,
                                    _path_of(stack, cont, is_map, key, True)))
            stack.append((cont, is_map, key, size, ents, blks, c_mark, c_anchor))
            is_map = kind is MappingStart
            cont = {} if is_map else []
            key, size, ents, blks = _NO_KEY, 1, [], []
            c_mark, c_anchor = event.start_mark, event.anchor
        elif kind is AliasEvent:
            mark = event.start_mark
            if event.anchor not in anchors:
                raise LoadError(f"unknown alias '*{event.anchor}'", _at(file, mark))
            value, vsize = anchors[event.anchor]
            repeated += vsize
            if repeated > max_alias_values:
                raise LoadError(f"aliases repeat more than {max_alias_values} values (an "
                                "alias bomb? raise the limit with --max-alias-values)",
                                _at(file, mark))
            packed = (mark.line << 32) | mark.column
            if cont is None:
                root, root_set = value, True
                doc.root_pos, doc.root_block = packed, -1
            elif is_map and key is _NO_KEY:   # an alias as a key
                key = _plain_key(value, mark, file, cont,
                                 _path_of(stack, cont, is_map, key, False))
                ents.append(packed)
            else:
                if is_map:
                    cont[key] = value
                    key = _NO_KEY
                else:
                    cont.append(value)
                blks.append((len(ents), -1))
                ents.append(packed)
                size += vsize
        elif kind is ev.DocumentStartEvent:
            documents += 1
            if documents > 1:
                raise LoadError("a scene file holds one YAML document",
                                _at(file, event.start_mark))
        elif kind is ev.StreamEndEvent or event is None:
            break
    if not root_set or root is None:
        raise LoadError("the file is empty: a scene is a YAML mapping with 'objects'",
                        Span(file, 1, 1))
    doc.data = root
    doc.written = written
    return doc


def _plain_key(value, mark, file, mapping, path) -> str:
    """The key a scalar value makes in `mapping` (at `path`), refusing non-plain and
    duplicate keys."""
    if not isinstance(value, (str, int, float, bool)) or value is None:
        raise LoadError("a mapping key must be a plain name", _at(file, mark, path))
    key = value if type(value) is str else str(value)
    if key in mapping:
        raise LoadError(f"duplicate key '{key}'", _at(file, mark, path + (key,)))
    return key


class _NoKey:
    def __repr__(self):
        return "<no key>"


_NO_KEY = _NoKey()


def _path_of(stack, cont, is_map, key, child: bool) -> tuple:
    """The YAML path of the open container (`child`: of the value it waits for)."""
    frames = [(c, m, k) for c, m, k, *_ in stack if c is not None]
    if child:
        frames.append((cont, is_map, key))
    return tuple(k if m else len(c) for c, m, k in frames)


def _position_span(text: str, position: int, file: str) -> Span:
    """The line:col of character `position` of `text`, counted as YAML counts lines."""
    from .text import source_lines

    before = source_lines(text[:position])
    return Span(file, len(before), len(before[-1]) + 1)


def read_scene_bytes(path: str, max_bytes: int = MAX_FILE_BYTES) -> bytes:
    """The bytes of a scene file: a regular file (a symlink is followed to one) of at
    most `max_bytes`, read with a bounded read. A device, a FIFO or a folder is refused
    without being read (opened non-blocking, so a FIFO with no writer cannot hang)."""
    import os
    import stat

    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0))
    except OSError as e:
        raise LoadError(f"cannot read {path}: {e.strerror}") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = ("a folder" if stat.S_ISDIR(st.st_mode) else
                    "a FIFO" if stat.S_ISFIFO(st.st_mode) else
                    "a device" if stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode) else
                    "a socket" if stat.S_ISSOCK(st.st_mode) else "not a regular file")
            raise LoadError(f"{path} is {kind}, not a regular file: a scene is a file")
        if st.st_size > max_bytes:
            raise _too_big(path, st.st_size, max_bytes)
        chunks, total = [], 0
        ask = st.st_size + 1                # all of it in one read, as a rule
        while True:                         # the file may grow while it is read
            chunk = os.read(fd, min(ask, max_bytes + 1 - total))
            ask = 1 << 20
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
            if total > max_bytes:
                raise _too_big(path, total, max_bytes, "at least ")
    except OSError as e:
        raise LoadError(f"cannot read {path}: {e.strerror}") from None
    finally:
        os.close(fd)
    return b"".join(chunks)


def _too_big(path, size, max_bytes, prefix="") -> LoadError:
    return LoadError(f"{path} is {prefix}{size} bytes; scene files are limited to {max_bytes} "
                     "(raise it with --max-file-bytes)", Span(path, 1, 1))


def load_file(path: str, max_bytes: int = MAX_FILE_BYTES, **counts) -> Document:
    """Read and parse a scene file, checking its kind, size and encoding first;
    `counts`: `max_values`, `max_alias_values` (see `load_text`)."""
    return load_bytes(read_scene_bytes(path, max_bytes), path, **counts)


def _byte_span(raw: bytes, offset: int, file: str) -> Span:
    """The line:col (in characters, as an editor counts them) of byte `offset`."""
    before = raw[:offset]
    start = before.rfind(b"\n") + 1
    column = len(before[start:].decode("utf-8", errors="replace")) + 1
    return Span(file, before.count(b"\n") + 1, column)


def load_bytes(raw: bytes, file: str, **counts) -> Document:
    """Decode UTF-8 bytes (reporting the first bad byte's line) and parse them."""
    if b"\x00" in raw:
        raise LoadError("the file is binary (it holds a NUL byte), not a YAML scene",
                        _byte_span(raw, raw.index(b"\x00"), file))
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise LoadError(f"the file is not valid UTF-8 (byte 0x{raw[e.start]:02x})",
                        _byte_span(raw, e.start, file)) from None
    if text.startswith("\ufeff"):
        text, raw = text[1:], None
    return load_text(text, file, encoded=raw, **counts)
