"""Hybrid MPC controllers ``{R,S,T}-{RMP,BMP}`` (MILP) and ``{R,S,T}-{REL,BEL}`` (MIQCP): one class.

The MPC problem (paper eqs. hmpcj-hmpcphi; :func:`mmps.encode.mpc.build_mpc`) is compiled once per
controller and frozen; every step updates that one model in place and hands it to the back end:

1. ``x(0) = x_measured`` (column bounds), ``x_ref(k+1..k+Np)`` (the slack rows' bounds) and, for
   input-rate terms, ``u(-1)``: the input applied at the previous step;
2. the stages of :mod:`mmps.mpc.stages`: tightening, incumbent, budget, and the MIP session
   ``solve(model, options, start)`` (:mod:`mmps.solvers`).

``preset="fast"`` (default) and ``preset="paper"`` (declared-box M, shifted binaries as start, solver
defaults) reach the same optimum; single stage options override a preset by name
(``HybridController(..., local_search=0)``). A time-limit or budget stop with an incumbent applies
the incumbent; without one the controller falls back to the shifted previous plan.

The back end is ``ctrl.backend``: any object with ``CAPABILITIES`` and ``solve(model, options,
start) -> Solution`` (the :mod:`mmps.solvers` contract); a wrapper with that method may replace it,
which is how benchmarks record the per-step problems.

``info`` of each step: ``solver``, ``preset``, ``updates``, ``milp_time`` (the back end), ``lp_time``
(fixed-mode LPs), ``model_time`` (writing ``x(0)``/reference and handing the model to the solver),
``prep_time`` (tightening, search, bookkeeping), ``nodes``, ``incumbent`` (where the start came
from), ``first_incumbent``/``improved_incumbent``, ``mode_switches``, ``t_first``, and the
tightening statistics (``m_ratio``, ``fixed``, ``relaxed_sides``, ``box_share``, ``*_cutoff``),
``exact`` (False for a restricted step), and with soft terms ``soft``: each one's l1 violation at
the applied step.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from mmps.errors import MmpsError
from mmps.mpc.controller import Plan, PlanController
from mmps.mpc.result import StepResult
from mmps.mpc.stages import Stages, preset_stages
from mmps.solvers import default_solver
from mmps.solvers.base import Solution, SolveOptions
from mmps.spec.problem import ControllerSpec, HybridModel, Problem

#: a generous default time limit per control step (s); the paper states none
DEFAULT_TIME_LIMIT = 60.0
#: the smallest time limit handed to a solver (s)
MIN_SOLVER_TIME = 1e-3
#: MIP back ends of a hybrid controller (modebb: MILPs with one-hot mode binaries, docs/modebb.md)
BACKENDS = ("highs", "scip", "gurobi", "modebb")


def _backend(name: str):
    from mmps.solvers import backend

    if name not in BACKENDS:
        raise MmpsError(f"unknown solver {name!r} for a hybrid controller; expected one of {list(BACKENDS)}")
    mod = backend(name)
    if name == "gurobi" and not mod.available():
        raise MmpsError("the gurobi back end needs gurobipy with a licence (pip install 'mmps[gurobi]'); "
                        "use --solver highs or scip")
    return mod


def check_solver_options(solver: str, options: SolveOptions) -> None:
    """Refuse unknown or invalid back-end options when the controller is built, not at its first step."""
    if solver == "highs" and options.highs_options:
        from mmps.solvers.highs import new_highs

        new_highs(SolveOptions(highs_options=options.highs_options))
    if solver == "scip" and options.scip_options:
        from mmps.encode.model import LinearModel
        from mmps.solvers.scip import to_scip

        to_scip(LinearModel(name="options"), SolveOptions(scip_options=options.scip_options))


@dataclass
class Compiled:
    """One prediction model's MPC problem, built once: the frozen model updated in place every step, its
    back end (modebb: its own, with its pseudocosts), equilibrated view, tightener, incumbent search and
    the binaries of each step (for the integer horizon)."""

    mpc: Any
    model: Any
    backend: Any
    scaler: Any
    tightener: Any
    search: Any
    step_binaries: list[np.ndarray]


class HybridController(PlanController):
    """A MILP / MIQCP MPC controller over horizon ``Np``, built once (``builds == 1``); see the module
    docstring. ``preset``: ``fast`` or ``paper``; ``stages``: a full :class:`~mmps.mpc.stages.Stages`
    instead of a preset; ``budget``: seconds per step; ``model``: the prediction model (default: the spec's
    model of the controller); ``time_limit``, ``mip_gap``, ``solver``,
    ``threads``, ``highs_options``, ``scip_options`` and any stage field by name override the preset."""

    def __init__(self, problem: Problem, spec: ControllerSpec, horizon: int, *, preset: str = "fast",
                 stages: Stages | None = None, budget: float | None = None, encoding: str = "onehot",
                 model: HybridModel | None = None, **options: Any):
        if spec.target not in ("milp", "miqcp"):
            raise MmpsError(f"controller {spec.name!r} has target {spec.target!r}; a hybrid controller needs milp "
                            "or miqcp")
        if model is None and spec.model in problem.model_families:
            raise MmpsError(f"controller {spec.name!r} uses the model family {spec.model!r}: build it with "
                            "mmps.mpc.family.FamilyController (make_controller does)")
        if model is None and spec.model not in problem.hybrid_models:
            raise MmpsError(f"controller {spec.name!r} uses hybrid model {spec.model!r}, which the spec does not "
                            f"declare (hybrid models: {', '.join(problem.hybrid_models) or 'none'}); run `mmps fit` "
                            "first if it is a fitted model")
        missing = [c for c in spec.constraints if c not in problem.hybrid_constraints]
        if missing:
            raise MmpsError(f"controller {spec.name!r} uses hybrid constraints {missing}, which the spec does not "
                            f"declare (hybrid constraints: {', '.join(problem.hybrid_constraints) or 'none'})")
        if encoding not in ("onehot", "log"):
            raise MmpsError(f"encoding must be 'onehot' or 'log', got {encoding!r}")
        base = stages if stages is not None else preset_stages(preset, spec.target)
        if budget is not None:
            options["seconds"] = budget
        self.stages = base.with_options(**options)
        self.preset = preset if stages is None else "custom"
        n, m = len(problem.states), len(problem.inputs)
        super().__init__(spec.name, horizon, np.clip(np.zeros(m), problem.lo[n:], problem.hi[n:]))
        ses = self.stages.session
        self.encoding = encoding
        self.solver = ses.solver or spec.solver or default_solver(spec.target, encoding)
        if self.solver == "modebb" and "local_search" not in options:
            # modebb's dive toward the start's modes finds what the local search would, for less (docs/modebb.md)
            self.stages = self.stages.with_options(local_search=0)
        tl = DEFAULT_TIME_LIMIT if ses.time_limit is None else max(float(ses.time_limit), MIN_SOLVER_TIME)
        self.options = SolveOptions(time_limit=tl, mip_gap=ses.mip_gap, threads=ses.threads,
                                    highs_options=dict(ses.highs_options) or None,
                                    scip_options=dict(ses.scip_options) or None)
        check_solver_options(self.solver, self.options)
        self._use(self.compile(problem, spec, model or problem.hybrid_models[spec.model], "incumbent" in options))
        self._released: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  # bounds before a restriction
        self._x_prev: np.ndarray | None = None  # the state measured at the previous step
        self._d = np.zeros(self.mpc.nx)  # the filtered offset estimate d(k-1) (Estimate)
        self.last_vector: np.ndarray | None = None
        self._quiet = 0  # consecutive steps whose first incumbent nothing improved
        self.updates = 0

    def compile(self, problem: Problem, spec: ControllerSpec, model: HybridModel,
                explicit_incumbent: bool = False) -> Compiled:
        """Build the MPC problem of ``model`` (``builds`` counts it) with this controller's stages."""
        from mmps.encode.mpc import build_mpc, mpc_terms
        from mmps.encode.scaling import Equilibrated, check_big_m
        from mmps.encode.tighten import MpcTightener
        from mmps.mpc.search import ModeSearch
        from mmps.solvers.base import check_capabilities

        cons = [problem.hybrid_constraints[c] for c in spec.constraints]
        mpc = build_mpc(problem.states, problem.inputs, model, cons, self.horizon, **mpc_terms(problem, self.horizon),
                        target=spec.target, name=spec.name, encoding=self.encoding,
                        move_blocking=self.stages.restriction.move_blocking)
        self.builds += 1
        backend = _backend(self.solver)
        if self.solver == "modebb":  # one ModeBB per model, its pseudocosts shifted by one step's groups
            from mmps.solvers.modebb import ModeBBBackend, mode_groups

            backend = ModeBBBackend(shift=len(mode_groups(mpc)) // mpc.horizon)
        check_big_m(mpc.big_m_values(), f"controller {spec.name}")
        lm = mpc.model
        check_capabilities(self.solver, backend.CAPABILITIES, integer=lm.num_integers > 0,
                           quadratic=lm.is_quadratic, nonlinear=False, target=spec.target)
        if self.stages.incumbent.incumbent == "lp" and lm.is_quadratic:
            if explicit_incumbent:
                raise MmpsError(f"the 'lp' incumbent fixes the modes and solves an LP; controller {spec.name!r} "
                                "has quadratic rows (ellipsoids or a quadratic objective): use incumbent 'none' "
                                "or 'shifted'")
            self.stages = self.stages.with_options(incumbent="none")  # as the fast preset's MIQCP
        ses, tg, inc = self.stages.session, self.stages.tightening, self.stages.incumbent
        scaler = Equilibrated(lm) if ses.scale and not lm.is_quadratic else None
        tightener = None if tg.tighten == "none" else MpcTightener(mpc, tg.tighten, tg.fix_modes,
                                                                  relax_sides=tg.relax_sides,
                                                                  rate_reach=tg.rate_reach)
        search = ModeSearch(mpc, tightener, inc, self.u_hold, ses.threads) if inc.incumbent == "lp" else None
        ints = mpc.integer_cols
        return Compiled(mpc, lm, backend, scaler, tightener, search,
                        [np.intersect1d(block, ints).astype(np.int32) for block in mpc.blocks])

    def _use(self, c: Compiled) -> None:
        """Make ``c`` the problem the steps solve (``scaler``: the model as the back end sees it, or None)."""
        self.compiled = c
        self.mpc, self.model, self.backend, self.scaler = c.mpc, c.model, c.backend, c.scaler
        self.tightener, self.search, self.step_binaries = c.tightener, c.search, c.step_binaries

    def reset(self) -> None:
        """Forget the previous plan and every warm start (the LP basis too), so a reset controller
        steps exactly as a newly built one; the compiled model is kept."""
        super().reset()
        self._release()
        self._x_prev = None
        self._d = np.zeros(self.mpc.nx)
        if self.mpc.offset is not None:
            self.mpc.set_offset(np.zeros(self.mpc.nx))
        self.last_vector = None
        self._quiet = 0
        if self.search is not None:
            self.search.reset()

    # --- one step --------------------------------------------------------------------------------
    def solve(self, k: int, x0: np.ndarray, ref_window: np.ndarray, warm: Plan | None) -> StepResult:
        t0 = time.perf_counter()
        self._release()
        est = self.stages.estimate
        if est.offset:
            self._d = est.filtered(self._d, self._offset(x0))
            self.mpc.set_offset(est.profile(self._d, self.mpc.horizon))
        self._x_prev = np.asarray(x0, float).copy()
        self.mpc.set_previous_input(None if self.previous is None else self.previous.u[0])  # u(-1)
        upd = self.mpc.set_initial_state(x0)  # with the pending u(-1) update
        upd.extend(self.mpc.set_reference(ref_window))
        self.updates = len(upd)
        update_time = time.perf_counter() - t0
        info: dict[str, Any] = {"solver": self.solver, "preset": self.preset, "updates": self.updates}
        if self.tightener is not None:
            info.update(self.tightener.update(x0))
        start, start_vec, lp_time = self._incumbent(x0, t0, info)
        info["t_first"] = time.perf_counter() - t0 if start_vec is not None else float("nan")
        restricted = self.stages.restriction.integer_horizon is not None and self._restrict(start, info)
        info["exact"] = not (restricted or self.stages.restriction.blocks)
        limit = self.options.time_limit
        budget = self.stages.budget
        if budget.seconds is not None:  # the solver gets what is left, with a margin for its overshoot
            limit = max((1.0 - budget.margin) * (budget.seconds - (time.perf_counter() - t0)), MIN_SOLVER_TIME)
        t_milp = time.perf_counter()
        sol = self._solve(limit, start)
        if sol.status == "infeasible" and self._released is not None:  # the fixed tail admits no plan
            self._release()
            info["exact"] = not self.stages.restriction.blocks
            info["restriction"] = "released (the fixed modes admit no plan)"
            again = self._solve(limit, start)
            again.time += sol.time
            sol = again
        if start_vec is not None and sol.has_solution and self._refutes(start_vec, sol):
            # a feasible start below the solver's bound refutes its proof (seen with HiGHS 1.16's presolve
            # on tightened models, docs/controller.md): once more without presolve (HiGHS) or with the
            # solver's defaults (SCIP), then the better point
            info["refuted_bound"] = sol.info.get("bound", sol.objective)
            again = self._solve(limit, start, presolve=False)
            again.time += sol.time
            sol = again
            if sol.has_solution and self._refutes(start_vec, sol):
                sol.x, sol.objective = start_vec, self.model.objective(start_vec)
                sol.message += "; applied the start, which the solver's point does not beat"
        if sol.has_solution:
            self._polish(sol, start_vec, info)
        handover = time.perf_counter() - t_milp - sol.time
        if not sol.has_solution and start_vec is not None:  # the limit ran out before the solver kept the start
            sol = Solution("time_limit_feasible", x=start_vec, objective=self.model.objective(start_vec),
                           gap=float("inf"), time=sol.time, nodes=sol.nodes, solver=sol.solver, message=sol.message)
        elapsed = time.perf_counter() - t0
        model_time = update_time + handover
        info.update(milp_time=sol.time, lp_time=lp_time, nodes=sol.nodes, solver_time=sol.time + lp_time,
                    model_time=model_time, prep_time=elapsed - sol.time - lp_time - model_time)
        if not sol.has_solution:
            return StepResult(np.empty((0, 0)), np.empty((0, 0)), sol.status, gap=sol.gap,
                              solve_time=sol.time + lp_time, message=sol.message, info=info)
        v = np.asarray(sol.x, float)
        if self.search is not None:
            v = self.search.true_free_modes(v)
        self.last_vector = v
        if self.mpc.soft_cols:  # the soft terms' l1 violation at the applied step (``x(1)``; ``z(0)``)
            info["soft"] = {name: float(val[0]) for name, val in self.mpc.violations(v).items()}
        if "improved_incumbent" in info:  # did the search, or the solver after it, improve the start?
            first, found = info["first_incumbent"], info["improved_incumbent"]
            tol = 1e-6 * (1.0 + abs(first))
            self._quiet = 0 if first - found > tol or found - sol.objective > tol else self._quiet + 1
        return StepResult(self.mpc.inputs_of(v), self.mpc.states_of(v)[1:], sol.status, objective=sol.objective,
                          gap=sol.gap, modes=self.mpc.active_modes_by_name(v),
                          solve_time=sol.time + lp_time, message=sol.message, info=info)

    def _solve(self, limit: float | None, start: tuple | None, presolve: bool = True) -> Solution:
        """The back end on the model (its equilibrated view with ``scale``), the point in model columns."""
        if self.scaler is None:
            return self.backend.solve(self.model, self._options(limit, presolve), start)
        sol = self.backend.solve(self.scaler.refresh(), self._options(limit, presolve), self.scaler.start(start))
        sol.x = self.scaler.unscale(sol.x)
        if sol.x is not None:
            sol.objective = self.model.objective(sol.x)
        return sol

    def _options(self, limit: float | None, presolve: bool = True) -> SolveOptions:
        """The built options with this step's time limit; ``presolve=False``: HiGHS without presolve,
        SCIP with its defaults (it crashes without presolve on MIQCPs)."""
        if presolve:
            return dataclasses.replace(self.options, time_limit=limit)
        return dataclasses.replace(self.options, time_limit=limit, scip_options=None,
                                   highs_options={**(self.options.highs_options or {}), "presolve": "off"})

    def _refutes(self, start_vec: np.ndarray, sol: Solution) -> bool:
        """Whether the feasible start is better than the solver's point (so its bound cannot hold)."""
        return self.model.objective(start_vec) < sol.objective - 1e-9 * (1.0 + abs(sol.objective))

    def _polish(self, sol: Solution, start_vec: np.ndarray | None, info: dict) -> None:
        """Replace the solver's point by the optimum of its modes: the start if it ties (1e-9 relative),
        else the fixed-mode LP of the solver's modes (lp incumbent only: its warm LP, solved to 1e-9).
        That LP's optimum is the value of the mode choice, so it is taken even when it costs more than the
        solver's point: that point then violates rows by the solver's feasibility tolerance (1e-7..1e-6
        seen with HiGHS 1.16.1), which the plant would see as model error and the modes as non-maxima."""
        tol = 1e-9 * (1.0 + abs(sol.objective))
        if start_vec is not None and self.model.objective(start_vec) <= sol.objective + tol:
            sol.x, sol.objective = start_vec, self.model.objective(start_vec)
            info["polished"] = "start"
            return
        if self.search is None:
            return
        t = time.perf_counter()
        x, _ = self.search.solve_fixed_lp(np.round(np.asarray(sol.x)[self.search.int_cols]))
        info["polish_time"] = time.perf_counter() - t
        if x is not None:
            sol.x, sol.objective = x, self.model.objective(x)
            info["polished"] = "fixed-mode LP"

    def _incumbent(self, x0: np.ndarray, t0: float, info: dict) -> tuple[tuple | None, np.ndarray | None, float]:
        """The incumbent stage: ``(MIP start, feasible start vector or None, LP seconds)``."""
        inc = self.stages.incumbent
        info["incumbent"] = "none"
        if inc.incumbent == "lp":
            search = self.search
            search.new_step()
            vec, lp_time, info["incumbent"] = search.first_incumbent(x0, self.last_vector)
            if vec is not None:
                info["first_incumbent"] = self.model.objective(vec)
                budget = self.stages.budget.seconds
                deadline = None if budget is None else t0 + inc.search_share * budget
                light = budget is None and self._quiet >= inc.quiet_steps
                info["search"] = "light" if light else "full"
                vec, t, info["mode_switches"] = search.improve(vec, deadline, light)
                lp_time += t
                info["improved_incumbent"] = J = self.model.objective(vec)
                tight = self.tightener
                if self.stages.tightening.cutoff and tight is not None and tight.cutoff_tightens(J):
                    stats = tight.update(x0, cutoff=J)
                    search.new_step()
                    info.update(m_ratio_cutoff=stats["m_ratio"], fixed_cutoff=stats["fixed"])
                return (np.arange(vec.size, dtype=np.int32), vec), vec, lp_time
            return None, None, lp_time
        if inc.incumbent == "shifted" and self.last_vector is not None:
            v = self.mpc.shifted_start(self.last_vector)
            if inc.start == "binaries":
                idx = self.mpc.integer_cols
                info["incumbent"] = "shifted binaries"
                return (idx, np.round(v[idx])), None, 0.0
            info["incumbent"] = "shifted full"
            return (np.arange(v.size, dtype=np.int32), v), None, 0.0
        return None, None, 0.0

    def _offset(self, x0: np.ndarray) -> np.ndarray:
        """``e = x(k) - f(x(k-1), u(k-1))``: the hybrid model's last one-step error (0 at the first step)."""
        if self._x_prev is None or self.previous is None:
            return np.zeros(self.mpc.nx)
        return np.asarray(x0, float) - self.mpc.predict(np.concatenate([self._x_prev, self.previous.u[0]]))

    def _restrict(self, start: tuple | None, info: dict) -> bool:
        """The integer horizon: fix the binaries of steps ``>= Ni`` to the start's, else to the shifted
        previous plan's (bounds kept for :meth:`_release`); whether it fixed any (not when there is
        nothing to fix them to, or ``Ni >= Np``)."""
        ni = self.stages.restriction.integer_horizon
        values = np.full(self.model.num_cols, np.nan)
        if start is not None:
            values[np.asarray(start[0])] = start[1]
        elif self.last_vector is not None:
            values = self.mpc.shifted_start(self.last_vector)
        if np.isnan(values).all() or ni >= self.mpc.horizon:
            info["restriction"] = "none (Ni >= Np)" if ni >= self.mpc.horizon else "none (no incumbent)"
            return False
        cols = np.concatenate(self.step_binaries[ni:])
        fix = np.round(values[cols])
        keep = np.isfinite(fix)
        cols, fix = cols[keep], fix[keep]
        lb, ub = self.model.lb, self.model.ub
        self._released = (cols, lb[cols].copy(), ub[cols].copy())
        lb[cols] = ub[cols] = np.clip(fix, lb[cols], ub[cols])
        info["restriction"] = f"integer horizon {ni}: {cols.size} binaries fixed"
        return True

    def _release(self) -> None:
        """Undo :meth:`_restrict`'s fixings (the bounds the tightening had set)."""
        if self._released is not None:
            cols, lo, hi = self._released
            self.model.lb[cols], self.model.ub[cols] = lo, hi
            self._released = None

    def _fallback(self, failed, x0, warm):
        # keep the MIP start in step with the applied (shifted) plan
        if self.last_vector is not None:
            self.last_vector = self.mpc.shifted_start(self.last_vector, x0)
        return super()._fallback(failed, x0, warm)
