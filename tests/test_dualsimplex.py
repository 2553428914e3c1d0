"""The dense dual simplex of modebb's node LPs (mmps.solvers.dualsimplex) against HiGHS on random LPs:
from an optimal basis, after changed column bounds, its optimal value is HiGHS's, its point feasible, its
bound a lower bound; an LP cut off is worth at least the cutoff; an infeasible one is infeasible for HiGHS (or it
hands the LP back); and it settles most of them itself."""

from __future__ import annotations

import highspy
import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import example, given, settings
from hypothesis import strategies as st

from mmps.solvers.dualsimplex import (
    CUT,
    DUAL_INFEASIBLE,
    INFEASIBLE,
    INFEASIBLE_SLOPE,
    OPTIMAL,
    SINGULAR,
    STALLED,
    DenseDualLp,
    status_from_highs,
)

HANDED_BACK = (STALLED, SINGULAR, DUAL_INFEASIBLE)


def _highs(A, c, lo, hi, rlo, rhi):
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("presolve", "off")
    for key in ("primal_feasibility_tolerance", "dual_feasibility_tolerance"):
        h.setOptionValue(key, 1e-10)
    lp = highspy.HighsLp()
    lp.num_row_, lp.num_col_ = A.shape
    lp.col_cost_, lp.col_lower_, lp.col_upper_, lp.row_lower_, lp.row_upper_ = c, lo, hi, rlo, rhi
    C = sp.csc_matrix(A)
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_, lp.a_matrix_.index_ = C.indptr.astype(np.int32), C.indices.astype(np.int32)
    lp.a_matrix_.value_ = C.data
    h.passModel(lp)
    h.run()
    return h


def _random_lp(rng):
    m, n = int(rng.integers(2, 14)), int(rng.integers(2, 14))
    A = rng.normal(size=(m, n)) * (rng.random((m, n)) < 0.5)
    c = rng.normal(size=n)
    lo, hi = -3 * rng.random(n), 3 * rng.random(n)
    lo[rng.random(n) < 0.2] = -np.inf  # some columns without a lower bound
    wide = rng.random(n) < 0.3  # and some over a range 1e4 times wider (axle forces beside binaries)
    lo[wide], hi[wide], A[:, wide] = 1e4 * lo[wide], 1e4 * hi[wide], 1e-4 * A[:, wide]
    x0 = rng.uniform(np.maximum(lo, -3e4), hi)
    rlo, rhi = A @ x0 - rng.random(m), A @ x0 + rng.random(m)
    rlo[rng.random(m) < 0.3] = -np.inf
    eq = rng.random(m) < 0.15
    rlo[eq] = rhi[eq] = (A @ x0)[eq]  # and some equality rows
    return A, c, lo, hi, rlo, rhi


def _kernel(A, c, lo, hi, rlo, rhi, h):
    C = sp.csc_matrix(A)
    k = DenseDualLp(C.indptr, C.indices, C.data, c, lo, hi, rlo, rhi)
    b = h.getBasis()
    status = status_from_highs(b.col_status, b.row_status)
    assert k.load_basis(status)
    return k


def _started(rng):
    """A random LP with HiGHS's optimal basis loaded into the kernel, ``(data, kernel)``; ``None`` when
    HiGHS finds no optimum."""
    data = _random_lp(rng)
    h = _highs(*data)
    if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
        return None
    return data, _kernel(*data, h)


def _one_bound_moved(rng, lo, hi):
    """Copies of ``lo, hi`` with one column's lower or upper bound moved inside its range (a child node)."""
    lo2, hi2 = lo.copy(), hi.copy()
    j = int(rng.integers(lo.size))
    v = rng.uniform(max(lo2[j], -3e4), hi2[j])
    if rng.random() < 0.5:
        hi2[j] = v
    else:
        lo2[j] = v
    return lo2, hi2


