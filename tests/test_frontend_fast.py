"""The fast front end gives what the plain one gives.

- libyaml's event stream builds the same Document (data, every value's and key's
  position) or the same LoadError as PyYAML's own parser, on every scene, every bad
  case and fuzzed YAML; positions agree with PyYAML's composer marks;
- jsonschema-rs never calls valid what python-jsonschema rejects, and the reference
  validator that skips valid items gives the same diagnostic as plain python-jsonschema;
- the literal-number shortcuts in expansion and SDL formatting give the same values.
"""
import glob
import json
import os

import jsonschema
import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings

import gencompile
from gencompile import loader, schema
from gencompile.backends import pov
from gencompile.diagnostics import GenCompileError, LoadError, SchemaError
from gencompile.schema_fast import compiled_check, reference_validator

import strategies as S
from conftest import ROOT

SCENES = sorted(glob.glob(os.path.join(ROOT, "examples", "**", "*.yaml"), recursive=True)
                + glob.glob(os.path.join(ROOT, "tests", "bad", "*.yaml"))
                + glob.glob(os.path.join(ROOT, "bench", "*.yaml")))
FUZZ = settings(max_examples=300, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow])


def outcome(build):
    """What a loader makes of a text: the document's contents, or its error."""
    try:
        doc = build()
    except LoadError as e:
        return ("error", e.message, e.span.line, e.span.column, tuple(map(str, e.span.path)))
    return ("ok", doc.data, doc.spans, doc.key_spans)


def with_libyaml(text):
    return outcome(lambda: loader.load_text(text, "f.yaml"))


def with_pyyaml(text):
    def build():
        try:
            return loader._build(yaml.SafeLoader(text), text, "f.yaml")
        except yaml.YAMLError:
            return loader.load_text(text, "f.yaml")   # for its wording of the error
    return outcome(build)


def test_libyaml_is_used():
    assert loader._CParser is not None, "PyYAML without libyaml: the loader is slow"


@pytest.mark.parametrize("path", SCENES, ids=lambda p: os.path.relpath(p, ROOT))
def test_same_document_as_pyyaml(path):
    with open(path, "rb") as f:
        raw = f.read()
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        pytest.skip("not UTF-8: refused before parsing")
    if "\x00" in text:
        pytest.skip("NUL byte: refused before parsing")
    assert with_libyaml(text) == with_pyyaml(text)


@FUZZ
@given(S.yaml_texts)
def test_same_document_as_pyyaml_fuzzed(text):
    assert with_libyaml(text) == with_pyyaml(text)


LIMIT_CASES = [
    ("a: [1, 2, 3]\n", 6, 0),
    ("a: [1, 2, 3]\n", 5, 0),
    ("a: &x [1, [2, 3]]\nb: *x\nc: *x\n", 9, 10),
    ("a: &x [1, [2, 3]]\nb: *x\nc: *x\n", 9, 9),
    ("a: &x [1, [2, 3]]\nb: *x\nc: *x\n", 8, 10),
    ("a: &x [1, {k: }]\nb: [*x, *x, {c: *x}]\n", 100, 11),
    ("a: &x [1, {k: }]\nb: [*x, *x, {c: *x}]\n", 100, 12),
    ("- &a [1, 2]\n- &b [*a, *a]\n- [*b, *b]\n", 100, 13),
    ("- &a [1, 2]\n- &b [*a, *a]\n- [*b, *b]\n", 100, 14),
]


@pytest.mark.parametrize("text,max_values,max_alias", LIMIT_CASES)
def test_value_limits_are_the_same_with_libyaml_and_pyyaml(text, max_values, max_alias):
    limits = (max_values, max_alias)
    fast = outcome(lambda: loader.load_text(text, "f.yaml", *limits))
    slow = outcome(lambda: loader._build(yaml.SafeLoader(text), text, "f.yaml", limits))
    assert fast == slow


def test_values_written_and_values_repeated_are_counted_apart():
    text = "a: [1, 2, 3]\n"   # the mapping, its key, the list and three numbers: 6 values
    loader.load_text(text, max_values=6, max_alias_values=0)
    with pytest.raises(LoadError) as e:
        loader.load_text(text, max_values=5)
    assert e.value.message == ("the file holds more than 5 values (raise the limit with "
                               "--max-values)")
    assert (e.value.span.line, e.value.span.column) == (1, 11)
    # 9 values written; the anchored list stands for 5, which each alias repeats.
    bomb = "a: &x [1, [2, 3]]\nb: *x\nc: *x\n"
    doc = loader.load_text(bomb, max_values=9, max_alias_values=10)
    assert doc.data["c"] == [1, [2, 3]]
    with pytest.raises(LoadError) as e:
        loader.load_text(bomb, max_values=9, max_alias_values=9)
    assert e.value.message == ("aliases repeat more than 9 values (an alias bomb? raise the "
                               "limit with --max-alias-values)")
    assert (e.value.span.line, e.value.span.column) == (3, 4)
    # Nested aliases: *b repeats the 7 values [*a, *a] stands for.
    nested = "- &a [1, 2]\n- &b [*a, *a]\n- [*b, *b]\n"
    loader.load_text(nested, max_alias_values=20)
    with pytest.raises(LoadError) as e:
        loader.load_text(nested, max_alias_values=19)
    assert (e.value.span.line, e.value.span.column) == (3, 8)


