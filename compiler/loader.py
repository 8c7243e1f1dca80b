"""YAML text -> plain Python data plus a map of where every value came from.

The document is built from PyYAML's event stream with an explicit stack rather than
PyYAML's recursive composer, so that nesting depth, the size of alias expansions
("billion laughs") and the file size are bounded and reported at the user's line
instead of exhausting the stack or memory.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import yaml
from yaml import events as ev

from .diagnostics import LoadError, Span

MAX_FILE_BYTES = 16 * 1024 * 1024
MAX_DEPTH = 200
MAX_VALUES = 4_000_000        # values written in the file (raised with --max-values)
MAX_ALIAS_VALUES = 1_000_000  # values that aliases repeat (raised with --max-alias-values)

_resolver = yaml.resolver.Resolver()
_constructor = yaml.constructor.SafeConstructor()


@dataclass
class Document:
    """A loaded scene file: its data, its text and the source position of each value."""

    file: str
    text: str
    data: object
    spans: dict = field(default_factory=dict)      # path -> (line, col) of the value
    key_spans: dict = field(default_factory=dict)  # path -> (line, col) of the mapping key
    sources: object = None      # the gencompile.sources.Sources it was read through, if any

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
        table = self.key_spans if key else self.spans
        if path in table:
            line, col = table[path]
            return Span(self.file, line, col, path)
        p = path
        while p:
            if p in self.spans:
                line, col = self.spans[p]
                return Span(self.file, line, col, path)
            p = p[:-1]
        line, col = self.spans.get((), (1, 1))
        return Span(self.file, line, col, path)


_SCALAR_TAGS = ("tag:yaml.org,2002:str", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
                "tag:yaml.org,2002:bool", "tag:yaml.org,2002:null")
_COLLECTION_TAGS = (None, "!", "tag:yaml.org,2002:map", "tag:yaml.org,2002:seq")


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


def _bad_tag(event, file: str) -> LoadError:
    return LoadError(f"YAML tag '{event.tag}' is not allowed in a scene (only plain values)",
                     _mark_span(event.start_mark, file))


def _mark_span(mark, file: str) -> Span:
    return Span(file, mark.line + 1, mark.column + 1)


def load_text(text: str, file: str = "<string>", max_values: int = MAX_VALUES,
              max_alias_values: int = MAX_ALIAS_VALUES) -> Document:
    """Parse YAML `text` into a Document; raises LoadError at the offending line.

    Values written in the file and values that aliases repeat are counted apart, so a
    big plain file and an alias bomb each meet their own limit. LibYAML parses when
    present; a syntax error is then reported by PyYAML's parser, whose messages the
    diagnostics are written for.
    """
    limits = (max_values, max_alias_values)
    if getattr(yaml, "CSafeLoader", None) is not None:
        try:
            return _load(text, file, _c_events(text), limits)
        except _CSyntaxError:
            pass
    return _load(text, file, yaml.parse(text, Loader=yaml.SafeLoader), limits)


class _CSyntaxError(Exception):
    """LibYAML refused the text: parse it again with PyYAML for the message."""


def _c_events(text: str):
    try:
        yield from yaml.parse(text, Loader=yaml.CSafeLoader)
    except yaml.YAMLError:
        raise _CSyntaxError from None


def _load(text: str, file: str, events, limits) -> Document:
    max_values, max_alias_values = limits
    doc = Document(file=file, text=text, data=None)

    def at(mark, path=()):
        return Span(file, mark.line + 1, mark.column + 1, tuple(path))

    # Each stack frame: [container, path, pending_key, size, key_mark]
    stack: list = []
    anchors: dict = {}   # anchor -> (value, expanded size)
    written = 0          # values in the file's own text
    repeated = 0         # values that aliases repeat
    root = None
    root_set = False
    documents = 0

    def add(value, size, mark, anchor):
        nonlocal root, root_set
        if not stack:
            root, root_set = value, True
            doc.spans[()] = (mark.line + 1, mark.column + 1)
        else:
            frame = stack[-1]
            container, path = frame[0], frame[1]
            if isinstance(container, list):
                p = path + (len(container),)
                container.append(value)
                if p not in doc.spans:
                    doc.spans[p] = (mark.line + 1, mark.column + 1)
            else:
                if frame[2] is _NO_KEY:
                    if not isinstance(value, (str, int, float, bool)) or value is None:
                        raise LoadError("a mapping key must be a plain name", at(mark, path))
                    key = str(value)
                    if key in container:
                        raise LoadError(f"duplicate key '{key}'", at(mark, path + (key,)))
                    frame[2] = key
                    doc.key_spans[path + (key,)] = (mark.line + 1, mark.column + 1)
                    return
                key = frame[2]
                p = path + (key,)
                container[key] = value
                doc.spans[p] = (mark.line + 1, mark.column + 1)
                frame[2] = _NO_KEY
            frame[3] += size
        if anchor is not None:
            anchors[anchor] = (value, size)

    try:
        for event in events:
            if isinstance(event, ev.DocumentStartEvent):
                documents += 1
                if documents > 1:
                    raise LoadError("a scene file holds one YAML document", at(event.start_mark))
            elif isinstance(event, ev.ScalarEvent):
                written += 1
                if written > max_values:
                    raise LoadError(f"the file holds more than {max_values} values (raise "
                                    "the limit with --max-values)", at(event.start_mark))
                add(_scalar(event, file), 1, event.start_mark, event.anchor)
            elif isinstance(event, ev.AliasEvent):
                if event.anchor not in anchors:
                    raise LoadError(f"unknown alias '*{event.anchor}'", at(event.start_mark))
                value, size = anchors[event.anchor]
                repeated += size
                if repeated > max_alias_values:
                    raise LoadError(f"aliases repeat more than {max_alias_values} values (an "
                                    "alias bomb? raise the limit with --max-alias-values)",
                                    at(event.start_mark))
                add(value, size, event.start_mark, None)
            elif isinstance(event, (ev.MappingStartEvent, ev.SequenceStartEvent)):
                if event.tag not in _COLLECTION_TAGS:
                    raise _bad_tag(event, file)
                if len(stack) >= MAX_DEPTH:
                    raise LoadError(f"nesting deeper than {MAX_DEPTH} levels", at(event.start_mark))
                written += 1
                if written > max_values:
                    raise LoadError(f"the file holds more than {max_values} values (raise "
                                    "the limit with --max-values)", at(event.start_mark))
                container = {} if isinstance(event, ev.MappingStartEvent) else []
                path = _child_path(stack)
                if stack and isinstance(stack[-1][0], dict) and stack[-1][2] is _NO_KEY:
                    raise LoadError("a mapping key must be a plain name", at(event.start_mark, path))
                stack.append([container, path, _NO_KEY, 1, event.start_mark, event.anchor])
            elif isinstance(event, (ev.MappingEndEvent, ev.SequenceEndEvent)):
                container, path, _, size, mark, anchor = stack.pop()
                add(container, size, mark, anchor)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        msg = (e.problem or e.context or "invalid YAML").strip()
        if e.context and e.problem:
            msg = f"{e.context.strip()}: {e.problem.strip()}" if "while" not in e.context else msg
        raise LoadError(f"YAML syntax error: {msg}",
                        at(mark) if mark else Span(file, 1, 1)) from None
    except yaml.reader.ReaderError as e:
        raise LoadError(f"the file holds a control character (U+{e.character:04X}), which "
                        "YAML does not allow", _position_span(text, e.position, file)) from None
    except yaml.YAMLError as e:
        raise LoadError(f"YAML error: {e}", Span(file, 1, 1)) from None
    if not root_set or root is None:
        raise LoadError("the file is empty: a scene is a YAML mapping with 'objects'",
                        Span(file, 1, 1))
    doc.data = root
    return doc


class _NoKey:
    def __repr__(self):
        return "<no key>"


_NO_KEY = _NoKey()


def _child_path(stack) -> tuple:
    if not stack:
        return ()
    container, path, key = stack[-1][0], stack[-1][1], stack[-1][2]
    if isinstance(container, list):
        return path + (len(container),)
    return path + (key,)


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
        while True:                         # the file may grow while it is read
            chunk = os.read(fd, min(1 << 20, max_bytes + 1 - total))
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
    """Read and parse a scene file, checking its kind, size and encoding first."""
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
        text = text[1:]
    return load_text(text, file, **counts)
