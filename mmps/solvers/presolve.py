"""Presolve steps of modebb's node LPs, each leaving the LP's optimum unchanged for every node box inside
the search's base box (node bounds move only integer columns, inside that box).

**Substitution.** An equality row ``a_i'x = b_i`` with a continuous, costless column ``j`` gives
``x_j = beta_j + Gamma_j x`` (``beta_j = b_i / a_ij``, ``Gamma_jk = -a_ik / a_ij`` for ``k != j``). Put into every
other row, it removes the column, and row ``i`` becomes the bound row ``lo_j - beta_j <= Gamma_j x <= hi_j -
beta_j`` (whose activity is ``x_j - beta_j``; a free row when ``x_j`` is free). A column is taken only when
it sits in one equality row alone and one per row, so no substituted column appears in another's
``Gamma``: the substitution is one pass over the rows and ``x_j`` comes back exactly from the others. On the
MMPS-MPC models these are the dynamics rows ``x(k+1) = y+ - y-``: fewer basic columns in the kernel.

**The l1 terms split.** A costly column ``e >= 0`` (cost ``w``) in just the rows ``x - s e <= r`` and ``x + s e >=
r`` (``s > 0``; the epigraph of ``w/s |x - r|``) with a costless continuous ``x`` becomes ``x = r + p - n``,
``s e = p + n``: ``p`` takes ``x``'s column (its entries, cost ``w/s``), ``n`` takes ``e``'s (``x``'s entries negated,
cost ``w/s``), the two rows go, and ``x in [lo, hi]`` becomes the bounds ``p in [(lo - r)+, (hi - r)+]``,
``n in [(r - hi)+, (r - lo)+]``, whose images ``r + p - n`` are exactly ``[lo, hi]``. An optimum has ``min(p, n) = 0``
where it matters, so the LP's optimum is unchanged. A term missing one row (it holds on the box) is split only
when the box puts ``x`` on that row's side of ``r``. In a basis ``x`` and ``e`` were both basic with one of the two
rows tight; now one of ``p, n`` is: one column fewer in the kernel per tracked term. A costless ``e`` without an
upper bound (a term weighted 0) meets its rows whatever ``x`` is: the rows go and ``e`` is filled in afterwards.

**Complements.** A one-hot row of two binaries, ``a d0 + a d1 = a``, gives ``d1 = 1 - d0``: ``d1``'s entries move onto
``d0`` (negated, ``a_r1`` into the row bounds) and the row goes. Node bounds fix binaries, so ``d1``'s bounds are
``d0``'s from then on: ``d0 in [max(lo0, 1 - hi1), min(hi0, 1 - lo1)]`` (empty: the node is infeasible), which
the node loop applies. Fractional, both were basic with the row tight; now ``d0`` alone is.

**Implied bounds.** The dense kernel's node bound is the Lagrangian ``L(y) = sum_j min(d_j lo_j, d_j hi_j)``;
a reduced cost a rounding error on the wrong side of an infinite bound makes it ``-inf`` (or, counted as
0, lets it pass the optimum by that error times how far the column can move). With a finite bound that
holds at every optimum of every node's LP in its place, the term is exact: a costly structural's is the
value its rows push it to at most, a logical's its row's activity over the base box with those
(:func:`implied_bounds`). They enter the Lagrangian only, never the simplex's bounds.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from numba import njit

#: a column is substituted only through a coefficient at least this share of its row's largest
PIVOT_SHARE = 0.01
#: entries this small relative to the largest term summed into them are rounding residues of a cancellation
RESIDUE = 1e-14
#: a stand-in bound is loosened by this, relative to the magnitudes it adds up
IMPLIED_MARGIN = 1e-9


#: the seed of :func:`merge_parallel`'s fixed random projection of a row
PROJECTION_SEED = 0


@lru_cache(maxsize=4)
def _projection(size: int) -> np.ndarray:
    """``size`` fixed weights in [1, 2) (a prefix of the same stream for every size)."""
    return np.random.default_rng(PROJECTION_SEED).uniform(1.0, 2.0, size)


def merge_parallel(indptr, indices, data, row_lo, row_hi):
    """Rows with exactly the same entries joined into one with the intersection of their bounds (a one-mode
    max's ``y >= phi`` and ``y <= phi`` with its binary fixed become the equality ``y = phi``): the CSR arrays
    and bounds of the kept rows (the first of each set), and which rows they are. Rows are sorted by a random
    projection of their entries; neighbours in that order are compared entry by entry."""
    n = int(indices.max()) + 1 if indices.size else 1
    weights = _projection(max(4096, 1 << (n - 1).bit_length()))
    lo, hi = np.array(row_lo, float), np.array(row_hi, float)
    keep = _merge(indptr, indices, data, lo, hi, weights)
    if keep.all():
        return indptr, indices, data, lo, hi, np.arange(lo.size)
    lens = np.diff(indptr)
    kept = np.flatnonzero(keep)
    take = np.repeat(keep, lens)
    return np.concatenate([[0], np.cumsum(lens[kept])]), indices[take], data[take], lo[kept], hi[kept], kept


@njit(cache=True)
def _merge(indptr, indices, data, lo, hi, weights):
    """The rows to keep; a dropped row's bounds intersected into those of the first row of its set (in place)."""
    m = lo.size
    sig = np.empty(m)
    for i in range(m):
        acc = 0.0
        for p in range(indptr[i], indptr[i + 1]):
            acc += data[p] * weights[indices[p]]
        sig[i] = acc
    order = np.argsort(sig, kind="mergesort")
    keep = np.ones(m, np.bool_)
    lead = order[0] if m else 0
    for t in range(1, m):
        a, b = order[t - 1], order[t]
        same = sig[a] == sig[b] and indptr[a + 1] - indptr[a] == indptr[b + 1] - indptr[b]
        if same:
            for q in range(indptr[b + 1] - indptr[b]):
                if indices[indptr[a] + q] != indices[indptr[b] + q] or data[indptr[a] + q] != data[indptr[b] + q]:
                    same = False
                    break
        if same:
            keep[b] = False
            lo[lead] = max(lo[lead], lo[b])
            hi[lead] = min(hi[lead], hi[b])
        else:
            lead = b
    return keep


@njit(cache=True)
def choose(indptr, indices, data, row_lo, row_hi, cost, integer):
    """Per row the column it substitutes out (-1: none): for an equality row of two or more entries, among its
    continuous costless columns in no other equality row with a coefficient at least ``PIVOT_SHARE`` of the
    row's largest, the one of least fill (Markowitz: its other rows times the row's other entries; then the
    larger coefficient)."""
    m, n = row_lo.size, cost.size
    eq = np.zeros(m, np.bool_)
    in_eq = np.zeros(n, np.int64)
    col_nnz = np.zeros(n, np.int64)
    for i in range(m):
        for p in range(indptr[i], indptr[i + 1]):
            col_nnz[indices[p]] += 1
        if np.isfinite(row_lo[i]) and row_lo[i] == row_hi[i] and indptr[i + 1] - indptr[i] >= 2:
            eq[i] = True
            for p in range(indptr[i], indptr[i + 1]):
                in_eq[indices[p]] += 1
    pick = np.full(m, -1, np.int64)
    for i in range(m):
        if not eq[i]:
            continue
        top = 0.0
        for p in range(indptr[i], indptr[i + 1]):
            top = max(top, abs(data[p]))
        others = indptr[i + 1] - indptr[i] - 1
        fill, best = -1, 0.0
        for p in range(indptr[i], indptr[i + 1]):
            j = indices[p]
            v = abs(data[p])
            if integer[j] or cost[j] != 0.0 or in_eq[j] != 1 or v < PIVOT_SHARE * top:
                continue
            f = (col_nnz[j] - 1) * others
            if fill < 0 or f < fill or (f == fill and v > best):
                fill, best, pick[i] = f, v, j
    return pick


@njit(cache=True)
def _add(i, c, v, mark, acc, scale, touched, nt):
    """``v`` into entry ``c`` of row ``i``'s accumulator (started when ``mark`` says it is another row's);
    returns how many entries the row has touched."""
    if mark[c] != i:
        mark[c], acc[c], scale[c] = i, 0.0, 0.0
        touched[nt] = c
        nt += 1
    acc[c] += v
    scale[c] = max(scale[c], abs(v))
    return nt


@njit(cache=True)
def substitute(indptr, indices, data, row_lo, row_hi, lo, hi, pick):
    """The LP ``row_lo <= A x <= row_hi`` (CSR) with the columns ``pick`` names substituted out
    (module docstring). Returns the reduced rows' CSR over the kept columns (``keep``: their old
    indices, in order) with its row bounds, and the substitution ``x[sub] = beta + G x[keep]`` (``G`` as
    CSR rows per substituted column, ``sub_row``: the row that defined it, which stays as its bound row)."""
    m, n = row_lo.size, lo.size
    col_sub = np.full(n, -1, np.int64)  # substituted column -> its place in sub
    n_sub = 0
    for i in range(m):
        if pick[i] >= 0:
            col_sub[pick[i]] = n_sub
            n_sub += 1
    new_col = np.full(n, -1, np.int64)
    keep = np.empty(n - n_sub, np.int64)
    t = 0
    for j in range(n):
        if col_sub[j] < 0:
            new_col[j] = t
            keep[t] = j
            t += 1
    sub = np.empty(n_sub, np.int64)
    sub_row = np.empty(n_sub, np.int64)
    beta = np.empty(n_sub)
    g_ptr = np.zeros(n_sub + 1, np.int64)
    g_idx = np.empty(data.size, np.int64)
    g_val = np.empty(data.size)
    q = 0
    for i in range(m):
        j = pick[i]
        if j < 0:
            continue
        s = col_sub[j]
        piv = 0.0
        for p in range(indptr[i], indptr[i + 1]):
            if indices[p] == j:
                piv = data[p]
        sub[s], sub_row[s], beta[s] = j, i, row_lo[i] / piv
        for p in range(indptr[i], indptr[i + 1]):
            if indices[p] != j:
                g_idx[q] = new_col[indices[p]]
                g_val[q] = -data[p] / piv
                q += 1
        g_ptr[s + 1] = q
    # the rows: each substituted entry a_rj adds a_rj * (beta_j + G_j x); the defining rows become bound rows
    acc = np.zeros(n - n_sub)
    scale = np.zeros(n - n_sub)  # the largest term summed into each entry, for the residue test
    mark = np.full(n - n_sub, -1, np.int64)
    touched = np.empty(n - n_sub, np.int64)
    out_ptr = np.zeros(m + 1, np.int64)
    out_idx = np.empty(data.size + q * 4 + 16, np.int64)
    out_val = np.empty(out_idx.size)
    rlo, rhi = row_lo.copy(), row_hi.copy()
    nnz = 0
    for i in range(m):
        nt = 0
        j0 = pick[i]
        if j0 >= 0:  # the bound row of the column it defines: lo_j - beta_j <= G_j x <= hi_j - beta_j
            s = col_sub[j0]
            rlo[i], rhi[i] = lo[j0] - beta[s], hi[j0] - beta[s]
            for p in range(g_ptr[s], g_ptr[s + 1]):
                nt = _add(i, g_idx[p], g_val[p], mark, acc, scale, touched, nt)
        else:
            for p in range(indptr[i], indptr[i + 1]):
                j = indices[p]
                a = data[p]
                s = col_sub[j]
                if s < 0:
                    nt = _add(i, new_col[j], a, mark, acc, scale, touched, nt)
                    continue
                rlo[i] -= a * beta[s]
                rhi[i] -= a * beta[s]
                for pp in range(g_ptr[s], g_ptr[s + 1]):
                    nt = _add(i, g_idx[pp], a * g_val[pp], mark, acc, scale, touched, nt)
        if nnz + nt > out_idx.size:
            grow = max(out_idx.size, nt) * 2
            out_idx = np.concatenate((out_idx, np.empty(grow, np.int64)))
            out_val = np.concatenate((out_val, np.empty(grow)))
        order = np.sort(touched[:nt])
        for c in order:
            if abs(acc[c]) > RESIDUE * scale[c]:
                out_idx[nnz] = c
                out_val[nnz] = acc[c]
                nnz += 1
        out_ptr[i + 1] = nnz
    return out_ptr, out_idx[:nnz], out_val[:nnz], rlo, rhi, keep, sub, sub_row, beta, g_ptr, g_idx[:q], g_val[:q]


@njit(cache=True)
def complement(indptr, indices, data, row_lo, row_hi, cost, lo, hi, integer):
    """The complements (module docstring) of the LP ``row_lo <= A x <= row_hi`` (CSR), bounds ``[lo, hi]``: every
    row ``a d0 + a d1 = a`` of two binaries in ``[0, 1]`` (``d1`` costless). Returns the new rows' CSR over the kept
    columns, their bounds, ``rows`` (the old indices of the rows kept), ``cols`` (of the columns kept) and the
    pairs ``(d0, d1)`` in old column indices."""
    m, n = row_lo.size, cost.size
    other = np.full(n, -1, np.int64)  # d1 -> d0
    drop = np.zeros(m, np.bool_)
    for i in range(m):
        if indptr[i + 1] - indptr[i] != 2:
            continue
        p = indptr[i]
        j0, j1, a = indices[p], indices[p + 1], data[p]
        if data[p + 1] != a or a == 0.0 or row_lo[i] != a or row_hi[i] != a or not (integer[j0] and integer[j1]):
            continue
        if lo[j0] != 0.0 or hi[j0] != 1.0 or lo[j1] != 0.0 or hi[j1] != 1.0 or cost[j1] != 0.0:
            continue
        if other[j0] >= 0 or other[j1] >= 0:
            continue
        other[j1] = j0
        other[j0] = j0  # taken (a column of one pair only)
        drop[i] = True
    keep_col = np.ones(n, np.bool_)
    for j in range(n):
        if other[j] >= 0 and other[j] != j:
            keep_col[j] = False
    cols = np.flatnonzero(keep_col)
    new_col = np.full(n, -1, np.int64)
    new_col[cols] = np.arange(cols.size)
    rows = np.flatnonzero(~drop)
    out_ptr = np.zeros(rows.size + 1, np.int64)
    out_idx = np.empty(indptr[m], np.int64)
    out_val = np.empty(indptr[m])
    rlo, rhi = row_lo[rows].copy(), row_hi[rows].copy()
    acc, scale = np.zeros(cols.size), np.zeros(cols.size)
    mark = np.full(cols.size, -1, np.int64)
    touched = np.empty(cols.size, np.int64)
    nnz = 0
    for t in range(rows.size):
        i = rows[t]
        nt = 0
        for q in range(indptr[i], indptr[i + 1]):
            j, v = indices[q], data[q]
            if not keep_col[j]:  # v d1 = v - v d0
                rlo[t] -= v
                rhi[t] -= v
                j, v = other[j], -v
            nt = _add(t, new_col[j], v, mark, acc, scale, touched, nt)
        for c in np.sort(touched[:nt]):
            if acc[c] != 0.0:
                out_idx[nnz], out_val[nnz] = c, acc[c]
                nnz += 1
        out_ptr[t + 1] = nnz
    d1 = np.flatnonzero(~keep_col)
    return out_ptr, out_idx[:nnz], out_val[:nnz], rlo, rhi, rows, cols, other[d1], d1


@njit(cache=True)
def split_l1(indptr, indices, data, row_lo, row_hi, cost, lo, hi, integer):
    """The l1 terms split (module docstring) of the LP ``row_lo <= A x <= row_hi`` (CSR), bounds ``[lo, hi]``.
    Returns the new rows' CSR, their bounds, ``keep`` (the old indices of the rows kept), the new cost and
    bounds, and the terms ``(jx, je, r, s, kind)`` (:func:`unsplit`)."""
    m, n = row_lo.size, cost.size
    c_nnz = np.zeros(n, np.int64)
    for q in range(indptr[m]):
        c_nnz[indices[q]] += 1
    c_rows = np.full((n, 2), -1, np.int64)  # the rows of each column in at most two rows
    for i in range(m):
        for q in range(indptr[i], indptr[i + 1]):
            j = indices[q]
            if c_nnz[j] <= 2:
                c_rows[j, 0 if c_rows[j, 0] < 0 else 1] = i
    partner = np.full(n, -1, np.int64)  # jx -> je of its term
    drop = np.zeros(m, np.bool_)
    t_x, t_e, t_r, t_s, t_k = np.empty(n, np.int64), np.empty(n, np.int64), np.empty(n), np.empty(n), \
        np.empty(n, np.int64)
    nt = 0
    for je in range(n):
        if integer[je] or cost[je] < 0.0 or lo[je] != 0.0 or c_nnz[je] == 0 or c_nnz[je] > 2:
            continue
        jx, ok, r, s, sides = -1, True, 0.0, 0.0, 0  # sides: 1 the upper row (x - s e <= r), 2 the lower
        for k in range(c_nnz[je]):
            i = c_rows[je, k]
            if indptr[i + 1] - indptr[i] != 2:
                ok = False
                break
            a = b = 0.0
            other = -1
            for q in range(indptr[i], indptr[i + 1]):
                if indices[q] == je:
                    b = data[q]
                else:
                    other, a = indices[q], data[q]
            if a == 0.0 or (jx >= 0 and other != jx):
                ok = False
                break
            jx = other
            t, low, high = b / a, row_lo[i] / a, row_hi[i] / a
            if a < 0.0:
                low, high = high, low
            if t < 0.0 and np.isinf(low) and low < 0.0 and np.isfinite(high):
                side, ri, si = 1, high, -t
            elif t > 0.0 and np.isinf(high) and high > 0.0 and np.isfinite(low):
                side, ri, si = 2, low, t
            else:
                ok = False
                break
            if sides & side or (sides and (ri != r or si != s)):
                ok = False
                break
            sides |= side
            r, s = ri, si
        if not ok or jx < 0:
            continue
        if cost[je] == 0.0:  # a costless e with no upper bound meets its rows whatever x is: they go
            if hi[je] == np.inf:
                t_x[nt], t_e[nt], t_r[nt], t_s[nt], t_k[nt] = jx, je, r, s, sides
                nt += 1
                for k in range(c_nnz[je]):
                    drop[c_rows[je, k]] = True
            continue
        if integer[jx] or cost[jx] != 0.0 or partner[jx] >= 0:
            continue
        if (sides == 2 and hi[jx] > r) or (sides == 1 and lo[jx] < r):
            continue  # the missing row does not hold on x's box: the term is one-sided there
        if hi[je] < max(hi[jx] - r, r - lo[jx]) / s:
            continue  # e's own upper bound would couple p and n
        partner[jx] = je
        t_x[nt], t_e[nt], t_r[nt], t_s[nt], t_k[nt] = jx, je, r, s, 0
        nt += 1
        for k in range(c_nnz[je]):
            drop[c_rows[je, k]] = True
    n_keep = m - drop.sum()
    keep = np.empty(n_keep, np.int64)
    out_ptr = np.zeros(n_keep + 1, np.int64)
    out_idx = np.empty(indptr[m] * 2, np.int64)
    out_val = np.empty(indptr[m] * 2)
    rlo, rhi = np.empty(n_keep), np.empty(n_keep)
    shift = np.zeros(n)
    for k in range(nt):
        if t_k[k] == 0:
            shift[t_x[k]] = t_r[k]
    t, nnz = 0, 0
    for i in range(m):
        if drop[i]:
            continue
        keep[t] = i
        rlo[t], rhi[t] = row_lo[i], row_hi[i]
        start = nnz
        for q in range(indptr[i], indptr[i + 1]):
            j, v = indices[q], data[q]
            out_idx[nnz], out_val[nnz] = j, v
            nnz += 1
            if partner[j] >= 0:  # a split x's entry (e's are in dropped rows only): p keeps it, n takes it negated
                out_idx[nnz], out_val[nnz] = partner[j], -v
                nnz += 1
                rlo[t] -= v * shift[j]
                rhi[t] -= v * shift[j]
        order = np.argsort(out_idx[start:nnz])
        out_idx[start:nnz], out_val[start:nnz] = out_idx[start:nnz][order], out_val[start:nnz][order]
        t += 1
        out_ptr[t] = nnz
    new_cost, new_lo, new_hi = cost.copy(), lo.copy(), hi.copy()
    for k in range(nt):
        jx, je, r, s = t_x[k], t_e[k], t_r[k], t_s[k]
        if t_k[k] != 0:
            continue
        w = cost[je] / s
        new_cost[jx] = new_cost[je] = w
        new_lo[jx], new_hi[jx] = max(lo[jx] - r, 0.0), max(hi[jx] - r, 0.0)
        new_lo[je], new_hi[je] = max(r - hi[jx], 0.0), max(r - lo[jx], 0.0)
    return (out_ptr, out_idx[:nnz], out_val[:nnz], rlo, rhi, keep, new_cost, new_lo, new_hi, t_x[:nt], t_e[:nt],
            t_r[:nt], t_s[:nt], t_k[:nt])


@njit(cache=True)
def unsplit(x, ix, ie, r, s, kind):
    """The terms' ``x`` and ``e`` in model columns, ``x`` holding ``p`` and ``n`` at the places ``ix, ie`` of a
    split term's (``kind`` 0): ``x = r + p - n``, ``e = (p + n) / s``; a dropped term's (``kind``: its rows, 1 the
    upper, 2 the lower, 3 both) ``e`` is the least its rows allow, after every split term's ``x``."""
    for k in range(ix.size):
        if kind[k] == 0:
            p, q = x[ix[k]], x[ie[k]]
            x[ix[k]] = r[k] + p - q
            x[ie[k]] = (p + q) / s[k]
    for k in range(ix.size):
        if kind[k] != 0:
            d = x[ix[k]] - r[k]
            x[ie[k]] = max(0.0, d / s[k] if kind[k] & 1 else 0.0, -d / s[k] if kind[k] & 2 else 0.0)


@njit(cache=True)
def complete(x, cols, subs, beta, g_ptr, g_idx, g_val):
    """``x[subs] = beta + G x[cols]`` in the caller's column indices (``cols``: the kept columns)."""
    for s in range(subs.size):
        v = beta[s]
        for p in range(g_ptr[s], g_ptr[s + 1]):
            v += g_val[p] * x[cols[g_idx[p]]]
        x[subs[s]] = v


@njit(cache=True)
def _activity(Rp, Rj, Rx, i, skip, lo, hi):
    """``(least, largest, least's size, largest's size)`` of row ``i``'s activity over the box ``[lo, hi]``
    without column ``skip`` (a size: the sum of the magnitudes of the terms it adds up)."""
    low, high, s_low, s_high = 0.0, 0.0, 0.0, 0.0
    for p in range(Rp[i], Rp[i + 1]):
        j = Rj[p]
        if j == skip:
            continue
        u, v = Rx[p] * lo[j], Rx[p] * hi[j]
        if u > v:
            u, v = v, u
        low += u
        high += v
        s_low += abs(u)
        s_high += abs(v)
    return low, high, s_low, s_high


@njit(cache=True)
def implied_bounds(Ap, Ai, Ax, Rp, Rj, Rx, n, m, cost, lo, hi, ilo, ihi):
    """Finite stand-ins (into ``ilo, ihi``) for the infinite bounds of the LP's ``n + m`` columns (structurals,
    then logicals) that hold together at some optimum, for the Lagrangian bound only (module docstring); a
    bound without one stays infinite. A structural's infinite upper bound when its cost is nonnegative: at an
    optimum it is no larger than the most its lower-bounding rows ask for, ``(side - rest) / a_ij`` at the
    extreme ``rest`` activity (any more could be taken off: at every optimum for a positive cost, at some for
    a zero one), and mirrored for an infinite lower bound with a nonpositive cost; a logical's: its row's
    activity over the box with those stand-ins. Each loosened by ``IMPLIED_MARGIN`` relative to the
    magnitudes it adds up."""
    ilo[:] = lo
    ihi[:] = hi
    for j in range(n):
        up = not np.isfinite(hi[j]) and cost[j] >= 0.0
        down = not np.isfinite(lo[j]) and cost[j] <= 0.0 and not (up and cost[j] == 0.0)  # one way if costless
        if not (up or down):
            continue
        # a costless column is brought to what its rows ask for at some optimum only: over the others' own
        # bounds (so that no other such column's value enters), never over stand-ins
        blo, bhi = (ilo, ihi) if cost[j] != 0.0 else (lo, hi)
        top, bottom = lo[j], hi[j]  # the most it is pushed to from below, the least from above
        s_top = s_bottom = 0.0
        for p in range(Ap[j], Ap[j + 1]):
            i, a = Ai[p], Ax[p]
            low, high, s_low, s_high = _activity(Rp, Rj, Rx, i, j, blo, bhi)
            # a x_j + rest in [lo_i, hi_i]: from below x_j >= (lo_i - rest) / a if a > 0, (hi_i - rest) / a if a < 0
            side = lo[n + i] if a > 0.0 else hi[n + i]
            if np.isfinite(side):
                v = (side - (low if a > 0.0 else high)) / a  # the most it asks for: the least rest (a > 0)
                if v > top:
                    top, s_top = v, (abs(side) + (s_low if a > 0.0 else s_high)) / abs(a)
            side = hi[n + i] if a > 0.0 else lo[n + i]
            if np.isfinite(side):
                v = (side - (high if a > 0.0 else low)) / a
                if v < bottom:
                    bottom, s_bottom = v, (abs(side) + (s_high if a > 0.0 else s_low)) / abs(a)
        if up and np.isfinite(top):
            ihi[j] = top + IMPLIED_MARGIN * (1.0 + abs(top) + s_top)
        if down and np.isfinite(bottom):
            ilo[j] = bottom - IMPLIED_MARGIN * (1.0 + abs(bottom) + s_bottom)
    for i in range(m):
        c = n + i
        if np.isfinite(lo[c]) and np.isfinite(hi[c]):
            continue
        low, high, s_low, s_high = _activity(Rp, Rj, Rx, i, -1, ilo, ihi)
        if not np.isfinite(lo[c]) and np.isfinite(low):
            ilo[c] = low - IMPLIED_MARGIN * (1.0 + s_low)
        if not np.isfinite(hi[c]) and np.isfinite(high):
            ihi[c] = high + IMPLIED_MARGIN * (1.0 + s_high)


def warm() -> None:
    """Compile (or load from numba's cache) the kernels on ``x0 + x1 = 1`` with the argument types of a load."""
    ptr, idx, val = np.array([0, 2]), np.array([0, 1]), np.array([1.0, 1.0])
    one, lo, hi = np.ones(1), np.zeros(2), np.ones(2)
    pick = choose(ptr, idx, val, one, one, np.zeros(2), np.zeros(2, np.bool_))
    out = substitute(ptr, idx, val, one, one, lo, hi, pick)
    complete(np.zeros(2), out[5], out[6], out[8], out[9], out[10], out[11])
    two = np.array([0, 2, 4]), np.array([0, 1, 0, 1]), np.array([1.0, -1.0, 1.0, 1.0])
    cut = split_l1(*two, np.array([-np.inf, 0.0]), np.array([0.0, np.inf]), np.array([0.0, 1.0]), np.array([-1.0, 0.0]),
                   np.array([1.0, np.inf]), np.zeros(2, np.bool_))
    unsplit(np.zeros(2), *cut[9:])
    pair = np.array([0, 2]), np.array([0, 1]), np.array([1.0, 1.0])
    complement(*pair, one, one, np.zeros(2), lo, hi, np.ones(2, np.bool_))
    by_cols = np.array([0, 1, 2]), np.array([0, 0]), val
    bounds = np.array([0.0, 0.0, -np.inf]), np.array([np.inf, 1.0, 1.0])
    implied_bounds(*by_cols, ptr, idx, val, 2, 1, np.ones(3), *bounds, np.zeros(3), np.zeros(3))
