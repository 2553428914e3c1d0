"""The peer paths of the real-time benchmark as controllers: the same MILP through Pyomo GDP (rebuilt
every step) or cvxpy (parametrized, or rebuilt with ``rebuild=True``), both solved by HiGHS.

They take the controller's hybrid model and MMPS constraints from the spec exactly as
:class:`~mmps.mpc.hybrid.HybridController` does, with the declared-box big-M, so on the same state
they solve the same MILP (same optimum within the MIP gap). ``info``: ``model_time`` (the modelling
layer's share of the step), ``solver_time`` (HiGHS's own), ``nodes`` is not available (0).
"""

from __future__ import annotations

import time

import numpy as np

from mmps.errors import MmpsError
from mmps.mpc.controller import PlanController
from mmps.mpc.hybrid import DEFAULT_TIME_LIMIT
from mmps.mpc.result import StepResult

PEERS = ("pyomo", "cvxpy", "cvxpy-rebuild")


class PeerController(PlanController):
    """``kind`` is one of :data:`PEERS`; ``time_limit`` (s per step) and ``mip_gap`` go to HiGHS."""

    def __init__(self, problem, spec, horizon: int, kind: str = "pyomo", *, time_limit: float | None = None,
                 mip_gap: float | None = None, threads: int = 1):
        if kind not in PEERS:
            raise MmpsError(f"unknown peer {kind!r}; expected one of {list(PEERS)}")
        if spec.target != "milp":
            raise MmpsError(f"the peers solve MILP controllers; {spec.name!r} has target {spec.target!r}")
        if spec.model in problem.model_families:
            raise MmpsError(f"the peers take one prediction model; {spec.name!r} uses the model family {spec.model!r}")
        n, m = len(problem.states), len(problem.inputs)
        super().__init__(f"{spec.name}[{kind}]", horizon, np.clip(np.zeros(m), problem.lo[n:], problem.hi[n:]))
        self.kind = kind
        self.states, self.inputs = problem.states, problem.inputs
        self.model = problem.hybrid_models[spec.model]
        self.constraints = [problem.hybrid_constraints[c] for c in spec.constraints]
        mpc = problem.mpc
        self.theta_x = mpc.theta_x if mpc is not None else np.ones(n)
        self.theta_u = mpc.theta_u if mpc is not None else np.zeros(m)
        self.time_limit = DEFAULT_TIME_LIMIT if time_limit is None else float(time_limit)
        self.mip_gap, self.threads = mip_gap, threads
        self._cvx = None
        if kind == "cvxpy":
            self._cvx = self._build_cvxpy()
            self.builds += 1

    def _build_cvxpy(self):
        from mmps.solvers.cvxpy_bigm import CvxpyBigM

        return CvxpyBigM(self.states, self.inputs, self.model, self.constraints, self.horizon, self.theta_x,
                         self.theta_u)

    def solve(self, k: int, x0: np.ndarray, ref_window: np.ndarray, warm) -> StepResult:
        t0 = time.perf_counter()
        opts = dict(time_limit=self.time_limit, mip_gap=self.mip_gap, threads=self.threads)
        if self.kind == "pyomo":
            from mmps.solvers import pyomo_gdp

            sol = pyomo_gdp.solve(self.states, self.inputs, self.model, self.constraints, self.horizon, x0,
                                  ref_window, self.theta_x, self.theta_u, **opts)
            self.builds += 1
        else:
            cvx = self._cvx
            if self.kind == "cvxpy-rebuild":
                cvx = self._build_cvxpy()
                self.builds += 1
            sol = cvx.solve(x0, ref_window, **opts)
        elapsed = time.perf_counter() - t0
        info = {"solver": "highs", "solver_time": sol.solve_time, "model_time": elapsed - sol.solve_time, "nodes": 0}
        if not sol.has_solution:
            return StepResult(np.empty((0, 0)), np.empty((0, 0)), sol.status, solve_time=sol.solve_time, info=info)
        return StepResult(sol.U, sol.X[1:], sol.status, objective=sol.objective, gap=sol.gap,
                          solve_time=sol.solve_time, info=info)
