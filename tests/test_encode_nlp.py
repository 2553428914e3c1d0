"""NLP forms: the log-sum-exp bound, the smoothed model, the generic multiple-shooting builder."""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mmps.encode.mpc import build_mpc
from mmps.encode.nlp import build_nlp
from mmps.encode.smooth import lse, lse_bound, smooth_constraints, smooth_model
from mmps.encode.synthetic import random_ellipsoids, random_mmps_constraint, random_model, variables
from mmps.errors import EncodeError
from mmps.expr import Space
from mmps.solvers import highs
from mmps.solvers.ipopt import NlpSolver


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-1e3, 1e3), min_size=1, max_size=12), st.floats(1e-4, 10.0))
def test_lse_is_within_t_log_p_above_the_max(values, T):
    v = np.array(values)
    s = lse(v, T)
    assert v.max() - 1e-9 * (1 + abs(v.max())) <= s <= v.max() + lse_bound(v.size, T) + 1e-9 * (1 + abs(v.max()))
    # the CasADi form gives the same value (no overflow at small T)
    assert float(lse(ca.DM(v), T)) == pytest.approx(s, rel=1e-12, abs=1e-9)


def test_lse_bound_is_attained_for_equal_values():
    assert lse(np.zeros(5), 0.1) == pytest.approx(0.1 * np.log(5))


@pytest.mark.parametrize("T", [1.0, 0.1, 0.01])
def test_smoothed_model_error_is_within_the_bound(T):
    rng = np.random.default_rng(0)
    S, I = variables(2, 1)
    sp = Space.of([v.name for v in S + I])
    hm = random_model(sp, 2, [(3, 2), (4, 1)], rng)
    F = smooth_model(hm, sp, 2, T)
    for z in rng.uniform([-5, -5, -1], [5, 5, 1], (100, 3)):
        fz = np.array(F(z[:2], z[2:])).ravel()
        for s, name in enumerate(("x1", "x2")):
            p, m = hm.outputs[name].counts
            err = fz[s] - hm.outputs[name].evaluate(z[None])[0]
            assert -lse_bound(m, T) - 1e-12 <= err <= lse_bound(p, T) + 1e-12


def test_smoothed_constraints_are_conservative():
    rng = np.random.default_rng(1)
    S, I = variables(2, 1)
    sp = Space.of([v.name for v in S + I])
    con = random_mmps_constraint(sp, (3, 2), rng)
    ell = random_ellipsoids(sp, 3, rng)
    G, lo, hi = smooth_constraints([con, ell], sp, 2, 0.05)
    for z in rng.uniform([-5, -5, -1], [5, 5, 1], (300, 3)):
        g = np.array(G(z[:2], z[2:])).ravel()
        if lo[0] <= g[0] <= hi[0]:
            assert con.lo <= con.function.evaluate(z[None])[0] <= con.hi
        if g[1] <= hi[1]:
            assert ell.union.contains(z[None])[0]


def _affine_problem():
    rng = np.random.default_rng(3)
    S, I = variables(2, 1)
    sp = Space.of([v.name for v in S + I])
    return S, I, sp, random_model(sp, 2, (1, 1), rng, spread=0.1), rng


def test_nlp_of_a_smooth_problem_equals_the_milp():
    """Single-mode maxes: log-sum-exp is exact (T log 1 = 0), so the NLP and the MILP (an LP) agree."""
    S, I, sp, hm, rng = _affine_problem()
    Np, x0, xref = 4, np.array([1.0, -1.0]), rng.uniform(-2, 2, (4, 2))
    mpc = build_mpc(S, I, hm, [], Np, theta_u=[0.1], x0=x0, xref=xref)
    milp = highs.solve(mpc.model)
    assert milp.status == "optimal"
    nlp = build_nlp(smooth_model(hm, sp, 2, 0.01), None, Np, x_bounds=(-5, 5), u_bounds=(-1, 1),
                    theta_x=[1, 1], theta_u=[0.1])
    sol = NlpSolver(nlp).solve(x0, xref)
    assert sol.status == "locally_optimal"
    assert sol.objective == pytest.approx(milp.objective, abs=1e-5)
    np.testing.assert_allclose(nlp.inputs_of(sol.x), mpc.inputs_of(milp.x), atol=1e-4)


