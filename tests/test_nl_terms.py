"""The NLP carries the optional MPC terms of the hybrid path (mmps.encode.mpc.mpc_terms): on a problem
whose true model is affine, so its exact hybrid model is the same function and both problems are
convex, the NL controller's optimum equals the MILP (or, quadratic, MIQCP) optimum with each term on."""

from __future__ import annotations

import numpy as np
import pytest

from mmps.encode.mpc import build_mpc, mpc_terms
from mmps.mpc.nonlinear import NonlinearController
from mmps.solvers import highs
from mmps.spec.build import ProblemBuilder

NP = 4
X0 = np.array([1.5, -0.5])
XREF = np.tile([2.4, 0.6], (NP, 1))
U_PREV = np.array([0.3, -0.2])


def _problem(terms: dict, weights: dict | None = None, soft_c: float | None = None, inputs_ref: bool = False):
    """x1+ = 0.9 x1 + 0.2 x2 + 0.5 u1, x2+ = 0.8 x2 + u2 - 0.3 u1; -5 <= x1 + u1 <= 2.2 (``soft_c``: its weight)."""
    b = ProblemBuilder("affine2")
    b.state("x1", -3, 3)
    b.state("x2", -2, 0.5)  # x2's reference 0.6 lies outside: a soft box lets the plan reach it
    b.input("u1", -1, 1)
    b.input("u2", -1, 1)
    b.model({"x1": "0.9*x1 + 0.2*x2 + 0.5*u1", "x2": "0.8*x2 + u2 - 0.3*u1"})
    b.constraint("c", "x1 + u1", lo=-5, hi=2.2, soft=soft_c)
    b.hybrid_constraint("c", "x1 + u1", lo=-5, hi=2.2, soft=soft_c)
    b.controller("MPC", model="exact", constraints=["c"])
    b.controller("NL", model="nonlinear", constraints=["nonlinear"])
    w = {"states": {"x1": 1.0, "x2": 0.5}, "inputs": {"u1": 0.1, "u2": 0.05}, **(weights or {})}
    ref = {"x1": 2.4, "x2": 0.6, **({"u1": 0.2, "u2": -0.1} if inputs_ref else {})}
    b.mpc(horizon=NP, weights=w, reference=ref, initial_state={"x1": 1.5, "x2": -0.5}, steps=5, **terms)
    return b.build()


def _milp(p, u_prev, solver=highs):
    mpc = build_mpc(p.states, p.inputs, p.hybrid_models["exact"], [p.hybrid_constraints["c"]], NP,
                    target="miqcp" if p.mpc.objective == "quadratic" else "milp", **mpc_terms(p, NP))
    mpc.set_previous_input(u_prev)
    mpc.set_initial_state(X0)
    mpc.set_reference(XREF)
    sol = solver.solve(mpc.model)
    assert sol.status == "optimal"
    return sol.objective, mpc, sol


def _nlp(p, u_prev):
    ctrl = NonlinearController(p, p.controllers["NL"], NP, jit=False, ipopt_options={"tol": 1e-9})
    start = ctrl.nlp.guess(XREF, np.zeros((NP, 2)), XREF, ctrl.uref, u_prev=u_prev, x0=X0)
    sol = ctrl.warm.solve(X0, XREF, uref=ctrl.uref, start=start, u_prev=u_prev)
    assert sol.status == "locally_optimal"
    return sol.objective, ctrl, sol


CASES = {
    "plain": dict(terms={}),
    "input reference": dict(terms={}, inputs_ref=True),
    "input-rate weights": dict(terms={}, weights={"delta_inputs": {"u1": 0.8, "u2": 0.3}}),
    "input-rate bounds": dict(terms={"rate_bounds": {"u1": 0.25}}),
    "terminal weight": dict(terms={}, weights={"terminal": {"x1": 4.0}}),
    "soft state box": dict(terms={"soft_bounds": {"states": {"x2": 0.2}, "margin": 0.2}}),
    "soft constraint": dict(terms={}, soft_c=0.3),
    "everything": dict(terms={"rate_bounds": {"u1": 0.25}, "soft_bounds": {"states": {"x2": 0.2}}}, soft_c=0.3,
                       weights={"delta_inputs": {"u1": 0.8}, "terminal": {"x1": 4.0}}, inputs_ref=True),
}


@pytest.mark.parametrize("u_prev", [U_PREV, None], ids=["u_prev", "no u_prev"])
@pytest.mark.parametrize("case", list(CASES))
def test_the_nl_optimum_equals_the_milp_optimum_with_each_term(case, u_prev):
    p = _problem(**CASES[case])
    j_milp = _milp(p, u_prev)[0]
    j_nl = _nlp(p, u_prev)[0]
    assert j_nl == pytest.approx(j_milp, rel=1e-5, abs=1e-7)


def test_each_term_changes_the_optimum_so_the_comparison_can_fail():
    base = _nlp(_problem(terms={}), U_PREV)[0]
    for case in CASES:
        if case != "plain":
            assert abs(_nlp(_problem(**CASES[case]), U_PREV)[0] - base) > 1e-3, case


def test_the_quadratic_objective_matches_the_miqcp_optimum():
    scip = pytest.importorskip("mmps.solvers.scip")
    pytest.importorskip("pyscipopt")
    p = _problem(terms={"objective": "quadratic"}, weights={"delta_inputs": {"u1": 0.8}}, soft_c=0.3)
    j_miqcp = _milp(p, U_PREV, solver=scip)[0]
    j_nl = _nlp(p, U_PREV)[0]
    assert j_nl == pytest.approx(j_miqcp, rel=1e-4, abs=1e-6)


def test_a_closed_loop_hands_u_prev_to_the_nl_rate_bounds():
    import mmps

    p = _problem(terms={"rate_bounds": {"u1": 0.05}})
    res = mmps.closed_loop(mmps.Controller(p, "NL", jit=False), p.plant(), steps=5)
    assert np.abs(np.diff(res.inputs[:, 0])).max() <= 0.05 + 1e-6
    free = mmps.closed_loop(mmps.Controller(_problem(terms={}), "NL", jit=False), p.plant(), steps=5)
    assert np.abs(np.diff(free.inputs[:, 0])).max() > 0.1  # without the bound the loop moves u1 faster


def test_the_smoothed_hybrid_nlp_carries_the_terms_too():
    from mmps.encode.compile import compile_nlp
    from mmps.solvers.ipopt import NlpSolver

    p = _problem(**CASES["everything"])
    nlp, _ = compile_nlp(p, NP, "MPC")  # one mode per max: the smoothing is exact
    uref = mpc_terms(p, NP)["uref"]
    sol = NlpSolver(nlp, options={"tol": 1e-9}, jit=False).solve(X0, XREF, uref=uref, u_prev=U_PREV)
    assert sol.objective == pytest.approx(_milp(p, U_PREV)[0], rel=1e-5, abs=1e-7)
