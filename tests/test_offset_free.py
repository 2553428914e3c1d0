"""Offset-free MPC (mmps.mpc.stages.Estimate): the offset is the model's last one-step error, it is
zero on an exact plant, it makes the prediction exact against a constant bias, the tightened boxes
keep it (same optimum as without tightening), and reset() drops it."""

from pathlib import Path

import numpy as np
import pytest

from mmps.mpc import FunctionPlant, HybridPlant, closed_loop
from mmps.mpc.factory import make_controller
from mmps.spec import load

ROOT = Path(__file__).resolve().parents[1]
BM = ROOT / "examples" / "bemporad_morari.yaml"
NP = 4
BIAS = np.array([0.05, -0.03])


@pytest.fixture(scope="module")
def problem():
    return load(BM)


def _biased(problem):
    exact = HybridPlant(problem, problem.hybrid_models["MMPS"], [])
    return FunctionPlant(lambda k, x, u: exact.step(k, x, u) + BIAS)


def test_the_offset_is_zero_on_an_exact_plant(problem):
    plant = HybridPlant(problem, problem.hybrid_models["MMPS"], [])
    plain = closed_loop(problem, make_controller(problem, "MMPS-box", NP), plant, problem.mpc.reference, 8)
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True)
    free = closed_loop(problem, ctrl, plant, problem.mpc.reference, 8)
    assert np.allclose(ctrl.mpc.offset, 0.0, atol=1e-9)
    assert np.allclose(free.states, plain.states, atol=1e-7)


def test_against_a_constant_bias_the_prediction_is_exact_after_one_step(problem):
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True)
    loop = closed_loop(problem, ctrl, _biased(problem), problem.mpc.reference, 8)
    assert np.allclose(ctrl.mpc.offset, BIAS, atol=1e-9)
    for rec in loop.records[1:]:  # from step 1 on the model plus the estimate is the plant
        assert np.allclose(rec.result.x_plan[0], rec.x_next, atol=1e-6)
    plain = closed_loop(problem, make_controller(problem, "MMPS-box", NP), _biased(problem), problem.mpc.reference, 8)
    assert loop.metrics["error_mean"] < plain.metrics["error_mean"]


def test_the_tightened_boxes_keep_the_offset_optimum(problem):
    ref = problem.mpc.reference
    loop = closed_loop(problem, make_controller(problem, "MMPS-box", NP, offset=True), _biased(problem), ref, 8)
    loose = make_controller(problem, "MMPS-box", NP, offset=True, preset="paper")
    for rec in loop.records:
        res = loose.step(rec.k, rec.x.copy(), ref.window(rec.k, NP))
        assert res.objective == pytest.approx(rec.result.objective, rel=1e-6, abs=1e-6)


def test_reset_drops_the_offset(problem):
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True)
    closed_loop(problem, ctrl, _biased(problem), problem.mpc.reference, 4)
    ctrl.reset()
    rows = [step[f"f[{v.name}]"].row for step in ctrl.mpc.encodings for v in ctrl.mpc.states]
    assert np.all(ctrl.model.row_lo[rows] == 0.0) and np.all(ctrl.model.row_hi[rows] == 0.0)


def test_the_reachable_boxes_contain_every_offset_rollout(problem):
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True)
    exact = HybridPlant(problem, problem.hybrid_models["MMPS"], [])
    n = len(problem.states)
    lo, hi = problem.lo, problem.hi
    rng = np.random.default_rng(0)
    d = 0.3 * (hi[:n] - lo[:n]) * np.array([1.0, -1.0])  # large: boxes without the offset would miss it
    ctrl.mpc.set_offset(d)
    x0 = 0.5 * (lo[:n] + hi[:n])
    ctrl.tightener.boxes(x0)
    Xlo, Xhi = ctrl.tightener.X_lo, ctrl.tightener.X_hi
    inside = 0
    for _ in range(200):
        x = x0.copy()
        for k in range(NP):
            x = exact.step(k, x, rng.uniform(lo[n:], hi[n:])) + d
            if np.any(x < lo[:n]) or np.any(x > hi[:n]):
                break  # left the declared box: no plan goes there
            assert np.all(x >= Xlo[k + 1] - 1e-9) and np.all(x <= Xhi[k + 1] + 1e-9)
            inside += 1
    assert inside > 100
