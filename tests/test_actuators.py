"""mpc.actuator_lags (mmps.mpc.actuators): the lagged problem's MMPS forms are the model at the lag's mean, its
actuator states follow the continuous lag exactly, the observer adds them in the loop, the spec key is checked."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mmps.errors import MmpsError, SpecError
from mmps.mpc.actuators import ActuatorObserver, coefficients, with_actuators
from mmps.spec import load

ROOT = Path(__file__).resolve().parents[1]
LAGS = {"delta": 0.05, "Fxf": 0.08}


@pytest.fixture(scope="module")
def vehicle():
    problem = load(ROOT / "specs" / "vehicle.yaml")
    return problem, with_actuators(problem, LAGS)


def _at(space, values: dict[str, float]) -> np.ndarray:
    return np.array([[values[n] for n in space.names]])


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(0, 1), min_size=8, max_size=8))
def test_a_lagged_mmps_form_is_the_model_at_the_lags_mean(vehicle, unit):
    """For every state, model and point: ``f_lagged(x, a, u) = f(x, (1 - beta) a + beta u)`` (inputs without a lag
    read as before), and ``a+ = alpha a + (1 - alpha) u``; the constraint approximations alike."""
    problem, lagged = vehicle
    box = dict(zip(lagged.state_names + lagged.input_names,
                   zip(lagged.lo, lagged.hi, strict=True), strict=True))
    names = lagged.state_names + lagged.input_names
    point = {n: lo + t * (hi - lo) for n, (lo, hi), t in zip(names, box.values(), unit, strict=True)}
    T = problem.model.sample_time
    mean = dict(point)
    for u, tau in LAGS.items():
        _, beta = coefficients(tau, T)
        mean[u] = (1 - beta) * point[f"{u}_act"] + beta * point[u]
    for name in ("T", "U"):
        old, new = problem.hybrid_models[name], lagged.hybrid_models[name]
        for s, f in old.outputs.items():
            assert new.outputs[s].evaluate(_at(new.outputs[s].space, point))[0] == pytest.approx(
                f.evaluate(_at(f.space, mean))[0], rel=1e-12, abs=1e-9)
        for u, tau in LAGS.items():
            alpha, _ = coefficients(tau, T)
            got = new.outputs[f"{u}_act"].evaluate(_at(new.outputs[f"{u}_act"].space, point))[0]
            assert got == pytest.approx(alpha * point[f"{u}_act"] + (1 - alpha) * point[u], rel=1e-12, abs=1e-9)
    c_old, c_new = problem.hybrid_constraints["BMP"], lagged.hybrid_constraints["BMP"]
    assert c_new.function.evaluate(_at(c_new.function.space, point))[0] == pytest.approx(
        c_old.function.evaluate(_at(c_old.function.space, mean))[0], rel=1e-12, abs=1e-9)
    assert "REL" not in lagged.hybrid_constraints  # ellipsoid unions are left out (and refused by the factory)


def test_the_coefficients_are_the_continuous_lags_end_and_mean():
    """``alpha``: the lag's value after ``T`` for a held command; ``beta``: the command's weight in its mean over
    ``[0, T]``, both against the closed form integrated by the trapezoid rule."""
    tau, T, a0, u = 0.08, 0.05, 0.3, -1.2
    alpha, beta = coefficients(tau, T)
    t = np.linspace(0, T, 20001)
    a = u + (a0 - u) * np.exp(-t / tau)
    assert alpha * a0 + (1 - alpha) * u == pytest.approx(a[-1], rel=1e-14)
    assert (1 - beta) * a0 + beta * u == pytest.approx(np.trapezoid(a, t) / T, rel=1e-8)
    assert 0 < beta < 1 and math.isclose(alpha, math.exp(-T / tau))


def test_the_nonlinear_model_integrates_the_lag_and_reads_the_actuator(vehicle):
    """The lagged system's RK4 step moves ``delta_act`` as the closed form does, and the vehicle states move as the
    spec's model driven by the actuator (the same step with ``delta`` held at the actuator, up to its motion)."""
    from mmps.system import System

    problem, lagged = vehicle
    hf = System.from_problem(lagged)
    x = np.array([20.0, 0.0, 0.0, 0.02, -1000.0])
    u = np.array([-1000.0, 0.0, 0.02])  # commands equal to the actuators: nothing moves them
    step = np.asarray(hf.step(x, u), float).ravel()
    base = np.asarray(System.from_problem(problem).step(x[:3], np.array([-1000.0, 0.0, 0.02])), float).ravel()
    np.testing.assert_allclose(step[:3], base, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(step[3:], x[3:], rtol=1e-12, atol=1e-9)
    u2 = np.array([-1000.0, 0.0, 0.2])
    alpha, _ = coefficients(LAGS["delta"], problem.model.sample_time)
    moved = np.asarray(hf.step(x, u2), float).ravel()
    # RK4 with the model's 5 substeps of h = tau / 5: within 1e-5 of the closed form
    assert moved[lagged.state_names.index("delta_act")] == pytest.approx(alpha * 0.02 + (1 - alpha) * 0.2, rel=1e-5)


class _Recorder:
    """A controller that records what it is given and returns a fixed plan."""

    name, horizon, builds, u_hold = "rec", 2, 0, np.array([0.0, 0.0, 0.0])

    def __init__(self, u):
        self.u, self.seen = np.asarray(u, float), []

    def reset(self):
        self.seen.clear()

    def step(self, k, x, window):
        self.seen.append((x.copy(), window.copy()))
        return SimpleNamespace(u_plan=np.tile(self.u, (2, 1)), x_plan=np.tile(x, (2, 1)), status="optimal")


def test_the_observer_adds_the_actuators_from_the_applied_commands(vehicle, monkeypatch):
    problem, _ = vehicle
    import mmps.mpc.actuators as act

    monkeypatch.setattr(act, "replace", lambda res, **kw: SimpleNamespace(**{**vars(res), **kw}))
    inner = _Recorder([-9000.0, 0.0, 0.3])  # Fxf beyond its box: the loop applies it clipped to -5000
    obs = ActuatorObserver(inner, problem, LAGS)
    T = problem.model.sample_time
    a_delta, a_fxf = coefficients(LAGS["delta"], T)[0], coefficients(LAGS["Fxf"], T)[0]
    x = np.array([20.0, 0.1, 0.0])
    res = obs.step(0, x, np.zeros((2, 3)))
    np.testing.assert_array_equal(inner.seen[0][0], [20.0, 0.1, 0.0, 0.0, 0.0])  # hold input at the start
    assert inner.seen[0][1].shape == (2, 5) and res.x_plan.shape == (2, 3)
    obs.step(1, x, np.zeros((2, 3)))
    np.testing.assert_allclose(inner.seen[1][0][3:], [(1 - a_delta) * 0.3, (1 - a_fxf) * -5000.0])
    assert obs.name == "rec" and obs.horizon == 2
    obs.reset()
    obs.step(0, x, np.zeros((2, 3)))
    np.testing.assert_array_equal(inner.seen[-1][0][3:], [0.0, 0.0])


def test_the_milp_counts_one_binary_per_mode_of_the_lagged_model(vehicle):
    """The paper's count on the lagged model: each actuator state adds its ``1 + 1`` modes per step."""
    from mmps.encode.compile import compile_mpc
    from mmps.encode.mpc import expected_binaries

    problem, lagged = vehicle
    mpc, sel = compile_mpc(lagged, controller="T-BMP", horizon=4)
    base = expected_binaries(problem.hybrid_models["T"], [problem.hybrid_constraints["BMP"]], 4)
    assert mpc.model.num_integers == expected_binaries(sel.model, sel.constraints, 4) == base + 4 * 2 * len(LAGS)


def test_spec_actuator_lags_are_read_and_checked(tmp_path):
    import yaml

    data = yaml.safe_load((ROOT / "examples" / "bemporad_morari.yaml").read_text())
    u = next(iter(data["inputs"]))
    for lags, words in [({"nope": 0.1}, "actuator_lags"), ({u: -0.1}, "positive")]:
        data["mpc"]["actuator_lags"] = lags
        path = tmp_path / "lags.yaml"
        path.write_text(yaml.safe_dump(data, sort_keys=False))
        with pytest.raises(SpecError, match=words):
            load(path)
    from mmps.cli.validate import summary

    data["mpc"]["actuator_lags"] = {u: 0.1}
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    problem = load(path)
    assert problem.mpc.actuator_lags == {u: 0.1} and f"actuator lags {u} 0.1 s" in summary(problem)


def test_the_factory_wraps_every_controller_and_refuses_ellipsoids(vehicle):
    from mmps.mpc.factory import make_controller

    problem, _ = vehicle
    p = replace(problem, mpc=replace(problem.mpc, actuator_lags=LAGS))
    ctrl = make_controller(p, "T-BMP", 3)
    assert isinstance(ctrl, ActuatorObserver) and ctrl.inner.horizon == 3
    with pytest.raises(MmpsError, match="ellipsoid"):
        make_controller(p, "T-REL", 3)


def test_a_short_closed_loop_predicting_the_actuators_on_the_high_fidelity_plant(vehicle):
    from mmps.bench.runner import make_run_plant, maneuver_reference
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller

    problem, _ = vehicle
    spec = str(ROOT / "specs" / "vehicle.yaml")
    p = replace(problem, mpc=replace(problem.mpc, actuator_lags={"delta": 0.05, "Fxf": 0.08, "Fxr": 0.08}))
    ref = maneuver_reference(spec, 2, "high-fidelity")
    r = closed_loop(p, make_controller(p, "T-BMP", 5), make_run_plant(spec, "high-fidelity"), ref, 4,
                    x0=ref.states[0])
    assert r.states.shape == (5, 3) and r.metrics["fallbacks"] == 0 and np.isfinite(r.metrics["error_mean"])


def test_a_discrete_model_reads_the_lags_mean_and_needs_its_sample_time(tmp_path):
    """A discrete model: ``u`` replaced by ``(1 - beta) a + beta u`` in its equations, ``a+ = alpha a + (1 - alpha)
    u`` (as the MMPS forms); without ``sample_time`` the lags are refused by name."""
    import yaml

    from mmps.system import System

    data = yaml.safe_load((ROOT / "examples" / "bemporad_morari.yaml").read_text())
    data["mpc"]["actuator_lags"] = {"u": 0.2}
    path = tmp_path / "bm.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(MmpsError, match="sample_time"):
        with_actuators(load(path), {"u": 0.2})
    data["model"]["sample_time"] = 0.1
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    problem = load(path)
    lagged = System.from_problem(with_actuators(problem, {"u": 0.2}))
    alpha, beta = coefficients(0.2, 0.1)
    x, a, u = np.array([0.3, -0.2]), 0.1, 0.5
    got = np.asarray(lagged.step(np.array([*x, a]), np.array([u])), float).ravel()
    want = np.asarray(System.from_problem(problem).step(x, np.array([(1 - beta) * a + beta * u])), float).ravel()
    np.testing.assert_allclose(got[:2], want, rtol=1e-12, atol=1e-12)
    assert got[2] == pytest.approx(alpha * a + (1 - alpha) * u, rel=1e-12)
