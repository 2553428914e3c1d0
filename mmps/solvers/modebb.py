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
from numba import njit

from mmps.errors import SolverError
from mmps.solvers import dualsimplex as ds
from mmps.solvers.base import Capabilities, Solution, SolveOptions
from mmps.solvers.propagate import RowPropagator

NAME = "modebb"
CAPABILITIES = Capabilities(integer=True, quadratic_rows=False, nonlinear=False)
#: the node LPs: dual simplex from the last basis, no presolve, feasibility to 1e-9 (objectives exact to
#: ~1e-9 relative; the default 1e-7 lets a vertex sit 1e-9 below the optimum)
LP_OPTIONS = {"presolve": "off", "simplex_strategy": 1, "simplex_initial_condition_check": False,
              "primal_feasibility_tolerance": 1e-9, "dual_feasibility_tolerance": 1e-9}
#: most dual simplex iterations of the dense kernel per node LP before HiGHS takes the node over
DENSE_ITERATIONS = 500
#: the dense kernel's dual ray proves a node LP infeasible when its slope exceeds this
INFEASIBLE_SLOPE = 1e-9
#: a start is taken as the incumbent without an LP when its rows and bounds hold to this
START_TOL = 1e-9
#: rounds of root probing (each over every free group's other modes)
PROBE_PASSES = 2
#: how many solved nodes' duals :meth:`_Search.dual_bound` tries on an open node
DUALS_KEPT = 6
#: a row is left out of a search's LP when it holds to this (relative) on the whole box
REDUNDANT_TOL = 1e-12
#: reduced costs this small are taken as 0 in the Lagrangian bound (columns without finite bounds)
ZERO_RC = 1e-12
#: a binary counts as integral within this distance of 0 / 1 (then the rounded modes are tried)
INTEGRAL_TOL = 1e-9
#: reduced costs are trusted to this (HiGHS's dual feasibility tolerance is 1e-7): a binary is fixed
#: only when ``r > J - b + RC_MARGIN (1 + |J|)``
RC_MARGIN = 1e-6


