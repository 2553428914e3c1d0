"""Nonlinear MPC controllers NL-1 and NL-5 (CasADi multiple shooting + IPOPT, paper section III).

The NLP (:func:`mmps.encode.nlp.build_nlp`) uses the spec's one-control-step map ``F(x, u)`` (RK4
substeps, input held) and its nonlinear constraints ``lo <= G(x, u) <= hi`` with the nominal
parameters (the prediction model keeps ``mu0``), the paper's l1 objective through slacks. It is built
once (``nlpsol`` reused); a step only passes ``x0``, the reference window and the start.

- ``NL-1`` (``starts=1``): one solve from the shifted previous solution.
- ``NL-5`` (``starts=5``): five solves, from the shifted previous solution, a random point in the box,
  the lower bounds, the upper bounds and the box centre; the best feasible (lowest objective) wins.

At the first step there is no previous solution: the "shifted previous" start is then the reference
window for the states and the hold input (0 clipped to the box) for the inputs (ours; the paper does
not say).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from mmps.errors import MmpsError
from mmps.mpc.controller import Plan, PlanController
from mmps.mpc.result import USABLE, StepResult
from mmps.spec.problem import ControllerSpec, Problem

#: IPOPT settings for a warm-started MPC (ours, measured on the vehicle, maneuver 2): with IPOPT's
#: defaults the solve pushes the shifted plan (often with inputs on their bounds) off by ``bound_push``
#: and ends in restoration failures even from the exact optimum; with these it converges from there
#: in ~10-40 iterations. Overridden by ``ipopt_options``.
IPOPT_WARM = {"warm_start_init_point": "yes", "warm_start_bound_push": 1e-9, "warm_start_mult_bound_push": 1e-9,
              "mu_init": 1e-6, "bound_push": 1e-9, "bound_frac": 1e-9, "max_iter": 1000}
#: the order of NL-5's starts (the first is NL-1's)
START_KINDS = ("shifted", "random", "lower", "upper", "center")


def _jit_options() -> dict[str, Any]:
    """``nlpsol`` options compiling the NLP's functions with the system C compiler (CasADi ``jit``).

    Measured on the vehicle at ``Np = 10``: the exact Hessian of the Lagrangian drops from ~3.2 ms
    to ~0.23 ms per evaluation, a solve from ~60 ms to ~28 ms; the build takes ~10 s longer."""
    import shutil

    if not (shutil.which("gcc") or shutil.which("cc")):
        raise MmpsError("jit needs a C compiler (gcc or cc) on the PATH; install one or run without jit")
    return {"jit": True, "compiler": "shell", "jit_options": {"flags": ["-O1"], "verbose": False}}


class NonlinearController(PlanController):
    """NL-``starts`` over horizon ``Np``; ``time_limit`` is IPOPT's wall-time limit per solve (s);
    ``jit`` compiles the NLP's derivative functions with the C compiler (faster steps, slower build)."""

    def __init__(self, problem: Problem, spec: ControllerSpec, horizon: int, *, time_limit: float | None = None,
                 system=None, seed: int = 0, ipopt_options: dict[str, Any] | None = None, starts: int | None = None,
                 jit: bool = False):
        import casadi as ca

        from mmps.encode.nlp import build_nlp

        if spec.target != "nlp":
            raise MmpsError(f"controller {spec.name!r} has target {spec.target!r}; NL controllers need nlp")
        if problem.model is None:
            raise MmpsError(f"controller {spec.name!r} needs the spec's nonlinear model, which {problem.name!r} "
                            "does not declare")
        if system is None:
            from mmps.system import System

            system = System.from_problem(problem)
        self.starts = int(starts if starts is not None else spec.starts)
        if not 1 <= self.starts <= len(START_KINDS):
            raise MmpsError(f"controller {spec.name!r}: starts must be 1..{len(START_KINDS)}, got {self.starts}")
        n = len(problem.states)
        super().__init__(spec.name, horizon, np.clip(np.zeros(len(problem.inputs)), problem.lo[n:], problem.hi[n:]))
        self.system = system
        idx = self._constraint_index(spec, system)
        x = ca.MX.sym("x", system.nx)
        u = ca.MX.sym("u", system.nu)
        p0 = ca.DM(system.p0)
        # SX-expanded: the NLP's map over the horizon then evaluates scalar code (much faster than MX calls)
        F = ca.Function("F", [x, u], [system.casadi_step(x, u, p0)]).expand()
        G, g_bounds = None, None
        if idx:
            G = ca.Function("G", [x, u], [system.casadi_constraints(x, u, p0)[idx]]).expand()
            g_bounds = (system.constraint_lo[idx], system.constraint_hi[idx])
        mpc = problem.mpc
        theta_x = mpc.theta_x if mpc is not None else np.ones(n)
        theta_u = mpc.theta_u if mpc is not None else np.zeros(len(problem.inputs))
        self.constraint_names = [system.constraint_names[i] for i in idx]
        self.nlp = build_nlp(F, G, int(horizon), x_bounds=(problem.lo[:n], problem.hi[:n]),
                             u_bounds=(problem.lo[n:], problem.hi[n:]), theta_x=theta_x, theta_u=theta_u,
                             g_bounds=g_bounds, time_limit=time_limit,
                             ipopt_options={**IPOPT_WARM, **(_jit_options() if jit else {}), **(ipopt_options or {})},
                             name=spec.name.replace("-", "_"))
        self.builds += 1
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self.last_w: np.ndarray | None = None

    @staticmethod
    def _constraint_index(spec: ControllerSpec, system) -> list[int]:
        """``[nonlinear]``: every nonlinear constraint; otherwise the named ones."""
        names = list(spec.constraints)
        if names == ["nonlinear"]:
            return list(range(len(system.constraint_names)))
        bad = [c for c in names if c not in system.constraint_names]
        if bad:
            raise MmpsError(f"controller {spec.name!r} names constraints {bad}; the nonlinear constraints are "
                            f"{system.constraint_names} (or write [nonlinear] for all)")
        return [system.constraint_names.index(c) for c in names]

    def reset(self) -> None:
        super().reset()
        self.last_w = None
        self.rng = np.random.default_rng(self.seed)

    def start_vector(self, kind: str, x0: np.ndarray, ref_window: np.ndarray) -> np.ndarray:
        nlp = self.nlp
        if kind != "shifted":
            return nlp.initial_guess(kind, ref_window, self.rng)
        if self.last_w is not None:
            return nlp.shifted_start(self.last_w, ref_window)
        return nlp.guess(ref_window, np.tile(self.u_hold, (self.horizon, 1)), ref_window)

    def solve(self, k: int, x0: np.ndarray, ref_window: np.ndarray, warm: Plan | None) -> StepResult:
        best = None
        tried: list[dict[str, Any]] = []
        total = 0.0
        for kind in START_KINDS[: self.starts]:
            t0 = time.perf_counter()
            sol = self.nlp.solve(x0, ref_window, start=self.start_vector(kind, x0, ref_window))
            total += time.perf_counter() - t0
            tried.append({"start": kind, "status": sol.status, "objective": sol.objective,
                          "iterations": sol.info.get("iterations", 0), "message": sol.message})
            if sol.status in USABLE and sol.x is not None and (best is None or sol.objective < best[1].objective):
                best = (kind, sol)
        info: dict[str, Any] = {"starts": tried}
        if best is None:
            status = tried[0]["status"] if len(tried) == 1 else _worst(tried)
            return StepResult(np.empty((0, 0)), np.empty((0, 0)), status, solve_time=total,
                              message="; ".join(f"{t['start']}: {t['message']}" for t in tried), info=info)
        kind, sol = best
        info["best_start"] = kind
        self.last_w = np.asarray(sol.x, float)
        return StepResult(self.nlp.inputs_of(sol.x), self.nlp.states_of(sol.x), sol.status, objective=sol.objective,
                          solve_time=total, message=sol.message, info=info)

    def _fallback(self, failed, x0, warm):
        if self.last_w is not None and warm is not None:
            self.last_w = self.nlp.guess(warm.x, warm.u, warm.x)
        return super()._fallback(failed, x0, warm)


def _worst(tried: list[dict[str, Any]]) -> str:
    """The status of a step where no start gave a usable point: a limit if any start hit one."""
    statuses = [t["status"] for t in tried]
    for s in ("time_limit_infeasible", "infeasible", "error"):
        if s in statuses:
            return s
    return statuses[0]
