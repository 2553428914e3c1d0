"""The optional MPC terms of build_mpc: soft constraints (exact l1 penalty, violation reported), the
input reference, input-rate weights and bounds, the terminal weight: each against a brute-force oracle."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mmps.encode.mpc import build_mpc
from mmps.expr import Kripfganz, ModeSet, Space
from mmps.solvers import highs
from mmps.spec.problem import HybridModel, MmpsConstraint, Variable

SP = Space.of(["x", "u"])
STATES, INPUTS = [Variable("x", -5, 5)], [Variable("u", -1, 1)]
ZERO = ModeSet(SP, [[0.0, 0.0]], [0.0])


def _pwl() -> HybridModel:
    """x+ = max(0.5x + u, 1.5x - 1 + u) - max(0, 0.5x - 1.5) (examples/scalar.yaml)."""
    return HybridModel("PWL", {"x": Kripfganz(ModeSet(SP, [[0.5, 1.0], [1.5, 1.0]], [0.0, -1.0]),
                                              ModeSet(SP, [[0.0, 0.0], [0.5, 0.0]], [0.0, -1.5]))})


def _integrator() -> HybridModel:
    """x+ = x + u."""
    return HybridModel("I", {"x": Kripfganz(ModeSet(SP, [[1.0, 1.0]], [0.0]), ZERO)})


def _abs_x(soft: float = 0.0, hi: float = 1.0) -> MmpsConstraint:
    """|x| / 4 <= hi, as max(x, -x) / 4."""
    return MmpsConstraint("xbox", Kripfganz(ModeSet(SP, [[0.25, 0.0], [-0.25, 0.0]], [0.0, 0.0]), ZERO),
                          lo=-np.inf, hi=hi, soft=soft)


def _solve(mpc):
    return highs.solve(mpc.model)


def test_a_state_outside_a_hard_constraint_is_infeasible_hard_and_solvable_soft():
    kw = dict(theta_x=[1.0], theta_u=[0.1], x0=[4.5], xref=np.zeros((3, 1)))
    hard = build_mpc(STATES, INPUTS, _pwl(), [_abs_x()], 3, **kw)
    assert _solve(hard).status == "infeasible"
    soft = build_mpc(STATES, INPUTS, _pwl(), [_abs_x(soft=100.0)], 3, **kw)
    sol = _solve(soft)
    assert sol.status == "optimal"
    viol = soft.violations(sol.x)["xbox"]
    assert viol.shape == (3,)
    assert viol[0] == pytest.approx(4.5 / 4 - 1, abs=1e-7)  # x(0) = 4.5 is fixed: the step-0 violation is forced
    x = soft.states_of(sol.x)[:, 0]
    assert np.allclose(viol, np.maximum(np.abs(x[:3]) / 4 - 1, 0), atol=1e-7)  # the reported value is the l1 one


@settings(max_examples=15, deadline=None)
@given(x0=st.floats(-3.9, 3.9), r=st.floats(-3, 3))
def test_a_large_soft_weight_gives_the_hard_optimum_where_that_is_feasible(x0, r):
    kw = dict(theta_x=[1.0], theta_u=[0.1], x0=[x0], xref=np.full((3, 1), r))
    hard = _solve(build_mpc(STATES, INPUTS, _pwl(), [_abs_x(hi=0.9)], 3, **kw))
    soft_mpc = build_mpc(STATES, INPUTS, _pwl(), [_abs_x(soft=1e3, hi=0.9)], 3, **kw)
    soft = _solve(soft_mpc)
    if hard.status != "optimal":
        return
    # equal up to the solvers' tolerances: a feasibility tolerance of 1e-9 on a slack costs W * 1e-9 = 1e-6
    assert soft.objective == pytest.approx(hard.objective, abs=1e-5)
    assert np.all(soft_mpc.violations(soft.x)["xbox"] <= 1e-7)


def test_soft_state_bounds_allow_leaving_the_box_at_the_l1_price():
    # measured x(0) = 5.8 (outside the box); for x >= 3, x+ = x - 1.5 + u - 0.5 + 1.5 >= x - 0.5 = 5.3 > 5
    kw = dict(theta_x=[0.0], theta_u=[0.0], x0=[5.8], xref=np.zeros((1, 1)))
    assert _solve(build_mpc(STATES, INPUTS, _pwl(), [], 1, **kw)).status == "infeasible"
    mpc = build_mpc(STATES, INPUTS, _pwl(), [], 1, soft_states=[10.0], **kw)
    sol = _solve(mpc)
    x1 = 1.5 * 5.8 - 1 - 1 - max(0.0, 0.5 * 5.8 - 1.5)  # u = -1 is the cheapest
    assert mpc.states_of(sol.x)[1, 0] == pytest.approx(x1, abs=1e-7)
    assert mpc.violations(sol.x)["box[x]"][0] == pytest.approx(x1 - 5, abs=1e-7)
    assert sol.objective == pytest.approx(10.0 * (x1 - 5), abs=1e-6)


def _oracle(x0, r, uref, u_prev, tx, tu, tdu, tN, dumax, horizon=2, grid=0.05):
    """min over a grid of input sequences of the l1 objective of x+ = x + u (data on the grid: exact)."""
    us = np.round(np.arange(-1, 1 + grid / 2, grid), 10)
    best = np.inf
    for seq in itertools.product(us, repeat=horizon):
        x, cost, prev = x0, 0.0, u_prev
        ok = True
        for k, u in enumerate(seq):
            if prev is not None and abs(u - prev) > dumax + 1e-9:
                ok = False
                break
            cost += tu * abs(u - uref[k]) + (tdu * abs(u - prev) if prev is not None else 0.0)
            x = x + u
            cost += (tN if k == horizon - 1 else tx) * abs(x - r[k])
            prev = u
        if ok and -5 <= x <= 5:
            best = min(best, cost)
    return best


@pytest.mark.parametrize("case", [
    dict(x0=0.0, r=[0.5, 0.5], uref=[0.3, -0.2], u_prev=None, tx=1.0, tu=2.0, tdu=0.0, tN=1.0, dumax=np.inf),
    dict(x0=0.0, r=[1.5, 1.5], uref=[0.0, 0.0], u_prev=-0.5, tx=1.0, tu=0.0, tdu=0.8, tN=1.0, dumax=np.inf),
    dict(x0=1.0, r=[-1.0, -1.0], uref=[0.2, 0.2], u_prev=0.5, tx=0.5, tu=0.3, tdu=0.4, tN=3.0, dumax=0.6),
    dict(x0=-2.0, r=[0.0, 2.0], uref=[-0.4, 0.4], u_prev=None, tx=1.0, tu=1.0, tdu=2.0, tN=0.2, dumax=0.35),
])
def test_input_reference_rate_and_terminal_terms_give_the_oracle_optimum(case):
    c = case
    mpc = build_mpc(STATES, INPUTS, _integrator(), [], 2, theta_x=[c["tx"]], theta_u=[c["tu"]], x0=[c["x0"]],
                    xref=np.array(c["r"])[:, None], uref=np.array(c["uref"])[:, None], theta_du=[c["tdu"]],
                    theta_terminal=[c["tN"]], du_max=[c["dumax"]])
    mpc.set_previous_input(None if c["u_prev"] is None else [c["u_prev"]])
    sol = _solve(mpc)
    assert sol.status == "optimal"
    assert sol.objective == pytest.approx(_oracle(**c), abs=1e-7)


def test_the_input_reference_and_rate_terms_change_the_optimum_and_update_without_rebuild():
    mpc = build_mpc(STATES, INPUTS, _integrator(), [], 2, theta_x=[1.0], theta_u=[2.0], x0=[0.0],
                    xref=np.full((2, 1), 0.5), theta_du=[0.8])
    base = _solve(mpc).objective
    assert base == pytest.approx(_oracle(0.0, [0.5, 0.5], [0, 0], None, 1.0, 2.0, 0.8, 1.0, np.inf), abs=1e-7)
    mpc.set_input_reference([[0.3], [-0.2]])
    mpc.set_previous_input([-0.5])
    moved = _solve(mpc).objective
    assert moved == pytest.approx(_oracle(0.0, [0.5, 0.5], [0.3, -0.2], -0.5, 1.0, 2.0, 0.8, 1.0, np.inf), abs=1e-7)
    assert moved != pytest.approx(base)
    upd = mpc.set_initial_state([0.0])  # the parameter changes are handed over with the next step's update
    assert set(mpc.eu_rows_pos.ravel()) <= set(upd.row_idx)


def test_terms_off_leave_the_model_unchanged():
    kw = dict(theta_x=[1.0], theta_u=[0.1], x0=[2.5], xref=np.zeros((2, 1)))
    plain = build_mpc(STATES, INPUTS, _pwl(), [_abs_x()], 2, **kw).model.to_text()
    off = build_mpc(STATES, INPUTS, _pwl(), [_abs_x()], 2, theta_du=[0.0], du_max=[np.inf], soft_states=None,
                    **kw).model.to_text()
    assert plain == off


def test_a_terminal_weight_keeps_the_cutoff_boxes_valid():
    """The realtime cutoff boxes read Theta per step from the objective: a small terminal weight widens
    the last box instead of cutting off the optimum."""
    from mmps.encode.tighten import MpcTightener

    mpc = build_mpc(STATES, INPUTS, _pwl(), [], 3, theta_x=[1.0], theta_u=[0.1], x0=[2.5], xref=np.zeros((3, 1)),
                    theta_terminal=[0.01], theta_du=[0.5], soft_states=[5.0])
    sol = _solve(mpc)
    lo, hi = MpcTightener(mpc).objective_boxes(sol.objective)
    x = mpc.states_of(sol.x)
    assert np.all(x[1:] >= lo[1:] - 1e-9) and np.all(x[1:] <= hi[1:] + 1e-9)


def test_the_quadratic_objective_is_the_sum_of_squares_and_needs_an_miqp_back_end():
    from scipy.optimize import minimize

    from mmps.errors import SolverError
    from mmps.solvers import scip, solve

    tx, tu, tdu, r, x0 = 1.0, 0.5, 0.3, np.array([1.2, 1.8, 2.0]), 0.1
    mpc = build_mpc(STATES, INPUTS, _integrator(), [], 3, theta_x=[tx], theta_u=[tu], x0=[x0], xref=r[:, None],
                    theta_du=[tdu], objective="quadratic")
    mpc.set_previous_input([0.0])
    with pytest.raises(SolverError, match="quadratic"):
        solve(mpc.model, "highs")
    sol = scip.solve(mpc.model)

    def cost(u):
        x = x0 + np.cumsum(u)
        return tx * np.sum((x - r) ** 2) + tu * np.sum(u ** 2) + tdu * np.sum(np.diff(np.r_[0.0, u]) ** 2)

    best = minimize(cost, np.zeros(3), bounds=[(-1, 1)] * 3, method="L-BFGS-B", options={"ftol": 1e-14, "gtol": 1e-10})
    assert sol.status == "optimal"
    assert sol.objective == pytest.approx(best.fun, abs=1e-5)
    assert np.allclose(mpc.inputs_of(sol.x)[:, 0], best.x, atol=1e-3)