@dataclass(frozen=True)
class ModeBBOptions:
    """``time_limit`` (s, wall), relative ``mip_gap`` and ``abs_gap`` (a node is closed when its bound
    is within ``max(abs_gap, mip_gap |J|)`` of the incumbent ``J``), ``node_limit``; the levers:
    ``reduced_cost_fixing``; ``dual_bounds`` (open nodes closed by the Lagrangian bound of the last
    solved nodes' duals, no LP); ``root_basis`` (the previous search's root basis starts the root LP);
    ``propagate`` (rounds of row bound propagation with the objective cutoff per node, 0 = off:
    T-BMP, Np = 10, fewer nodes on the easy steps but more time per step, docs/modebb.md);
    ``branching`` (``"fractional"``: the least decided group, ``"order"``: the first free group in
    the given order, i.e. the earliest step); ``reduce`` (the node LP without the columns the step's
    bounds fix and the rows that hold on the step's box); ``lp``: who solves the node LPs after the root
    (``"dense"``: :mod:`mmps.solvers.dualsimplex` from the parent's basis, HiGHS for the root and for
    anything it cannot settle; ``"highs"``: HiGHS throughout)."""

    time_limit: float | None = None
    mip_gap: float = 1e-9
    abs_gap: float = 1e-9
    node_limit: int | None = None
    reduced_cost_fixing: bool = True
    dual_bounds: bool = True
    root_basis: bool = True
    propagate: int = 0
    parent_basis: bool = True
    probe_after: int | None = None
    probe_iterations: int | None = 30
    branching: str = "pseudocost"
    reduce: bool = True
    strong: int = 0
    strong_iterations: int | None = 50
    threads: int = 1
    lp: str = "dense"

    def __post_init__(self) -> None:
        if self.time_limit is not None and not self.time_limit > 0:
            raise SolverError(f"modebb: time limit must be positive seconds, got {self.time_limit}")
        if not 0 <= self.mip_gap < 1 or not self.abs_gap >= 0:
            raise SolverError(f"modebb: gaps must be mip_gap in [0, 1) and abs_gap >= 0, got {self.mip_gap}, "
                              f"{self.abs_gap}")
        if self.lp not in ("dense", "highs"):
            raise SolverError(f"modebb: lp must be 'dense' or 'highs', got {self.lp!r}")
        if self.branching not in ("fractional", "order", "pseudocost"):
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
    when the groups are in step order) so that they follow the shifted horizon."""

    def __init__(self, model, groups: Sequence[Sequence[int]], threads: int = 1, shift: int = 0):
        self.a = model
        self.shift = int(shift)  # groups per control step: the pseudocosts move this far after a search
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
        self._prop = RowPropagator(model)
        ds.warm()  # the dense kernel compiled (or loaded from numba's cache) here, not inside a timed search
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
        if self.shift:  # the next step's group g is this step's g + shift (the MPC's shifted horizon)
            for pc in (self.pc_sum, self.pc_cnt):
                pc[:-self.shift] = pc[self.shift:].copy()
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
        self.nodes = self.lps = self.dual_pruned = self.root_iterations = self.propagated = 0
        self.probed = self.probe_passes = 0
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
        lp.load(self.base_lo, self.base_hi, self.opt.reduce, holds, dense=self.opt.lp == "dense")
        free = np.flatnonzero(~fixed).tolist()
        self.free = free
        self.fcols = [bb.groups[g] for g in free]
        self.bcols = np.concatenate(self.fcols) if free else np.zeros(0, np.int64)
        self.offsets = np.cumsum([0] + [c.size for c in self.fcols])
        sizes = np.diff(self.offsets)
        self.gid = np.repeat(np.arange(len(free)), sizes)  # per entry of bcols: its free group, its mode
        self.loc = np.arange(self.bcols.size) - np.repeat(self.offsets[:-1], sizes)
        self.free_arr = np.array(free, np.int64)
        self.fixed_cols = gc[fixed[gof]]
        self.fixed_vals = self.base_lo[self.fixed_cols]
        self.ub0 = ub[self.bcols].copy()
        if self.opt.propagate:
            bb._prop.refresh()
        self.pref = None  # the incumbent's mode per free group (depth first toward it)
        if start_vec is not None and free:
            modes = np.array([int(np.argmax(start_vec[c])) for c in self.fcols])
            self.pref = modes
            if not self.take_start(start_vec, modes):
                self.leaf(modes)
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
        for i, c in enumerate(self.fcols):
            if np.any(np.abs(w[c] - (np.arange(c.size) == modes[i])) > 0.0):
                return False
        if self.a.violation(w) > START_TOL * (1.0 + np.abs(w).max()):
            return False
        self.set_incumbent(w)
        return True

    # --- nodes -----------------------------------------------------------------------------------
    def node_bounds(self, assign: np.ndarray, off: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Bounds of every column at the node: the step's, with the node's mode binaries set."""
        return _node_bounds(self.base_lo, self.base_hi, self.bcols, self.gid, self.loc, self.ub0, assign, off)

    def solve_node(self, assign: np.ndarray, off: np.ndarray, cutoff: bool = True, bounds=None):
        """``(status, bound, x, reduced costs)`` of the node's LP; status 'cut' when it passed the cutoff.
        An optimal LP's duals are kept for :meth:`dual_bound`."""
        lo, hi = self.node_bounds(assign, off) if bounds is None else bounds
        lp = self.bb._lp
        lp.set_bounds(lo, hi)
        lp.cutoff(self.cut if cutoff else np.inf)
        self.lps += 1
        out = lp.solve()
        if out[0] == "optimal" and self.opt.dual_bounds:
            _keep_duals(self.dual_b, self.dual_r, self.n_duals % DUALS_KEPT, out[1], out[3], out[2])
            self.n_duals += 1
        return out

    def dual_bound(self, lo: np.ndarray, hi: np.ndarray) -> float:
        """A lower bound on the LP of a node with column bounds ``[lo, hi]`` from the kept duals of
        solved nodes (same rows, other bounds): ``b + sum_k (min(r_k lo_k, r_k hi_k) - r_k x*_k)``, the
        Lagrangian of a dual-feasible point (reduced costs below ``ZERO_RC`` count as 0)."""
        return _kept_dual_bound(self.dual_b, self.dual_r, lo, hi) - RC_MARGIN * (1.0 + abs(self.best))

    def leaf(self, modes: np.ndarray) -> None:
        """Evaluate one full mode assignment (an incumbent candidate)."""
        st, val, x, _ = self.solve_node(modes, np.zeros(self.bcols.size, bool), cutoff=True)
        if st == "optimal" and val < self.best:
            self.accept(x, modes)

    def accept(self, x: np.ndarray, modes: np.ndarray) -> None:
        x = np.array(x, float)
        x[self.fixed_cols] = self.fixed_vals
        for i, c in enumerate(self.fcols):
            x[c] = 0.0
            x[c[modes[i]]] = 1.0
        self.set_incumbent(x)

    def search(self) -> Solution:
        n = len(self.free)
        stack = [[np.full(n, -1), np.zeros(self.bcols.size, bool), -np.inf, None, None]]
        last = None  # the basis the LP holds now (that of the last optimal node)
        opt = self.opt
        while stack:
            if (self.deadline is not None and time.perf_counter() > self.deadline) or \
                    (opt.node_limit is not None and self.nodes >= opt.node_limit):
                return self.finish("limit", bound=min(e[2] for e in stack))
            assign, off, bound, parent, branch = stack.pop()
            if bound >= self.cut:
                continue
            bounds = self.node_bounds(assign, off)
            if opt.propagate:
                ok, plo, phi = self.bb._prop.run(*bounds, cutoff=self.cut if np.isfinite(self.best)
                                                  else None, rounds=opt.propagate)
                if not ok:
                    self.propagated += 1
                    continue
                bounds = (plo, phi)
                off = off | (phi[self.bcols] < 0.5)
            if self.n_duals and np.isfinite(self.best) and self.dual_bound(*bounds) >= self.cut:
                self.dual_pruned += 1
                continue
            if opt.probe_after is not None and self.nodes == opt.probe_after and not self.probe_passes:
                for _ in range(PROBE_PASSES):
                    if not self.probe():
                        break
                stack.append([assign, off, bound, None, None])  # bounds again, with the new fixings
                continue
            if self.probed and np.any(self.ub0[self.bcols_of(assign)] < 0.5):
                continue  # a mode probing proved worse than the incumbent
            self.nodes += 1
            root = self.nodes == 1
            if root and opt.root_basis:
                self.root_start()  # the previous search's root: a near basis
            if opt.parent_basis and parent is not None and parent is not last:
                self.bb._lp.use_basis(parent)  # the parent's optimum is a few pivots from the child's
            st, val, x, rc = self.solve_node(assign, off, bounds=bounds)
            last = None
            if branch is not None:  # the bound gain of this branching, per unit moved, for the pseudocosts
                g, j, pval, dist = branch
                gain = (val if st == "optimal" else self.best if np.isfinite(self.best) else pval) - pval
                self.bb.pc_sum[g, j] += max(gain, 0.0) / max(dist, 1e-6)
                self.bb.pc_cnt[g, j] += 1
            if root and st == "optimal":
                self.bb.root_basis = self.bb._lp.model_basis()
                self.root_iterations = self.bb._lp.last_iterations
            if st in ("infeasible", "cut"):
                continue
            if st != "optimal":
                return self.finish("error", f"node LP: {st}")
            if val >= self.cut:
                continue
            free = np.flatnonzero(assign < 0)
            if free.size == 0:  # a leaf: every group fixed, the LP is exact
                self.accept(x, assign)
                continue
            if opt.parent_basis:
                last = self.bb._lp.keep()  # this node's basis, for its children
            xb = x[self.bcols]
            if opt.reduced_cost_fixing and np.isfinite(self.best):
                gap = self.best - val + RC_MARGIN * (1.0 + abs(self.best))
                off = off | ((rc[self.bcols] > gap) & (xb < INTEGRAL_TOL))
            # per free group: the LP's binaries, the modes still allowed
            step = self.group_step(assign, off, xb)
            if step is not None and opt.strong and step[2] >= 0:
                known, off = self.strong_branch(step[0], off, xb, val, last)
                if known:  # the pseudocosts (and exclusions) of strong branching decide the pick
                    step = self.group_step(assign, off, xb)
            if step is None:  # a group without an allowed mode
                continue
            assign, rounded, pick, best_frac, worst = step
            if pick < 0:  # every free group down to one mode: one child, the leaf
                stack.append([assign, off, val, last, None])
                continue
            if worst <= INTEGRAL_TOL or best_frac < 0:
                self.leaf(rounded)  # the LP point is integral: its modes' exact LP as an incumbent
                if val >= self.cut:
                    continue
            s0, e0 = self.offsets[pick], self.offsets[pick + 1]
            pick_vals = np.where(off[s0:e0] | (self.ub0[s0:e0] < 0.5), -1.0, xb[s0:e0])
            order = [int(j) for j in np.argsort(-pick_vals, kind="stable") if pick_vals[j] > -0.5]
            if self.pref is not None and self.pref[pick] in order:
                order.remove(self.pref[pick])
                order.insert(0, int(self.pref[pick]))
            g = self.free[pick]
            for j in reversed(order):  # the first child is explored first
                child = assign.copy()
                child[pick] = j
                stack.append([child, off, val, last, (g, j, val, 1.0 - pick_vals[j])])
        return self.finish("done")

    def group_step(self, assign: np.ndarray, off: np.ndarray, xb: np.ndarray):
        """From a node LP's binaries ``xb``: groups left with one allowed mode assigned, the rounded
        modes, the group to branch on (``-1``: none) and its score, the largest fractionality; ``None``
        when some free group has no allowed mode."""
        bb = self.bb
        v = np.where(off | (self.ub0 < 0.5), -1.0, xb)
        ok, assign, rounded, pick, score, worst = _branch_step(
            v, self.offsets, self.loc, assign, self.free_arr, bb.pc_sum, bb.pc_cnt,
            BRANCHING[self.opt.branching], INTEGRAL_TOL)
        return (assign, rounded, pick, score, worst) if ok else None

    def strong_branch(self, assign: np.ndarray, off: np.ndarray, xb: np.ndarray, val: float, basis):
        """Pseudocosts for groups without history: each allowed mode of up to ``strong`` of the most
        fractional such groups fixed alone at this node, its LP solved from the node's basis with at
        most ``strong_iterations`` iterations; the bound gain per unit moved is recorded, and a mode whose
        LP is infeasible or reaches the cutoff is off for this subtree. ``(any recorded, off)``."""
        bb, opt, lp = self.bb, self.opt, self.bb._lp
        v = np.where(off | (self.ub0 < 0.5), -1.0, xb)
        allowed = v > -0.5
        g = self.free_arr[self.gid]
        unknown = allowed & (bb.pc_cnt[g, self.loc] == 0) & (assign[self.gid] < 0)
        frac = 1.0 - np.maximum.reduceat(v, self.offsets[:-1])
        cand = np.flatnonzero((np.add.reduceat(unknown, self.offsets[:-1]) > 0) & (frac > INTEGRAL_TOL))
        if cand.size == 0:
            return False, off
        off = off.copy()
        for i in cand[np.argsort(-frac[cand], kind="stable")][:opt.strong]:
            for e in range(self.offsets[i], self.offsets[i + 1]):
                if not allowed[e]:
                    continue
                child = assign.copy()
                child[i] = self.loc[e]
                if basis is not None:
                    lp.use_basis(basis)
                lp.iteration_limit(opt.strong_iterations)
                st, cval, _, _ = self.solve_node(child, off)
                lp.iteration_limit(None)
                if st in ("infeasible", "cut"):
                    off[e] = True
                    cval = self.best if np.isfinite(self.best) else val
                elif st != "optimal":
                    continue
                bb.pc_sum[self.free[i], self.loc[e]] += max(cval - val, 0.0) / max(1.0 - v[e], 1e-6)
                bb.pc_cnt[self.free[i], self.loc[e]] += 1
        if basis is not None:
            lp.use_basis(basis)
        return True, off

    def root_start(self) -> None:
        """Start the next LP from the previous search's root basis (statuses of the model's columns and rows)."""
        if self.bb.root_basis is not None:
            self.bb._lp.use_model_basis(*self.bb.root_basis)

    def bcols_of(self, assign: np.ndarray) -> np.ndarray:
        """Positions in ``bcols`` of the assigned modes' binaries."""
        i = np.flatnonzero(assign >= 0)
        return self.offsets[i] + assign[i]

    def probe(self) -> bool:
        """Root probing: each mode ``j`` of a free group that is not the incumbent's, fixed alone at the
        root (the other groups free, the modes probed off before excluded); if that LP is infeasible or
        reaches the cutoff, no improving point has mode ``j``: it is off for the rest of the search.
        Returns whether some mode went off."""
        self.probe_passes += 1
        if not np.isfinite(self.best):
            return False
        n = len(self.free)
        none = np.zeros(self.bcols.size, bool)
        found = False
        for i in range(n):
            s, e = self.offsets[i], self.offsets[i + 1]
            for j in range(e - s):
                if self.ub0[s + j] < 0.5 or (self.pref is not None and j == self.pref[i]):
                    continue
                if np.count_nonzero(self.ub0[s:e] > 0.5) < 2:
                    break
                if self.deadline is not None and time.perf_counter() > self.deadline:
                    return False
                assign = np.full(n, -1)
                assign[i] = j
                self.root_start()
                self.bb._lp.iteration_limit(self.opt.probe_iterations)
                st, val, _, _ = self.solve_node(assign, none)
                self.bb._lp.iteration_limit(None)
                if st in ("infeasible", "cut") or (st == "optimal" and val >= self.cut):
                    self.ub0[s + j] = 0.0
                    self.probed += 1
                    found = True
        return found

    def finish(self, how: str, message: str = "", bound: float = -np.inf) -> Solution:
        t = time.perf_counter() - self.t0
        info = {"iterations": self.bb._lp.iterations - self.it0, "lps": self.lps,
                "free_groups": len(getattr(self, "free", [])), "dual_pruned": self.dual_pruned,
                "root_iterations": self.root_iterations,
                "propagated": self.propagated, "probed": self.probed}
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