def composer_marks(text):
    """{path: (line, col)} of values and of keys, from PyYAML's composer (no aliases)."""
    values, keys = {}, {}
    todo = [((), yaml.compose(text, Loader=yaml.SafeLoader))]
    while todo:
        path, node = todo.pop()
        values[path] = (node.start_mark.line + 1, node.start_mark.column + 1)
        if isinstance(node, yaml.SequenceNode):
            todo.extend((path + (i,), n) for i, n in enumerate(node.value))
        elif isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                keys[path + (k.value,)] = (k.start_mark.line + 1, k.start_mark.column + 1)
                todo.append((path + (k.value,), v))
    return values, keys


@pytest.mark.parametrize("path", sorted(glob.glob(os.path.join(ROOT, "examples", "**", "*.yaml"),
                                                  recursive=True)),
                         ids=lambda p: os.path.relpath(p, ROOT))
def test_positions_are_pyyaml_marks(path):
    text = open(path, encoding="utf-8").read()
    doc = loader.load_text(text, path)
    values, keys = composer_marks(text)
    assert doc.spans == values
    assert doc.key_spans == keys
    for p, (line, col) in list(values.items())[::7]:
        s = doc.span(p)
        assert (s.line, s.column, s.path) == (line, col, p)
    for p, (line, col) in list(keys.items())[::7]:
        s = doc.span(p, key=True)
        assert (s.line, s.column) == (line, col)


@pytest.mark.parametrize("text", ["a: \ud800\n", "a: [1, 2]\nb: \ufeff\n", "{a: }", "? x",
                                  "a: !!str 5\n", "a: !foo 5\n", "'a': {b: , c: }"])
def test_texts_libyaml_cannot_take_are_read_by_pyyaml(text):
    assert with_libyaml(text) == with_pyyaml(text)


def test_span_falls_back_to_the_enclosing_value():
    doc = loader.load_text("a: &x {b: [1, 2]}\nc: *x\nd: 'text'\n")
    assert (doc.span(("a", "b", 1)).line, doc.span(("a", "b", 1)).column) == (1, 15)
    # Inside an alias everything is placed at the alias.
    assert (doc.span(("c", "b", 1)).line, doc.span(("c", "b", 1)).column) == (2, 4)
    assert (doc.span(("c", "b"), key=True).line, doc.span(("c", "b"), key=True).column) == (2, 4)
    # Paths that are not in the document: the nearest value that is.
    assert (doc.span(("d", "x")).line, doc.span(("d", "x")).column) == (3, 4)
    assert (doc.span(("a", "b", 7)).line, doc.span(("a", "b", 7)).column) == (1, 11)
    assert (doc.span(("nothing",)).line, doc.span(("nothing",)).column) == (1, 1)
    assert doc.span(("a", "b"), key=True).column == 8


def test_big_mapping_keys_are_found():
    text = "objects: []\ndefine:\n" + "".join(f"  d{i}: {{sphere: {{radius: 1}}}}\n"
                                              for i in range(100))
    doc = loader.load_text(text)
    assert doc.span(("define", "d73"), key=True).line == 76
    assert doc.span(("define", "d73", "sphere", "radius")).line == 76


# ---------------------------------------------------------------- validation

def plain_diagnostic(doc):
    """The diagnostic python-jsonschema gives on its own (the code before the fast path)."""
    real = schema._validator, schema._fast
    python = schema._python_schema()[0]
    schema._validator = lambda ref=None: jsonschema.Draft202012Validator(
        schema._schema_for(python, ref))
    schema._fast = lambda ref=None: (lambda data: False)
    try:
        return diagnostic(doc)
    finally:
        schema._validator, schema._fast = real


def diagnostic(doc):
    try:
        schema.validate(doc)
    except SchemaError as e:
        return (e.message, e.span.line, e.span.column, e.span.path)
    return None


def loadable(paths):
    for p in paths:
        try:
            yield loader.load_file(p)
        except GenCompileError:
            pass


@pytest.mark.parametrize("path", SCENES, ids=lambda p: os.path.relpath(p, ROOT))
def test_compiled_check_agrees_with_python_jsonschema(path):
    for doc in loadable([path]):
        if not isinstance(doc.data, dict):
            continue
        fast = compiled_check(schema.scene_schema())(doc.data)
        plain = jsonschema.Draft202012Validator(schema._python_schema()[0]).is_valid(doc.data)
        assert not fast or plain
        assert diagnostic(doc) == plain_diagnostic(doc)