@settings(max_examples=150, deadline=None)
@given(st.integers(0, 10**6))
@example(9353)  # columns over 3e4: the basic columns' rounding-level reduced costs must count in the gap
def test_node_lps_agree_with_highs(seed):
    rng = np.random.default_rng(seed)
    started = _started(rng)
    if started is None:
        return
    (A, c, lo, hi, rlo, rhi), k = started
    n = A.shape[1]
    root = k.snapshot()
    for _ in range(4):  # a chain of children, each from its parent's basis, then back to the root's
        lo2, hi2 = _one_bound_moved(rng, k.lo[:n], k.hi[:n])
        ref = _highs(A, c, lo2, hi2, rlo, rhi)
        status = ref.getModelStatus()
        k.set_column_bounds(lo2, hi2)
        cutoff = np.inf
        if status == highspy.HighsModelStatus.kOptimal and rng.random() < 0.3:
            cutoff = ref.getInfo().objective_function_value - rng.random()  # below the optimum: must cut
        code, _, bound = k.solve(cutoff)
        if code in HANDED_BACK:  # the kernel may give an LP back (modebb then asks HiGHS), never claim wrongly
            k.restore(root)
            continue
        if status == highspy.HighsModelStatus.kInfeasible:
            assert code == INFEASIBLE and bound > 0
            k.restore(root)
            continue
        if status != highspy.HighsModelStatus.kOptimal:  # the reference itself unsure (HiGHS kUnknown)
            k.restore(root)
            continue
        best = ref.getInfo().objective_function_value
        tol = 1e-7 * (1 + abs(best))
        if code == CUT:  # only past the cutoff, and never above the optimum
            assert np.isfinite(cutoff) and cutoff <= bound <= best + tol
            k.restore(root)
            continue
        assert code == OPTIMAL  # (also with a cutoff: an LP optimal at its parent's basis takes no pivot)
        assert best - tol <= bound <= best + 1e-9 * (1 + abs(best))  # a lower bound, and the optimum
        x = k.x[:n]
        assert np.all(x >= lo2 - 1e-8) and np.all(x <= hi2 + 1e-8)
        act = A @ x
        assert np.all(act >= rlo - 1e-7) and np.all(act <= rhi + 1e-7)
        assert c @ x == pytest.approx(best, rel=1e-7, abs=1e-7)
        assert c @ x - bound <= 1e-9 * (1 + abs(bound))  # the point is as good as the bound says


def test_a_kept_basis_restores_the_same_answer():
    rng = np.random.default_rng(7)
    started = None
    while started is None:
        started = _started(rng)
    (A, c, lo, hi, rlo, rhi), k = started
    kept = k.snapshot()
    first = k.solve()
    n = A.shape[1]
    k.set_column_bounds(np.maximum(lo, -0.5), hi)  # move somewhere else
    k.solve()
    k.set_column_bounds(lo, hi)
    k.restore(kept)
    again = k.solve()
    assert first[0] == again[0] == OPTIMAL and first[2] == pytest.approx(again[2], rel=1e-12, abs=1e-12)
    assert np.isfinite(k.x[:n]).all()


def test_most_node_lps_are_settled_without_handing_back():
    rng = np.random.default_rng(11)
    settled = handed = 0
    while settled + handed < 300:
        started = _started(rng)
        if started is None:
            continue
        (A, c, lo, hi, rlo, rhi), k = started
        n = A.shape[1]
        lo2, hi2 = lo.copy(), hi.copy()
        j = int(rng.integers(n))
        hi2[j] = rng.uniform(max(lo[j], -3e4), hi[j])
        k.set_column_bounds(lo2, hi2)
        code = k.solve()[0]
        handed += code in HANDED_BACK
        settled += code not in HANDED_BACK
    assert handed <= 0.05 * (settled + handed), (handed, settled)


def test_a_basis_that_is_not_one_is_refused():
    rng = np.random.default_rng(3)
    started = None
    while started is None:
        started = _started(rng)
    (A, *_), k = started
    m, total = A.shape[0], sum(A.shape)
    status = k.status.copy()
    basic, nonbasic = np.flatnonzero(status == 0), np.flatnonzero(status != 0)
    one_less, one_more = status.copy(), status.copy()
    one_less[basic[0]] = 1
    one_more[nonbasic[0]] = 0
    for bad in (status[:-1], one_less, one_more):  # a status of another size, m - 1 and m + 1 basic columns
        assert not k.load_basis(bad) and not k.ready
    assert k.load_basis(status) and k.ready and m == basic.size and total == status.size


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 10**6), st.sampled_from([1e-8, 1e-5, 1e-3]))
@example(55, 1e-3)  # the ray's basic entries taken as 1 and 0: a feasible LP proven infeasible
def test_no_claim_rests_on_the_kernel_inverse(seed, noise):
    """With ``K`` perturbed (an updated inverse drifts), the kernel may give an LP back or take more pivots,
    but a bound stays a lower bound and a proof of infeasibility stays one."""
    rng = np.random.default_rng(seed)
    started = _started(rng)
    if started is None:
        return
    (A, c, lo, hi, rlo, rhi), k = started
    lo2, hi2 = _one_bound_moved(rng, lo, hi)
    s = int(k.dim[0])
    k.K[:s, :s] *= 1.0 + noise * rng.standard_normal((s, s))
    k.fresh = False  # the duals, reduced costs and weights from the perturbed K
    k.set_column_bounds(lo2, hi2)
    code, _, bound = k.solve()
    ref = _highs(A, c, lo2, hi2, rlo, rhi)
    status = ref.getModelStatus()
    if code == INFEASIBLE and bound > INFEASIBLE_SLOPE:  # a claim (a weaker ray is handed back, as callers do)
        assert status != highspy.HighsModelStatus.kOptimal
    elif code in (OPTIMAL, CUT) and status == highspy.HighsModelStatus.kOptimal:
        best = ref.getInfo().objective_function_value
        assert bound <= best + 1e-7 * (1 + abs(best))