@njit(cache=True)
def _kept_dual_bound(b, R, lo, hi):
    """``max_i b_i + sum_k min(R_ik lo_k, R_ik hi_k)`` (a zero ``R_ik`` adds 0, an unfilled row ``b_i = -inf``)."""
    best = -np.inf
    for i in range(b.size):
        if not b[i] > -np.inf:
            continue
        s = b[i]
        for k in range(lo.size):
            r = R[i, k]
            if r > 0.0:
                s += r * lo[k]
            elif r < 0.0:
                s += r * hi[k]
        if s > best:
            best = s
    return best


@njit(cache=True)
def _node_bounds(base_lo, base_hi, bcols, gid, loc, ub0, assign, off):
    """The search's base bounds with the free groups' binaries set by the node: 1 / 0 in an assigned group,
    ``[0, 0]`` for a mode off in the subtree, ``[0, ub0]`` otherwise."""
    lo, hi = base_lo.copy(), base_hi.copy()
    for k in range(bcols.size):
        mode = assign[gid[k]]
        if mode >= 0:
            v = 1.0 if loc[k] == mode else 0.0
            lo[bcols[k]] = hi[bcols[k]] = v
        else:
            lo[bcols[k]] = 0.0
            hi[bcols[k]] = 0.0 if off[k] else ub0[k]
    return lo, hi


