"""The compiled tokenizer (gencompile._scan) gives what the numpy one gives.

literal_tokens.number_tokens and list_items run in C when the core is built; their numpy
versions (number_tokens_numpy, list_items_numpy) are the fallback and the reference.
Every case compares the two: the skeleton, each token's place, the values bit for bit,
the int/float flags, the items' skeleton ids, starts and lines, or both refusing.
"""
import os
import random

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from gencompile import compiled, literal_tokens as lt

SCAN = compiled.core("gencompile._scan")
needs_core = pytest.mark.skipif(SCAN is None, reason="GENCOMPILE_NO_CORE is set")


def test_the_core_is_built():
    """`make setup` builds it; only GENCOMPILE_NO_CORE=1 may leave it out."""
    if os.environ.get("GENCOMPILE_NO_CORE", "") in ("", "0"):
        assert SCAN is not None, "gencompile._scan was not built (pip install -e . builds it)"
        assert lt._SCAN is SCAN


def _tokens(function, raw):
    """What number_tokens (or its numpy version) finds in `raw`, or "unfit"."""
    try:
        masked, tokens = function(raw)
        values, integer = tokens.values()
    except lt.Unfit:
        return "unfit"
    return (masked, tokens.s.tolist(), tokens.e.tolist(), bool(tokens.exponents),
            np.asarray(values, np.float64).tobytes(), np.asarray(integer, bool).tolist())


def _numpy_tokens(raw):
    return _tokens(lt.number_tokens_numpy, raw)


def _compiled_tokens(raw):
    return _tokens(lt.number_tokens, raw)


ALPHABET = list("0123456789.-+eE ,[]{}:\nax0-1.5") + ["\t", "#", "\x00", "\xe9", "'"]
NUMBERS = ["0", "-0", "1", "-1", "10", "0.5", "-0.5", "1.25", "0.000", "3.14159",
           "123456789012345", "1234567890123456", "0.1234567890123456789", "-99999999.99",
           "1.0e+5", "1.5E-3", "-2.0e+300", "1.0e+999", "0.0e-999",
           "1e5", "1.e5", ".5", "1.", "+1", "010", "00", "-", ".", "1.2.3", "1-2", "1+e",
           "1_000", "1:30", "0x1f", "e5", "1ee5"]


def _texts():
    chars = st.text(st.sampled_from(ALPHABET), max_size=60)
    tokens = st.lists(st.sampled_from(NUMBERS + [" ", ", ", "[", "]", "{a: ", "}", "\n",
                                                 "\n  - ", "x", "e"]), max_size=30).map("".join)
    return st.one_of(chars, tokens)


@needs_core
@settings(max_examples=1500, deadline=None)
@given(_texts())
def test_tokens_as_numpy_reads_them(text):
    raw = text.encode("latin-1")
    assert _compiled_tokens(raw) == _numpy_tokens(raw)


@needs_core
@pytest.mark.parametrize("token", NUMBERS)
@pytest.mark.parametrize("place", ["[%s]", "a: %s\n", "%s", "{x: %s, y: 2}", "x%s", "%sx"])
def test_each_token_form_in_each_place(token, place):
    raw = (place % token).encode()
    assert _compiled_tokens(raw) == _numpy_tokens(raw)


def _items(function, raw, head, **positions):
    try:
        kinds, group, starts, lines, newlines, tokens = function(raw, head, **positions)
        values, integer = tokens.values()
    except lt.Unfit:
        return "unfit"
    if positions:                 # no int/float flags: the places are found again on request
        integer = np.zeros(0, bool)
    return (list(kinds), group.tolist(), starts.tolist(), lines.tolist(), newlines,
            tokens.s.tolist(), tokens.e.tolist(), np.asarray(values).tobytes(),
            np.asarray(integer, bool).tolist() if integer.size else None)


def _literal_list(rng, n, indent):
    pad = " " * indent
    out = []
    for _ in range(n):
        x, y = rng.choice(NUMBERS[:19]), rng.choice(NUMBERS[:19])
        form = rng.randrange(4)
        if form == 0:
            out.append(f"{pad}- sphere: {{radius: {x}, center: [{y}, 1, 2]}}\n")
        elif form == 1:
            out.append(f"{pad}- box: {{corner1: [{x}, 0, 0], corner2: [1, {y}, 1]}}\n"
                       f"{pad}  material: {{pigment: [{y}, {x}, 0.5]}}\n")
        elif form == 2:
            out.append(f"{pad}- sphere:\n{pad}    radius: {x}\n\n{pad}    center: [0, 0, {y}]\n")
        else:
            out.append(f"{pad}- {rng.choice(NUMBERS)}\n")
    return "".join(out)


@needs_core
@pytest.mark.parametrize("seed", range(40))
def test_items_as_numpy_cuts_them(seed):
    rng = random.Random(seed)
    indent = rng.choice([0, 2, 4])
    text = _literal_list(rng, rng.randrange(1, 120), indent)
    if seed % 5 == 4:                              # a byte or a token outside the subset
        at = rng.randrange(len(text))
        text = text[:at] + rng.choice(["#", "\t", "1.", "'", "é"]) + text[at:]
    raw = text.encode("utf-8")
    head = ("\n" + " " * indent + "- ").encode()
    reference = _items(lt.list_items_numpy, raw, head)
    assert _items(lt.list_items, raw, head) == reference
    values_only = _items(lt.list_items, raw, head, positions=False)
    assert values_only == (reference if reference == "unfit" else reference[:-1] + (None,))


