"""Bound propagation on the rows of a frozen :class:`~mmps.encode.model.LinearModel` (domain propagation).

For a row ``lo <= sum_j a_j x_j <= hi`` and column bounds ``[l, u]``, every column's term is bounded by
the row side minus the other terms' extreme activity::

    a_j x_j <= hi - minact_{-j},    a_j x_j >= lo - maxact_{-j}

which gives new bounds for ``x_j`` (rounded inward for integer columns). Optionally the objective is
a row too, ``cost' x <= cutoff - offset`` (only points better than an incumbent are kept). Rounds
repeat while some bound moves by more than ``MIN_MOVE`` of its size, at most ``rounds`` times. Every
derived bound is relaxed by ``SAFETY`` so that float rounding never cuts a point that satisfies the
rows; the result contains every point of the box that satisfies the rows (and the cutoff), so a
branch and bound may restrict its node to it without losing a solution. ``infeasible`` when some
column's bounds cross by more than ``CROSS_TOL``.
"""

from __future__ import annotations

import numpy as np

#: a derived bound is relaxed by this (relative to 1 + its size)
SAFETY = 1e-9
#: a round counts as progress when a bound moves by more than this (relative to 1 + the bound's size)
MIN_MOVE = 1e-6
#: bounds crossing by more than this (relative) prove the box empty
CROSS_TOL = 1e-7
#: coefficients smaller than this do not derive bounds (their quotients are unreliable)
MIN_COEF = 1e-9
#: an integer column's derived bound is rounded inward unless within this of an integer
INT_TOL = 1e-6


class RowPropagator:
    """Propagation over the rows of ``model`` (their current ``data`` at :meth:`refresh`) and,
    with a cutoff, the objective row."""

    def __init__(self, model):
        self.a = model
        n_rows = model.num_rows
        self.row_of = np.repeat(np.arange(n_rows + 1), np.append(np.diff(model.indptr), model.num_cols))
        self.cols = np.concatenate([model.indices, np.arange(model.num_cols)]).astype(np.int64)
        self.starts = np.append(model.indptr[:-1], model.indptr[-1]).astype(np.int64)  # objective row last
        self.empty = np.append(np.diff(model.indptr) == 0, model.num_cols == 0)
        order = np.argsort(self.cols, kind="stable")  # entries grouped by column, for the reductions
        self.by_col, self.col_starts = order, np.searchsorted(self.cols[order], np.arange(model.num_cols))
        self.has_entry = np.zeros(model.num_cols, bool)
        self.has_entry[self.cols] = True
        self.refresh()

    def refresh(self) -> None:
        """Take the model's current coefficients and costs (e.g. new per-step M values)."""
        a = self.a
        self.vals = np.concatenate([a.data, a.cost])
        self.usable = np.abs(self.vals) >= MIN_COEF

    def run(self, lb: np.ndarray, ub: np.ndarray, cutoff: float | None = None, rounds: int = 8
            ) -> tuple[bool, np.ndarray, np.ndarray]:
        """``(feasible, lb, ub)``: the box ``[lb, ub]`` tightened by the rows (and ``cost'x + offset <=
        cutoff``); ``feasible`` is ``False`` when it is empty."""
        a = self.a
        lb, ub = np.array(lb, float), np.array(ub, float)
        row_lo = np.append(a.row_lo, -np.inf)
        row_hi = np.append(a.row_hi, np.inf if cutoff is None or not np.isfinite(cutoff) else cutoff - a.offset)
        v, cols, rows = self.vals, self.cols, self.row_of
        pos = v > 0
        is_int = np.asarray(a.is_int, bool)
        for _ in range(rounds):
            lc, uc = lb[cols], ub[cols]
            with np.errstate(invalid="ignore"):
                mn = np.where(pos, v * lc, v * uc)
                mx = np.where(pos, v * uc, v * lc)
            mn = np.where(v == 0, 0.0, mn)
            mx = np.where(v == 0, 0.0, mx)
            mn_inf, mx_inf = np.isinf(mn), np.isinf(mx)
            mn_sum = _row_sums(np.where(mn_inf, 0.0, mn), self.starts, self.empty)
            mx_sum = _row_sums(np.where(mx_inf, 0.0, mx), self.starts, self.empty)
            mn_cnt = _row_sums(mn_inf.astype(float), self.starts, self.empty)
            mx_cnt = _row_sums(mx_inf.astype(float), self.starts, self.empty)
            if np.any((mn_cnt == 0) & (mn_sum > row_hi + CROSS_TOL * (1 + np.abs(row_hi)))) or \
                    np.any((mx_cnt == 0) & (mx_sum < row_lo - CROSS_TOL * (1 + np.abs(row_lo)))):
                return False, lb, ub
            # the other terms' extreme activity, per entry
            r_mn = np.where(mn_inf, np.where(mn_cnt[rows] == 1, mn_sum[rows], -np.inf),
                            np.where(mn_cnt[rows] == 0, mn_sum[rows] - np.where(mn_inf, 0.0, mn), -np.inf))
            r_mx = np.where(mx_inf, np.where(mx_cnt[rows] == 1, mx_sum[rows], np.inf),
                            np.where(mx_cnt[rows] == 0, mx_sum[rows] - np.where(mx_inf, 0.0, mx), np.inf))
            with np.errstate(invalid="ignore", divide="ignore"):
                top = (row_hi[rows] - r_mn) / v  # v x <= top*v
                bot = (row_lo[rows] - r_mx) / v
            top = np.where(self.usable, top, np.nan)
            bot = np.where(self.usable, bot, np.nan)
            new_ub_e = np.where(pos, top, bot)  # bounds implied on x by this entry
            new_lb_e = np.where(pos, bot, top)
            new_ub_e = np.where(np.isnan(new_ub_e), np.inf, new_ub_e)
            new_lb_e = np.where(np.isnan(new_lb_e), -np.inf, new_lb_e)
            nub = _col_reduce(np.minimum, new_ub_e[self.by_col], self.col_starts, self.has_entry, np.inf)
            nlb = _col_reduce(np.maximum, new_lb_e[self.by_col], self.col_starts, self.has_entry, -np.inf)
            nub = nub + SAFETY * (1.0 + np.abs(nub))
            nlb = nlb - SAFETY * (1.0 + np.abs(nlb))
            nub = np.where(is_int, np.floor(nub + INT_TOL), nub)
            nlb = np.where(is_int, np.ceil(nlb - INT_TOL), nlb)
            with np.errstate(invalid="ignore"):
                moved_ub = nub < ub - MIN_MOVE * (1.0 + np.abs(ub))
                moved_lb = nlb > lb + MIN_MOVE * (1.0 + np.abs(lb))
            ub = np.where(nub < ub, nub, ub)
            lb = np.where(nlb > lb, nlb, lb)
            if np.any(lb > ub + CROSS_TOL * (1.0 + np.abs(lb))):
                return False, lb, ub
            lb = np.minimum(lb, ub)
            if not (moved_ub.any() or moved_lb.any()):
                break
        return True, lb, ub


def _row_sums(x: np.ndarray, starts: np.ndarray, empty: np.ndarray) -> np.ndarray:
    out = np.add.reduceat(x, starts) if x.size else np.zeros(starts.size)
    return np.where(empty, 0.0, out)


def _col_reduce(op, x: np.ndarray, starts: np.ndarray, has: np.ndarray, fill: float) -> np.ndarray:
    out = op.reduceat(x, np.minimum(starts, max(x.size - 1, 0))) if x.size else np.full(starts.size, fill)
    return np.where(has, out, fill)
