"""Offset-free MPC (mmps.mpc.stages.Estimate): the offset is the model's last one-step error (filtered
by ``offset_gain``, spread over the horizon by ``offset_decay``), it is zero on an exact plant, it
makes the prediction exact against a constant bias, the tightened boxes keep it (same optimum as
without tightening), reset() drops it; the NL controllers' offset parameter moves the prediction by
exactly ``d``."""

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
#: the estimator's variants: raw, filtered, decaying, both
VARIANTS = [{"offset_gain": 1.0, "offset_decay": 1.0}, {"offset_gain": 0.4, "offset_decay": 1.0},
            {"offset_gain": 1.0, "offset_decay": 0.7}, {"offset_gain": 0.4, "offset_decay": 0.5}]


@pytest.fixture(scope="module")
def problem():
    return load(BM)


def _biased(problem):
    exact = HybridPlant(problem, problem.hybrid_models["MMPS"], [])
    return FunctionPlant(lambda k, x, u: exact.step(k, x, u) + BIAS)


@pytest.mark.parametrize("options", VARIANTS)
def test_the_offset_is_zero_on_an_exact_plant(problem, options):
    plant = HybridPlant(problem, problem.hybrid_models["MMPS"], [])
    plain = closed_loop(problem, make_controller(problem, "MMPS-box", NP), plant, problem.mpc.reference, 8)
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True, **options)
    free = closed_loop(problem, ctrl, plant, problem.mpc.reference, 8)
    assert np.allclose(ctrl.mpc.offset, 0.0, atol=1e-9)
    assert np.allclose(free.states, plain.states, atol=1e-7)


def test_against_a_constant_bias_the_prediction_is_exact_after_one_step(problem):
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True, offset_gain=1.0, offset_decay=1.0)  # raw, constant
    loop = closed_loop(problem, ctrl, _biased(problem), problem.mpc.reference, 8)
    assert np.allclose(ctrl.mpc.offset, BIAS, atol=1e-9)
    for rec in loop.records[1:]:  # from step 1 on the model plus the estimate is the plant
        assert np.allclose(rec.result.x_plan[0], rec.x_next, atol=1e-6)
    plain = closed_loop(problem, make_controller(problem, "MMPS-box", NP), _biased(problem), problem.mpc.reference, 8)
    assert loop.metrics["error_mean"] < plain.metrics["error_mean"]


def test_the_filtered_estimate_approaches_a_constant_bias_geometrically(problem):
    a = 0.4
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True, offset_gain=a, offset_decay=0.5)
    steps = 6
    closed_loop(problem, ctrl, _biased(problem), problem.mpc.reference, steps)
    d = (1.0 - (1.0 - a) ** (steps - 1)) * BIAS  # e = BIAS from the second step on, d(0) = 0
    assert np.allclose(ctrl.mpc.offset, 0.5 ** np.arange(NP)[:, None] * d, atol=1e-9)


@pytest.mark.parametrize("options", VARIANTS[2:])
def test_the_plan_follows_the_decaying_offset(problem, options):
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True, **options)
    loop = closed_loop(problem, ctrl, _biased(problem), problem.mpc.reference, 5)
    res = loop.records[-1].result
    X = np.vstack([loop.records[-1].x, res.x_plan])
    for j in range(NP):  # x(j+1) = f(x(j), u(j)) + rho^j d on the plan
        f = ctrl.mpc.predict(np.concatenate([X[j], res.u_plan[j]]))
        assert np.allclose(X[j + 1], f + ctrl.mpc.offset[j], atol=1e-6)
    assert not np.allclose(ctrl.mpc.offset[0], ctrl.mpc.offset[-1])


@pytest.mark.parametrize("options", VARIANTS)
def test_the_tightened_boxes_keep_the_offset_optimum(problem, options):
    ref = problem.mpc.reference
    loop = closed_loop(problem, make_controller(problem, "MMPS-box", NP, offset=True, **options), _biased(problem),
                       ref, 8)
    loose = make_controller(problem, "MMPS-box", NP, offset=True, preset="paper", **options)
    for rec in loop.records:
        res = loose.step(rec.k, rec.x.copy(), ref.window(rec.k, NP))
        assert res.objective == pytest.approx(rec.result.objective, rel=1e-6, abs=1e-6)


