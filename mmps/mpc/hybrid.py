"""Hybrid MPC controllers ``{R,S,T}-{RMP,BMP}`` (MILP) and ``{R,S,T}-{REL,BEL}`` (MIQCP).

The MPC problem (paper eqs. hmpcj-hmpcphi; :func:`mmps.encode.mpc.build_mpc`) is compiled ONCE per
controller. Per control step only two things change, as bounds and row bounds of the built model:
``x(0) = x_measured`` (column bounds) and ``x_ref(k+1..k+Np)`` (the slack rows' bounds). The shifted
previous solution goes in as a MIP start, by default its binaries only (DESIGN.md section 5: on a
fresh solver object per step this gave by far the best closed-loop cost with HiGHS; the solver then
completes the continuous part itself). Back ends: HiGHS (MILP, default), SCIP (MILP and MIQCP).
"""

from __future__ import annotations

import time
from typing import Any, Literal

import numpy as np

from mmps.errors import MmpsError, SolverError
from mmps.mpc.controller import Plan, PlanController
from mmps.mpc.result import StepResult
from mmps.spec.problem import ControllerSpec, Problem

#: a generous default time limit per control step (s); the paper states none
DEFAULT_TIME_LIMIT = 60.0
#: a requested limit of 0 means "as little as the solver allows"
MIN_TIME_LIMIT = 1e-6
BACKENDS = ("highs", "scip")
StartMode = Literal["binaries", "full", "none"]


def _backend(name: str):
    if name == "highs":
        from mmps.solvers import highs

        return highs
    if name == "scip":
        from mmps.solvers import scip

        return scip
    raise SolverError(f"unknown solver {name!r} for a hybrid controller; expected one of {list(BACKENDS)}")


class HybridController(PlanController):
    """A MILP / MIQCP MPC controller over horizon ``Np``, built once (``builds == 1``).

    ``start``: the MIP start from the shifted previous solution: ``"binaries"`` (default), ``"full"``
    (the whole shifted vector) or ``"none"``. ``time_limit`` (s, per step) and ``mip_gap`` go to the
    solver; a time-limit stop with an incumbent applies the incumbent, without one the controller
    falls back to the shifted previous plan.
    """

    def __init__(self, problem: Problem, spec: ControllerSpec, horizon: int, *, time_limit: float | None = None,
                 mip_gap: float | None = None, solver: str | None = None, start: StartMode = "binaries",
                 threads: int | None = 1, encoding: str = "onehot"):
        from mmps.encode.mpc import build_mpc
        from mmps.solvers.base import SolveOptions, check_capabilities

        if spec.target not in ("milp", "miqcp"):
            raise MmpsError(f"controller {spec.name!r} has target {spec.target!r}; a hybrid controller needs milp "
                            "or miqcp")
        if spec.model not in problem.hybrid_models:
            raise MmpsError(f"controller {spec.name!r} uses hybrid model {spec.model!r}, which the spec does not "
                            f"declare (hybrid models: {', '.join(problem.hybrid_models) or 'none'}); run `mmps fit` "
                            "first if it is a fitted model")
        missing = [c for c in spec.constraints if c not in problem.hybrid_constraints]
        if missing:
            raise MmpsError(f"controller {spec.name!r} uses hybrid constraints {missing}, which the spec does not "
                            f"declare (hybrid constraints: {', '.join(problem.hybrid_constraints) or 'none'})")
        if start not in ("binaries", "full", "none"):
            raise MmpsError(f"start must be 'binaries', 'full' or 'none', got {start!r}")
        n, m = len(problem.states), len(problem.inputs)
        lo, hi = problem.lo[n:], problem.hi[n:]
        super().__init__(spec.name, horizon, np.clip(np.zeros(m), lo, hi))
        self.solver = solver or spec.solver or ("highs" if spec.target == "milp" else "scip")
        self.backend = _backend(self.solver)
        mpc = problem.mpc
        theta_x = mpc.theta_x if mpc is not None else None
        theta_u = mpc.theta_u if mpc is not None else None
        self.mpc = build_mpc(problem.states, problem.inputs, problem.hybrid_models[spec.model],
                             [problem.hybrid_constraints[c] for c in spec.constraints], int(horizon),
                             theta_x=theta_x, theta_u=theta_u, target=spec.target, name=spec.name,
                             encoding=encoding)
        self.builds += 1
        model = self.mpc.model
        check_capabilities(self.solver, self.backend.CAPABILITIES, integer=model.num_integers > 0,
                           quadratic=model.is_quadratic, nonlinear=False, target=spec.target)
        tl = DEFAULT_TIME_LIMIT if time_limit is None else max(float(time_limit), MIN_TIME_LIMIT)
        self.options = SolveOptions(time_limit=tl, mip_gap=mip_gap, threads=threads)
        self.start = start
        self.last_vector: np.ndarray | None = None
        self.updates = 0  # number of changed bounds / row bounds at the last step

    def reset(self) -> None:
        super().reset()
        self.last_vector = None

    def solve(self, k: int, x0: np.ndarray, ref_window: np.ndarray, warm: Plan | None) -> StepResult:
        upd = self.mpc.set_initial_state(x0)
        upd.extend(self.mpc.set_reference(ref_window))
        self.updates = len(upd)
        start = None
        if self.start != "none" and self.last_vector is not None:
            v = self.mpc.shifted_start(self.last_vector)
            idx = self.mpc.integer_cols if self.start == "binaries" else np.arange(v.size, dtype=np.int32)
            start = (idx, v[idx])
        t0 = time.perf_counter()
        sol = self.backend.solve(self.mpc.model, self.options, start)
        elapsed = time.perf_counter() - t0
        info: dict[str, Any] = {"nodes": sol.nodes, "solver": self.solver, "solver_time": sol.time,
                                "updates": self.updates}
        if not sol.has_solution:
            return StepResult(np.empty((0, 0)), np.empty((0, 0)), sol.status, gap=sol.gap, solve_time=elapsed,
                              message=sol.message, info=info)
        v = np.asarray(sol.x, float)
        self.last_vector = v
        modes = self.mpc.active_modes(v)
        return StepResult(self.mpc.inputs_of(v), self.mpc.states_of(v)[1:], sol.status, objective=sol.objective,
                          gap=sol.gap, modes={name: [step[name] for step in modes] for name in modes[0]},
                          solve_time=elapsed, message=sol.message, info=info)

    def _fallback(self, failed, x0, warm):
        # keep the MIP start in step with the applied (shifted) plan
        if self.last_vector is not None:
            self.last_vector = self.mpc.shifted_start(self.last_vector, x0)
        return super()._fallback(failed, x0, warm)
