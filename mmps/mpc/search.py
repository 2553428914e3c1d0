"""The incumbent stage of the fast preset: a feasible MILP point from the LP with the modes fixed,
improved by a mode-switching local search, each move one LP from the last one's basis
(:class:`mmps.solvers.fixedlp.FixedModeLp`).

The fixed-mode LP's solution is feasible for the MILP (its binaries are integral and every row
holds), so it is a valid incumbent and a full MIP start. Where its modes come from: the shifted
previous plan, else a rollout of the MMPS model from ``x(0)`` with the shifted inputs. The search
(:meth:`ModeSearch.improve`) keeps a move only if the objective drops; it never changes what the
solver then proves optimal. Measured effects of each part are in ``docs/controller.md``.
"""

from __future__ import annotations

import itertools
import time
from functools import cached_property

import numpy as np
from numba import njit

from mmps.mpc.stages import Incumbent


class ModeSearch:
    """Fixed-mode LPs and the local search over the modes of ``mpc`` (its frozen model, updated in
    place by the controller and the ``tightener``; ``u_hold`` is the input held at the first step)."""

    def __init__(self, mpc, tightener, opts: Incumbent, u_hold: np.ndarray, threads: int | None = 1):
        self.mpc, self.model, self.tightener, self.opts = mpc, mpc.model, tightener, opts
        self.u_hold, self.threads = np.asarray(u_hold, float), threads
        self.int_cols = mpc.integer_cols
        self._lp = None
        self._synced = False
        from mmps.solvers.dualsimplex import warm

        warm()  # the fixed-mode LPs' kernel compiled (or loaded from numba's cache) with the controller, not in a step
        one = np.zeros((1, 1), np.int64)
        _switch_ties(np.zeros((1, 1)), np.zeros(1), one, np.zeros((0, 0)), np.zeros(1), one, np.zeros(1, bool), 1e-7)
        _within(np.zeros(1), np.zeros(1), np.zeros(1), self.int_cols)

    def reset(self) -> None:
        """Drop the persistent LP and its basis (a new closed loop starts cold, as a new controller)."""
        self._lp, self._synced = None, False

    def new_step(self) -> None:
        """The model changed (a new step, or a re-tightening): the LP syncs before its next solve."""
        self._synced = False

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
        for mx in self._sided:
            ks = np.flatnonzero(mx.free())
            if ks.size:
                mx.set(v, ks, mx.modes.active(v[mx.z_cols[ks]]))
        return v

    def first_incumbent(self, x0, prev: np.ndarray | None) -> tuple[np.ndarray | None, float, str]:
        """The LP with the binaries fixed: the shifted plan's modes (``prev``: the previous solution),
        else a rollout's modes. Returns ``(point or None, LP seconds, where it came from)``."""
        spent = 0.0
        tries = []
        if prev is not None:
            tries.append(("shifted modes", lambda: np.round(self.mpc.shifted_start(prev, x0)[self.int_cols])))
        tries.append(("rollout modes", lambda: self.rollout_binaries(x0, prev)))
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
        best = self.model.objective(v)

        def late() -> bool:
            return deadline is not None and time.perf_counter() > deadline

        def better(x) -> bool:
            return x is not None and self.model.objective(x) < best - 1e-9 * (1 + abs(best))

        if self.opts.local_search <= 0:
            return v, spent, kept
        for _ in range(self.opts.local_search):  # 1. boundary switches, all at once (cheap, large gains)
            bins, flips = self.switched_binaries(v)
            if not flips or late():
                break
            x, t = self.solve_fixed_lp(bins)
            spent += t
            if not better(x):
                break
            v, best, kept = x, self.model.objective(x), kept + flips
        steps = self.mpc.horizon if deadline is not None else self.opts.enumerate_steps
        stages = [] if light else ([("enumerate", k) for k in range(min(steps, self.opts.enumerate_steps))]
                                   + [("moves", None)]
                                   + [("enumerate", k) for k in range(self.opts.enumerate_steps, steps)])
        for kind, k in stages:  # 2. the modes of the first step(s), 3. one or two switches, 4. later steps
            if late():
                break
            rounds = 1 if kind == "enumerate" else self.opts.local_search
            for _ in range(rounds):
                moved = False
                choices = (self.step_choices(v, k) if kind == "enumerate"
                           else self.single_switches(v, self.opts.candidates))
                for bins in choices:
                    if late():
                        break
                    x, t = self.solve_fixed_lp(bins)
                    spent += t
                    if better(x):
                        v, best, kept, moved = x, self.model.objective(x), kept + 1, True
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
        sides, options = [], []
        for side, _ in self.step_maxes(k):
            allowed = [j for j in range(side.modes.count) if self.model.ub[_mode_col(side, j)] > 0.5]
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
                    if j != cur and self.model.ub[_mode_col(side, j)] > 0.5:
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
        """The binaries of ``v`` with every max whose point ties another mode switched to that mode (the
        first such mode not fixed off; the sides freed by the tightening are left as they are). Each
        max's switch reads only its own binaries and the point ``z(k)``, so all steps go at once."""
        w = np.array(v, float)
        flips = 0
        for mx in self._choosing:  # a max of one mode never switches
            vals = mx.modes.values(w[mx.z_cols])  # (Np, P); one product may round the last bit differently
            flips += _switch_ties(vals, w, mx.binaries, mx.codes_or_none, self.model.ub, mx.allowed_col, mx.free(),
                                  tol)
        return np.round(w[self.int_cols]), flips

    @cached_property
    def _choosing(self) -> list[_Maxes]:
        """The maxes of more than one mode."""
        return [mx for mx in self._maxes if mx.modes.count > 1]

    @cached_property
    def _sided(self) -> list[_Maxes]:
        """The maxes that are a side of an MMPS constraint (whose binaries the tightening may free)."""
        return [mx for mx in self._maxes if mx.sides is not None]

    @cached_property
    def _maxes(self) -> list[_Maxes]:
        """One :class:`_Maxes` per max (plus and minus side of every dynamics and MMPS-constraint encoding)."""
        out = []
        z_cols = np.hstack([self.mpc.x_cols[:-1], self.mpc.u_cols]).astype(np.int64)  # the columns of z(k)
        for key, e0 in self.mpc.encodings[0].items():
            if not hasattr(e0, "plus"):
                continue
            sides = [c for c in (self.tightener.sides if self.tightener is not None else []) if c.encs[0] is e0]
            for side, implied in (("plus", "lower_implied"), ("minus", "upper_implied")):
                out.append(_Maxes([getattr(step[key], side) for step in self.mpc.encodings], z_cols[:, e0.z_index],
                                  sides[0] if sides else None, implied))
        return out

    def solve_fixed_lp(self, binaries) -> tuple[np.ndarray | None, float]:
        """Solve the LP with ``v[integer_cols] = binaries``; ``(solution or None, solver seconds)``."""
        binaries = np.asarray(binaries, float)
        if not _within(binaries, self.model.lb, self.model.ub, self.int_cols):
            return None, 0.0  # a mode fixed off by the tightening
        if self._lp is None:
            from mmps.solvers.fixedlp import FixedModeLp

            self._lp = FixedModeLp(self.model, self.int_cols, self.threads)
        if not self._synced:
            self._lp.sync()
            self._synced = True
        return self._lp.solve(self.int_cols, binaries)

    def rollout_binaries(self, x0, prev: np.ndarray | None = None) -> np.ndarray:
        """The binaries of the modes active along ``x(k+1) = f(x(k), u(k))`` from ``x0`` with the
        shifted previous inputs (the held default at the first step), states clipped to their box."""
        mpc = self.mpc
        nx = mpc.nx
        U = mpc.inputs_of(mpc.shifted_start(prev, x0)) if prev is not None else np.tile(self.u_hold, (mpc.horizon, 1))
        lo, hi = mpc.declared_lo, mpc.declared_hi
        U = np.clip(U, lo[nx:], hi[nx:])
        v = np.zeros(mpc.model.num_cols)
        x = np.asarray(x0, float)
        for k in range(mpc.horizon):
            z = np.concatenate([x, U[k]])
            for side, zs in self.step_maxes(k, z, choosing=False):
                set_mode(side, v, int(side.modes.active(zs)[0]))
            x = np.clip(mpc.predict(z), lo[:nx], hi[:nx])
        return v[self.int_cols]