def many_objects(n, bad):
    """n spheres; the objects at the indexes in `bad` have problems of several kinds."""
    lines = ["objects:"]
    faults = ["  - sphere: {radius: 1, centre: [0, 0, 0]}",
              "  - sphere: {center: [0, 0, 0]}",
              "  - sphere: {radius: [1, 2], center: [0, 0]}",
              "  - box: {corner1: [0, 0, 0], corner2: 5}",
              "  - union: [{sphere: {radius: 1}}, {sphere: {radius: true}}]\n    material: {pigment: 3}",
              "  - sphere: {radius: 1}\n    transform: [{translate: [1, 0, 0], rotate: [0, 0, 1]}]",
              "  - sphere: {radius: 1}\n    name: \"ball\\n\""]
    for i in range(n):
        lines.append(faults[bad.index(i) % len(faults)] if i in bad
                     else f"  - sphere: {{radius: 1, center: [{i}, 0, 0]}}\n    material: Red")
    return loader.load_text("\n".join(lines) + "\n", "many.yaml")


@pytest.mark.parametrize("bad", [[0], [39], [5, 20], [17, 3, 30, 31], [10, 11, 12, 13, 14, 15],
                                 [1, 2, 3, 4, 5, 33, 34]])
def test_same_diagnostic_as_python_jsonschema_in_long_lists(bad):
    doc = many_objects(40, sorted(bad))
    assert diagnostic(doc) is not None
    assert diagnostic(doc) == plain_diagnostic(doc)


def test_item_checks_are_compiled_from_the_ecma_schema():
    # python-jsonschema reads the schema with Python's regexes ('$' -> '\\Z', which
    # jsonschema-rs cannot compile); each of its mappings has the original as its twin.
    python, twins = schema._python_schema()
    items = [n for n in _mappings(python) if isinstance(n.get("items"), dict)]
    assert items
    for node in items:
        twin = twins[id(node["items"])]
        assert schema._for_python(twin) == node["items"]
        assert "\\Z" not in json.dumps(twin)
    name = "^[a-z]+$"   # Python's '$' would also match before the final newline
    root = {"$schema": "https://json-schema.org/draft/2020-12/schema",
            "type": "array", "items": {"type": "string", "pattern": name}}
    data = ["ok"] * 20 + ["bad\n"]
    py = schema._for_python(root)
    fast = reference_validator(py, py, compiled_root=root, twins=schema._pair_up(py, root, {}))
    assert [e.path[0] for e in fast.iter_errors(data)] == [20]


def _mappings(node):
    if isinstance(node, dict):
        yield node
        for v in node.values():
            yield from _mappings(v)
    elif isinstance(node, list):
        for v in node:
            yield from _mappings(v)


def test_long_lists_inside_alternatives_keep_every_error():
    # anyOf keeps all its branches' errors: no item may be skipped there.
    root = {"$schema": "https://json-schema.org/draft/2020-12/schema",
            "anyOf": [{"type": "array", "items": {"type": "integer"}},
                      {"type": "array", "items": {"type": "string"}}]}
    data = list(range(20)) + ["a", 2.5, "b"]
    fast = [e.message for e in reference_validator(root, root).iter_errors(data)]
    plain = [e.message for e in jsonschema.Draft202012Validator(root).iter_errors(data)]
    assert fast == plain
    ctx = lambda v: sorted(str(e.path) for e in next(v.iter_errors(data)).context)
    assert ctx(reference_validator(root, root)) == ctx(jsonschema.Draft202012Validator(root))


def test_values_jsonschema_rs_cannot_check_go_to_python_jsonschema():
    check = compiled_check(schema.scene_schema())
    nan = {"objects": [{"sphere": {"radius": float("nan")}}]}
    assert jsonschema.Draft202012Validator(schema.scene_schema()).is_valid(nan)
    schema.validate(loader.load_text("objects:\n  - sphere: {radius: .nan}\n"))  # no error
    assert check({"objects": [{"sphere": {"radius": 10 ** 40}}]}) in (True, False)


# ---------------------------------------------------------------- literal shortcuts

def old_num(x):
    a = np.asarray(x, dtype=float)
    return "%.8g" % float(np.where(np.abs(a) < 1e-12, 0.0, a) + 0.0)


@pytest.mark.parametrize("x", [0.0, -0.0, 1e-13, -1e-13, 1e-12, 3.14159265358979, -2, 7,
                               float("inf"), float("-inf"), float("nan"), 1e300,
                               np.float32(0.1), np.float64(-0.0), np.asarray(2.5),
                               np.asarray(-1e-20), np.int64(3)])
def test_sdl_numbers_as_before(x):
    assert pov.num(x) == old_num(x)


def test_literal_vectors_and_colours_as_before():
    text = ("objects:\n  - sphere: {radius: 1, center: [1, 2.5, -0.0]}\n"
            "    material: {pigment: [0.1, 0.2, 0.3, 0.4, 0.5]}\n"
            "  - sphere: {radius: 1, center: [1, '2*2', 3]}\n"
            "    material: {pigment: [1, 0, 0]}\n")
    scene = gencompile.build(gencompile.load_string(text))
    a, b = scene.objects
    assert a.center.tolist() == [1.0, 2.5, -0.0] and a.center.dtype == np.float64
    assert b.center.tolist() == [1.0, 4.0, 3.0]
    c = a.material.pigment.color
    assert c.rgb.tolist() == [0.1, 0.2, 0.3] and (c.filter, c.transmit) == (0.4, 0.5)
    assert b.material.pigment.color.rgb.tolist() == [1.0, 0.0, 0.0]
