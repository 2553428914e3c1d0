"""NL baselines as an engineer builds them: the split friction ratios, warm multipliers, the jit cache, RTI."""

from __future__ import annotations

import shutil
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from mmps.encode.nlp import build_nlp, shift_blocks
from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.solvers.ipopt import NlpSolver

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "specs" / "vehicle.yaml"


@pytest.fixture(scope="module")
def vehicle():
    from mmps.bench.runner import maneuver_reference, problem_and_system

    problem, system = problem_and_system(str(SPEC))
    return problem, system, maneuver_reference(str(SPEC), 2)


def test_split_ratios_have_the_feasible_set_of_the_max_form(vehicle):
    """{g_g, kamm_front, kamm_rear, G} within bounds <=> every options.bounds ratio <= 1, wherever mu > 0
    (sampled; G's eps_G moves its boundary by 1e-6, so points that close to it are left out)."""
    problem, system, _ = vehicle
    bounds = problem.controllers["NL-1"].options["bounds"]
    rng = np.random.default_rng(7)
    n = 20000
    X = np.column_stack([rng.uniform(5, 40, n), rng.uniform(-6, 6, n), rng.uniform(-0.6, 0.6, n)])
    U = np.column_stack([rng.uniform(-5000, 0, n), rng.uniform(-5000, 5000, n), rng.uniform(-0.4, 0.4, n)])
    g = system.constraints_np(X, U)
    max_form = np.all((g >= system.constraint_lo) & (g <= system.constraint_hi), axis=1)
    q = system.eval_np(list(bounds), X, U)
    split = np.all(q <= np.array(list(bounds.values()), float), axis=1)
    mu = system.eval_np(["mu_f", "mu_r"], X, U)
    near = np.abs(q.max(axis=1) - 1) < 1e-5
    keep = np.all(mu > 0, axis=1) & ~near
    assert 0.1 < split[keep].mean() < 0.9  # both sides of the boundary are sampled
    np.testing.assert_array_equal(max_form[keep], split[keep])


def _iterations(problem, ref, **kw):
    ctrl = make_controller(problem, "NL-1", 10, jit=False, **kw)
    res = closed_loop(problem, ctrl, make_plant(problem), ref, 6, x0=ref.states[0])
    assert res.metrics["fallbacks"] == 0
    return [r.result.info["iterations"] for r in res.records]


def test_warm_multipliers_lower_the_iteration_count(vehicle):
    problem, _, ref = vehicle
    warm = _iterations(problem, ref)
    primal_only = _iterations(problem, ref, warm_multipliers=False)
    assert warm[0] == primal_only[0]  # the same cold first step
    assert sum(warm[1:]) < sum(primal_only[1:])


def test_shifted_multipliers_move_each_step_block_one_step_earlier():
    v = np.arange(10.0)
    blocks = [np.arange(6).reshape(3, 2)]
    np.testing.assert_array_equal(shift_blocks(v, blocks), [2, 3, 4, 5, 4, 5, 6, 7, 8, 9])


def _tiny():
    x, u = ca.SX.sym("x", 1), ca.SX.sym("u", 1)
    F = ca.Function("F", [x, u], [x + 0.1 * ca.sin(x) + u])
    return build_nlp(F, None, 4, x_bounds=(-5, 5), u_bounds=(-1, 1), theta_x=[1], theta_u=[0], name="tiny")


@pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None, reason="no C compiler")
def test_jit_is_compiled_once_into_the_cache_and_solves_as_plain(tmp_path, monkeypatch):
    monkeypatch.setenv("MMPS_CACHE_DIR", str(tmp_path))
    nlp = _tiny()
    xref = np.full((4, 1), 2.0)
    plain = NlpSolver(nlp, jit=False).solve([0.0], xref)
    first = NlpSolver(nlp, jit=True)
    libs = list((tmp_path / "jit").glob("*.so"))
    assert first.jit and len(libs) == 1
    stamp = libs[0].stat().st_mtime_ns
    again = NlpSolver(_tiny(), jit=True)  # the same NLP built again: the same library, not rebuilt
    assert list((tmp_path / "jit").glob("*.so")) == libs and libs[0].stat().st_mtime_ns == stamp
    for solver in (first, again):
        sol = solver.solve([0.0], xref)
        assert sol.status == plain.status == "locally_optimal"
        np.testing.assert_allclose(sol.x, plain.x, atol=1e-7)