class _Maxes:
    """One max at every step, for the vectorised moves: its modes, the columns of its point ``z_cols``
    ``(Np, n)``, binaries ``(Np, L)`` and which steps the tightening freed (the constraint ``sides`` whose
    ``implied`` flag drops this max's rows)."""

    def __init__(self, encs, z_cols: np.ndarray, sides, implied: str):
        e0 = encs[0]
        self.modes, self.z_cols, self.sides, self.implied = e0.modes, z_cols, sides, implied
        self.codes = getattr(e0, "codes", None)
        self.codes_or_none = np.zeros((0, 0)) if self.codes is None else np.asarray(self.codes, float)  # for kernels
        self.binaries = np.array([e.d for e in encs], np.int64).reshape(len(encs), -1)
        P = self.modes.count
        self.allowed_col = (self.binaries if self.codes is None else  # the columns of _mode_col, per mode
                            np.broadcast_to(self.binaries[:, :1] if self.binaries.shape[1] else
                                            np.zeros((len(encs), 1), np.int64), (len(encs), P)))

    def free(self) -> np.ndarray:
        """Per step, whether this max's binaries select nothing (its only rows dropped)."""
        if self.sides is None:
            return np.zeros(self.binaries.shape[0], bool)
        return getattr(self.sides, self.implied)

    def active(self, v: np.ndarray) -> np.ndarray:
        """The mode of each step in ``v`` (as the encodings' ``active``)."""
        b = v[self.binaries]
        if self.codes is None:
            return np.argmax(b, axis=1)
        return (np.round(b).astype(np.int64) << np.arange(b.shape[1])).sum(axis=1)

    def set(self, v: np.ndarray, steps: np.ndarray, modes: np.ndarray) -> None:
        """Write mode ``modes[i]`` of step ``steps[i]`` into ``v`` (:func:`set_mode` for each)."""
        if self.codes is None:
            v[self.binaries[steps]] = 0.0
            v[self.binaries[steps, modes]] = 1.0
        else:
            v[self.binaries[steps]] = self.codes[modes]


