"""mmps.Controller keeps the step counter and the reference window: the spec's reference (with its
input reference in the objective), constants, trajectories and callables."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import mmps
from mmps.errors import MmpsError
from mmps.spec.build import ProblemBuilder


def _integrator(reference: dict, theta_u: float = 1.0, horizon: int = 3):
    b = ProblemBuilder("integrator")
    b.state("x", -5, 5)
    b.input("u", -1, 1)
    b.model({"x": "x + u"})
    b.controller("MPC", model="exact")
    b.mpc(horizon=horizon, weights={"states": {"x": 0.1}, "inputs": {"u": theta_u}}, reference=reference,
          initial_state={"x": 0.0}, steps=5)
    return b.build()


def _oracle(x0, xref, uref, horizon=3, tx=0.1, tu=1.0):
    us = np.round(np.arange(-1, 1.001, 0.1), 10)  # the data lie on this grid, so do the optimal vertices
    best = np.inf
    for seq in itertools.product(us, repeat=horizon):
        x = x0 + np.cumsum(seq)
        best = min(best, tx * np.abs(x - xref).sum() + tu * np.abs(np.array(seq) - uref).sum())
    return best


def test_the_spec_input_reference_enters_the_objective():
    with_u = mmps.Controller(_integrator({"x": 0.0, "u": 0.5}), "MPC").make_step([0.0])
    without = mmps.Controller(_integrator({"x": 0.0}), "MPC").make_step([0.0])
    assert with_u.objective == pytest.approx(_oracle(0.0, 0.0, 0.5), abs=1e-7)
    assert without.objective == pytest.approx(_oracle(0.0, 0.0, 0.0), abs=1e-7)
    assert with_u.u[0] == pytest.approx(0.5) and without.u[0] == pytest.approx(0.0)


def test_references_as_constants_trajectories_and_callables_give_the_same_window():
    p = _integrator({"x": 0.0}, theta_u=0.0)
    traj = np.arange(10, dtype=float)[:, None] * 0.5
    a = mmps.Controller(p, "MPC", reference=traj)
    b = mmps.Controller(p, "MPC", reference=lambda k: [0.5 * k])
    for _ in range(3):
        sa, sb = a.make_step([0.2]), b.make_step([0.2])
        assert sa.objective == pytest.approx(sb.objective, abs=1e-9)
    assert a.k == b.k == 3
    # the window of step k is x_ref(k+1..k+Np): at k = 3, 2.0 2.5 3.0 from x = 0.2 with |u| <= 1
    x0 = 0.2
    assert a.make_step([x0]).objective == pytest.approx(_oracle(x0, np.array([2.0, 2.5, 3.0]), 0.0, tu=0.0), abs=1e-7)
    a.reset()
    assert a.k == 0
    with pytest.raises(MmpsError, match="1 finite numbers"):
        a.make_step([0.0], reference=[[1.0, 2.0]])
    with pytest.raises(MmpsError, match="x0 must have 1 entries"):
        a.make_step([0.0, 1.0])


def test_closed_loop_with_a_python_reference_tracks_it():
    p = _integrator({"x": 0.0}, theta_u=0.0)
    res = mmps.closed_loop(mmps.Controller(p, "MPC"), p.plant(), steps=6, reference=[1.5])
    assert res.states[-1, 0] == pytest.approx(1.5, abs=1e-7)
    assert np.allclose(res.reference[:, 0], 1.5)


def test_terms_a_controller_does_not_build_are_named():
    from mmps.api import ignored_terms
    from mmps.encode.mpc import build_mpc, mpc_terms

    b = ProblemBuilder("integrator")
    b.state("x", -5, 5)
    b.input("u", -1, 1)
    b.model({"x": "x + u"})
    b.constraint("xmax", "x", hi=4, soft=10)
    b.controller("MPC", model="exact")
    b.controller("NL", model="nonlinear", constraints=["nonlinear"])
    b.mpc(horizon=3, weights={"states": {"x": 1}, "delta_inputs": {"u": 0.5}, "terminal": {"x": 3}},
          rate_bounds={"u": 0.5}, soft_bounds={"states": 10}, reference={"x": 0.0}, steps=5)
    p = b.build()
    hm = p.hybrid_models["exact"]
    plain = build_mpc(p.states, p.inputs, hm, [], 3, theta_x=p.mpc.theta_x, theta_u=p.mpc.theta_u)
    full = build_mpc(p.states, p.inputs, hm, [], 3, **mpc_terms(p, 3))
    every = ["input-rate weights", "input-rate bounds", "terminal weights", "soft state bounds"]
    assert ignored_terms(p, plain, "milp") == every
    assert ignored_terms(p, full, "milp") == []
    assert ignored_terms(p, None, "nlp") == []  # the NLP builds every term (tests/test_nl_terms.py)
