"""Nonlinear MPC controllers NL-1, NL-5 (paper section III) and NL-RTI (ours): CasADi multiple shooting.

The NLP (:func:`mmps.encode.nlp.build_nlp`, lean form) uses the spec's one-control-step map ``F(x, u)``
(RK4 substeps, input held) with the nominal parameters (the prediction model keeps ``mu0``) and the
paper's l1 objective through slacks. Its path constraints are the controller's ``options.bounds``
(named spec quantities, each ``<= bound``: e.g. every friction ratio on its own, without ``max`` /
``min``) if it declares them, else the spec's nonlinear constraints it names. It is built once; a step
only passes ``x0``, the reference window and the start.

- ``NL-1`` (``starts=1``): one IPOPT solve from the shifted previous solution, primal and multipliers.
- ``NL-5`` (``starts=5``): five solves, from the shifted previous solution and from four box starts
  (a random point of the input box, its lower bounds, its upper bounds, its centre); the best
  feasible (lowest objective) wins. A box start holds that input over the horizon with the states of
  the model's rollout from ``x0`` (``box="rollout"``: it meets the dynamics, so IPOPT starts near
  feasibility; ``box="vertex"``, the point of the whole decision box, states too, is the ablation:
  docs/realtime.md measures both). Every start runs to IPOPT's convergence on its cold-start options
  (:data:`~mmps.solvers.ipopt.IPOPT_COLD`): a cap per start or a cutoff on its running objective
  would drop starts that go on to win.
- ``NL-RTI`` (``options.method: rti``): one SQP step per control step from the shifted previous
  solution (the real-time iteration); the first step, which has none, is solved to convergence by IPOPT
  on its cold options (the iteration follows the branch its first solution picks: at the handling
  limits on the higher-fidelity plant the warm-option first solution led it to 18 % tracking error,
  the cold one to 6 %; NL-1 tracks the same from either, in fewer iterations from the warm one).

``offset=True`` (with ``offset_gain``, ``offset_decay``: the hybrid controllers' ``Estimate`` stage,
:class:`mmps.mpc.stages.Estimate`) is offset-free MPC on the nonlinear model: the error
``e = x(k) - F(x(k-1), u(k-1))`` of the NLP's own step map, filtered, added to the predicted steps as a
parameter of the one compiled NLP.

At the first step there is no previous solution: the "shifted previous" start is then the reference
window for the states and the hold input (0 clipped to the box) for the inputs, with the warm IPOPT
options (ours; the paper does not say; the cold options took as many or more iterations there).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from mmps.encode.mpc import mpc_terms
from mmps.errors import MmpsError
from mmps.mpc.controller import Plan, PlanController
from mmps.mpc.result import USABLE, StepResult
from mmps.spec.problem import ControllerSpec, Problem

#: the order of NL-5's starts (the first is NL-1's)
START_KINDS = ("shifted", "random", "lower", "upper", "center")
#: how a box start is made: ``vertex`` (the point of the whole decision box: states too) or ``rollout``
#: (the input at that point of its box, held, with the model's states from ``x0``)
BOX_STARTS = ("vertex", "rollout")


class NonlinearController(PlanController):
    """NL-``starts`` (or the RTI) over horizon ``Np``; ``time_limit`` is IPOPT's wall-time limit per solve
    (s); ``jit`` compiles the NLP's derivatives (``None``: when a C compiler is on the PATH).

    Ablation switches, each default the measured better choice (docs/realtime.md): ``warm_multipliers``
    (pass the shifted multipliers with the shifted primal start), ``lean`` (no slacks for zero weights,
    no ``e >= 0``), ``split`` (``options.bounds`` instead of the spec's constraints), ``cold_box``
    (IPOPT's cold-start options for NL-5's box starts; off: the warm ones), ``box`` (:data:`BOX_STARTS`),
    ``box_options`` (IPOPT options of the box starts only, e.g. ``max_iter``), ``method`` (``ipopt`` or
    ``rti``); ``offset``, ``offset_gain``, ``offset_decay``: offset-free MPC (module docstring).
    ``path_constraints``: ``(G, (lo, hi), names)`` with ``G(x, u)`` a CasADi function, instead
    of the spec's constraints (e.g. a hybrid constraint approximation, :mod:`mmps.bench.budget`)."""

    def __init__(self, problem: Problem, spec: ControllerSpec, horizon: int, *, time_limit: float | None = None,
                 system=None, seed: int = 0, ipopt_options: dict[str, Any] | None = None, starts: int | None = None,
                 jit: bool | None = None, method: str | None = None, warm_multipliers: bool = True,
                 lean: bool = True, split: bool = True, cold_box: bool = True, box: str = "rollout",
                 box_options: dict[str, Any] | None = None, path_constraints=None, offset: bool = False,
                 offset_gain: float = 0.5, offset_decay: float = 0.8):
        import casadi as ca

        from mmps.encode.nlp import build_nlp
        from mmps.mpc.stages import Estimate
        from mmps.solvers.ipopt import IPOPT_COLD, IPOPT_WARM, METHODS, NlpSolver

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
        self.method = str(method or spec.options.get("method", "ipopt"))
        if self.method not in METHODS:
            raise MmpsError(f"controller {spec.name!r}: options.method must be one of {list(METHODS)}, "
                            f"got {self.method!r}")
        n = len(problem.states)
        super().__init__(spec.name, horizon, np.clip(np.zeros(len(problem.inputs)), problem.lo[n:], problem.hi[n:]))
        self.system = system
        x = ca.MX.sym("x", system.nx)
        u = ca.MX.sym("u", system.nu)
        p0 = ca.DM(system.p0)
        # SX-expanded: the NLP's map over the horizon then evaluates scalar code (much faster than MX calls)
        F = ca.Function("F", [x, u], [system.casadi_step(x, u, p0)]).expand()
        soft = None
        if path_constraints is None:
            path_constraints, soft = self._path_constraints(spec, problem, system, split, x, u, p0)
        G, g_bounds, self.constraint_names = path_constraints
        mpc = problem.mpc
        theta_x = mpc.theta_x if mpc is not None else np.ones(n)
        theta_u = mpc.theta_u if mpc is not None else np.zeros(len(problem.inputs))
        terms = mpc_terms(problem, int(horizon))
        #: the input reference ``u_ref(0..Np-1)`` (the spec's, as the hybrid controllers use it; moved
        #: per step by :meth:`set_input_reference`)
        self.uref = self.uref0 = terms.get("uref")
        self.nlp = build_nlp(F, G, int(horizon), x_bounds=(problem.lo[:n], problem.hi[:n]),
                             u_bounds=(problem.lo[n:], problem.hi[n:]), theta_x=theta_x, theta_u=theta_u,
                             g_bounds=g_bounds, lean=lean, name=spec.name.replace("-", "_"),
                             theta_du=terms.get("theta_du"), du_max=terms.get("du_max"),
                             theta_terminal=terms.get("theta_terminal"), soft_states=terms.get("soft_states"),
                             soft_margin=terms.get("soft_margin", 0.1), g_soft=soft,
                             objective=terms.get("objective", "l1"), offset=offset)
        self.estimate = Estimate(offset, offset_gain, offset_decay)
        self._x_prev: np.ndarray | None = None  # the state measured at the previous step (offset)
        self._d = np.zeros(n)  # the filtered offset estimate
        self.offset: np.ndarray | None = None  # this step's offsets d(0..Np-1), (Np, nx)
        extra = dict(ipopt_options or {})
        common = dict(time_limit=time_limit, jit=jit)
        self.warm = NlpSolver(self.nlp, options={**IPOPT_WARM, **extra}, **common)
        if box not in BOX_STARTS:
            raise MmpsError(f"controller {spec.name!r}: box must be one of {list(BOX_STARTS)}, got {box!r}")
        self.box = box
        self.cold = NlpSolver(self.nlp, options={**IPOPT_COLD, **extra}, **common) if cold_box else self.warm
        base = IPOPT_COLD if cold_box else IPOPT_WARM
        self.boxed = (NlpSolver(self.nlp, options={**base, **extra, **box_options}, **common)
                      if box_options and self.starts > 1 else self.cold)
        self.rti = NlpSolver(self.nlp, method="rti", **common) if self.method == "rti" else None
        self.jit = self.warm.jit
        self.warm_multipliers = warm_multipliers
        self.builds += 1
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self.last_w: np.ndarray | None = None
        self.last_lam: tuple[np.ndarray, np.ndarray] | None = None

    @staticmethod
    def _path_constraints(spec: ControllerSpec, problem: Problem, system, split: bool, x, u, p0):
        """``((G, (lo, hi), names), soft)`` of the NLP's path constraints (``G`` None when there are
        none): ``soft`` the l1 weight of each output (0: hard; ``options.bounds`` are hard)."""
        import casadi as ca

        bounds = spec.options.get("bounds")
        if split and bounds:
            if not isinstance(bounds, dict) or not all(isinstance(v, (int, float)) for v in bounds.values()):
                raise MmpsError(f"controller {spec.name!r}: options.bounds must map spec quantities to numbers, "
                                f"got {bounds!r}")
            names = list(bounds)
            named = system.constraint_names if list(spec.constraints) == ["nonlinear"] else spec.constraints
            soft = [c for c in named if getattr(problem.constraints.get(c), "soft", 0)]
            if soft:  # the bounds stand for the constraints, hard: a soft penalty would be silently lost
                raise MmpsError(f"controller {spec.name!r}: options.bounds are hard, but constraints.{soft[0]}.soft "
                                "asks for a penalty; drop options.bounds to get it")
            G = ca.Function("G", [x, u], [system.casadi_named(names)(x, u, p0)]).expand()
            return (G, (np.full(len(names), -np.inf), np.array([float(bounds[k]) for k in names])), names), None
        names = list(spec.constraints)
        if names == ["nonlinear"]:
            idx = list(range(len(system.constraint_names)))
        else:
            bad = [c for c in names if c not in system.constraint_names]
            if bad:
                raise MmpsError(f"controller {spec.name!r} names constraints {bad}; the nonlinear constraints are "
                                f"{system.constraint_names} (or write [nonlinear] for all)")
            idx = [system.constraint_names.index(c) for c in names]
        if not idx:
            return (None, None, []), None
        G = ca.Function("G", [x, u], [system.casadi_constraints(x, u, p0)[idx]]).expand()
        chosen = [system.constraint_names[i] for i in idx]
        soft = [float(getattr(problem.constraints.get(c), "soft", 0.0) or 0.0) for c in chosen]
        return (G, (system.constraint_lo[idx], system.constraint_hi[idx]), chosen), soft

    def reset(self) -> None:
        super().reset()
        self.last_w = None
        self.last_lam = None
        self.uref = self.uref0
        self.rng = np.random.default_rng(self.seed)
        self._x_prev, self._d, self.offset = None, np.zeros_like(self._d), None

    def set_input_reference(self, uref) -> None:
        """``u_ref(0..Np-1)`` ``(Np, nu)`` for the next steps (None: the spec's)."""
        self.uref = None if uref is None else np.asarray(uref, float).reshape(self.horizon, -1)

    def _u_prev(self) -> np.ndarray | None:
        """``u(-1)``: the input applied at the previous step (None at the first)."""
        return None if self.previous is None else np.asarray(self.previous.u[0], float)

    def start_vector(self, kind: str, x0: np.ndarray, ref_window: np.ndarray) -> np.ndarray:
        nlp = self.nlp
        ctx = {"uref": self.uref, "u_prev": self._u_prev()}
        if kind != "shifted":
            if self.box == "rollout":
                return nlp.rollout_guess(kind, x0, ref_window, self.rng, **ctx)
            return nlp.initial_guess(kind, ref_window, self.rng, x0=x0, **ctx)
        if self.last_w is not None:
            return nlp.shifted_start(self.last_w, ref_window, x0=x0, **ctx)
        return nlp.guess(ref_window, np.tile(self.u_hold, (self.horizon, 1)), ref_window, x0=x0, **ctx)

    def _solve_start(self, kind: str, x0, ref_window):
        start = self.start_vector(kind, x0, ref_window)
        ctx = {"uref": self.uref, "u_prev": self._u_prev(), "offset": self.offset}
        if kind != "shifted":
            return self.boxed.solve(x0, ref_window, start=start, **ctx)
        lam = self.nlp.shifted_multipliers(*self.last_lam) if self.warm_multipliers and self.last_lam else (None, None)
        if self.last_w is None:  # first step: IPOPT to convergence (the RTI's start: cold options, see module doc)
            solver = self.cold if self.rti is not None else self.warm
        else:
            solver = self.rti if self.rti is not None else self.warm
        return solver.solve(x0, ref_window, start=start, lam_x=lam[0], lam_g=lam[1], **ctx)

    def _estimate(self, x0: np.ndarray) -> None:
        """The offsets of this step: ``e = x(k) - F(x(k-1), u(k-1))`` (0 at the first step), filtered and
        spread over the horizon by :class:`~mmps.mpc.stages.Estimate`."""
        est = self.estimate
        if not est.offset:
            return
        u_prev = self._u_prev()
        if self._x_prev is not None and u_prev is not None:
            e = np.asarray(x0, float) - np.asarray(self.nlp.f_fun(self._x_prev, u_prev), float).reshape(-1)
            self._d = est.filtered(self._d, e)
        self._x_prev = np.asarray(x0, float).copy()
        self.offset = est.profile(self._d, self.horizon)

    def solve(self, k: int, x0: np.ndarray, ref_window: np.ndarray, warm: Plan | None) -> StepResult:
        self._estimate(x0)
        best = None
        tried: list[dict[str, Any]] = []
        total = 0.0
        for kind in START_KINDS[: self.starts]:
            t0 = time.perf_counter()
            sol = self._solve_start(kind, x0, ref_window)
            total += time.perf_counter() - t0
            tried.append({"start": kind, "status": sol.status, "objective": sol.objective,
                          "iterations": sol.info.get("iterations", 0), "method": sol.solver,
                          "message": sol.message})
            if sol.status in USABLE and sol.x is not None and (best is None or sol.objective < best[1].objective):
                best = (kind, sol)
        info: dict[str, Any] = {"starts": tried, "iterations": sum(t["iterations"] for t in tried)}
        if best is None:
            status = tried[0]["status"] if len(tried) == 1 else _worst(tried)
            return StepResult(np.empty((0, 0)), np.empty((0, 0)), status, solve_time=total,
                              message="; ".join(f"{t['start']}: {t['message']}" for t in tried), info=info)
        kind, sol = best
        info["best_start"] = kind
        self.last_w = np.asarray(sol.x, float)
        self.last_lam = (sol.info["lam_x"], sol.info["lam_g"])
        return StepResult(self.nlp.inputs_of(sol.x), self.nlp.states_of(sol.x), sol.status, objective=sol.objective,
                          solve_time=total, message=sol.message, info=info)

    def _fallback(self, failed, x0, warm):
        if self.last_w is not None and warm is not None:
            self.last_w = self.nlp.guess(warm.x, warm.u, warm.x)
            self.last_lam = None
        return super()._fallback(failed, x0, warm)


def _worst(tried: list[dict[str, Any]]) -> str:
    """The status of a step where no start gave a usable point: a limit if any start hit one."""
    statuses = [t["status"] for t in tried]
    for s in ("time_limit_infeasible", "infeasible", "error"):
        if s in statuses:
            return s
    return statuses[0]
