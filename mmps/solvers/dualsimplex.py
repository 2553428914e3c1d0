"""A bounded dual simplex for the small, warm-started node LPs of :mod:`mmps.solvers.modebb` (numba-compiled).

The LP ``min c'x  s.t.  row_lo <= A x <= row_hi,  lo <= x <= hi`` in computational form: the ``m`` logicals
``s = A x`` are columns ``n .. n+m-1`` of ``M = [A  -I]``, ``M z = 0`` with ``z = (x, s)`` boxed by
``(lo, row_lo), (hi, row_hi)``. A basis is a set ``S`` of basic structurals and ``L`` of rows whose logical is
basic; with ``R`` the other rows (``|R| = |S|``) the basis inverse is carried by the dense inverse of its
structural kernel alone, ``K = A[R, S]^-1``: ``B z = b`` is ``z_S = K b_R``, ``z_L = A[L, S] z_S - b_L``, and
``B' y = c_B`` is ``y_R = K' c_S``, ``y_L = 0``. ``K`` is a few hundred square at most and a pivot changes it
by one rank-one step (a row of ``A[R, S]`` replaced, a column replaced, or the kernel grown or shrunk by one
when a logical leaves or enters); it is recomputed from the basis after ``REFACTOR`` pivots or when the pivot
element from the row and from the column disagree.

A node differs from its parent in column bounds only, so the parent's optimal basis stays dual feasible
(boxed columns flip to the bound their reduced cost asks for) and the dual simplex goes on from it:
the leaving row by its infeasibility over a weight (the squared row norms of ``B^-1``, exact at every
recomputation and updated in between as dual Devex does, ``w_k = max(w_k, (alpha_qk / alpha_qr)^2 w_r)``: the
exact recurrence needs ``B^-1 rho``, a dense product with ``K``, at every pivot), Harris's two-pass ratio test.

What the search may rely on, whatever the arithmetic's rounding: a node's *bound* is the Lagrangian
``L(y) = sum_j min(d_j lo_j, d_j hi_j)`` over every column of ``M`` (``d = c - M'y``, recomputed from ``y``;
an infinite bound replaced by a finite stand-in that holds at an optimum,
:func:`mmps.solvers.presolve.implied_bounds`), a lower bound on the LP for any ``y``; a node is *cut* only
when that bound reaches the cutoff; it is *infeasible* only when the dual ray's asymptotic slope
``sum_j min(e_j lo_j, e_j hi_j)`` is positive; an *optimum* only when the columns leave less than
``GAP_TOL`` between the point's objective and ``L(y)``. A gap left by reduced costs on the wrong side of
their bound (Harris's tolerance leaves them) is closed by flipping boxed columns or, for a column without
a finite range, by a primal simplex pivot bringing it into the basis. Anything else the kernel cannot
settle is reported (``DUAL_INFEASIBLE``, ``STALLED``, ``SINGULAR``) for the caller to solve another way.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from mmps.solvers.presolve import implied_bounds

#: floating-point liberties for the kernels: reassociation (vectorized sums), never the no-inf / no-NaN ones
#: (infinite bounds are data here)
FAST = {"reassoc", "contract", "nsz", "arcp"}
#: kernel return codes
OPTIMAL, CUT, INFEASIBLE, LIMIT, DUAL_INFEASIBLE, STALLED, SINGULAR = range(7)
#: column status
BASIC, AT_LOWER, AT_UPPER, AT_ZERO = 0, 1, 2, 3
#: entries of :attr:`DenseDualLp.flags`: a basis is loaded; ``y, d, w`` are its; ``x`` is its point (at the
#: last solve's bounds); pivots since ``K`` was last computed from the basis
READY, FRESH, X_VALID, UPDATES = 0, 1, 2, 3
#: an optimum is declared when the complementarity gap (nonbasic columns on the side their reduced cost
#: does not ask for, times their range) is within this (relative) of the bound ``L(y)``
GAP_TOL = 1e-10
#: rounds of bound flips that close such a gap before the LP is handed back
CLEANUPS = 5
#: primal simplex pivots that close such a gap on unboxed columns before the LP is handed back
PRIMAL_CLEANUPS = 20
#: HiGHS's basis status codes (kLower 0, kBasic 1, kUpper 2, kZero 3) of ours, indexed by our status
HIGHS_STATUS = np.array([1, 0, 2, 3], np.int8)
#: ours of HiGHS's (kNonbasic 4 as a free nonbasic at zero)
_FROM_HIGHS = np.array([AT_LOWER, BASIC, AT_UPPER, AT_ZERO, AT_ZERO], np.int8)
#: pivots between two recomputations of the kernel inverse, at least (or |S|, the kernel's order)
REFACTOR = 60
#: the rounding of the Lagrangian's sum, per unit of the magnitude of its terms (a few units of double precision)
ROUNDING = 1e-15
#: a reduced cost or ray entry this small counts as 0 against an infinite bound
ZERO = 1e-12
#: a dual ray proves an LP infeasible when its asymptotic slope exceeds this (the callers' test of ``INFEASIBLE``)
INFEASIBLE_SLOPE = 1e-9
#: smallest pivot magnitude the ratio test accepts
PIVOT_TOL = 1e-9
#: floor of the entering row's weight ``w_r / piv^2`` (rounding can take it to 0)
MIN_WEIGHT = 1e-12


# --- the kernel inverse K = A[R, S]^-1 and what it gives --------------------------------------------
@njit(cache=True, fastmath=FAST)
def _factor(Ap, Ai, Ax, n, m, status, K, Sc, Rr, posS, posR, dim):
    """The partition of ``status`` (``Sc``: the basic structurals, ``Rr``: the rows whose logical is
    nonbasic, ``posS`` / ``posR`` their places, -1 elsewhere) and ``K = A[Rr, Sc]^-1``; returns the residual
    ``max |K (A[R, S] v) - v|`` of a fixed vector (``inf`` when the partition is not a basis)."""
    s = 0
    for j in range(n):
        posS[j] = -1
        if status[j] == BASIC:
            if s >= K.shape[0]:
                return np.inf
            Sc[s] = j
            posS[j] = s
            s += 1
    r = 0
    for i in range(m):
        posR[i] = -1
        if status[n + i] != BASIC:
            if r >= s:
                return np.inf
            Rr[r] = i
            posR[i] = r
            r += 1
    if r != s:
        return np.inf
    dim[0] = s
    if s == 0:
        return 0.0
    A1 = np.zeros((s, s))
    for t in range(s):
        j = Sc[t]
        for p in range(Ap[j], Ap[j + 1]):
            u = posR[Ai[p]]
            if u >= 0:
                A1[u, t] = Ax[p]
    W = np.linalg.inv(A1)
    K[:s, :s] = W
    v = np.sin(np.arange(s) + 1.0)
    return np.abs(W @ (A1 @ v) - v).max()


@njit(cache=True, fastmath=FAST)
def _kernel_times(K, s, b, out):
    """``out = K b`` (length ``s``)."""
    for t in range(s):
        acc = 0.0
        Kt = K[t]
        for u in range(s):
            acc += Kt[u] * b[u]
        out[t] = acc


@njit(cache=True, fastmath=FAST)
def _logical_part(Ap, Ai, Ax, m, Sc, posR, s, zS, zL):
    """``zL[i] = A[i, S] zS`` for the rows ``i`` whose logical is basic."""
    for i in range(m):
        if posR[i] < 0:
            zL[i] = 0.0
    for t in range(s):
        z = zS[t]
        if z != 0.0:
            j = Sc[t]
            for p in range(Ap[j], Ap[j + 1]):
                i = Ai[p]
                if posR[i] < 0:
                    zL[i] += Ax[p] * z


@njit(cache=True, fastmath=FAST)
def _column(Ap, Ai, Ax, n, m, q, K, Sc, posR, s, cS, cL):
    """``B^-1 M_q``: ``cS[t]`` for the structural ``Sc[t]``, ``cL[i]`` for the logical of a row in ``L``."""
    if q < n:
        for t in range(s):
            cS[t] = 0.0
        for p in range(Ap[q], Ap[q + 1]):
            u = posR[Ai[p]]
            if u >= 0:
                a = Ax[p]
                for t in range(s):
                    cS[t] += K[t, u] * a
        _logical_part(Ap, Ai, Ax, m, Sc, posR, s, cS, cL)
        for p in range(Ap[q], Ap[q + 1]):
            i = Ai[p]
            if posR[i] < 0:
                cL[i] -= Ax[p]
    else:  # M_q = -e_i with i in R
        u = posR[q - n]
        for t in range(s):
            cS[t] = -K[t, u]
        _logical_part(Ap, Ai, Ax, m, Sc, posR, s, cS, cL)


@njit(cache=True, fastmath=FAST)
def _row_times_kernel(Rp, Rj, Rx, i, K, posS, s, out):
    """``out = A[i, S] K`` (length ``s``): the logical of row ``i``'s row of ``B^-1`` on ``R``."""
    for u in range(s):
        out[u] = 0.0
    for p in range(Rp[i], Rp[i + 1]):
        t = posS[Rj[p]]
        if t >= 0:
            a = Rx[p]
            Kt = K[t]
            for u in range(s):
                out[u] += a * Kt[u]


