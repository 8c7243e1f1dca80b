"""The expression language: values, vectorised evaluation, and what it refuses."""
import math

import numpy as np
import pytest

from gencompile.diagnostics import ExpressionError, Span
from gencompile.expr import CONSTANTS, Value, evaluate, parse


def ev(text, **names):
    env = dict(CONSTANTS)
    for k, v in names.items():
        a = np.asarray(v, dtype=float)
        env[k] = Value(a.shape == (3,), a)   # a list of three is a vector here
    return evaluate(text, env)


def test_numbers_and_precedence():
    assert float(ev("1 + 2*3").a) == 7
    assert float(ev("-2^2").a) == -4          # unary minus binds looser than ^
    assert float(ev("2^3^2").a) == 512        # right associative
    assert float(ev("7 % 4").a) == 3
    assert float(ev("(1 + 2)*3").a) == 9
    assert float(ev("1.5e2 + .5").a) == 150.5


def test_functions_and_constants():
    assert math.isclose(float(ev("sin(pi/2)").a), 1.0)
    assert math.isclose(float(ev("radians(180)").a), math.pi)
    assert math.isclose(float(ev("sqrt(2)/2").a), math.sqrt(2) / 2)
    assert float(ev("max(1, 5, 3)").a) == 5
    assert float(ev("min(4, 2)").a) == 2
    assert float(ev("if(2 > 1, 10, 20)").a) == 10
    assert float(ev("atan2(1, 1)").a) == pytest.approx(math.pi / 4)


def test_vectors_axis_names_and_arithmetic():
    v = ev("x - y")
    assert v.vec and v.a.tolist() == [1, -1, 0]
    v = ev("[1, 2, 3]*2 + z")
    assert v.a.tolist() == [2, 4, 7]
    v = ev("c - s/2*(x + z)", c=[0, 0.5, 0], s=4)
    assert v.a.tolist() == [-2, 0.5, -2]
    assert float(ev("vlength([3, 4, 0])").a) == 5
    assert ev("vcross(x, y)").a.tolist() == [0, 0, 1]


def test_vectorised_over_a_range():
    t = np.linspace(0, 2, 20001)
    env = dict(CONSTANTS, t=Value(False, t))
    v = evaluate("[sin(t*pi), cos(t*pi), t]", env)
    assert v.vec and v.a.shape == (20001, 3)
    assert np.allclose(v.a[:, 0], np.sin(t * np.pi))
    s = evaluate("t*2 + 1", env)
    assert s.a.shape == (20001,)


def test_rand_is_deterministic_and_in_range():
    env = dict(CONSTANTS, t=Value(False, np.arange(1000.0)))
    a = evaluate("rand(t)", env).a
    b = evaluate("rand(t)", env).a
    assert np.array_equal(a, b)
    assert a.min() >= 0 and a.max() < 1 and len(np.unique(a)) == 1000


@pytest.mark.parametrize("text, message, column", [
    ("__import__('os')", "'__import__' is not allowed", 0),
    ("os.system", "unknown name 'os'", 0),
    ("x[3]", "index 3 is out of range", 1),
    ("lambda: 1", "'lambda' is not allowed", 0),
    ("[i for i x]", "expected 'in' after 'for i'", 9),
    ("f'{x}'", "unexpected '{x}'", 1),
    ("'abc", "no closing quote", 0),
    ('"a\\q"', "unknown escape", 2),
    ("(1).real", "attribute access", 3),
    ("1 +", "ends too early", 3),
    ("sin(1, 2)", "takes 1 argument", 0),
    ("foo(1)", "unknown function 'foo'", 0),
    ("sinn(1)", "did you mean 'sin'", 0),
    ("1/0", "division by zero", 1),
    ("sqrt(-1)", "no finite value", 0),
    ("x + 1", "cannot add a number and a vector", 2),
    ("1 < 2 < 3", "do not chain", 6),
    ("a = 1", "assignment", 2),
    ("sin(x)", "needs a number, not a vector", 4),
    ("unknown_name * 2", "unknown name 'unknown_name'", 0),
])
def test_errors_name_the_column(text, message, column):
    span = Span("s.yaml", 3, 10)
    with pytest.raises(ExpressionError) as e:
        evaluate(text, dict(CONSTANTS), span)
    assert message in e.value.message
    assert e.value.span.line == 3 and e.value.span.column == 10 + column


def test_limits_on_size_and_depth():
    with pytest.raises(ExpressionError, match="longer than the limit"):
        parse("1+" * 3000 + "1")
    with pytest.raises(ExpressionError, match="nested deeper"):
        parse("(" * 100 + "1" + ")" * 100)


def test_never_calls_python_eval(monkeypatch):
    import builtins

    def boom(*a, **k):
        raise AssertionError("eval called")
    monkeypatch.setattr(builtins, "eval", boom)
    monkeypatch.setattr(builtins, "exec", boom)
    assert float(ev("1 + sin(0)").a) == 1
