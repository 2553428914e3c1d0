"""The substitution, the l1 split and the complements of mmps.solvers.presolve leave an LP's optimum and
feasibility unchanged,
and the columns they replace come back from the others as a point of the original LP (checked with HiGHS
on random LPs); on an MMPS-MPC model the substitution takes one column per dynamics row and the split takes
every tracking term."""

import highspy
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse import csr_matrix
from test_modebb import _small

from mmps.solvers import presolve as agg


def _lp(mat, row_lo, row_hi, lo, hi, cost):
    """HiGHS on ``min c'x, row_lo <= mat x <= row_hi, lo <= x <= hi``: ``(status, value, x)``."""
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("primal_feasibility_tolerance", 1e-10)
    h.setOptionValue("dual_feasibility_tolerance", 1e-10)
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = mat.shape[1], mat.shape[0]
    lp.col_cost_, lp.col_lower_, lp.col_upper_ = cost, lo, hi
    lp.row_lower_, lp.row_upper_ = row_lo, row_hi
    lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
    lp.a_matrix_.start_, lp.a_matrix_.index_, lp.a_matrix_.value_ = mat.indptr, mat.indices, mat.data
    h.passModel(lp)
    h.run()
    ms = h.getModelStatus()
    if ms != highspy.HighsModelStatus.kOptimal:
        return h.modelStatusToString(ms), np.inf, None
    return "optimal", h.getInfo().objective_function_value, np.array(h.getSolution().col_value)


def _random_lp(seed: int):
    """A random bounded LP with equality rows that define some continuous costless columns (as the dynamics
    rows of an MMPS-MPC model define its states), some infinite bounds, integer-marked columns, and
    often infeasible."""
    rng = np.random.default_rng(seed)
    n, m = int(rng.integers(3, 9)), int(rng.integers(2, 8))
    dense = np.where(rng.random((m, n)) < 0.45, np.round(rng.normal(0, 2, (m, n)), 1), 0.0)
    x0 = rng.uniform(-1, 1, n)
    act = dense @ x0
    width = rng.uniform(0, 2, m)
    row_lo, row_hi = act - width * rng.random(m), act + width * rng.random(m)
    eq = rng.random(m) < 0.5
    row_hi[eq] = row_lo[eq] = np.round(row_lo[eq], 1) + rng.choice([0.0, 3.0], eq.sum(), p=[0.8, 0.2])
    row_lo[rng.random(m) < 0.1] = -np.inf
    lo, hi = -rng.uniform(0.5, 3, n), rng.uniform(0.5, 3, n)
    lo[rng.random(n) < 0.2] = -np.inf
    hi[rng.random(n) < 0.2] = np.inf
    cost = np.where(rng.random(n) < 0.5, 0.0, np.round(rng.normal(0, 1, n), 1))
    # keep it bounded: a cost on an infinite side gets a finite bound there
    lo[(cost > 0) & ~np.isfinite(lo)] = -5.0
    hi[(cost < 0) & ~np.isfinite(hi)] = 5.0
    integer = rng.random(n) < 0.2
    return csr_matrix(dense), row_lo, row_hi, lo, hi, cost, integer


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_substitution_keeps_the_lp(seed):
    mat, row_lo, row_hi, lo, hi, cost, integer = _random_lp(seed)
    mat.sort_indices()
    pick = agg.choose(mat.indptr.astype(np.int64), mat.indices.astype(np.int64), mat.data, row_lo, row_hi, cost,
                      integer)
    for i in np.flatnonzero(pick >= 0):
        j = pick[i]
        assert row_lo[i] == row_hi[i] and not integer[j] and cost[j] == 0.0 and mat[i, j] != 0.0
    want = _lp(mat, row_lo, row_hi, lo, hi, cost)
    if not (pick >= 0).any():
        return
    ptr, idx, val, rlo, rhi, keep, sub, sub_row, beta, gp, gi, gv = agg.substitute(
        mat.indptr.astype(np.int64), mat.indices.astype(np.int64), mat.data, row_lo, row_hi, lo, hi, pick)
    assert np.array_equal(np.sort(np.concatenate([keep, sub])), np.arange(mat.shape[1]))
    reduced = csr_matrix((val, idx, ptr), shape=(mat.shape[0], keep.size))
    got = _lp(reduced, rlo, rhi, lo[keep], hi[keep], cost[keep])
    assert got[0] == want[0], (got[0], want[0])
    if want[0] != "optimal":
        return
    assert abs(got[1] - want[1]) <= 1e-8 * max(1.0, abs(want[1]))
    x = np.zeros(mat.shape[1])
    x[keep] = got[2]
    agg.complete(x, keep, sub, beta, gp, gi, gv)
    act = mat @ x
    scale = 1.0 + np.abs(mat).max() * (1.0 + np.abs(x).max())
    assert np.all(act >= row_lo - 1e-8 * scale) and np.all(act <= row_hi + 1e-8 * scale)
    assert np.all(x >= lo - 1e-8 * scale) and np.all(x <= hi + 1e-8 * scale)
    assert abs(cost @ x - want[1]) <= 1e-8 * max(1.0, abs(want[1]))


