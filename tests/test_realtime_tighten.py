"""Per-step bound propagation (mmps.encode.tighten): every reachable state stays in its box, the
pairwise M values are valid and never above the paper's, dominated modes are never active, and the
tightened MILP has the same optimum as the declared-box one."""

import numpy as np
import pytest

from mmps.encode.bigm import big_m
from mmps.encode.tighten import Propagator, big_m_pairwise, dominated_modes, function_range, reachable_boxes
from mmps.mpc.hybrid import HybridController
from mmps.mpc.synthetic import synthetic_problem


def _model(seed, modes=(3, 2)):
    p = synthetic_problem(modes=modes, constraint_modes=(2, 2), seed=seed)
    fs = [p.hybrid_models["SYN"].outputs[s] for s in p.state_names]
    return p, fs, [np.arange(p.space.n)] * len(fs)


@pytest.mark.parametrize("method", ["interval", "lp"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_sampled_rollouts_stay_inside_the_propagated_boxes(seed, method):
    p, fs, idx = _model(seed)
    nx = len(p.states)
    lo, hi = p.lo, p.hi
    rng = np.random.default_rng(seed)
    x0 = rng.uniform(lo[:nx], hi[:nx]) * 0.5
    Np = 6
    Xlo, Xhi = reachable_boxes(fs, idx, x0, lo[nx:], hi[nx:], lo[:nx], hi[:nx], Np, method)
    assert np.all(Xlo <= Xhi)
    N = 400
    X = np.tile(x0, (N, 1))
    alive = np.ones(N, bool)
    inside = 0
    for k in range(Np):
        U = rng.uniform(lo[nx:], hi[nx:], (N, len(p.inputs)))
        U[: N // 4] = np.where(rng.random((N // 4, len(p.inputs))) < 0.5, lo[nx:], hi[nx:])  # box corners too
        Z = np.hstack([X, U])
        X = np.column_stack([f.evaluate(Z) for f in fs])
        alive &= np.all((lo[:nx] <= X) & (hi[:nx] >= X), axis=1)  # the MPC keeps x in its declared box
        ok = np.all((Xlo[k + 1] - 1e-9 <= X) & (Xhi[k + 1] + 1e-9 >= X), axis=1)
        assert ok[alive].all(), f"step {k + 1}: {np.sum(~ok & alive)} reachable states outside the box"
        inside += alive.sum()
    assert inside > N  # the check was not vacuous


def test_interval_and_lp_ranges_enclose_samples_and_lp_is_tighter():
    p, fs, _ = _model(3)
    rng = np.random.default_rng(0)
    for _ in range(5):
        lo = rng.uniform(-3, 0, p.space.n)
        hi = lo + rng.uniform(0.1, 3, p.space.n)
        Z = rng.uniform(lo, hi, (2000, p.space.n))
        for f in fs:
            v = f.evaluate(Z)
            a, b = function_range(f, lo, hi)
            c, d = function_range(f, lo, hi, "lp")
            assert a - 1e-9 <= v.min() and v.max() <= b + 1e-9
            assert c - 1e-7 <= v.min() and v.max() <= d + 1e-7
            assert a - 1e-9 <= c and d <= b + 1e-9
            plain = f.bounds(lo, hi)
            assert plain[0] - 1e-9 <= a and b <= plain[1] + 1e-9


def test_vectorized_propagator_matches_scalar_ranges():
    p, fs, idx = _model(4)
    prop = Propagator(fs, idx, p.space.n)
    rng = np.random.default_rng(1)
    lo = rng.uniform(-3, 0, p.space.n)
    hi = lo + rng.uniform(0, 3, p.space.n)
    lb, ub = prop.ranges(lo, hi)
    ref = np.array([function_range(f, lo, hi) for f in fs])
    np.testing.assert_allclose(lb, ref[:, 0], atol=1e-12)
    np.testing.assert_allclose(ub, ref[:, 1], atol=1e-12)


def test_pairwise_big_m_is_valid_and_never_above_the_paper_value():
    p, fs, _ = _model(5, modes=(4, 3))
    rng = np.random.default_rng(2)
    lo = rng.uniform(-3, 0, p.space.n)
    hi = lo + rng.uniform(0.1, 3, p.space.n)
    Z = rng.uniform(lo, hi, (3000, p.space.n))
    for f in fs:
        for ms in (f.plus, f.minus):
            M = big_m_pairwise(ms, lo, hi)
            paper, _, _ = big_m(ms, lo, hi, "t")
            assert np.all(paper + 1e-9 >= M)
            gap = ms.max(Z)[:, None] - ms.values(Z)  # y - phi_i at the samples
            assert np.all(gap <= M[None] + 1e-9)


def test_dominated_modes_are_never_active():
    p, fs, _ = _model(6, modes=(4, 3))
    rng = np.random.default_rng(3)
    found = 0
    for _ in range(20):
        c = rng.uniform(-3, 3, p.space.n)
        lo, hi = c - 0.3, c + 0.3
        Z = rng.uniform(lo, hi, (500, p.space.n))
        for f in fs:
            for ms in (f.plus, f.minus):
                dom = dominated_modes(ms, lo, hi)
                assert not dom.all()
                active = np.unique(ms.active(Z))
                assert not dom[active].any()
                found += int(dom.sum())
    assert found > 0  # small boxes do fix modes


@pytest.mark.parametrize("seed", [0, 2])
def test_tightened_milp_has_the_declared_box_optimum(seed):
    p = synthetic_problem(modes=(3, 2), constraint_modes=(2, 2), seed=seed)
    spec = p.controllers["SYN"]
    ref = p.mpc.reference
    x0 = p.mpc.initial_state
    objs = []
    for tighten in ("none", "interval"):
        c = HybridController(p, spec, 3, time_limit=30.0, mip_gap=1e-9, tighten=tighten, incumbent="none")
        r = c.step(0, x0, ref.window(0, 3))
        assert r.status == "optimal"
        objs.append(r.objective)
        if tighten == "interval":
            assert c.tightener.stats["m_ratio"] < 1.0
    assert objs[0] == pytest.approx(objs[1], rel=1e-6, abs=1e-7)


def _vehicle(controller="T-BMP"):
    from pathlib import Path

    from mmps.bench.runner import maneuver_reference, problem_and_system

    spec = str(Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml")
    problem, _ = problem_and_system(spec)
    return problem, problem.controllers[controller], maneuver_reference(spec, 2)


def test_constraint_range_encloses_sampled_values():
    from mmps.encode.tighten import _ConstraintSides

    p = synthetic_problem(modes=(2, 2), constraint_modes=(3, 2), seed=4)
    c = HybridController(p, p.controllers["SYN"], 3, incumbent="none")
    sides = c.tightener.sides[0]
    assert isinstance(sides, _ConstraintSides)
    g = p.hybrid_constraints["region"].function
    rng = np.random.default_rng(1)
    n = sides.z_index.size
    for _ in range(20):
        lo = rng.uniform(-2, 0, (3, n))
        hi = lo + rng.uniform(0.01, 2, (3, n))
        lb, ub = function_range(sides.function, lo, hi)  # the reference the stacked sides equal (test_tighten_exact)
        for k in range(3):
            v = g.evaluate(rng.uniform(lo[k], hi[k], (500, n)))
            assert lb[k] - 1e-9 <= v.min() and v.max() <= ub[k] + 1e-9


def test_implied_sides_are_dropped_without_changing_the_optimum():
    """The vehicle's BMP constraint 0 <= max(P+) <= 1: its lower side holds over every reachable box,
    so its P+ binaries select nothing; the optimum with and without the relaxation is the same (to
    HiGHS's absolute gap, 1e-6), and the relaxed plan satisfies the true constraint."""
    problem, spec, ref = _vehicle()
    g = problem.hybrid_constraints["BMP"]
    Np = 5
    on = HybridController(problem, spec, Np, time_limit=60.0, mip_gap=1e-9)
    off = HybridController(problem, spec, Np, time_limit=60.0, mip_gap=1e-9, relax_sides=False)
    for k in (0, 12, 25):
        x0 = ref.states[k]
        a, b = on.step(k, x0, ref.window(k, Np)), off.step(k, x0, ref.window(k, Np))
        assert a.status == b.status == "optimal"
        assert a.objective == pytest.approx(b.objective, rel=1e-6, abs=2e-6)
        assert a.info["relaxed_sides"] == Np and b.info["relaxed_sides"] == 0
        v, mpc = on.last_vector, on.mpc
        for j in range(Np):
            enc = mpc.encodings[j]["g[BMP]"]
            z = np.concatenate([v[mpc.x_cols[j]], v[mpc.u_cols[j]]])[np.asarray(enc.z_index)][None]
            assert g.lo - 1e-7 <= g.function.evaluate(z)[0] <= g.hi + 1e-7
            # the mode reported for the freed side is the true maximum at the plan's z(k)
            assert enc.plus.active(v) == int(g.function.plus.active(z)[0])


@pytest.mark.parametrize("seed", [0, 3])
def test_cutoff_boxes_contain_every_plan_at_least_as_good(seed):
    """Plans from fixed-mode LPs (the optimum's modes with one or two switched): every one with
    objective <= the cutoff lies in the cutoff-tightened boxes, and the optimum with the cutoff
    tightening is the optimum without."""
    p = synthetic_problem(modes=(2, 2), constraint_modes=(2, 2), seed=seed)
    spec, ref, x0 = p.controllers["SYN"], p.mpc.reference, p.mpc.initial_state
    Np = 4
    c = HybridController(p, spec, Np, time_limit=30.0, mip_gap=1e-9, cutoff=False)
    r = c.step(0, x0, ref.window(0, Np))
    assert r.status == "optimal"
    c.tightener.update(x0)
    c.search.new_step()
    v_opt = c.last_vector
    candidates = list(c.search.single_switches(v_opt, 200))
    for k in range(Np):
        candidates += list(c.search.step_choices(v_opt, k))
    plans = [v for v in (c.search.solve_fixed_lp(b)[0] for b in candidates) if v is not None]
    assert len(plans) >= 10
    J = np.array([c.model.objective(v) for v in plans])
    cutoff = float(np.median(J))
    c.tightener.boxes(x0, cutoff)
    lo, hi = c.tightener.X_lo, c.tightener.X_hi
    inside = 0
    for v, j in zip(plans, J, strict=True):
        if j <= cutoff:
            X = c.mpc.states_of(v)
            assert np.all(lo - 1e-7 <= X) and np.all(hi + 1e-7 >= X)
            inside += 1
    assert inside >= 5
    on = HybridController(p, spec, Np, time_limit=30.0, mip_gap=1e-9)
    r2 = on.step(0, x0, ref.window(0, Np))
    assert r2.status == "optimal" and r2.objective == pytest.approx(r.objective, rel=1e-6, abs=1e-7)
    assert on.tightener.objective_boxes(r2.objective) is not None


def test_single_mode_maxes_get_m_zero_and_the_m_sum_is_the_solved_models():
    """A max with one mode needs no M over any box; the tightener's M sum is what the model holds."""
    p = synthetic_problem(modes=(1, 2), constraint_modes=(2, 1), seed=2, steps=4)
    ctrl = HybridController(p, p.controllers["SYN"], 4)
    stats = ctrl.tightener.update(p.mpc.initial_state)
    singles = [g for g in ctrl.tightener.groups if g.modes.count == 1]
    assert singles and all(np.all(e.M == 0) for g in singles for e in g.maxes)
    assert stats["m_ratio"] * ctrl.tightener.declared_m == pytest.approx(float(np.sum(ctrl.mpc.big_m_values())))


def _rate_bounded(seed: int, du: float):
    """The synthetic problem with the input-rate bound ``|u(k) - u(k-1)| <= du`` (per input, hard)."""
    from dataclasses import replace

    p = synthetic_problem(modes=(3, 2), constraint_modes=(2, 2), seed=seed)
    return replace(p, mpc=replace(p.mpc, du_max=np.full(len(p.inputs), du)))


@pytest.mark.parametrize("seed", [0, 1])
def test_rate_bounded_inputs_and_rollouts_stay_inside_their_boxes(seed):
    """With a hard rate bound and a known ``u(-1)`` the input boxes are ``u(-1) -/+ (k + 1) du`` within the
    declared box; every rate-respecting input sequence and its rollout stays inside the boxes the tightener
    propagates from them, which are narrower than the declared-input ones."""
    from mmps.mpc.plant import HybridPlant

    p = _rate_bounded(seed, 0.1)
    nx, Np = len(p.states), 5
    c = HybridController(p, p.controllers["SYN"], Np, time_limit=30.0)
    lo, hi = p.lo, p.hi
    rng = np.random.default_rng(seed)
    x0, u_prev = 0.5 * rng.uniform(lo[:nx], hi[:nx]), rng.uniform(lo[nx:], hi[nx:])
    c.mpc.set_previous_input(None)
    c.tightener.boxes(x0)
    wide = c.tightener.X_hi - c.tightener.X_lo
    c.mpc.set_previous_input(u_prev)
    U_lo, U_hi = c.mpc.input_boxes()
    c.tightener.boxes(x0)
    Xlo, Xhi = c.tightener.X_lo, c.tightener.X_hi
    assert np.all(Xhi - Xlo <= wide + 1e-12) and np.any(Xhi - Xlo < wide - 1e-6)
    plant = HybridPlant(p, p.hybrid_models["SYN"], [])
    inside = 0
    for _ in range(300):
        x, u = x0.copy(), u_prev.copy()
        for k in range(Np):
            step = rng.choice([-0.1, 0.1], len(u)) if rng.random() < 0.3 else rng.uniform(-0.1, 0.1, len(u))
            u = np.clip(u + step, lo[nx:], hi[nx:])  # within the rate of u(k-1), which is in the box
            assert np.all(u >= U_lo[k] - 1e-12) and np.all(u <= U_hi[k] + 1e-12)
            x = plant.step(k, x, u)
            if np.any(x < lo[:nx]) or np.any(x > hi[:nx]):
                break  # left the declared box: no plan goes there
            assert np.all(x >= Xlo[k + 1] - 1e-9) and np.all(x <= Xhi[k + 1] + 1e-9)
            inside += 1
    assert inside > 300


@pytest.mark.parametrize("seed, du", [(0, 0.5), (2, 0.05)])
def test_the_rate_reach_keeps_the_declared_box_optimum(seed, du):
    """The MILP tightened with the rate reach of ``u(-1)`` has the optimum of the untightened one, at a ``u(-1)``
    inside the box and one on its corner, and its big-M sum is below the declared-input tightening's
    (``rate_reach=False``, the ablation)."""
    from mmps.mpc.controller import Plan

    p = _rate_bounded(seed, du)
    ref, x0 = p.mpc.reference, p.mpc.initial_state
    nu, Np = len(p.inputs), 3
    for u_prev in (0.5 * (p.lo[-nu:] + p.hi[-nu:]), p.hi[-nu:].copy()):
        objs, ratios = [], []
        for tighten, reach in (("none", True), ("interval", True), ("interval", False)):
            c = HybridController(p, p.controllers["SYN"], Np, time_limit=30.0, mip_gap=1e-9, tighten=tighten,
                                 incumbent="none", rate_reach=reach)
            c.previous = Plan(np.tile(u_prev, (Np, 1)), np.zeros((Np + 1, len(p.states))))
            r = c.step(0, x0, ref.window(0, Np))
            assert r.status == "optimal"
            objs.append(r.objective)
            ratios.append(c.tightener.stats["m_ratio"] if c.tightener is not None else 1.0)
        assert objs[0] == pytest.approx(objs[1], rel=1e-6, abs=1e-7) and objs[0] == pytest.approx(objs[2], rel=1e-6,
                                                                                                   abs=1e-7)
        assert ratios[1] < ratios[2]


def test_the_rate_reach_keeps_every_step_optimum_of_a_vehicle_loop():
    """T-BMP with the steering rate bound on maneuver 2: with and without the rate reach every step proves the same
    optimal objective, so the loops agree."""
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller, make_plant
    from mmps.spec.terms import with_mpc_terms

    problem, _, ref = _vehicle()
    problem = with_mpc_terms(problem, rate_bounds="delta=0.05")
    runs = []
    for reach in (True, False):
        ctrl = make_controller(problem, "T-BMP", 5, rate_reach=reach)
        runs.append(closed_loop(problem, ctrl, make_plant(problem), ref, 6, x0=ref.states[0]))
    for a, b in zip(*(r.records for r in runs), strict=True):
        assert a.result.status == b.result.status == "optimal"
        assert a.result.objective == pytest.approx(b.result.objective, rel=1e-7, abs=1e-9)
    assert runs[0].metrics["error_mean"] == pytest.approx(runs[1].metrics["error_mean"], abs=1e-6)


def test_a_previous_input_out_of_reach_keeps_the_declared_input_box():
    """``u(-1)`` farther than ``du_max`` outside the input box admits no plan: the boxes stay the declared ones
    (never empty), and the solver reports the MILP infeasible."""
    from mmps.mpc.controller import Plan

    p = _rate_bounded(0, 0.05)
    nx, Np = len(p.states), 3
    c = HybridController(p, p.controllers["SYN"], Np, time_limit=30.0)
    far = p.hi[nx:] + 1.0
    c.mpc.set_previous_input(far)
    U_lo, U_hi = c.mpc.input_boxes()
    assert np.array_equal(U_lo, np.tile(p.lo[nx:], (Np, 1))) and np.array_equal(U_hi, np.tile(p.hi[nx:], (Np, 1)))
    c.previous = Plan(np.tile(far, (Np, 1)), np.zeros((Np + 1, nx)))
    r = c.step(0, p.mpc.initial_state, p.mpc.reference.window(0, Np))
    assert r.status == "infeasible"
