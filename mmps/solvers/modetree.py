"""The node loop of :mod:`mmps.solvers.modebb`, compiled (numba): the stack of open nodes, their bounds,
the dense node LPs (:func:`mmps.solvers.dualsimplex.solve` from the parent's kept basis), branching,
pseudocosts and incumbents, without returning to Python between nodes.

The loop returns an *event* when it needs Python: ``DONE`` (the stack is empty), ``LP`` (the kernel cannot
settle the current node's LP, or holds no basis: the caller solves it another way and hands the result
to :func:`resume`), ``YIELD`` (every ``YIELD_NODES`` nodes, so that the caller can check its clock),
``LIMIT`` (the node limit) and ``ERROR`` (a node LP no solver settled).

A stack entry is a partial mode assignment ``assign`` (per free group its mode, -1 if free), the modes
``off`` in its subtree, its parent's bound, the slot of its parent's kept basis (-1: none), its kind
(``NODE``, or ``LEAF``: one full assignment evaluated as an incumbent candidate, not counted as a node)
and the branching that made it (group, mode, the parent's bound, the distance moved) for the pseudocosts.
Kept bases live in a store of slots, each counted by the entries that start from it.

The state is a handful of arrays (:class:`Tree` builds them), so the loop can stop at an event and go on
after it. Integer state ``I`` and float state ``F`` by the indices below.
"""

from __future__ import annotations

import contextlib
import hashlib
from pathlib import Path

import numpy as np
from numba import njit
from numba.core.registry import CPUDispatcher

from mmps.solvers import dualsimplex as ds

#: events
DONE, LP, YIELD, LIMIT, ERROR = range(5)
#: stack entry kinds
NODE, LEAF = 0, 1
#: node LP outcomes handed to :func:`resume`
OPTIMAL, INFEASIBLE, CUT, FAILED = range(4)
#: the integer state: stack top, nodes, LPs, nodes closed by kept duals, the slot of the live basis, kept
#: duals, free slots, root recorded (1: the kernel's statuses in ``root_status``, 2: ask the caller), the
#: kernel's simplex iterations, its last LP's, LPs it handed back, nodes since the last yield, the root LP's
#: iterations, the kernel's code for the LP it handed back last (-1: it held no basis)
(TOP, NODES, LPS, DUAL_PRUNED, LIVE, N_DUALS, N_FREE_SLOTS, ROOT, ITERATIONS, LAST_ITERATIONS, HANDED_BACK,
 SINCE_YIELD, ROOT_ITERATIONS, HANDED_CODE) = range(14)
N_INTS = 14
#: the float state: incumbent value, closing threshold (incumbent less the gap), gaps, LP offset
BEST, CUT_AT, ABS_GAP, MIP_GAP, OFFSET, MODEL_OFFSET = range(6)
N_FLOATS = 6
#: nodes between two yields to the caller (a clock check)
YIELD_NODES = 16
#: most dual simplex iterations of the kernel per node LP before the caller takes the node over
DENSE_ITERATIONS = 500
#: a binary counts as integral within this distance of 0 / 1 (then the rounded modes are tried)
INTEGRAL_TOL = 1e-9
#: reduced costs are trusted to this: a binary is fixed only when ``r > J - b + RC_MARGIN (1 + |J|)``, and the
#: kept duals' bound is lowered by as much
RC_MARGIN = 1e-6
#: reduced costs this small are taken as 0 in the kept duals' Lagrangian bound
ZERO_RC = 1e-12


@njit(cache=True)
def _node_bounds(base_lo, base_hi, bcols, gid, loc, ub0, assign, off, lo, hi):
    """The search's base bounds with the free groups' binaries set by the node: 1 / 0 in an assigned group,
    ``[0, 0]`` for a mode off in the subtree, ``[0, ub0]`` otherwise (into ``lo, hi``)."""
    lo[:] = base_lo
    hi[:] = base_hi
    for k in range(bcols.size):
        mode = assign[gid[k]]
        if mode >= 0:
            v = 1.0 if loc[k] == mode else 0.0
            lo[bcols[k]] = v
            hi[bcols[k]] = v
        else:
            lo[bcols[k]] = 0.0
            hi[bcols[k]] = 0.0 if off[k] else ub0[k]