def test_one_state_per_dynamics_row():
    """On an MMPS-MPC model every dynamics row ``x(k+1) = y+ - y-`` substitutes one of its columns out, never
    a binary or a costly column."""
    mpc, a, groups = _small(3, 2, (2, 2), (2, 1), 3, False)
    m = a.matrix().tocsr()
    m.sort_indices()
    pick = agg.choose(m.indptr.astype(np.int64), m.indices.astype(np.int64), m.data, np.asarray(a.row_lo, float),
                      np.asarray(a.row_hi, float), np.asarray(a.cost, float), np.asarray(a.is_int, bool))
    dyn = np.array([".dyn" in name for name in a.row_names])
    assert dyn.sum() == 2 * 3 and np.all(pick[dyn] >= 0)
    subs = pick[pick >= 0]
    assert not np.isin(subs, np.concatenate(groups)).any() and np.all(np.asarray(a.cost)[subs] == 0.0)


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_implied_bounds_hold_at_an_optimum(seed):
    """The stand-ins for the infinite bounds, put in as bounds, leave the LP's optimum as it is (they hold
    together at some optimum), and never move a finite bound."""
    mat, row_lo, row_hi, lo, hi, cost, _ = _random_lp(seed)
    csc, csr = mat.tocsc(), mat.tocsr()
    csc.sort_indices()
    csr.sort_indices()
    n, m = mat.shape[1], mat.shape[0]
    full_lo, full_hi = np.concatenate([lo, row_lo]), np.concatenate([hi, row_hi])
    ilo, ihi = np.zeros(n + m), np.zeros(n + m)
    agg.implied_bounds(csc.indptr.astype(np.int64), csc.indices.astype(np.int64), csc.data,
                       csr.indptr.astype(np.int64), csr.indices.astype(np.int64), csr.data, n, m,
                       np.concatenate([cost, np.zeros(m)]), full_lo, full_hi, ilo, ihi)
    finite = np.isfinite(full_lo)
    assert np.array_equal(ilo[finite], full_lo[finite])
    finite = np.isfinite(full_hi)
    assert np.array_equal(ihi[finite], full_hi[finite])
    want = _lp(csr, row_lo, row_hi, lo, hi, cost)
    got = _lp(csr, ilo[n:], ihi[n:], ilo[:n], ihi[:n], cost)
    assert got[0] == want[0], (got[0], want[0])
    if want[0] == "optimal":
        assert abs(got[1] - want[1]) <= 1e-8 * max(1.0, abs(want[1]))