@njit(cache=True, fastmath=FAST)
def _row(Rp, Rj, Rx, n, m, leave, K, Rr, posS, s, rhoR, rho):
    """``rho = e_r' B^-1`` of the basic column ``leave`` over the rows (``rhoR``: its entries on ``R``)."""
    for i in range(m):
        rho[i] = 0.0
    if leave < n:
        Kt = K[posS[leave]]
        for u in range(s):
            rhoR[u] = Kt[u]
    else:  # the logical of row i: [A[i, S] K, -e_i]
        i = leave - n
        _row_times_kernel(Rp, Rj, Rx, i, K, posS, s, rhoR)
        rho[i] = -1.0
    for u in range(s):
        rho[Rr[u]] = rhoR[u]


@njit(cache=True, fastmath=FAST)
def _rank_one(K, s, p, q):
    """``K += p q'`` on the leading ``s x s`` block."""
    for t in range(s):
        f = p[t]
        if f != 0.0:
            Kt = K[t]
            for u in range(s):
                Kt[u] += f * q[u]


@njit(cache=True, fastmath=FAST)
def _change_basis(n, leave, q, K, Sc, Rr, posS, posR, dim, cS, cL, rhoR, tp, tq):
    """``K`` and the partition after ``q`` replaces ``leave`` (``cS, cL``: ``B^-1 M_q``; ``rhoR``: the leaving
    row on ``R``): a column of ``A[R, S]`` replaced, the kernel shrunk (a logical enters), grown (a logical
    leaves) or a row replaced (both logicals)."""
    s = dim[0]
    if leave < n:
        tr = posS[leave]
        if q < n:  # structural for structural: K' = K - (cS - e_tr) K[tr] / cS[tr]
            piv = cS[tr]
            for u in range(s):
                tq[u] = K[tr, u]
            for t in range(s):
                tp[t] = -cS[t] / piv
            tp[tr] = (1.0 - piv) / piv
            _rank_one(K, s, tp, tq)
            Sc[tr] = q
            posS[q] = tr
        else:  # the logical of row i enters: row i and structural `leave` leave the kernel
            i = q - n
            ui = posR[i]
            kv = K[tr, ui]
            for t in range(s):
                tp[t] = -K[t, ui] / kv
            for u in range(s):
                tq[u] = K[tr, u]
            _rank_one(K, s, tp, tq)
            last = s - 1
            if tr != last:
                for u in range(s):
                    K[tr, u] = K[last, u]
                Sc[tr] = Sc[last]
                posS[Sc[tr]] = tr
            if ui != last:
                for t in range(last):
                    K[t, ui] = K[t, last]
                Rr[ui] = Rr[last]
                posR[Rr[ui]] = ui
            posR[i] = -1
            dim[0] = last
        posS[leave] = -1
        return
    i0 = leave - n
    if q < n:  # a logical leaves for a structural: the bordered inverse, Schur complement -cL[i0]
        sigma = -cL[i0]
        for t in range(s):
            tp[t] = cS[t] / sigma
        _rank_one(K, s, tp, rhoR)
        for t in range(s):
            K[t, s] = -tp[t]
        for u in range(s):
            K[s, u] = -rhoR[u] / sigma
        K[s, s] = 1.0 / sigma
        Sc[s] = q
        posS[q] = s
        Rr[s] = i0
        posR[i0] = s
        dim[0] = s + 1
        return
    i1 = q - n  # logical for logical: row i1 of A[R, S] becomes row i0 (Sherman-Morrison)
    u1 = posR[i1]
    piv = rhoR[u1]
    for t in range(s):
        tp[t] = -K[t, u1] / piv
    for u in range(s):
        tq[u] = rhoR[u]
    tq[u1] -= 1.0
    _rank_one(K, s, tp, tq)
    Rr[u1] = i0
    posR[i0] = u1
    posR[i1] = -1