@njit(cache=True)
def _keep_duals(b, R, i, value, rc, x):
    """Ring slot ``i`` of the kept duals: the reduced costs ``r`` (below ``ZERO_RC`` as 0) and the constant
    ``value - r'x`` of the Lagrangian ``value + r'(z - x)``."""
    c = value
    for k in range(rc.size):
        r = rc[k] if abs(rc[k]) > ZERO_RC else 0.0
        R[i, k] = r
        c -= r * x[k]
    b[i] = c


#: the branching rules as :func:`_branch_step` codes
BRANCHING = {"pseudocost": 0, "fractional": 1, "order": 2}


@njit(cache=True)
def _branch_step(v, offsets, loc, assign, free_arr, pc_sum, pc_cnt, rule, tol):
    """:meth:`_Search.group_step` over the free groups' binaries ``v`` (``-1``: a mode not allowed):
    ``(ok, assign, rounded, pick, score, worst)``. Per group the largest ``v`` (its fractionality ``1 -
    max v``) and the first allowed mode reaching it (the rounded mode); a free group with one allowed mode
    is assigned it; the pick is the free group with two or more allowed modes of the largest score: the
    earliest (``order``), the fractionality (``fractional``) or, for ``pseudocost``, the product of the two
    smallest estimated gains ``max(pc_j (1 - v_j), 1e-9)`` of its modes (``mean`` for a mode without
    history, the mean pseudocost of those with one, 1 without any; -1 for a group within ``tol`` of integral).
    ``ok`` is false when a free group has no mode."""
    total, known = 0.0, 0
    for g in range(pc_cnt.shape[0]):
        for j in range(pc_cnt.shape[1]):
            if pc_cnt[g, j] > 0:
                total += pc_sum[g, j] / pc_cnt[g, j]
                known += 1
    mean = total / known if known else 1.0
    ng = offsets.size - 1
    rounded = assign.copy()
    out = assign.copy()
    worst = 0.0
    pick, best = -1, -np.inf
    for g in range(ng):
        s, e = offsets[g], offsets[g + 1]
        vmax, first, count = -np.inf, -1, 0
        for i in range(s, e):
            if v[i] > vmax:
                vmax = v[i]
        for i in range(s, e):
            if v[i] > -0.5:
                count += 1
                if first < 0 and v[i] == vmax:
                    first = i
        if assign[g] >= 0:
            continue
        if count == 0:
            return False, out, rounded, -1, -np.inf, 0.0
        if first >= 0:
            rounded[g] = loc[first]
        frac = 1.0 - vmax
        if frac > worst:
            worst = frac
        if count == 1:
            out[g] = rounded[g]
            continue
        if rule == 2:
            if pick < 0:
                pick, best = g, frac
            continue
        if rule == 1:
            score = frac
        elif frac > tol:
            m1, m2, at = np.inf, np.inf, -1
            for i in range(s, e):
                if v[i] <= -0.5:
                    continue
                c = pc_cnt[free_arr[g], loc[i]]
                pc = pc_sum[free_arr[g], loc[i]] / c if c > 0 else mean
                est = max(pc * (1.0 - v[i]), 1e-9)
                if est < m1:
                    m1, at = est, i
            for i in range(s, e):
                if v[i] <= -0.5 or i == at:
                    continue
                c = pc_cnt[free_arr[g], loc[i]]
                pc = pc_sum[free_arr[g], loc[i]] / c if c > 0 else mean
                est = max(pc * (1.0 - v[i]), 1e-9)
                if est < m2:
                    m2 = est
            score = m1 * m2 if np.isfinite(m2) else m1
        else:
            score = -1.0
        if score > best:
            pick, best = g, score
    return True, out, rounded, pick, best, worst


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
    without the rows that hold on the whole box) and solved with changed column bounds; points and reduced
    costs come back in model columns (0 for a dropped column). HiGHS solves the root (from the previous
    root's basis) and whatever the dense dual simplex (``dense``) reports it cannot settle; the dense
    kernel solves the other nodes from the basis it holds or is given (:meth:`use_basis`). On the HiGHS
    path, after an infeasible or cut-off LP the last optimal basis is restored (HiGHS keeps a basis of the
    aborted solve)."""

    def __init__(self, model, threads: int = 1):
        from mmps.solvers.highs import new_highs

        self.a = model
        self.h = new_highs(SolveOptions(threads=threads))
        for key, value in LP_OPTIONS.items():
            self.h.setOptionValue(key, value)
        self.row_of = np.repeat(np.arange(model.num_rows), np.diff(model.indptr)).astype(np.int32)
        self.basis, self.last_ok, self.bound = None, True, np.inf
        self.iterations = self.last_iterations = 0
        self.limit = 2**31 - 1
        self.dense = None  # the DenseDualLp of the loaded LP, when the dense kernel solves its nodes
        self.fallbacks = 0  # node LPs the dense kernel handed to HiGHS
        self.highs_runs = 0  # node LPs HiGHS solved
        self.pool: list = []  # the dense kernel's snapshot buffers, kept from one search to the next

    def load(self, lo: np.ndarray, hi: np.ndarray, reduce: bool = True, holds: np.ndarray | None = None,
             dense: bool = False) -> None:
        """Load the LP of the model at column bounds ``[lo, hi]`` (the search's base: node bounds stay
        inside it, so a row that holds on this box holds at every node); ``holds``: rows known to hold on a
        box that contains ``[lo, hi]`` (:func:`redundant_rows`), computed here when not given."""
        a = self.a
        if reduce:
            fixed = lo == hi
            if fixed.all():
                fixed[0] = False  # an LP of one (fixed) column: HiGHS decides the rows' feasibility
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
        self.cols, self.rows, self.xf = cols, rows, xf
        self.offset = float(a.offset) + float(np.asarray(a.cost, float) @ xf)
        self.lo, self.hi = lo[cols].copy(), hi[cols].copy()  # the bounds the LP holds
        self.basis, self.last_ok = None, True
        self.loaded = (cost, row_lo, row_hi, start, index, value)
        self.h_lo = None  # HiGHS holds this LP only once it is asked to solve one (:meth:`_highs`)
        self.dense = None
        if dense:
            from scipy.sparse import csr_matrix

            csc = csr_matrix((value, index, start), shape=(rows.size, cols.size)).tocsc()
            csc.sort_indices()
            tols = LP_OPTIONS["primal_feasibility_tolerance"], LP_OPTIONS["dual_feasibility_tolerance"]
            self.dense = ds.DenseDualLp(csc.indptr, csc.indices, csc.data, cost, self.lo, self.hi, row_lo, row_hi,
                                        *tols, pool=self.pool)
        else:
            self._highs()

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

    def set_bounds(self, lo: np.ndarray, hi: np.ndarray) -> None:
        """Set the loaded columns' bounds to those of ``[lo, hi]`` (model columns)."""
        self.lo, self.hi = lo[self.cols], hi[self.cols]

    def _sync_highs(self) -> None:
        """Pass HiGHS the bounds that differ from those it holds."""
        self._highs()
        moved = np.flatnonzero((self.lo != self.h_lo) | (self.hi != self.h_hi))
        if moved.size:
            self.h.changeColsBounds(moved.size, moved.astype(np.int32), self.lo[moved], self.hi[moved])
            self.h_lo[moved], self.h_hi[moved] = self.lo[moved], self.hi[moved]

    def cutoff(self, value: float) -> None:
        """Stop the dual simplex once the objective passes ``value`` (the LP is then worth no more)."""
        if value != self.bound:
            self.h.setOptionValue("objective_bound", float(value))
            self.bound = value

    def keep(self):
        """The basis of the last (optimal) solve, to start a later solve from (:meth:`use_basis`)."""
        return self.dense.snapshot() if self.dense is not None and self.dense.ready else self.basis

    def use_basis(self, basis) -> None:
        """Start the next solve from ``basis`` (from :meth:`keep`)."""
        if self.dense is not None and not hasattr(basis, "col_status"):
            self.dense.restore(basis)
        else:
            self.h.setBasis(basis)
        self.last_ok = True

    def model_basis(self) -> tuple[np.ndarray, np.ndarray]:
        """The last optimal basis as statuses of the model's columns and rows (a dropped column
        nonbasic at its value, a dropped row's slack basic): a start for an LP with other drops."""
        import highspy

        S = highspy.HighsBasisStatus
        cs = np.full(self.a.num_cols, int(S.kLower), np.int8)
        rs = np.full(self.a.num_rows, int(S.kBasic), np.int8)
        if self.dense is not None and self.dense.ready:
            status = ds.HIGHS_STATUS[self.dense.status]
            n = self.cols.size
            cs[self.cols], rs[self.rows] = status[:n], status[n:]
        else:
            cs[self.cols] = [v.value for v in self.basis.col_status]
            rs[self.rows] = [v.value for v in self.basis.row_status]
        return cs, rs

    def use_model_basis(self, cs: np.ndarray, rs: np.ndarray) -> None:
        """Start the next solve from statuses of the model's columns and rows, restricted to this LP's: the
        dense kernel's when they make a basis of this LP (as many basic as rows, nonsingular) and it holds
        none yet, else HiGHS's (an alien basis: HiGHS completes or trims it to a basis of this LP)."""
        import highspy

        k = self.dense
        if k is not None:
            if k.ready:
                return  # the basis of this search's first LP is nearer than the last search's root
            if k.load_basis(ds.status_from_codes(np.concatenate([cs[self.cols], rs[self.rows]]))):
                return

        S = highspy.HighsBasisStatus
        table = [S(v) for v in range(int(max(cs.max(), rs.max())) + 1)]
        b = highspy.HighsBasis()
        b.col_status = [table[v] for v in cs[self.cols].tolist()]
        b.row_status = [table[v] for v in rs[self.rows].tolist()]
        b.alien, b.valid = True, True
        self._highs().setBasis(b)
        self.last_ok = True

    def iteration_limit(self, limit: int | None) -> None:
        value = int(limit) if limit is not None else 2**31 - 1
        if value != self.limit:
            self.h.setOptionValue("simplex_iteration_limit", value)
            self.limit = value

    def solve(self, retry: bool = True):
        """``(status, value, x, reduced costs)``: ``optimal`` (the value a lower bound on the LP exact to the
        tolerances), ``infeasible``, ``cut`` (the LP is worth at least the cutoff), ``limit`` (the iteration
        limit), or HiGHS's status text."""
        k = self.dense
        if k is not None and k.ready:
            k.set_column_bounds(self.lo, self.hi)
            cap = min(self.limit, DENSE_ITERATIONS)
            code, it, bound = k.solve(self.bound - self.offset, cap)
            self.iterations += it
            self.last_iterations = it
            if code == ds.OPTIMAL and np.isfinite(bound):
                x, rc = self.xf.copy(), np.zeros(self.xf.size)
                n = self.cols.size
                x[self.cols], rc[self.cols] = k.x[:n], k.d[:n]
                return "optimal", bound + self.offset, x, rc
            if code == ds.CUT:
                return "cut", np.inf, None, None
            if code == ds.INFEASIBLE and bound > INFEASIBLE_SLOPE:
                return "infeasible", np.inf, None, None
            if code == ds.LIMIT and self.limit <= DENSE_ITERATIONS:
                return "limit", np.nan, None, None
            self.fallbacks += 1
        return self._solve_highs(retry)

    def _solve_highs(self, retry: bool):
        import highspy

        h = self.h
        self.highs_runs += 1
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
            if self.dense is not None:
                self._dense_from_highs()
            return "optimal", float(info.objective_function_value), x, rc
        if ms == M.kInfeasible:
            return "infeasible", np.inf, None, None
        if ms == M.kObjectiveBound:
            return "cut", np.inf, None, None
        if ms == M.kIterationLimit and self.limit < 2**31 - 1:
            return "limit", np.nan, None, None
        if retry:  # numerical trouble from a warm basis: once more from scratch
            h.clearSolver()
            self.basis, self.last_ok = None, True
            return self._solve_highs(retry=False)
        return h.modelStatusToString(ms), np.nan, None, None

    def _dense_from_highs(self) -> None:
        """Hand HiGHS's optimal basis to the dense kernel (its basis is then :attr:`basis`)."""
        # the basic columns from the statuses, not getBasicVariables (HiGHS 1.16 can crash there when it
        # solved an LP without a factorization)
        self.dense.load_basis(ds.status_from_highs(self.basis.col_status, self.basis.row_status))
