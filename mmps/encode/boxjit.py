"""Compiled interval arithmetic of :mod:`mmps.encode.tighten` (numba, cached on disk).

The range of an affine row ``b + sum_t a_t z_{c_t}`` over a box is ``b + sum_t min/max(a_t lo, a_t hi)``
(a zero coefficient contributing 0), summed exactly as :func:`mmps.expr.affine.box_range` sums it:
numpy's pairwise summation (:func:`_pairwise`), starting from ``0``. So every range here is the same
float as ``box_range``'s for the same row and box (tested bit for bit), and every max, min and
comparison after it is exact: the tightening's M, bounds and fixings are the ones the per-max numpy
functions give.

A row table is ``(A, C, N, b)``: row ``r`` has the coefficients ``A[r, :N[r]]`` of the variables
``z[C[r, :N[r]]]`` (in the order its function lists them) and the constant ``b[r]``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: numpy's unrolled block and the largest block it sums without splitting (``PW_BLOCKSIZE``)
_UNROLL, _BLOCK = 8, 128


@njit(cache=True)
def _block(t, start, n):
    """numpy's ``pairwise_sum`` of a run of at most ``_BLOCK`` values: one by one below ``_UNROLL``, else
    ``_UNROLL`` running sums added as a tree, then the rest one by one."""
    if n < _UNROLL:
        res = -0.0
        for i in range(n):
            res += t[start + i]
        return res
    r = t[start: start + _UNROLL].copy()
    i = _UNROLL
    while i < n - n % _UNROLL:
        for j in range(_UNROLL):
            r[j] += t[start + i + j]
        i += _UNROLL
    res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]))
    while i < n:
        res += t[start + i]
        i += 1
    return res


@njit(cache=True)
def _pairwise(t, start, n):
    """``t[start:start + n].sum()`` as numpy adds it (after its initial ``0``): a longer run than
    ``_BLOCK`` is halved (the first half a multiple of ``_UNROLL`` long) and the halves' sums added.
    numpy recurses; the same tree is walked here with an explicit stack (numba's disk cache does not
    reload a recursive function)."""
    if n <= _BLOCK:
        return _block(t, start, n)
    S, L, phase, left = np.empty(64, np.int64), np.empty(64, np.int64), np.zeros(64, np.int64), np.empty(64)
    depth, S[0], L[0], ret = 0, start, n, 0.0
    while depth >= 0:
        s, m = S[depth], L[depth]
        h = m // 2 - (m // 2) % _UNROLL
        if phase[depth] == 0 and m <= _BLOCK:  # a leaf: its sum goes to the parent
            ret = _block(t, s, m)
            depth -= 1
        elif phase[depth] == 0:  # the first half
            phase[depth] = 1
            depth += 1
            S[depth], L[depth], phase[depth] = s, h, 0
        elif phase[depth] == 1:  # the first half's sum kept, the second half
            left[depth], phase[depth] = ret, 2
            depth += 1
            S[depth], L[depth], phase[depth] = s + h, m - h, 0
        else:
            ret = left[depth] + ret
            depth -= 1
    return ret


def row_table(blocks) -> tuple[np.ndarray, ...]:
    """The row table ``(A, C, N, b)`` from blocks ``(A (r, n_i), b (r,), index (n_i,))`` of rows over the
    variables ``z[index]``. A row over fewer than ``_UNROLL`` variables keeps only its nonzero
    coefficients: numpy adds those one by one, and leaving out a zero term changes no sum (but the sign
    of a zero, which the kernels' ``0 +`` settles); a longer row keeps every position (numpy's pairwise
    blocks depend on them)."""
    width = max(len(idx) for _, _, idx in blocks)
    R = sum(len(b) for _, b, _ in blocks)
    A, C, N = np.zeros((R, width)), np.zeros((R, width), np.int64), np.zeros(R, np.int64)
    r = 0
    for rows, _, idx in blocks:
        idx = np.asarray(idx, np.int64)
        for row in np.asarray(rows, float):
            keep = np.flatnonzero(row) if len(idx) < _UNROLL else np.arange(len(idx))
            N[r] = keep.size
            A[r, : keep.size], C[r, : keep.size] = row[keep], idx[keep]
            r += 1
    return A, C, N, np.concatenate([np.asarray(b, float) for _, b, _ in blocks])


@njit(cache=True, inline="always")
def _max(a, b):
    """``np.maximum`` of two floats (NaN-propagating), without its ufunc call."""
    return a if (a >= b or a != a) else b


@njit(cache=True, inline="always")
def _min(a, b):
    """``np.minimum`` of two floats (NaN-propagating)."""
    return a if (a <= b or a != a) else b


@njit(cache=True)
def row_ranges(A, C, N, b, lo, hi, lb, ub):
    """``lb[r], ub[r]``: the range of every row of the table over the box ``[lo, hi]`` (full ``z``). A
    zero coefficient's term is left out (``box_range`` adds ``0``: the same sum, but for the sign of a
    zero, which its ``0 +`` settles)."""
    tmin = np.zeros(A.shape[1])
    tmax = np.zeros(A.shape[1])
    for r in range(A.shape[0]):
        n = N[r]
        smin, smax = -0.0, -0.0
        for t in range(n):
            a = A[r, t]
            if a != 0.0:
                p, q = a * lo[C[r, t]], a * hi[C[r, t]]
                tmin[t], tmax[t] = _min(p, q), _max(p, q)
            else:
                tmin[t], tmax[t] = 0.0, 0.0
            smin, smax = smin + tmin[t], smax + tmax[t]
        if n >= _UNROLL:  # numpy's pairwise order; below _UNROLL it adds one by one, as above
            smin, smax = _pairwise(tmin, 0, n), _pairwise(tmax, 0, n)
        lb[r] = b[r] + (0.0 + smin)
        ub[r] = b[r] + (0.0 + smax)


@njit(cache=True)
def difference_range(lb, ub, p0, P, m0, Q, d0):
    """The enclosure of :func:`mmps.encode.tighten.function_range` of ``max_i p_i - max_j m_j`` from its
    rows' ranges: the modes ``p_i`` at ``p0 + i``, ``m_j`` at ``m0 + j``, the differences ``p_i - m_j`` at
    ``d0 + i Q + j``: ``[max(max lb(p) - max ub(m), max_i min_j lb(p_i - m_j)), min(max ub(p) - max lb(m),
    min_j max_i ub(p_i - m_j))]`` (every reduction NaN-propagating, as numpy's)."""
    plb, pub, mlb, mub = -np.inf, -np.inf, -np.inf, -np.inf
    for i in range(P):
        plb, pub = _max(plb, lb[p0 + i]), _max(pub, ub[p0 + i])
    for j in range(Q):
        mlb, mub = _max(mlb, lb[m0 + j]), _max(mub, ub[m0 + j])
    dl, du = -np.inf, np.inf
    for i in range(P):
        low = np.inf
        for j in range(Q):
            low = _min(low, lb[d0 + i * Q + j])
        dl = _max(dl, low)
    for j in range(Q):
        high = -np.inf
        for i in range(P):
            high = _max(high, ub[d0 + i * Q + j])
        du = _min(du, high)
    return _max(plb - mub, dl), _min(pub - mlb, du)


@njit(cache=True)
def function_ranges(F, lb, ub, out_lo, out_hi):
    """:func:`difference_range` of every function ``s``, ``F[s] = (p0, P, m0, Q, d0)``."""
    for s in range(F.shape[0]):
        out_lo[s], out_hi[s] = difference_range(lb, ub, F[s, 0], F[s, 1], F[s, 2], F[s, 3], F[s, 4])


@njit(cache=True)
def next_box(lb, ub, k, offset, x_lo, x_hi, Xlo, Xhi, broken):
    """Box ``k + 1`` from the ranges ``[lb, ub]`` of step ``k``: shifted by ``offset[k]`` (an empty
    ``offset``: none), clipped to the declared ``[x_lo[k+1], x_hi[k+1]]``; where it is empty, this and
    every later box is the declared one. Returns the first such step (``broken``, unchanged if none)."""
    nx = Xlo.shape[1]
    if broken > k:
        empty = False
        for s in range(nx):
            lo, hi = lb[s], ub[s]
            if offset.shape[0]:
                lo, hi = lo + offset[k, s], hi + offset[k, s]
            Xlo[k + 1, s], Xhi[k + 1, s] = _max(lo, x_lo[k + 1, s]), _min(hi, x_hi[k + 1, s])
            empty |= Xlo[k + 1, s] > Xhi[k + 1, s]
        if not empty:
            return broken
        broken = k + 1
    Xlo[k + 1], Xhi[k + 1] = x_lo[k + 1], x_hi[k + 1]
    return broken


@njit(cache=True)
def propagate(A, C, N, b, F, U_lo, U_hi, offset, x_lo, x_hi, Xlo, Xhi, first, horizon):
    """Boxes ``first + 1 .. horizon`` from box ``first`` (:meth:`Propagator.boxes`), the inputs of step ``k`` in
    ``[U_lo[k], U_hi[k]]`` (``(horizon, nu)``); returns ``broken``."""
    nx, nu = Xlo.shape[1], U_lo.shape[1]
    zlo, zhi = np.empty(nx + nu), np.empty(nx + nu)
    lb, ub = np.empty(A.shape[0]), np.empty(A.shape[0])
    flo, fhi = np.empty(nx), np.empty(nx)
    broken = horizon + 1
    for k in range(first, horizon):
        if broken > k:
            zlo[:nx], zhi[:nx] = Xlo[k], Xhi[k]
            zlo[nx:], zhi[nx:] = U_lo[k], U_hi[k]
            row_ranges(A, C, N, b, zlo, zhi, lb, ub)
            function_ranges(F, lb, ub, flo, fhi)
        broken = next_box(flo, fhi, k, offset, x_lo, x_hi, Xlo, Xhi, broken)
    return broken


@njit(cache=True)
def stack_tighten(A, C, N, b, Zlo, Zhi, k0, z_index, counts, fixable, tol, fix,
                  y_lb, y_ub, M, d_ub, fixed_steps, box_lo, box_hi):
    """Steps ``k0..`` of a :class:`mmps.encode.tighten._Stack`: the ranges of its rows (modes ``(G, P)``
    then pairwise differences ``phi_j - phi_i`` at ``(g, i, j)``, then the constraint sides' rows) over
    the boxes ``Zlo[k], Zhi[k]`` (full ``z``), and from them ``y`` bounds, ``M_i = max(max_j ub(phi_j -
    phi_i), 0)`` (0 for padding), with ``fix`` the mode fixings ``lb(phi_j - phi_i) > tol`` (never every
    mode of a max) and the boxes over ``z_index``. Returns the rows' ranges ``(K, rows)`` (the sides')."""
    K, R = Zlo.shape[0] - k0, A.shape[0]
    G, P = counts.shape[0], M.shape[2]
    LB, UB = np.empty((K, R)), np.empty((K, R))
    for kk in range(K):
        k = k0 + kk
        lb, ub = LB[kk], UB[kk]
        row_ranges(A, C, N, b, Zlo[k], Zhi[k], lb, ub)
        for t in range(z_index.shape[0]):
            box_lo[k, t], box_hi[k, t] = Zlo[k, z_index[t]], Zhi[k, z_index[t]]
        fixed = 0
        for g in range(G):
            c = counts[g]
            ylo, yhi = -np.inf, -np.inf
            for i in range(c):
                ylo, yhi = _max(ylo, lb[g * P + i]), _max(yhi, ub[g * P + i])
            y_lb[k, g], y_ub[k, g] = ylo, yhi
            every = True
            for i in range(P):
                m, dom = 0.0, i >= c
                for j in range(c):
                    r = G * P + (g * P + i) * P + j
                    if i < c:
                        m = _max(m, ub[r])
                    dom |= lb[r] > tol
                M[k, g, i] = m
                if fix:
                    d_ub[k, g, i] = 0.0 if dom else 1.0
                every &= dom
            if fix and every:  # cannot happen for exact arithmetic; keep every mode rather than none
                d_ub[k, g] = 1.0
            for i in range(P):
                if fix and fixable[g, i] and d_ub[k, g, i] == 0.0:
                    fixed += 1
        fixed_steps[k] = fixed
    return LB, UB


@njit(cache=True)
def write_stack(y, y_lb, y_ub, M, b, data_src, data_tgt, hi_src, hi_tgt, d_src, d_tgt, d_ub, fix,
                col_lb, col_ub, data, row_hi):
    """Every step's ``y`` bounds, M coefficients, ``hi`` row bounds ``b_i + M_i`` and (``fix``) mode
    binaries' upper bounds into the model arrays (flat ``(target, source)`` pairs of the stack; ``b``
    of shape ``(G, P)``, the sources index ``(Np, G, P)``)."""
    Mf, yl, yu, du, bf = M.ravel(), y_lb.ravel(), y_ub.ravel(), d_ub.ravel(), b.ravel()
    GP = bf.shape[0]
    for t in range(y.shape[0]):
        col_lb[y[t]], col_ub[y[t]] = yl[t], yu[t]
    for t in range(data_src.shape[0]):
        data[data_tgt[t]] = Mf[data_src[t]]
    for t in range(hi_src.shape[0]):
        row_hi[hi_tgt[t]] = bf[hi_src[t] % GP] + Mf[hi_src[t]]
    if fix:
        for t in range(d_src.shape[0]):
            col_ub[d_tgt[t]] = du[d_src[t]]


@njit(cache=True)
def relax_sides(LB, UB, k0, side_rows, g_lo, g_hi, tol, lower, upper, p_hi_rows, m_hi_rows, p_lo_rows, m_lo_rows,
                p_lo_b, m_lo_b, row_lo, row_hi):
    """The MMPS constraints ``g = max(P+) - max(P-)`` of a stack (``side_rows[c] = (at, p, q, gp, gm)``):
    the range of each over the boxes of steps ``k0..`` from the stack's rows (:func:`difference_range`:
    the modes of ``P+`` at ``gp..``, of ``P-`` at ``gm..``, the differences ``p_i - m_j`` at ``at + i q +
    j``), which of its sides each implies, and every step's rows: those of an implied side get an
    infinite bound (:class:`mmps.encode.tighten._ConstraintSides`; row arrays ``(S, Np, P)`` padded with
    ``-1``)."""
    for c in range(side_rows.shape[0]):
        at, p, q, gp, gm = side_rows[c]
        for kk in range(LB.shape[0]):
            k = k0 + kk
            glb, gub = difference_range(LB[kk], UB[kk], gp, p, gm, q, at)
            lower[c, k] = glb >= g_lo[c, k] + tol * (1 + abs(g_lo[c, k]))
            upper[c, k] = gub <= g_hi[c, k] - tol * (1 + abs(g_hi[c, k]))
        for k in range(lower.shape[1]):
            for t in range(p_hi_rows.shape[2]):
                if lower[c, k] and p_hi_rows[c, k, t] >= 0:
                    row_hi[p_hi_rows[c, k, t]] = np.inf
                if p_lo_rows[c, k, t] >= 0:
                    row_lo[p_lo_rows[c, k, t]] = -np.inf if upper[c, k] else p_lo_b[c, k, t]
            for t in range(m_hi_rows.shape[2]):
                if upper[c, k] and m_hi_rows[c, k, t] >= 0:
                    row_hi[m_hi_rows[c, k, t]] = np.inf
                if m_lo_rows[c, k, t] >= 0:
                    row_lo[m_lo_rows[c, k, t]] = -np.inf if lower[c, k] else m_lo_b[c, k, t]


@njit(cache=True)
def tighten_stack(A, C, N, b, Zlo, Zhi, k0, z_index, counts, fixable, tol, fix, y_lb, y_ub, M, d_ub, fixed_steps,
                  box_lo, box_hi, y, bm, data_src, data_tgt, hi_src, hi_tgt, d_src, d_tgt, side_rows, g_lo, g_hi,
                  lower, upper, p_hi_rows, m_hi_rows, p_lo_rows, m_lo_rows, p_lo_b, m_lo_b, col_lb, col_ub, data,
                  row_lo, row_hi):
    """One update of a stack in one call: :func:`stack_tighten`, :func:`write_stack` and
    :func:`relax_sides` (the sides after the M they relax)."""
    LB, UB = stack_tighten(A, C, N, b, Zlo, Zhi, k0, z_index, counts, fixable, tol, fix, y_lb, y_ub, M, d_ub,
                           fixed_steps, box_lo, box_hi)
    write_stack(y, y_lb, y_ub, M, bm, data_src, data_tgt, hi_src, hi_tgt, d_src, d_tgt, d_ub, fix, col_lb, col_ub,
                data, row_hi)
    relax_sides(LB, UB, k0, side_rows, g_lo, g_hi, 1e-9, lower, upper, p_hi_rows, m_hi_rows, p_lo_rows, m_lo_rows,
                p_lo_b, m_lo_b, row_lo, row_hi)


@njit(cache=True)
def objective_boxes(cost, col_lb, ex_cols, xref, offset, cutoff, lo, hi):
    """:meth:`mmps.encode.tighten.MpcTightener.objective_boxes` into ``lo``/``hi`` ``(Np + 1, nx)``;
    ``False`` (nothing written) where the objective is not a sum of nonnegative terms."""
    if not np.isfinite(cutoff):
        return False
    for j in range(cost.shape[0]):
        if cost[j] < 0 or (cost[j] != 0 and col_lb[j] < 0):
            return False
    slack = max(cutoff - offset, 0.0)
    slack += 1e-7 * (1.0 + abs(slack))  # the solvers' feasibility tolerance on the incumbent's rows
    lo[0], hi[0] = -np.inf, np.inf
    for k in range(ex_cols.shape[0]):
        for s in range(ex_cols.shape[1]):
            theta = cost[ex_cols[k, s]]
            half = slack / theta if theta > 0 else np.inf
            lo[k + 1, s], hi[k + 1, s] = xref[k, s] - half, xref[k, s] + half
    return True


@njit(cache=True)
def cuts(lo, hi, Xlo, Xhi):
    """Whether the boxes ``[lo, hi]`` cut ``[Xlo, Xhi]`` at some step ``>= 1``."""
    for k in range(1, lo.shape[0]):
        for s in range(lo.shape[1]):
            if lo[k, s] > Xlo[k, s] or hi[k, s] < Xhi[k, s]:
                return True
    return False


@njit(cache=True)
def cut_boxes(x_lo, x_hi, lo, hi, Rlo, Rhi, broken):
    """The declared boxes ``x_lo``/``x_hi`` ``(nx,)`` intersected with the objective boxes, in place of
    ``lo``/``hi``; returns the first step ``j >= 1`` whose box these change against the raw boxes
    ``Rlo``/``Rhi`` of the plain pass (``max(max(lb, x_lo), ob_lo) = max(lb, max(x_lo, ob_lo))``
    exactly, so the steps before it keep theirs; a step set to the declared box, ``>= broken``, gets
    the narrower one now; ``Np + 1``: none)."""
    first = lo.shape[0]
    for k in range(lo.shape[0]):
        for s in range(lo.shape[1]):
            lo[k, s], hi[k, s] = _max(x_lo[s], lo[k, s]), _min(x_hi[s], hi[k, s])
            if k >= 1 and first == lo.shape[0] and (lo[k, s] > Rlo[k, s] or hi[k, s] < Rhi[k, s] or k >= broken):
                first = k
    return first


@njit(cache=True)
def padded(Rlo, Rhi, x0, U_lo, U_hi, Xlo, Xhi, Zlo, Zhi):
    """``Xlo``/``Xhi``: the boxes ``Rlo``/``Rhi`` widened by ``1e-9 (1 + |lo| + |hi|)`` (the float rounding
    of the interval sums), step 0 the point ``x0``; ``Zlo``/``Zhi`` ``(Np, n)``: the boxes of ``z(k) =
    (x(k), u(k))``, ``u(k)`` in ``[U_lo[k], U_hi[k]]``."""
    nx = Xlo.shape[1]
    for k in range(Xlo.shape[0]):
        for s in range(nx):
            pad = 1e-9 * (1.0 + abs(Rlo[k, s]) + abs(Rhi[k, s]))
            Xlo[k, s], Xhi[k, s] = (x0[s], x0[s]) if k == 0 else (Rlo[k, s] - pad, Rhi[k, s] + pad)
    for k in range(Zlo.shape[0]):
        Zlo[k, :nx], Zhi[k, :nx] = Xlo[k], Xhi[k]
        Zlo[k, nx:], Zhi[k, nx:] = U_lo[k], U_hi[k]


@njit(cache=True)
def state_bounds(Xlo, Xhi, x_lo, x_hi, cols, write, col_lb, col_ub):
    """With ``write``, the bounds of the ``x(1..Np)`` columns ``cols`` set to the boxes within the declared
    ones; returns the mean box width as a share of the declared width (``box_share``, summed as numpy's
    ``mean``)."""
    Np, nx = cols.shape
    share = np.empty(Np * nx)
    for k in range(Np):
        for s in range(nx):
            if write:
                col_lb[cols[k, s]] = _max(Xlo[k + 1, s], x_lo[s])
                col_ub[cols[k, s]] = _min(Xhi[k + 1, s], x_hi[s])
            w = (Xhi[k + 1, s] - Xlo[k + 1, s]) / (x_hi[s] - x_lo[s] if x_hi[s] > x_lo[s] else 1.0)
            share[k * nx + s] = _min(_max(w, 0.0), 1.0)
    return (0.0 + _pairwise(share, 0, Np * nx)) / (Np * nx)


@njit(cache=True)
def total(a):
    """``a.sum()`` of a contiguous array, as numpy sums it."""
    f = a.ravel()
    return 0.0 + _pairwise(f, 0, f.shape[0])


def warm() -> None:
    """Compile the kernels (or load them from numba's cache) for the argument types the tightener passes,
    on a one-row problem, so that no control step pays it."""
    f1, f2, f3 = np.zeros(1), np.zeros((1, 1)), np.zeros((1, 1, 1))
    i1, i2, j2 = np.zeros(1, np.int64), np.zeros((1, 1), np.int64), np.zeros((1, 1), np.int32)
    b2 = np.zeros((1, 1), bool)
    table = (f2, i2, np.ones(1, np.int64), f1)
    propagate(*table, np.zeros((1, 5), np.int64), f2, f2, f2, f2, f2, np.zeros((2, 1)), np.zeros((2, 1)), 1, 1)
    i3 = np.zeros((1, 1, 1), np.int64)
    tighten_stack(*table, f2, f2, 0, i1, i1, b2, 1e-9, True, f2, f2, f3, f3, i1, f2, f2, i1, f2, i1, i1, i1, i1, i1,
                  i1, np.zeros((0, 5), np.int64), f2, f2, b2, b2, i3, i3, i3, i3, f3, f3, f1, f1, f1, f1, f1)
    objective_boxes(f1, f1, j2, f2, 0.0, np.inf, f2, f2)
    cuts(f2, f2, f2, f2)
    cut_boxes(f1, f1, f2, f2, f2, f2, 1)
    padded(f2, f2, f1, f2, f2, f2, f2, f2, f2)
    state_bounds(f2, f2, f1, f1, j2, False, f1, f1)
    total(f3)