def test_reset_drops_the_offset(problem):
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True)
    closed_loop(problem, ctrl, _biased(problem), problem.mpc.reference, 4)
    ctrl.reset()
    rows = [step[f"f[{v.name}]"].row for step in ctrl.mpc.encodings for v in ctrl.mpc.states]
    assert np.all(ctrl.model.row_lo[rows] == 0.0) and np.all(ctrl.model.row_hi[rows] == 0.0)


@pytest.mark.parametrize("decay", [1.0, 0.6])
def test_the_reachable_boxes_contain_every_offset_rollout(problem, decay):
    ctrl = make_controller(problem, "MMPS-box", NP, offset=True)
    exact = HybridPlant(problem, problem.hybrid_models["MMPS"], [])
    n = len(problem.states)
    lo, hi = problem.lo, problem.hi
    rng = np.random.default_rng(0)
    d = 0.3 * (hi[:n] - lo[:n]) * np.array([1.0, -1.0])  # large: boxes without the offset would miss it
    d = decay ** np.arange(NP)[:, None] * d  # one offset per step
    ctrl.mpc.set_offset(d)
    x0 = 0.5 * (lo[:n] + hi[:n])
    ctrl.tightener.boxes(x0)
    Xlo, Xhi = ctrl.tightener.X_lo, ctrl.tightener.X_hi
    inside = 0
    for _ in range(200):
        x = x0.copy()
        for k in range(NP):
            x = exact.step(k, x, rng.uniform(lo[n:], hi[n:])) + d[k]
            if np.any(x < lo[:n]) or np.any(x > hi[:n]):
                break  # left the declared box: no plan goes there
            assert np.all(x >= Xlo[k + 1] - 1e-9) and np.all(x <= Xhi[k + 1] + 1e-9)
            inside += 1
    assert inside > 100


def test_the_estimator_options_are_checked():
    from mmps.errors import MmpsError
    from mmps.mpc.stages import Estimate

    for bad in ({"offset_gain": 0.0}, {"offset_gain": 1.5}, {"offset_decay": -0.1}, {"offset_decay": 1.1}):
        with pytest.raises(MmpsError, match=next(iter(bad))):
            Estimate(True, **bad)


# --- NL controllers: the same estimator on the nonlinear model ------------------------------------------
SCALAR = ROOT / "examples" / "scalar.yaml"


@pytest.fixture(scope="module")
def scalar():
    return load(SCALAR)


def test_the_nl_offset_parameter_moves_the_prediction_by_exactly_d(scalar):
    ctrl = make_controller(scalar, "NL-1", NP, offset=True, jit=False)
    nlp = ctrl.nlp
    rng = np.random.default_rng(1)
    w = rng.uniform(-1, 1, nlp.num_w)
    x0, xref = np.array([0.5]), rng.uniform(-1, 1, (NP, 1))
    d = rng.uniform(-0.2, 0.2, (NP, 1))
    g0 = np.asarray(nlp.g_fun(w, nlp.parameters(x0, xref)), float).ravel()
    gd = np.asarray(nlp.g_fun(w, nlp.parameters(x0, xref, offset=d)), float).ravel()
    dyn = np.arange(NP * nlp.nx)  # the first block: x(k+1) - F(x(k), u(k)) - d(k), column-major by step
    assert np.allclose(g0[dyn] - gd[dyn], d.ravel(), atol=1e-12)
    assert np.array_equal(np.delete(g0, dyn), np.delete(gd, dyn))


def test_the_nl_offset_is_zero_on_the_exact_plant_and_the_bias_against_a_biased_one(scalar):
    from mmps.mpc.factory import make_plant

    exact = make_plant(scalar)
    plain = closed_loop(scalar, make_controller(scalar, "NL-1", NP, jit=False), exact, steps=6)
    ctrl = make_controller(scalar, "NL-1", NP, offset=True, offset_gain=1.0, offset_decay=0.8, jit=False)
    free = closed_loop(scalar, ctrl, exact, steps=6)
    assert np.allclose(ctrl.offset, 0.0, atol=1e-9)
    assert np.allclose(free.states, plain.states, atol=1e-6)
    bias = np.array([0.05])
    ctrl.reset()
    loop = closed_loop(scalar, ctrl, FunctionPlant(lambda k, x, u: exact.step(k, x, u) + bias), steps=6)
    assert np.allclose(ctrl.offset, 0.8 ** np.arange(NP)[:, None] * bias, atol=1e-9)
    rec = loop.records[-1]  # the plan's first step is F + d, the plant's step
    assert np.allclose(rec.result.x_plan[0], rec.x_next, atol=1e-6)
