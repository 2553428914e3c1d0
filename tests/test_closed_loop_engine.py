"""The closed-loop engine, metrics, fallback and writers, on a scalar linear system with a deadbeat
controller (independent of any solver)."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from mmps.mpc import FunctionPlant, Plan, PlanController, StepResult, closed_loop, shift, tracking_error
from mmps.mpc.io import write_csv, write_json
from mmps.mpc.metrics import state_scaling, summarize
from mmps.spec.problem import MpcSettings, Problem, Reference, Variable

A = 0.5  # x+ = A x + u


def scalar_problem(ref: np.ndarray) -> Problem:
    refobj = Reference(times=np.arange(len(ref)) * 0.1, states=ref[:, None])
    mpc = MpcSettings(horizon=3, theta_x=np.ones(1), theta_u=np.zeros(1), reference=refobj,
                      initial_state=ref[:1].copy(), steps=len(ref) - 1)
    return Problem(name="scalar", file=None, states=[Variable("x", -10, 10)], inputs=[Variable("u", -20, 20)],
                   mpc=mpc)


class Deadbeat(PlanController):
    """``u(k+i) = x_ref(k+i+1) - A x(k+i)``: exact tracking; fails on the steps in ``fail``."""

    def __init__(self, horizon: int, fail=(), status="infeasible"):
        super().__init__("deadbeat", horizon, np.zeros(1))
        self.builds = 1
        self.fail, self.status = set(fail), status
        self.warm_seen: list[Plan | None] = []

    def solve(self, k, x0, ref_window, warm):
        self.warm_seen.append(warm)
        if k in self.fail:
            if self.status == "raise":
                raise RuntimeError("solver crashed")
            return StepResult(np.full((self.horizon, 1), np.nan), np.full((self.horizon, 1), np.nan), self.status)
        u, x = [], [float(x0[0])]
        for r in ref_window[:, 0]:
            u.append(r - A * x[-1])
            x.append(r)
        return StepResult(np.array(u)[:, None], np.array(x[1:])[:, None], "optimal", objective=0.0, gap=0.0)


def linear_plant() -> FunctionPlant:
    return FunctionPlant(lambda k, x, u: A * x + u, lambda k, x, u: np.array([x[0] + u[0]]), ["sum"], [-15], [15])


def test_error_metric_matches_definition():
    lo, hi = np.array([5.0, -10.0]), np.array([50.0, 10.0])
    D = state_scaling(lo, hi)
    assert np.allclose(D, [1 / 50, 1 / 10])
    x, r = np.array([30.0, 1.0]), np.array([25.0, 0.0])
    expected = 100 * np.hypot(5 / 50, 1 / 10) / (25 / 50)
    assert tracking_error(x, r, D)[0] == pytest.approx(expected)
    # zero reference: absolute scaled error
    assert tracking_error(np.array([5.0, 0.0]), np.zeros(2), D)[0] == pytest.approx(100 * 5 / 50)


def test_summary_statistics():
    s = summarize([1.0, 3.0, 2.0], [0.1, 0.3, 0.2], [False, True, False], [False, False, True],
                  ["optimal", "infeasible", "optimal"])
    assert s["error_mean"] == pytest.approx(2.0) and s["error_max"] == 3.0
    assert s["time_median"] == pytest.approx(0.2) and s["time_max"] == pytest.approx(0.3)
    assert s["time_p95"] == pytest.approx(np.percentile([0.1, 0.2, 0.3], 95))
    assert s["fallbacks"] == 1 and s["violations"] == 1
    assert s["statuses"] == {"infeasible": 1, "optimal": 2}


def test_shift_repeats_last_row():
    a = np.arange(6.0).reshape(3, 2)
    assert np.array_equal(shift(a), [[2, 3], [4, 5], [4, 5]])


def test_exact_tracking_and_records():
    ref = np.array([1.0, 2.0, 0.5, -1.0, 3.0, 3.0, 3.0])
    problem = scalar_problem(ref)
    res = closed_loop(problem, Deadbeat(3), linear_plant(), steps=5)
    assert res.states.shape == (6, 1) and res.inputs.shape == (5, 1)
    assert np.allclose(res.states[:, 0], ref[:6])
    assert res.metrics["error_max"] < 1e-12
    assert res.metrics["fallbacks"] == 0 and res.builds == 1
    # constraint x + u of the plant: violated where |x + u| > 15 (never here)
    assert res.metrics["violations"] == 0
    assert np.allclose(res.constraint_values[:, 0], res.states[:-1, 0] + res.inputs[:, 0])


def test_violations_counted():
    ref = np.array([0.0, 10.0, 10.0, 10.0])
    res = closed_loop(scalar_problem(ref), Deadbeat(2), linear_plant(), steps=3)
    # x(0)=0, u(0)=10 -> sum 10 ok; x(1)=10, u(1)=5 -> 15 ok; x(2)=10, u=5 -> 15: boundary, not violated
    assert res.metrics["violations"] == 0
    plant = FunctionPlant(lambda k, x, u: A * x + u, lambda k, x, u: np.array([x[0] + u[0]]), ["sum"], [-15], [14])
    res = closed_loop(scalar_problem(ref), Deadbeat(2), plant, steps=3)
    assert res.metrics["violations"] == 2
    assert [r.violated for r in res.records] == [False, True, True]


@pytest.mark.parametrize("status", ["infeasible", "time_limit_infeasible", "error", "raise"])
def test_failed_solve_falls_back_to_shifted_plan(status):
    ref = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0])
    ctrl = Deadbeat(4, fail={2, 3}, status=status)
    res = closed_loop(scalar_problem(ref), ctrl, linear_plant(), steps=6)
    fb = [r.result.fallback for r in res.records]
    assert fb == [False, False, True, True, False, False]
    assert res.metrics["fallbacks"] == 2
    # step 2 applies the plan of step 1 shifted once, step 3 shifted twice
    plan1 = res.records[1].result.u_plan
    assert res.records[2].result.u_plan[0, 0] == pytest.approx(plan1[1, 0])
    assert res.records[3].result.u_plan[0, 0] == pytest.approx(plan1[2, 0])
    assert res.records[2].result.status == ("error" if status == "raise" else status)
    assert "shifted previous plan" in res.records[2].result.message
    # the warm start passed at step 2 is the shifted plan of step 1
    assert np.allclose(ctrl.warm_seen[2].u, shift(plan1))


def test_fallback_at_first_step_holds_default_input():
    ref = np.array([1.0, 2.0, 3.0])
    res = closed_loop(scalar_problem(ref), Deadbeat(2, fail={0}), linear_plant(), steps=2)
    assert res.records[0].result.fallback and res.records[0].u[0] == 0.0
    assert not res.records[1].result.fallback


def test_writers(tmp_path):
    ref = np.array([1.0, 2.0, 0.5, -1.0])
    res = closed_loop(scalar_problem(ref), Deadbeat(2, fail={1}), linear_plant(), steps=3,
                      settings={"note": "x"})
    p = write_csv(res, tmp_path / "traj.csv")
    rows = list(csv.DictReader(p.open()))
    assert len(rows) == 4
    assert float(rows[0]["x"]) == 1.0 and float(rows[2]["ref_x"]) == 0.5
    assert rows[1]["status"] == "infeasible" and rows[1]["fallback"] == "1"
    assert rows[3]["u"] == ""
    assert float(rows[2]["error"]) == pytest.approx(res.records[1].error)
    j = json.loads(write_json(res, tmp_path / "s.json").read_text())
    assert j["metrics"]["fallbacks"] == 1 and j["fallback_steps"] == [1] and j["settings"] == {"note": "x"}
    assert j["controller"] == "deadbeat" and j["builds"] == 1


def test_plots(tmp_path):
    from mmps.mpc.plots import plot_gg, plot_kamm, plot_time

    ref = np.array([1.0, 2.0, 0.5, -1.0])
    res = closed_loop(scalar_problem(ref), Deadbeat(2, fail={1}), linear_plant(), steps=3)
    for p in (plot_time(res, tmp_path / "t.png"), plot_gg({"a": ([0, 1], [1, 0])}, 9.8, tmp_path / "gg.png"),
              plot_kamm({"front": ([0, -1e3], [2e3, 0], 8e3)}, tmp_path / "k.png")):
        assert p.stat().st_size > 1000 and p.read_bytes()[:4] == b"\x89PNG"
