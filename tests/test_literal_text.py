"""The text-level fast path for long literal `objects:` lists gives what the parser gives.

`gencompile.literal_text` cuts a file's `objects:` list into items, masks their numbers
and parses each distinct skeleton once. Each case here loads (and compiles) the same text
by the fast path and by the parser (`literal_text.ENABLED = False`) and compares the
Documents (data, every value's and key's position), the outputs (SDL and a mesh target)
and the diagnostics; number tokens at the edge of what YAML reads as a number are never
misread.
"""
import random

import numpy as np
import pytest

import gencompile
from gencompile import backends, ir, literal_text, loader
from gencompile.diagnostics import GenCompileError, LoadError
from gencompile.expand import expand
from gencompile.expand.runs import MIN_RUN
from gencompile.result import Result
from gencompile.schema import validate

HEADER = "camera: {location: [0, 2, -30], look_at: [0, 0, 0]}\nlights: [{location: [5, 9, -9]}]\n"


def load(text, fast, **counts):
    saved = literal_text.ENABLED
    literal_text.ENABLED = fast
    try:
        return loader.load_text(text, "f.yaml", **counts)
    finally:
        literal_text.ENABLED = saved


def outcome(text, fast, **counts):
    try:
        doc = load(text, fast, **counts)
    except LoadError as e:
        return ("error", e.message, e.span.line, e.span.column, tuple(map(str, e.span.path)))
    return ("ok", doc.data, doc.spans, doc.key_spans)


def compiled(text, fast, target):
    doc = load(text, fast)
    try:
        validate(doc)
        scene = expand(doc)
        return backends.emit(target, scene, {}, Result())
    except GenCompileError as e:
        return e.format(text)


def number(rng, kind):
    if kind == "int":
        return str(rng.choice([0, 1, -1, 7, -12, 250, 123456]))
    if kind == "exp":
        return f"{rng.uniform(-9, 9):.3f}e{rng.choice('+-')}{rng.randint(0, 12)}"
    return rng.choice([f"{rng.uniform(-50, 50):.{rng.randint(1, 6)}f}", "0.0", "-0.0",
                       repr(rng.uniform(-1, 1))])


def scene(rng, n):
    """A scene written out object by object: a few shapes of items, numbers varied."""
    indent = rng.choice([0, 2, 4])
    pad = " " * indent
    kinds = rng.sample(["int", "float", "float", "exp"], 2)

    def v(k=None):
        return number(rng, k or rng.choice(kinds))

    def item(form):
        if form == 0:
            return f"{pad}- sphere: {{radius: {abs(float(v('float'))) + 0.1:.2f}, " \
                   f"center: [{v()}, {v()}, {v()}]}}\n"
        if form == 1:
            return (f"{pad}- sphere: {{radius: 0.5, center: [{v()}, {v()}, {v()}]}}\n"
                    f"{pad}  material: {{pigment: [{rng.random():.3f}, 0.5, {v('int')}]}}\n")
        if form == 2:
            return (f"{pad}- box:\n{pad}    corner1: [{v()}, {v()}, {v()}]\n"
                    f"{pad}    corner2: [{v()}, 1, 1]\n{pad}  translate: [{v()}, 0, {v()}]\n"
                    f"{pad}  material: Red\n")
        if form == 3:
            return (f"{pad}- cylinder: {{base: [{v()}, 0, 0], cap: [{v()}, 2, 0], radius: 0.25}}"
                    f"\n{pad}  rotate: [0, {v('int')}, 0]\n{pad}  name: part_{rng.randint(1, 3)}\n")
        if form == 4:
            return (f"{pad}- union:\n{pad}    - sphere: {{radius: 1, center: [{v()}, 0, 0]}}\n"
                    f"{pad}    - box: {{corner1: [0, 0, 0], corner2: [1, {v('int')}, 1]}}\n"
                    f"{pad}  scale: {rng.choice(['2', '0.5', '[1, 2, 1]'])}\n")
        return f"{pad}- torus: {{major: 2, minor: 0.5}}\n{pad}  translate: [{v()}, {v()}, 0]\n"

    forms = rng.sample(range(6), rng.randint(1, 3))
    body = "".join(item(rng.choice(forms)) for _ in range(n))
    text = HEADER + "objects:\n" + "\n" * rng.randint(0, 2) + body
    if rng.random() < 0.3:
        text += "background: [0.1, 0.2, 0.3]\n"
    return text


def test_the_fast_path_builds_the_same_document():
    text = HEADER + "objects:\n" + "".join(
        f"  - sphere: {{radius: 0.4, center: [{i % 17}, {i // 17}, -{i % 3}.5]}}\n"
        f"    material: {{pigment: [{i / 100:.3f}, 0.5, 0.25]}}\n" for i in range(300))
    fast = load(text, True)
    assert fast.lazy is not None, "the fast path was not taken"
    assert outcome(text, True) == outcome(text, False)
    slow = load(text, False)
    for i in (0, 150, 299):
        path = ("objects", i, "material", "pigment", 2)
        assert fast.span(path) == slow.span(path)
        assert fast.span(path[:3], key=True) == slow.span(path[:3], key=True)


