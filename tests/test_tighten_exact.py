"""The vectorised per-step work (mmps.encode.tighten's stacked maxes and warm cutoff pass, the mode
search's all-steps boundary switches, the active modes of all steps) against the straightforward
computation: per max and step with the module's own one-box functions, step by step, bit for bit
(the compiled kernels sum as box_range does, tests/test_tighten_compiled.py)."""

import numpy as np
import pytest

from mmps.encode.mpc import build_mpc, mpc_terms
from mmps.encode.tighten import DOMINANCE_TOL, MpcTightener, big_m_pairwise, dominated_modes, function_range
from mmps.expr.affine import box_range
from mmps.mpc.hybrid import HybridController
from mmps.mpc.search import set_mode
from mmps.mpc.synthetic import synthetic_problem

CASES = [((2, 2), (2, 2), "onehot"), ((1, 3), (2, 1), "onehot"), ((3, 1), (3, 2), "log"), ((2, 2), None, "onehot")]


def _mpc(modes, cons, encoding, seed, Np=5):
    p = synthetic_problem(modes=modes, constraint_modes=cons, seed=seed)
    spec = p.controllers["SYN"]
    cons = [p.hybrid_constraints[c] for c in spec.constraints]
    mpc = build_mpc(p.states, p.inputs, p.hybrid_models[spec.model], cons, Np, **mpc_terms(p, Np), encoding=encoding)
    return p, mpc


def _reference_boxes(t: MpcTightener, x0, x_lo, x_hi, d=None):
    """Step by step: the range of each f_s over the previous box (function_range), shifted by the offset
    ``d(k)`` (if any), clipped."""
    Np, nx = t.mpc.horizon, t.mpc.nx
    Xlo, Xhi = np.empty((Np + 1, nx)), np.empty((Np + 1, nx))
    Xlo[0] = Xhi[0] = x0
    broken = False
    for k in range(Np):
        zlo, zhi = np.concatenate([Xlo[k], t.u_lo]), np.concatenate([Xhi[k], t.u_hi])
        r = np.array([function_range(f, zlo[i], zhi[i]) for f, i in zip(t.functions, t.index, strict=True)])
        if d is not None:
            r = r + d[k][:, None]
        lo, hi = np.maximum(r[:, 0], x_lo[k + 1]), np.minimum(r[:, 1], x_hi[k + 1])
        if broken or np.any(lo > hi):
            broken, lo, hi = True, x_lo[k + 1], x_hi[k + 1]
        Xlo[k + 1], Xhi[k + 1] = lo, hi
    return Xlo, Xhi


def _check_against_per_max(t: MpcTightener, Zlo, Zhi):
    """Every group's M, y bounds, fixings and every constraint's dropped sides, max by max and step by step."""
    a = t.arrays
    dropped = {}  # (group, step) whose hi rows an implied constraint side dropped
    for c in t.sides:
        for k in range(t.mpc.horizon):
            dropped[c.plus, k] = bool(c.lower_implied[k])
            dropped[c.minus, k] = bool(c.upper_implied[k])
    for gi, g in enumerate(t.groups):
        for k, e in enumerate(g.maxes):
            lo, hi = Zlo[k, g.z_index], Zhi[k, g.z_index]
            M = big_m_pairwise(g.modes, lo, hi) if g.modes.count > 1 else np.zeros(1)
            assert np.array_equal(e.M, M)
            lb, ub = box_range(g.modes.A, g.modes.b, lo, hi)
            assert a.lb[e.y] == lb.max() and a.ub[e.y] == ub.max()
            if g.log:
                n1 = e.codes.sum(axis=1)
                assert np.array_equal(a.row_hi[e.hi_rows], g.modes.b + n1 * M)
                continue
            hi_row = np.full(M.size, np.inf) if dropped.get((gi, k)) else g.modes.b + M
            assert np.array_equal(a.row_hi[e.hi_rows], hi_row)
            pos = a.position(e.hi_rows, e.d, True)
            assert np.array_equal(a.data[pos[pos >= 0]], M[pos >= 0])
            if t.fix_modes and g.modes.count > 1:
                dom = dominated_modes(g.modes, lo, hi, DOMINANCE_TOL)
                assert np.array_equal(a.ub[e.d], np.where(dom, 0.0, 1.0))
    for c in t.sides:
        for k in range(t.mpc.horizon):
            lb, ub = function_range(c.function, Zlo[k, c.z_index], Zhi[k, c.z_index])
            tol = 1e-9
            assert c.lower_implied[k] == (lb >= c.g_lo[k] + tol * (1 + abs(c.g_lo[k])))
            assert c.upper_implied[k] == (ub <= c.g_hi[k] - tol * (1 + abs(c.g_hi[k])))


@pytest.mark.parametrize("modes,cons,encoding", CASES)
@pytest.mark.parametrize("seed", [0, 1])
def test_stacked_tightening_equals_the_per_max_computation(modes, cons, encoding, seed):
    p, mpc = _mpc(modes, cons, encoding, seed)
    t = MpcTightener(mpc)
    nx = mpc.nx
    rng = np.random.default_rng(seed)
    for _ in range(6):
        x0 = rng.uniform(p.lo[:nx], p.hi[:nx])
        mpc.set_initial_state(x0)
        Zlo, Zhi = t.boxes(x0)
        t.update(x0)
        Rlo, Rhi = _reference_boxes(t, x0, np.broadcast_to(t.x_lo, (mpc.horizon + 1, nx)),
                                    np.broadcast_to(t.x_hi, (mpc.horizon + 1, nx)))
        pad = 1e-9 * (1 + np.abs(Rlo) + np.abs(Rhi))
        assert np.array_equal(t.X_lo[1:], (Rlo - pad)[1:]) and np.array_equal(t.X_hi[1:], (Rhi + pad)[1:])
        _check_against_per_max(t, Zlo, Zhi)
        assert t.stats["fixed"] == sum(int(np.sum(t.arrays.ub[e.d] == 0)) for g in t.groups if not g.log
                                       and g.modes.count > 1 for e in g.maxes)
        assert t.stats["m_ratio"] * t.declared_m == pytest.approx(float(np.sum(mpc.big_m_values())), rel=1e-12)


