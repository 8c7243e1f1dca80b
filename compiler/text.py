"""Strings from a scene (names, file names, source lines) made safe for each output's syntax.

Every writer puts user-controlled text through one of these: a name can never end a
line of SDL or OBJ, open an XML or HTML tag, become a URL scheme, or send an escape
sequence to a terminal. `visible` is the base of all of them: control, format and
line-separator characters become `\\xNN` / `\\uNNNN` escapes (a tab stays a tab).
"""
from __future__ import annotations

import os
import re

_HIDDEN_CATEGORIES = ("Cc", "Cf", "Cs", "Co", "Cn", "Zl", "Zp")


def _escape_char(ch: str) -> str:
    o = ord(ch)
    return f"\\x{o:02x}" if o < 0x100 else (f"\\u{o:04x}" if o < 0x10000 else f"\\U{o:08x}")


def visible(text: str) -> str:
    """`text` with every invisible or line-breaking character written as an escape."""
    text = str(text)
    if text.isprintable():          # fast path: nothing to escape (spaces are printable)
        return text
    import unicodedata              # a C extension: loaded only for text that needs it

    return "".join(ch if ch == "\t" or unicodedata.category(ch) not in _HIDDEN_CATEGORIES
                   else _escape_char(ch) for ch in text)


def source_name(path: str) -> str:
    """What an output says it was made from: the scene's file name, never its folder
    (the same scene compiled in two folders gives the same bytes)."""
    return visible(os.path.basename(str(path)) or str(path))


def sdl_comment(text: str) -> str:
    """Text for the rest of an SDL `//` line comment: one line, whatever `text` holds."""
    return visible(text)


def obj_token(text: str) -> str:
    """A name for OBJ/MTL `o`, `usemtl`, `newmtl`: one token, no comment sign."""
    out = "".join("_" if ch.isspace() or ch == "#" else ch for ch in visible(text))
    return out or "_"


def obj_comment(text: str) -> str:
    """Text for the rest of an OBJ/MTL `#` comment line."""
    return visible(text)


def xml_text(text: str) -> str:
    """Character data for XML: escaped, and no character XML 1.0 forbids."""
    return visible(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def xml_attr(text: str) -> str:
    """A quoted XML attribute value (quotes included)."""
    return '"' + xml_text(text).replace('"', "&quot;") + '"'


def html_text(text: str) -> str:
    """Text (or an attribute value) for HTML."""
    import html
    return html.escape(visible(text), quote=True)


def url_path(relative: str) -> str:
    """A relative path as a URL for href/src: every character that could end it, start a
    query or fragment, or make it a scheme (`javascript:`) is percent-encoded."""
    from urllib.parse import quote
    parts = str(relative).replace(os.sep, "/").split("/")
    encoded = "/".join(quote(p, safe="") for p in parts)
    return encoded if not encoded.startswith("/") else "." + encoded


_YAML_LINE_BREAK = "\r\n|[\n\r\x85\u2028\u2029]"     # a regex (re compiles it at its first use)


def source_lines(text: str) -> list:
    """A scene's lines as YAML (and so every line:col in a diagnostic) counts them."""
    return re.split(_YAML_LINE_BREAK, text)


def source_line(text: str, number: int):
    """Line `number` (1-based) of a scene as `source_lines` counts them, or None; without
    splitting the lines after it (a diagnostic in a big file prints one line)."""
    if number < 1:
        return None
    if "\r" in text or "\x85" in text or "\u2028" in text or "\u2029" in text:
        lines = re.split(_YAML_LINE_BREAK, text, maxsplit=number)
        return lines[number - 1] if number <= len(lines) else None
    start, skip = 0, number - 1
    while skip > 4096:            # whole blocks of lines counted, not split into strings
        end = text.find("\n", start + (1 << 20))
        if end < 0:
            break
        n = text.count("\n", start, end + 1)
        if n > skip:
            break
        start, skip = end + 1, skip - n
    lines = text[start:].split("\n", skip + 1) if start else text.split("\n", number)
    return lines[skip] if skip < len(lines) else None