def test_rti_takes_one_sqp_step_per_control_step_and_tracks_like_nl1(vehicle):
    problem, _, ref = vehicle
    runs = {name: closed_loop(problem, make_controller(problem, name, 10, jit=False), make_plant(problem), ref, 10,
                              x0=ref.states[0]) for name in ("NL-1", "NL-RTI")}
    steps = [r.result.info["starts"][0] for r in runs["NL-RTI"].records]
    assert steps[0]["method"] == "ipopt" and all(s["method"] == "rti" and s["iterations"] <= 1 for s in steps[1:])
    assert runs["NL-RTI"].metrics["fallbacks"] == 0
    assert runs["NL-RTI"].metrics["error_mean"] <= 2 * runs["NL-1"].metrics["error_mean"] + 0.05


@pytest.mark.parametrize("options, match", [
    ("{bounds: {qq: 1}}", r"controllers.A.options.bounds.qq: unknown quantity 'qq'; did you mean 'q'"),
    ("{method: sqp}", r"controllers.A.options.method: expected one of ipopt, rti"),
    ("{tol: 1}", r"controllers.A.options.tol: unknown key 'tol' \(allowed here: method, bounds\)"),
])
def test_nl_options_in_a_spec_are_checked(write, options, match):
    from mmps.errors import SpecError
    from mmps.spec import load

    head = ("mmps: 1\nname: t\nstates:\n  x: {bounds: [-2, 2]}\ninputs:\n  u: {bounds: [-1, 1]}\n"
            "definitions:\n  q: \"x**2\"\nmodel: {kind: discrete, equations: {x: \"x + u\"}}\n")
    path = write("s.yaml", head + "controllers:\n  A: {model: nonlinear, constraints: [nonlinear], target: nlp, "
                 f"options: {options}}}\n")
    with pytest.raises(SpecError, match=match):
        load(path)


def test_rollout_box_starts_meet_the_dynamics_and_hold_a_box_input():
    nlp = _tiny()
    x0, xref = np.array([0.5]), np.full((4, 1), 2.0)
    p = nlp.parameters(x0, xref)
    for kind, u in (("lower", -1.0), ("upper", 1.0), ("center", 0.0), ("random", None)):
        w = nlp.rollout_guess(kind, x0, xref, np.random.default_rng(3))
        U = nlp.inputs_of(w)
        assert np.all(U[0] == U) and (u is None or U[0, 0] == u) and -1 <= U[0, 0] <= 1
        g = np.asarray(nlp.g_fun(w, p), float).reshape(-1)
        dyn = g[nlp.g_blocks[0].ravel()]  # x(k+1) - F(x(k), u(k)): zero where the state box does not clip
        X = nlp.states_of(w)[:, 0]
        assert np.all(np.abs(dyn[np.abs(X) < 5]) < 1e-12)
        assert nlp.violation(g) < 1e-12 or np.any(np.abs(X) >= 5)
    vertex = nlp.initial_guess("upper", xref)
    assert nlp.violation(np.asarray(nlp.g_fun(vertex, p), float)) > 1  # the vertex start is far from feasible


def test_hard_bounds_over_a_soft_constraint_are_refused_by_name(write):
    from mmps.errors import MmpsError
    from mmps.spec import load

    path = write("s.yaml", "mmps: 1\nname: t\nstates:\n  x: {bounds: [-2, 2]}\ninputs:\n  u: {bounds: [-1, 1]}\n"
                 "definitions:\n  q: \"x**2\"\nmodel: {kind: discrete, equations: {x: \"x + u\"}}\n"
                 "constraints:\n  c: {expr: \"x**2\", hi: 1, soft: 5}\n"
                 "controllers:\n  A: {model: nonlinear, constraints: [nonlinear], target: nlp, "
                 "options: {bounds: {q: 1}}}\n  B: {model: nonlinear, constraints: [nonlinear], target: nlp}\n"
                 "mpc: {horizon: 3, weights: {states: {x: 1}}, reference: {x: 0}, steps: 2}\n")
    problem = load(path)
    with pytest.raises(MmpsError, match=r"controller 'A': options.bounds are hard, but constraints.c.soft"):
        make_controller(problem, "A", 3, jit=False)
    assert make_controller(problem, "B", 3, jit=False).nlp.sg_idx.shape == (3, 1)  # the soft penalty's slack
