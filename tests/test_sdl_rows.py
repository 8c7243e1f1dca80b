"""The compiled SDL rows (gencompile.backends._sdl_rows) write what Python's `%` writes.

Its "%.8g" is compared with Python's on millions of doubles (random bit patterns, short
decimals, powers of ten and their neighbours, rounding halves, integers, the extremes) and
on hypothesis' floats; `_laid_out` with the core with the numpy path it replaces (rows on
both sides of the one-line limit, every spec the core writes, one it leaves to Python);
a whole compile of literal runs with GENCOMPILE_NO_CORE=1 and without.
"""
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import gencompile
from gencompile import compiled
from gencompile.backends import pov

from conftest import run_cli

ROWS = compiled.core("gencompile.backends._sdl_rows")
built = pytest.mark.skipif(ROWS is None, reason="GENCOMPILE_NO_CORE is set")


def test_the_core_is_built():
    if not compiled.ENABLED:
        pytest.skip("GENCOMPILE_NO_CORE is set")
    assert ROWS is not None, "gencompile.backends._sdl_rows was not built (make setup builds it)"
    assert pov._ROWS is ROWS


def python_g8(values: np.ndarray) -> str:
    return "".join("%.8g\n" % x for x in values.tolist())


def assert_g8_matches(values, mirror: bool = True) -> None:
    """The core's "%.8g" of each value (and of its negation) is Python's."""
    values = np.ascontiguousarray(values, dtype=np.float64)
    if mirror:
        values = np.concatenate([values, -values])
    got, want = ROWS.g8_lines(values).split("\n"), python_g8(values).split("\n")
    bad = [(x, g, w) for x, g, w in zip(values.tolist(), got, want) if g != w]
    assert not bad, f"{len(bad)} differ, first: {bad[:5]}"
    assert len(got) == len(want)


def neighbours(values, ulps: int = 3) -> np.ndarray:
    """Each value and the doubles up to `ulps` steps either side of it."""
    out = [np.asarray(values, dtype=np.float64)]
    up = down = out[0]
    with np.errstate(over="ignore"):
        for _ in range(ulps):
            up, down = np.nextafter(up, np.inf), np.nextafter(down, -np.inf)
            out += [up, down]
    return np.concatenate(out)


@built
def test_random_bit_patterns():
    rng = np.random.default_rng(1)
    assert_g8_matches(rng.integers(0, 2**64, 1_000_000, dtype=np.uint64).view(np.float64),
                      mirror=False)


@built
def test_short_decimals_and_integers():
    rng = np.random.default_rng(2)
    k = np.arange(0, 100_000)
    scaled = [rng.integers(0, 10**9, 20_000) / 10.0**d for d in range(0, 16)]
    assert_g8_matches(np.concatenate([k / 1000, k / 7, k.astype(float), k * 1000.0 + 0.5,
                                      *scaled, np.arange(99_990_000, 100_010_000.0)]))


@built
def test_powers_of_ten_and_their_neighbours():
    powers = np.array([float(f"1e{p}") for p in range(-324, 309)])
    edges = np.array([float(f"{m}e{p}") for p in range(-12, 14)
                      for m in ("9.9999999", "9.99999995", "9.999999949", "9.9999999500001",
                                "1.00000005", "5", "2.5", "1.5")])
    assert_g8_matches(neighbours(np.concatenate([powers, edges]), ulps=4))


@built
def test_halves_of_the_eighth_digit():
    # x.xxxxxxx5 decimals, which round either way by a hair; and the exact binary halves
    rng = np.random.default_rng(3)
    digits = rng.integers(10**8, 10**9, 10_000) // 10 * 10 + 5
    decimals = np.concatenate([digits / 10.0**d for d in range(0, 20)])
    halves = np.concatenate([(rng.integers(10**7, 10**8, 5_000) + 0.5) / 2.0**s
                             for s in range(0, 30, 3)])
    known = np.array([0.123456785, 1234.56785, 0.5, 2.5, 1234567.25, 12345678.5, 0.000123456785])
    assert_g8_matches(neighbours(np.concatenate([decimals, halves, known]), ulps=1))


@built
def test_zeros_extremes_and_non_finite():
    special = [0.0, -0.0, 5e-324, 1e-323, 2.2250738585072014e-308, 2.225073858507201e-308,
               1.7976931348623157e308, 1e-4, 9.99999995e-5, 9.9999999e-5, 99999999.5,
               99999999.49999999, 2.0**53, 2.0**63, 2.0**64, 1e16, 1e22, 1e23]
    assert_g8_matches(neighbours(special, ulps=2))
    for x in (float("nan"), float("inf"), -float("inf"), -float("nan"), -0.0, 0.0):
        assert ROWS.g8(x) == "%.8g" % x


@built
@settings(max_examples=3000, deadline=None, derandomize=True)
@given(st.floats())
def test_any_float(x):
    assert ROWS.g8(x) == "%.8g" % x


@built
@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.lists(st.floats(allow_nan=False, allow_infinity=False, min_value=-1e9, max_value=1e9),
                min_size=1, max_size=200))
