"""Exact branch and bound over the mode choices of an MMPS-MPC MILP (back end ``modebb``).

The per-step MILP is given as data: an :class:`~mmps.encode.model.ArrayModel` (its current bounds,
e.g. after the per-step tightening), the *groups* of one-hot mode binaries (``sum_i d_i = 1``; one
group per max and step, e.g. ``enc.plus.d``) and an incumbent. A node is a partial mode assignment;
its bound is the LP relaxation with the assigned groups fixed (``d = e_j``) and the others relaxed,
solved on one persistent ``Highs`` LP modified in place (dual simplex from the last basis, no
presolve). Exact by construction: every leaf fixes every group, so its LP is the MILP restricted to
one mode combination, and a node is dropped only when its LP is infeasible or its bound reaches the
incumbent within the gap ``max(abs_gap, mip_gap |J|)``. Levers (all exact):

- groups whose binaries sit in no active row (a constraint side the tightening dropped) are fixed to
  any allowed mode, and groups with one allowed mode are fixed: neither changes the optimum;
- *reduced-cost fixing*: at a node with bound ``b`` and incumbent ``J``, a mode binary at 0 with
  reduced cost ``r > J - b`` cannot be 1 in an improving point of the subtree (LP duality:
  ``J' >= b + r``), so it is fixed to 0 there;
- the dual simplex stops as soon as its objective passes the cutoff (HiGHS ``objective_bound``);
- depth first, the incumbent's mode first, then by the LP's value of the binaries.

Statuses as in :mod:`mmps.solvers.base`: ``optimal`` only when every node is closed (the bound met
the incumbent), ``infeasible`` when the tree is exhausted without a feasible point, the
``time_limit_*`` pair at the time or node limit.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mmps.errors import SolverError
from mmps.solvers import dualsimplex as ds
from mmps.solvers import modetree as mt
from mmps.solvers import presolve
from mmps.solvers.base import Capabilities, Solution, SolveOptions

NAME = "modebb"
CAPABILITIES = Capabilities(integer=True, quadratic_rows=False, nonlinear=False)
#: the node LPs: dual simplex from the last basis, no presolve, feasibility to 1e-9 (objectives exact to
#: ~1e-9 relative; the default 1e-7 lets a vertex sit 1e-9 below the optimum)
LP_OPTIONS = {"presolve": "off", "simplex_strategy": 1, "simplex_initial_condition_check": False,
              "primal_feasibility_tolerance": 1e-9, "dual_feasibility_tolerance": 1e-9}
#: a start is taken as the incumbent without an LP when its rows and bounds hold to this
START_TOL = 1e-9
#: how many solved nodes' duals the kept-duals bound tries on an open node (``dual_bounds``)
DUALS_KEPT = 6
#: the pseudocosts' history is scaled by this after each search (one search's observations outweigh it; 1 keeps
#: it whole, 0 starts every search without one: docs/modebb.md, seventh session)
PSEUDOCOST_DECAY = 0.1
#: a row is left out of a search's LP when it holds to this (relative) on the whole box
REDUNDANT_TOL = 1e-12


@dataclass(frozen=True)
class ModeBBOptions:
    """``time_limit`` (s, wall), relative ``mip_gap`` and ``abs_gap`` (a node is closed when its bound
    is within ``max(abs_gap, mip_gap |J|)`` of the incumbent ``J``), ``node_limit``; the levers:
    ``reduced_cost_fixing``; ``dual_bounds`` (open nodes closed by the Lagrangian bound of the last
    solved nodes' duals, no LP); ``root_basis`` (the previous search's root basis starts the root LP);
    ``parent_basis`` (a node's LP starts from its parent's optimal basis, else from the last LP's);
    ``branching`` (``"pseudocost"``; ``"fractional"``: the least decided group, ``"order"``: the first free
    group in the given order, i.e. the earliest step); ``reduce`` (the node LP without the columns the
    step's bounds fix and the rows that hold on the step's box); ``complement`` (a two-mode group's second
    binary as ``1 - d0``); ``split`` (the l1 tracking terms' epigraph rows replaced by ``x = r + p - n``);
    ``merge`` (rows with the same entries joined, e.g. a one-mode max's two rows into its equality);
    ``aggregate`` (continuous columns substituted out by their equality rows); all :mod:`mmps.solvers.presolve`."""

    time_limit: float | None = None
    mip_gap: float = 1e-9
    abs_gap: float = 1e-9
    node_limit: int | None = None
    reduced_cost_fixing: bool = True
    dual_bounds: bool = True
    root_basis: bool = True
    parent_basis: bool = True
    branching: str = "pseudocost"
    reduce: bool = True
    complement: bool = True
    split: bool = True
    merge: bool = True
    aggregate: bool = True
    threads: int = 1

    def __post_init__(self) -> None:
        if self.time_limit is not None and not self.time_limit > 0:
            raise SolverError(f"modebb: time limit must be positive seconds, got {self.time_limit}")
        if not 0 <= self.mip_gap < 1 or not self.abs_gap >= 0:
            raise SolverError(f"modebb: gaps must be mip_gap in [0, 1) and abs_gap >= 0, got {self.mip_gap}, "
                              f"{self.abs_gap}")
        if self.branching not in BRANCHING:
            raise SolverError(f"modebb: branching must be 'fractional', 'order' or 'pseudocost', got "
                              f"{self.branching!r}")

    @classmethod
    def from_solve_options(cls, options: SolveOptions | None, **levers) -> ModeBBOptions:
        """The common :class:`SolveOptions` (time limit, gap, threads) with modebb's own levers."""
        o = options or SolveOptions()
        kw = dict(levers)
        if o.time_limit is not None:
            kw.setdefault("time_limit", o.time_limit)
        if o.mip_gap is not None:
            kw.setdefault("mip_gap", o.mip_gap)
        if o.threads is not None:
            kw.setdefault("threads", o.threads)
        return cls(**kw)


class ModeBB:
    """A persistent mode branch and bound over one frozen :class:`LinearModel` and its mode groups: the LP is
    loaded once; :meth:`solve` syncs it with the model's current data and searches (call it once per
    control step). Kept from one search to the next, none of which changes an optimum: the LP basis,
    the root basis and the pseudocosts, moved by ``shift`` groups (the groups of one control step,
    when the groups are in step order) so that they follow the shifted horizon, their sums and counts
    scaled by ``decay`` so that a search's own observations outweigh the history it starts from."""

    def __init__(self, model, groups: Sequence[Sequence[int]], threads: int = 1, shift: int = 0,
                 decay: float = PSEUDOCOST_DECAY):
        self.a = model
        self.shift = int(shift)  # groups per control step: the pseudocosts move this far after a search
        self.decay = float(decay)  # and their history weighs this much against the next search's own
        self.groups = [np.asarray(g, np.int64) for g in groups]
        if not self.groups:
            raise SolverError("modebb: no mode groups given")
        cols = np.concatenate(self.groups)
        if np.unique(cols).size != cols.size:
            raise SolverError("modebb: a binary column is in more than one mode group")
        if not np.all(np.asarray(model.is_int, bool)[cols]):
            raise SolverError("modebb: every column of a mode group must be an integer column of the model")
        uncovered = np.setdiff1d(model.integer, cols)
        if uncovered.size:
            raise SolverError(f"modebb: integer columns {uncovered[:5].tolist()} are in no mode group; modebb "
                              "branches on one-hot mode groups only")
        self._lp = _NodeLp(model, threads)
        self.tree = mt.Tree()  # the node loop's arrays, its kept-basis store reused from search to search
        mt.warm()  # the kernels compiled (or loaded from numba's cache) here, not inside a timed search
        presolve.warm()
        group_rows = self._rows_of_groups()
        sizes = [g.size for g in self.groups]
        self.gcols = cols  # every group's binaries, group after group
        self.entry_group = np.repeat(np.arange(len(sizes)), sizes)
        self.starts = np.cumsum([0] + sizes[:-1])
        self.group_row = np.concatenate(group_rows).astype(np.int64)  # the groups' rows, group after group
        self.row_group = np.repeat(np.arange(len(sizes)), [r.size for r in group_rows])
        self.root_basis = None  # the last search's root LP basis (warm start of the next root)
        width = max(g.size for g in self.groups)
        self.pc_sum = np.zeros((len(self.groups), width))  # pseudocosts, kept from step to step
        self.pc_cnt = np.zeros((len(self.groups), width))

    def _rows_of_groups(self) -> list[np.ndarray]:
        """Per group, the rows its binaries appear in other than their own ``sum d = 1`` row."""
        a = self.a
        row_of = np.repeat(np.arange(a.num_rows), np.diff(a.indptr))
        out = []
        for cols in self.groups:
            rows = np.unique(row_of[np.isin(a.indices, cols)])
            keep = []
            for r in rows:
                s, e = a.indptr[r], a.indptr[r + 1]
                idx = a.indices[s:e]
                if set(idx.tolist()) == set(cols.tolist()) and np.all(a.data[s:e] == 1.0):
                    continue  # the one-hot row
                keep.append(r)
            out.append(np.array(keep, np.int64))
        return out

    # --- one search ------------------------------------------------------------------------------
    def solve(self, start=None, options: ModeBBOptions | None = None) -> Solution:
        """Search from the incumbent ``start`` (a full vector, ``(index, values)`` or ``None``)."""
        opt = options or ModeBBOptions()
        t0 = time.perf_counter()
        deadline = None if opt.time_limit is None else t0 + opt.time_limit
        sol = _Search(self, opt, t0, deadline).run(start)
        for pc in (self.pc_sum, self.pc_cnt):
            if self.shift:  # the next step's group g is this step's g + shift (the MPC's shifted horizon)
                pc[:-self.shift] = pc[self.shift:].copy()
            pc *= self.decay
        return sol


def mode_groups(mpc) -> list[np.ndarray]:
    """The one-hot groups of an :class:`~mmps.encode.mpc.MpcModel`: the binaries ``d`` of every max
    (plus and minus side of the dynamics and of the MMPS constraints) at every step, in step order."""
    out = []
    for step in mpc.encodings:
        for enc in step.values():
            if not hasattr(enc, "plus"):
                raise SolverError("modebb: the model has an encoding without mode maxes (e.g. ellipsoids); "
                                  "modebb takes MILPs of MMPS dynamics and MMPS constraints")
            for side in (enc.plus, enc.minus):
                if hasattr(side, "codes"):
                    raise SolverError("modebb branches on one-hot mode binaries; build the model with "
                                      "encoding='onehot'")
                out.append(np.asarray(side.d, np.int64))
    return out


def one_hot_groups(model) -> list[np.ndarray]:
    """The mode groups of a model read off its rows: every ``sum_i d_i = 1`` row over integer columns
    with bounds in ``[0, 1]`` and coefficients 1 (the one-hot encoding's ``<max>.one`` rows)."""
    lb, ub, is_int = np.asarray(model.lb), np.asarray(model.ub), np.asarray(model.is_int, bool)
    indptr, indices, data = model.indptr, model.indices, model.data
    out = []
    for r in np.flatnonzero((np.asarray(model.row_lo) == 1.0) & (np.asarray(model.row_hi) == 1.0)):
        cols = indices[indptr[r]:indptr[r + 1]].astype(np.int64)
        if cols.size and np.all(data[indptr[r]:indptr[r + 1]] == 1.0) and np.all(is_int[cols]) and \
                np.all(lb[cols] >= 0.0) and np.all(ub[cols] <= 1.0):
            out.append(cols)
    return out


class ModeBBBackend:
    """A back end for a control loop (``CAPABILITIES``, ``solve(model, options, start) -> Solution``):
    one :class:`ModeBB` per model, its groups read off the model's one-hot rows, the pseudocosts
    moved by ``shift`` groups (one control step's) between searches. ``levers``: :class:`ModeBBOptions`
    fields other than the time limit, gap and threads, which come from the ``SolveOptions``."""

    CAPABILITIES = CAPABILITIES

    def __init__(self, shift: int = 0, **levers):
        self.shift, self.levers = int(shift), levers
        self.bb: ModeBB | None = None
        mt.warm()  # the kernels compiled (or loaded from numba's cache) with the controller, not in its first step
        presolve.warm()

    def solve(self, model, options: ModeBBOptions | SolveOptions | None = None, start=None) -> Solution:
        if not isinstance(options, ModeBBOptions):
            options = ModeBBOptions.from_solve_options(options, **self.levers)
        if self.bb is None or self.bb.a is not model:
            self.bb = ModeBB(model, one_hot_groups(model), options.threads, self.shift)
        return self.bb.solve(start, options)


def solve(model, options: ModeBBOptions | SolveOptions | None = None, start=None) -> Solution:
    """The back-end contract (``solve(model, options, start) -> Solution``, as :mod:`mmps.solvers.highs`):
    the groups from the model's one-hot rows (:func:`one_hot_groups`); one :class:`ModeBBBackend` per
    model, kept in ``model.cache`` so that a control loop's searches share the LP, bases and pseudocosts."""
    cache = getattr(model, "cache", None)
    backend = cache.get(NAME) if cache is not None else None
    if backend is None:
        backend = ModeBBBackend()
        if cache is not None:
            cache[NAME] = backend
    return backend.solve(model, options, start)


class _Search:
    """One branch and bound run (see the module docstring)."""

    def __init__(self, bb: ModeBB, opt: ModeBBOptions, t0: float, deadline: float | None):
        self.bb, self.opt, self.t0, self.deadline = bb, opt, t0, deadline
        self.a = bb.a
        self.nodes = self.lps = self.dual_pruned = self.root_iterations = 0
        self.handed_back: dict[str, int] = {}  # node LPs the dense kernel handed to HiGHS, by reason
        self.it0 = bb._lp.iterations
        self.dual_b = np.full(DUALS_KEPT, -np.inf)  # the last solved nodes' Lagrangian constants and
        self.dual_r = np.zeros((DUALS_KEPT, self.a.num_cols))  # reduced costs, a ring of DUALS_KEPT
        self.n_duals = 0
        self.best_x: np.ndarray | None = None
        self.best = np.inf
        self.cut = np.inf  # a node is closed when its bound reaches this: the incumbent less the gap

    def set_incumbent(self, x: np.ndarray) -> None:
        self.best_x, self.best = x, self.a.objective(x)
        self.cut = self.best - max(self.opt.abs_gap, self.opt.mip_gap * abs(self.best))

    def run(self, start) -> Solution:
        a, bb = self.a, self.bb
        lp = bb._lp
        lb, ub = a.lb, a.ub
        start_vec = _as_vector(start, a.num_cols)
        # --- the groups of this step: fixed (one allowed mode, or inert on the box) or free ---------
        gc, gof, starts = bb.gcols, bb.entry_group, bb.starts
        allowed, forced = ub[gc] > 0.5, lb[gc] > 0.5
        n_allowed, n_forced = np.add.reduceat(allowed, starts), np.add.reduceat(forced, starts)
        bad = (n_allowed == 0) | (n_forced > 1) | (np.add.reduceat(forced & ~allowed, starts) > 0)
        if bad.any():
            return self.finish("infeasible", f"mode group {int(np.argmax(bad))} has no allowed mode")
        fixed = (n_forced == 1) | (n_allowed == 1)
        self.base_lo, self.base_hi = lb.copy(), ub.copy()
        self._fix(fixed, np.where((n_forced == 1)[gof], forced, allowed))
        # a group whose rows hold on the whole box (e.g. a constraint side the tightening dropped) and
        # whose binaries cost nothing changes neither feasibility nor cost: any allowed mode will do
        holds = redundant_rows(a, lp.row_of, self.base_lo, self.base_hi)
        inert = ~fixed & (np.bincount(bb.row_group, ~holds[bb.group_row], len(bb.groups)) == 0) & \
            (np.add.reduceat(a.cost[gc] != 0.0, starts) == 0)
        if inert.any():
            score = np.where(allowed, 0.0, -2.0) + (np.where(allowed, start_vec[gc], 0.0) if start_vec is not None
                                                    else 0.0)
            best = np.maximum.reduceat(score, starts)
            first = np.flatnonzero(inert[gof] & (score == best[gof]))
            pick = np.zeros(gc.size, bool)
            pick[first[np.unique(gof[first], return_index=True)[1]]] = True  # the start's mode if allowed
            self._fix(inert, pick)
        fixed |= inert
        lp.load(self.base_lo, self.base_hi, self.opt.reduce, holds, self.opt.aggregate, self.opt.split,
                self.opt.complement, self.opt.merge)
        free = np.flatnonzero(~fixed).tolist()
        self.free = free
        fcols = [bb.groups[g] for g in free]
        self.bcols = np.concatenate(fcols) if free else np.zeros(0, np.int64)
        self.offsets = np.cumsum([0] + [c.size for c in fcols])
        sizes = np.diff(self.offsets)
        self.gid = np.repeat(np.arange(len(free)), sizes)  # per entry of bcols: its free group, its mode
        self.loc = np.arange(self.bcols.size) - np.repeat(self.offsets[:-1], sizes)
        self.free_arr = np.array(free, np.int64)
        self.fixed_cols = gc[fixed[gof]]
        self.fixed_vals = self.base_lo[self.fixed_cols]
        self.ub0 = ub[self.bcols].copy()
        self.pref = self.start_modes = None  # the incumbent's mode per free group (depth first toward it)
        if start_vec is not None and free:
            vals = start_vec[self.bcols]  # per free group its largest binary's mode (the first of equals)
            top = np.flatnonzero(vals == np.maximum.reduceat(vals, self.offsets[:-1])[self.gid])
            modes = self.loc[top[np.unique(self.gid[top], return_index=True)[1]]].astype(np.int64)
            self.pref = modes
            if not self.take_start(start_vec, modes):
                self.start_modes = modes  # its LP is the search's first
        return self.search()

    def _fix(self, groups: np.ndarray, on: np.ndarray) -> None:
        """Fix the binaries of the groups marked in ``groups`` to ``on`` (one per group) in the search's base bounds."""
        bb = self.bb
        cols = bb.gcols[groups[bb.entry_group]]
        self.base_lo[cols] = self.base_hi[cols] = on[groups[bb.entry_group]]

    def take_start(self, v: np.ndarray, modes: np.ndarray) -> bool:
        """Take ``v`` itself as the incumbent if its binaries are exactly its modes and it satisfies
        every row and bound (saves the LP of its modes); else ``False``."""
        w = np.array(v, float)
        w[self.fixed_cols] = self.fixed_vals
        if not np.array_equal(w[self.bcols], (self.loc == modes[self.gid]).astype(float)):
            return False
        if self.a.violation(w) > START_TOL * (1.0 + np.abs(w).max()):
            return False
        self.set_incumbent(w)
        return True

    # --- the tree ------------------------------------------------------------------------------------
    def search(self) -> Solution:
        """The compiled node loop (:mod:`mmps.solvers.modetree`) from the root, and whatever it hands back:
        the clock at its yields, node LPs its dense kernel cannot settle (HiGHS solves them)."""
        bb, lp, opt = self.bb, self.bb._lp, self.opt
        k = lp.dense
        tree = bb.tree.start(len(self.free), self.bcols.size, int(np.diff(self.offsets).max(initial=1)), k,
                             self.dual_b, self.dual_r)
        I, F, stack, cur = tree.I, tree.F, tree.stack, tree.cur
        F[mt.BEST], F[mt.CUT_AT], F[mt.ABS_GAP], F[mt.MIP_GAP] = self.best, self.cut, opt.abs_gap, opt.mip_gap
        F[mt.OFFSET], F[mt.MODEL_OFFSET] = lp.offset, float(self.a.offset)
        best_x = np.zeros(self.a.num_cols) if self.best_x is None else np.array(self.best_x, float)
        n, nb = len(self.free), self.bcols.size
        none = np.zeros(nb, np.bool_)
        mt.push_entry(stack, I, np.full(n, -1, np.int64), none, -np.inf, mt.NODE)  # the root
        if self.start_modes is not None:  # the start's modes, evaluated before anything else
            mt.push_entry(stack, I, self.start_modes, none, -np.inf, mt.LEAF)
        if opt.root_basis:
            self.root_start()  # the previous search's root: a near basis
        search = (self.base_lo, self.base_hi, self.bcols, self.gid, self.loc, self.ub0, self.offsets, self.free_arr,
                  self.fixed_cols, self.fixed_vals, lp.var_cost, bb.pc_sum, bb.pc_cnt,
                  BRANCHING[opt.branching], best_x)
        cur[4][:] = self.pref if self.pref is not None else -1
        lp_t = (k.Ap, k.Ai, k.Ax, k.Rp, k.Rj, k.Rx, k.n, k.m, k.cost, k.lo, k.hi, k.ilo, k.ihi, lp.cols, lp.xf, k.tol_p,
                k.tol_d, *lp.comp)
        kernel = (k.status, k.K, k.Sc, k.Rr, k.posS, k.posR, k.dim, k.y, k.d, k.w, k.x, k.flags)
        levers = np.array([opt.parent_basis, opt.dual_bounds, opt.reduced_cost_fixing], np.int64)
        node_limit = -1 if opt.node_limit is None else int(opt.node_limit)
        lo, hi = np.empty(self.a.num_cols), np.empty(self.a.num_cols)
        xm, rcm = np.empty(self.a.num_cols), np.empty(self.a.num_cols)
        status = "done"
        while True:
            ev = mt.run(lp_t, search, kernel, tree.store, stack, cur, I, F, levers, node_limit, lo, hi, xm, rcm)
            if ev == mt.YIELD:
                if self.deadline is not None and time.perf_counter() > self.deadline:
                    status = "limit"
                    break
                continue
            if ev != mt.LP:
                status = {mt.DONE: "done", mt.LIMIT: "limit"}[ev]
                break
            why = HANDED_BACK_WHY.get(int(I[mt.HANDED_CODE]), "no basis")
            self.handed_back[why] = self.handed_back.get(why, 0) + 1
            # the node LP the kernel could not settle: HiGHS from its last basis
            st, val, x, rc = lp.solve_highs(F[mt.CUT_AT]) if lp.set_bounds(lo, hi) else ("infeasible", np.inf, None,
                                                                                           None)
            I[mt.LAST_ITERATIONS] = lp.last_iterations
            outcome = {"optimal": mt.OPTIMAL, "infeasible": mt.INFEASIBLE, "cut": mt.CUT}.get(st, mt.FAILED)
            if outcome == mt.OPTIMAL:
                xm[:], rcm[:] = x, rc
            if mt.resume(search, kernel, tree.store, stack, cur, I, F, levers, outcome, val, xm, rcm) == mt.ERROR:
                self.record(tree, best_x)
                return self.finish("error", f"node LP: {st}")
            if I[mt.ROOT] == 2:  # the root's basis is HiGHS's only
                bb.root_basis = lp.model_basis()
                I[mt.ROOT] = 3
        self.record(tree, best_x)
        if status == "limit":
            return self.finish("limit", bound=float(stack[2][:I[mt.TOP]].min(initial=np.inf)))
        return self.finish("done")

    def record(self, tree, best_x: np.ndarray) -> None:
        """The loop's counters, incumbent and root basis into this search and the LP."""
        I, bb, lp = tree.I, self.bb, self.bb._lp
        self.nodes, self.lps, self.dual_pruned = int(I[mt.NODES]), int(I[mt.LPS]), int(I[mt.DUAL_PRUNED])
        self.root_iterations = int(I[mt.ROOT_ITERATIONS])
        lp.iterations += int(I[mt.ITERATIONS])
        lp.fallbacks += int(I[mt.HANDED_BACK])
        if I[mt.ROOT] == 1:
            bb.root_basis = lp.model_basis(tree.cur[7])
        if tree.F[mt.BEST] < self.best:  # the loop's own incumbent, in the LP's columns
            lp.complete(best_x)
            self.set_incumbent(best_x)

    def root_start(self) -> None:
        """Start the next LP from the previous search's root basis (statuses of the model's columns and rows)."""
        if self.bb.root_basis is not None:
            self.bb._lp.use_model_basis(*self.bb.root_basis)

    def finish(self, how: str, message: str = "", bound: float = -np.inf) -> Solution:
        t = time.perf_counter() - self.t0
        info = {"iterations": self.bb._lp.iterations - self.it0, "lps": self.lps, "handed_back": dict(self.handed_back),
                "free_groups": len(getattr(self, "free", [])), "dual_pruned": self.dual_pruned,
                "root_iterations": self.root_iterations}
        if how == "error":
            return Solution("error", time=t, nodes=self.nodes, solver=NAME, message=message, info=info)
        if how == "infeasible" or (how == "done" and self.best_x is None):
            return Solution("infeasible", time=t, nodes=self.nodes, solver=NAME,
                            message=message or "every mode combination infeasible", info=info)
        if how == "done":
            return Solution("optimal", x=self.best_x, objective=self.best, gap=0.0, time=t, nodes=self.nodes,
                            solver=NAME, message="every node closed", info=info)
        if self.best_x is None:
            return Solution("time_limit_infeasible", time=t, nodes=self.nodes, solver=NAME, message="limit",
                            info=info)
        gap = (self.best - bound) / max(abs(self.best), 1e-12) if np.isfinite(bound) else float("inf")
        return Solution("time_limit_feasible", x=self.best_x, objective=self.best, gap=max(gap, 0.0), time=t,
                        nodes=self.nodes, solver=NAME, message="limit", info=info)


#: why the dense kernel handed a node LP to HiGHS, by its return code (``info["handed_back"]`` counts them)
HANDED_BACK_WHY = {ds.DUAL_INFEASIBLE: "dual infeasible start", ds.STALLED: "stalled", ds.SINGULAR: "singular",
                   ds.LIMIT: "iteration limit", ds.INFEASIBLE: "weak infeasibility ray"}

#: the branching rules as :func:`mmps.solvers.modetree.branch_step` codes
BRANCHING = {"pseudocost": 0, "fractional": 1, "order": 2}


def _as_vector(start, n: int) -> np.ndarray | None:
    if start is None:
        return None
    if isinstance(start, tuple):
        idx, vals = start
        v = np.zeros(n)
        v[np.asarray(idx, np.int64)] = vals
        return v
    v = np.asarray(start, float)
    if v.shape != (n,):
        raise SolverError(f"modebb: the start must be a vector of {n} values or (index, values), got shape {v.shape}")
    return v


def redundant_rows(a, row_of: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Rows that hold at every point of the box ``[lo, hi]``: the activity range ``[sum_j min(a_ij lo_j,
    a_ij hi_j), sum_j max(...)]`` inside ``[row_lo, row_hi]`` to ``REDUNDANT_TOL (1 + |bound|)``; rows
    without finite bounds included."""
    p, q = a.data * lo[a.indices], a.data * hi[a.indices]
    with np.errstate(invalid="ignore"):
        act_lo = np.bincount(row_of, np.minimum(p, q), a.num_rows)
        act_hi = np.bincount(row_of, np.maximum(p, q), a.num_rows)
    rlo, rhi = np.asarray(a.row_lo, float), np.asarray(a.row_hi, float)
    with np.errstate(invalid="ignore"):
        return (act_lo >= rlo - REDUNDANT_TOL * (1.0 + np.abs(rlo))) & \
            (act_hi <= rhi + REDUNDANT_TOL * (1.0 + np.abs(rhi)))


class _NodeLp:
    """The node LPs of one search, loaded by :meth:`load` at the search's column bounds (``reduce``: without
    the columns those bounds fix, whose values move into the row bounds and the objective's constant, and
    without the rows that hold on the whole box). The dense kernel (:attr:`dense`) solves them in the compiled
    node loop; HiGHS solves what the kernel reports it cannot settle, from its own last basis (after an
    infeasible or cut-off LP, from the last optimal one: HiGHS keeps a basis of the aborted solve), and hands
    an optimal basis back to the kernel. Points and reduced costs come back in model columns (0 for a dropped
    column)."""

    def __init__(self, model, threads: int = 1):
        from mmps.solvers.highs import new_highs

        self.a = model
        self.h = new_highs(SolveOptions(threads=threads))
        for key, value in LP_OPTIONS.items():
            self.h.setOptionValue(key, value)
        self.row_of = np.repeat(np.arange(model.num_rows), np.diff(model.indptr)).astype(np.int32)
        self.basis, self.last_ok, self.bound = None, True, np.inf
        self.iterations = self.last_iterations = 0
        self.dense = None  # the DenseDualLp of the loaded LP
        self.fallbacks = 0  # node LPs the dense kernel handed to HiGHS

    def load(self, lo: np.ndarray, hi: np.ndarray, reduce: bool = True, holds: np.ndarray | None = None,
             aggregate: bool = True, split: bool = True, complement: bool = True, merge: bool = True) -> None:
        """Load the LP of the model at column bounds ``[lo, hi]`` (the search's base: node bounds stay
        inside it, so a row that holds on this box holds at every node); ``holds``: rows known to hold on a
        box that contains ``[lo, hi]`` (:func:`redundant_rows`), computed here when not given;
        ``complement``: a two-binary one-hot row's second binary as ``1 - d0`` (its bounds then act on ``d0``:
        :attr:`comp`); ``split``: the l1 terms as ``x = r + p - n`` (``p, n`` in the places of ``x, e``: ``lo, hi``
        take their bounds in place, :attr:`var_cost` their costs); ``merge``: rows with the same entries joined;
        ``aggregate``: continuous columns substituted out by their equality rows (all
        :mod:`mmps.solvers.presolve`). The LP's points are in those columns until :meth:`complete`."""
        from scipy.sparse import csr_matrix

        a = self.a
        if reduce:
            fixed = lo == hi
            if fixed.all():
                fixed[0] = False  # an LP of one (fixed) column: the LP decides the rows' feasibility
            rows = np.flatnonzero(~(redundant_rows(a, self.row_of, lo, hi) if holds is None else holds))
        else:
            fixed = np.zeros(a.num_cols, bool)
            rows = np.arange(a.num_rows)
        cols = np.flatnonzero(~fixed)
        xf = np.where(fixed, lo, 0.0)
        rmap, cmap = np.full(a.num_rows, -1, np.int64), np.full(a.num_cols, -1, np.int64)
        rmap[rows], cmap[cols] = np.arange(rows.size), np.arange(cols.size)
        J, A = a.indices, a.data
        shift = np.bincount(self.row_of, A * xf[J], a.num_rows)  # the fixed columns' activity per row
        nz = (rmap[self.row_of] >= 0) & (cmap[J] >= 0)
        cost = np.asarray(a.cost, float)[cols]
        row_lo = np.asarray(a.row_lo, float)[rows] - shift[rows]
        row_hi = np.asarray(a.row_hi, float)[rows] - shift[rows]
        start = np.concatenate([[0], np.cumsum(np.bincount(rmap[self.row_of[nz]], minlength=rows.size))])
        index, value = cmap[J[nz]], np.asarray(A, float)[nz]
        # the substitution of mmps.solvers.presolve: the substituted model columns, the rows that keep their
        # bounds (this LP's), x[sub_cols] = beta + G x[cols] as (beta, G's CSR arrays)
        self.var_cost, self.split = np.array(a.cost, float), None
        is_int = np.asarray(a.is_int, bool)
        if merge:
            start, index, value, row_lo, row_hi, kept = presolve.merge_parallel(start, index, value, row_lo, row_hi)
            rows = rows[kept]
        d0 = d1 = np.zeros(0, np.int64)
        if complement:
            out = presolve.complement(start, index, value, row_lo, row_hi, cost, lo[cols], hi[cols], is_int[cols])
            if out[8].size:
                start, index, value, row_lo, row_hi, kept_rows, kept_cols = out[:7]
                d0, d1 = cols[out[7]], cols[out[8]]
                rows, cols, cost = rows[kept_rows], cols[kept_cols], cost[kept_cols]
        if split:
            out = presolve.split_l1(start, index, value, row_lo, row_hi, cost, lo[cols], hi[cols], is_int[cols])
            if out[9].size:
                start, index, value, row_lo, row_hi, kept, cost, lo[cols], hi[cols] = out[:9]
                rows = rows[kept]
                self.var_cost[cols] = cost
                self.split = (cols[out[9]], cols[out[10]], *out[11:])  # model columns of x and e, r, s, kind
        self.sub_cols = self.bound_rows = self.substitution = None
        pick = presolve.choose(start, index, value, row_lo, row_hi, cost, is_int[cols]) \
            if aggregate else None
        if pick is not None and (pick >= 0).any():
            start, index, value, row_lo, row_hi, keep, sub, self.bound_rows, *self.substitution = presolve.substitute(
                start, index, value, row_lo, row_hi, lo[cols], hi[cols], pick)
            self.sub_cols = cols[sub]
            cols, cost = cols[keep], cost[keep]
        self.cols, self.rows, self.xf = cols, rows, xf
        self.comp = (np.searchsorted(cols, d0), d1, d0)  # per pair: d0's place in this LP (cols ascend), d1, d0
        self.offset = float(a.offset) + float(np.asarray(a.cost, float) @ xf)
        self.lo, self.hi = lo[cols].copy(), hi[cols].copy()  # the bounds of the next HiGHS solve
        self.basis, self.last_ok = None, True
        self.loaded = (cost, row_lo, row_hi, start, index, value)
        self.h_lo = None  # HiGHS holds this LP only once it is asked to solve one (:meth:`_highs`)
        csc = csr_matrix((value, index, start), shape=(rows.size, cols.size)).tocsc()
        csc.sort_indices()
        tols = LP_OPTIONS["primal_feasibility_tolerance"], LP_OPTIONS["dual_feasibility_tolerance"]
        self.dense = ds.DenseDualLp(csc.indptr, csc.indices, csc.data, cost, self.lo, self.hi, row_lo, row_hi, *tols)
        self.dense.imply()  # at the search's base box: they hold at every node

    def complete(self, x: np.ndarray) -> None:
        """``x`` (model columns) from a point of this LP: the complements' ``d1 = 1 - d0``, the columns the
        aggregation substituted out filled in from the others, then the split terms' ``x`` and ``e`` from their
        ``p`` and ``n``."""
        x[self.comp[1]] = 1.0 - x[self.comp[2]]
        if self.sub_cols is not None:
            presolve.complete(x, self.cols, self.sub_cols, *self.substitution)
        if self.split is not None:
            presolve.unsplit(x, *self.split)

    def _highs(self):
        """The ``Highs`` object holding this search's LP at the current bounds (passed on first use)."""
        if self.h_lo is None:
            import highspy

            cost, row_lo, row_hi, start, index, value = self.loaded
            lp = highspy.HighsLp()
            lp.num_col_, lp.num_row_ = int(self.cols.size), int(self.rows.size)
            lp.col_cost_ = cost
            lp.col_lower_, lp.col_upper_ = self.lo, self.hi
            lp.row_lower_, lp.row_upper_ = row_lo, row_hi
            lp.offset_ = self.offset
            lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
            lp.a_matrix_.start_ = start.astype(np.int32)
            lp.a_matrix_.index_ = index.astype(np.int32)
            lp.a_matrix_.value_ = value
            self.h.passModel(lp)
            self.h_lo, self.h_hi = self.lo.copy(), self.hi.copy()  # the bounds HiGHS holds
        return self.h

    def set_bounds(self, lo: np.ndarray, hi: np.ndarray) -> bool:
        """Set the loaded columns' bounds to those of ``[lo, hi]`` (model columns; a complement's on its ``d0``);
        ``False`` when that leaves a column no value."""
        self.lo, self.hi = lo[self.cols], hi[self.cols]
        k, d1, _ = self.comp
        self.lo[k] = np.maximum(self.lo[k], 1.0 - hi[d1])
        self.hi[k] = np.minimum(self.hi[k], 1.0 - lo[d1])
        return bool(np.all(self.lo[k] <= self.hi[k]))

    def _sync_highs(self) -> None:
        """Pass HiGHS the bounds that differ from those it holds."""
        self._highs()
        moved = np.flatnonzero((self.lo != self.h_lo) | (self.hi != self.h_hi))
        if moved.size:
            self.h.changeColsBounds(moved.size, moved.astype(np.int32), self.lo[moved], self.hi[moved])
            self.h_lo[moved], self.h_hi[moved] = self.lo[moved], self.hi[moved]

    def cutoff(self, value: float) -> None:
        """Stop HiGHS's dual simplex once the objective passes ``value`` (the LP is then worth no more)."""
        if value != self.bound:
            self.h.setOptionValue("objective_bound", float(value))
            self.bound = value

    def model_basis(self, status: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """A basis as statuses of the model's columns and rows (a dropped column nonbasic at its value, a
        dropped row's slack basic): ``status`` (the kernel's codes of this LP's columns and logicals), else
        the last optimal one; a start for an LP with other drops."""
        import highspy

        S = highspy.HighsBasisStatus
        cs = np.full(self.a.num_cols, int(S.kLower), np.int8)
        rs = np.full(self.a.num_rows, int(S.kBasic), np.int8)
        if status is None and self.dense.ready:
            status = self.dense.status
        if status is not None:
            codes = ds.HIGHS_STATUS[status]
            n = self.cols.size
            cs[self.cols], rs[self.rows] = codes[:n], codes[n:]
        else:
            cs[self.cols] = [v.value for v in self.basis.col_status]
            rs[self.rows] = [v.value for v in self.basis.row_status]
        if self.sub_cols is not None:  # a substituted column's status is its bound row's; that row is at bound
            bound_rows = self.rows[self.bound_rows]
            cs[self.sub_cols] = rs[bound_rows]
            rs[bound_rows] = int(S.kLower)
        return cs, rs

    def use_model_basis(self, cs: np.ndarray, rs: np.ndarray) -> None:
        """Start the next solve from statuses of the model's columns and rows, restricted to this LP's: the
        dense kernel's when they make a basis of this LP (as many basic as rows, nonsingular) and it holds
        none yet, else HiGHS's (an alien basis: HiGHS completes or trims it to a basis of this LP)."""
        import highspy

        k = self.dense
        if k.ready:
            return  # the basis of this search's first LP is nearer than the last search's root
        rows = rs[self.rows]
        if self.sub_cols is not None:  # a bound row takes its substituted column's status
            rows[self.bound_rows] = cs[self.sub_cols]
        if k.load_basis(ds.status_from_codes(np.concatenate([cs[self.cols], rows]))):
            return
        S = highspy.HighsBasisStatus
        table = [S(v) for v in range(int(max(cs.max(), rs.max())) + 1)]
        b = highspy.HighsBasis()
        b.col_status = [table[v] for v in cs[self.cols].tolist()]
        b.row_status = [table[v] for v in rows.tolist()]
        b.alien, b.valid = True, True
        self._highs().setBasis(b)
        self.last_ok = True

    def solve_highs(self, cutoff: float = np.inf, retry: bool = True):
        """HiGHS on the LP at the current bounds: ``(status, value, x, reduced costs)``, status ``optimal``,
        ``infeasible``, ``cut`` (worth at least ``cutoff``) or HiGHS's status text; an optimal basis goes to
        the dense kernel. Points in model columns, a complement's ``d1`` as ``1 - d0`` (reduced cost 0)."""
        import highspy

        self.cutoff(cutoff)
        h = self.h
        self._sync_highs()
        if self.basis is not None and not self.last_ok:
            h.setBasis(self.basis)
        h.run()
        ms = h.getModelStatus()
        info = h.getInfo()
        self.last_iterations = int(info.simplex_iteration_count)
        self.iterations += self.last_iterations
        M = highspy.HighsModelStatus
        self.last_ok = ms == M.kOptimal
        if ms == M.kOptimal:
            self.basis = h.getBasis()
            sol = h.getSolution()
            x, rc = self.xf.copy(), np.zeros(self.xf.size)
            x[self.cols], rc[self.cols] = sol.col_value, sol.col_dual
            x[self.comp[1]] = 1.0 - x[self.comp[2]]
            # the basic columns from the statuses, not getBasicVariables (HiGHS 1.16 can crash there when
            # it solved an LP without a factorization)
            self.dense.load_basis(ds.status_from_highs(self.basis.col_status, self.basis.row_status))
            return "optimal", float(info.objective_function_value), x, rc
        if ms == M.kInfeasible:
            return "infeasible", np.inf, None, None
        if ms == M.kObjectiveBound:
            return "cut", np.inf, None, None
        if retry:  # numerical trouble from a warm basis: once more from scratch
            h.clearSolver()
            self.basis, self.last_ok = None, True
            return self.solve_highs(cutoff, retry=False)
        return h.modelStatusToString(ms), np.nan, None, None
