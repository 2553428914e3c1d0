"""Soft constraints through the public API: the step reports the violation; the fast preset (per-step
tightening, implied constraint sides, the fixed-mode LP incumbent) keeps the paper preset's optimum."""

from __future__ import annotations

import numpy as np
import pytest

import mmps
from mmps.spec.build import ProblemBuilder


def _tank(soft: float | None):
    b = ProblemBuilder("tank")
    b.state("h", 0, 2), b.state("v", -1, 1)
    b.input("q", -1, 1)
    b.model({"h": "h + 0.1*v", "v": "0.8*v + 0.3*(max(q - 0.2, 0) + min(q + 0.2, 0))"})
    b.hybrid_constraint("level", "abs(h - 1)", lo=0, hi=0.8, soft=soft)
    b.controller("MPC", model="exact", constraints=["level"])
    b.mpc(horizon=4, weights={"states": {"h": 1.0, "v": 0.1}, "inputs": {"q": 0.01}}, reference={"h": 1.5, "v": 0},
          initial_state={"h": 0.1, "v": 0.0}, steps=6)
    return b.build()


def test_hard_is_infeasible_soft_reports_the_violation():
    x0 = [0.1, 0.0]  # |0.1 - 1| = 0.9 > 0.8
    hard = mmps.Controller(_tank(None), "MPC").make_step(x0)
    assert hard.status == "infeasible" and hard.fallback
    soft = mmps.Controller(_tank(1e3), "MPC").make_step(x0)
    assert soft.status == "optimal" and not soft.fallback
    assert soft.violation["level"][0] == pytest.approx(0.1, abs=1e-7)
    h = soft.plan.states[:4, 0]
    assert np.allclose(soft.violation["level"], np.maximum(np.abs(h - 1) - 0.8, 0), atol=1e-7)


@pytest.mark.parametrize("x0", [[0.1, 0.0], [0.15, 0.5], [1.9, -0.5], [1.0, 0.0]])
def test_the_fast_preset_keeps_the_soft_optimum(x0):
    p = _tank(50.0)
    plain = mmps.Controller(p, "MPC", preset="paper").make_step(x0)
    fast = mmps.Controller(p, "MPC", preset="fast").make_step(x0)
    assert plain.status == fast.status == "optimal"
    assert fast.objective == pytest.approx(plain.objective, abs=1e-6)


def test_the_closed_loop_csv_has_each_soft_terms_violation(tmp_path):
    import csv

    from mmps.mpc.io import write_csv

    result = mmps.closed_loop(mmps.Controller(_tank(1e3), "MPC"), steps=4)
    rows = list(csv.DictReader(write_csv(result, tmp_path / "run.csv").open()))
    assert rows[-1]["soft_level"] == ""  # the last row has no step
    for row, rec in zip(rows, result.records, strict=False):  # the constraint holds on z(0) = the measured state
        assert float(row["soft_level"]) == pytest.approx(max(abs(rec.x[0] - 1) - 0.8, 0.0), abs=1e-7)
    assert float(rows[0]["soft_level"]) == pytest.approx(0.1, abs=1e-7)
