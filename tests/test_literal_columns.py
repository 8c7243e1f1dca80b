"""Long literal lists are validated and written by their columns, with today's outcomes.

The fast path (gencompile.literal_text) builds no dict per item: each skeleton's
representative is validated once, and the other items by their number columns against
what the schema says at each number's place (schema_fast.ColumnCheck). A column that
fails, or a schema keyword it does not work out, sends the list back to the plain
validation, whose diagnostic is then the parser path's. The SDL writer works out each
literal row's width from its numbers (pov._g8_lengths) instead of writing them twice.
"""
import numpy as np
import pytest

from gencompile import literal_text
from gencompile.backends.pov import _g8_bounds, _g8_lengths
from gencompile.schema import scene_schema, validate
from gencompile.schema_fast import ColumnCheck, Undecided

from test_literal_text import HEADER, compiled, load


def polyhedra(n, bad_at=None, bad="-1"):
    return HEADER + "objects:\n" + "".join(
        f"- polyhedron:\n    points: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, {i + 1}]]\n"
        f"    faces: [[{bad if i == bad_at else 0}, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]\n"
        for i in range(n))


def test_a_valid_list_is_validated_without_building_its_items():
    text = HEADER + "objects:\n" + "".join(
        f"  - sphere: {{radius: 0.{i % 9 + 1}, center: [{i}, 0, -{i}.5]}}\n"
        f"    material: {{pigment: [0.{i % 7}, 0.5, 1]}}\n" for i in range(300))
    doc = load(text, True)
    items = doc.data["objects"]
    assert isinstance(items, literal_text.LiteralItems)
    validate(doc)
    assert doc.data["objects"] is items and not items.built
    assert compiled(text, True, "pov") == compiled(text, False, "pov")


@pytest.mark.parametrize("bad", ["-1", "1.5", "-0.5"])
def test_a_number_outside_its_schema_gives_the_parsers_diagnostic(bad):
    text = polyhedra(100, bad_at=77, bad=bad)
    doc = load(text, True)
    assert doc.literal_lists, "the fast path was not taken"
    message = compiled(text, True, "pov")
    assert message == compiled(text, False, "pov")
    assert "objects[77].polyhedron.faces[0][0]" in message


def test_whole_numbers_pass_an_integer_column():
    text = polyhedra(100)
    doc = load(text, True)
    assert literal_text.checked(doc, lambda data: True, scene_schema())
    assert compiled(text, True, "pov") == compiled(text, False, "pov")


SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "$defs": {"count": {"type": "integer", "minimum": 0, "maximum": 10}},
    "type": "object",
    "properties": {
        "n": {"$ref": "#/$defs/count"},
        "x": {"anyOf": [{"type": "number", "exclusiveMinimum": 0}, {"type": "string"}]},
        "pair": {"type": "array", "prefixItems": [{"type": "number", "maximum": 5},
                                                  {"type": "integer"}], "maxItems": 2},
        "one": {"oneOf": [{"type": "number", "minimum": 1}, {"type": "number", "maximum": 2}]},
        "tag": {"type": "string"},
    },
    "patternProperties": {"^p_": {"type": "number", "exclusiveMaximum": 3}},
    "required": ["n"],
    "additionalProperties": False,
}


def test_column_checks_agree_with_jsonschema_item_by_item():
    import jsonschema_rs

    reference = jsonschema_rs.Draft202012Validator(SCHEMA)
    check = ColumnCheck(SCHEMA)
    rng = np.random.default_rng(7)
    values = [0, 1, 2, 2.5, 3, 4.0, 5, 6, 10, 11, -1, -0.5, 0.0, 1.5]
    shapes = [lambda a, b, c, d: {"n": a, "x": b, "pair": [c, d], "tag": "t"},
              lambda a, b, c, d: {"n": a, "one": b, "p_q": c, "x": d},
              lambda a, b, c, d: {"tag": "t", "n": a, "pair": [b, c], "one": d}]
    for shape in shapes:
        rows = rng.choice(values, (200, 4)).tolist()
        items = [shape(*[int(v) if float(v).is_integer() and k % 2 else v
                         for k, v in enumerate(r)]) for r in rows]
        columns = [np.array(c, float) for c in zip(*rows)]
        got = np.broadcast_to(check.valid(SCHEMA, items[0], columns), (len(items),))
        assert got.tolist() == [reference.is_valid(i) for i in items]


