"""The peer paths (Pyomo GDP big-M and cvxpy big-M, both HiGHS) solve the same MILP as mmps."""

import numpy as np
import pytest

from mmps.mpc.hybrid import HybridController
from mmps.mpc.peers import PeerController
from mmps.mpc.synthetic import synthetic_problem


@pytest.mark.parametrize("seed", [0, 1])
def test_peers_give_the_mmps_optimum(seed):
    p = synthetic_problem(modes=(3, 2), constraint_modes=(2, 2), seed=seed)
    spec = p.controllers["SYN"]
    x0, ref = p.mpc.initial_state, p.mpc.reference.window(0, 3)
    ours = HybridController(p, spec, 3, time_limit=30.0, mip_gap=1e-9).step(0, x0, ref)
    assert ours.status == "optimal"
    for kind in ("pyomo", "cvxpy", "cvxpy-rebuild"):
        r = PeerController(p, spec, 3, kind, time_limit=30.0, mip_gap=1e-9).step(0, x0, ref)
        assert r.status == "optimal", kind
        assert r.objective == pytest.approx(ours.objective, rel=1e-6, abs=1e-7), kind
        assert r.u_plan.shape == (3, len(p.inputs)) and r.x_plan.shape == (3, len(p.states))
        # the peer's plan is consistent with the MMPS model it was given
        z = np.hstack([np.vstack([x0, r.x_plan[:-1]]), r.u_plan])
        pred = np.column_stack([p.hybrid_models["SYN"].outputs[s].evaluate(z) for s in p.state_names])
        np.testing.assert_allclose(pred, r.x_plan, atol=1e-6)
