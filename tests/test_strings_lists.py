"""Strings, list comprehensions and list functions in expressions (issue 12, items 8-9):
values checked against the real OpenSCAD where it has the function, errors at their column,
limits, and whole scenes using them."""
import os
import shutil
import subprocess

import numpy as np
import pytest

import gencompile
from gencompile.diagnostics import ExpressionError, GenCompileError, Span
from gencompile.expand import expand
from gencompile.expr import CONSTANTS, evaluate
from gencompile.limits import Limits
from gencompile.schema import validate
from gencompile.strings import openscad_str
from gencompile.values import num

from conftest import requires

needs_openscad = requires(shutil.which("openscad") is None, "OpenSCAD is installed by `make test`")


def ev(text, limits=None, **names):
    return evaluate(text, dict(CONSTANTS, **names), limits=limits)


def text_of(text, **names):
    v = ev(text, **names)
    assert v.kind == "string"
    return v.a[()] if v.a.ndim == 0 else list(v.a)


def build(text, limits=Limits()):
    doc = gencompile.load_string(text, "t.yaml")
    validate(doc)
    return expand(doc, None, limits)


# ------------------------------------------------------------------ strings

def test_povray_string_functions():
    assert text_of('concat("F=clock*10-5=", format(-5, 0, 2))') == "F=clock*10-5=-5.00"
    assert text_of('format(3.14159, 8, 3)') == "   3.142"
    assert text_of('format(3.5, -6, 1)') == "0003.5"        # a negative width pads with 0
    assert text_of('chr(65)') == "A" and float(ev('asc("Bx")').a) == 66
    assert float(ev('strlen("abc")').a) == 3 and text_of('substr("hello", 2, 3)') == "ell"
    assert text_of('strupr("abc")') == "ABC" and text_of('strlwr("ABC")') == "abc"
    assert float(ev('val("12.5abc")').a) == 12.5 and float(ev('val("x")').a) == 0
    assert text_of('"a\\"b\\u0041"') == 'a"bA'


def test_strings_index_compare_and_choose():
    assert text_of('"hello"[1]') == "e" and text_of('"hello"[1:3]') == "el"
    assert float(ev('len("hello")').a) == 5
    assert float(ev('"a" < "b"').a) == 1 and float(ev('"ab" == "ab"').a) == 1
    assert float(ev('"a" == 1').a) == 0             # OpenSCAD's: never equal
    assert float(ev('if("", 1, 2)').a) == 2          # an empty string is false
    # per instance of a generator: one string per member
    i = num(np.array([0.0, 1.0, 2.0]))
    assert text_of('concat("n", str(i))', i=i) == ["n0", "n1", "n2"]
    assert text_of('if(i > 0, "yes", "no")', i=i) == ["no", "yes", "yes"]
    assert text_of('"abc"[i]', i=i) == ["a", "b", "c"]


NUMBERS = [720, 0.5, 1 / 3, 1e6, 100000, 123456789, -0.0, 1e-7, 2.5e-5, 1e-6, 1e-5, 1.5e-5,
           999999, 999999.5, -123.456, 100000.5, 0.1234567, -1e-7, 12345678, 1e21, 0.3]