@pytest.mark.parametrize("keyword", [{"enum": [1, 2]}, {"const": 1}, {"multipleOf": 2},
                                     {"not": {"maximum": 0}}, {"if": {"minimum": 0}}])
def test_keywords_it_does_not_work_out_are_left_to_the_plain_validation(keyword):
    schema = {"type": "object", "properties": {"a": {"type": "number", **keyword}}}
    with pytest.raises(Undecided):
        ColumnCheck(schema).valid(schema, {"a": 1}, [np.array([1.0, 2.0])])


def test_number_widths_are_those_of_the_written_numbers():
    rng = np.random.default_rng(3)
    n = 20000
    values = np.concatenate([
        rng.standard_normal(n) * 10.0 ** rng.integers(-20, 25, n),
        np.round(rng.standard_normal(n) * 100, 3), rng.integers(-10**9, 10**9, n) * 1.0,
        [0.0, -0.0, 1e-4, 9.99999995e-5, 99999999.5, 99999995, 1e8, 1e7, 0.1, 1 / 3,
         12345678, 123456785, 5e-324, 1e300, np.inf, np.nan]])
    with np.errstate(all="ignore"):
        lengths, sure = _g8_lengths(values)
        bounds = _g8_bounds(values)
    assert sure.mean() > 0.9
    actual = np.array([len("%.8g" % v) for v in values.tolist()])
    assert np.array_equal(lengths[sure], actual[sure])
    assert np.all(bounds >= actual)


def test_three_decimal_numbers_have_a_tight_width_bound():
    """Numbers as programs export them (at most three decimals, below 1e4) are bounded
    within a few characters, so a row of them is known to fit a line without working out
    its widths."""
    rng = np.random.default_rng(5)
    values = np.concatenate([np.round(rng.uniform(-1e4, 1e4, 20000), 3),
                             np.round(rng.uniform(-1, 1, 20000), 3),
                             [9999.999, -9999.999, 0.001, -0.001, 0.5, 1234.5, 0.07]])
    values = values[np.abs(values) < 1e4]
    with np.errstate(all="ignore"):
        bounds = _g8_bounds(values)
    actual = np.array([len("%.8g" % v) for v in values.tolist()])
    assert np.all(bounds >= actual)
    assert np.all(bounds <= actual + 4)


@pytest.mark.parametrize("token", ["+1", "4-7", "1-", "+1.5", "1e5", "0.5e3"])
def test_tokens_beside_exponents_keep_the_parsers_outcome(token):
    """With exponents in the file, every other token still needs JSON's grammar."""
    from test_literal_text import outcome

    rows = [f"  - sphere: {{radius: 1.0e+0, center: [{i}, 0.5, 2.5e-1]}}\n" for i in range(80)]
    text = HEADER + "objects:\n" + "".join(
        r.replace("0.5", token) if i == 41 else r for i, r in enumerate(rows))
    assert outcome(text, True) == outcome(text, False)
    assert compiled(text, True, "pov") == compiled(text, False, "pov")


def test_an_imported_file_with_a_long_list_gives_the_parsers_diagnostic(tmp_path, monkeypatch):
    import gencompile
    from gencompile.diagnostics import GenCompileError

    rows = "".join(f"  - sphere: {{radius: 0.4, center: [{i}, 0, 0]}}\n" for i in range(200))
    (tmp_path / "parts.yaml").write_text("define:\n  ball:\n    sphere: {radius: 1}\n"
                                         "objects:\n" + rows)
    scene = tmp_path / "scene.yaml"
    scene.write_text("import: [parts.yaml]\n" + HEADER + "objects:\n  - ball: {}\n")
    messages = []
    for fast in (True, False):
        monkeypatch.setattr(literal_text, "ENABLED", fast)
        with pytest.raises(GenCompileError) as e:
            gencompile.compile(str(scene))
        messages.append(str(e.value))
    assert messages[0] == messages[1] and "unknown key 'objects'" in messages[0]


def test_one_skeletons_columns_are_its_numbers_row_by_row():
    """With one skeleton the columns are read straight from the numbers (no gather): a
    face index below 0 is found in its own column, not in a point's."""
    doc = load(polyhedra(100, bad_at=10), True)
    assert len(doc.literal_lists[0].firsts) == 1
    assert not literal_text.checked(doc, lambda data: True, scene_schema())
    assert literal_text.checked(load(polyhedra(100), True), lambda data: True, scene_schema())
