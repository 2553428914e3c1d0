"""Property tests of the symbolic core on random MMPS trees and random points (hypothesis).

Trees nest max/min/sum/scale of random affine leaves over 2-4 variables; coefficients are often
multiples of 1/4 so that ties and duplicate modes (the hard cases for pruning) are common.
"""

from __future__ import annotations

import os

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mmps.errors import ExprError
from mmps.expr import Affine, Leaf, Max, Min, Num, Op, Scale, Space, Sum, parse, to_kripfganz, to_mmps, to_text
from mmps.expr.sympy_bridge import from_sympy, to_sympy

#: CI keeps the example counts modest; MMPS_HYPOTHESIS_SCALE=10 runs ten times as many locally
SCALE = max(1, int(os.environ.get("MMPS_HYPOTHESIS_SCALE", "1")))
SETTINGS = settings(max_examples=60 * SCALE, deadline=None, suppress_health_check=[HealthCheck.too_slow])
NAMES = ("a", "b", "c", "d")
COEF = st.one_of(st.integers(-8, 8).map(lambda k: k / 4), st.floats(-3, 3, allow_nan=False, allow_infinity=False))


def trees(space: Space):
    n = space.n
    leaf = st.builds(lambda c, b: Leaf(Affine(space, np.array(c), b)),
                     st.lists(COEF, min_size=n, max_size=n), COEF)

    def extend(kids):
        group = st.lists(kids, min_size=2, max_size=3).map(tuple)
        return st.one_of(group.map(Max), group.map(Min), group.map(Sum),
                         st.tuples(COEF, kids).map(lambda t: Scale(t[0], t[1])))

    return st.recursive(leaf, extend, max_leaves=8)


@st.composite
def cases(draw):
    n = draw(st.integers(2, 4))
    space = Space.of(NAMES[:n])
    node = draw(trees(space))
    seed = draw(st.integers(0, 2**32 - 1))
    lo = -np.array(draw(st.lists(st.integers(1, 4), min_size=n, max_size=n)), dtype=float)
    hi = np.array(draw(st.lists(st.integers(1, 4), min_size=n, max_size=n)), dtype=float)
    rng = np.random.default_rng(seed)
    Z = rng.uniform(lo, hi, (200, n))
    Z[:8] = np.where(rng.random((8, n)) < 0.5, lo, hi)  # some box vertices
    Z[8:12] = np.round(Z[8:12] * 4) / 4  # quarter-grid points, where ties of the 1/4 coefficients happen
    return space, node, lo, hi, Z


def close(a, b, rel=1e-9):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return np.all(np.abs(a - b) <= rel * np.maximum(1.0, np.maximum(np.abs(a), np.abs(b))))


@SETTINGS
@given(cases())
def test_kripfganz_equals_tree(case):
    space, node, lo, hi, Z = case
    try:
        k = to_kripfganz(node)
        kb = to_kripfganz(node, lo, hi)
    except ExprError:  # more than MAX_MODES modes: refused, never wrong
        return
    exact = node.evaluate(Z)
    assert close(k.evaluate(Z), exact)
    assert close(kb.evaluate(Z), exact)  # pruned over the box: exact on the box
    assert kb.plus.count <= k.plus.count and kb.minus.count <= k.minus.count


@SETTINGS
@given(cases())
def test_bounds_contain_values(case):
    space, node, lo, hi, Z = case
    values = node.evaluate(Z)
    lb, ub = node.bounds(lo, hi)
    tol = 1e-9 * max(1.0, abs(lb), abs(ub))
    assert np.all(values >= lb - tol) and np.all(values <= ub + tol)
    try:
        k = to_kripfganz(node, lo, hi)
    except ExprError:
        return
    klb, kub = k.bounds(lo, hi)
    assert np.all(values >= klb - tol * 10) and np.all(values <= kub + tol * 10)


@SETTINGS
@given(cases())
def test_vectorized_equals_pointwise(case):
    space, node, lo, hi, Z = case
    vec = node.evaluate(Z)
    pts = np.array([node.evaluate_point(z.tolist()) for z in Z[:50]])
    assert close(vec[:50], pts)


