"""The value limit is found by a scan, before parsing, at the place the parser's count
finds it (compiler/value_scan.py).

- On generated block/flow YAML and on fuzzed lines, whenever the scan names a place, it
  is the value at which libyaml's own event stream passes the limit, and no YAML error
  comes before it;
- a big file over the limit is refused without running the YAML parser at all (so a
  mistake after that place is never reached), with the loader's message and place;
- the diagnostic quotes the line without splitting the whole file.
"""
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gencompile import loader, text as text_mod, value_scan
from gencompile.diagnostics import LoadError

FUZZ = settings(max_examples=400, deadline=None, derandomize=True,
                suppress_health_check=[HealthCheck.too_slow])


def parser_crossing(text, limit):
    """Where libyaml's events pass `limit` values (scalars and collections), None when
    they never do, or "error" when the YAML is malformed before that."""
    parser = loader._CParser(text)
    count = 0
    try:
        while True:
            event = parser.get_event()
            if event is None or isinstance(event, yaml.StreamEndEvent):
                return None
            if isinstance(event, (yaml.ScalarEvent, yaml.MappingStartEvent,
                                  yaml.SequenceStartEvent)):
                count += 1
                if count > limit:
                    return event.start_mark.line + 1, event.start_mark.column + 1
    except yaml.YAMLError:
        return "error"


# ------------------------------------------------------------ generated documents

scalars = st.sampled_from(["1", "-2.5", "0.143", "abc", "Red", "1e3", "x_y", "a b", "+1",
                           "-x", "null", "true", ".5", "a-b"])
keys = st.sampled_from(["a", "b", "center", "radius", "k1", "-k", "x.y"])


def flow(depth):
    if depth == 0:
        return scalars
    inner = flow(depth - 1)
    return st.one_of(
        scalars,
        st.lists(inner, max_size=4).map(lambda xs: "[" + ", ".join(xs) + "]"),
        st.lists(st.tuples(keys, inner), max_size=3, unique_by=lambda kv: kv[0])
        .map(lambda kvs: "{" + ", ".join(f"{k}: {v}" for k, v in kvs) + "}"),
        st.lists(inner, min_size=1, max_size=3).map(lambda xs: "[" + ",".join(xs) + "]"))


def block(depth):
    """A block node as a list of (relative indent, text) lines and how it attaches."""
    leaf = flow(2).map(lambda v: ("inline", v))
    if depth == 0:
        return leaf
    inner = block(depth - 1)
    mapping = st.lists(st.tuples(keys, inner), min_size=1, max_size=3,
                       unique_by=lambda kv: kv[0]).map(lambda kvs: ("map", kvs))
    sequence = st.lists(inner, min_size=1, max_size=3).map(lambda xs: ("seq", xs))
    return st.one_of(leaf, mapping, sequence)


def render(node, indent, style):
    """YAML lines for a block mapping or sequence node at `indent`."""
    kind, body = node
    lines = []
    if kind == "map":
        for k, value in body:
            if value[0] == "inline":
                lines.append(" " * indent + f"{k}: {value[1]}")
            else:
                lines.append(" " * indent + f"{k}:")
                deeper = indent if value[0] == "seq" and style % 2 else indent + 2
                lines += render(value, deeper, style)
    else:
        for item in body:
            if item[0] == "inline":
                lines.append(" " * indent + f"- {item[1]}")
            else:
                sub = render(item, indent + 2, style)
                lines.append(" " * indent + "- " + sub[0][indent + 2:])
                lines += sub[1:]
    return lines


documents = st.builds(
    lambda root, style, blank: "\n".join(render(root, 0, style)) + "\n" + "\n" * blank,
    st.one_of(block(3).filter(lambda n: n[0] != "inline")), st.integers(0, 3),
    st.integers(0, 1))

LINE_TOKENS = ["- ", "a: ", "b:", "  ", " ", "1", "x y", "[", "]", "{", "}", ", ", ",",
               ": ", ":", "-", "k: [1, 2]", "{a: 1}", "\n", "\n  ", "---", "#", "'q'", "*a",
               "&a ", "? ", "[]", "{}", "a:b"]
fuzzed = st.lists(st.sampled_from(LINE_TOKENS), max_size=30).map("".join)


def check_agrees(text, limit):
    got = value_scan.values_limit_crossed(text, limit)
    if got is not None:
        assert parser_crossing(text, limit) == got, (text, limit)
    return got


