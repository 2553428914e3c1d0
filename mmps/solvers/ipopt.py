"""IPOPT (and CasADi's SQP for the real-time iteration) on a built NLP (:class:`mmps.encode.nlp.NlpProblem`).

:class:`NlpSolver` creates the CasADi solver once (``nlpsol``, from the compiled library of
:mod:`mmps.solvers.jit` when a C compiler is there) and solves it for new parameters, a start and,
optionally, start multipliers. Methods:

- ``ipopt``: interior point to a local optimum (``tol`` 1e-6);
- ``rti``: the real-time iteration, one SQP step (``sqpmethod``, exact Hessian, ``max_iter = 1``, QP by
  qrqp): a limit by design, so its status is ``time_limit_feasible`` when the step is finite and lands
  within ``feas_tol`` (:data:`RTI_FEAS_TOL`: any residual) of the constraints, ``time_limit_infeasible``
  otherwise, ``locally_optimal`` when the start already met SQP's optimality test; ``info['violation']``
  holds the residual, an ``error`` status a failed QP.

Statuses follow :mod:`mmps.solvers.base`.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from mmps.errors import SolverError
from mmps.solvers.base import Capabilities, Solution

NAME = "ipopt"
CAPABILITIES = Capabilities(integer=False, quadratic_rows=True, nonlinear=True)
METHODS = ("ipopt", "rti")

#: IPOPT from an arbitrary start: its own defaults (barrier from mu = 0.1), tol 1e-6
IPOPT_COLD: dict[str, Any] = {"tol": 1e-6, "max_iter": 1000}
#: IPOPT from the shifted previous solution (primal and multipliers): keep the start where it is (the
#: default bound_push moves a plan with inputs on their bounds) and start the barrier small
IPOPT_WARM: dict[str, Any] = {**IPOPT_COLD, "warm_start_init_point": "yes", "warm_start_bound_push": 1e-9,
                              "warm_start_mult_bound_push": 1e-9, "mu_init": 1e-6, "bound_push": 1e-9,
                              "bound_frac": 1e-9}
#: the real-time iteration's SQP step, its QP by qrqp (CasADi's active-set QP; qpOASES, kept as
#: ``RTI_QPOASES`` for ablation, measured slower on the vehicle's closed loop: docs/realtime.md)
RTI: dict[str, Any] = {"qpsol": "qrqp", "max_iter": 1, "print_header": False, "print_iteration": False,
                       "print_status": False, "error_on_fail": False,
                       "qpsol_options": {"print_iter": False, "print_header": False, "print_info": False,
                                         "error_on_fail": False}}
RTI_QPOASES: dict[str, Any] = {**RTI, "qpsol": "qpoases", "qpsol_options": {"printLevel": "none",
                                                                            "error_on_fail": False}}
#: the constraint violation an RTI step may keep: any. Its shooting gaps and constraint residuals are the
#: iteration's linearization error, which the next steps close; the step is feasible for its QP. Measured
#: (docs/realtime.md): at the handling limits on the higher-fidelity plant the gaps reach 0.4, and a
#: tolerance of 1e-2 made 31 of 40 steps fall back (39 % error against 6 % accepting every step).
RTI_FEAS_TOL = float("inf")
#: options that go to ``nlpsol`` itself (not prefixed with ``ipopt.``)
NLPSOL_KEYS = ("print_time", "expand", "error_on_fail")
_LOCAL = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
_INFEASIBLE = ("Infeasible_Problem_Detected",)
_LIMIT = ("Maximum_Iterations_Exceeded", "Maximum_CpuTime_Exceeded", "Maximum_WallTime_Exceeded")


class NlpSolver:
    """A solver of ``problem`` built once: ``method`` (:data:`METHODS`), IPOPT ``options`` (over the
    method's defaults), ``time_limit`` (IPOPT wall seconds per solve), ``jit`` (``None``: when a C
    compiler exists), ``feas_tol`` (the largest constraint violation a limited solve may keep)."""

    def __init__(self, problem, *, method: str = "ipopt", options: dict[str, Any] | None = None,
                 time_limit: float | None = None, jit: bool | None = None, feas_tol: float | None = None):
        import casadi as ca

        from mmps.solvers import jit as jitlib
        from mmps.solvers.quiet import silence_stdout

        if method not in METHODS:
            raise SolverError(f"unknown NLP method {method!r}; expected one of {list(METHODS)}")
        self.problem, self.method = problem, method
        default_tol = RTI_FEAS_TOL if method == "rti" else problem.feas_tol
        self.feas_tol = float(feas_tol if feas_tol is not None else default_tol)
        if method == "ipopt":
            plugin = "ipopt"
            opts: dict[str, Any] = {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False}
            merged = {**IPOPT_COLD, **(options or {})}
            if time_limit is not None:
                merged["max_wall_time"] = float(time_limit)
            for k, v in merged.items():
                opts[k if "." in k or k in NLPSOL_KEYS else f"ipopt.{k}"] = v
        else:
            plugin = "sqpmethod"
            opts = {**RTI, "print_time": False, **(options or {})}
        self.jit = jitlib.available(jit)
        with silence_stdout():
            if self.jit:
                plain = {k: v for k, v in opts.items() if k != "expand"}
                lib = jitlib.library(problem, plugin, plain)
                self.solver = ca.nlpsol(problem.name, plugin, str(lib), plain)
            else:
                self.solver = ca.nlpsol(problem.name, plugin, problem.nlp, opts)
        self.plugin = plugin

    def solve(self, x0, xref, uref=None, start=None, lam_x=None, lam_g=None, u_prev=None, offset=None) -> Solution:
        """One solve for ``x0``, ``xref`` (``uref``, ``u(-1)`` = ``u_prev`` when the NLP has rate terms,
        the offsets ``d`` when it was built with them)
        from ``start`` (default: the box centre) and the
        multipliers ``lam_x`` / ``lam_g`` if given; ``info`` holds ``iterations``, ``violation``, the
        point ``w`` and the multipliers ``lam_x``, ``lam_g``."""
        from mmps.solvers.quiet import silence_stdout

        nlp = self.problem
        p = nlp.parameters(x0, xref, uref, u_prev, offset)
        w0 = nlp.initial_guess("center", xref) if start is None else np.asarray(start, float)
        args = dict(x0=w0, p=p, lbx=nlp.lbw, ubx=nlp.ubw, lbg=nlp.lbg, ubg=nlp.ubg)
        if lam_x is not None:
            args["lam_x0"] = lam_x
        if lam_g is not None:
            args["lam_g0"] = lam_g
        t0 = time.perf_counter()
        if self.method == "rti":
            with silence_stdout():
                res = self.solver(**args)
        else:
            res = self.solver(**args)
        elapsed = time.perf_counter() - t0
        stats = self.solver.stats()
        ret = str(stats.get("return_status", ""))
        w = np.array(res["x"], float).reshape(-1)
        viol = nlp.violation(np.array(res["g"], float))
        finite = bool(np.all(np.isfinite(w)))
        if not finite:
            status = "error"
        elif ret in _LOCAL and viol <= self.feas_tol:
            status = "locally_optimal"
        elif self.method == "rti" and ret in _LIMIT + _LOCAL:
            status = "time_limit_feasible" if viol <= self.feas_tol else "time_limit_infeasible"
        elif ret in _LOCAL:
            status = "locally_optimal"
        elif ret in _INFEASIBLE:
            status = "infeasible"
        elif ret in _LIMIT:
            status = "time_limit_feasible" if viol <= self.feas_tol else "time_limit_infeasible"
        else:
            status = "error"
        ok = status in ("locally_optimal", "time_limit_feasible")
        return Solution(status=status, x=w if ok else None, objective=float(res["f"]) if ok else float("nan"),
                        gap=float("nan"), time=elapsed, nodes=0, solver=self.method, message=ret,
                        info={"iterations": int(stats.get("iter_count", 0)), "violation": viol, "w": w,
                              "lam_x": np.array(res["lam_x"], float).reshape(-1),
                              "lam_g": np.array(res["lam_g"], float).reshape(-1)})


def solve(nlp, x0, xref, uref=None, start=None, **options: Any) -> Solution:
    """Build an IPOPT solver for ``nlp`` and solve it once (``options``: those of :class:`NlpSolver`)."""
    return NlpSolver(nlp, **options).solve(x0, xref, uref, start)