@njit(cache=True, fastmath=FAST)
def _basic_logicals(Rp, Rj, Rx, n, m, posR, x):
    """The basic logicals from their definition, ``s_i = A[i, :] x``."""
    for i in range(m):
        if posR[i] < 0:
            acc = 0.0
            for p in range(Rp[i], Rp[i + 1]):
                acc += Rx[p] * x[Rj[p]]
            x[n + i] = acc


@njit(cache=True, fastmath=FAST)
def _primal(Ap, Ai, Ax, Rp, Rj, Rx, n, m, status, K, Sc, Rr, posR, s, x):
    """Basic values from the nonbasic ones: ``A[R, S] x_S = s_R - A[R, N] x_N``, then the basic logicals."""
    v = np.zeros(m)
    for j in range(n):
        if status[j] != BASIC and x[j] != 0.0:
            for p in range(Ap[j], Ap[j + 1]):
                v[Ai[p]] += Ax[p] * x[j]
    b = np.empty(s)
    for u in range(s):
        i = Rr[u]
        b[u] = x[n + i] - v[i]
    xs = np.empty(s)
    _kernel_times(K, s, b, xs)
    for t in range(s):  # one step of iterative refinement: K is an updated inverse, exact only to its drift
        j = Sc[t]
        for p in range(Ap[j], Ap[j + 1]):
            u = posR[Ai[p]]
            if u >= 0:
                b[u] -= Ax[p] * xs[t]
    dx = np.empty(s)
    _kernel_times(K, s, b, dx)
    for t in range(s):
        x[Sc[t]] = xs[t] + dx[t]
    _basic_logicals(Rp, Rj, Rx, n, m, posR, x)


@njit(cache=True, fastmath=FAST)
def _pivot_row(Rp, Rj, Rx, n, m, Rr, s, leave, rho, alpha, nz, n_nz, mark, stamp):
    """``alpha_j = (e_r' B^-1 M)_j`` over the columns of ``M = [A  -I]`` (meaningful for the nonbasic ones), by rows:
    ``rho`` is zero outside the kernel's rows ``R`` and the leaving logical's row, so only those rows' entries
    are summed. ``alpha`` holds the last pivot row, nonzero only on its ``nz[:n_nz]``: those are cleared first.
    The columns the new one may be nonzero on go to ``nz`` (once each: ``mark`` takes ``stamp``); returns their
    count."""
    for t in range(n_nz):
        alpha[nz[t]] = 0.0
    k = 0
    for u in range(s + 1):
        if u < s:
            i = Rr[u]
        elif leave >= n:
            i = leave - n
        else:
            break
        v = rho[i]
        if v == 0.0:
            continue
        for p in range(Rp[i], Rp[i + 1]):
            j = Rj[p]
            alpha[j] += v * Rx[p]
            if mark[j] != stamp:
                mark[j] = stamp
                nz[k] = j
                k += 1
        alpha[n + i] = -v
        nz[k] = n + i
        k += 1
    return k


@njit(cache=True, fastmath=FAST)
def _ray_entry(Ap, Ai, Ax, n, j, rho):
    """``(rho' M)_j`` for a basic column: 1 for the leaving one and 0 for the others only with an exact
    ``B^-1``; the ray's slope takes it as computed, so that a proof of infeasibility never rests on ``K``."""
    if j >= n:
        return -rho[j - n]
    acc = 0.0
    for p in range(Ap[j], Ap[j + 1]):
        acc += rho[Ai[p]] * Ax[p]
    return acc


@njit(cache=True, fastmath=FAST)
def _primal_ratio(Ap, Ai, Ax, n, m, q, up, K, Sc, posR, s, lo, hi, x, cS, cL, tol_p):
    """The basic column that leaves when the nonbasic ``q`` enters moving up (``up``) or down, by Harris's
    two-pass primal ratio test on ``x_B - t c`` (``c = sign B^-1 M_q``, into ``cS, cL``); ``(leave, sgn)`` with
    ``sgn`` +1 when it leaves at its lower bound, -1 at its upper; ``(-1, 0)`` when no basic column limits it."""
    _column(Ap, Ai, Ax, n, m, q, K, Sc, posR, s, cS, cL)
    sign = 1.0 if up else -1.0
    cols, ent = np.empty(s + m, np.int64), np.empty(s + m)  # the basic columns and their entries of sign c
    nb = 0
    for t in range(s + m):
        if t < s:
            cols[nb], ent[nb] = Sc[t], sign * cS[t]
        elif posR[t - s] < 0:
            cols[nb], ent[nb] = n + t - s, sign * cL[t - s]
        else:
            continue
        nb += 1
    theta_max = np.inf
    for b in range(nb):
        j, e = cols[b], ent[b]
        if e > PIVOT_TOL and np.isfinite(lo[j]):
            theta_max = min(theta_max, (x[j] - lo[j] + tol_p * (1.0 + abs(lo[j]))) / e)
        elif e < -PIVOT_TOL and np.isfinite(hi[j]):
            theta_max = min(theta_max, (hi[j] + tol_p * (1.0 + abs(hi[j])) - x[j]) / -e)
    if not np.isfinite(theta_max):
        return -1, 0.0
    leave, sgn, best = -1, 0.0, 0.0
    for b in range(nb):
        j, e = cols[b], ent[b]
        if e > PIVOT_TOL and np.isfinite(lo[j]) and max(x[j] - lo[j], 0.0) / e <= theta_max and e > best:
            leave, sgn, best = j, 1.0, e
        elif e < -PIVOT_TOL and np.isfinite(hi[j]) and max(hi[j] - x[j], 0.0) / -e <= theta_max and -e > best:
            leave, sgn, best = j, -1.0, -e
    return leave, sgn