@njit(cache=True)
def _keep_duals(b, R, i, value, rc, x):
    """Ring slot ``i`` of the kept duals: the reduced costs ``r`` (below ``ZERO_RC`` as 0) and the constant
    ``value - r'x`` of the Lagrangian ``value + r'(z - x)``."""
    c = value
    for k in range(rc.size):
        r = rc[k] if abs(rc[k]) > ZERO_RC else 0.0
        R[i, k] = r
        c -= r * x[k]
    b[i] = c


@njit(cache=True)
def kept_dual_bound(b, R, lo, hi):
    """``max_i b_i + sum_k min(R_ik lo_k, R_ik hi_k)`` (a zero ``R_ik`` adds 0, an unfilled row ``b_i = -inf``)."""
    best = -np.inf
    for i in range(b.size):
        if not b[i] > -np.inf:
            continue
        s = b[i]
        for k in range(lo.size):
            r = R[i, k]
            if r > 0.0:
                s += r * lo[k]
            elif r < 0.0:
                s += r * hi[k]
        if s > best:
            best = s
    return best


@njit(cache=True)
def branch_step(v, offsets, loc, assign, free_arr, pc_sum, pc_cnt, rule, tol):
    """Over the free groups' binaries ``v`` (``-1``: a mode not allowed): ``(ok, assign, rounded, pick, score,
    worst)``. Per group the largest ``v`` (its fractionality ``1 - max v``) and the first allowed mode reaching
    it (the rounded mode); a free group with one allowed mode is assigned it; the pick is the free group with
    two or more allowed modes of the largest score: the earliest (``rule`` 2), the fractionality (1) or, for
    pseudocosts (0), the product of the two smallest estimated gains ``max(pc_j (1 - v_j), 1e-9)`` of its modes
    (for a mode without history, the mean pseudocost of those with one, 1 without any; -1 for a group within
    ``tol`` of integral). ``ok`` is false when a free group has no mode."""
    total, known = 0.0, 0
    for g in range(pc_cnt.shape[0]):
        for j in range(pc_cnt.shape[1]):
            if pc_cnt[g, j] > 0:
                total += pc_sum[g, j] / pc_cnt[g, j]
                known += 1
    mean = total / known if known else 1.0
    ng = offsets.size - 1
    rounded = assign.copy()
    out = assign.copy()
    worst = 0.0
    pick, best = -1, -np.inf
    for g in range(ng):
        s, e = offsets[g], offsets[g + 1]
        vmax, first, count = -np.inf, -1, 0
        for i in range(s, e):
            if v[i] > vmax:
                vmax = v[i]
        for i in range(s, e):
            if v[i] > -0.5:
                count += 1
                if first < 0 and v[i] == vmax:
                    first = i
        if assign[g] >= 0:
            continue
        if count == 0:
            return False, out, rounded, -1, -np.inf, 0.0
        if first >= 0:
            rounded[g] = loc[first]
        frac = 1.0 - vmax
        if frac > worst:
            worst = frac
        if count == 1:
            out[g] = rounded[g]
            continue
        if rule == 2:
            if pick < 0:
                pick, best = g, frac
            continue
        if rule == 1:
            score = frac
        elif frac > tol:
            m1, m2, at = np.inf, np.inf, -1
            for i in range(s, e):
                if v[i] <= -0.5:
                    continue
                c = pc_cnt[free_arr[g], loc[i]]
                pc = pc_sum[free_arr[g], loc[i]] / c if c > 0 else mean
                est = max(pc * (1.0 - v[i]), 1e-9)
                if est < m1:
                    m1, at = est, i
            for i in range(s, e):
                if v[i] <= -0.5 or i == at:
                    continue
                c = pc_cnt[free_arr[g], loc[i]]
                pc = pc_sum[free_arr[g], loc[i]] / c if c > 0 else mean
                est = max(pc * (1.0 - v[i]), 1e-9)
                if est < m2:
                    m2 = est
            score = m1 * m2 if np.isfinite(m2) else m1
        else:
            score = -1.0
        if score > best:
            pick, best = g, score
    return True, out, rounded, pick, best, worst