def test_lists_of_moderate_floats(xs):
    values = np.array(xs, dtype=np.float64)
    assert ROWS.g8_lines(values) == python_g8(values)


# -------------------------------------------------------------- _laid_out against numpy

LEAD = "\n// objects%%[%s] (line %s)\n"
ONE = "sphere { <%s, %s, %s>, %s pigment { rgb %s } }\n"
BLOCK = "sphere {\n  <%s, %s, %s>, %s\n  pigment { rgb %s }\n}\n"
FIXED = len(ONE.replace("%s", ""))


def forms(specs, head=LEAD, one=ONE, block=BLOCK):
    """The four forms of _laid_out: with %s holes, then with each column's spec."""
    with_s = (head + one, head + block)
    filled = []
    for f in with_s:
        parts = f.split("%s")
        assert len(parts) == len(specs) + 1
        filled.append(parts[0] + "".join(s + p for s, p in zip(specs, parts[1:])))
    return with_s + tuple(filled)


def table(rows: int, seed: int) -> np.ndarray:
    """Index and line columns, then five numbers of lengths that put some rows past _LINE."""
    rng = np.random.default_rng(seed)
    t = np.empty((rows, 7))
    t[:, 0] = np.arange(rows)
    t[:, 1] = 7 + 2 * np.arange(rows)
    kinds = rng.integers(0, 4, (rows, 5))
    short = rng.integers(-99, 100, (rows, 5)).astype(float)
    decimal = rng.integers(-10**6, 10**6, (rows, 5)) / 1000
    long = rng.uniform(-1e4, 1e4, (rows, 5))
    odd = rng.choice([1e-7, -3.5e22, 1e-4, 99999999.7, 0.0, 123456785.0, -1.2345678e300],
                     (rows, 5))
    t[:, 2:] = np.choose(kinds, [short, decimal, long, odd])
    return t


def laid_out_both(part, specs, lead=2, fixed=FIXED, start=0, stop=None, trim=False, **kw):
    """_laid_out of the table's columns (strided views) with the core and without."""
    f = forms(specs, **kw)
    columns = list(part.T)
    stop = len(part) if stop is None else stop
    core = pov._laid_out(columns, start, stop, specs, lead, fixed, f, trim)
    saved, pov._ROWS = pov._ROWS, None
    try:
        reference = pov._laid_out(columns, start, stop, specs, lead, fixed, f, trim)
    finally:
        pov._ROWS = saved
    whole = pov._laid_out_numpy(pov._chunk(columns, start, stop), specs, lead, fixed, f)
    assert reference == (whole[:-1] if trim else whole)
    return core, reference


class Calls:
    """The core's laid_out, counting its calls and what it gave."""

    def __init__(self, module):
        self.module, self.given = module, []

    def laid_out(self, *args):
        text = self.module.laid_out(*args)
        self.given.append(text)
        return text


@pytest.fixture
def calls(monkeypatch):
    spy = Calls(ROWS)
    monkeypatch.setattr(pov, "_ROWS", spy)
    return spy


@built
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_rows_on_both_sides_of_the_line(calls, seed):
    specs = ["%d", "%d"] + ["%.8g"] * 5
    core, reference = laid_out_both(table(2000, seed), specs)
    assert core == reference
    assert calls.given and all(t is not None for t in calls.given)
    assert "\nsphere {\n" in core and "\nsphere { <" in core      # both forms were written


@built
@pytest.mark.parametrize("specs", [["%s", "%d"] + ["%.8g"] * 5, ["%d", "%s"] + ["%s"] * 5,
                                   ["%d"] * 7, ["%s"] * 7])
def test_every_spec_the_core_writes(calls, specs):
    part = table(600, 4)
    part[::7, 0] = 3.7e21              # %d of a float past 64 bits: Python's int() digits
    part[1::7, 1] = -2.9
    core, reference = laid_out_both(part, specs)
    assert core == reference
    assert calls.given and calls.given[-1] is not None


@built
def test_no_numbers_after_the_lead(calls):
    part = table(50, 5)[:, :2]
    core, reference = laid_out_both(part, ["%d", "%d"], one="box\n", block="box {\n}\n",
                                    fixed=95)
    assert core == reference and core.count("box {\n}") == 50


@built
def test_pieces_beyond_ascii(calls):
    specs = ["%d", "%d"] + ["%.8g"] * 5
    core, reference = laid_out_both(table(300, 8), specs, head="\n// sphères «%s» %s\n")
    assert core == reference and calls.given[-1] is not None
    assert "// sphères «299»" in core


@built
def test_a_spec_the_core_does_not_write_is_left_to_python(calls):
    specs = ["%d", "%d"] + ["%.3f"] + ["%.8g"] * 4
    core, reference = laid_out_both(table(300, 6), specs)
    assert core == reference and calls.given == []


@built
def test_what_python_refuses_it_refuses_the_same_way(calls):
    part = table(100, 7)
    part[50, 0] = np.nan                                   # "%d" % nan raises ValueError
    specs = ["%d", "%d"] + ["%.8g"] * 5
    with pytest.raises(ValueError):
        pov._laid_out(list(part.T), 0, len(part), specs, 2, FIXED, forms(specs))
    assert calls.given == [None]
    with pytest.raises(ValueError):
        pov._laid_out_numpy(part, specs, 2, FIXED, forms(specs))