@njit(cache=True, fastmath=FAST)
def _tight_rows_hold(Rp, Rj, Rx, n, m, posR, x, tol_p):
    """Whether every row whose logical is nonbasic has ``A[i, :] x`` at that logical's value (to ``tol_p``
    relative): the point's feasibility where it rests on ``K`` being the inverse."""
    for i in range(m):
        if posR[i] >= 0:
            acc = 0.0
            for p in range(Rp[i], Rp[i + 1]):
                acc += Rx[p] * x[Rj[p]]
            if abs(acc - x[n + i]) > tol_p * (1.0 + abs(x[n + i])):
                return False
    return True


@njit(cache=True, fastmath=FAST)
def _duals(m, cost, K, Sc, Rr, s, y):
    """``y_R = K' c_S``, ``y_L = 0``."""
    for i in range(m):
        y[i] = 0.0
    for t in range(s):
        c = cost[Sc[t]]
        if c != 0.0:
            Kt = K[t]
            for u in range(s):
                y[Rr[u]] += c * Kt[u]


@njit(cache=True, fastmath=FAST)
def _weights(Rp, Rj, Rx, n, m, K, Sc, posS, posR, s, w):
    """Exact steepest-edge weights: ``||K[t]||^2`` for the structural ``Sc[t]``, ``1 + ||A[i, S] K||^2`` for
    the logical of row ``i`` in ``L``."""
    for t in range(s):
        Kt = K[t]
        acc = 0.0
        for u in range(s):
            acc += Kt[u] * Kt[u]
        w[Sc[t]] = acc
    row = np.empty(s)
    for i in range(m):
        if posR[i] < 0:
            _row_times_kernel(Rp, Rj, Rx, i, K, posS, s, row)
            w[n + i] = 1.0 + np.dot(row, row)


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
def _lagrangian_bound(j, dj, lo, hi, ilo, ihi):
    """The bound of column ``j`` its term ``min(d_j lo_j, d_j hi_j)`` takes for ``d_j = dj``: the one ``dj`` leans
    on, its stand-in when that is infinite (infinite still when the stand-in is)."""
    b = lo[j] if dj > 0.0 else hi[j]
    if not np.isfinite(b):
        b = ilo[j] if dj > 0.0 else ihi[j]
    return b


@njit(cache=True, fastmath=FAST)
def _lagrangian(d, x, lo, hi, ilo, ihi, status, total, tol_d):
    """``(L(y), gap)``: ``L(y) = sum_j min(d_j lo_j, d_j hi_j)``, an infinite bound replaced by its stand-in ``ilo,
    ihi`` (a bound that holds at some optimum, :func:`mmps.solvers.presolve.implied_bounds`), and the
    complementarity gap ``c'x - L(y)`` summed column by column, ``d_j (x_j - b_j)`` (the basic columns' at the
    rounding of ``y``, the nonbasic ones' on the wrong side of their reduced cost); ``(-inf, inf)`` when some
    ``d_j`` leans on a bound infinite in both. Two reduced costs count as 0 there: a basic column's up to
    ``tol_d`` (0 in exact arithmetic; what is left is the rounding of ``y``), a nonbasic column's up to
    ``ZERO``. (Counting a nonbasic one up to the dual tolerance, as HiGHS's duals would, let a node bound pass
    the LP's optimum by ``tol_d`` times the column's range, seen at 1e-7 relative on F-BMP's fixed-mode LPs.)
    The bound is lowered, and the gap widened, by the sum's rounding, ``ROUNDING sum_j |d_j b_j|``."""
    bound = gap = size = 0.0
    for j in range(total):
        dj = d[j]
        if dj == 0.0:
            continue
        b = _lagrangian_bound(j, dj, lo, hi, ilo, ihi)
        if not np.isfinite(b):
            if abs(dj) > (tol_d if status[j] == BASIC else ZERO):
                return -np.inf, np.inf
            continue
        t = dj * b
        bound += t
        size += abs(t)
        gap += dj * (x[j] - b)
    slack = ROUNDING * size  # the sum's own rounding: terms of 1e9 summing to 2 leave it 1e-7 uncertain
    return bound - slack, gap + slack


@njit(cache=True, fastmath=FAST)
def _eligible(st, a):
    """Whether a nonbasic column with status ``st`` limits the dual step when its reduced cost moves by
    ``t a`` (``t >= 0``): it would leave the sign its bound asks for."""
    return (st == AT_LOWER and a < -PIVOT_TOL) or (st == AT_UPPER and a > PIVOT_TOL) or \
        (st == AT_ZERO and abs(a) > PIVOT_TOL)