# --- kept bases ------------------------------------------------------------------------------------
@njit(cache=True)
def _keep(kernel, store, I):
    """Copy the kernel's basis into a free slot of ``store``; its slot (count 0), or -1 when none is free."""
    status, K, Sc, Rr, posS, posR, dim, y, d, w, x, flags = kernel
    s_status, s_int, s_K, s_float, s_meta, s_count, s_free = store
    if I[N_FREE_SLOTS] == 0:
        return -1
    I[N_FREE_SLOTS] -= 1
    slot = s_free[I[N_FREE_SLOTS]]
    s = dim[0]
    n, m = posS.size, posR.size
    s_status[slot, :status.size] = status
    ints = s_int[slot]
    ints[:s] = Sc[:s]
    ints[s:2 * s] = Rr[:s]
    ints[2 * s:2 * s + n] = posS
    ints[2 * s + n:2 * s + n + m] = posR
    k = s_K[slot]
    for t in range(s):
        k[t * s:(t + 1) * s] = K[t, :s]
    f = s_float[slot]
    total = n + m
    f[:m] = y
    f[m:m + total] = d
    f[m + total:m + 2 * total] = w
    f[m + 2 * total:m + 3 * total] = x
    s_meta[slot, 0] = s
    s_meta[slot, 1:] = flags[1:]
    s_count[slot] = 0
    return slot


@njit(cache=True)
def _restore(kernel, store, slot):
    status, K, Sc, Rr, posS, posR, dim, y, d, w, x, flags = kernel
    s_status, s_int, s_K, s_float, s_meta, s_count, s_free = store
    s = s_meta[slot, 0]
    n, m = posS.size, posR.size
    dim[0] = s
    status[:] = s_status[slot, :status.size]
    ints = s_int[slot]
    Sc[:s] = ints[:s]
    Rr[:s] = ints[s:2 * s]
    posS[:] = ints[2 * s:2 * s + n]
    posR[:] = ints[2 * s + n:2 * s + n + m]
    k = s_K[slot]
    for t in range(s):
        K[t, :s] = k[t * s:(t + 1) * s]
    f = s_float[slot]
    total = n + m
    y[:] = f[:m]
    d[:] = f[m:m + total]
    w[:] = f[m + total:m + 2 * total]
    x[:] = f[m + 2 * total:m + 3 * total]
    flags[ds.READY] = 1
    flags[1:] = s_meta[slot, 1:]  # FRESH, X_VALID, UPDATES


@njit(cache=True)
def _free(store, I, slot):
    """Give ``slot`` back (the live basis is then no kept one)."""
    store[5][slot] = 0
    store[6][I[N_FREE_SLOTS]] = slot
    I[N_FREE_SLOTS] += 1
    if I[LIVE] == slot:
        I[LIVE] = -1


@njit(cache=True)
def _release(store, I, slot):
    """One entry fewer starts from ``slot``; the slot is free again at none."""
    if slot >= 0:
        store[5][slot] -= 1
        if store[5][slot] <= 0:
            _free(store, I, slot)


# --- the loop ----------------------------------------------------------------------------------------
@njit(cache=True)
def _push(stack, I, assign, off, bound, parent, kind, g, j, pval, dist):
    S_assign, S_off, S_bound, S_parent, S_kind, S_branch, S_branch_f = stack
    t = I[TOP]
    S_assign[t] = assign
    S_off[t] = off
    S_bound[t] = bound
    S_parent[t] = parent
    S_kind[t] = kind
    S_branch[t, 0] = g
    S_branch[t, 1] = j
    S_branch_f[t, 0] = pval
    S_branch_f[t, 1] = dist
    I[TOP] = t + 1


