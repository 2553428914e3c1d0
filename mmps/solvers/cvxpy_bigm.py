"""Peer path (c): the hybrid MPC MILP written in cvxpy with hand-written big-M, solved by HiGHS.

Per max ``y = max_i phi_i(z)`` over the horizon (vectorized over the steps ``k``)::

    y(k) >= phi_i(z(k)),   y(k) <= phi_i(z(k)) + M_i (1 - d_i(k)),   sum_i d_i(k) = 1,   d boolean

with the paper's ``M_i = ub(max_k phi_k) - lb(phi_i)`` over the declared box (as mmps's default and
the Pyomo peer). ``x0`` and the reference are cvxpy ``Parameter`` objects, so the problem is built
once and cvxpy re-canonicalizes it per solve (``rebuild=True`` builds it from scratch each step).
cvxpy cannot pass a MIP start. At a time limit cvxpy reports ``user_limit`` and may fill values
without a feasible point (DESIGN section 5): the HiGHS primal status decides.
"""

from __future__ import annotations

import time
import warnings

import numpy as np

from mmps.errors import SolverError
from mmps.solvers.pyomo_gdp import PeerSolution
from mmps.spec.problem import MmpsConstraint


class CvxpyBigM:
    """The parametrized cvxpy problem; :meth:`solve` sets ``x0`` and ``x_ref`` and solves."""

    def __init__(self, states, inputs, model, constraints, horizon: int, theta_x, theta_u):
        import cvxpy as cp

        t0 = time.perf_counter()
        nx, nu, Np = len(states), len(inputs), int(horizon)
        self.nx, self.nu, self.horizon = nx, nu, Np
        names = [v.name for v in states + inputs]
        lo = np.array([v.lo for v in states + inputs], float)
        hi = np.array([v.hi for v in states + inputs], float)
        self.x0 = cp.Parameter(nx)
        self.xref = cp.Parameter((Np, nx))
        X = cp.Variable((Np + 1, nx))
        U = cp.Variable((Np, nu))
        EX = cp.Variable((Np, nx), nonneg=True)
        EU = cp.Variable((Np, nu), nonneg=True)
        cons = [X[0] == self.x0, X[1:] >= lo[:nx], X[1:] <= hi[:nx], U >= lo[nx:], U <= hi[nx:],  # noqa: SIM300
                X[1:] - self.xref <= EX, self.xref - X[1:] <= EX, U <= EU, -U <= EU]
        Z = cp.hstack([X[:Np], U])  # (Np, nx + nu): z(k) = (x(k), u(k))

        def max_of(ms, idx):
            sub_lo, sub_hi = lo[idx], hi[idx]
            lb, ub = ms.mode_bounds(sub_lo, sub_hi)
            M = ub.max() - lb
            y = cp.Variable(Np)
            d = cp.Variable((Np, ms.count), boolean=True)
            phi = Z[:, idx] @ ms.A.T + np.tile(ms.b, (Np, 1))
            Y = cp.reshape(y, (Np, 1), order="C") @ np.ones((1, ms.count))
            cons.extend([Y >= phi, Y <= phi + (1 - d) @ np.diag(M), cp.sum(d, axis=1) == 1,  # noqa: SIM300
                         y >= lb.max(), y <= ub.max()])
            return y

        for s, v in enumerate(states):
            f = model.outputs[v.name]
            idx = np.array([names.index(n) for n in f.space.names])
            cons.append(X[1:, s] == max_of(f.plus, idx) - max_of(f.minus, idx))
        for c in constraints:
            if not isinstance(c, MmpsConstraint):
                raise SolverError(f"the cvxpy peer supports MMPS constraints only, got {c.name!r}")
            f = c.function
            idx = np.array([names.index(n) for n in f.space.names])
            g = max_of(f.plus, idx) - max_of(f.minus, idx)
            cons.extend([g >= c.lo, g <= c.hi])
        obj = cp.sum(EX @ np.asarray(theta_x, float)) + cp.sum(EU @ np.asarray(theta_u, float))
        self.problem = cp.Problem(cp.Minimize(obj), cons)
        self.X, self.U = X, U
        self.build_time = time.perf_counter() - t0

    def solve(self, x0, xref, *, time_limit: float | None = None, mip_gap: float | None = None,
              threads: int = 1) -> PeerSolution:
        import cvxpy as cp

        from mmps.solvers.quiet import silence_stdout

        self.x0.value = np.asarray(x0, float)
        self.xref.value = np.asarray(xref, float)
        opts = {"threads": int(threads)}
        if time_limit is not None:
            opts["time_limit"] = float(time_limit)
        if mip_gap is not None:
            opts["mip_rel_gap"] = float(mip_gap)
        t0 = time.perf_counter()
        with silence_stdout(), warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # "defaulting to the SCIPY canonicalization backend"
            try:
                self.problem.solve(solver=cp.HIGHS, **opts)
            except cp.error.SolverError:
                return PeerSolution("error", float("nan"), None, None, 0.0, time.perf_counter() - t0)
        wall = time.perf_counter() - t0
        stats = self.problem.solver_stats
        solve_time = float(stats.solve_time) if stats is not None and stats.solve_time is not None else wall
        st = self.problem.status
        has = self.U.value is not None and self.problem.value is not None and np.isfinite(self.problem.value)
        if st == cp.OPTIMAL:
            status = "optimal"
        elif st in (cp.INFEASIBLE, cp.INFEASIBLE_INACCURATE):
            status = "infeasible"
        elif st == cp.USER_LIMIT:
            status = "time_limit_feasible" if has and _primal_feasible(stats) else "time_limit_infeasible"
        else:
            status = "error"
        if status not in ("optimal", "time_limit_feasible"):
            return PeerSolution(status, float("nan"), None, None, wall - solve_time, solve_time)
        gap = float(getattr(stats.extra_stats, "mip_gap", np.nan))
        return PeerSolution(status, float(self.problem.value), np.array(self.U.value), np.array(self.X.value),
                            wall - solve_time, solve_time, gap)


def _primal_feasible(stats) -> bool:
    extra = getattr(stats, "extra_stats", None)  # a HighsInfo
    return int(getattr(extra, "primal_solution_status", 0)) == 2  # kSolutionStatusFeasible