def _l1_lp(seed: int):
    """A random LP with l1 terms ``w/s |x_t - r_t|`` as epigraph rows ``x - s e <= r``, ``x + s e >= r`` (some
    with one row only, some with an upper bound on ``e``, some costed ``x``), beside the rows of
    :func:`_random_lp` over the ``x`` and other columns: ``(LP, the terms' (x, e) columns)``."""
    rng = np.random.default_rng(seed)
    mat, row_lo, row_hi, lo, hi, cost, integer = _random_lp(seed)
    n, m = mat.shape[1], mat.shape[0]
    tracked = np.flatnonzero(~integer & (rng.random(n) < 0.7))
    cost[tracked[rng.random(tracked.size) < 0.8]] = 0.0
    rows, rlo, rhi = [mat.toarray()], [row_lo], [row_hi]
    terms = []
    for k, j in enumerate(tracked):
        e = n + k
        r = round(float(rng.normal(0, 1.5)), 1)
        s = float(rng.choice([1.0, 0.5, 4.0]))
        which = rng.choice(["both", "both", "upper", "lower"])
        for side in (("upper", "lower") if which == "both" else (which,)):
            row = np.zeros(n + tracked.size)
            scale = float(rng.choice([1.0, -2.0, 0.25]))  # the row may come scaled, even negated
            row[j], row[e] = scale, (-s if side == "upper" else s) * scale
            lo_r, hi_r = (-np.inf, r) if side == "upper" else (r, np.inf)
            if scale < 0:
                lo_r, hi_r = hi_r * scale, lo_r * scale
            else:
                lo_r, hi_r = lo_r * scale, hi_r * scale
            rows.append(row[None, :])
            rlo.append([lo_r])
            rhi.append([hi_r])
        terms.append((j, e))
    k = tracked.size
    full = np.vstack([np.hstack([rows[0], np.zeros((m, k))])] + rows[1:])
    e_hi = np.where(rng.random(k) < 0.2, rng.uniform(0.5, 4, k), np.inf)
    lo = np.concatenate([lo, np.zeros(k)])
    hi = np.concatenate([hi, e_hi])
    cost = np.concatenate([cost, np.where(rng.random(k) < 0.2, 0.0, np.round(rng.uniform(0.1, 3, k), 1))])
    integer = np.concatenate([integer, np.zeros(k, bool)])
    return (csr_matrix(full), np.concatenate(rlo), np.concatenate(rhi), lo, hi, cost, integer), terms


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_l1_split_keeps_the_lp(seed):
    (mat, row_lo, row_hi, lo, hi, cost, integer), terms = _l1_lp(seed)
    mat.sort_indices()
    ptr, idx, val = mat.indptr.astype(np.int64), mat.indices.astype(np.int64), mat.data
    out = agg.split_l1(ptr, idx, val, row_lo, row_hi, cost, lo, hi, integer)
    nptr, nidx, nval, rlo, rhi, kept, ncost, nlo, nhi, ix, ie, r, s, kind = out
    assert set(zip(ix.tolist(), ie.tolist(), strict=True)) <= set(terms)
    for j, e, k in zip(ix, ie, kind, strict=True):  # only the terms the split (kind 0) or the drop is exact for
        assert lo[e] == 0.0 and (cost[j] == 0.0 and not integer[j] and cost[e] > 0.0 if k == 0 else
                                 cost[e] == 0.0 and hi[e] == np.inf)
    assert kept.size == mat.shape[0] - np.isin(np.arange(mat.shape[0]), np.flatnonzero(mat[:, ie].getnnz(1))).sum()
    want = _lp(mat, row_lo, row_hi, lo, hi, cost)
    got = _lp(csr_matrix((nval, nidx, nptr), shape=(kept.size, mat.shape[1])), rlo, rhi, nlo, nhi, ncost)
    assert got[0] == want[0], (got[0], want[0])
    if want[0] != "optimal":
        return
    assert abs(got[1] - want[1]) <= 1e-8 * max(1.0, abs(want[1]))
    x = got[2].copy()
    agg.unsplit(x, ix, ie, r, s, kind)
    act = mat @ x
    tol = 1e-8 * (1.0 + np.abs(mat).max() * (1.0 + np.abs(x).max()))
    assert np.all(act >= row_lo - tol) and np.all(act <= row_hi + tol)
    assert np.all(x >= lo - tol) and np.all(x <= hi + tol)
    assert abs(cost @ x - want[1]) <= 1e-8 * max(1.0, abs(want[1]))


def test_l1_split_takes_every_tracking_term():
    """On an MMPS-MPC model every state and input term's two rows go (split when weighted, dropped when not),
    and a split ``x`` keeps its box exactly."""
    mpc, a, groups = _small(3, 2, (2, 2), (2, 1), 3, False)
    m = a.matrix().tocsr()
    m.sort_indices()
    lo, hi = np.asarray(a.lb, float), np.asarray(a.ub, float)
    out = agg.split_l1(m.indptr.astype(np.int64), m.indices.astype(np.int64), m.data, np.asarray(a.row_lo, float),
                       np.asarray(a.row_hi, float), np.asarray(a.cost, float), lo, hi, np.asarray(a.is_int, bool))
    ix, ie, r, kind = out[9], out[10], out[11], out[13]
    want_x = np.concatenate([mpc.x_cols[1:].ravel(), mpc.u_cols.ravel()])
    want_e = np.concatenate([mpc.ex_cols.ravel(), mpc.eu_cols.ravel()])
    weighted = np.asarray(a.cost)[ie] > 0
    assert weighted.sum() >= 6 and (~weighted).sum() >= 3 and np.array_equal(kind == 0, weighted)
    assert sorted(zip(ix.tolist(), ie.tolist(), strict=True)) == sorted(zip(want_x.tolist(), want_e.tolist(),
                                                                              strict=True))
    assert out[5].size == a.num_rows - 2 * ix.size
    nlo, nhi = out[7], out[8]
    ix, ie, r = ix[weighted], ie[weighted], r[weighted]
    assert np.array_equal(r + nlo[ix] - nhi[ie], lo[ix]) and np.array_equal(r + nhi[ix] - nlo[ie], hi[ix])


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 2**31 - 1), st.sampled_from([(0.0, 1.0), (1.0, 1.0), (0.0, 0.0)]),
       st.sampled_from([(0.0, 1.0), (1.0, 1.0), (0.0, 0.0)]))