@njit(cache=True, fastmath=FAST)
def _rebuild(Ap, Ai, Ax, Rp, Rj, Rx, n, m, cost, status, K, Sc, Rr, posS, posR, dim, y, d, w, x):
    """``K`` recomputed from the basis, and with it the weights, the basic values, the duals and the
    reduced costs; ``False`` when the basis is near singular."""
    if _factor(Ap, Ai, Ax, n, m, status, K, Sc, Rr, posS, posR, dim) > 1e-6:
        return False
    s = dim[0]
    _weights(Rp, Rj, Rx, n, m, K, Sc, posS, posR, s, w)
    _primal(Ap, Ai, Ax, Rp, Rj, Rx, n, m, status, K, Sc, Rr, posR, s, x)
    _duals(m, cost, K, Sc, Rr, s, y)
    _reduced(Ap, Ai, Ax, n, m, cost, y, d)
    return True


@njit(cache=True, fastmath=FAST)
def _refine_duals(Ap, Ai, Ax, cost, K, Sc, Rr, s, y):
    """One step of iterative refinement on ``y_R``: ``y_R += K' (c_S - A[:, S]' y)``."""
    r = np.empty(s)
    for t in range(s):
        j = Sc[t]
        acc = cost[j]
        for p in range(Ap[j], Ap[j + 1]):
            acc -= Ax[p] * y[Ai[p]]
        r[t] = acc
    for t in range(s):
        if r[t] != 0.0:
            Kt = K[t]
            for u in range(s):
                y[Rr[u]] += r[t] * Kt[u]


@njit(cache=True, fastmath=FAST)
def _bound(Ap, Ai, Ax, n, m, cost, lo, hi, ilo, ihi, status, K, Sc, Rr, s, y, d, x, tol_d):
    """:func:`_lagrangian` (``L(y)`` and the gap at ``x``) over every column at the basis's duals ``y = B^-T c_B``
    recomputed from ``K`` (the updated ones drift), ``d`` recomputed from ``y``: valid for any ``y``, and tight
    at an optimal basis."""
    _duals(m, cost, K, Sc, Rr, s, y)
    _refine_duals(Ap, Ai, Ax, cost, K, Sc, Rr, s, y)
    _reduced(Ap, Ai, Ax, n, m, cost, y, d)
    return _lagrangian(d, x, lo, hi, ilo, ihi, status, n + m, tol_d)


@njit(cache=True, fastmath=FAST)
def _infeasibility(x, lo, hi, j, tol_p):
    """How far the basic ``x_j`` is outside its bounds (0 inside, to ``tol_p`` relative)."""
    v = x[j]
    if v < lo[j] - tol_p * (1.0 + abs(lo[j])):
        return lo[j] - v
    if v > hi[j] + tol_p * (1.0 + abs(hi[j])):
        return v - hi[j]
    return 0.0


@njit(cache=True, fastmath=FAST)
def solve(Ap, Ai, Ax, Rp, Rj, Rx, n, m, cost, lo, hi, ilo, ihi, status, K, Sc, Rr, posS, posR, dim, y, d, w, x,
          flags, cutoff, max_iter, tol_p, tol_d):
    """:func:`_iterate` with the basis's ``flags``: after it ``y, d, w`` and ``x`` are the basis's, unless it
    gave the basis up (``SINGULAR``, ``STALLED``, ``DUAL_INFEASIBLE``: no basis is loaded then)."""
    code, it, bound = _iterate(Ap, Ai, Ax, Rp, Rj, Rx, n, m, cost, lo, hi, ilo, ihi, status, K, Sc, Rr, posS, posR,
                               dim, y, d, w, x, flags, cutoff, max_iter, tol_p, tol_d)
    flags[FRESH] = flags[X_VALID] = 1
    if code in (SINGULAR, STALLED, DUAL_INFEASIBLE):
        flags[READY] = flags[FRESH] = flags[X_VALID] = 0
    return code, it, bound


