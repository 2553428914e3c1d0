"""The LP of a frozen MILP with its integer columns fixed, solved again and again with other fixings and
bounds (the incumbent stage's fixed-mode LPs, :class:`mmps.mpc.search.ModeSearch`).

With the integer columns ``I`` fixed at ``v`` it is the LP over the continuous columns ``C`` alone,
``row_lo - A_I v <= A_C x_C <= row_hi - A_I v``: a new fixing moves row bounds only, and the tightening of a
new control step moves column and row bounds (it rescales big-M coefficients, which sit in the integer
columns). So the dense dual simplex of :mod:`mmps.solvers.dualsimplex` goes on from the last optimal basis
every time; what it cannot settle HiGHS solves (:class:`mmps.solvers.highs.PersistentLp`), and HiGHS's
optimal basis then starts the kernel again. A point is returned only when the kernel proves it optimal
(its complementarity gap within ``GAP_TOL`` of the Lagrangian bound) or HiGHS does.
"""

from __future__ import annotations

import time

import numpy as np

from mmps.solvers import dualsimplex as ds

#: most dual simplex iterations of the kernel per LP before HiGHS takes it over
ITERATIONS = 1000


class FixedModeLp:
    """The fixed-integer LPs of ``model`` (a :class:`~mmps.encode.model.LinearModel` updated in place), its
    integer columns ``int_cols`` fixed by :meth:`solve`."""

    def __init__(self, model, int_cols: np.ndarray, threads: int | None = 1):
        from scipy.sparse import csr_matrix

        from mmps.solvers.highs import PersistentLp

        a = self.a = model
        self.int_cols = np.asarray(int_cols, np.int64)
        is_int = np.zeros(a.num_cols, bool)
        is_int[self.int_cols] = True
        self.cont = np.flatnonzero(~is_int)
        row_of = np.repeat(np.arange(a.num_rows), np.diff(a.indptr))
        on_int = is_int[a.indices]
        self.int_nz, self.int_row = np.flatnonzero(on_int), row_of[on_int]  # the integer columns' entries
        self.int_at = np.full(a.num_cols, -1, np.int64)
        self.int_at[self.int_cols] = np.arange(self.int_cols.size)
        cmap = np.full(a.num_cols, -1, np.int64)
        cmap[self.cont] = np.arange(self.cont.size)
        cont_nz = np.flatnonzero(~on_int)
        # A_C by columns, and where each of its entries sits in the model's row-major data
        order = csr_matrix((cont_nz.astype(float) + 1.0, cmap[a.indices[cont_nz]], np.concatenate(
            [[0], np.cumsum(np.bincount(row_of[cont_nz], minlength=a.num_rows))])),
            shape=(a.num_rows, self.cont.size)).tocsc()
        order.sort_indices()
        self.data_at = np.rint(order.data).astype(np.int64) - 1
        self.kernel = ds.DenseDualLp(order.indptr, order.indices, np.asarray(a.data, float)[self.data_at],
                                     np.asarray(a.cost, float)[self.cont], a.lb[self.cont], a.ub[self.cont],
                                     a.row_lo, a.row_hi, 1e-9, 1e-9)
        self.highs = PersistentLp(model, threads)
        self.stale = True  # HiGHS's copy of the model is behind it
        self.fallbacks = 0  # LPs HiGHS solved

    def sync(self) -> None:
        """The model changed (bounds, coefficients): HiGHS syncs before its next solve; a changed continuous
        coefficient makes the kernel recompute its basis inverse."""
        self.stale = True
        data = np.asarray(self.a.data, float)[self.data_at]
        k = self.kernel
        if not np.array_equal(data, k.Ax):
            k.Ax[:] = data
            k.Rx[:] = data[np.argsort(k.Ai, kind="stable")]
            if k.ready:
                k.load_basis(k.status.copy())

    def solve(self, cols: np.ndarray, values: np.ndarray) -> tuple[np.ndarray | None, float]:
        """The LP with ``v[cols] = values`` (``cols``: the integer columns, in any order): ``(point or None
        when infeasible, solver seconds)``."""
        a, k, n = self.a, self.kernel, self.cont.size
        v = np.zeros(self.int_cols.size)
        v[self.int_at[np.asarray(cols, np.int64)]] = values
        t0 = time.perf_counter()
        if k.ready:
            shift = np.bincount(self.int_row, np.asarray(a.data, float)[self.int_nz] *
                                v[self.int_at[a.indices[self.int_nz]]], a.num_rows)
            k.lo[:n], k.hi[:n] = a.lb[self.cont], a.ub[self.cont]
            k.lo[n:], k.hi[n:] = np.asarray(a.row_lo, float) - shift, np.asarray(a.row_hi, float) - shift
            k.imply()  # the Lagrangian's stand-ins for the infinite bounds, at this fixing's row bounds
            code, _, bound = k.solve(np.inf, ITERATIONS)
            if code == ds.OPTIMAL:
                x = np.zeros(a.num_cols)
                x[self.cont], x[self.int_cols] = k.x[:n], v
                return x, time.perf_counter() - t0
            if code == ds.INFEASIBLE and bound > ds.INFEASIBLE_SLOPE:
                return None, time.perf_counter() - t0
        self.fallbacks += 1
        if self.stale:
            self.highs.sync()
            self.stale = False
        x, t = self.highs.solve(cols, values)
        if x is not None:  # HiGHS's optimal basis restricted to the continuous columns, if it is one
            b = self.highs.basis
            status = ds.status_from_highs(b.col_status, b.row_status)
            k.load_basis(np.concatenate([status[self.cont], status[a.num_cols:]]))
        return x, time.perf_counter() - t0
