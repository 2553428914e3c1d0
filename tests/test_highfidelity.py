"""The higher-fidelity plant: small-slip agreement with the single-track plant, load transfer, the
combined-slip friction ellipse, actuator limits, and closed loops of a MILP controller and NL-1 on it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.spec import load
from mmps.system.highfidelity import HighFidelityPlant, load_system

SPEC = Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml"


@pytest.fixture(scope="module")
def setup():
    problem = load(SPEC)
    return problem, load_system(SPEC)


def _hold(plant, x0, u, steps):
    plant.reset()
    x = np.asarray(x0, float)
    for k in range(steps):
        x = plant.step(k, x, np.asarray(u, float))
    return x


@pytest.mark.parametrize("vx", [15.0, 30.0])
def test_small_slip_yaw_rate_gain_agrees_with_the_single_track_plant(setup, vx):
    problem, hf = setup
    u = [0.0, 0.0, 0.004]  # a_y below 1 m/s^2
    single = _hold(make_plant(problem), [vx, 0, 0], u, 100)
    high = _hold(HighFidelityPlant(hf, problem.state_names, problem.input_names), [vx, 0, 0], u, 100)
    assert abs(high[0] * high[2]) < 1.0
    assert high[2] / u[2] == pytest.approx(single[2] / u[2], rel=0.02)


def test_load_transfer_in_a_steady_turn_is_m_ay_h_over_the_track(setup):
    problem, hf = setup
    plant = HighFidelityPlant(hf, problem.state_names, problem.input_names)
    _hold(plant, [20.0, 0, 0], [0.0, 0.0, 0.04], 120)
    x = plant.history[-1]  # the state the last outputs are evaluated at
    names, Y = plant.outputs()
    y = dict(zip(names, Y[-1], strict=True))
    p = dict(zip(hf.param_names, hf.p0, strict=True))
    ay = x[0] * x[2]  # steady: dvy = 0, so a_y = vx r, computed from the states alone
    assert ay > 3.0 and y["a_y"] == pytest.approx(ay, rel=2e-3)
    d_front, d_rear = (y["Fzfr"] - y["Fzfl"]) / 2, (y["Fzrr"] - y["Fzrl"]) / 2  # right side gains in a left turn
    assert d_front * p["tf"] + d_rear * p["tr"] == pytest.approx(p["m"] * ay * p["h"], rel=2e-3)
    track = (p["tf"] + p["tr"]) / 2
    assert d_front + d_rear == pytest.approx(p["m"] * ay * p["h"] / track, rel=0.02)
    # no longitudinal transfer without longitudinal acceleration; the loads carry the weight
    assert y["Fz_front"] + y["Fz_rear"] == pytest.approx(p["m"] * p["g"], rel=1e-9)


def test_braking_moves_load_forward_by_m_ax_h_over_the_wheelbase(setup):
    problem, hf = setup
    plant = HighFidelityPlant(hf, problem.state_names, problem.input_names)
    _hold(plant, [30.0, 0, 0], [-3000.0, -2000.0, 0.0], 30)
    names, Y = plant.outputs()
    y = dict(zip(names, Y[-1], strict=True))
    p = dict(zip(hf.param_names, hf.p0, strict=True))
    L = p["lf"] + p["lr"]
    static_front = p["m"] * p["g"] * p["lr"] / L
    assert y["a_x"] < -2.0
    assert y["Fz_front"] - static_front == pytest.approx(-p["m"] * y["a_x"] * p["h"] / L, rel=1e-3)


def test_combined_slip_forces_stay_inside_the_friction_ellipse(setup):
    """Sampled slip pairs (states, actuator forces and steering over wide ranges, several mu):
    (Fx / (px mu Fz))^2 + (Fy / (py mu Fz))^2 <= 1 at every wheel, and the boundary is reached."""
    _, hf = setup
    rng = np.random.default_rng(11)
    n = 20000
    X = np.zeros((n, hf.nx))
    cols = {s: i for i, s in enumerate(hf.state_names)}
    X[:, cols["vx"]] = rng.uniform(3, 50, n)
    X[:, cols["vy"]] = rng.uniform(-8, 8, n)
    X[:, cols["r"]] = rng.uniform(-1, 1, n)
    X[:, cols["delta_act"]] = rng.uniform(-0.5, 0.5, n)
    X[:, cols["Fxf_act"]] = rng.uniform(-6000, 6000, n)
    X[:, cols["Fxr_act"]] = rng.uniform(-6000, 6000, n)
    X[:, cols["ax_lt"]] = rng.uniform(-10, 10, n)
    X[:, cols["ay_lt"]] = rng.uniform(-10, 10, n)
    U = np.zeros((n, hf.nu))
    P = np.tile(hf.p0, (n, 1))
    mu = rng.uniform(0.2, 1.2, n)
    P[:, hf.param_index("mu0")] = mu
    px, py = hf.p0[hf.param_index("px")], hf.p0[hf.param_index("py")]
    reached = 0.0
    for w in ("fl", "fr", "rl", "rr"):
        Fx, Fy, Fz = hf.eval_np([f"Fx_{w}", f"Fy_{w}", f"Fz_{w}"], X, U, P).T
        ok = Fz > 1.0
        e = (Fx[ok] / (px * mu[ok] * Fz[ok])) ** 2 + (Fy[ok] / (py * mu[ok] * Fz[ok])) ** 2
        assert np.all(e <= 1 + 1e-9)
        reached = max(reached, float(e.max()))
        assert np.all(np.abs(Fx[~ok]) + np.abs(Fy[~ok]) <= 1e-3 * px + 1.0)  # a lifted wheel carries ~nothing
    assert reached > 0.999


def test_steering_follows_its_rate_limit_and_lag(setup):
    problem, hf = setup
    plant = HighFidelityPlant(hf, problem.state_names, problem.input_names)
    rate = hf.p0[hf.param_index("rate_delta")]
    plant.step(0, np.array([20.0, 0, 0]), np.array([0.0, 0.0, 0.0]))
    plant.step(1, plant.full[plant.idx], np.array([0.0, 0.0, 0.3]))
    d = plant.full[hf.state_names.index("delta_act")]
    assert 0 < d <= rate * hf.sample_time + 1e-12


def test_a_plant_with_parameter_values_replaced_switches_an_effect_off(setup):
    """``params``: the steering lag and rate limit made negligible, the actuator reaches the command in one step;
    the plant's other values stay, an unknown name is refused, and the single-track plant takes no overrides."""
    import importlib.util

    from mmps.bench.runner import make_run_plant
    from mmps.errors import MmpsError, SpecError

    problem, hf = setup
    fast = HighFidelityPlant(hf, problem.state_names, problem.input_names, params={"tau_delta": 0.005,
                                                                                   "rate_delta": 100.0})
    assert fast.params_at(0.0)[hf.param_index("tau_delta")] == 0.005
    assert fast.params_at(0.0)[hf.param_index("h")] == hf.p0[hf.param_index("h")]
    fast.step(0, np.array([20.0, 0, 0]), np.array([0.0, 0.0, 0.0]))
    fast.step(1, fast.full[fast.idx], np.array([0.0, 0.0, 0.3]))
    assert fast.full[hf.state_names.index("delta_act")] == pytest.approx(0.3, abs=1e-3)
    with pytest.raises(SpecError, match="'tau_steer'"):
        HighFidelityPlant(hf, problem.state_names, problem.input_names, params={"tau_steer": 0.01})
    with pytest.raises(MmpsError, match="high-fidelity"):
        make_run_plant(str(SPEC), "single-track", params={"h": 0.0})
    # benchmarks/plant_effects.py switches the shipped plant's effects off by these names
    spec = importlib.util.spec_from_file_location("plant_effects", SPEC.parents[1] / "benchmarks" / "plant_effects.py")
    effects = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(effects)
    for params in effects.VARIANTS.values():
        HighFidelityPlant(hf, problem.state_names, problem.input_names, params=params)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["T-BMP", "NL-1"])
