"""The horizon MPC problem: binary counts, oracle optima, parameters without rebuild."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from conftest import output_range
from scipy.optimize import linprog

from mmps.encode.mpc import build_mpc, expected_binaries
from mmps.encode.synthetic import random_ellipsoids, random_mmps_constraint, random_model, variables
from mmps.errors import EncodeError
from mmps.expr import Kripfganz, ModeSet, Space
from mmps.solvers import highs, scip
from mmps.spec.problem import MmpsConstraint


def _space(states, inputs):
    return Space.of([v.name for v in states + inputs])


@pytest.mark.parametrize("nx,nu,modes,cons,horizon", [
    (1, 1, (1, 1), [], 1), (2, 1, (2, 3), [(2, 2)], 3), (3, 2, (4, 4), [(3, 1), (2, 2)], 2),
    (2, 2, (3, 1), ["ell3"], 4), (2, 1, (2, 2), [(2, 1), "ell2"], 5),
])
def test_binary_count_equals_the_paper_formula(nx, nu, modes, cons, horizon):
    rng = np.random.default_rng(nx * 10 + horizon)
    S, I = variables(nx, nu)
    sp = _space(S, I)
    hm = random_model(sp, nx, modes, rng)
    constraints = [random_ellipsoids(sp, int(c[3:]), rng, name=f"E{i}") if isinstance(c, str)
                   else random_mmps_constraint(sp, c, rng, name=f"C{i}") for i, c in enumerate(cons)]
    target = "miqcp" if any(isinstance(c, str) for c in cons) else "milp"
    mpc = build_mpc(S, I, hm, constraints, horizon, target=target)
    R = sum(sum(c) for c in cons if not isinstance(c, str))
    ne = sum(int(c[3:]) for c in cons if isinstance(c, str))
    formula = horizon * (R + ne + nx * sum(modes))
    assert mpc.model.num_integers == formula == expected_binaries(hm, constraints, horizon) == mpc.binaries_expected
    assert len(mpc.model.quad_rows) == horizon * ne


def test_ellipsoids_need_the_miqcp_target():
    rng = np.random.default_rng(0)
    S, I = variables(1, 1)
    sp = _space(S, I)
    with pytest.raises(EncodeError, match="use --target miqcp"):
        build_mpc(S, I, random_model(sp, 1, (2, 2), rng), [random_ellipsoids(sp, 2, rng)], 2, target="milp")


def _oracle_min(S, I, hm, con, horizon, x0, xref, tx, tu):
    """Brute force: for every mode choice at every step an LP (no big-M), the best of the feasible ones."""
    nx, nu, Np = len(S), len(I), horizon
    nw = 2 * Np * (nx + nu)  # x(1..Np), u, e_x, e_u
    X = lambda k, s: k * nx + s - nx  # noqa: E731 (x(k), k >= 1)
    U = lambda k, i: Np * nx + k * nu + i  # noqa: E731
    EX = lambda k, s: Np * (nx + nu) + (k - 1) * nx + s  # noqa: E731
    EU = lambda k, i: Np * (2 * nx + nu) + k * nu + i  # noqa: E731

    def z_affine(k):
        Z, c = np.zeros((nx + nu, nw)), np.zeros(nx + nu)
        for s in range(nx):
            if k == 0:
                c[s] = x0[s]
            else:
                Z[s, X(k, s)] = 1.0
        for i in range(nu):
            Z[nx + i, U(k, i)] = 1.0
        return Z, c

    sets = [hm.outputs[v.name].plus for v in S] + [hm.outputs[v.name].minus for v in S]
    if con is not None:
        sets += [con.function.plus, con.function.minus]
    per_step = list(itertools.product(*[range(ms.count) for ms in sets]))
    best = np.inf
    cost = np.zeros(nw)
    for k in range(1, Np + 1):
        for s in range(nx):
            cost[EX(k, s)] = tx[s]
    for k in range(Np):
        for i in range(nu):
            cost[EU(k, i)] = tu[i]
    bounds = ([(v.lo, v.hi) for _ in range(Np) for v in S] + [(v.lo, v.hi) for _ in range(Np) for v in I]
              + [(0, None)] * (Np * (nx + nu)))
    for choice in itertools.product(per_step, repeat=Np):
        A_ub, b_ub, A_eq, b_eq = [], [], [], []
        for k in range(Np):
            Z, c = z_affine(k)
            aff = []
            for ms, i in zip(sets, choice[k], strict=True):
                a, b = ms.A @ Z, ms.A @ c + ms.b  # all modes as affine maps of w
                A_ub.extend(a - a[i])  # phi_l - phi_i <= 0
                b_ub.extend(b[i] - b)
                aff.append((a[i], b[i]))
            for s in range(nx):
                (ap, bp), (am, bm) = aff[s], aff[nx + s]
                row = -(ap - am)
                row[X(k + 1, s)] += 1.0
                A_eq.append(row)
                b_eq.append(bp - bm)
            if con is not None:
                (ap, bp), (am, bm) = aff[2 * nx], aff[2 * nx + 1]
                A_ub += [ap - am, -(ap - am)]
                b_ub += [con.hi - (bp - bm), (bp - bm) - con.lo]
        for k in range(1, Np + 1):
            for s in range(nx):
                r = np.zeros(nw)
                r[X(k, s)], r[EX(k, s)] = 1.0, -1.0
                A_ub.append(r.copy())
                b_ub.append(xref[k - 1, s])
                r[X(k, s)], r[EX(k, s)] = -1.0, -1.0
                A_ub.append(r)
                b_ub.append(-xref[k - 1, s])
        for k in range(Np):
            for i in range(nu):
                r = np.zeros(nw)
                r[U(k, i)], r[EU(k, i)] = 1.0, -1.0
                A_ub.append(r.copy())
                b_ub.append(0.0)
                r[U(k, i)] = -1.0
                A_ub.append(r)
                b_ub.append(0.0)
        res = linprog(cost, A_ub=np.array(A_ub), b_ub=np.array(b_ub), A_eq=np.array(A_eq), b_eq=np.array(b_eq),
                      bounds=bounds, method="highs")
        if res.status == 0:
            best = min(best, res.fun)
    return best


def _constraint(sp, rng):
    plus = ModeSet(sp, rng.normal(0, 0.5, (2, sp.n)), np.array([0.3, 0.1]))
    minus = ModeSet(sp, rng.normal(0, 0.5, (2, sp.n)), np.array([0.0, -0.2]))
    return MmpsConstraint("C", Kripfganz(plus, minus), lo=0.0, hi=0.8)


@pytest.mark.parametrize("seed", range(6))  # the constraint binds at seeds 1 and 5, is infeasible at 0
def test_horizon_2_milp_optimum_equals_brute_force_over_modes(seed):
    rng = np.random.default_rng(seed)
    S, I = variables(1, 1, x_bound=3.0)
    sp = _space(S, I)
    hm = random_model(sp, 1, (2, 2), rng, spread=0.6)
    con = _constraint(sp, rng)
    x0, xref = rng.uniform(-2, 2, 1), rng.uniform(-2, 2, (2, 1))
    tx, tu = np.array([1.0]), np.array([0.2])
    mpc = build_mpc(S, I, hm, [con] if con else [], 2, theta_x=tx, theta_u=tu, x0=x0, xref=xref)
    sol = highs.solve(mpc.model)
    expected = _oracle_min(S, I, hm, con, 2, x0, xref, tx, tu)
    if not np.isfinite(expected):
        assert sol.status == "infeasible"
        return
    assert sol.status == "optimal"
    assert sol.objective == pytest.approx(expected, abs=1e-6)
    # the plan follows the MMPS dynamics exactly
    X, U = mpc.states_of(sol.x), mpc.inputs_of(sol.x)
    for k in range(2):
        z = np.concatenate([X[k], U[k]])[None]
        assert X[k + 1, 0] == pytest.approx(hm.outputs["x1"].evaluate(z)[0], abs=1e-6)


@pytest.mark.parametrize("seed", range(3))
def test_highs_and_scip_agree_on_milp_optima(seed):
    rng = np.random.default_rng(20 + seed)
    S, I = variables(2, 1)
    sp = _space(S, I)
    hm = random_model(sp, 2, (2, 2), rng)
    mpc = build_mpc(S, I, hm, [random_mmps_constraint(sp, (2, 2), rng)], 3, theta_u=[0.1],
                    x0=rng.uniform(-3, 3, 2), xref=rng.uniform(-3, 3, (3, 2)))
    a, b = highs.solve(mpc.model), scip.solve(mpc.model)
    assert a.status == b.status == "optimal"
    assert a.objective == pytest.approx(b.objective, rel=1e-6, abs=1e-6)


def test_scip_miqcp_optimum_equals_enumeration_over_ellipsoid_choices():
    cp = pytest.importorskip("cvxpy")
    rng = np.random.default_rng(5)
    S, I = variables(2, 1, x_bound=4.0)
    sp = _space(S, I)
    hm = random_model(sp, 2, (1, 1), rng)  # affine dynamics: each ellipsoid choice is a convex QCP
    ell = random_ellipsoids(sp, 3, rng, radius=1.5)
    Np, x0, xref = 2, np.array([1.0, -0.5]), np.array([[2.0, 1.0], [2.5, 1.5]])
    tx, tu = np.array([1.0, 0.5]), np.array([0.1])
    mpc = build_mpc(S, I, hm, [ell], Np, theta_x=tx, theta_u=tu, target="miqcp", x0=x0, xref=xref)
    sol = scip.solve(mpc.model)
    lo, hi = np.array([v.lo for v in S + I]), np.array([v.hi for v in S + I])
    best = np.inf
    for choice in itertools.product(range(3), repeat=Np):
        x = cp.Variable((Np + 1, 2))
        u = cp.Variable((Np, 1))
        cons = [x[0] == x0]
        for k in range(Np):
            z = cp.hstack([x[k], u[k]])
            for s, name in enumerate(("x1", "x2")):
                f = hm.outputs[name]
                cons.append(x[k + 1, s] == f.plus.A[0] @ z + f.plus.b[0] - f.minus.A[0] @ z - f.minus.b[0])
            e = choice[k]
            cons.append(cp.quad_form(z - ell.union.centers[e], ell.union.Q[e]) <= 1)
            cons += [z >= lo, z <= hi, x[k + 1] >= lo[:2], x[k + 1] <= hi[:2]]
        obj = sum(tx @ cp.abs(x[k] - xref[k - 1]) for k in range(1, Np + 1)) + sum(tu @ cp.abs(u[k]) for k in range(Np))
        prob = cp.Problem(cp.Minimize(obj), cons)
        prob.solve(solver="CLARABEL")
        if prob.status == "optimal":
            best = min(best, prob.value)
    assert sol.status == "optimal"
    assert sol.objective == pytest.approx(best, rel=1e-5, abs=1e-5)
    steps = mpc.active_modes(sol.x)
    Z = np.hstack([mpc.states_of(sol.x)[:-1], mpc.inputs_of(sol.x)])
    for k, step in enumerate(steps):  # the active ellipsoid contains z(k)
        assert ell.union.omega(Z[k:k + 1])[0, step["g[ellipses]"]] <= 1e-5


def test_parameters_change_without_rebuild_and_match_a_fresh_build():
    rng = np.random.default_rng(11)
    S, I = variables(2, 1)
    sp = _space(S, I)
    hm = random_model(sp, 2, (2, 2), rng)
    con = random_mmps_constraint(sp, (2, 1), rng)
    mpc = build_mpc(S, I, hm, [con], 3, theta_u=[0.1])
    n_cols, n_rows = mpc.model.num_cols, mpc.model.num_rows
    x0, xref = np.array([2.0, -1.0]), rng.uniform(-2, 2, (3, 2))
    upd = mpc.set_initial_state(x0)
    upd.extend(mpc.set_reference(xref))
    assert len(upd.col_idx) == 2 and len(upd.row_idx) == 2 * 3 * 2 and not upd.coef_row
    assert (mpc.model.num_cols, mpc.model.num_rows) == (n_cols, n_rows)
    fresh = build_mpc(S, I, hm, [con], 3, theta_u=[0.1], x0=x0, xref=xref)
    assert highs.solve(mpc.model).objective == pytest.approx(highs.solve(fresh.model).objective, abs=1e-8)
    # the same update applied to a persistent HiGHS object
    h = highs.new_highs()
    highs.pass_model(h, fresh.model)
    x0b = np.array([-1.0, 0.5])
    upd = fresh.set_initial_state(x0b)
    highs.apply_update(h, upd)
    again = build_mpc(S, I, hm, [con], 3, theta_u=[0.1], x0=x0b, xref=xref)
    assert highs.solve_loaded(h).objective == pytest.approx(highs.solve(again.model).objective, abs=1e-8)


def test_initial_state_outside_the_box_widens_the_step_0_big_m():
    rng = np.random.default_rng(2)
    S, I = variables(1, 1, x_bound=2.0)
    sp = _space(S, I)
    hm = random_model(sp, 1, (3, 2), rng, spread=0.2)
    mpc = build_mpc(S, I, hm, [], 2)
    upd = mpc.set_initial_state([2.5])
    assert upd.coef_row  # step-0 M recomputed
    sol = highs.solve(mpc.model)
    if sol.status == "optimal":
        X, U = mpc.states_of(sol.x), mpc.inputs_of(sol.x)
        assert X[1, 0] == pytest.approx(hm.outputs["x1"].evaluate(np.array([[X[0, 0], U[0, 0]]]))[0], abs=1e-6)


def test_step_box_tightens_m_and_keeps_the_optimum():
    rng = np.random.default_rng(4)
    S, I = variables(2, 1)
    sp = _space(S, I)
    hm = random_model(sp, 2, (3, 3), rng)
    x0 = np.array([1.0, -1.0])
    mpc = build_mpc(S, I, hm, [], 3, x0=x0, xref=np.zeros((3, 2)))
    before = highs.solve(mpc.model)
    m_before = mpc.big_m_values().copy()
    lo, hi = mpc.declared_lo.copy(), mpc.declared_hi.copy()
    lo[:2], hi[:2] = x0, x0  # x(0) is known exactly
    upd = mpc.set_step_box(0, lo, hi)
    assert len(upd.coef_row) == 2 * 6
    assert mpc.big_m_values().sum() < m_before.sum()
    assert highs.solve(mpc.model).objective == pytest.approx(before.objective, abs=1e-7)
    with pytest.raises(EncodeError, match="lo > hi"):
        mpc.set_step_box(1, hi, lo)


def test_shifted_start_moves_every_block_one_step():
    rng = np.random.default_rng(9)
    S, I = variables(2, 1)
    sp = _space(S, I)
    mpc = build_mpc(S, I, random_model(sp, 2, (2, 2), rng), [random_mmps_constraint(sp, (2, 2), rng)], 4)
    sol = highs.solve(mpc.model)
    start = mpc.shifted_start(sol.x, x0=mpc.states_of(sol.x)[1])
    np.testing.assert_allclose(mpc.inputs_of(start)[:-1], mpc.inputs_of(sol.x)[1:])
    np.testing.assert_allclose(mpc.states_of(start)[:-1], mpc.states_of(sol.x)[1:])
    d = mpc.integer_cols
    assert set(np.unique(start[d])) <= {0.0, 1.0}
    assert mpc.active_modes(start)[:-1] == mpc.active_modes(sol.x)[1:]
    # the shifted plan is feasible except possibly at the last step, so a start is accepted
    h = highs.solve(mpc.model, start=(d, start[d]))
    assert h.status == "optimal"


@pytest.mark.parametrize("seed", range(4))
def test_mpc_with_inputs_fixed_has_the_mmps_trajectory_as_only_feasible_states(seed):
    """Fix x(0) and every u(k) inside the box: min and max of each x(k) over the MILP equal the simulation."""
    rng = np.random.default_rng(60 + seed)
    S, I = variables(2, 2)
    sp = _space(S, I)
    hm = random_model(sp, 2, [(3, 2), (2, 3)], rng, spread=0.15)
    Np = 3
    x0, U = rng.uniform(-1, 1, 2), rng.uniform(-1, 1, (Np, 2))
    X = [x0]
    for k in range(Np):
        z = np.concatenate([X[-1], U[k]])[None]
        X.append(np.array([hm.outputs[s].evaluate(z)[0] for s in ("x1", "x2")]))
    X = np.array(X)
    if np.any(np.abs(X) > 5):
        pytest.skip("the simulated trajectory leaves the box")
    mpc = build_mpc(S, I, hm, [], Np, x0=x0)
    m = mpc.model
    for k in range(Np):
        for i in range(2):
            m.lb[mpc.u_cols[k, i]] = m.ub[mpc.u_cols[k, i]] = U[k, i]
    for k in range(1, Np + 1):
        for s in range(2):
            values = output_range(m, mpc.x_cols[k, s])
            assert values == pytest.approx([X[k, s]] * 2, abs=1e-6)


def test_step_box_updates_ellipsoid_rows_too():
    rng = np.random.default_rng(8)
    S, I = variables(2, 1)
    sp = _space(S, I)
    hm = random_model(sp, 2, (1, 1), rng, spread=0.1)
    ell = random_ellipsoids(sp, 2, rng, radius=2.0)
    x0 = np.array([0.5, -0.5])
    mpc = build_mpc(S, I, hm, [ell], 2, target="miqcp", x0=x0, xref=np.ones((2, 2)))
    before = scip.solve(mpc.model)
    enc = mpc.encodings[0]["g[ellipses]"]
    m_before = enc.M.copy()
    lo, hi = mpc.declared_lo.copy(), mpc.declared_hi.copy()
    lo[:2], hi[:2] = x0, x0
    upd = mpc.set_step_box(0, lo, hi)
    assert len(upd.quad) == 2 and np.all(m_before >= enc.M) and np.any(m_before > enc.M)
    rows = [mpc.model.quad_rows[q] for q in enc.quad_rows]
    np.testing.assert_allclose([r.lin_val[-1] for r in rows], enc.M)
    after = scip.solve(mpc.model)
    assert before.status == after.status == "optimal"
    assert after.objective == pytest.approx(before.objective, abs=1e-6)