@pytest.mark.parametrize("seed", range(12))
def test_generated_scenes_same_document_and_same_bytes(seed):
    rng = random.Random(seed)
    text = scene(rng, rng.randint(70, 160))
    assert load(text, True).lazy is not None, "the fast path was not taken"
    assert outcome(text, True) == outcome(text, False)
    target = "pov" if seed % 3 else "stl"
    assert compiled(text, True, target) == compiled(text, False, target)


@pytest.mark.parametrize("target", ["pov", "obj"])
def test_literal_runs_read_the_number_columns(target):
    text = HEADER + "objects:\n" + "".join(
        f"- sphere: {{radius: 1, center: [{i}, {(-1) ** i * i / 8 if i % 3 else i}, 0]}}\n"
        for i in range(100))     # ints and floats in one column: one skeleton, one run
    doc = load(text, True)
    assert doc.literal_lists, "the fast path was not taken"
    assert len(doc.literal_lists[0].firsts) == 1
    assert outcome(text, True) == outcome(text, False)
    assert compiled(text, True, target) == compiled(text, False, target)


# Tokens at the edge of what PyYAML reads as int or float (YAML 1.1): strings, octal,
# sexagesimal, underscores, exponents without a dot or sign, infinities ...
EDGE = ["1e5", "1.0e+5", "1.0e5", "1E+5", "1.5E-3", "010", "0", "-0", "-0.0", "00", ".5",
        "-.5", "1.", "1_000", "0x1F", "0o7", "0b11", "+1", "+1.5", "inf", ".inf", "-.inf",
        ".nan", "1:30", "1:30.5", "190:20:30", "1-2", "1.2.3", "--1", "1e+5", "12e-3", "7.e+1",
        "99999999999999999999999", "1.0e+400", "-1.0e-400", "12.5", "2001-12-14", "0.1e+1", "1__0",
        "1.5_5", "3d", "x1", "1x", "~", "null", "true", "yes", "on", "No", "-", "0.", "-0x1",
        # an e or E touching a number character (the masking then keeps e and E in runs)
        "e5", "5e", "E-1", "-e", "e.", "1.0E+5e", "x.e+1"]


@pytest.mark.parametrize("token", EDGE)
def test_number_tokens_at_the_edge_are_never_misread(token):
    rows = [f"  - sphere: {{radius: 1, center: [{i}, 0.5, {i}]}}\n" for i in range(80)]
    everywhere = HEADER + "objects:\n" + "".join(
        r.replace("0.5", token) for r in rows)
    once = HEADER + "objects:\n" + "".join(
        r.replace("0.5", token) if i == 41 else r for i, r in enumerate(rows))
    block = HEADER + "objects:\n" + "".join(
        f"  - sphere:\n      radius: {token if i % 2 else 1}\n      center: [{i}, 0, 0]\n"
        for i in range(80))
    for text in (everywhere, once, block):
        assert outcome(text, True) == outcome(text, False)
    if token in NUMBERS:
        assert load(everywhere, True).lazy is not None, "the fast path was not taken"


NUMBERS = ["1.0e+5", "1.5E-3", "0", "-0", "-0.0", "12.5", "99999999999999999999999",
           "1.0e+400", "-1.0e-400", "0.1e+1"]


def test_runs_inside_items_placed_on_request():
    children = "".join(f"      - sphere: {{radius: 0.2, center: [{{i}}, {k}, 0]}}\n"
                       for k in range(MIN_RUN))
    text = HEADER + "objects:\n" + "".join(
        "  - union:\n" + children.replace("{i}", str(i)) + f"    translate: [0, 0, {i}]\n"
        for i in range(64))
    doc = load(text, True)
    assert doc.lazy is not None
    fast = doc.item_positions(("objects", 5, "union"))
    slow = load(text, False).item_positions(("objects", 5, "union"))
    assert fast is not None and all(np.array_equal(a, b) for a, b in zip(fast, slow))
    validate(doc)
    assert any(isinstance(n, ir.InstanceSet) and n.literal is not None
               for o in expand(doc).objects for n in getattr(o, "children", []))
    assert compiled(text, True, "pov") == compiled(text, False, "pov")


def test_a_diagnostic_in_the_last_item_is_the_same():
    rows = [f"  - sphere: {{radius: 0.4, center: [{i}, 0, 0]}}\n    material: "
            f"{{pigment: [0.{i % 10}, 0.5, 0.5]}}\n" for i in range(500)]
    rows[-1] = rows[-1].replace("center", "centre")
    text = HEADER + "objects:\n" + "".join(rows)
    assert load(text, True).lazy is not None
    message = compiled(text, True, "pov")
    assert message == compiled(text, False, "pov")
    assert "f.yaml:1002:" in message and "did you mean 'center'" in message


