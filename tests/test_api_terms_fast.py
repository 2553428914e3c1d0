"""With the optional MPC terms wired into the hybrid controller (as ``build_mpc(..., **mpc_terms(problem,
Np))``), the fast preset (tightening, cutoff boxes, fixed-mode LP incumbent, mode search) gives the
paper preset's optimum: every new term keeps the objective a sum of nonnegative terms."""

from __future__ import annotations

import numpy as np
import pytest

import mmps
import mmps.encode.mpc as encode_mpc
from mmps.spec.build import ProblemBuilder


@pytest.fixture
def wired(monkeypatch):
    """build_mpc as the hybrid controller would call it with the spec's terms."""
    original = encode_mpc.build_mpc
    state = {}

    def build(states, inputs, model, constraints, horizon, **kw):
        kw.update(encode_mpc.mpc_terms(state["problem"], horizon))
        return original(states, inputs, model, constraints, horizon, **kw)

    monkeypatch.setattr(encode_mpc, "build_mpc", build)
    return state


def _problem(terminal: float):
    b = ProblemBuilder("pwa")
    b.state("x", -5, 5)
    b.state("y", -3, 3)
    b.input("u", -1, 1)
    b.model({"x": "max(0.5*x + u, 1.5*x - 1 + u) - max(0, 0.5*(x - 3))", "y": "0.9*y + 0.2*x"})
    b.hybrid_constraint("band", "abs(x - y)/4", lo=0, hi=1, soft=20)
    b.controller("MPC", model="exact", constraints=["band"])
    b.mpc(horizon=4, weights={"states": {"x": 1.0, "y": 0.3}, "inputs": {"u": 0.2},
                              "delta_inputs": {"u": 0.4}, "terminal": {"x": terminal}},
          rate_bounds={"u": 0.6}, soft_bounds={"states": {"y": 5.0}}, reference={"x": 1.0, "y": 0.0, "u": 0.3},
          initial_state={"x": 2.5, "y": 0.0}, steps=5)
    return b.build()


@pytest.mark.parametrize("terminal", [0.05, 1.0, 8.0])
def test_fast_equals_paper_with_every_term(wired, terminal):
    p = _problem(terminal)
    wired["problem"] = p
    fast, paper = mmps.Controller(p, "MPC", preset="fast"), mmps.Controller(p, "MPC", preset="paper")
    assert fast.mpc.prev_rows and "box[y]" in fast.mpc.soft_cols
    x = np.array([2.5, 0.0])
    for _ in range(4):
        a, b = fast.make_step(x), paper.make_step(x)
        assert a.status == b.status == "optimal"
        assert a.objective == pytest.approx(b.objective, abs=1e-6 * (1 + abs(b.objective)))
        x = p.plant().step(0, x, b.u)