@njit(cache=True)
def _accept(search, F, x, assign):
    """``x`` with the fixed groups' and the node's mode binaries exact as the incumbent."""
    base_lo, base_hi, bcols, gid, loc, ub0, offsets, free_arr, fixed_cols, fixed_vals, cost, pc_sum, pc_cnt, \
        rule, best_x = search
    best_x[:] = x
    for i in range(fixed_cols.size):
        best_x[fixed_cols[i]] = fixed_vals[i]
    for k in range(bcols.size):
        best_x[bcols[k]] = 1.0 if loc[k] == assign[gid[k]] else 0.0
    J = F[MODEL_OFFSET]
    for k in range(cost.size):
        J += cost[k] * best_x[k]
    F[BEST] = J
    F[CUT_AT] = J - max(F[ABS_GAP], F[MIP_GAP] * abs(J))


@njit(cache=True)
def resume(search, kernel, store, stack, cur, I, F, levers, outcome, val, xm, rcm):
    """Finish the current entry ``cur`` after its LP: ``outcome`` (``OPTIMAL``, ``INFEASIBLE``, ``CUT`` or
    ``FAILED``), its value, point and reduced costs (model columns). Returns ``ERROR`` when a node's LP
    failed, else ``DONE`` (go on with the loop)."""
    base_lo, base_hi, bcols, gid, loc, ub0, offsets, free_arr, fixed_cols, fixed_vals, cost, pc_sum, pc_cnt, \
        rule, best_x = search
    c_assign, c_off, c_meta, c_f, pref, dual_b, dual_r, root_status = cur
    parent_basis, dual_bounds, rc_fixing = levers[0], levers[1], levers[2]
    kind = c_meta[1]
    if outcome == OPTIMAL and dual_bounds:
        _keep_duals(dual_b, dual_r, I[N_DUALS] % dual_b.size, val, rcm, xm)
        I[N_DUALS] += 1
    if kind == LEAF:  # an incumbent candidate; the live basis keeps its slot, so the node's first child goes on
        # from the leaf's basis without a restore
        if outcome == OPTIMAL and val < F[BEST]:
            _accept(search, F, xm, c_assign)
        return DONE
    I[LIVE] = -1
    best = F[BEST]
    g, j = c_meta[2], c_meta[3]
    if g >= 0:  # the bound gain of this branching, per unit moved, for the pseudocosts
        pval, dist = c_f[1], c_f[2]
        gain = (val if outcome == OPTIMAL else best if np.isfinite(best) else pval) - pval
        pc_sum[g, j] += max(gain, 0.0) / max(dist, 1e-6)
        pc_cnt[g, j] += 1
    if I[NODES] == 1 and outcome == OPTIMAL and I[ROOT] == 0:  # the root's basis, a start for the next search
        I[ROOT_ITERATIONS] = I[LAST_ITERATIONS]
        if kernel[11][ds.READY]:
            root_status[:] = kernel[0]
            I[ROOT] = 1
        else:
            I[ROOT] = 2
    if outcome in (INFEASIBLE, CUT):
        return DONE
    if outcome == FAILED:
        return ERROR
    if val >= F[CUT_AT]:
        return DONE
    nf = c_assign.size
    free = 0
    for i in range(nf):
        if c_assign[i] < 0:
            free += 1
    if free == 0:  # a leaf: every group fixed, the LP is exact
        _accept(search, F, xm, c_assign)
        return DONE
    keep = -1
    if parent_basis:
        keep = _keep(kernel, store, I)
        I[LIVE] = keep
    nb = bcols.size
    off = c_off.copy()
    xb = np.empty(nb)
    for k in range(nb):
        xb[k] = xm[bcols[k]]
    if rc_fixing and np.isfinite(best):
        gap = best - val + RC_MARGIN * (1.0 + abs(best))
        for k in range(nb):
            if rcm[bcols[k]] > gap and xb[k] < INTEGRAL_TOL:
                off[k] = True
    v = np.empty(nb)
    for k in range(nb):
        v[k] = -1.0 if off[k] or ub0[k] < 0.5 else xb[k]
    ok, assign, rounded, pick, best_frac, worst = branch_step(v, offsets, loc, c_assign, free_arr, pc_sum, pc_cnt,
                                                              rule, INTEGRAL_TOL)
    pushed = 0
    if ok and pick < 0:  # every free group down to one mode: one child, the leaf
        _push(stack, I, assign, off, val, keep, NODE, -1, -1, 0.0, 0.0)
        pushed = 1
    elif ok:
        s0, e0 = offsets[pick], offsets[pick + 1]
        order = np.empty(e0 - s0, np.int64)
        vals = np.empty(e0 - s0)
        n_order = 0
        for jj in range(e0 - s0):  # the allowed modes by decreasing LP value (stable), the incumbent's first
            pv = -1.0 if off[s0 + jj] or ub0[s0 + jj] < 0.5 else xb[s0 + jj]
            vals[jj] = pv
            if pv > -0.5:
                at = n_order
                while at > 0 and vals[order[at - 1]] < pv:
                    order[at] = order[at - 1]
                    at -= 1
                order[at] = jj
                n_order += 1
        if pref.size and pref[0] >= 0:
            for at in range(n_order):
                if order[at] == pref[pick]:
                    for b in range(at, 0, -1):
                        order[b] = order[b - 1]
                    order[0] = pref[pick]
                    break
        child = assign.copy()
        for at in range(n_order - 1, -1, -1):  # the first child is explored first
            jj = order[at]
            child[pick] = jj
            _push(stack, I, child, off, val, keep, NODE, free_arr[pick], jj, val, 1.0 - vals[jj])
        pushed = n_order
        if worst <= INTEGRAL_TOL or best_frac < 0:  # the LP point is integral: its modes' exact LP first
            _push(stack, I, rounded, np.zeros(nb, np.bool_), val, keep, LEAF, -1, -1, 0.0, 0.0)
            pushed += 1
    if keep >= 0:
        if pushed:
            store[5][keep] = pushed
        else:
            _free(store, I, keep)
    return DONE