def _state(t):
    a = t.arrays
    return [a.lb.copy(), a.ub.copy(), a.data.copy(), a.row_lo.copy(), a.row_hi.copy(), t.X_lo.copy(), t.X_hi.copy(),
            t.mpc.big_m_values()]


@pytest.mark.parametrize("modes,cons,encoding", CASES[:3])
def test_warm_cutoff_pass_writes_what_a_cold_one_does(modes, cons, encoding):
    """After a plain update, a cutoff update re-propagates only from the first step the objective boxes
    cut; the model is bit for bit the one a fresh tightener writes for that cutoff. The cutoffs include
    ones that cut only late steps (the case where the warm pass skips work)."""
    p, mpc = _mpc(modes, cons, encoding, 3, Np=6)
    _, mpc2 = _mpc(modes, cons, encoding, 3, Np=6)
    warm, cold = MpcTightener(mpc), MpcTightener(mpc2)
    nx, Np = mpc.nx, mpc.horizon
    rng = np.random.default_rng(4)
    late = 0
    for trial in range(8):
        x0 = rng.uniform(p.lo[:nx], p.hi[:nx]) * 0.5
        for m in (mpc, mpc2):
            m.set_initial_state(x0)
        warm.update(x0)
        Xlo, Xhi = warm.X_lo, warm.X_hi
        xref = 0.5 * (Xlo[1:] + Xhi[1:])  # the objective boxes centred on the reachable ones
        half = 0.5 * (Xhi[1:] - Xlo[1:]).max(axis=1)  # per step, the widest state's half width
        theta = warm.arrays.cost[mpc.ex_cols]
        target = half[0] * 1.5 if trial % 2 == 0 else half[Np // 2] * 0.7  # cut late steps only, or early
        cutoff = warm.arrays.offset + target * theta.min()
        for m in (mpc, mpc2):
            m.xref = xref
        first = warm._boxes(x0, cutoff)[2] if trial % 2 == 0 else 1
        late += 1 < first <= Np
        warm.update(x0)
        warm.update(x0, cutoff)
        cold.update(x0, cutoff)
        for u, v in zip(_state(warm), _state(cold), strict=True):
            assert np.array_equal(u, v)
        assert warm.stats == cold.stats
    assert late >= 2  # the skipping path ran


@pytest.mark.parametrize("encoding", ["onehot", "log"])
def test_active_modes_of_all_steps_equal_each_encodings_own(encoding):
    p, mpc = _mpc((2, 3), (2, 2), encoding, 5, Np=4)
    rng = np.random.default_rng(0)
    for _ in range(20):
        v = np.round(rng.random(mpc.model.num_cols) * 3) / 3
        assert mpc.active_modes(v) == [{n: e.active(v) for n, e in step.items()} for step in mpc.encodings]


def _switched_step_by_step(search, v, tol=1e-7):
    """The boundary switches one max at a time, as the search made them before they were vectorised."""
    from mmps.mpc.search import _mode_col

    mpc = search.mpc
    w = np.array(v, float)
    flips = 0
    for k in range(mpc.horizon):
        for side, zs in search.step_maxes(k, np.concatenate([w[mpc.x_cols[k]], w[mpc.u_cols[k]]])):
            vals = side.modes.values(zs)[0]
            cur = side.active(w)
            ties = np.flatnonzero(vals >= vals.max() - tol * (1 + abs(vals.max())))
            others = [int(i) for i in ties if i != cur and search.model.ub[_mode_col(side, i)] > 0.5]
            if others:
                set_mode(side, w, others[0])
                flips += 1
    return np.round(w[search.int_cols]), flips


@pytest.mark.parametrize("encoding", ["onehot", "log"])
def test_all_steps_boundary_switches_equal_the_step_by_step_ones(encoding):
    """On closed-loop LP points (which sit on mode boundaries) and on points pushed onto a boundary."""
    p = synthetic_problem(modes=(2, 2), constraint_modes=(2, 2), seed=6)
    Np = 5
    c = HybridController(p, p.controllers["SYN"], Np, encoding=encoding)
    ref = p.mpc.reference
    x = p.mpc.initial_state
    seen = flips = 0
    for k in range(6):
        r = c.step(k, x, ref.window(k, Np))
        v = c.last_vector
        rng = np.random.default_rng(k)
        wrong = v.copy()  # some maxes set to a mode that is not their maximum: the switch moves them back
        for j in range(Np):
            for side, _ in c.search.step_maxes(j):
                if side.modes.count > 1 and rng.random() < 0.5:
                    set_mode(side, wrong, (side.active(v) + 1) % side.modes.count)
        for w in (v, wrong, v + 1e-9 * rng.standard_normal(v.size)):
            got, exp = c.search.switched_binaries(w), _switched_step_by_step(c.search, w)
            assert np.array_equal(got[0], exp[0]) and got[1] == exp[1]
            seen += 1
            flips += got[1]
        x = r.x_plan[0]
    assert seen == 18 and flips > 0
