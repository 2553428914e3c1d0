"""The point a hybrid controller applies is the LP optimum of its own modes: its objective is not above the
fixed-mode LP of its binaries solved independently to 1e-10 (a fresh HiGHS object) by more than 1e-9 relative,
nor below it by more than its rows' violation allows, on the HiGHS and modebb back ends and for a model family
(whose members switch along maneuver 1). (With the fixed-mode LPs at HiGHS's default 1e-7 tolerances the applied
point sat up to 6e-7 relative above that optimum, and with cost perturbation up to 2.6e-6 on maneuver 2.)"""

from pathlib import Path

import numpy as np
import pytest
from conftest import fixed_lp

from mmps.bench.runner import maneuver_reference, problem_and_system
from mmps.mpc import SystemPlant
from mmps.mpc.factory import make_controller

SPEC = str(Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml")


@pytest.mark.parametrize("controller,solver,maneuver", [("T-BMP", None, 1), ("T-BMP", "modebb", 1), ("F-BMP", None, 1),
                                                        ("F-BMP", "modebb", 1), ("F-BMP", None, 2)])
def test_the_applied_point_is_the_optimum_of_its_modes(controller, solver, maneuver):
    problem, system = problem_and_system(SPEC)
    ref = maneuver_reference(SPEC, maneuver)  # maneuver 1 crosses the family's band edge at 37 m/s
    ctrl = make_controller(problem, controller, 10, mip_gap=1e-9, solver=solver)
    plant = SystemPlant(system)
    x = ref.states[0].copy()
    members = set()
    for k in range(16 if maneuver == 1 else 24):
        res = ctrl.step(k, x, ref.window(k, 10))
        assert res.status == "optimal"
        members.add(res.info.get("member"))
        v, a = ctrl.last_vector, ctrl.model
        idx = np.asarray(a.integer)
        exact = fixed_lp(a, idx, np.round(v[idx]))
        assert exact is not None
        best = a.objective(exact)
        tol = 1e-9 * max(1.0, abs(best))
        assert a.objective(v) <= best + tol, (k, a.objective(v), best)  # not above the optimum of its modes
        assert a.objective(v) >= best - tol - 10 * a.violation(v), (k, a.objective(v), best)  # nor below it, but
        # by what its rows' 1e-9 tolerance (in HiGHS's scaled space) allows
        assert res.objective == pytest.approx(a.objective(v), rel=1e-12, abs=1e-15)
        x = plant.step(k, x, res.u)
    if controller == "F-BMP" and maneuver == 1:
        assert len(members) > 1  # the loop switched members