def test_complements_keep_the_lp(seed, box0, box1):
    """Random LPs with one-hot pairs ``a d0 + a d1 = a`` (``a`` scaled as the equilibrated models' rows): with
    ``d1 = 1 - d0`` and the first pair's node bounds ``box0, box1`` put on ``d0``, the same LP; ``d1`` comes back."""
    rng = np.random.default_rng(seed)
    mat, row_lo, row_hi, lo, hi, cost, integer = _random_lp(seed)
    n, m = mat.shape[1], mat.shape[0]
    pairs = int(rng.integers(1, 3))
    coupling = np.round(rng.normal(0, 2, (m, 2 * pairs)), 1) * (rng.random((m, 2 * pairs)) < 0.5)
    extra = np.hstack([mat.toarray(), coupling])
    one_hot = np.zeros((pairs, n + 2 * pairs))
    a = rng.choice([1.0, 2.0, 0.5], pairs)
    for k in range(pairs):
        one_hot[k, n + 2 * k: n + 2 * k + 2] = a[k]
    full = csr_matrix(np.vstack([extra, one_hot]))
    full.sort_indices()
    rlo, rhi = np.concatenate([row_lo, a]), np.concatenate([row_hi, a])
    lo, hi = np.concatenate([lo, np.zeros(2 * pairs)]), np.concatenate([hi, np.ones(2 * pairs)])
    d_cost = np.where(np.arange(2 * pairs) % 2 == 0, np.round(rng.normal(0, 1, 2 * pairs), 1), 0.0)
    cost = np.concatenate([cost, d_cost])
    integer = np.concatenate([integer, np.ones(2 * pairs, bool)])
    out = agg.complement(full.indptr.astype(np.int64), full.indices.astype(np.int64), full.data, rlo, rhi, cost, lo,
                         hi, integer)
    ptr, idx, val, nrlo, nrhi, rows, cols, d0, d1 = out
    assert np.array_equal(d0, n + 2 * np.arange(pairs)) and np.array_equal(d1, d0 + 1)
    node_lo, node_hi = lo.copy(), hi.copy()
    (node_lo[n], node_hi[n]), (node_lo[n + 1], node_hi[n + 1]) = box0, box1
    want = _lp(full, rlo, rhi, node_lo, node_hi, cost)
    clo, chi = node_lo[cols].copy(), node_hi[cols].copy()
    place = np.searchsorted(cols, d0)
    clo[place] = np.maximum(clo[place], 1.0 - node_hi[d1])
    chi[place] = np.minimum(chi[place], 1.0 - node_lo[d1])
    if np.any(clo > chi):  # the node loop closes such a node as infeasible
        assert want[0] != "optimal"
        return
    got = _lp(csr_matrix((val, idx, ptr), shape=(rows.size, cols.size)), nrlo, nrhi, clo, chi, cost[cols])
    assert got[0] == want[0], (got[0], want[0])
    if want[0] != "optimal":
        return
    assert abs(got[1] - want[1]) <= 1e-8 * max(1.0, abs(want[1]))
    x = np.zeros(n + 2 * pairs)
    x[cols] = got[2]
    x[d1] = 1.0 - x[d0]
    act = full @ x
    tol = 1e-8 * (1.0 + np.abs(full).max() * (1.0 + np.abs(x).max()))
    assert np.all(act >= rlo - tol) and np.all(act <= rhi + tol)
    assert np.all(x >= node_lo - tol) and np.all(x <= node_hi + tol)


@settings(max_examples=200, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_merging_rows_of_the_same_entries_keeps_the_lp(seed):
    """Random LPs with some rows repeated under other bounds (as a one-mode max's ``y >= phi``, ``y <= phi``):
    ``merge_parallel`` keeps one row per set of entries, with the intersected bounds, and the LP's status and
    optimum are unchanged."""
    mat, row_lo, row_hi, lo, hi, cost, _ = _random_lp(seed)
    rng = np.random.default_rng(seed)
    rep = rng.integers(0, mat.shape[0], int(rng.integers(1, 4)))
    dense = np.vstack([mat.toarray(), mat.toarray()[rep]])
    act_lo, act_hi = row_lo[rep] - rng.uniform(-0.5, 1, rep.size), row_hi[rep] + rng.uniform(-0.5, 1, rep.size)
    row_lo2, row_hi2 = np.concatenate([row_lo, np.minimum(act_lo, act_hi)]), np.concatenate([row_hi, act_hi])
    full = csr_matrix(dense)
    full.sort_indices()
    ptr, idx, val, rlo, rhi, kept = agg.merge_parallel(full.indptr.astype(np.int64), full.indices.astype(np.int64),
                                                       full.data, row_lo2, row_hi2)
    assert kept.size == len({(tuple(full[i].indices), tuple(full[i].data)) for i in range(full.shape[0])})
    merged = csr_matrix((val, idx, ptr), shape=(kept.size, full.shape[1]))
    want, got = _lp(full, row_lo2, row_hi2, lo, hi, cost), _lp(merged, rlo, rhi, lo, hi, cost)
    assert got[0] == want[0]
    if want[0] == "optimal":
        assert got[1] == pytest.approx(want[1], rel=1e-7, abs=1e-7)
