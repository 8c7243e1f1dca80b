"""Values as a tagged type, and the builtins as a table user functions can join."""
import numpy as np
import pytest

from gencompile.diagnostics import ExpressionError
from gencompile.expr import (BUILTINS, CONSTANTS, Evaluator, Function, Value, evaluate, num,
                             parse)


def test_values_carry_their_kind():
    assert Value(True, np.zeros(3)).kind == "vector3" and Value(True, np.zeros(3)).vec
    assert Value(False, np.zeros(())).kind == "number"
    assert Value("vector2", np.zeros((5, 2))).batched
    assert not Value("vector2", np.zeros(2)).batched and not Value("vector2", np.zeros(2)).vec
    assert not Value("string", "hello").batched
    with pytest.raises(ValueError):
        Value("matrix", np.eye(3))


def test_a_user_function_joins_the_builtins():
    double = Function("double", 1, 1, "number", lambda ev, n, a: num(a[0].a * 2))
    table = dict(BUILTINS, double=double)
    assert float(evaluate("double(3) + sin(0)", dict(CONSTANTS), functions=table).a) == 6
    with pytest.raises(ExpressionError, match="did you mean 'double'"):
        evaluate("doubel(3)", dict(CONSTANTS), functions=table)
    with pytest.raises(ExpressionError, match="unknown function 'double'"):
        evaluate("double(3)", dict(CONSTANTS))                  # the builtins alone


def test_a_user_function_with_an_expression_body_works_per_instance():
    body = parse("x*x + y")

    def impl(ev, n, args):
        names = dict(CONSTANTS, x=args[0], y=args[1])
        return Evaluator(names, ev.span, functions=ev.functions).eval(body)

    table = dict(BUILTINS, f=Function("f", 2, 2, "number", impl))
    t = Value(False, np.arange(4.0))
    r = evaluate("f(t, 1) + f(2, 0)", dict(CONSTANTS, t=t), functions=table)
    assert r.a.tolist() == [5, 6, 9, 14]
    with pytest.raises(ExpressionError, match="takes 2 arguments, not 1"):
        evaluate("f(1)", dict(CONSTANTS), functions=table)


@pytest.mark.parametrize("text, message", [
    ("s + 1", "'+' works on numbers and vectors, not a string (concat() joins strings)"),
    ("-s", "'-' works on numbers and vectors, not a string"),
    ("sin(s)", "sin() needs a number, not a string"),
    ("[s, 1, 2] + 1", "'+' on a list needs a list of numbers (a point), not a list of "
                      "other things"),
    ("vlength(s)", "vlength() needs a vector argument"),
    ("if([s], 1, 2)", "if() needs a number (or a string) as its condition"),
])
def test_values_the_grammar_cannot_compute_with_are_clear_errors(text, message):
    names = dict(CONSTANTS, s=Value("string", "hello"))
    with pytest.raises(ExpressionError) as e:
        evaluate(text, names)
    assert e.value.message == message