@njit(cache=True)
def _within(values, lb, ub, cols):
    """Whether ``lb[cols] - 0.5 <= values <= ub[cols] + 0.5`` (binaries within their bounds)."""
    for t in range(cols.shape[0]):  # noqa: SIM110 (numba compiles the loop, not all() of a generator)
        if values[t] < lb[cols[t]] - 0.5 or values[t] > ub[cols[t]] + 0.5:
            return False
    return True


@njit(cache=True)
def _switch_ties(vals, w, binaries, codes, ub, allowed_col, free, tol):
    """:meth:`ModeSearch.switched_binaries` for one max: at every step not ``free`` whose point ties the
    active mode with others (``vals >= max - tol (1 + |max|)``), the first such mode whose column
    ``allowed_col`` is not fixed off is written into ``w`` (one-hot ``binaries``, or the bits of
    ``codes``, an empty ``codes`` meaning one-hot); returns the number of switches."""
    Np, P = vals.shape
    flips = 0
    for k in range(Np):
        if free[k]:
            continue
        top = vals[k, 0]
        for i in range(1, P):
            top = max(top, vals[k, i])
        if codes.shape[0] == 0:  # the active mode: argmax of the binaries (one-hot), else the code's value
            cur = 0
            for i in range(1, binaries.shape[1]):
                if w[binaries[k, i]] > w[binaries[k, cur]]:
                    cur = i
        else:
            cur = 0
            for bit in range(binaries.shape[1]):
                cur += int(np.round(w[binaries[k, bit]])) << bit
        for i in range(P):
            if i != cur and vals[k, i] >= top - tol * (1 + abs(top)) and ub[allowed_col[k, i]] > 0.5:
                if codes.shape[0] == 0:
                    w[binaries[k]] = 0.0
                    w[binaries[k, i]] = 1.0
                else:
                    w[binaries[k]] = codes[i]
                flips += 1
                break
    return flips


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
