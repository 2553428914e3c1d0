"""The mode branch and bound (mmps.solvers.modebb) returns the optimum of brute-force mode enumeration
and of HiGHS on random MMPS-MPC problems (feasible and infeasible) and on recorded vehicle states,
says 'optimal' only when the bound meets the incumbent, and its warm start never changes the optimum."""

import itertools

import numpy as np
import pytest
from conftest import TIGHT, fixed_lp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mmps.encode.mpc import build_mpc
from mmps.encode.synthetic import random_mmps_constraint, random_model, variables
from mmps.errors import SolverError
from mmps.expr import Space
from mmps.solvers.base import SolveOptions
from mmps.solvers.modebb import ModeBB, ModeBBOptions, mode_groups, one_hot_groups, solve

REL = 1e-9


def _small(seed: int, nx: int, modes, cmodes, horizon: int, squeeze: bool):
    """A random MMPS-MPC problem (its frozen model); ``squeeze``: the last state pinned to a narrow
    random interval (often infeasible)."""
    rng = np.random.default_rng(seed)
    states, inputs = variables(nx, 1)
    space = Space.of([v.name for v in states + inputs])
    model = random_model(space, nx, modes, rng)
    cons = [random_mmps_constraint(space, cmodes, rng)] if cmodes else []
    mpc = build_mpc(states, inputs, model, cons, horizon, x0=rng.uniform(-2, 2, nx),
                    xref=rng.uniform(-3, 3, (horizon, nx)))
    a = mpc.model
    if squeeze:
        c = rng.uniform(-4, 4, nx)
        a.lb[mpc.x_cols[horizon]] = c
        a.ub[mpc.x_cols[horizon]] = c + 0.02
    return mpc, a, mode_groups(mpc)


def _brute_force(a, groups):
    """Every combination of the groups' allowed modes, each an LP on a fresh HiGHS object."""
    cols = np.concatenate(groups)
    choices = [[j for j in range(g.size) if a.ub[g[j]] > 0.5] for g in groups]
    best, best_x = np.inf, None
    for combo in itertools.product(*choices):
        vals = np.concatenate([(np.arange(g.size) == j).astype(float) for g, j in zip(groups, combo, strict=True)])
        x = fixed_lp(a, cols, vals)
        if x is not None and a.objective(x) < best:
            best, best_x = a.objective(x), x
    return best, best_x


def _highs_milp(a):
    """HiGHS's MILP (gaps 0), its objective replaced by the exact LP of its rounded binaries: what its
    mode choice is worth. (With ``mip_feasibility_tolerance`` 1e-9 HiGHS 1.16 returned, on R-BMP
    maneuver 2 step 12, Np = 3, 'optimal' 0.0697564 for binaries whose LP is worth 0.0697471.)"""
    from mmps.solvers.highs import lp_of, new_highs, solve_loaded, with_true_objective

    h = new_highs(SolveOptions(threads=1, mip_gap=0.0, highs_options={"mip_abs_gap": 0.0, **TIGHT}))
    h.passModel(lp_of(a))
    sol = with_true_objective(solve_loaded(h, True), a.objective)
    if sol.x is not None:
        idx = np.asarray(a.integer)
        x = fixed_lp(a, idx, np.round(sol.x[idx]))
        assert x is not None
        sol.objective = a.objective(x)
    return sol


def _modebb(a, groups, options):
    return ModeBB(a, groups).solve(None, options)


def _close(x, y) -> bool:
    return abs(x - y) <= REL * max(1.0, abs(y))


def _same_optimum(a, groups, sol, other) -> None:
    """Two answers agree: their modes' exact LPs are worth the same and each point's value is that
    within the node LPs' tolerance (a point may sit ~1e-9 off a row, and as much below)."""
    cols = np.concatenate(groups)
    worth = [a.objective(fixed_lp(a, cols, np.round(s.x[cols]))) for s in (sol, other)]
    assert _close(worth[0], worth[1]), worth
    for s, w in zip((sol, other), worth, strict=True):
        assert abs(s.objective - w) <= REL * max(1.0, abs(w)) + 10 * a.violation(s.x), (s.objective, w)


def _combos(groups) -> int:
    return int(np.prod([g.size for g in groups]))


problems = st.tuples(st.integers(0, 10_000), st.sampled_from([1, 2]), st.sampled_from([(2, 1), (2, 2), (3, 1)]),
                     st.sampled_from([None, (2, 1)]), st.sampled_from([1, 2, 3]), st.booleans())


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(problems, st.sampled_from([{}, {"branching": "order", "dual_bounds": False},
                                  {"reduced_cost_fixing": False, "root_basis": False, "parent_basis": False},
                                  {"reduce": False}, {"branching": "fractional"}, {"split": False, "complement": False},
                                  {"parent_basis": False, "node_limit": 10**6}]))