OPENSCAD_CASES = [
    'str("6! = ", 720)', 'str([1, 2, 3])', 'str("a", [1, "b"])', 'chr([65, 66])',
    'chr(65, 66, 67)', 'ord("A")', 'len("hello")', 'concat([1, 2], [3], 4, "ab")',
    'norm([3, 4])', 'cross([1, 0, 0], [0, 1, 0])', 'min([3, 1, 2])', 'max(3, 1)',
    'lookup(2, [[1, 10], [3, 30]])',
    'search("a", "abcdabcd")', 'search("e", "abcdabcd")', 'search("a", "abcdabcd", 0)',
    'search("a", DATA)', 'search("a", DATA, 0)', 'search("abce", DATA)',
    'search("az", DATA)', 'search("az", DATA, 0)', 'search("az", DATA, 2)',
    'search("ab", "abab", 0)', 'search(3, [1, 2, 3, 4])', 'search([1, 3], [[1, "a"], [3, "c"]])',
    'search(1, DATA, 0, 1)', 'search([9, 7], [[1, 9], [9, 1]], 1, 1)',
    'search([9, 7], [[1, 9], [9, 1]], 0, 1)', 'search("a", ["a", "b", "a"])',
    'search(["a", "c"], DATA, 0)', 'search("b", [["xa", "b"], ["b", "x"]], 1, 1)',
    'search(5, [5, [5]], 0)',
    '[i*i for i in range(0, 4)]', '[[i, j] for i in range(0, 1) for j in range(0, 1)]',
    '[i for i in range(0, 9) if i % 2 == 0]', '[a + b for i in range(0, 2) let a = i*10, b = a + 1]',
    '[each [1, 2], 3, each "ab"]', '[each range(0, 2) for i in range(0, 1)]',
    '[c for c in "abc"]', '[for_ for for_ in range(10, 0, -3)]',
    '[1, 2] + [3, 4]', '2*[1, 2]', '[1, 2]*3', '[1, 2]/4', '-[1, 2]', '[1, 2] - [0.5, 4]',
    '[[2*a, a/3] + [1, 1] for a in range(0, 90, 45)]',
]
DATA = '[["a", 1], ["b", 2], ["c", 3], ["d", 4], ["a", 5], ["b", 6], ["c", 7], ["d", 8], ["e", 9]]'


def to_openscad(expr: str) -> str:
    """Our comprehension spelling in OpenSCAD's: [body for x in l let y = e] ->
    [for (x = l) let (y = e) body]; range(a, b[, s]) -> [a:s:b]."""
    import re
    expr = re.sub(r"range\((-?\d+), (-?\d+)(?:, (-?\d+))?\)",
                  lambda m: f"[{m[1]}:{m[3] or 1}:{m[2]}]", expr)
    m = re.fullmatch(r"\[(.*?) ((?:for|let|if) .*)\]", expr)
    if m is None or "for" not in m[2]:
        return expr
    body, rest = m[1], m[2]
    clauses = re.findall(r"(for|if|let) (.*?)(?= for | if | let |$)", rest)
    out = []
    for word, text in clauses:
        if word == "for":
            name, seq = text.split(" in ", 1)
            out.append(f"for ({name} = {seq})")
        else:
            out.append(f"{word} ({text})")
    return "[" + " ".join(out) + " " + body + "]"


@needs_openscad
def test_values_are_openscads(tmp_path):
    # every case, and str() of each number, evaluated by the real OpenSCAD 2021 and by us
    cases = OPENSCAD_CASES + [f"str({x!r})" for x in NUMBERS]
    scad = tmp_path / "t.scad"
    scad.write_text(f"DATA = {DATA};\n" + "".join(
        f"echo(v{k} = {to_openscad(c)});\n" for k, c in enumerate(cases)), encoding="utf-8")
    out = tmp_path / "t.echo"
    subprocess.run(["openscad", "-o", str(out), str(scad)], check=True, capture_output=True)
    theirs = [line.split(" = ", 1)[1] for line in out.read_text(encoding="utf-8").splitlines()
              if line.startswith("ECHO: v")]
    data = evaluate(DATA, dict(CONSTANTS))
    ours = [openscad_str(evaluate(c, dict(CONSTANTS, DATA=data)), True) for c in cases]
    assert ours == theirs


POVRAY_CASES = ['format(-5, 0, 2)', 'format(3.14159, 8, 3)', 'format(3.5, -6, 1)',
                'format(2.5, 0, -1)', 'format(1/3, 0, -1)', 'format(123456789, 0, -1)',
                'format(2.5, 0, 0)', 'format(-3.25, -8, 2)', 'format(1e-7, 0, -1)',
                'format(0.5, 0, 0)', 'format(1.5, 0, 0)', 'vstr(3, [1, 2.5, 3], ", ", 0, 1)',
                'vstr(2, [1, 2.5, 3], "/", 4, 0)', 'substr("hello", 2, 3)', 'strupr("abc")',
                'strlwr("AbC")', 'format(val("12.5abc"), 0, 3)', 'format(asc("B"), 0, 0)',
                'chr(65)', 'concat("a", "b", "c")', 'format(strlen("hello"), 0, 0)',
                'format(div(-1.56, 2), 0, 2)', 'format(int(-0.5), 0, 2)', 'format(div(7, 2), 0, 2)',
                'format(mod(-1.56, 2), 0, 2)', 'format(ceil(-0.5), 0, 2)']


