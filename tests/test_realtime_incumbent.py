"""The fixed-mode LP incumbent is a feasible MILP point; the fast preset with a budget returns usable
plans; tightening, incumbent and back ends do not change the step's optimum."""

import numpy as np
import pytest

from mmps.mpc import HybridPlant, closed_loop
from mmps.mpc.hybrid import HybridController
from mmps.mpc.synthetic import synthetic_problem
from mmps.solvers.gurobi import available as gurobi_available


def _problem(seed=0):
    return synthetic_problem(modes=(2, 2), constraint_modes=(2, 2), seed=seed)


@pytest.mark.parametrize("encoding", ["onehot", "log"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fixed_mode_lp_incumbent_is_feasible_for_the_milp(seed, encoding):
    p = _problem(seed)
    c = HybridController(p, p.controllers["SYN"], 4, time_limit=30.0, mip_gap=1e-9, encoding=encoding)
    ref = p.mpc.reference
    x = p.mpc.initial_state
    plant = HybridPlant(p, p.hybrid_models["SYN"], list(p.hybrid_constraints.values()))
    for k in range(3):
        r = c.step(k, x, ref.window(k, 4))
        assert r.status == "optimal"
        # the model now holds this step's data: check the LP point against the MILP's rows and integrality
        bins = c.search.rollout_binaries(x)
        v, _ = c.search.solve_fixed_lp(bins)
        if v is not None:
            assert c.model.violation(v) <= 1e-6
            assert np.allclose(v[c.mpc.integer_cols], np.round(v[c.mpc.integer_cols]))
            assert c.model.objective(v) >= r.objective - 1e-6  # an incumbent, never below the optimum
        if k == 0:
            assert r.info["incumbent"] == "rollout modes", "the first step's incumbent comes from a rollout"
        assert r.info["incumbent"] in ("shifted modes", "rollout modes")
        assert r.info["first_incumbent"] >= r.objective - 1e-6
        x = plant.step(k, x, r.u)


def test_fast_preset_matches_the_paper_preset_step_by_step():
    p = _problem(1)
    spec = p.controllers["SYN"]
    plant = HybridPlant(p, p.hybrid_models["SYN"], list(p.hybrid_constraints.values()))
    base = closed_loop(p, HybridController(p, spec, 3, time_limit=30.0, mip_gap=1e-9, preset="paper"), plant,
                       steps=5)
    fast = closed_loop(p, HybridController(p, spec, 3, time_limit=30.0, mip_gap=1e-9), plant, steps=5)
    ob = [r.result.objective for r in base.records]
    of = [r.result.objective for r in fast.records]
    np.testing.assert_allclose(of, ob, rtol=1e-5, atol=1e-6)
    assert fast.builds == 1


def test_budget_mode_always_applies_a_plan():
    p = _problem(2)
    plant = HybridPlant(p, p.hybrid_models["SYN"], list(p.hybrid_constraints.values()))
    c = HybridController(p, p.controllers["SYN"], 6, budget=0.01)
    res = closed_loop(p, c, plant, steps=4)
    assert res.metrics["fallbacks"] == 0
    for rec in res.records:
        assert rec.result.status in ("optimal", "time_limit_feasible")
        assert rec.result.info["incumbent"] != "none"


@pytest.mark.parametrize("solver", ["scip", "gurobi"])
def test_other_back_ends_give_the_highs_optimum(solver):
    if solver == "gurobi" and not gurobi_available():
        pytest.skip("gurobipy not importable or not licensed")
    p = _problem(0)
    spec = p.controllers["SYN"]
    x0, ref = p.mpc.initial_state, p.mpc.reference.window(0, 3)
    objs = []
    for s in ("highs", solver):
        c = HybridController(p, spec, 3, time_limit=30.0, mip_gap=1e-9, solver=s)
        r = c.step(0, x0, ref)
        assert r.status == "optimal"
        objs.append(r.objective)
    assert objs[1] == pytest.approx(objs[0], rel=1e-5, abs=1e-6)


def test_miqcp_controllers_take_the_fast_stages_and_match_the_paper_preset():
    from mmps.encode.synthetic import random_ellipsoids
    from mmps.spec.problem import ControllerSpec

    p = _problem(0)
    p.hybrid_constraints["ell"] = random_ellipsoids(p.space, 2, np.random.default_rng(0), name="ell")
    p.controllers["SYN-EL"] = ControllerSpec("SYN-EL", "SYN", ("ell",), "miqcp", "scip")
    x0, ref = p.mpc.initial_state, p.mpc.reference.window(0, 3)
    fast = HybridController(p, p.controllers["SYN-EL"], 3, mip_gap=1e-9)
    paper = HybridController(p, p.controllers["SYN-EL"], 3, mip_gap=1e-9, preset="paper")
    a, b = fast.step(0, x0, ref), paper.step(0, x0, ref)
    assert fast.model.is_quadratic and a.status == b.status == "optimal"
    assert a.objective == pytest.approx(b.objective, rel=1e-6, abs=1e-9)
    assert a.info["m_ratio"] <= 1.0


def test_reported_objective_is_the_value_of_the_applied_vector():
    """HiGHS 1.16 reports 0.0598947 for this step's MILP (the vehicle's R-BMP, maneuver 1, step 7,
    Np = 5, with the MIP start) while its vector is worth 0.0598723, the base controller's optimum:
    the objective is recomputed from the vector (mmps.solvers.highs.with_true_objective)."""
    from pathlib import Path

    from mmps.bench.runner import maneuver_reference, problem_and_system

    spec = str(Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml")
    problem, _ = problem_and_system(spec)
    ref = maneuver_reference(spec, 1)
    ctrl = problem.controllers["R-BMP"]
    fast = HybridController(problem, ctrl, 5, time_limit=60.0, mip_gap=1e-9)
    base = HybridController(problem, ctrl, 5, time_limit=60.0, mip_gap=1e-9, preset="paper")
    a, b = fast.step(7, ref.states[7], ref.window(7, 5)), base.step(7, ref.states[7], ref.window(7, 5))
    assert a.status == b.status == "optimal"
    assert a.objective == pytest.approx(fast.model.objective(fast.last_vector), abs=1e-12)
    assert a.objective == pytest.approx(b.objective, rel=1e-7)


def test_search_turns_light_after_quiet_steps_and_full_after_a_gain():
    """Without a budget the search is light after ``quiet_steps`` steps whose first incumbent nothing
    improved, and full again after a step where the search or the solver improved it."""
    p = _problem(2)
    c = HybridController(p, p.controllers["SYN"], 4, time_limit=30.0, quiet_steps=2)
    plant = HybridPlant(p, p.hybrid_models["SYN"], list(p.hybrid_constraints.values()))
    res = closed_loop(p, c, plant, p.mpc.reference, 25, x0=p.mpc.initial_state)
    infos = [r.result.info for r in res.records]
    quiet = 0
    for info, r in zip(infos, res.records, strict=True):
        assert info["search"] == ("light" if quiet >= 2 else "full")
        gain = info["first_incumbent"] - info["improved_incumbent"] > 1e-6 * (1 + abs(info["first_incumbent"])) or \
            info["improved_incumbent"] - r.result.objective > 1e-6 * (1 + abs(info["first_incumbent"]))
        quiet = 0 if gain else quiet + 1
    assert {"light", "full"} <= {i["search"] for i in infos}
    budgeted = HybridController(p, p.controllers["SYN"], 4, budget=0.05, quiet_steps=0)
    assert budgeted.step(0, p.mpc.initial_state, p.mpc.reference.window(0, 4)).info["search"] == "full"