@pytest.mark.parametrize("change", [
    ("radius: 0.4, ", "radius: 0.4, radius: 1, "),       # a duplicate key: a load error
    ("center: [3,", "center: [3,,"),                     # a syntax error
    ("center: [3, 0", "center: [3, 0 # a comment\n      "),
    ("radius: 0.4", "radius: &r 0.4"),                   # an anchor
    ("radius: 0.4", "radius: '0.4'"),
    ("radius: 0.4", "radius: !!float 0.4"),
    ("center: [3, 0, 0]}", "center: [3, 0, 0]}\n   bad: 1"),   # less indented than the item
    ("center: [3, 0, 0]}", "center: [3, 0, 0]}\n  bad: 1"),    # a key at the list's indent
    ("center: [3, 0, 0]}", "center: [3, 0, 0]}\n---\n"),      # a second document
    ("center: [5,", "center: [5,\t"),
    ("center: [5, 0, 0]}\n", "center: [5, 0, 0]}\r\n"),
    ("radius: 0.4, center: [7,", "name: caf\u00e9, radius: 0.4, center: [7,"),
    ("  - sphere: {radius: 0.4, center: [9, 0, 0]}\n", "  - text: |\n      9\n"),
    ("  - sphere: {radius: 0.4, center: [9, 0, 0]}\n", "  -\n    sphere: {radius: 1}\n"),
    ("radius: 0.4, center: [11", "{1: 2}: 3, radius: 0.4, center: [11"),
    ("radius: 0.4, center: [12", "radius: 0.4, 12: x, center: [12"),
])
def test_texts_outside_the_fast_path_give_the_parsers_outcome(change):
    rows = "".join(f"  - sphere: {{radius: 0.4, center: [{i}, 0, 0]}}\n" for i in range(100))
    text = HEADER + "objects:\n" + rows.replace(*change)
    assert outcome(text, True) == outcome(text, False)


def test_the_value_limit_is_counted_as_the_parser_counts():
    text = HEADER + "objects:\n" + "".join(
        f"  - sphere: {{radius: 0.4, center: [{i}, 0, 0]}}\n" for i in range(200))
    total = len(load(text, False).spans) + len(load(text, False).key_spans)
    for limit in (total - 50, total - 1, total, total + 1):
        assert outcome(text, True, max_values=limit) == outcome(text, False, max_values=limit)
    fast = load(text, True)
    assert fast.lazy is not None and fast.written == load(text, False).written == total


def test_a_list_that_only_looks_far_over_the_limit_still_takes_the_fast_path():
    # the first item is dense in values, the others are long numbers: guessed from the
    # first item, the list is far over the limit (the value scan is asked first), but
    # it is not
    first = "  - sphere: {radius: 1, center: [0, 0, 0], tags: [%s]}\n" % ",".join("1" * 60)
    rest = "".join(f"  - sphere: {{radius: 0.400000000001, center: [{i}.0000000000001, "
                   "0.0000000000001, 2.0000000000001]}\n" for i in range(1, 300))
    text = HEADER + "objects:\n" + first + rest
    total = len(load(text, False).spans) + len(load(text, False).key_spans)
    assert literal_text.looks_far_over(text, total + 10)
    assert load(text, True, max_values=total + 10).lazy is not None, "the fast path was not taken"
    for limit in (total + 10, total, total - 1):
        assert outcome(text, True, max_values=limit) == outcome(text, False, max_values=limit)


def test_a_list_just_under_the_limit_takes_the_fast_path():
    text = HEADER + "objects:\n" + "".join(
        f"  - sphere: {{radius: 0.4, center: [{i}, 0, 0]}}\n" for i in range(200))
    total = len(load(text, False).spans) + len(load(text, False).key_spans)
    assert load(text, True, max_values=total).lazy is not None, "the fast path was not taken"


def test_a_scene_file_compiles_to_the_same_bytes(tmp_path, monkeypatch):
    text = HEADER + "objects:\n" + "".join(
        f"  - sphere: {{radius: 0.3, center: [{i % 10}, {i // 10}, 0]}}\n" for i in range(120))
    path = tmp_path / "cloud.yaml"
    path.write_text(text)
    fast = gencompile.compile(str(path))
    monkeypatch.setattr(literal_text, "ENABLED", False)
    assert fast == gencompile.compile(str(path))


def test_the_garbage_collector_is_handed_back_after_a_compile(tmp_path):
    """The fast path pauses the cyclic collector while it builds the items and freezes
    what is alive while the Document compiles: afterwards the collector is on and nothing
    stays frozen, whether the compile succeeds or fails."""
    import gc

    rows = [f"  - sphere: {{radius: 0.3, center: [{i}, 0, 0]}}\n" for i in range(100)]
    good, bad = tmp_path / "good.yaml", tmp_path / "bad.yaml"
    good.write_text(HEADER + "objects:\n" + "".join(rows))
    bad.write_text(HEADER + "objects:\n" + "".join(rows[:-1]) + rows[-1].replace("0.3", "-1"))
    assert gc.isenabled()
    frozen = gc.get_freeze_count()
    assert load(good.read_text(), True).literal_lists, "the fast path was not taken"
    assert gc.isenabled() and gc.get_freeze_count() == frozen
    gencompile.compile(str(good))
    assert gc.isenabled() and gc.get_freeze_count() == frozen
    with pytest.raises(GenCompileError, match="radius"):
        gencompile.compile(str(bad))
    assert gc.isenabled() and gc.get_freeze_count() == frozen