@requires(shutil.which("povray") is None, "POV-Ray is installed by `make setup`")
def test_values_are_povrays(tmp_path):
    # the POV-Ray string functions, written by the real POV-Ray 3.7's #debug and by us
    def pov(expr):          # POV-Ray's spelling: str for format, <...> for vectors
        import re
        expr = re.sub(r"\[([^\[\]]*)\]", r"<\1>", expr)
        return expr.replace("format(", "str(")
    scene = tmp_path / "t.pov"
    scene.write_text("#version 3.7;\n" + "".join(
        f'#debug concat("v{k} = <", {pov(c)}, ">\\n")\n' for k, c in enumerate(POVRAY_CASES)),
        encoding="utf-8")
    r = subprocess.run(["povray", f"+I{scene}", "-D", "+W8", "+H8", f"+O{tmp_path / 't.png'}"],
                       capture_output=True, text=True, cwd=tmp_path)
    theirs = [line.split(" = <", 1)[1][:-1] for line in r.stderr.splitlines()
              if line.startswith("v") and " = <" in line]
    assert theirs and theirs == [text_of(c) for c in POVRAY_CASES]


def test_rands_is_seeded_and_stable():
    a = ev("rands(0, 10, 5, 42)")
    assert [float(v.a) for v in a.a] == [10 * float(ev(f"rand({i}, 42)").a) for i in range(5)]
    assert [float(v.a) for v in a.a] == [float(v.a) for v in ev("rands(0, 10, 5, 42)").a]
    assert [float(v.a) for v in a.a] != [float(v.a) for v in ev("rands(0, 10, 5, 43)").a]
    assert all(0 <= float(v.a) < 10 for v in a.a)


@pytest.mark.parametrize("text, message, column", [
    ('"a" + 1', "concat() joins strings", 4),
    ('"a" < 1', "compares a string with a string, not a number", 4),
    ('substr("hello", 5, 3)', "outside this string of 5 characters", 0),
    ('ord("ab")', "one character", 4),
    ('chr(0)', "from 1 to 1114111", 4),
    ('strlen(3)', "strlen() needs a string, not a number", 7),
    ('"abc"[3]', "index 3 is out of range", 5),
    ('[i for i in 3]', "only lists, vectors and strings have items", 12),
    ('[1 for]', "expected a name after 'for'", 6),
    ('for', "'for' belongs in a list", 0),
    ('[i for i in range(0, 3) let j 2]', "expected '='", 30),
    ('search(1, 2)', "looks in a string or a list", 10),
    ('rands(0, 1, -1)', "count is a whole number", 12),
    ('range(0, 1, 0)', "step cannot be 0", 12),
    ('min([])', "min() of an empty list", 4),
    ('cross([1, 2], [1, 2, 3])', "two vectors of one size", 0),
    ('strlenn("a")', "did you mean 'strlen'", 0),
    ('[1, 2] + 1', "cannot add a number and a list", 7),
    ('[1, 2] * [1, 2]', "vdot() is the dot product", 7),
    ('[1, 2] - [1, 2, 3, 4]', "lists of 2 and 4 numbers", 7),
    ('[1, 2] / 0', "division by zero", 7),
    ('concatt("a")', "did you mean 'concat'", 0),
])
def test_errors_name_the_column(text, message, column):
    span = Span("s.yaml", 3, 10)
    with pytest.raises(ExpressionError) as e:
        evaluate(text, dict(CONSTANTS), span)
    assert message in e.value.message
    assert e.value.span.line == 3 and e.value.span.column == 10 + column