def test_a_short_closed_loop_on_the_high_fidelity_plant(setup, name):
    from mmps.bench.runner import maneuver_reference

    problem, hf = setup
    ref = maneuver_reference(str(SPEC), 2)
    ctrl = make_controller(problem, name, 10, time_limit=2.0, jit=False)
    plant = HighFidelityPlant(hf, problem.state_names, problem.input_names)
    res = closed_loop(problem, ctrl, plant, ref, 12, x0=ref.states[0])
    assert res.builds == 1 and len(res.records) == 12
    assert np.all(np.isfinite(res.states))
    assert res.metrics["error_mean"] < 10.0  # model mismatch, still tracking
    assert res.metrics["fallbacks"] <= 2


def test_simulate_cli_drives_the_high_fidelity_plant_on_its_own_references(tmp_path, capsys):
    import json

    from mmps.cli import main

    assert main(["simulate", str(SPEC), "-c", "NL-1", "-m", "2", "--plant", "high-fidelity", "--steps", "3",
                 "--no-jit", "--json", "--no-progress", "--out", str(tmp_path)]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["settings"]["plant"] == "high-fidelity" and out["metrics"]["steps"] == 3
    assert any(f.endswith("-hf.csv") for f in out["files"])


def test_a_fork_goes_on_from_the_hidden_states_of_its_step(setup):
    """``fork(k)`` steps exactly as the run did from step ``k`` (lagged actuators and load transfer included) and
    leaves the run's own history alone."""
    problem, hf = setup
    plant = HighFidelityPlant(hf, problem.state_names, problem.input_names)
    rng = np.random.default_rng(3)
    lo, hi = problem.lo[3:], problem.hi[3:]
    x = np.array([25.0, 0.0, 0.0])
    X, U = [x], []
    for k in range(6):
        u = rng.uniform(0.3 * lo, 0.3 * hi)
        x = plant.step(k, x, u)
        X.append(x)
        U.append(u)
    for k in (0, 2, 5):
        np.testing.assert_allclose(plant.fork(k).step(k, X[k], U[k]), X[k + 1], rtol=0, atol=1e-12)
    assert len(plant.history) == 6