@FUZZ
@given(documents, st.integers(0, 60))
def test_scan_finds_the_value_the_parser_counts_past_the_limit(text, limit):
    check_agrees(text, limit)


@FUZZ
@given(fuzzed, st.integers(0, 12))
def test_scan_of_fuzzed_lines_never_disagrees_with_the_parser(text, limit):
    check_agrees(text, limit)


def test_scan_answers_for_files_programs_write():
    """Not a scan that always gives up: on generated block YAML it names the place."""
    text = coloured(300)
    answered = 0
    for limit in range(0, 5200, 37):
        if check_agrees(text, limit) is not None:
            answered += 1
        else:
            assert parser_crossing(text, limit) is None   # the file holds <= limit values
    assert answered >= 130
    indentless = "objects:\n- a: [1, 2]\n  b: {c: 3}\n- - 1\n  - x y\nlast: 1\n"
    assert [check_agrees(indentless, n) for n in range(16)] == \
        [parser_crossing(indentless, n) for n in range(16)]
    assert check_agrees(indentless, 2) == (2, 1)          # the indentless sequence


# ------------------------------------------------------------ the loader uses it

HEADER = "camera: {location: [50, 50, -150], look_at: [50, 50, 0]}\nobjects:\n"


def coloured(n):
    return HEADER + "".join(
        f"  - sphere: {{radius: 0.4, center: [{i % 100}, {i // 100 % 100}, {i // 10000}]}}\n"
        f"    material: {{pigment: [{i % 7 / 7:.3f}, {i % 11 / 11:.3f}, {i % 13 / 13:.3f}]}}\n"
        for i in range(n))


def test_a_big_file_over_the_limit_is_refused_before_it_is_parsed(monkeypatch):
    text = coloured(6000) + "  - sphere: {radius: 'unclosed\n"   # ~100,000 values
    limit = 50_000
    expected = parser_crossing(text, limit)
    assert isinstance(expected, tuple) and expected[0] < 11_000   # far from the end

    def no_parse(*args, **kwargs):
        raise AssertionError("the YAML parser ran")

    monkeypatch.setattr(loader, "_build", no_parse)
    with pytest.raises(LoadError) as e:
        loader.load_text(text, "big.yaml", max_values=limit)
    assert e.value.message == ("the file holds more than 50000 values (raise the limit "
                               "with --max-values)")
    assert (e.value.span.line, e.value.span.column) == expected
    # The quoted line comes from the text the loader had; the file is not read again.
    assert e.value.source_text is text
    assert f"{expected[0]:5d} | " in e.value.format(e.value.source_text)


def test_the_scan_and_the_parser_give_the_same_diagnostic():
    """Where the scan gives up (a comment), the parser's count says the same thing."""
    text = coloured(3000)
    limit = 40_000
    with pytest.raises(LoadError) as scanned:
        loader.load_text(text, "f.yaml", max_values=limit)
    with pytest.raises(LoadError) as parsed:
        loader.load_text("# a comment\n" + text, "f.yaml", max_values=limit)
    assert scanned.value.message == parsed.value.message
    assert (scanned.value.span.line + 1, scanned.value.span.column) == \
        (parsed.value.span.line, parsed.value.span.column)


@pytest.mark.parametrize("text", ["a\nb\r\nc\rd\x85e\u2028f\u2029g", "a\nb\nc", "", "\n\n",
                                  "only"])
def test_source_line_is_the_line_source_lines_gives(text):
    lines = text_mod.source_lines(text)
    for number in range(0, len(lines) + 2):
        expected = lines[number - 1] if 1 <= number <= len(lines) else None
        assert text_mod.source_line(text, number) == expected


def test_source_line_of_a_big_text_counts_blocks_of_lines_right():
    # lines beyond the first 4096 of a text over 1 MB are found by counting blocks
    rng = __import__("random").Random(7)
    lines = ["x" * rng.randint(0, 400) for _ in range(20000)]
    for text in ("\n".join(lines), "\n".join(lines) + "\n"):
        expected = text_mod.source_lines(text)
        for number in [1, 4096, 4097, 4098, 9999, 15000, 19999, 20000, 20001, 20002]:
            want = expected[number - 1] if 1 <= number <= len(expected) else None
            assert text_mod.source_line(text, number) == want, number