def test_optimum_is_the_brute_force_and_highs_optimum(case, levers):
    seed, nx, modes, cmodes, horizon, squeeze = case
    mpc, a, groups = _small(seed, nx, modes, cmodes, horizon, squeeze)
    if _combos(groups) > 64:
        horizon = 1
        mpc, a, groups = _small(seed, nx, modes, cmodes, horizon, squeeze)
    sol = _modebb(a, groups, ModeBBOptions(time_limit=60.0, **levers))
    best, _ = _brute_force(a, groups)
    ref = _highs_milp(a)
    if not np.isfinite(best):
        assert sol.status == "infeasible" and ref.status == "infeasible"
        return
    assert sol.status == "optimal" and ref.status == "optimal"
    x = sol.x
    cols = np.concatenate(groups)
    # its modes are worth the optimum (their exact LP, the standard HiGHS is held to below); its own
    # point may sit on the node LPs' 1e-9 tolerance (with row propagation, 1.5e-9 off a row and as
    # much below the optimum: seed 4160 with HiGHS 1.16.1), so its value is held to that
    exact = fixed_lp(a, cols, np.round(x[cols]))
    assert exact is not None and _close(a.objective(exact), best), (a.objective(exact), best)
    assert abs(sol.objective - best) <= REL * max(1.0, abs(best)) + 10 * a.violation(x), (sol.objective, best)
    assert _close(ref.objective, best), (ref.objective, best)
    assert a.violation(x) <= 1e-7
    assert np.array_equal(x[cols], np.round(x[cols]))  # exactly integral
    assert sol.objective == pytest.approx(a.objective(x), abs=1e-12)


