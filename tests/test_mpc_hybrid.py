"""Hybrid MILP / MIQCP controllers on the small example systems (examples/*.yaml)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from mmps.mpc import HybridPlant, closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.spec import load
from mmps.spec.problem import Reference

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


@pytest.fixture(scope="module")
def scalar():
    return load(EXAMPLES / "scalar.yaml")


#: (example, controller, its hybrid model)
CASES = [("scalar", "exact-diamond", "exact"), ("scalar", "PWL-ellipses", "PWL"),
         ("bemporad_morari", "MMPS-box", "MMPS"), ("bemporad_morari", "MMPS-disc", "MMPS")]
_LOADED: dict = {}


def example(name):
    if name not in _LOADED:
        _LOADED[name] = load(EXAMPLES / f"{name}.yaml")
    return _LOADED[name]


def no_input_weight(problem):
    """The same problem with Theta_u = 0, so exact tracking of a feasible reference is optimal."""
    mpc = dataclasses.replace(problem.mpc, theta_u=np.zeros_like(problem.mpc.theta_u))
    return dataclasses.replace(problem, mpc=mpc)


def feasible_reference(problem, model: str, steps: int, seed: int = 0) -> Reference:
    """States of the hybrid model driven by random inputs that keep every hybrid constraint."""
    rng = np.random.default_rng(seed)
    plant = HybridPlant(problem, problem.hybrid_models[model], list(problem.hybrid_constraints.values()))
    n = len(problem.states)
    lo, hi = problem.lo, problem.hi
    x = np.asarray(problem.mpc.initial_state, float)
    xs = [x]
    while len(xs) <= steps:
        u = rng.uniform(0.6 * lo[n:], 0.6 * hi[n:])
        xn = plant.step(0, x, u)
        c = plant.constraints(0, x, u)
        if np.all(c <= plant.constraint_hi - 1e-3) and np.all(c >= plant.constraint_lo) \
                and np.all(xn >= 0.8 * lo[:n]) and np.all(xn <= 0.8 * hi[:n]):
            x = xn
            xs.append(x)
    X = np.array(xs)
    return Reference(times=np.arange(len(X), dtype=float), states=X)


@pytest.mark.parametrize("spec, name, model", CASES)
def test_perfect_plant_tracks_feasible_reference(spec, name, model):
    problem = no_input_weight(example(spec))
    ref = feasible_reference(problem, model, 12)
    ctrl = make_controller(problem, name, 3)
    plant = HybridPlant(problem, problem.hybrid_models[model], [])
    res = closed_loop(problem, ctrl, plant, ref, 9, x0=ref.states[0])
    assert res.metrics["fallbacks"] == 0
    assert res.metrics["error_max"] < 1e-4, res.errors
    assert np.allclose(res.states, ref.states[:10], atol=1e-5)


@pytest.mark.parametrize("spec, name, model", CASES)
def test_plan_replays_exactly_through_its_model(spec, name, model):
    problem = example(spec)
    hm = problem.hybrid_models[model]
    Np = 5 if problem.controllers[name].target == "milp" else 3  # SCIP's MIQCP is slower: keep CI short
    ctrl = make_controller(problem, name, Np)
    plant = HybridPlant(problem, hm, [])
    n = len(problem.states)
    rng = np.random.default_rng(1)
    for _ in range(3):
        x0 = rng.uniform(0.5 * problem.lo[:n], 0.5 * problem.hi[:n])
        target = rng.uniform(0.5 * problem.lo[:n], 0.5 * problem.hi[:n])
        res = ctrl.step(0, x0, np.tile(target, (Np, 1)))
        assert res.status == "optimal" and not res.fallback
        x, replay = x0, []
        for u in res.u_plan:
            x = plant.step(0, x, u)
            replay.append(x)
        assert np.allclose(np.array(replay), res.x_plan, atol=1e-6, rtol=0)
        # the reported active modes are maximizing ones along the replay
        z = np.column_stack([np.vstack([x0, np.array(replay)[:-1]]), res.u_plan])
        for s in problem.state_names:
            f = hm.outputs[s]
            plus, minus = f.plus.values(z), f.minus.values(z)
            for k, (ip, im) in enumerate(res.modes[f"f[{s}]"]):
                assert plus[k, ip] == pytest.approx(plus[k].max(), abs=1e-6)
                assert minus[k, im] == pytest.approx(minus[k].max(), abs=1e-6)


def test_one_build_per_controller_and_minimal_updates(scalar, monkeypatch):
    import mmps.encode.mpc as enc

    calls = []
    real = enc.build_mpc
    monkeypatch.setattr(enc, "build_mpc", lambda *a, **k: calls.append(1) or real(*a, **k))
    ctrl = make_controller(scalar, "exact-diamond", 4, preset="paper")  # the fast preset also tightens
    plant = make_plant(scalar)
    ref = Reference(times=np.arange(41.0), states=np.sin(np.arange(41.0) / 5)[:, None] * 2)
    snapshots = []

    orig = ctrl.solve

    def solve(k, x0, window, warm):
        out = orig(k, x0, window, warm)
        m = ctrl.mpc.model
        snapshots.append((m.matrix().toarray(), np.array(m.lb), np.array(m.ub), np.array(m.row_lo),
                          np.array(m.row_hi), np.array(m.cost)))
        return out

    ctrl.solve = solve
    res = closed_loop(scalar, ctrl, plant, ref, 40)
    assert len(calls) == 1 and res.builds == 1 and ctrl.builds == 1
    # per step: x(0) bounds (nx columns) and two slack rows per reference entry (Np * nx)
    assert ctrl.updates == 1 + 2 * 4
    mpc = ctrl.mpc
    A0, lb0, ub0, rl0, rh0, c0 = snapshots[0]
    x0_cols = set(mpc.x_cols[0].tolist())
    ref_rows = set(mpc.ex_rows_pos.ravel().tolist()) | set(mpc.ex_rows_neg.ravel().tolist())
    for A, lb, ub, rl, rh, c in snapshots[1:]:
        assert np.array_equal(A, A0) and np.array_equal(c, c0)
        assert set(np.flatnonzero((lb != lb0) | (ub != ub0)).tolist()) <= x0_cols
        assert set(np.flatnonzero((rl != rl0) | (rh != rh0)).tolist()) <= ref_rows


def test_zero_time_limit_falls_back_without_an_incumbent_and_applies_one_with(scalar):
    ctrl = make_controller(scalar, "exact-diamond", 6, time_limit=0.0, preset="paper")
    res = closed_loop(scalar, ctrl, make_plant(scalar), steps=5)
    assert res.metrics["fallbacks"] >= 1
    for r in res.records:
        if r.result.fallback:
            assert r.result.status in ("time_limit_infeasible", "infeasible", "error")
    assert len(res.records) == 5
    fast = closed_loop(scalar, make_controller(scalar, "exact-diamond", 6, time_limit=0.0), make_plant(scalar),
                       steps=5)  # the fixed-mode LP's incumbent is feasible: applied, not a fallback
    assert fast.metrics["fallbacks"] == 0
    assert all(r.result.status in ("time_limit_feasible", "optimal") for r in fast.records)


def test_infeasible_step_falls_back_to_shifted_plan(scalar):
    ctrl = make_controller(scalar, "exact-diamond", 3)
    first = ctrl.step(0, np.array([2.5]), np.zeros((3, 1)))
    assert not first.fallback
    # |x| + 2|u| <= 5 cannot hold at x(0) = 6 (outside the diamond): infeasible
    res = ctrl.step(1, np.array([6.0]), np.zeros((3, 1)))
    assert res.fallback and res.status == "infeasible"
    assert np.allclose(res.u_plan[:2], first.u_plan[1:])
    again = ctrl.step(2, np.array([0.5]), np.zeros((3, 1)))
    assert not again.fallback and again.status == "optimal"


def test_miqcp_on_highs_is_refused(scalar):
    from mmps.errors import SolverError

    with pytest.raises(SolverError, match="quadratic rows"):
        make_controller(scalar, "PWL-ellipses", 3, solver="highs")