@pytest.mark.parametrize("seed", range(3))
def test_nlp_of_the_hybrid_problem_agrees_with_the_milp_within_the_smoothing_bound(seed):
    """The smoothed plan is a true MMPS plan up to T log P per step, and its cost is close to the MILP's."""
    rng = np.random.default_rng(40 + seed)
    S, I = variables(1, 1)
    sp = Space.of([v.name for v in S + I])
    hm = random_model(sp, 1, (2, 2), rng, spread=0.3)
    Np, T = 3, 1e-3
    x0, xref = np.array([1.0]), rng.uniform(-2, 2, (Np, 1))
    mpc = build_mpc(S, I, hm, [], Np, theta_u=[0.1], x0=x0, xref=xref)
    milp = highs.solve(mpc.model)
    assert milp.status == "optimal"
    nlp = build_nlp(smooth_model(hm, sp, 1, T), None, Np, x_bounds=(-5, 5), u_bounds=(-1, 1),
                    theta_x=[1], theta_u=[0.1])
    # started from the MILP plan (the NLP is nonconvex; IPOPT finds a local optimum near it)
    sol = NlpSolver(nlp).solve(x0, xref, start=nlp.guess(mpc.states_of(milp.x)[1:], mpc.inputs_of(milp.x), xref))
    assert sol.status == "locally_optimal"
    X, U = nlp.states_of(sol.x, x0), nlp.inputs_of(sol.x)
    bound = lse_bound(2, T)
    for k in range(Np):
        err = X[k + 1, 0] - hm.outputs["x1"].evaluate(np.array([[X[k, 0], U[k, 0]]]))[0]
        assert abs(err) <= bound + 1e-6
    # one-step errors of at most T log P, propagated through slopes below 1.5, move the cost by little
    assert sol.objective == pytest.approx(milp.objective, abs=20 * Np * bound)


def test_build_nlp_is_built_once_and_reused_with_new_parameters():
    S, I, sp, hm, rng = _affine_problem()
    nlp = build_nlp(smooth_model(hm, sp, 2, 0.01), None, 3, x_bounds=(-5, 5), u_bounds=(-1, 1),
                    theta_x=[1, 1], theta_u=[0.0])
    ipopt = NlpSolver(nlp)
    solver = ipopt.solver
    a = ipopt.solve([1.0, 1.0], np.zeros((3, 2)))
    b = ipopt.solve([-2.0, 0.5], np.zeros((3, 2)), start=nlp.shifted_start(a.x, np.zeros((3, 2))))
    assert ipopt.solver is solver
    assert a.status == b.status == "locally_optimal"
    assert not np.allclose(nlp.inputs_of(a.x), nlp.inputs_of(b.x))
    for kind in ("lower", "upper", "center", "random"):
        w = nlp.initial_guess(kind, np.zeros((3, 2)), np.random.default_rng(0))
        assert np.all(w >= nlp.lbw) and np.all(w <= nlp.ubw)


def test_build_nlp_with_a_constraint_function_respects_it():
    x, u = ca.SX.sym("x", 1), ca.SX.sym("u", 1)
    F = ca.Function("F", [x, u], [0.9 * x + u])
    G = ca.Function("G", [x, u], [x + u])  # x(k) + u(k) <= 0.5
    nlp = build_nlp(F, G, 3, x_bounds=(-10, 10), u_bounds=(-1, 1), theta_x=[1], theta_u=[0], g_bounds=(-np.inf, 0.5))
    sol = NlpSolver(nlp).solve([0.0], np.full((3, 1), 5.0))
    X, U = nlp.states_of(sol.x, [0.0]), nlp.inputs_of(sol.x)
    assert np.all(X[:-1, 0] + U[:, 0] <= 0.5 + 1e-6)
    np.testing.assert_allclose(X[1:, 0], 0.9 * X[:-1, 0] + U[:, 0], atol=1e-7)


def test_build_nlp_refuses_a_wrong_function():
    x = ca.SX.sym("x", 2)
    with pytest.raises(EncodeError, match="casadi.Function"):
        build_nlp(lambda x, u: x, None, 3, x_bounds=(-1, 1), u_bounds=(-1, 1), theta_x=1, theta_u=0)
    with pytest.raises(EncodeError, match="it must return 2"):
        build_nlp(ca.Function("F", [x, ca.SX.sym("u")], [x[0]]), None, 3, x_bounds=(-1, 1), u_bounds=(-1, 1),
                  theta_x=1, theta_u=0)