@built
@pytest.mark.parametrize("start, stop, trim", [(0, 300, True), (17, 200, False), (100, 300, True)])
def test_a_stretch_of_rows_and_the_last_newline(calls, start, stop, trim):
    specs = ["%d", "%d"] + ["%.8g"] * 5
    core, reference = laid_out_both(table(300, 8), specs, start=start, stop=stop, trim=trim)
    assert core == reference and calls.given == [core]


@built
def test_columns_of_any_stride_cleaned_as_chunk_cleans_them(calls):
    """A broadcast column (stride 0), a strided one, noise below 1e-12 and -0.0."""
    rows = 200
    columns = [np.arange(rows, dtype=float), np.broadcast_to(np.float64(7.0), (rows,)),
               np.linspace(-1, 1, 2 * rows)[::2], np.full(rows, -0.0),
               np.where(np.arange(rows) % 3 == 0, 3e-13, -2.5), np.full(rows, 1e-12),
               np.where(np.arange(rows) % 2 == 0, -4e-13, 5e-324)]
    specs = ["%d", "%d"] + ["%.8g"] * 5
    f = forms(specs)
    core = pov._laid_out(columns, 0, rows, specs, 2, FIXED, f)
    assert calls.given == [core]
    assert core == pov._laid_out_numpy(pov._chunk(columns, 0, rows), specs, 2, FIXED, f)
    assert "-0" not in core.replace("-0.", "")


def test_pieces_of_a_form():
    assert pov._pieces("a%sb%%c%s") == ("a", "b%c", "")
    assert pov._pieces("%s") == ("", "")
    assert pov._pieces("a%db%s") is None          # another spec
    assert pov._pieces("a%s 50% b") is None       # a % no spec takes


# -------------------------------------------------------------- a whole compile

HEADER = "camera: {location: [0, 2, -10], look_at: [0, 0, 0]}\nlights: [{location: [5, 9, -9]}]\n"


def literal_scene() -> str:
    spheres = "".join(f"  - sphere: {{radius: 0.4, center: [{i % 17}, {i // 17}, {i / 300}]}}\n"
                      f"    material: {{pigment: [{i % 7 / 7:.3f}, {i % 11 / 11:.3f}, "
                      f"{i / 300:.6f}]}}\n" for i in range(300))
    boxes = "".join(f"  - box: {{corner1: [{i}, 0, 0], corner2: [{i + 0.5}, 1, {i % 3 + 1}]}}\n"
                    f"    translate: [0, {i * 0.25}, 0]\n" for i in range(40))
    cylinders = "".join(f"  - cylinder: {{base: [{x}, 0, 0], cap: [{x}, 1, 0], radius: 0.1}}\n"
                        f"    rotate: [0, {x}, 0]\n    material: {{pigment: [0.5, 0.5, 0.5]}}\n"
                        for x in [1, 2.123456789, 3, -0.000123456, 123456.789, 7] * 8)
    inner = "".join(f"      - sphere: {{radius: {0.1 + i / 1000}, center: [{i}, 1e-7, 0]}}\n"
                    for i in range(30))
    return (HEADER + "objects:\n" + spheres + boxes + cylinders
            + "  - union:\n" + inner + "    scale: 2\n")


@built
def test_a_compile_with_and_without_the_core_gives_the_same_bytes(tmp_path, calls):
    scene = tmp_path / "literal.yaml"
    scene.write_text(literal_scene())
    with_core = gencompile.compile(str(scene))
    assert len([t for t in calls.given if t is not None]) >= 4     # every run went through C
    assert "cylinder {\n" in with_core and "\ncylinder { <" in with_core
    out = tmp_path / "no_core.pov"
    env = dict(os.environ, GENCOMPILE_NO_CORE="1")
    r = run_cli(str(scene), "-o", str(out), env=env)
    assert r.returncode == 0, r.stderr
    assert out.read_text() == with_core
    saved, pov._ROWS = pov._ROWS, None
    try:
        assert gencompile.compile(str(scene)) == with_core
    finally:
        pov._ROWS = saved


@built
def test_a_generators_instances_are_written_by_the_core_as_by_python(tmp_path, calls):
    """An instance set of a generator (one form for every member) goes through the same
    C rows: the same bytes as Python's `%`, with sin's noise near 0 cleaned alike."""
    scene = tmp_path / "generated.yaml"
    scene.write_text(HEADER + "objects:\n"
                     "  - repeat: {t: {from: 0, to: 2, count: 3001}}\n"
                     "    sphere: {center: [sin(t*pi*3), t*t*1e5 - 7, cos(t*pi)], radius: 0.01}\n"
                     "    material: {pigment: [t/2, 0.5, 1]}\n")
    with_core = gencompile.compile(str(scene))
    assert any(t is not None and t.count("sphere {") >= 3000 for t in calls.given)
    saved, pov._ROWS = pov._ROWS, None
    try:
        assert gencompile.compile(str(scene)) == with_core
    finally:
        pov._ROWS = saved
