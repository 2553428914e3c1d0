"""A real-time hybrid MPC controller: the paper's MILP, built once, made fast per control step.

Per step, on top of :class:`~mmps.mpc.hybrid.HybridController` (same model, same optimum):

1. ``x(0)`` and the reference window as bounds (as the base class), written into flat arrays
   (:class:`~mmps.encode.arrays.ArrayModel`) instead of rebuilding the sparse matrix;
2. ``tighten``: reachable boxes of ``x(1..Np)`` propagated from the measured state
   (:class:`~mmps.encode.tighten.MpcTightener`): per-step pairwise big-M, dominated modes fixed off,
   state bounds, the rows of MMPS-constraint sides the box implies dropped; every change valid, so
   the optimum is unchanged;
3. ``incumbent="lp"``: a first incumbent from the LP with the modes fixed, first the shifted
   previous plan's modes, else the modes of a rollout of the MMPS model from ``x(0)`` with the
   shifted inputs; the LP's solution is a feasible MILP point;
4. a mode-switching local search on it (:meth:`RealtimeController.improve`), each move an LP with
   the modes fixed; the result goes in as a full MIP start;
5. ``cutoff_boxes``: the boxes tightened again with the incumbent's objective ``J``: a plan at
   least as good has ``|x_s(k) - x_ref,s(k)| <= J / Theta_s`` (every objective term is
   nonnegative), so the optimum is kept and the M values shrink;
6. ``budget``: a per-step wall-time budget (s; default off, 0.05 in real-time mode) for the whole
   step; the solver gets what is left, and when it runs out the best incumbent is applied.

``encoding="log"`` builds the model with the logarithmic mode encoding
(:mod:`mmps.encode.logenc`). Back ends: ``highs`` (a fresh ``Highs`` per step, DESIGN section 5),
``gurobi`` (persistent model, if importable and licensed), ``scip`` (rebuilt per step).
``info`` of each step has ``milp_time``, ``lp_time``, ``model_time`` (the model layer: writing
``x(0)`` and the reference, and handing the model and the start to the solver), ``prep_time``
(tightening, incumbent search, bookkeeping), ``nodes``, ``incumbent``
(where the start came from), ``first_incumbent`` and ``improved_incumbent`` (objectives before and
after the local search), ``mode_switches``, ``t_first`` (seconds from the step's start to the
improved incumbent) and the tightening statistics (``m_ratio``, ``fixed``, ``relaxed_sides``,
``box_share``; ``m_ratio_cutoff``, ``fixed_cutoff`` after the cutoff tightening).
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np

from mmps.errors import MmpsError
from mmps.mpc.hybrid import HybridController
from mmps.mpc.result import StepResult
from mmps.solvers.base import Solution, SolveOptions

#: the physical limit of one control sampling time (s)
DEFAULT_BUDGET = 0.05
#: the smallest time limit handed to a solver (s)
MIN_SOLVER_TIME = 1e-3
#: the fixed-mode LPs: dual simplex from the last basis, no presolve
LP_OPTIONS = {"presolve": "off", "simplex_strategy": 1}
#: HiGHS settings when the LP incumbent is given, chosen by measurement (benchmarks/realtime.py,
#: docs/realtime.md): with a good incumbent the primal heuristics, above all the RINS/RENS sub-MIPs,
#: only delay the proof (stand-in vehicle model, Np = 10, 8 steps: median 4.4 s -> 0.4-0.7 s, same nodes);
#: so do the feasibility-jump and root-reduced-cost heuristics and the root restarts (T-BMP, Np = 10,
#: the 40 MILPs of maneuver 2 replayed: median 118 -> 69 ms, p95 319 -> 96 ms)
REALTIME_HIGHS = {"mip_heuristic_effort": 0.0, "mip_heuristic_run_rins": False, "mip_heuristic_run_rens": False,
                  "mip_heuristic_run_feasibility_jump": False, "mip_heuristic_run_root_reduced_cost": False,
                  "mip_allow_restart": False}


class RealtimeController(HybridController):
    """See the module docstring. ``highs_options`` are passed to ``Highs.setOptionValue`` verbatim
    (default: :data:`REALTIME_HIGHS` with the LP incumbent, HiGHS's own defaults without);
    ``local_search`` bounds the rounds of :meth:`improve` (default 5; 0 is faster where the shifted
    plan's modes are already optimal, T-BMP, Np = 10, the 40 states of maneuver 2: step median 41 ->
    31 ms, but on the solver probe's hard case, 4+4 modes, it leaves HiGHS at its 5 s limit on every
    step with 76 % tracking error against 9 of 10 steps proven and 4.4 % with the search;
    ``candidates`` moves per round (8: as good as 16 on the hard case, 3 ms less per step on T-BMP);
    without a budget, after ``quiet_steps`` steps in a row whose first incumbent neither the search
    nor the solver improved, the search is light (stage 1 of :meth:`improve`) until one does
    again; the first
    ``enumerate_steps`` steps enumerated, at most ``search_share`` of the budget: 0.5, measured
    against 0.2 and 0.05 with ``--check-rt``: T-BMP Np = 10, 39 of 40 steps within 0.01 % of the
    optimum at 0.5 and 0.2, 34 at 0.05; the hard synthetic case (4+4 modes) 10.0 % tracking error at
    0.5 against 18.2 % at 0.2, so 0.5 although 0.2 ends the vehicle's steps 6 ms sooner); the MILP gets
    ``(1 - budget_margin)`` of what is left of the budget."""

    def __init__(self, problem, spec, horizon: int, *, budget: float | None = None, time_limit: float | None = None,
                 mip_gap: float | None = None, solver: str | None = None, tighten: str = "interval",
                 fix_modes: bool = True, incumbent: str = "lp", start: str = "binaries", encoding: str = "onehot",
                 threads: int | None = 1, highs_options: dict[str, Any] | None = None, local_search: int = 5,
                 budget_margin: float = 0.3, candidates: int = 8,
                 search_share: float = 0.5, enumerate_steps: int = 1, cutoff_boxes: bool = True,
                 quiet_steps: int = 3):
        from mmps.encode.arrays import ArrayModel
        from mmps.encode.tighten import MpcTightener

        if tighten not in ("none", "interval", "lp"):
            raise MmpsError(f"tighten must be 'none', 'interval' or 'lp', got {tighten!r}")
        if incumbent not in ("none", "lp"):
            raise MmpsError(f"incumbent must be 'none' or 'lp', got {incumbent!r}")
        if encoding not in ("onehot", "log"):
            raise MmpsError(f"encoding must be 'onehot' or 'log', got {encoding!r}")
        if budget is not None and not budget > 0:
            raise MmpsError(f"the time budget must be positive seconds, got {budget}")
        if spec.target != "milp":
            raise MmpsError(f"controller {spec.name!r} has target {spec.target!r}; the real-time controller handles "
                            "MILP targets only: use mmps.mpc.hybrid.HybridController (SCIP) for MIQCP")
        solver = solver or "highs"
        if solver not in ("highs", "scip", "gurobi"):
            raise MmpsError(f"unknown solver {solver!r} for the real-time controller; expected highs, scip or gurobi")
        base_solver = "scip" if solver == "scip" else "highs"
        super().__init__(problem, spec, horizon, time_limit=time_limit, mip_gap=mip_gap, solver=base_solver,
                         start=start, threads=threads, encoding=encoding)
        self.solver = solver
        self.budget = budget
        self.local_search = int(local_search)
        self.candidates = int(candidates)
        self.budget_margin = float(budget_margin)
        self.search_share = float(search_share)  # of the budget, at most, for the local search
        self.enumerate_steps = int(enumerate_steps)
        self.cutoff_boxes = bool(cutoff_boxes)
        self.quiet_steps = int(quiet_steps)
        self._quiet = 0  # consecutive steps whose first incumbent nothing improved
        self.encoding = encoding
        self.incumbent = incumbent
        self.arrays = ArrayModel(self.mpc.model)
        self.tightener = None if tighten == "none" else MpcTightener(self.mpc, self.arrays, tighten, fix_modes)
        if highs_options is None:
            highs_options = REALTIME_HIGHS if incumbent == "lp" else {}
        self.highs_options = dict(highs_options)
        self.int_cols = self.mpc.integer_cols
        self.functions = [self.mpc.hybrid_model.outputs[v.name] for v in self.mpc.states]
        full = self.mpc.space
        self.f_index = [np.array([full.names.index(n) for n in f.space.names]) for f in self.functions]
        self._gurobi = None
        self._lp, self._lp_step, self._step_count = None, -1, 0
        if solver == "gurobi":
            from mmps.solvers.gurobi import GurobiPersistent

            self._gurobi = GurobiPersistent(self.arrays, threads=threads)

    def reset(self) -> None:
        super().reset()
        self._quiet = 0

    # --- one step --------------------------------------------------------------------------------
    def solve(self, k: int, x0: np.ndarray, ref_window: np.ndarray, warm) -> StepResult:
        t0 = time.perf_counter()
        self._step_count += 1
        upd = self.mpc.set_initial_state(x0)
        upd.extend(self.mpc.set_reference(ref_window))
        self.arrays.apply(upd)
        update_time = time.perf_counter() - t0
        info: dict[str, Any] = {"solver": self.solver, "updates": len(upd)}
        if self.tightener is not None:
            info.update(self.tightener.update(x0))
        lp_time = 0.0
        start_vec, info["incumbent"] = None, "none"
        if self.incumbent == "lp":
            start_vec, lp_time, info["incumbent"] = self._lp_incumbent(x0)
            if start_vec is not None:
                info["first_incumbent"] = self.arrays.objective(start_vec)
                deadline = None if self.budget is None else t0 + self.search_share * self.budget
                light = self.budget is None and self._quiet >= self.quiet_steps
                info["search"] = "light" if light else "full"
                start_vec, t, info["mode_switches"] = self.improve(start_vec, deadline, light)
                lp_time += t
                info["improved_incumbent"] = self.arrays.objective(start_vec)
                if self.cutoff_boxes and self.tightener is not None and \
                        self.tightener.cutoff_tightens(info["improved_incumbent"]):
                    stats = self.tightener.update(x0, cutoff=info["improved_incumbent"])
                    self._lp_step = -1  # the arrays changed: the fixed-mode LP syncs before its next use
                    info.update(m_ratio_cutoff=stats["m_ratio"], fixed_cutoff=stats["fixed"])
        info["t_first"] = time.perf_counter() - t0 if start_vec is not None else float("nan")
        start = None
        if start_vec is not None:
            start = (np.arange(start_vec.size, dtype=np.int32), start_vec)
        elif self.start != "none" and self.last_vector is not None:
            v = self.mpc.shifted_start(self.last_vector)
            idx = self.int_cols if self.start == "binaries" else np.arange(v.size, dtype=np.int32)
            start = (idx, np.round(v[idx]) if self.start == "binaries" else v[idx])
            info["incumbent"] = "shifted " + self.start
        limit = self.options.time_limit
        if self.budget is not None:  # HiGHS overshoots its limit (setup, root LP): keep a margin
            limit = max((1.0 - self.budget_margin) * (self.budget - (time.perf_counter() - t0)), MIN_SOLVER_TIME)
        t_milp = time.perf_counter()
        sol = self._solve_milp(limit, start)
        handover = time.perf_counter() - t_milp - sol.time  # new solver object, options, model, start
        if not sol.has_solution and start_vec is not None:  # budget ran out before the solver kept the start
            sol = Solution("time_limit_feasible", x=start_vec, objective=self.arrays.objective(start_vec),
                           gap=float("inf"), time=sol.time, nodes=sol.nodes, solver=sol.solver, message=sol.message)
        elapsed = time.perf_counter() - t0
        model_time = update_time + handover
        info.update(milp_time=sol.time, lp_time=lp_time, nodes=sol.nodes, solver_time=sol.time + lp_time,
                    model_time=model_time, prep_time=elapsed - sol.time - lp_time - model_time)
        if not sol.has_solution:
            return StepResult(np.empty((0, 0)), np.empty((0, 0)), sol.status, gap=sol.gap,
                              solve_time=sol.time + lp_time, message=sol.message, info=info)
        v = self.true_free_modes(np.asarray(sol.x, float))
        self.last_vector = v
        if "improved_incumbent" in info:  # did the search, or the solver after it, improve the start?
            first, found = info["first_incumbent"], info["improved_incumbent"]
            tol = 1e-6 * (1.0 + abs(first))
            self._quiet = 0 if first - found > tol or found - sol.objective > tol else self._quiet + 1
        modes = self.mpc.active_modes(v)
        return StepResult(self.mpc.inputs_of(v), self.mpc.states_of(v)[1:], sol.status, objective=sol.objective,
                          gap=sol.gap, modes={name: [step[name] for step in modes] for name in modes[0]},
                          solve_time=sol.time + lp_time, message=sol.message, info=info)

    def free_sides(self, k: int) -> set[int]:
        """``id`` of the max encodings of step ``k`` whose binaries select nothing this step (the
        tightener dropped the rows of an implied constraint side)."""
        if self.tightener is None:
            return set()
        return {id(side) for c in self.tightener.sides for side in c.free_sides(k)}

    def true_free_modes(self, v: np.ndarray) -> np.ndarray:
        """``v`` with the binaries of the free sides set to the mode that is the maximum at ``z(k)``:
        still feasible (those binaries are in no active row), and the reported modes are true."""
        if self.tightener is None or not self.tightener.sides:
            return v
        mpc = self.mpc
        Z = np.hstack([v[mpc.x_cols[:-1]], v[mpc.u_cols]])  # z(k), k = 0..Np-1
        for c in self.tightener.sides:
            for free, side in ((c.lower_implied, "plus"), (c.upper_implied, "minus")):
                ks = np.flatnonzero(free)
                if ks.size == 0:
                    continue
                active = getattr(c.encs[0], side).modes.active(Z[ks][:, c.z_index])
                d = np.array([getattr(c.encs[k], side).d for k in ks])  # (steps, modes)
                v[d.ravel()] = 0.0
                v[d[np.arange(ks.size), active]] = 1.0
        return v

    # --- first incumbent -------------------------------------------------------------------------
    def _lp_incumbent(self, x0) -> tuple[np.ndarray | None, float, str]:
        """The LP with the binaries fixed: the shifted plan's modes, else a rollout's modes."""
        spent = 0.0
        tries = []
        if self.last_vector is not None:
            prev = self.last_vector
            tries.append(("shifted modes", lambda: np.round(self.mpc.shifted_start(prev, x0)[self.int_cols])))
        tries.append(("rollout modes", lambda: self.rollout_binaries(x0)))
        for what, binaries in tries:
            x, t = self.solve_fixed_lp(binaries())
            spent += t
            if x is not None:
                return x, spent, what
        return None, spent, "none"

    def improve(self, v: np.ndarray, deadline: float | None = None,
                light: bool = False) -> tuple[np.ndarray, float, int]:
        """Mode-switching local search from the feasible point ``v`` (each move re-solves the LP with
        the modes fixed and is kept only if the objective drops):

        1. where the LP's ``z(k)`` lies on the boundary between the chosen mode and others (values
           within a tolerance), switch all those maxes at once, while it improves;
        2. every combination of the modes of the first ``enumerate_steps`` steps (step 0's input is
           the one applied), the other steps kept;
        3. switches of one max, or two of the same step, the modes closest to the active ones at
           ``z(k)`` first (at most ``candidates`` per round), the first improvement kept;
        4. in budget mode, 2. for the later steps too, until the deadline.

        At most ``local_search`` rounds, and none after ``deadline`` (a ``perf_counter`` time);
        ``light``: 1. only. Returns ``(point, LP seconds, switches kept)``."""
        spent, kept = 0.0, 0
        best = self.arrays.objective(v)

        def late() -> bool:
            return deadline is not None and time.perf_counter() > deadline

        def better(x) -> bool:
            return x is not None and self.arrays.objective(x) < best - 1e-9 * (1 + abs(best))

        if self.local_search <= 0:
            return v, spent, kept
        for _ in range(self.local_search):  # 1. boundary switches, all at once (cheap, large gains)
            bins, flips = self.switched_binaries(v)
            if not flips or late():
                break
            x, t = self.solve_fixed_lp(bins)
            spent += t
            if not better(x):
                break
            v, best, kept = x, self.arrays.objective(x), kept + flips
        steps = self.mpc.horizon if deadline is not None else self.enumerate_steps
        stages = [] if light else ([("enumerate", k) for k in range(min(steps, self.enumerate_steps))]
                                   + [("moves", None)]
                                   + [("enumerate", k) for k in range(self.enumerate_steps, steps)])
        for kind, k in stages:  # 2. the modes of the first step(s), 3. one or two switches, 4. later steps
            if late():
                break
            rounds = 1 if kind == "enumerate" else self.local_search
            for _ in range(rounds):
                moved = False
                choices = self.step_choices(v, k) if kind == "enumerate" else self.single_switches(v, self.candidates)
                for bins in choices:
                    if late():
                        break
                    x, t = self.solve_fixed_lp(bins)
                    spent += t
                    if better(x):
                        v, best, kept, moved = x, self.arrays.objective(x), kept + 1, True
                        if kind == "moves":
                            break
                if not moved or late():
                    break
        return v, spent, kept

    def step_maxes(self, k: int, z: np.ndarray | None = None, choosing: bool = True):
        """``(max encoding, its point or None)`` for every max of step ``k`` (the plus and minus sides
        of dynamics and MMPS constraints); ``z`` is ``z(k) = (x(k), u(k))``; with ``choosing`` the
        sides freed by the tightening (their binaries select nothing) are left out."""
        free = self.free_sides(k) if choosing else set()
        for enc in self.mpc.encodings[k].values():
            if not hasattr(enc, "plus"):
                continue
            zs = None if z is None else z[np.asarray(enc.z_index)][None]
            for side in (enc.plus, enc.minus):
                if id(side) not in free:
                    yield side, zs

    def step_choices(self, v: np.ndarray, k: int, limit: int = 64):
        """Binaries of ``v`` with the modes of step ``k`` replaced by every other combination (modes
        fixed off by the tightening skipped), at most ``limit``; the other steps keep ``v``'s modes."""
        import itertools

        sides, options = [], []
        for side, _ in self.step_maxes(k):
            allowed = [j for j in range(side.modes.count) if self.arrays.ub[_mode_col(side, j)] > 0.5]
            if len(allowed) > 1:
                sides.append(side)
                options.append(allowed)
        current = tuple(side.active(v) for side in sides)
        base = np.array(v, float)
        for n, combo in enumerate(itertools.product(*options)):
            if n >= limit:
                break
            if combo == current:
                continue
            w = base.copy()
            for side, j in zip(sides, combo, strict=True):
                set_mode(side, w, j)
            yield np.round(w[self.int_cols])

    def single_switches(self, v: np.ndarray, limit: int):
        """Binaries of ``v`` with one max, or two maxes of the same step, switched to other modes;
        scored by how far the new modes are below the active ones at ``z(k)`` (closest first)."""
        mpc = self.mpc
        by_step: list[list] = [[] for _ in range(mpc.horizon)]
        for k in range(mpc.horizon):
            for side, zs in self.step_maxes(k, np.concatenate([v[mpc.x_cols[k]], v[mpc.u_cols[k]]])):
                if side.modes.count < 2:
                    continue
                vals = side.modes.values(zs)[0]
                cur = side.active(v)
                for j in range(side.modes.count):
                    if j != cur and self.arrays.ub[_mode_col(side, j)] > 0.5:
                        by_step[k].append((float(vals[cur] - vals[j]), side, j))
        moves = []
        for cands in by_step:
            for a, (g1, s1, j1) in enumerate(cands):
                moves.append((g1, ((s1, j1),)))
                moves.extend((g1 + g2, ((s1, j1), (s2, j2))) for g2, s2, j2 in cands[a + 1:] if s2 is not s1)
        moves.sort(key=lambda m: m[0])
        base = np.array(v, float)
        for _, switch in moves[:limit]:
            w = base.copy()
            for side, j in switch:
                set_mode(side, w, j)
            yield np.round(w[self.int_cols])

    def switched_binaries(self, v: np.ndarray, tol: float = 1e-7) -> tuple[np.ndarray, int]:
        """The binaries of ``v`` with every max whose point ties another mode switched to that mode."""
        mpc = self.mpc
        w = np.array(v, float)
        flips = 0
        for k in range(mpc.horizon):
            for side, zs in self.step_maxes(k, np.concatenate([w[mpc.x_cols[k]], w[mpc.u_cols[k]]])):
                vals = side.modes.values(zs)[0]
                cur = side.active(w)
                ties = np.flatnonzero(vals >= vals.max() - tol * (1 + abs(vals.max())))
                others = [int(i) for i in ties if i != cur and self.arrays.ub[_mode_col(side, i)] > 0.5]
                if others:
                    set_mode(side, w, others[0])
                    flips += 1
        return np.round(w[self.int_cols]), flips

    def solve_fixed_lp(self, binaries) -> tuple[np.ndarray | None, float]:
        """Solve the LP with ``v[integer_cols] = binaries``; ``(solution or None, solver seconds)``."""
        lo, hi = self.arrays.lb[self.int_cols], self.arrays.ub[self.int_cols]
        if np.any(binaries < lo - 0.5) or np.any(binaries > hi + 0.5):
            return None, 0.0  # a mode fixed off by the tightening
        if self._lp is None:
            self._lp = PersistentLp(self.arrays, self.options.threads)
        if self._lp_step != self._step_count:
            self._lp.sync()
            self._lp_step = self._step_count
        return self._lp.solve(self.int_cols, binaries)

    def rollout_binaries(self, x0) -> np.ndarray:
        """The binaries of the modes active along ``x(k+1) = f(x(k), u(k))`` from ``x0`` with the
        shifted previous inputs (the held default at the first step), states clipped to their box."""
        mpc = self.mpc
        nx = mpc.nx
        if self.last_vector is not None:
            U = mpc.inputs_of(mpc.shifted_start(self.last_vector, x0))
        else:
            U = np.tile(self.u_hold, (mpc.horizon, 1))
        lo, hi = mpc.declared_lo, mpc.declared_hi
        U = np.clip(U, lo[nx:], hi[nx:])
        v = np.zeros(mpc.model.num_cols)
        x = np.asarray(x0, float)
        for k in range(mpc.horizon):
            z = np.concatenate([x, U[k]])
            for side, zs in self.step_maxes(k, z, choosing=False):
                set_mode(side, v, int(side.modes.active(zs)[0]))
            x = np.clip([float(f.evaluate(z[idx][None])[0]) for f, idx in zip(self.functions, self.f_index,
                                                                                strict=True)], lo[:nx], hi[:nx])
        return v[self.int_cols]

    # --- back ends -------------------------------------------------------------------------------
    def _solve_milp(self, limit: float | None, start) -> Solution:
        opts = SolveOptions(time_limit=limit, mip_gap=self.options.mip_gap, threads=self.options.threads)
        if self.solver == "gurobi":
            return self._gurobi.solve(opts, start)
        if self.solver == "scip":
            from mmps.solvers.scip_arrays import solve_arrays

            return solve_arrays(self.arrays, opts, start)
        from mmps.solvers.highs import new_highs, set_start, solve_loaded, with_true_objective

        h = new_highs(opts)
        for key, value in self.highs_options.items():
            h.setOptionValue(key, value)
        h.passModel(self.arrays.highs_lp())
        if start is not None:
            set_start(h, *start)
        return with_true_objective(solve_loaded(h, True), self.arrays.objective)


def _mode_col(enc, i: int) -> int:
    """A column whose upper bound 0 means mode ``i`` is fixed off (one-hot), else the first binary."""
    return int(enc.d[i]) if not hasattr(enc, "codes") and enc.d.size else (int(enc.d[0]) if enc.d.size else 0)


def set_mode(enc, v: np.ndarray, i: int) -> None:
    """Write the binaries of mode ``i`` of a max encoding (one-hot or logarithmic) into ``v``."""
    if hasattr(enc, "codes"):
        v[enc.bits] = enc.codes[i]
    else:
        v[enc.d] = 0.0
        v[enc.d[i]] = 1.0


class PersistentLp:
    """One ``Highs`` object holding the LP relaxation of an :class:`ArrayModel`, kept in step with it
    (:meth:`sync`: all bounds, changed coefficients) and solved with some columns fixed; HiGHS then
    warm-starts the dual simplex from the previous basis. It has no time limit, which avoids the
    cumulative-clock pitfall of reused objects (DESIGN section 5)."""

    def __init__(self, arrays, threads: int | None = 1):
        from mmps.solvers.highs import new_highs

        self.a = arrays
        self.h = new_highs(SolveOptions(threads=threads))
        for key, value in LP_OPTIONS.items():
            self.h.setOptionValue(key, value)
        self.h.passModel(arrays.highs_lp(integer=False))
        self.data = arrays.data.copy()
        self.cols = np.arange(arrays.num_cols, dtype=np.int32)
        self.rows = np.arange(arrays.num_rows, dtype=np.int32)
        self.row_of = np.repeat(np.arange(arrays.num_rows), np.diff(arrays.indptr)).astype(np.int32)
        self.basis, self.last_ok = None, True

    def sync(self) -> None:
        a, h = self.a, self.h
        h.changeColsBounds(self.cols.size, self.cols, a.lb, a.ub)
        h.changeRowsBounds(self.rows.size, self.rows, a.row_lo, a.row_hi)
        for p in np.flatnonzero(a.data != self.data):
            h.changeCoeff(int(self.row_of[p]), int(a.indices[p]), float(a.data[p]))
        self.data[:] = a.data

    def solve(self, cols: np.ndarray, values: np.ndarray) -> tuple[np.ndarray | None, float]:
        import highspy

        h = self.h
        cols = np.asarray(cols, np.int32)
        h.changeColsBounds(cols.size, cols, np.asarray(values, float), np.asarray(values, float))
        if self.basis is not None and not self.last_ok:  # restart from the last optimal basis, not from an
            h.setBasis(self.basis)                          # infeasible LP's (HiGHS keeps an optimal one)
        t0 = time.perf_counter()
        h.run()
        t = time.perf_counter() - t0
        self.last_ok = h.getModelStatus() == highspy.HighsModelStatus.kOptimal
        if not self.last_ok:
            return None, t
        self.basis = h.getBasis()
        x = np.array(h.getSolution().col_value, float)
        x[cols] = values
        return x, t