@njit(cache=True)
def run(lp, search, kernel, store, stack, cur, I, F, levers, node_limit, lo, hi, xm, rcm):
    """The loop from the stack as it is, until an event (module docstring). At ``LP`` the current entry is in
    ``cur`` and its bounds (model columns) in ``lo, hi``."""
    Ap, Ai, Ax, Rp, Rj, Rx, n, m, kcost, klo, khi, kilo, kihi, cols, xf, tol_p, tol_d, comp_k, comp_1, comp_0 = lp
    base_lo, base_hi, bcols, gid, loc, ub0, offsets, free_arr, fixed_cols, fixed_vals, cost, pc_sum, pc_cnt, \
        rule, best_x = search
    status, K, Sc, Rr, posS, posR, dim, y, d, w, x, flags = kernel
    S_assign, S_off, S_bound, S_parent, S_kind, S_branch, S_branch_f = stack
    c_assign, c_off, c_meta, c_f, pref, dual_b, dual_r, root_status = cur
    parent_basis, dual_bounds = levers[0], levers[1]
    while I[TOP] > 0:
        if node_limit >= 0 and I[NODES] >= node_limit:
            return LIMIT
        if I[SINCE_YIELD] >= YIELD_NODES:
            I[SINCE_YIELD] = 0
            return YIELD
        t = I[TOP] - 1
        I[TOP] = t
        c_assign[:] = S_assign[t]
        c_off[:] = S_off[t]
        parent, kind = S_parent[t], S_kind[t]
        c_meta[0], c_meta[1], c_meta[2], c_meta[3] = parent, kind, S_branch[t, 0], S_branch[t, 1]
        c_f[0], c_f[1], c_f[2] = S_bound[t], S_branch_f[t, 0], S_branch_f[t, 1]
        if S_bound[t] >= F[CUT_AT]:
            _release(store, I, parent)
            continue
        _node_bounds(base_lo, base_hi, bcols, gid, loc, ub0, c_assign, c_off, lo, hi)
        best = F[BEST]
        if kind == NODE and dual_bounds and I[N_DUALS] > 0 and np.isfinite(best) and \
                kept_dual_bound(dual_b, dual_r, lo, hi) - RC_MARGIN * (1.0 + abs(best)) >= F[CUT_AT]:
            I[DUAL_PRUNED] += 1
            _release(store, I, parent)
            continue
        if kind == NODE:
            I[NODES] += 1
            I[SINCE_YIELD] += 1
        if parent_basis and parent >= 0 and parent != I[LIVE]:
            _restore(kernel, store, parent)  # the parent's optimum is a few pivots from the child's
            I[LIVE] = parent
        _release(store, I, parent)
        I[LPS] += 1
        if not flags[ds.READY]:
            I[HANDED_CODE] = -1
            return LP
        for k in range(n):
            klo[k] = lo[cols[k]]
            khi[k] = hi[cols[k]]
        empty = False
        for c in range(comp_k.size):  # a complement d1 = 1 - d0 (mmps.solvers.presolve): d1's bounds on d0
            k = comp_k[c]
            klo[k] = max(klo[k], 1.0 - hi[comp_1[c]])
            khi[k] = min(khi[k], 1.0 - lo[comp_1[c]])
            empty = empty or klo[k] > khi[k]
        if empty:
            I[LAST_ITERATIONS] = 0
            ev = resume(search, kernel, store, stack, cur, I, F, levers, INFEASIBLE, np.inf, xm, rcm)
            if ev != DONE:
                return ev
            continue
        cutoff = F[CUT_AT] if np.isfinite(best) else np.inf
        try:
            code, it, bound = ds.solve(Ap, Ai, Ax, Rp, Rj, Rx, n, m, kcost, klo, khi, kilo, kihi, status, K, Sc, Rr,
                                       posS, posR, dim, y, d, w, x, flags, cutoff - F[OFFSET], DENSE_ITERATIONS, tol_p,
                                       tol_d)
        except Exception:  # a singular basis met by a recomputation of K (numba's inv raises)
            code, it, bound = ds.SINGULAR, 0, 0.0
            flags[:] = 0
        I[ITERATIONS] += it
        I[LAST_ITERATIONS] = it
        if code == ds.OPTIMAL and np.isfinite(bound):
            xm[:] = xf
            rcm[:] = 0.0
            for k in range(n):
                xm[cols[k]] = x[k]
                rcm[cols[k]] = d[k]
            for c in range(comp_k.size):
                xm[comp_1[c]] = 1.0 - xm[comp_0[c]]
            outcome, val = OPTIMAL, bound + F[OFFSET]
        elif code == ds.CUT:
            outcome, val = CUT, np.inf
        elif code == ds.INFEASIBLE and bound > ds.INFEASIBLE_SLOPE:
            outcome, val = INFEASIBLE, np.inf
        else:
            I[HANDED_BACK] += 1
            I[HANDED_CODE] = code
            return LP
        ev = resume(search, kernel, store, stack, cur, I, F, levers, outcome, val, xm, rcm)
        if ev != DONE:
            return ev
    return DONE


