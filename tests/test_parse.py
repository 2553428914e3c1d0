"""The whitelist parser: what it accepts (exact IR), what it refuses (pinned messages)."""

from __future__ import annotations

import math

import pytest

from mmps.errors import ExprError
from mmps.expr import Num, Op, Sym, free_names, parse, to_text

NAMES = {"x", "u", "vx"}


def test_arithmetic_ir():
    assert parse("2*x + u", NAMES) == Op("add", (Op("mul", (Num(2.0), Sym("x"))), Sym("u")))
    assert parse("-x", NAMES) == Op("neg", (Sym("x"),))
    assert parse("-3", NAMES) == Num(-3.0)
    assert parse("+x", NAMES) == Sym("x")
    assert parse("x**2", NAMES) == Op("pow", (Sym("x"), Num(2.0)))
    assert parse("x**-1", NAMES) == Op("pow", (Sym("x"), Num(-1.0)))
    assert parse("pi", NAMES) == Num(math.pi)
    assert parse(3, NAMES) == Num(3.0) and parse(2.5, NAMES) == Num(2.5)


def test_functions_and_where():
    assert parse("max(x, u, 0)", NAMES) == Op("max", (Sym("x"), Sym("u"), Num(0.0)))
    assert parse("atan2(x, u)", NAMES).name == "atan2"
    w = parse("where(x >= 0, x, -x)", NAMES)
    assert w == Op("where", (Op("ge", (Sym("x"), Num(0.0))), Sym("x"), Op("neg", (Sym("x"),))))
    assert free_names(parse("where(vx < 1, u, 2)", NAMES)) == {"vx", "u"}


def test_to_text_is_canonical_and_parses_back():
    e = parse("max(2*x - 1, -u) / 4 + where(x < 0, x**2, 0)", NAMES)
    text = to_text(e)
    assert text == "((max(((2.0 * x) - 1.0), (-u)) / 4.0) + where((x < 0.0), (x ** 2.0), 0.0))"
    assert parse(text, NAMES) == e
    assert to_text(Op("pow", (Num(-0.0), Num(2.0)))) == "((-0.0) ** 2.0)"


@pytest.mark.parametrize("text,message", [
    ("x + y", "unknown name 'y' in 'x + y'"),
    ("vz + 1", "unknown name 'vz' in 'vz + 1'; did you mean 'vx'?"),
    ("sinn(x)", "only these functions may be called: abs, atan, atan2, cos, exp, log, max, min, sin, sqrt, tan, "
                "tanh, where (did you mean 'sin'?): 'sinn(x)' in 'sinn(x)'"),
    ("max(x)", "max takes at least 2 arguments, got 1: 'max(x)' in 'max(x)'"),
    ("atan2(x)", "atan2 takes 2 arguments, got 1: 'atan2(x)' in 'atan2(x)'"),
    ("x < 1", "comparisons are only allowed as the condition of where(cond, a, b): 'x < 1' in 'x < 1'"),
    ("where(x, 1, 2)", "the condition of where must be one comparison a < b, <=, > or >=: 'x' in 'where(x, 1, 2)'"),
    ("where(0 < x < 1, 1, 2)", "the condition of where must be one comparison"),
    ("where(x == 1, 1, 2)", "the condition of where must be one comparison"),
    ("x ** u", "exponents must be numeric literals: 'x ** u' in 'x ** u'"),
    ("x ** 65", "exponent 65 too large (limit 64): 'x ** 65' in 'x ** 65'"),
    ("max", "max is a function; call it as max(...): 'max' in 'max'"),
    ("x +", "cannot parse 'x +': invalid syntax"),
    ("", "expression is empty"),
    ("   ", "expression is empty"),
    ("1" * 40, "integer literal too large"),
    ("True", "only numbers are allowed as constants: 'True' in 'True'"),
    ("x if u else 1", "IfExp syntax not allowed"),
    ("x @ u", "BinOp syntax not allowed"),
    ("x // 2", "BinOp syntax not allowed"),
    ("x; u", "cannot parse"),
    ("{'a': 1}", "Dict syntax not allowed"),
    ("x.__class__", "attribute access not allowed"),
])
def test_refused(text, message):
    with pytest.raises(ExprError) as info:
        parse(text, NAMES)
    assert str(info.value).startswith(message)


@pytest.mark.parametrize("value", [None, True, [1, 2], {"a": 1}, float("nan"), float("inf")])
def test_refused_values(value):
    with pytest.raises(ExprError):
        parse(value, NAMES)
