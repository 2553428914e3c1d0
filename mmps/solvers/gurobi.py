"""Optional Gurobi back end (``gurobipy``, if importable and licensed) for MILP models, persistent
across the solves of a frozen :class:`~mmps.encode.model.LinearModel` that a control loop updates.

:func:`solve` loads the model once (matrix API: one ``MConstr`` each for the equality, ``<=`` and ``>=``
rows, kept in ``model.cache``); per solve only the changed column bounds, row bounds and coefficients
are written, and a (partial) MIP start is set through ``Start``. The pip build's licence is
size-limited (2000 variables and 2000 rows at the time of writing): a larger model fails with status
``error`` and Gurobi's message.
"""

from __future__ import annotations

import time

import numpy as np

from mmps.encode.model import LinearModel
from mmps.errors import SolverError
from mmps.solvers.base import Capabilities, Solution, SolveOptions, check_capabilities, integrality_policy

NAME = "gurobi"
CAPABILITIES = Capabilities(integer=True, quadratic_rows=False, nonlinear=False)


def solve(model: LinearModel, options: SolveOptions | None = None, start: tuple | None = None) -> Solution:
    """Solve ``model`` with Gurobi, reusing the persistent Gurobi model of a frozen ``model``."""
    check_capabilities(NAME, CAPABILITIES, integer=model.num_integers > 0, quadratic=model.is_quadratic,
                       nonlinear=False, target=model.name)
    opts = options or SolveOptions()
    try:
        import gurobipy  # noqa: F401
    except ImportError:
        raise SolverError("the gurobi back end needs gurobipy: pip install 'mmps[gurobi]' (its pip build runs "
                          "with a size-limited licence), or use --solver highs") from None
    model.freeze()
    session = model.cache.get(NAME)
    if session is None:
        session = model.cache[NAME] = GurobiPersistent(model, threads=opts.threads)
    return session.solve(opts, start)


def available() -> bool:
    """True when ``gurobipy`` imports and a model can be solved (licence present)."""
    try:
        import gurobipy as gp

        with gp.Env(params={"OutputFlag": 0}) as env, gp.Model(env=env) as m:
            m.addVar()
            m.optimize()
        return True
    except Exception:  # noqa: BLE001 (any import or licence failure means: not available)
        return False


class GurobiPersistent:
    """A Gurobi model mirroring ``arrays``; :meth:`solve` syncs it and solves."""

    def __init__(self, arrays, threads: int | None = 1):
        import gurobipy as gp
        import scipy.sparse as sp

        self.a = arrays
        self.env = gp.Env(params={"OutputFlag": 0})
        self.m = gp.Model(env=self.env)
        if threads is not None:
            self.m.Params.Threads = int(threads)
        vtype = np.where(arrays.is_int, gp.GRB.INTEGER, gp.GRB.CONTINUOUS)
        self.x = self.m.addMVar(arrays.num_cols, lb=arrays.lb, ub=arrays.ub, vtype=vtype)
        A = sp.csr_matrix((arrays.data, arrays.indices, arrays.indptr), shape=(arrays.num_rows, arrays.num_cols))
        lo, hi = arrays.row_lo, arrays.row_hi
        self.eq = np.flatnonzero(lo == hi)
        self.le = np.flatnonzero(np.isfinite(hi) & (lo != hi))
        self.ge = np.flatnonzero(np.isfinite(lo) & (lo != hi))
        self.groups = []
        for rows, sense, rhs in ((self.eq, "=", lo), (self.le, "<", hi), (self.ge, ">", lo)):
            if rows.size:
                c = self.m.addMConstr(A[rows], self.x, sense, rhs[rows])
                self.groups.append((rows, rhs is lo, c.tolist()))
        self.row_map = {}
        for rows, _, cons in self.groups:
            for r, c in zip(rows, cons, strict=True):
                self.row_map.setdefault(int(r), []).append(c)
        self.vars = self.x.tolist()
        self.row_of = np.repeat(np.arange(arrays.num_rows), np.diff(arrays.indptr))
        self.m.setObjective(arrays.cost @ self.x + arrays.offset)
        self.data = arrays.data.copy()
        self.m.update()

    def _sync(self) -> None:
        a = self.a
        self.x.LB, self.x.UB = a.lb, a.ub
        for rows, is_lo, cons in self.groups:
            vals = (a.row_lo if is_lo else a.row_hi)[rows]
            self.m.setAttr("RHS", cons, vals.tolist())
        changed = np.flatnonzero(a.data != self.data)
        for p in changed:
            var = self.vars[int(a.indices[p])]
            for c in self.row_map.get(int(self.row_of[p]), ()):
                self.m.chgCoeff(c, var, float(a.data[p]))
        self.data[changed] = a.data[changed]

    def solve(self, options: SolveOptions, start: tuple | None = None) -> Solution:
        import gurobipy as gp

        m = self.m
        try:
            self._sync()
            m.reset()
            m.Params.TimeLimit = float(options.time_limit) if options.time_limit is not None else gp.GRB.INFINITY
            if options.mip_gap is not None:
                m.Params.MIPGap = float(options.mip_gap)
            tol = integrality_policy(self.a, None, "IntFeasTol")
            m.Params.IntFeasTol = max(float(tol), 1e-9) if tol is not None else 1e-5
            st = np.full(self.a.num_cols, gp.GRB.UNDEFINED)
            if start is not None:
                st[np.asarray(start[0])] = start[1]
            self.x.Start = st
            t0 = time.perf_counter()
            m.optimize()
            elapsed = time.perf_counter() - t0
        except gp.GurobiError as exc:
            return Solution("error", solver=NAME, message=str(exc))
        S = gp.GRB
        has = m.SolCount > 0
        if m.Status == S.OPTIMAL:
            status = "optimal"
        elif m.Status in (S.INFEASIBLE, S.INF_OR_UNBD):
            status = "infeasible"
        elif m.Status in (S.TIME_LIMIT, S.NODE_LIMIT, S.SOLUTION_LIMIT, S.INTERRUPTED):
            status = "time_limit_feasible" if has else "time_limit_infeasible"
        else:
            status = "error"
        x = np.array(self.x.X, float) if has and status not in ("infeasible", "error") else None
        return Solution(status, x=x, objective=float(m.ObjVal) if x is not None else float("nan"),
                        gap=float(m.MIPGap) if x is not None else float("inf"), time=elapsed,
                        nodes=int(m.NodeCount), solver=NAME, message=f"status {m.Status}")
