"""The error family and its compiler-style formatting.

Every user error carries where it happened (file, line, column, YAML path) and is
printed like a compiler diagnostic::

    scene.yaml:12:7: error: unknown key 'look_at_' in camera (did you mean 'look_at'?)
       12 |       look_at_: [0, 0, 0]
          |       ^
"""
from __future__ import annotations

from .lazy_classes import record


@record(frozen=True)
class Span:
    """A place in a source file: 1-based line and column, plus the YAML path."""

    file: str
    line: int
    column: int
    path: tuple = ()

    def at_column(self, offset: int) -> "Span":
        """The same line, `offset` characters further right (for expressions)."""
        return Span(self.file, self.line, self.column + offset, self.path)


def format_path(path) -> str:
    """`('objects', 1, 'sphere')` -> `objects[1].sphere`."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out or "(top level)"


def did_you_mean(name: str, candidates) -> str:
    """A ' (did you mean 'x'?)' suffix, or '' when nothing is close."""
    import difflib    # only a scene with a problem needs it

    close = difflib.get_close_matches(str(name), sorted(set(map(str, candidates))), n=1, cutoff=0.5)
    return f" (did you mean '{close[0]}'?)" if close else ""


class GenCompileError(Exception):
    """A problem in the user's input. The CLI prints it and exits 2."""

    kind = "error"
    multiline = False    # True: the message's own line breaks are kept (a tool's log)
    source_text = None   # the text the span points into, when the raiser already had it

    def __init__(self, message: str, span: Span | None = None, hint: str | None = None):
        super().__init__(message)
        self.message = message
        self.span = span
        self.hint = hint

    def format(self, source_text: str | None = None) -> str:
        """Compiler-style text: location, message, the source line and a caret.

        Text from the scene (names, its source line, its file name) is printed with
        control characters escaped, so no byte of a scene reaches the terminal raw.
        """
        from .text import source_line, visible

        message = "\n".join(visible(m) for m in str(self.message).split("\n")) \
            if self.multiline else visible(self.message)
        if self.span is None:
            return f"gencompile: {self.kind}: {message}"
        s = self.span
        head = f"{visible(s.file)}:{s.line}:{s.column}: {self.kind}: {message}"
        lines = [head]
        if s.path:
            lines.append(f"  in {visible(format_path(s.path))}")
        if source_text is not None:
            raw = source_line(source_text, s.line)
            if raw is not None:
                before = visible(raw[:max(s.column - 1, 0)])
                text = visible(raw)
                if len(text) > 200:
                    text = text[:200] + "..."
                gutter = f"{s.line:5d} | "
                lines.append(gutter + text)
                caret_col = min(len(before), len(text))
                lines.append(" " * (len(gutter) - 2) + "| " + " " * caret_col + "^")
        if self.hint:
            lines.append(f"  hint: {visible(self.hint)}")
        return "\n".join(lines)


def source_of(span: Span | None, cache: dict | None = None) -> str | None:
    """The text of the file a span points into (None when it cannot be read)."""
    if span is None:
        return None
    if cache is not None and span.file in cache:
        return cache[span.file]
    from .loader import read_scene_bytes   # bounded, and never blocks on a FIFO

    try:
        text = read_scene_bytes(span.file, 1 << 28).decode("utf-8", errors="replace")
    except GenCompileError:
        text = None
    if cache is not None:
        cache[span.file] = text
    return text


class LoadError(GenCompileError):
    """The file could not be read as YAML (syntax, encoding, size, aliases, nesting)."""


class SchemaError(GenCompileError):
    """The document does not match schemas/scene.schema.json."""


class ExpressionError(GenCompileError):
    """An expression is malformed or cannot be evaluated.

    `offset` is the column within the expression text, for placing the error when the
    expression's own span was not known while evaluating it.
    """

    offset = 0


class ExpandError(GenCompileError):
    """A scene is well-formed but means something impossible (unknown name, bad call)."""


class LimitError(GenCompileError):
    """A resource limit (instances, recursion, expression size, output size) was hit."""


class BackendError(GenCompileError):
    """A target cannot express something in the scene (an error under --strict)."""


class RenderError(GenCompileError):
    """POV-Ray is missing, failed, or reported an error."""

    multiline = True


@record
class Warning_:
    """A diagnostic that does not stop the compile (an error under --strict)."""

    message: str
    span: Span | None = None

    def format(self, source_text: str | None = None) -> str:
        err = GenCompileError(self.message, self.span)
        err.kind = "warning"
        return err.format(source_text)