@settings(max_examples=40, deadline=None)
@given(problems, st.integers(0, 2**31 - 1), st.sampled_from(["combination", "garbage", "optimum"]))
def test_warm_start_never_changes_the_optimum(case, start_seed, kind):
    seed, nx, modes, cmodes, horizon, squeeze = case
    mpc, a, groups = _small(seed, nx, modes, cmodes, min(horizon, 2), squeeze)
    bb = ModeBB(a, groups, shift=len(groups) // mpc.horizon)  # pseudocosts follow the shifted horizon
    cold = bb.solve(None, ModeBBOptions(time_limit=60.0, dual_bounds=start_seed % 2 == 0))
    rng = np.random.default_rng(start_seed)
    cols = np.concatenate(groups)
    if kind == "garbage":
        start = rng.uniform(-5, 5, a.num_cols)
    elif kind == "optimum" and cold.x is not None:
        start = cold.x
    else:  # the LP point of a random combination of modes (feasible or not)
        vals = np.concatenate([(np.arange(g.size) == rng.integers(g.size)).astype(float) for g in groups])
        start = fixed_lp(a, cols, vals)
        if start is None:
            start = np.zeros(a.num_cols)
            start[cols] = vals
    warm = bb.solve(start, ModeBBOptions(time_limit=60.0, dual_bounds=start_seed % 2 == 0))
    assert warm.status == cold.status
    if cold.status == "optimal":
        _same_optimum(a, groups, warm, cold)
    # a second problem on the same persistent object (new x0 and reference): same as a fresh object
    mpc.set_initial_state(rng.uniform(-2, 2, nx))  # written into the model in place
    mpc.set_reference(rng.uniform(-3, 3, (mpc.horizon, nx)))
    again = bb.solve(warm.x if warm.x is not None else None, ModeBBOptions(time_limit=60.0))
    fresh = _modebb(a, groups, ModeBBOptions(time_limit=60.0))
    assert again.status == fresh.status
    if fresh.status == "optimal":
        _same_optimum(a, groups, again, fresh)


@settings(max_examples=40, deadline=None)
@given(problems, st.integers(1, 6))
def test_optimal_only_when_the_bound_meets_the_incumbent(case, node_limit):
    seed, nx, modes, cmodes, horizon, squeeze = case
    mpc, a, groups = _small(seed, 1, (2, 2), (2, 1), 2, squeeze)
    best, _ = _brute_force(a, groups)
    sol = _modebb(a, groups, ModeBBOptions(node_limit=node_limit))
    assert sol.status in ("optimal", "infeasible", "time_limit_feasible", "time_limit_infeasible")
    if sol.status == "optimal":
        assert _close(sol.objective, best)
    elif sol.status == "infeasible":
        assert not np.isfinite(best)
    elif sol.status == "time_limit_feasible":
        assert sol.objective >= best - REL * max(1.0, abs(best))
        assert a.violation(sol.x) <= 1e-7
        assert sol.gap >= 0.0
    assert sol.nodes <= node_limit


def test_bad_groups_are_refused_with_a_clear_message():
    mpc, a, groups = _small(0, 2, (2, 2), (2, 1), 2, False)
    with pytest.raises(SolverError, match="more than one mode group"):
        ModeBB(a, groups + [groups[0]])
    with pytest.raises(SolverError, match="in no mode group"):
        ModeBB(a, groups[1:])
    with pytest.raises(SolverError, match="start must be a vector"):
        ModeBB(a, groups).solve(np.zeros(3))


def _vehicle():
    from pathlib import Path

    from mmps.bench.runner import maneuver_reference, problem_and_system

    spec = str(Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml")
    problem, _ = problem_and_system(spec)
    return problem, maneuver_reference(spec, 2)


class _Recorder:
    """A back end that records the model data and start of every step, then solves with HiGHS."""

    def __init__(self):
        from mmps.solvers import highs

        self.highs, self.CAPABILITIES, self.shots = highs, highs.CAPABILITIES, []

    def solve(self, model, options, start):
        self.shots.append(tuple(np.array(getattr(model, k), float).copy() for k in KEYS)
                          + (None if start is None else np.asarray(start[1], float).copy(),))
        return self.highs.solve(model, options, start)


KEYS = ("lb", "ub", "row_lo", "row_hi", "data")


@pytest.mark.parametrize("controller, lags", [("T-BMP", None), ("R-BMP", None),
                                              ("T-BMP", {"Fxf": 0.08})])
def test_recorded_vehicle_states(controller, lags):
    """The tightened per-step MILPs of the fast preset at recorded states of maneuver 2 (Np = 3):
    modebb from the controller's incumbent (persistent, pseudocosts shifted), modebb cold with HiGHS node
    LPs, the back-end entry point, HiGHS and brute force agree; with an actuator lag too."""
    from mmps.mpc.actuators import ActuatorObserver, with_actuators
    from mmps.mpc.hybrid import HybridController

    problem, ref = _vehicle()
    Np = 3
    inner = problem if lags is None else with_actuators(problem, lags)
    hybrid = HybridController(inner, inner.controllers[controller], Np, time_limit=60.0, mip_gap=1e-9,
                              scale=False)  # the recorded data write into the model as built
    ctrl = hybrid if lags is None else ActuatorObserver(hybrid, problem, lags)
    rec = _Recorder()
    hybrid.backend = rec
    groups = mode_groups(hybrid.mpc)
    a = hybrid.model
    assert sorted(map(tuple, one_hot_groups(a))) == sorted(map(tuple, groups))
    bb = ModeBB(a, groups, shift=len(groups) // Np)
    for k in (0, 12, 25, 33):
        ctrl.step(k, ref.states[k], ref.window(k, Np))
        *data, start = rec.shots[-1]
        for key, value in zip(KEYS, data, strict=True):
            getattr(a, key)[:] = value
        warm = bb.solve(start, ModeBBOptions(time_limit=60.0))
        cold = _modebb(a, groups, ModeBBOptions(time_limit=60.0, parent_basis=False, root_basis=False))  # cold
        entry = solve(a, SolveOptions(time_limit=60.0, mip_gap=1e-9), (np.arange(a.num_cols), start))
        best, _ = _brute_force(a, groups)
        ref_milp = _highs_milp(a)
        assert warm.status == cold.status == entry.status == ref_milp.status == "optimal"
        assert _close(warm.objective, cold.objective) and _close(warm.objective, entry.objective)
        assert _close(warm.objective, ref_milp.objective)
        assert _close(warm.objective, best), (k, warm.objective, best)


@settings(max_examples=50, deadline=None)
@given(st.integers(0, 10_000))
def test_a_row_is_left_out_only_when_it_holds_on_the_whole_box(seed):
    """The reduced node LP drops a row only if every corner of the box satisfies it (a row's activity
    range on a box is attained at corners), and keeps every row some corner violates."""
    from types import SimpleNamespace

    import scipy.sparse as sp

    from mmps.solvers.modebb import redundant_rows

    rng = np.random.default_rng(seed)
    m, n = 6, 3
    A = sp.random(m, n, density=0.7, random_state=seed, format="csr", data_rvs=lambda k: rng.uniform(-2, 2, k))
    lo = rng.uniform(-1, 0.5, n)
    hi = np.where(rng.random(n) < 0.2, lo, lo + rng.uniform(0, 1.5, n))  # some columns fixed
    corners = np.array(list(itertools.product(*zip(lo, hi, strict=True))))
    act = corners @ A.toarray().T
    row_lo = np.where(rng.random(m) < 0.3, -np.inf, act.min(axis=0) + rng.uniform(-0.5, 0.3, m))
    row_hi = np.where(rng.random(m) < 0.3, np.inf, act.max(axis=0) + rng.uniform(-0.3, 0.5, m))
    a = SimpleNamespace(data=A.data, indices=A.indices, num_rows=m, row_lo=row_lo, row_hi=row_hi)
    row_of = np.repeat(np.arange(m), np.diff(A.indptr))
    holds = redundant_rows(a, row_of, lo, hi)
    slack = 1e-9
    everywhere = np.all((act >= row_lo - slack) & (act <= row_hi + slack), axis=0)
    somewhere_violated = np.any((act < row_lo - slack) | (act > row_hi + slack), axis=0)
    assert not np.any(holds & somewhere_violated)
    assert np.all(holds[everywhere & np.all((act >= row_lo + slack) & (act <= row_hi - slack), axis=0)])