@njit(cache=True)
def push_entry(stack, I, assign, off, bound, kind):
    """Push an entry without a parent basis or a branching (the root, the start's modes)."""
    _push(stack, I, assign, off, bound, -1, kind, -1, -1, 0.0, 0.0)


class Tree:
    """The arrays of one search's loop: the stack (room for the deepest dive: every level pushes at most one
    child per mode and a leaf), the current entry, the state ``I``, ``F``, and the kept-basis store, whose
    slots (one per level, plus the root's) are kept from search to search while they are large enough
    (fresh arrays of that size cost page faults)."""

    def __init__(self):
        self.store: tuple | None = None
        self.size: tuple | None = None

    def start(self, n_free: int, n_bin: int, widest: int, lp: ds.DenseDualLp, dual_b: np.ndarray,
              dual_r: np.ndarray) -> Tree:
        """Empty state for a search with ``n_free`` free groups of at most ``widest`` modes (``n_bin`` binaries),
        the kernel ``lp`` and the kept-duals ring ``(dual_b, dual_r)``."""
        cap = n_free * (widest + 1) + 4
        self.stack = (np.zeros((cap, n_free), np.int64), np.zeros((cap, n_bin), np.bool_), np.zeros(cap),
                      np.zeros(cap, np.int64), np.zeros(cap, np.int64), np.zeros((cap, 2), np.int64),
                      np.zeros((cap, 2)))
        self.cur = (np.zeros(n_free, np.int64), np.zeros(n_bin, np.bool_), np.zeros(4, np.int64), np.zeros(3),
                    np.full(n_free, -1, np.int64), dual_b, dual_r, np.zeros(lp.n + lp.m, np.int8))
        self.I = np.zeros(N_INTS, np.int64)
        self.I[LIVE] = -1
        self.F = np.zeros(N_FLOATS)
        total, k = lp.n + lp.m, lp.K.shape[0]
        need = (n_free + 3, total, 2 * k + total, k * k, lp.m + 3 * total)
        if self.store is None or any(q > h for q, h in zip(need, self.size, strict=True)):
            self.size = tuple(max(q, h) for q, h in zip(need, self.size or (0,) * 5, strict=True))
            slots, width, ints, floats_k, floats = self.size
            self.store = (np.zeros((slots, width), np.int8), np.zeros((slots, ints), np.int64),
                          np.zeros((slots, floats_k)), np.zeros((slots, floats)), np.zeros((slots, 4), np.int64),
                          np.zeros(slots, np.int64), np.zeros(slots, np.int64))
        s_count, s_free = self.store[5], self.store[6]
        s_count[:] = 0
        s_free[:] = np.arange(s_free.size)
        self.I[N_FREE_SLOTS] = s_free.size
        return self