@needs_core
def test_items_of_a_long_list_with_few_skeletons():
    rng = random.Random(7)
    rows = "".join(f"  - sphere: {{radius: 0.4, center: [{i % 100}, {rng.randrange(9)}, "
                   f"{rng.random():.3f}]}}\n    material: {{pigment: [{i % 7 / 7:.3f}, 0, 1]}}\n"
                   for i in range(5000))
    raw = rows.encode()
    got = _items(lt.list_items, raw, b"\n  - ")
    assert got == _items(lt.list_items_numpy, raw, b"\n  - ")
    assert len(got[0]) == 1 and len(got[1]) == 5000


@needs_core
def test_a_scan_error_is_unfit_not_a_crash():
    for raw in (b"[1, 2]\x00", b"a: 1.\n", b"a: '1'\n", "a: \xe9".encode("latin-1")):
        with pytest.raises(lt.Unfit):
            lt.number_tokens(raw)
    with pytest.raises(TypeError):
        SCAN.scan("text, not bytes")


@needs_core
def test_long_and_exponent_tokens_are_read_as_correctly_rounded_decimals():
    """Past 15 digits (or with an exponent) a token is read from its text; below, exactly
    by its digits and a power of ten: both give float() of the token."""
    rng = random.Random(3)
    tokens = []
    for _ in range(3000):
        digits = "".join(rng.choice("0123456789") for _ in range(rng.randrange(1, 22)))
        digits = digits.lstrip("0") or "0"
        dot = rng.randrange(1, len(digits) + 1)
        token = digits[:dot] + ("." + digits[dot:] if dot < len(digits) else "")
        if token.endswith(".") or (token.startswith("0") and len(token) > 1 and token[1] != "."):
            continue
        if rng.random() < 0.2 and "." in token:
            token += "e%s%d" % (rng.choice("+-"), rng.randrange(0, 320))
        tokens.append(rng.choice(["", "-"]) + token)
    raw = ("[" + ", ".join(tokens) + "]").encode()
    got = _compiled_tokens(raw)
    assert got == _numpy_tokens(raw)
    assert np.frombuffer(got[4]).tolist() == [float(t) for t in tokens]


@needs_core
@pytest.mark.parametrize("seed", range(30))
def test_region_end_and_head_count_as_the_regex_and_str_count(seed):
    """The list's end (the first line after it that is no item, not deeper, not blank) and
    its item count, found on an ASCII file's bytes, are _region's regex and str.count's."""
    from gencompile import literal_text

    rng = random.Random(seed)
    indent = rng.choice([0, 2, 4])
    pad = " " * indent
    lines = [rng.choice([f"{pad}- sphere: {{radius: 1}}", f"{pad}  material: x", "",
                         "   ", f"{pad}-  x", f"{pad}-x", "lights: []", " " * (indent + 1) + "y",
                         " " * max(indent - 1, 0) + "z", f"{pad}- 1"]) for _ in range(40)]
    text = "objects:\n" + f"{pad}- box: {{}}\n" + "\n".join(lines) + rng.choice(["", "\n", "  "])
    data = text.encode()
    assert literal_text._region(text, data) == literal_text._region(text)
    start = text.index("\n") + 1
    head = "\n" + pad + "- "
    for end in (len(text), rng.randrange(start, len(text) + 1)):
        assert SCAN.count_heads(data, start, end, head.encode()) == text.count(head, start, end)


@needs_core
def test_a_compile_never_places_every_token():
    """The core reads the values only; a compile that builds no plain list (loading,
    validation, the literal runs, the SDL) never asks for every token's place."""
    import gencompile
    from gencompile import loader

    text = ("camera: {location: [0, 2, -30], look_at: [0, 0, 0]}\nobjects:\n" + "".join(
        f"  - sphere: {{radius: 0.5, center: [{i}, 0, {i % 7}]}}\n"
        f"    material: {{pigment: [{i % 3 / 3:.3f}, 0.5, 1]}}\n" for i in range(500)))
    doc = loader.load_text(text, "f.yaml")
    items = doc.data["objects"]
    assert items.tokens._s is None
    sdl = gencompile.compile(doc, "pov")
    assert items.tokens._s is None and "sphere { <499, 0, 2>, 0.5" in sdl
    assert items.materialize()[3] == {"sphere": {"radius": 0.5, "center": [3, 0, 3]},
                                      "material": {"pigment": [0.0, 0.5, 1]}}


CHUNK_PIECES = [b"a", b"-", b" ", b"\n", b":", b",", b"[", b"]", b"{", b"}", b"x1", b"\x01",
                b"\t", b"#", b"- ", b"-\n", b"\xe9", b"'", b"0.5", b"  - "]


@needs_core
@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(CHUNK_PIECES), max_size=50).map(b"".join),
       st.sampled_from([0, 0, 0, 995, 1000, 1001, 1010]), st.booleans())
def test_line_shapes_as_the_value_scan_makes_them(chunk, long_run, at_line_start):
    """The core's shapes of a chunk's lines are value_scan's (a run of scalar characters
    over the longest simple key cuts its line, wherever it stands)."""
    from gencompile import value_scan

    if long_run:
        chunk = (b"\n" if at_line_start else b"").join([chunk, b"y" * long_run + chunk])
    assert value_scan.line_shapes(chunk) == value_scan._shapes(value_scan._classes(chunk))
