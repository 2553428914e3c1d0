"""A bounded dual simplex for the small, warm-started node LPs of :mod:`mmps.solvers.modebb` (numba-compiled).

The LP ``min c'x  s.t.  row_lo <= A x <= row_hi,  lo <= x <= hi`` in computational form: the ``m`` logicals
``s = A x`` are columns ``n .. n+m-1`` of ``M = [A  -I]``, ``M z = 0`` with ``z = (x, s)`` boxed by
``(lo, row_lo), (hi, row_hi)``. The basis inverse is kept dense and explicit (``m`` is a few hundred at
most) and updated by one rank-one eta step per pivot; it is recomputed from the basis after ``REFACTOR``
pivots or when the pivot element from the row and from the column disagree, through the basic
structurals only (:func:`_refactor`).

A node differs from its parent in column bounds only, so the parent's optimal basis stays dual feasible
(boxed columns flip to the bound their reduced cost asks for) and the dual simplex goes on from it:
the leaving row by exact dual steepest edge (the row norms of ``B^-1``, kept in the update), Harris's
two-pass ratio test.

What the search may rely on, whatever the arithmetic's rounding: a node's *bound* is the Lagrangian
``L(y) = sum_j min(d_j lo_j, d_j hi_j)`` over every column of ``M`` (``d = c - M'y``, recomputed from ``y``),
a lower bound on the LP for any ``y``; a node is *cut* only when that bound reaches the cutoff; it is
*infeasible* only when the dual ray's asymptotic slope ``sum_j min(e_j lo_j, e_j hi_j)`` is positive; an
*optimum* only when the nonbasic columns on the wrong side of their reduced cost leave less than ``GAP_TOL``
between the point's objective and ``L(y)`` (a reduced cost within the dual tolerance against an infinite
bound counts at the column's own bound, as HiGHS's duals would). Anything else the kernel cannot settle
is reported (``DUAL_INFEASIBLE``, ``STALLED``, ``SINGULAR``) for the caller to solve another way.
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: floating-point liberties for the kernels: reassociation (vectorized sums), never the no-inf / no-NaN ones
#: (infinite bounds are data here)
FAST = {"reassoc", "contract", "nsz", "arcp"}
#: kernel return codes
OPTIMAL, CUT, INFEASIBLE, LIMIT, DUAL_INFEASIBLE, STALLED, SINGULAR = range(7)
#: column status
BASIC, AT_LOWER, AT_UPPER, AT_ZERO = 0, 1, 2, 3
#: an optimum is declared when the complementarity gap (nonbasic columns on the side their reduced cost
#: does not ask for, times their range) is within this (relative) of the bound ``L(y)``
GAP_TOL = 1e-10
#: rounds of bound flips that close such a gap before the LP is handed back
CLEANUPS = 5
#: HiGHS's basis status codes (kLower 0, kBasic 1, kUpper 2, kZero 3) of ours, indexed by our status
HIGHS_STATUS = np.array([1, 0, 2, 3], np.int8)
#: ours of HiGHS's (kNonbasic 4 as a free nonbasic at zero)
_FROM_HIGHS = np.array([AT_LOWER, BASIC, AT_UPPER, AT_ZERO, AT_ZERO], np.int8)
#: pivots between two recomputations of the basis inverse
REFACTOR = 60
#: a reduced cost or ray entry this small counts as 0 against an infinite bound
ZERO = 1e-12
#: smallest pivot magnitude the ratio test accepts
PIVOT_TOL = 1e-9


@njit(cache=True, fastmath=FAST)
def _duals(head, cost, Binv, m):
    y = np.zeros(m)
    for k in range(m):
        c = cost[head[k]]
        if c != 0.0:
            for i in range(m):
                y[i] += c * Binv[k, i]
    return y


@njit(cache=True, fastmath=FAST)
def _reduced(Ap, Ai, Ax, n, m, cost, y, d):
    for j in range(n):
        s = cost[j]
        for p in range(Ap[j], Ap[j + 1]):
            s -= y[Ai[p]] * Ax[p]
        d[j] = s
    for i in range(m):
        d[n + i] = y[i]  # the logical's column is -e_i, its cost 0


@njit(cache=True, fastmath=FAST)
def _at_bounds(status, lo, hi, x, total):
    """The nonbasic columns at the bound their status names (0 for a free one)."""
    for j in range(total):
        st = status[j]
        if st == AT_LOWER:
            x[j] = lo[j]
        elif st == AT_UPPER:
            x[j] = hi[j]
        elif st == AT_ZERO:
            x[j] = 0.0


@njit(cache=True, fastmath=FAST)
def _primal(Ap, Ai, Ax, n, m, head, status, Binv, x):
    """Basic values from the nonbasic ones: ``x_B = -B^-1 M_N x_N``."""
    v = np.zeros(m)
    for j in range(n):
        if status[j] != BASIC and x[j] != 0.0:
            for p in range(Ap[j], Ap[j + 1]):
                v[Ai[p]] += Ax[p] * x[j]
    for i in range(m):
        if status[n + i] != BASIC:
            v[i] -= x[n + i]
    for k in range(m):
        s = 0.0
        for i in range(m):
            s -= Binv[k, i] * v[i]
        x[head[k]] = s


@njit(cache=True, fastmath=FAST)
def _lagrangian(d, lo, hi, total, tol_d):
    """``sum_j min(d_j lo_j, d_j hi_j)``; a ``|d_j| <= tol_d`` (the dual feasibility tolerance) against an
    infinite bound is taken at the column's other bound (0 without one), as if it were 0 there: the
    point's own term, so that an optimum's bound equals its objective; a larger one makes it ``-inf``."""
    s = 0.0
    for j in range(total):
        dj = d[j]
        if dj == 0.0:
            continue
        b = lo[j] if dj > 0.0 else hi[j]
        if not np.isfinite(b):
            if abs(dj) > tol_d:
                return -np.inf
            b = hi[j] if dj > 0.0 else lo[j]
            if not np.isfinite(b):
                continue
        s += dj * b
    return s


@njit(cache=True, fastmath=FAST)
def _eligible(st, a):
    """Whether a nonbasic column with status ``st`` limits the dual step when its reduced cost moves by
    ``t a`` (``t >= 0``): it would leave the sign its bound asks for."""
    return (st == AT_LOWER and a < -PIVOT_TOL) or (st == AT_UPPER and a > PIVOT_TOL) or \
        (st == AT_ZERO and abs(a) > PIVOT_TOL)


@njit(cache=True, fastmath=FAST)
def _refactor(Ap, Ai, Ax, n, m, head, Binv):
    """``B^-1`` through the structural part only: with ``S`` the basic structurals, ``R2`` the rows whose
    logical is basic and ``R1`` the others (``|R1| = |S|``), ``W = A[R1, S]^-1`` gives the rows of ``B^-1``:
    ``[W, 0]`` for the structurals and ``[A[i, S] W, -e_i]`` for the logical of row ``i``. Returns the
    residual ``max |B^-1 (B v) - v|`` of a fixed vector (``inf`` when the partition does not fit)."""
    in_r2 = np.zeros(m, np.bool_)
    sp = np.empty(m, np.int64)  # basis positions of the structurals
    k = 0
    for p in range(m):
        j = head[p]
        if j >= n:
            in_r2[j - n] = True
        else:
            sp[k] = p
            k += 1
    r1 = np.empty(k, np.int64)
    pos = np.full(m, -1, np.int64)  # a row's place in R1
    c = 0
    for i in range(m):
        if not in_r2[i]:
            if c >= k:
                return np.inf
            r1[c] = i
            pos[i] = c
            c += 1
    if c != k:
        return np.inf
    Binv[:, :] = 0.0
    if k:
        A1 = np.zeros((k, k))
        for a in range(k):
            j = head[sp[a]]
            for q in range(Ap[j], Ap[j + 1]):
                b = pos[Ai[q]]
                if b >= 0:
                    A1[b, a] = Ax[q]
        W = np.linalg.inv(A1)
        for a in range(k):
            for b in range(k):
                Binv[sp[a], r1[b]] = W[a, b]
    for p in range(m):
        j = head[p]
        if j >= n:
            Binv[p, j - n] = -1.0
    if k:
        # the row of the logical of i: sum_a A[i, S_a] W[a, :] at R1's columns (A[i, S] read by columns)
        lpos = np.full(m, -1, np.int64)
        for p in range(m):
            if head[p] >= n:
                lpos[head[p] - n] = p
        for a in range(k):
            j = head[sp[a]]
            for q in range(Ap[j], Ap[j + 1]):
                i = Ai[q]
                if in_r2[i]:
                    p = lpos[i]
                    v = Ax[q]
                    for b in range(k):
                        Binv[p, r1[b]] += v * W[a, b]
    # the residual of a fixed vector: B^-1 (B v) - v
    v = np.sin(np.arange(m) + 1.0)
    Bv = np.zeros(m)
    for p in range(m):
        j = head[p]
        if j < n:
            for q in range(Ap[j], Ap[j + 1]):
                Bv[Ai[q]] += Ax[q] * v[p]
        else:
            Bv[j - n] -= v[p]
    return np.abs(Binv @ Bv - v).max()


@njit(cache=True, fastmath=FAST)
def _row_norms(Binv, m, w):
    for k in range(m):
        s = 0.0
        for i in range(m):
            s += Binv[k, i] * Binv[k, i]
        w[k] = s


@njit(cache=True, fastmath=FAST)
def _rebuild(Ap, Ai, Ax, n, m, cost, head, status, Binv, y, d, w, x):
    """``B^-1`` recomputed from the basis, and with it the weights, the basic values, the duals and the
    reduced costs; ``False`` when the basis is near singular."""
    if _refactor(Ap, Ai, Ax, n, m, head, Binv) > 1e-6:
        return False
    _row_norms(Binv, m, w)
    _primal(Ap, Ai, Ax, n, m, head, status, Binv, x)
    y[:] = _duals(head, cost, Binv, m)
    _reduced(Ap, Ai, Ax, n, m, cost, y, d)
    return True


@njit(cache=True, fastmath=FAST)
def _bound(Ap, Ai, Ax, n, m, cost, lo, hi, head, y, d, tol_d):
    """``L(y)`` with ``d`` recomputed from ``y`` (the basic columns' entries taken as 0)."""
    _reduced(Ap, Ai, Ax, n, m, cost, y, d)
    for k in range(m):
        d[head[k]] = 0.0
    return _lagrangian(d, lo, hi, n + m, tol_d)


@njit(cache=True, fastmath=FAST)
def solve(Ap, Ai, Ax, n, m, cost, lo, hi, head, status, Binv, y, d, w, x, fresh_duals, x_valid, cutoff, max_iter,
          tol_p, tol_d):
    """Dual simplex from the basis ``(head, status, B^-1)`` with its duals ``y``, reduced costs ``d`` and
    steepest-edge weights ``w`` (recomputed first when ``fresh_duals`` is false) at bounds ``lo, hi`` (all
    ``n + m`` columns); ``x_valid``: ``x`` is this basis's point at other bounds (only the moved columns are
    carried through ``B^-1``). Updates the basis, ``y, d, w`` and the point ``x`` in place. Returns ``(code,
    iterations, bound)``: ``bound`` is ``L(y)`` for ``OPTIMAL`` and ``CUT``, the ray slope for ``INFEASIBLE``."""
    total = n + m
    for j in range(total):  # nonbasic values at their bounds
        st = status[j]
        if st == BASIC:
            continue
        if st == AT_LOWER and not np.isfinite(lo[j]):
            st = AT_UPPER if np.isfinite(hi[j]) else AT_ZERO
        elif st == AT_UPPER and not np.isfinite(hi[j]):
            st = AT_LOWER if np.isfinite(lo[j]) else AT_ZERO
        elif st == AT_ZERO and (np.isfinite(lo[j]) or np.isfinite(hi[j])):
            st = AT_LOWER if np.isfinite(lo[j]) else AT_UPPER
        status[j] = st
    if not fresh_duals:
        y[:] = _duals(head, cost, Binv, m)
        _reduced(Ap, Ai, Ax, n, m, cost, y, d)
        _row_norms(Binv, m, w)
    for j in range(total):  # dual feasibility: boxed columns go to the bound their reduced cost asks for
        st = status[j]
        if st == BASIC or lo[j] == hi[j]:
            continue
        if d[j] < -tol_d:
            if not np.isfinite(hi[j]):
                return DUAL_INFEASIBLE, 0, 0.0
            status[j] = AT_UPPER
        elif d[j] > tol_d:
            if not np.isfinite(lo[j]):
                return DUAL_INFEASIBLE, 0, 0.0
            status[j] = AT_LOWER
    if x_valid:  # x_B follows the nonbasic columns that moved: x_B -= B^-1 M_j dx_j
        for j in range(total):
            st = status[j]
            if st == BASIC:
                continue
            v = lo[j] if st == AT_LOWER else hi[j] if st == AT_UPPER else 0.0
            dx = v - x[j]
            if dx == 0.0:
                continue
            x[j] = v
            if j < n:
                for p in range(Ap[j], Ap[j + 1]):
                    f = Ax[p] * dx
                    i = Ai[p]
                    for k in range(m):
                        x[head[k]] -= Binv[k, i] * f
            else:
                for k in range(m):
                    x[head[k]] += Binv[k, j - n] * dx
    else:
        _at_bounds(status, lo, hi, x, total)
        _primal(Ap, Ai, Ax, n, m, head, status, Binv, x)
    alpha = np.zeros(total)
    col = np.zeros(m)
    it = 0
    updates = 0
    obj = 0.0
    for j in range(total):  # c'x = d_N x_N at a basic solution
        if status[j] != BASIC:
            obj += d[j] * x[j]
    checked_cutoff = False
    cleanups = 0
    fresh = True  # x_B recomputed from B^-1 since the last pivot
    while True:
        # --- leaving row: the largest bound violation per steepest-edge weight -----------------------
        r = -1
        worst = 0.0
        score = 0.0
        for k in range(m):
            j = head[k]
            v = x[j]
            if v < lo[j] - tol_p * (1.0 + abs(lo[j])):
                e = lo[j] - v
            elif v > hi[j] + tol_p * (1.0 + abs(hi[j])):
                e = v - hi[j]
            else:
                continue
            if e * e > score * w[k]:  # steepest edge: e^2 / ||e_k' B^-1||^2
                score, worst, r = e * e / w[k], e, k
        if r < 0 and not fresh:
            _primal(Ap, Ai, Ax, n, m, head, status, Binv, x)  # the basic values once more from B^-1
            fresh = True
            continue
        if r < 0:
            bound = _bound(Ap, Ai, Ax, n, m, cost, lo, hi, head, y, d, tol_d)
            gap = 0.0  # complementarity: what the nonbasic columns on the wrong side leave between c'x and L(y)
            for j in range(total):
                st = status[j]
                if (st == AT_LOWER and d[j] < 0.0) or (st == AT_UPPER and d[j] > 0.0):
                    if np.isfinite(lo[j]) and np.isfinite(hi[j]):
                        gap += abs(d[j]) * (hi[j] - lo[j])
                    elif abs(d[j]) > tol_d:
                        gap = np.inf
                elif st == AT_ZERO and abs(d[j]) > tol_d:
                    gap = np.inf
            if gap <= GAP_TOL * (1.0 + abs(bound)):
                return OPTIMAL, it, bound
            # a duality gap: nonbasic columns on the side their (tolerated) reduced cost does not ask for,
            # over a wide range; flip the boxed ones and go on, give up on the others
            flipped = False
            for j in range(total):
                st = status[j]
                if st == BASIC or lo[j] == hi[j]:
                    continue
                if (st == AT_LOWER and d[j] < 0.0) or (st == AT_UPPER and d[j] > 0.0) or st == AT_ZERO:
                    if not (np.isfinite(lo[j]) and np.isfinite(hi[j])):
                        if abs(d[j]) > tol_d:
                            return STALLED, it, 0.0
                        continue  # within the tolerance, taken at its bound by the Lagrangian: no part of the gap
                    status[j] = AT_UPPER if d[j] < 0.0 else AT_LOWER
                    flipped = True
            cleanups += 1
            if not flipped or cleanups > CLEANUPS:
                return STALLED, it, 0.0
            _at_bounds(status, lo, hi, x, total)
            _primal(Ap, Ai, Ax, n, m, head, status, Binv, x)
            obj = bound
            continue
        if it >= max_iter:
            return LIMIT, it, 0.0
        leave = head[r]
        s = 1.0 if x[leave] < lo[leave] else -1.0
        delta = worst
        # --- pivot row: alpha_j = (e_r' B^-1 M)_j ---------------------------------------------------
        rho = Binv[r]
        for j in range(n):
            if status[j] == BASIC:
                alpha[j] = 0.0
                continue
            a = 0.0
            for p in range(Ap[j], Ap[j + 1]):
                a += rho[Ai[p]] * Ax[p]
            alpha[j] = a
        for i in range(m):
            alpha[n + i] = 0.0 if status[n + i] == BASIC else -rho[i]
        # --- Harris ratio test over the columns that keep d dual feasible as t grows --------------------
        theta_max = np.inf
        for j in range(total):
            st = status[j]
            if st == BASIC or lo[j] == hi[j]:
                continue
            a = s * alpha[j]
            if _eligible(st, a):
                t = (abs(d[j]) + tol_d) / abs(a)
                if t < theta_max:
                    theta_max = t
        if not np.isfinite(theta_max):
            # dual unbounded: the ray y - s t rho; its asymptotic slope proves infeasibility when positive
            slope = 0.0
            for j in range(total):
                e = s * alpha[j] if status[j] != BASIC else (s if j == leave else 0.0)
                if e == 0.0:
                    continue
                b = lo[j] if e > 0.0 else hi[j]
                if not np.isfinite(b):
                    if abs(e) <= ZERO:
                        continue
                    return STALLED, it, 0.0
                slope += e * b
            return INFEASIBLE, it, slope
        q = -1
        best = 0.0
        for j in range(total):
            st = status[j]
            if st == BASIC or lo[j] == hi[j]:
                continue
            a = s * alpha[j]
            if _eligible(st, a) and abs(d[j]) / abs(a) <= theta_max and abs(a) > best:
                best, q = abs(a), j
        t = abs(d[q]) / best
        # --- column of the entering variable: B^-1 M_q ----------------------------------------------
        if q < n:
            col[:] = 0.0
            for p in range(Ap[q], Ap[q + 1]):
                i = Ai[p]
                a = Ax[p]
                for k in range(m):
                    col[k] += Binv[k, i] * a
        else:
            for k in range(m):
                col[k] = -Binv[k, q - n]
        if abs(col[r] - alpha[q]) > 1e-7 * (1.0 + abs(alpha[q])) or abs(col[r]) < PIVOT_TOL:
            if updates == 0:
                return SINGULAR, it, 0.0
            if not _rebuild(Ap, Ai, Ax, n, m, cost, head, status, Binv, y, d, w, x):
                return SINGULAR, it, 0.0
            updates = 0
            continue
        # --- primal step: the leaving variable to its violated bound ---------------------------------
        bound = lo[leave] if s > 0 else hi[leave]
        theta = (x[leave] - bound) / col[r]
        for k in range(m):
            x[head[k]] -= theta * col[k]
        x[q] += theta
        x[leave] = bound
        # --- dual step: y - s t rho, d + s t alpha ------------------------------------------------------
        st_ = s * t
        for i in range(m):
            y[i] -= st_ * rho[i]
        for j in range(total):
            if status[j] != BASIC:
                d[j] += st_ * alpha[j]
        d[q] = 0.0
        d[leave] = st_
        obj += t * delta
        # --- basis change: one eta step on B^-1, the row norms with it ---------------------------------
        row = rho / col[r]
        Binv[r] = row
        w[r] = np.dot(row, row)
        for k in range(m):
            if k != r and col[k] != 0.0:
                f = col[k]
                Bk = Binv[k]
                acc = 0.0
                for i in range(m):
                    v = Bk[i] - f * row[i]
                    Bk[i] = v
                    acc += v * v
                w[k] = acc
        head[r] = q
        status[q] = BASIC
        status[leave] = AT_LOWER if s > 0 else AT_UPPER
        it += 1
        updates += 1
        fresh = False
        if updates >= REFACTOR:
            if not _rebuild(Ap, Ai, Ax, n, m, cost, head, status, Binv, y, d, w, x):
                return SINGULAR, it, 0.0
            updates = 0
        if obj >= cutoff and not checked_cutoff:
            # the running dual objective says the cutoff is passed: confirm with the exact Lagrangian
            bound_now = _bound(Ap, Ai, Ax, n, m, cost, lo, hi, head, y, d, tol_d)
            if bound_now >= cutoff:
                return CUT, it, bound_now
            checked_cutoff = True  # rounding: check again only at the end


def refactor(Ap, Ai, Ax, n: int, m: int, head: np.ndarray, Binv: np.ndarray) -> float:
    """Recompute ``B^-1`` of the basis ``head`` in place; returns the residual of :func:`_refactor`."""
    return float(_refactor(Ap, Ai, Ax, n, m, head, Binv))


def status_from_highs(col_status, row_status) -> np.ndarray:
    """Our column statuses (structurals, then logicals) of a ``HighsBasis``'s."""
    return status_from_codes(np.array([int(v.value) for v in col_status] + [int(v.value) for v in row_status]))


def status_from_codes(codes: np.ndarray) -> np.ndarray:
    """Our column statuses of HiGHS basis status codes (``HighsBasisStatus`` values)."""
    return _FROM_HIGHS[np.asarray(codes, np.int64)]


class _Basis:
    """A kept basis in buffers from a pool (fresh ``m x m`` arrays cost page faults); the buffers go back to
    the pool when the basis is dropped. The pool outlives one LP: its buffers fit any LP up to their size."""

    __slots__ = ("head", "status", "Binv", "y", "d", "w", "x", "fresh", "x_valid", "_pool", "_bufs")

    def __init__(self, pool: list, m: int, total: int):
        self._pool = pool
        bufs = None
        for i in range(len(pool) - 1, -1, -1):
            if pool[i][0].size >= m and pool[i][1].size >= total:
                bufs = pool.pop(i)
                break
        if bufs is None:
            cap = m + m // 8 + 8
            bufs = (np.empty(cap, np.int64), np.empty(cap + total - m, np.int8), np.empty(cap * cap))
        self._bufs = bufs
        self.head, self.status, self.Binv = bufs[0][:m], bufs[1][:total], bufs[2][:m * m].reshape(m, m)
        self.y, self.d, self.w, self.x = np.empty(m), np.empty(total), np.empty(m), np.empty(total)

    def __del__(self):
        self._pool.append(self._bufs)


class DenseDualLp:
    """One LP ``min c'x, row_lo <= A x <= row_hi, lo <= x <= hi`` (``A`` as CSC arrays) for :func:`solve`: its
    bounds, the basis ``(head, status, B^-1)`` and the point. ``snapshot`` / ``restore`` copy a basis (a node's
    parent basis is a few pivots from the node's)."""

    def __init__(self, indptr, indices, data, cost, lo, hi, row_lo, row_hi, tol_p: float = 1e-9,
                 tol_d: float = 1e-9, pool: list | None = None):
        self.Ap = np.asarray(indptr, np.int64)
        self.Ai = np.asarray(indices, np.int64)
        self.Ax = np.asarray(data, float)
        self.n, self.m = len(self.Ap) - 1, len(row_lo)
        self.cost = np.concatenate([np.asarray(cost, float), np.zeros(self.m)])
        self.lo = np.concatenate([np.asarray(lo, float), np.asarray(row_lo, float)])
        self.hi = np.concatenate([np.asarray(hi, float), np.asarray(row_hi, float)])
        self.head = np.zeros(self.m, np.int64)
        self.status = np.full(self.n + self.m, AT_LOWER, np.int8)
        self.Binv = np.zeros((self.m, self.m))
        self.x = np.zeros(self.n + self.m)
        self.d = np.zeros(self.n + self.m)
        self.y = np.zeros(self.m)
        self.w = np.ones(self.m)
        self.fresh = False  # y, d, w belong to the loaded basis
        self.x_valid = False  # x is the loaded basis's point (at the last solve's bounds)
        self.tol_p, self.tol_d = tol_p, tol_d
        self.ready = False  # a basis is loaded
        self._pool = [] if pool is None else pool  # free (head, status, B^-1) buffers for snapshots

    def set_column_bounds(self, lo: np.ndarray, hi: np.ndarray) -> None:
        self.lo[:self.n], self.hi[:self.n] = lo, hi

    def load_basis(self, status: np.ndarray) -> bool:
        """Take the basis of ``status`` (its ``BASIC`` columns, logicals ``n + i``, in any order); ``False``
        (and no basis) when it has not ``n + m`` entries with ``m`` basic, or is singular."""
        status = np.asarray(status)
        head = np.flatnonzero(status == BASIC)
        if status.shape != (self.n + self.m,) or head.size != self.m:
            self.ready = self.fresh = self.x_valid = False
            return False
        self.head[:] = head
        self.status[:] = status
        try:
            err = refactor(self.Ap, self.Ai, self.Ax, self.n, self.m, self.head, self.Binv)
        except np.linalg.LinAlgError:  # numba's inv raises on a singular matrix
            err = np.inf
        self.ready = bool(err <= 1e-6)
        self.fresh = self.x_valid = False
        return self.ready

    def snapshot(self) -> _Basis:
        """A copy of the basis, in a buffer from this LP's pool (fresh ``m x m`` arrays cost page faults)."""
        b = _Basis(self._pool, self.m, self.n + self.m)
        b.head[:], b.status[:], b.Binv[:, :] = self.head, self.status, self.Binv
        b.y[:], b.d[:], b.w[:], b.x[:] = self.y, self.d, self.w, self.x
        b.fresh, b.x_valid = self.fresh, self.x_valid
        return b

    def restore(self, snap: _Basis) -> None:
        self.head[:], self.status[:], self.Binv[:, :] = snap.head, snap.status, snap.Binv
        self.y[:], self.d[:], self.w[:], self.x[:] = snap.y, snap.d, snap.w, snap.x
        self.ready, self.fresh, self.x_valid = True, snap.fresh, snap.x_valid

    def solve(self, cutoff: float = np.inf, max_iter: int = 10_000) -> tuple[int, int, float]:
        """``(code, iterations, bound)`` of :func:`solve` from the loaded basis; the point is ``x[:n]``,
        the reduced costs ``d[:n]``."""
        try:
            code, it, bound = solve(self.Ap, self.Ai, self.Ax, self.n, self.m, self.cost, self.lo, self.hi, self.head,
                                    self.status, self.Binv, self.y, self.d, self.w, self.x, self.fresh, self.x_valid,
                                    float(cutoff), int(max_iter), self.tol_p, self.tol_d)
        except np.linalg.LinAlgError:  # a singular basis met by a recomputation of B^-1
            code, it, bound = SINGULAR, 0, 0.0
        self.fresh = self.x_valid = True
        if code in (SINGULAR, STALLED, DUAL_INFEASIBLE):
            self.ready = self.fresh = self.x_valid = False
        return int(code), int(it), float(bound)


def warm() -> None:
    """Compile (or load from numba's cache) the kernels on a one-row LP, outside any timed solve."""
    lp = DenseDualLp(np.array([0, 1]), np.array([0]), np.array([1.0]), [1.0], [0.0], [1.0], [0.5], [np.inf])
    if lp.load_basis(np.array([AT_LOWER, BASIC], np.int8)):
        lp.solve()