@njit(cache=True, fastmath=FAST)
def _iterate(Ap, Ai, Ax, Rp, Rj, Rx, n, m, cost, lo, hi, ilo, ihi, status, K, Sc, Rr, posS, posR, dim, y, d, w, x,
             flags, cutoff, max_iter, tol_p, tol_d):
    """Dual simplex from the basis ``status`` with its kernel ``(K, Sc, Rr, posS, posR, dim)``, duals ``y``,
    reduced costs ``d`` and pricing weights ``w`` (recomputed first unless ``flags[FRESH]``) at
    bounds ``lo, hi`` (all ``n + m`` columns); ``flags[X_VALID]``: ``x`` is this basis's point at other bounds
    (only the moved columns are carried through ``K``); ``K`` is recomputed from the basis every ``REFACTOR``
    pivots, counted in ``flags[UPDATES]`` from one call to the next. Updates the basis, ``y, d, w`` and the
    point ``x`` in place. Returns ``(code, iterations, bound)``: ``bound`` is ``L(y)`` for ``OPTIMAL`` and
    ``CUT``, the ray slope for ``INFEASIBLE``."""
    total = n + m
    cap = K.shape[0]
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
    if not flags[FRESH]:
        s = dim[0]
        _duals(m, cost, K, Sc, Rr, s, y)
        _reduced(Ap, Ai, Ax, n, m, cost, y, d)
        _weights(Rp, Rj, Rx, n, m, K, Sc, posS, posR, s, w)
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
    if flags[X_VALID]:  # x_S follows the nonbasic columns that moved: x_S -= K (M_N dx_N)_R
        b = np.zeros(m)
        moved = False
        for j in range(total):
            st = status[j]
            if st == BASIC:
                continue
            v = lo[j] if st == AT_LOWER else hi[j] if st == AT_UPPER else 0.0
            dx = v - x[j]
            if dx == 0.0:
                continue
            x[j] = v
            moved = True
            if j < n:
                for p in range(Ap[j], Ap[j + 1]):
                    b[Ai[p]] += Ax[p] * dx
            else:
                b[j - n] -= dx
        if moved:
            s = dim[0]
            bR = np.empty(s)
            for u in range(s):
                bR[u] = b[Rr[u]]
            dS = np.empty(s)
            _kernel_times(K, s, bR, dS)
            for t in range(s):
                x[Sc[t]] -= dS[t]
            _basic_logicals(Rp, Rj, Rx, n, m, posR, x)
    else:
        _at_bounds(status, lo, hi, x, total)
        _primal(Ap, Ai, Ax, Rp, Rj, Rx, n, m, status, K, Sc, Rr, posR, dim[0], x)
    alpha = np.zeros(total)  # the pivot row, nonzero only on nz[:n_nz]
    nz = np.empty(total, np.int64)
    mark = np.full(total, -1, np.int64)
    n_nz = rows_priced = 0
    rho = np.zeros(m)
    rhoR = np.zeros(cap)
    cS = np.zeros(cap)
    cL = np.zeros(m)
    tp = np.zeros(cap)
    tq = np.zeros(cap)
    it = 0
    obj = 0.0
    for j in range(total):  # c'x = d_N x_N at a basic solution
        if status[j] != BASIC:
            obj += d[j] * x[j]
    checked_cutoff = False
    cleanups = 0
    rebuilt = False  # K recomputed because the point missed a tight row
    fresh = True  # x_B recomputed from K since the last pivot
    primal_pivots = 0  # cleanup pivots of the primal simplex (an unboxed column with a wrong-side reduced cost)
    t_dual = delta = step = 0.0
    q = -1
    while True:
        s = dim[0]
        primal = False
        # --- leaving column: the largest bound violation per pricing weight ----------------------------
        leave = -1
        worst = 0.0
        score = 0.0
        for t in range(s + m):
            if t < s:
                j = Sc[t]
            else:
                i = t - s
                if posR[i] >= 0:
                    continue
                j = n + i
            e = _infeasibility(x, lo, hi, j, tol_p)
            if e > 0.0 and e * e > score * w[j]:  # e^2 / w_r, w_r ~ ||e_r' B^-1||^2
                score, worst, leave = e * e / w[j], e, j
        if leave < 0 and not fresh:
            _primal(Ap, Ai, Ax, Rp, Rj, Rx, n, m, status, K, Sc, Rr, posR, s, x)  # once more from K
            fresh = True
            continue
        if leave < 0 and not _tight_rows_hold(Rp, Rj, Rx, n, m, posR, x, tol_p):
            if rebuilt:  # even from a recomputed K: the basis is too ill-conditioned to trust
                return STALLED, it, 0.0
            if not _rebuild(Ap, Ai, Ax, Rp, Rj, Rx, n, m, cost, status, K, Sc, Rr, posS, posR, dim, y, d, w, x):
                return SINGULAR, it, 0.0
            flags[UPDATES] = 0
            rebuilt = True
            continue
        if leave < 0:
            # the running duals first (L(y) holds for any y; a basic column's reduced cost against an infinite
            # bound only at ZERO, not at the rounding tolerated for y from K), then y from K, refined
            _reduced(Ap, Ai, Ax, n, m, cost, y, d)
            bound, gap = _lagrangian(d, x, lo, hi, ilo, ihi, status, total, ZERO)
            if not (np.isfinite(bound) and gap <= GAP_TOL * (1.0 + abs(bound))):
                bound, gap = _bound(Ap, Ai, Ax, n, m, cost, lo, hi, ilo, ihi, status, K, Sc, Rr, dim[0], y, d, x,
                                    tol_d)
            if np.isfinite(bound) and gap <= GAP_TOL * (1.0 + abs(bound)):
                return OPTIMAL, it, bound
            # a duality gap: nonbasic columns on the side their (tolerated) reduced cost does not ask for; the
            # boxed ones flip to their other bound, else the worst unboxed one enters the basis (a primal pivot)
            flipped = False
            enter, largest = -1, 0.0
            for j in range(total):
                st = status[j]
                if st == BASIC or lo[j] == hi[j]:
                    continue
                if (st == AT_LOWER and d[j] < 0.0) or (st == AT_UPPER and d[j] > 0.0) or st == AT_ZERO:
                    if not (np.isfinite(lo[j]) and np.isfinite(hi[j])):
                        # its part of the gap, over the stand-in bounds (a free column's below ZERO: none)
                        b = _lagrangian_bound(j, d[j], lo, hi, ilo, ihi)
                        part = d[j] * (x[j] - b) if np.isfinite(b) else (np.inf if abs(d[j]) > ZERO else 0.0)
                        if part > largest:
                            enter, largest = j, part
                        continue
                    status[j] = AT_UPPER if d[j] < 0.0 else AT_LOWER
                    flipped = True
            if flipped:
                cleanups += 1
                if cleanups > CLEANUPS:
                    return STALLED, it, 0.0
                _at_bounds(status, lo, hi, x, total)
                _primal(Ap, Ai, Ax, Rp, Rj, Rx, n, m, status, K, Sc, Rr, posR, s, x)
                obj = bound
                continue
            if enter < 0 or primal_pivots >= PRIMAL_CLEANUPS:
                return STALLED, it, 0.0
            primal_pivots += 1
            primal = True
            q = enter
            leave, sgn = _primal_ratio(Ap, Ai, Ax, n, m, q, d[q] < 0.0, K, Sc, posR, s, lo, hi, x, cS, cL, tol_p)
            if leave < 0:
                return STALLED, it, 0.0
            _row(Rp, Rj, Rx, n, m, leave, K, Rr, posS, s, rhoR, rho)
            n_nz = _pivot_row(Rp, Rj, Rx, n, m, Rr, s, leave, rho, alpha, nz, n_nz, mark, rows_priced)
            rows_priced += 1
            step = -d[q] / alpha[q]  # the dual step that zeroes d_q
        if it >= max_iter:
            return LIMIT, it, 0.0
        if not primal:  # a dual iteration: the leaving row's infeasibility, the entering column by the ratio test
            sgn = 1.0 if x[leave] < lo[leave] else -1.0
            delta = worst
            # --- pivot row: alpha_j = (e_r' B^-1 M)_j ---------------------------------------------------
            _row(Rp, Rj, Rx, n, m, leave, K, Rr, posS, s, rhoR, rho)
            n_nz = _pivot_row(Rp, Rj, Rx, n, m, Rr, s, leave, rho, alpha, nz, n_nz, mark, rows_priced)
            rows_priced += 1
            # --- Harris ratio test over the columns that keep d dual feasible as t grows --------------------
            theta_max = np.inf
            for t_ in range(n_nz):
                j = nz[t_]
                st = status[j]
                if st == BASIC or lo[j] == hi[j]:
                    continue
                a = sgn * alpha[j]
                if _eligible(st, a):
                    t = (abs(d[j]) + tol_d) / abs(a)
                    if t < theta_max:
                        theta_max = t
            if not np.isfinite(theta_max):
                # dual unbounded: the ray y - sgn t rho; its asymptotic slope proves infeasibility when positive
                slope = 0.0
                for j in range(total):
                    e = sgn * (alpha[j] if status[j] != BASIC else _ray_entry(Ap, Ai, Ax, n, j, rho))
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
            for t_ in range(n_nz):
                j = nz[t_]
                st = status[j]
                if st == BASIC or lo[j] == hi[j]:
                    continue
                a = sgn * alpha[j]
                if _eligible(st, a) and abs(d[j]) / abs(a) <= theta_max and abs(a) > best:
                    best, q = abs(a), j
            t_dual = abs(d[q]) / best
            step = sgn * t_dual
        # --- column of the entering variable: B^-1 M_q ----------------------------------------------
        _column(Ap, Ai, Ax, n, m, q, K, Sc, posR, s, cS, cL)
        piv = cS[posS[leave]] if leave < n else cL[leave - n]
        if abs(piv - alpha[q]) > 1e-7 * (1.0 + abs(alpha[q])) or abs(piv) < PIVOT_TOL:
            if flags[UPDATES] == 0:
                return SINGULAR, it, 0.0
            if not _rebuild(Ap, Ai, Ax, Rp, Rj, Rx, n, m, cost, status, K, Sc, Rr, posS, posR, dim, y, d, w, x):
                return SINGULAR, it, 0.0
            flags[UPDATES] = 0
            continue
        # --- pricing weights, dual Devex: w_k = max(w_k, (c_k / piv)^2 w_r); the entering column's row exactly ---
        wr = w[leave]
        for t in range(s):
            j = Sc[t]
            if j != leave and cS[t] != 0.0:
                f = cS[t] / piv
                w[j] = max(w[j], f * f * wr)
        for i in range(m):
            j = n + i
            if posR[i] < 0 and j != leave and cL[i] != 0.0:
                f = cL[i] / piv
                w[j] = max(w[j], f * f * wr)
        w[q] = max(wr / (piv * piv), MIN_WEIGHT)
        # --- primal step: the leaving variable to its violated bound ---------------------------------
        bound = lo[leave] if sgn > 0 else hi[leave]
        theta = (x[leave] - bound) / piv
        for t in range(s):
            x[Sc[t]] -= theta * cS[t]
        for i in range(m):
            if posR[i] < 0:
                x[n + i] -= theta * cL[i]
        x[q] += theta
        x[leave] = bound
        # --- dual step: y - sgn t rho, d + sgn t alpha --------------------------------------------------
        st_ = step
        for i in range(m):
            y[i] -= st_ * rho[i]
        for t_ in range(n_nz):
            j = nz[t_]
            if status[j] != BASIC:
                d[j] += st_ * alpha[j]
        d[q] = 0.0
        d[leave] = st_
        if not primal:
            obj += t_dual * delta
        # --- basis change: one rank-one step on K ------------------------------------------------------
        _change_basis(n, leave, q, K, Sc, Rr, posS, posR, dim, cS, cL, rhoR, tp, tq)
        status[q] = BASIC
        status[leave] = AT_LOWER if sgn > 0 else AT_UPPER
        it += 1
        flags[UPDATES] += 1
        fresh = False
        if flags[UPDATES] >= max(REFACTOR, dim[0]):  # a recomputation costs |S|^3, a pivot |S|^2
            if not _rebuild(Ap, Ai, Ax, Rp, Rj, Rx, n, m, cost, status, K, Sc, Rr, posS, posR, dim, y, d, w, x):
                return SINGULAR, it, 0.0
            flags[UPDATES] = 0
        if not primal and obj >= cutoff and not checked_cutoff:
            # the running dual objective says the cutoff is passed: confirm with the exact Lagrangian
            bound_now, _ = _bound(Ap, Ai, Ax, n, m, cost, lo, hi, ilo, ihi, status, K, Sc, Rr, dim[0], y, d, x,
                                  tol_d)
            if bound_now >= cutoff:
                return CUT, it, bound_now
            checked_cutoff = True  # rounding: check again only at the end