@SETTINGS
@given(cases())
def test_active_modes_attain_the_value(case):
    space, node, lo, hi, Z = case
    z = Z[20]
    for path, idx in node.active_modes(z).items():
        sub = node
        for i in path:
            sub = sub.children[i]
        assert close(sub.children[idx].evaluate(z[None]), sub.evaluate(z[None]))


@settings(max_examples=25 * SCALE, deadline=None)
@given(cases())
def test_sympy_round_trip(case):
    space, node, lo, hi, Z = case
    back = from_sympy(to_sympy(node), space)
    assert close(back.evaluate(Z), node.evaluate(Z))


@SETTINGS
@given(cases())
def test_tree_text_parses_back_to_the_same_function(case):
    space, node, lo, hi, Z = case
    again = to_mmps(parse(str(node), space.names), space)
    assert close(again.evaluate(Z), node.evaluate(Z))


# --- parser round trip on random IR ------------------------------------------------------------------
NUM = st.floats(-1e6, 1e6, allow_nan=False, allow_infinity=False).map(Num)
SYM = st.sampled_from(NAMES).map(lambda s: parse(s, NAMES))
UNARY = ("abs", "sqrt", "exp", "log", "sin", "cos", "tan", "atan", "tanh")


def ir_extend(kids):
    def not_num(e):
        return not isinstance(e, Num)

    pair = st.tuples(kids, kids)
    return st.one_of(
        st.tuples(st.sampled_from(("add", "sub", "mul", "div")), pair).map(lambda t: Op(t[0], t[1])),
        st.tuples(kids, st.integers(-64, 64).map(lambda p: Num(float(p)))).map(lambda t: Op("pow", t)),
        kids.filter(not_num).map(lambda e: Op("neg", (e,))),
        st.tuples(st.sampled_from(UNARY), kids).map(lambda t: Op(t[0], (t[1],))),
        st.tuples(st.sampled_from(("max", "min")), st.lists(kids, min_size=2, max_size=3))
        .map(lambda t: Op(t[0], tuple(t[1]))),
        st.tuples(kids, kids).map(lambda t: Op("atan2", t)),
        st.tuples(st.sampled_from(("lt", "le", "gt", "ge")), kids, kids, kids, kids)
        .map(lambda t: Op("where", (Op(t[0], (t[1], t[2])), t[3], t[4]))),
    )


@settings(max_examples=80 * SCALE, deadline=None)
@given(st.recursive(st.one_of(NUM, SYM), ir_extend, max_leaves=10))
def test_to_text_round_trip(expr):
    assert parse(to_text(expr), NAMES) == expr


@SETTINGS
@given(st.integers(2, 4).flatmap(lambda n: st.tuples(st.just(n), st.integers(1, 4), st.integers(0, 3),
                                                    st.lists(COEF, min_size=4 * n + 4, max_size=4 * n + 4),
                                                    st.lists(st.floats(0, 1), min_size=2 * n, max_size=2 * n))))
def test_padding_keeps_the_function_and_no_copy_is_ever_the_max(case):
    """``Kripfganz.padded``: on every point of the box the padded function equals the original, and the copies
    lie strictly below the first mode, so no copy is ever active (its binary is always 0)."""
    from mmps.expr import Kripfganz, ModeSet

    n, p, extra, coef, t = case
    space = Space.of(NAMES[:n])
    A, b = np.array(coef[: p * n]).reshape(p, n), np.array(coef[4 * n: 4 * n + p])
    lo, hi = -np.abs(np.array(t[:n])) - 0.5, np.abs(np.array(t[n:])) + 0.5
    k = Kripfganz(ModeSet(space, A, b), ModeSet(space, np.zeros((1, n)), np.zeros(1)))
    padded = k.padded(p + extra, 1 + extra, lo, hi)
    assert padded.counts == (p + extra, 1 + extra)
    Z = np.random.default_rng(int(1e6 * t[0])).uniform(lo, hi, (200, n))
    np.testing.assert_allclose(padded.evaluate(Z), k.evaluate(Z), rtol=0, atol=1e-12)
    plus, minus = padded.active(Z)
    assert np.all(plus < p) and np.all(minus < 1)
