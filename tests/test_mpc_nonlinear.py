"""NL-1 / NL-5 (CasADi + IPOPT multiple shooting) on the scalar example."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mmps.mpc import Plan, closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.spec import load
from mmps.spec.problem import Reference

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


@pytest.fixture(scope="module")
def scalar():
    return load(EXAMPLES / "scalar.yaml")


def test_nl1_matches_the_milp_closed_loop(scalar):
    """The scalar example's model is MMPS, so the NLP and the exact MILP have the same optimum."""
    nl = closed_loop(scalar, make_controller(scalar, "NL-1"), make_plant(scalar))
    milp = closed_loop(scalar, make_controller(scalar, "exact-diamond"), make_plant(scalar))
    assert nl.builds == 1 and nl.metrics["fallbacks"] == 0
    assert np.allclose(nl.states, milp.states, atol=1e-4)


def test_nl5_never_worse_than_nl1_on_the_same_step(scalar):
    # a wall-time limit per solve keeps the (nonsmooth) hard cases bounded; it must leave room: at 0.1 s
    # the same 658-iteration solve finished for NL-1 and timed out as NL-5's first start in a slow moment
    nl1 = make_controller(scalar, "NL-1", 4, time_limit=2.0)
    nl5 = make_controller(scalar, "NL-1", 4, starts=5, time_limit=2.0)
    assert nl5.starts == 5
    rng = np.random.default_rng(3)
    for k in range(6):
        x0 = rng.uniform(-2.5, 2.5, 1)
        ref = rng.uniform(-3, 3, (4, 1))
        prev_u = rng.uniform(-1, 1, (4, 1))
        for c in (nl1, nl5):  # the same previous plan for both
            c.previous = Plan(prev_u, np.tile(x0, (4, 1)))
            c.last_w = c.nlp.guess(np.tile(x0, (4, 1)), prev_u, ref)
        r1, r5 = nl1.step(k, x0, ref), nl5.step(k, x0, ref)
        assert [s["start"] for s in r5.info["starts"]] == ["shifted", "random", "lower", "upper", "center"]
        if not r1.fallback:
            assert not r5.fallback
            assert r5.objective <= r1.objective + 1e-9
        # NL-5's first start is NL-1's: the same solve
        assert r5.info["starts"][0]["objective"] == pytest.approx(r1.info["starts"][0]["objective"], nan_ok=True)


def test_tiny_time_limit_falls_back(scalar):
    ctrl = make_controller(scalar, "NL-1", 6, time_limit=1e-9)
    res = closed_loop(scalar, ctrl, make_plant(scalar), steps=4)
    assert res.metrics["fallbacks"] >= 1 and len(res.records) == 4
    assert all(r.result.status.startswith("time_limit") for r in res.records if r.result.fallback)


def test_perfect_model_tracks_its_own_trajectory(scalar):
    import dataclasses

    problem = dataclasses.replace(scalar, mpc=dataclasses.replace(scalar.mpc, theta_u=np.zeros(1)))
    plant = make_plant(problem)
    x, xs = np.array([2.0]), [np.array([2.0])]
    for u in -0.3 + 0.5 * np.sin(np.arange(12)):
        x = plant.step(0, x, np.array([u]))
        xs.append(x)
    ref = Reference(times=np.arange(13.0), states=np.array(xs))
    assert np.all(np.abs(ref.states) < 4.5)  # inside the state box: a feasible reference
    res = closed_loop(problem, make_controller(problem, "NL-1", 3), plant, ref, 9, x0=ref.states[0])
    assert res.metrics["error_max"] < 1e-3 and res.metrics["fallbacks"] == 0