def refactor(lp: DenseDualLp) -> float:
    """Recompute the kernel inverse of ``lp``'s basis in place; returns the residual of :func:`_factor`."""
    return float(_factor(lp.Ap, lp.Ai, lp.Ax, lp.n, lp.m, lp.status, lp.K, lp.Sc, lp.Rr, lp.posS, lp.posR, lp.dim))


def status_from_highs(col_status, row_status) -> np.ndarray:
    """Our column statuses (structurals, then logicals) of a ``HighsBasis``'s."""
    return status_from_codes(np.array([int(v.value) for v in col_status] + [int(v.value) for v in row_status]))


def status_from_codes(codes: np.ndarray) -> np.ndarray:
    """Our column statuses of HiGHS basis status codes (``HighsBasisStatus`` values)."""
    return _FROM_HIGHS[np.asarray(codes, np.int64)]


class DenseDualLp:
    """One LP ``min c'x, row_lo <= A x <= row_hi, lo <= x <= hi`` (``A`` as CSC arrays) for :func:`solve`: its
    bounds, the basis (``status`` and its kernel inverse) and the point. ``snapshot`` / ``restore`` copy a basis
    (a node's parent basis is a few pivots from the node's)."""

    def __init__(self, indptr, indices, data, cost, lo, hi, row_lo, row_hi, tol_p: float = 1e-9,
                 tol_d: float = 1e-9):
        self.Ap = np.asarray(indptr, np.int64)
        self.Ai = np.asarray(indices, np.int64)
        self.Ax = np.asarray(data, float)
        self.n, self.m = len(self.Ap) - 1, len(row_lo)
        n, m = self.n, self.m
        order = np.argsort(self.Ai, kind="stable")  # the same matrix by rows
        self.Rp = np.concatenate([[0], np.cumsum(np.bincount(self.Ai, minlength=m))]).astype(np.int64)
        self.Rj = np.repeat(np.arange(n, dtype=np.int64), np.diff(self.Ap))[order]
        self.Rx = self.Ax[order]
        self.cost = np.concatenate([np.asarray(cost, float), np.zeros(m)])
        self.lo = np.concatenate([np.asarray(lo, float), np.asarray(row_lo, float)])
        self.hi = np.concatenate([np.asarray(hi, float), np.asarray(row_hi, float)])
        self.ilo, self.ihi = self.lo.copy(), self.hi.copy()  # stand-ins for the infinite bounds (:meth:`imply`)
        cap = min(n, m)
        self.status = np.full(n + m, AT_LOWER, np.int8)
        self.K = np.zeros((cap, cap))
        self.Sc, self.Rr = np.zeros(cap, np.int64), np.zeros(cap, np.int64)
        self.posS, self.posR = np.full(n, -1, np.int64), np.full(m, -1, np.int64)
        self.dim = np.zeros(1, np.int64)  # |S|, the kernel's order
        self.x = np.zeros(n + m)
        self.d = np.zeros(n + m)
        self.y = np.zeros(m)
        self.w = np.ones(n + m)
        self.flags = np.zeros(4, np.int64)  # READY, FRESH, X_VALID, UPDATES (shared with compiled callers)
        self.tol_p, self.tol_d = tol_p, tol_d

    ready = property(lambda self: bool(self.flags[READY]), lambda self, v: self.flags.__setitem__(READY, v))
    fresh = property(lambda self: bool(self.flags[FRESH]), lambda self, v: self.flags.__setitem__(FRESH, v))
    x_valid = property(lambda self: bool(self.flags[X_VALID]), lambda self, v: self.flags.__setitem__(X_VALID, v))

    def set_column_bounds(self, lo: np.ndarray, hi: np.ndarray) -> None:
        self.lo[:self.n], self.hi[:self.n] = lo, hi

    def imply(self) -> None:
        """Stand-ins for the infinite bounds at the current bounds, for the Lagrangian bound of this and of any
        LP whose bounds lie inside them (:func:`mmps.solvers.presolve.implied_bounds`)."""
        implied_bounds(self.Ap, self.Ai, self.Ax, self.Rp, self.Rj, self.Rx, self.n, self.m, self.cost, self.lo,
                       self.hi, self.ilo, self.ihi)

    def load_basis(self, status: np.ndarray) -> bool:
        """Take the basis of ``status`` (``m`` of its ``n + m`` entries ``BASIC``); ``False`` (and no basis)
        when it is not one, or is singular."""
        status = np.asarray(status)
        self.flags[:] = 0
        if status.shape != (self.n + self.m,) or np.count_nonzero(status == BASIC) != self.m:
            return False
        self.status[:] = status
        try:
            err = refactor(self)
        except np.linalg.LinAlgError:  # numba's inv raises on a singular matrix
            err = np.inf
        self.ready = bool(err <= 1e-6)
        return self.ready

    def snapshot(self) -> tuple:
        """A copy of the basis and what goes with it (duals, reduced costs, weights, point, flags)."""
        s = int(self.dim[0])
        return tuple(v.copy() for v in (self.status, self.Sc[:s], self.Rr[:s], self.posS, self.posR, self.K[:s, :s],
                                        self.dim, self.y, self.d, self.w, self.x, self.flags))

    def restore(self, snap: tuple) -> None:
        """Go back to a :meth:`snapshot`."""
        status, Sc, Rr, posS, posR, K, dim, y, d, w, x, flags = snap
        s = int(dim[0])
        self.status[:], self.Sc[:s], self.Rr[:s], self.posS[:], self.posR[:], self.K[:s, :s] = status, Sc, Rr, posS, \
            posR, K
        self.dim[:], self.y[:], self.d[:], self.w[:], self.x[:], self.flags[:] = dim, y, d, w, x, flags

    def solve(self, cutoff: float = np.inf, max_iter: int = 10_000) -> tuple[int, int, float]:
        """``(code, iterations, bound)`` of :func:`solve` from the loaded basis; the point is ``x[:n]``,
        the reduced costs ``d[:n]``."""
        try:
            code, it, bound = solve(self.Ap, self.Ai, self.Ax, self.Rp, self.Rj, self.Rx, self.n, self.m, self.cost,
                                    self.lo, self.hi, self.ilo, self.ihi, self.status, self.K, self.Sc, self.Rr,
                                    self.posS, self.posR,
                                    self.dim, self.y, self.d, self.w, self.x, self.flags, float(cutoff),
                                    int(max_iter), self.tol_p, self.tol_d)
        except np.linalg.LinAlgError:  # a singular basis met by a recomputation of K
            code, it, bound = SINGULAR, 0, 0.0
            self.flags[:] = 0
        return int(code), int(it), float(bound)


def warm() -> None:
    """Compile (or load from numba's cache) the kernels on a one-row LP, outside any timed solve."""
    lp = DenseDualLp(np.array([0, 1]), np.array([0]), np.array([1.0]), [1.0], [0.0], [1.0], [0.5], [np.inf])
    if lp.load_basis(np.array([AT_LOWER, BASIC], np.int8)):
        lp.solve()