def warm() -> None:
    """Compile (or load from numba's cache) the loop on a one-group problem, ``min x0 + 2 x1, x0 + x1 = 1``, with
    the argument types of a real search, so that no timed search pays for it."""
    ds.warm()
    lp = ds.DenseDualLp(np.array([0, 1, 2]), np.array([0, 0]), np.array([1.0, 1.0]), [1.0, 2.0], [0.0, 0.0],
                        [1.0, 1.0], [1.0], [1.0])
    lp.load_basis(np.array([ds.BASIC, ds.AT_LOWER, ds.AT_LOWER], np.int8))
    ints = np.arange(2, dtype=np.int64)
    tree = Tree().start(1, 2, 2, lp, np.full(2, -np.inf), np.zeros((2, 2)))
    search = (np.zeros(2), np.ones(2), ints, np.zeros(2, np.int64), ints.copy(), np.ones(2), np.array([0, 2]),
              np.zeros(1, np.int64), np.zeros(0, np.int64), np.zeros(0), np.array([1.0, 2.0]), np.zeros((1, 2)),
              np.zeros((1, 2)), 0, np.zeros(2))
    none = np.zeros(0, np.int64)
    lp_t = (lp.Ap, lp.Ai, lp.Ax, lp.Rp, lp.Rj, lp.Rx, lp.n, lp.m, lp.cost, lp.lo, lp.hi, lp.ilo, lp.ihi, ints.copy(),
            np.zeros(2), lp.tol_p, lp.tol_d, none, none, none)
    kernel = (lp.status, lp.K, lp.Sc, lp.Rr, lp.posS, lp.posR, lp.dim, lp.y, lp.d, lp.w, lp.x, lp.flags)
    levers = np.ones(3, np.int64)
    tree.F[BEST] = tree.F[CUT_AT] = np.inf
    push_entry(tree.stack, tree.I, np.full(1, -1, np.int64), np.zeros(2, np.bool_), -np.inf, NODE)
    work = [np.zeros(2) for _ in range(4)]
    run(lp_t, search, kernel, tree.store, tree.stack, tree.cur, tree.I, tree.F, levers, -1, *work)
    resume(search, kernel, tree.store, tree.stack, tree.cur, tree.I, tree.F, levers, CUT, np.inf, work[2], work[3])


def _drop_stale_cache() -> None:
    """numba keys the cache of this module's functions by this file alone, but they compile the kernel of
    :mod:`mmps.solvers.dualsimplex` into themselves: a cache built against another kernel file is flushed."""
    stamp = hashlib.sha256(Path(ds.__file__).read_bytes()).hexdigest()
    kernels = [f for f in globals().values() if isinstance(f, CPUDispatcher)]
    marker = Path(run._cache.cache_path) / "modetree.kernel-stamp"
    if marker.is_file() and marker.read_text() == stamp:
        return
    for f in kernels:
        f._cache.flush()
    with contextlib.suppress(OSError):  # a read-only cache directory: numba does not cache there either
        marker.write_text(stamp)


_drop_stale_cache()