def test_strings_and_lists_are_bounded_by_the_limits():
    small = Limits(max_string_length=10, max_list_length=5)
    assert text_of('concat("abcde", "fghij")') == "abcdefghij"
    with pytest.raises(ExpressionError, match="longer than the limit of 10.*--max-string-length"):
        ev('concat("abcde", "fghijk")', limits=small)
    with pytest.raises(ExpressionError, match="more than 5 items.*--max-list-length"):
        ev('range(0, 5)', limits=small)
    with pytest.raises(ExpressionError, match="this list has more than 5 items"):
        ev('concat([1, 2, 3], [4, 5, 6])', limits=small)
    with pytest.raises(ExpressionError, match="this list has more than 5 items"):
        ev('[each [1, 2, 3], each [4, 5, 6]]', limits=small)
    with pytest.raises(ExpressionError, match="more than the limit of 5"):
        ev('rands(0, 1, 6)', limits=small)
    with pytest.raises(ExpressionError, match="longer than the limit of 10"):
        ev('format(1, 11, 0)', limits=small)
    # nested loops that make nothing are bounded too: steps count, however they nest
    with pytest.raises(ExpressionError, match="more than 5 list items and comprehension steps"):
        ev('[0 for i in [1, 2] for j in [1, 2] for k in [1, 2] if 0]', limits=small)
    with pytest.raises(ExpressionError, match="more than 5 list items"):
        ev('[range(0, 2) for i in [1, 2]]', limits=small)


# ------------------------------------------------------------------ in scenes

def test_a_text_from_an_expression_and_per_instance(tmp_path):
    scene = tmp_path / "t.yaml"
    scene.write_text(
        "functions:\n  fact: {params: [n], value: 'if(n == 0, 1, n*fact(n - 1))'}\n"
        "objects:\n  - text: {text: {expr: 'str(\"6! = \", fact(6))'}, font: timrom.ttf}\n"
        "  - repeat: {i: {from: 1, to: 3}}\n"
        "    text: {text: {expr: 'concat(\"n\", str(i))'}, font: timrom.ttf}\n"
        "    translate: i*y\n", encoding="utf-8")
    s = gencompile.build(gencompile.load(str(scene)))
    texts = [o.text for o in s.objects]
    assert texts == ["6! = 720", "n1", "n2", "n3"]


def test_object_names_from_expressions(tmp_path):
    s = build("objects:\n  - repeat: {i: {from: 1, to: 3}}\n"
              "    sphere: {center: i*x, radius: 0.4}\n"
              "    name: {expr: 'concat(\"ball \", str(i))'}\n"
              "  - box: {corner1: 0, corner2: 1}\n    name: {expr: 'strupr(\"lid\")'}\n")
    assert [o.name for o in s.objects] == ["ball 1", "ball 2", "ball 3", "LID"]
    with pytest.raises(GenCompileError, match="without control characters") as e:
        build("objects:\n  - box: {corner1: 0, corner2: 1}\n    name: {expr: 'chr(10)'}\n")
    assert (e.value.span.line, e.value.span.column) == (3, 18)


def test_polygon_points_and_paths_from_expressions():
    s = build("params:\n  sq: '[[0, 0], [2, 0], [2, 2], [0, 2]]'\n"
              "objects:\n  - linear_extrude:\n      height: 1\n      profile:\n"
              "        polygon: {points: '[[cos(radians(a)), sin(radians(a))] for a in "
              "range(0, 359, 90)]', paths: '[[k for k in range(0, 3)]]'}\n")
    (o,) = s.objects
    prof = o.profile
    assert prof.paths == ((0, 1, 2, 3),)
    assert np.allclose(prof.points, [[1, 0], [0, 1], [-1, 0], [0, -1]], atol=1e-12)


def test_scene_errors_name_their_line_and_column():
    with pytest.raises(GenCompileError) as e:
        build("objects:\n  - text: {text: {expr: '1 + 2'}, font: timrom.ttf}\n")
    assert "expected a string here, but the expression gives a number" in e.value.message
    assert (e.value.span.line, e.value.span.column) == (2, 25)
    with pytest.raises(GenCompileError) as e:
        build("objects:\n  - sphere: {radius: 'len(strr(1))'}\n")
    assert "did you mean 'str'" in e.value.message
    assert (e.value.span.line, e.value.span.column) == (2, 27)


def test_the_cli_has_the_new_limits():
    from gencompile.cli import LIMIT_HELP
    assert "max_string_length" in LIMIT_HELP and "max_list_length" in LIMIT_HELP
    assert os.path.exists(os.path.join(os.path.dirname(__file__), "..", "tools",
                                       "mcad_font_data.py"))
