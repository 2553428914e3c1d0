"""Deterministic checks of the symbolic core: known Kripfganz forms, lowering, ellipsoids, back ends."""

from __future__ import annotations

import numpy as np
import pytest

from mmps.errors import ExprError
from mmps.expr import (
    EllipsoidUnion,
    Space,
    casadi_backend,
    evaluate,
    parse,
    sympy_backend,
    to_kripfganz,
    to_mmps,
)
from mmps.expr.kripfganz import MAX_MODES

SPACE = Space.of(["x", "u"])
LO, HI = np.array([-2.0, -1.0]), np.array([2.0, 1.0])
GRID = np.array([[a, b] for a in np.linspace(-2, 2, 21) for b in np.linspace(-1, 1, 11)])


def kf(text, lo=None, hi=None):
    return to_kripfganz(to_mmps(parse(text, SPACE.names), SPACE), lo, hi)


@pytest.mark.parametrize("text,counts,fn", [
    ("x", (1, 1), lambda x, u: x),
    ("abs(x) + abs(u)", (4, 1), lambda x, u: abs(x) + abs(u)),
    ("max(x, u) - max(0, x)", (2, 2), lambda x, u: np.maximum(x, u) - np.maximum(0, x)),
    ("min(x, u)", (1, 2), lambda x, u: np.minimum(x, u)),
    ("max(x, x + 1, x - 1)", (1, 1), lambda x, u: x + 1),           # same slope: the largest offset survives
    ("max(-1, min(1, x))", (2, 2), lambda x, u: np.clip(x, -1, 1)),
    ("-max(x, -x)", (1, 2), lambda x, u: -abs(x)),
    ("2*max(x, u)/4 - 3", (2, 1), lambda x, u: 0.5 * np.maximum(x, u) - 3),
])
def test_known_forms(text, counts, fn):
    k = kf(text)
    assert k.counts == counts
    assert np.allclose(k.evaluate(GRID), fn(GRID[:, 0], GRID[:, 1]), atol=1e-12)


def test_box_pruning_drops_modes_dominated_on_the_box_only():
    # x + 5 >= 3 > 2 >= 2u everywhere on the box (x >= -2, u <= 1): the mode 2u never wins there
    k_free, k_box = kf("max(x + 5, 2*u)"), kf("max(x + 5, 2*u)", LO, HI)
    assert k_free.counts == (2, 1) and k_box.counts == (1, 1)
    assert np.allclose(k_box.evaluate(GRID), GRID[:, 0] + 5)


def test_bounds_are_exact_for_affine_and_contain_values():
    k = kf("abs(x) - 2*abs(u)", LO, HI)
    lo, hi = k.bounds(LO, HI)
    v = k.evaluate(GRID)
    assert lo <= v.min() and v.max() <= hi
    leaf = to_mmps(parse("2*x - u + 1", SPACE.names), SPACE)
    assert leaf.bounds(LO, HI) == (-4.0, 6.0)


@pytest.mark.parametrize("text,message", [
    ("x*u", "multiplies two expressions of the variables"),
    ("x/u", "divides by an expression of the variables"),
    ("sin(x)", "uses sin, which is not max-min-plus-scaling"),
    ("where(x < 0, x, u)", "uses where"),
    ("x**2", "uses pow"),
    ("x/0", "divides by an expression of the variables \\(or by zero\\)"),
    ("max(x, 1/0)", "cannot be evaluated as a constant"),
])
def test_not_mmps(text, message):
    with pytest.raises(ExprError, match=message):
        to_mmps(parse(text, SPACE.names), SPACE)


def test_constants_are_folded():
    tree = to_mmps(parse("k*x + sqrt(k)", {"x", "u", "k"}), SPACE, {"k": 4.0})
    assert np.allclose(tree.evaluate(GRID), 4 * GRID[:, 0] + 2)


def test_mode_explosion_refused():
    terms = " + ".join(f"max({i + 1}*x + {i}*u, {2 * i + 3}*u - {i}*x, {i}*x + 0.{i + 1})" for i in range(12))
    with pytest.raises(ExprError, match=f"limit {MAX_MODES}"):
        kf(terms)


def test_ellipsoids_checked_and_evaluated():
    u = EllipsoidUnion(SPACE, [[0, 0], [1, 0]], [np.eye(2), np.diag([4.0, 1.0])])
    assert u.count == 2
    assert u.contains(np.array([[0.9, 0.0], [1.4, 0.0], [0, 1.1]])).tolist() == [True, True, False]
    assert np.allclose(u.evaluate(np.array([[0.0, 0.0]])), [-1.0])
    with pytest.raises(ExprError, match="positive definite"):
        EllipsoidUnion(SPACE, [[0, 0]], [[[1, 0], [0, 0]]])
    with pytest.raises(ExprError, match="symmetric"):
        EllipsoidUnion(SPACE, [[0, 0]], [[[1, 0.5], [0, 1]]])
    with pytest.raises(ExprError, match="needs centres of shape"):
        EllipsoidUnion(SPACE, [[0, 0, 0]], [np.eye(2)])


def test_backends_agree():
    text = "where(x < 0.5, atan2(u, x + 3)*exp(-x**2), sqrt(x + 3)) + max(abs(u), tanh(x), log(x + 3))"
    e = parse(text, SPACE.names)
    Z = GRID
    ref = evaluate(e, {"x": Z[:, 0], "u": Z[:, 1]})
    import casadi as ca
    import sympy as sp

    cx, cu = ca.SX.sym("x"), ca.SX.sym("u")
    f = ca.Function("f", [cx, cu], [evaluate(e, {"x": cx, "u": cu}, casadi_backend())])
    sx, su = sp.symbols("x u", real=True)
    g = evaluate(e, {"x": sx, "u": su}, sympy_backend())
    for (x, u), r in zip(Z[::17], ref[::17], strict=True):
        assert float(f(x, u)) == pytest.approx(r, rel=1e-12)
        assert float(g.subs({sx: x, su: u})) == pytest.approx(r, rel=1e-12)
