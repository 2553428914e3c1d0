"""A short vehicle closed loop (maneuver 2, few steps, small horizon) for an NLP controller and, once
the fitted hybrid models exist in specs/vehicle.yaml, one MILP and one MIQCP controller."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mmps.cli.simulate import load_reference
from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.spec import load

SPEC = Path(__file__).resolve().parent.parent / "specs" / "vehicle.yaml"


@pytest.fixture(scope="module")
def vehicle():
    from mmps.system import System

    problem = load(SPEC)
    return problem, System.from_problem(problem), load_reference(problem, SPEC, 2)


def run(vehicle, name, horizon=3, steps=3, **kw):
    problem, system, ref = vehicle
    ctrl = make_controller(problem, name, horizon, system=system, **kw)
    return closed_loop(problem, ctrl, make_plant(problem, system=system), ref, steps, x0=ref.states[0])


def test_nl1_vehicle_short_loop(vehicle):
    res = run(vehicle, "NL-1")
    assert res.builds == 1 and len(res.records) == 3
    assert res.metrics["fallbacks"] == 0 and res.metrics["violations"] == 0
    # ideal case (plant = prediction model) on a reference the model can follow: small error
    assert res.metrics["error_max"] < 2.0
    assert res.constraint_values.shape == (3, len(vehicle[1].constraint_names))


def test_friction_changes_the_plant_not_the_controller(vehicle):
    problem, system, ref = vehicle
    low = make_plant(problem, mu=0.5, system=system)
    nominal = make_plant(problem, system=system)
    x, u = ref.states[5], ref.inputs[5]
    assert not np.allclose(low.step(5, x, u), nominal.step(5, x, u))
    assert np.allclose(nominal.step(5, x, u), system.step_np(x[None], u[None])[0], atol=1e-9)


def _hybrid(problem, target):
    for name, spec in problem.controllers.items():
        if spec.target == target and spec.model in problem.hybrid_models:
            return name
    return None


@pytest.mark.parametrize("target", ["milp", "miqcp"])
def test_hybrid_vehicle_short_loop(vehicle, target):
    name = _hybrid(vehicle[0], target)
    if name is None:
        pytest.skip(f"no fitted {target} controller in specs/vehicle.yaml yet")
    res = run(vehicle, name, horizon=2, steps=2, time_limit=20.0)
    assert res.builds == 1 and len(res.records) == 2
    assert all(np.all(np.isfinite(r.u)) for r in res.records)
    # the plan of a solved step replays exactly through the controller's own hybrid model
    from mmps.mpc import HybridPlant

    problem = vehicle[0]
    model = problem.hybrid_models[problem.controllers[name].model]
    plant = HybridPlant(problem, model, [])
    for r in res.records:
        if r.result.fallback:
            continue
        x, replay = r.x, []
        for u in r.result.u_plan:
            x = plant.step(0, x, u)
            replay.append(x)
        scale = np.maximum(np.abs(problem.lo[:3]), np.abs(problem.hi[:3]))
        assert np.allclose(np.array(replay) / scale, r.result.x_plan / scale, atol=1e-6)


def test_disturbance_schedule_is_the_second_quarter(vehicle):
    problem, system, _ = vehicle
    plant = make_plant(problem, disturbance=True, duration=2.0, system=system)
    imu = system.param_index("mu0")
    mu = [plant.params_at(t)[imu] for t in (0.0, 0.49, 0.5, 0.99, 1.0, 1.9)]
    nominal = system.p0[imu]
    assert mu == [nominal, nominal, 0.4, 0.4, nominal, nominal]
