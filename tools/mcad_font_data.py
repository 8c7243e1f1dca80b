"""Write MCAD's 8bit_polyfont() (OpenSCAD's MCAD/fonts.scad, LGPL 2.1, by Andrew Plumb) as
a gencompile list param, for the translation of OpenSCAD's examples/Old/example023.scad.

OpenSCAD itself evaluates the font (its points use the function's dx and dy); the values it
echoes (each string as its character codes) are parsed here and written between the `# mcad-font:` markers of the YAML file:

    .venv/bin/python tools/mcad_font_data.py tests/corpus/openscad/Old/example023.yaml
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile

_TOKEN = re.compile(r'\s*(?:(?P<num>-?[0-9.]+(?:e[+-]?\d+)?)|(?P<str>"S")|(?P<op>[\[\],]))')


def echoed_font() -> str:
    with tempfile.TemporaryDirectory() as tmp:
        scad = os.path.join(tmp, "font.scad")
        with open(scad, "w", encoding="utf-8") as f:
            # OpenSCAD echoes strings unescaped: each is echoed as ["S", [its codes]]
            f.write("use <MCAD/fonts.scad>\n"
                    "function enc(v) = is_string(v) ? [\"S\", [for (c = v) ord(c)]]\n"
                    "  : is_list(v) ? [for (x = v) enc(x)] : v;\n"
                    "echo(font = enc(8bit_polyfont()));\n")
        out = os.path.join(tmp, "font.echo")
        subprocess.run(["openscad", "-o", out, scad], check=True, capture_output=True)
        text = open(out, encoding="utf-8").read()
    return text.split("ECHO: font = ", 1)[1].rstrip()


def parse(text: str):
    """OpenSCAD's echo of a value made of lists, numbers and strings -> Python."""
    stack, pos, top = [[]], 0, None
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m:
            raise ValueError(f"unexpected text at {pos}: {text[pos:pos + 20]!r}")
        pos = m.end()
        if m.group("num") is not None:
            v = float(m.group("num"))
            stack[-1].append(int(v) if v == int(v) else v)
        elif m.group("str") is not None:
            stack[-1].append("S")
        elif m.group("op") == "[":
            stack.append([])
        elif m.group("op") == "]":
            top = stack.pop()
            if len(top) == 2 and top[0] == "S":          # an encoded string
                top = ("s", "".join(chr(c) for c in top[1]))
            stack[-1].append(top)
    (value,) = stack[0]
    return value


def literal(s: str) -> str:
    """A string as a gencompile expression string literal, in a YAML single-quoted scalar."""
    body = "".join(c if c.isprintable() and c not in '"\\' else
                   "\\" + c if c in '"\\' else f"\\u{ord(c):04x}" for c in s)
    return "'\"" + body.replace("'", "''") + "\"'"


def yaml_flow(v) -> str:
    if isinstance(v, tuple):
        return literal(v[1])
    if isinstance(v, list):
        return "[" + ", ".join(yaml_flow(i) for i in v) + "]"
    return repr(v)


def main(path: str) -> None:
    font = parse(echoed_font())
    rows = font[2]
    lines = ["  thisFont:   # 8bit_polyfont(): [[8, 8, 0, \"fixed\"], [column names], rows]",
             f"    - {yaml_flow(font[0])}", f"    - {yaml_flow(font[1])}", "    -"]
    lines += [f"      - {yaml_flow(r)}" for r in rows]
    text = open(path, encoding="utf-8").read()
    head, rest = text.split("# mcad-font: begin\n", 1)
    _, tail = rest.split("# mcad-font: end\n", 1)
    with open(path, "w", encoding="utf-8") as f:
        f.write(head + "# mcad-font: begin\n" + "\n".join(lines) + "\n# mcad-font: end\n" + tail)


if __name__ == "__main__":
    main(sys.argv[1])
