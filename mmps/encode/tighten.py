"""Per-step reachable boxes of the predicted states, and the big-M values and mode fixings they give.

**Propagation.** From the measured state ``x(0) = x0`` (a point) and the input boxes ``U_k``, the box of
``x(k+1)`` is the range of ``f_s`` over ``Z_k = X_k x U_k``, intersected with the declared state box
(the MPC constrains ``x(k+1)`` to it anyway). ``U_k`` is the declared input box, within ``u(-1) -/+ (k + 1)
du_max`` when the MPC bounds the input rate and knows ``u(-1)`` (:meth:`mmps.encode.mpc.MpcModel.input_boxes`).
The range of ``f = max_i p_i - max_j m_j`` over a box
is bounded by interval arithmetic in two ways, both valid, and the intersection is used:

- independent: ``[max_i lb(p_i) - max_j ub(m_j),  max_i ub(p_i) - max_j lb(m_j)]``;
- pairwise: ``f <= max_i (p_i - m_j)`` for every ``j`` and ``f >= min_j (p_i - m_j)`` for every
  ``i``, so ``ub(f) <= min_j max_i ub(p_i - m_j)``, ``lb(f) >= max_i min_j lb(p_i - m_j)``; the affine
  differences cancel shared terms (a fitted model's ``+ x_s`` in every ``+`` mode), which the
  independent bound counts twice.

``method="lp"`` replaces both by the exact range over the box: ``max_z f = max_i max_z min_j (p_i -
m_j)`` and ``min_z f = min_j min_z max_i (p_i - m_j)``, ``P+ + P-`` small LPs per state and step.

**Big-M from a box.** For ``y = max_k phi_k(z)`` the row ``y <= phi_i(z) + M_i (1 - d_i)`` needs
``M_i >= max_z (y - phi_i) = max_z max_k (phi_k - phi_i)``; the pairwise value
``M_i = max_k ub(phi_k - phi_i)`` is valid and never larger than the paper's
``ub(max_k phi_k) - lb(phi_i)`` (DESIGN section 2).

**Implied constraint sides.** An MMPS constraint ``lo <= y+ - y- <= hi`` with ``y+ = max(P+)``,
``y- = max(P-)`` needs ``y+ <= max(P+)`` and ``y- >= max(P-)`` only for its lower side, and
``y+ >= max(P+)``, ``y- <= max(P-)`` only for its upper side. Where the range of ``g`` over the
step's box already satisfies a side (``lb(g) >= lo``, or ``ub(g) <= hi``), the rows only that side
needs are dropped for the step (bound set to infinity): the relaxed rows still give
``g(z) <= y+ - y- <= hi`` (or ``>= lo``), and the other side holds for every ``z`` in the box, so
the feasible set in ``(x, u)`` is unchanged. With the lower side implied, the binaries of ``P+``
then select nothing and the solver's presolve removes them: fewer binaries, same optimum.

**Mode fixing.** If ``lb(phi_k - phi_i) > 0`` over the box for some ``k``, mode ``i`` is never the
maximum there and ``d_i = 0`` cuts off no feasible point (``d_i = 1`` would force ``y <= phi_i <
phi_k <= y``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from mmps.encode import boxjit
from mmps.errors import EncodeError
from mmps.expr import Kripfganz, ModeSet
from mmps.expr.affine import box_range

#: a mode is fixed off only when another one beats it by more than this over the whole box
DOMINANCE_TOL = 1e-9


def pairwise(modes: ModeSet) -> tuple[np.ndarray, np.ndarray]:
    """``D[i, k] = phi_k - phi_i`` as ``(A (P, P, n), b (P, P))``."""
    return modes.A[None, :, :] - modes.A[:, None, :], modes.b[None, :] - modes.b[:, None]


def big_m_pairwise(modes: ModeSet, lo, hi) -> np.ndarray:
    """``M_i = max_k ub(phi_k - phi_i)`` over the box (``>= 0``; see the module docstring)."""
    A, b = pairwise(modes)
    _, ub = box_range(A, b, lo, hi)
    return np.maximum(ub.max(axis=-1), 0.0)


def dominated_modes(modes: ModeSet, lo, hi, tol: float = DOMINANCE_TOL) -> np.ndarray:
    """Boolean mask of the modes that are never the maximum over the box (never all of them)."""
    A, b = pairwise(modes)
    lb, _ = box_range(A, b, lo, hi)
    out = (lb > tol).any(axis=-1)
    if out.all():  # cannot happen for exact arithmetic; keep every mode rather than none
        out[:] = False
    return out


def function_range(f: Kripfganz, lo, hi, method: str = "interval"):
    """A valid enclosure ``[lb, ub]`` of ``f`` over the box (exact with ``method="lp"``): the
    intersection of the independent bound ``[max_i lb(p_i) - max_j ub(m_j), max_i ub(p_i) -
    max_j lb(m_j)]`` and the pairwise one (module docstring). ``lo``/``hi`` of shape ``(K, n)``
    (interval method only) give arrays of the ``K`` boxes' enclosures."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    if method == "lp":
        return _lp_range(f, lo, hi)
    if method != "interval":
        raise EncodeError(f"unknown bound method {method!r}; expected 'interval' or 'lp'")
    plb, pub = box_range(f.plus.A, f.plus.b, lo, hi)
    mlb, mub = box_range(f.minus.A, f.minus.b, lo, hi)
    A = f.plus.A[:, None, :] - f.minus.A[None, :, :]
    dlb, dub = box_range(A, f.plus.b[:, None] - f.minus.b[None, :], lo, hi)  # (..., P, Q)
    lb = np.maximum(plb.max(-1) - mub.max(-1), dlb.min(-1).max(-1))
    ub = np.minimum(pub.max(-1) - mlb.max(-1), dub.max(-2).min(-1))
    return (float(lb), float(ub)) if lo.ndim == 1 else (lb, ub)


def _lp_range(f: Kripfganz, lo: np.ndarray, hi: np.ndarray) -> tuple[float, float]:
    """Exact range by LPs: ``max_i max_z min_j D_ij`` and ``min_j min_z max_i D_ij``, ``D = p_i - m_j``."""
    from scipy.optimize import linprog

    n = lo.size
    bounds = list(zip(lo, hi, strict=True)) + [(None, None)]
    c = np.zeros(n + 1)
    c[-1] = -1.0
    best_hi = -np.inf
    for i in range(f.plus.count):  # max t s.t. t <= p_i - m_j  <=>  (a_mj - a_pi) z + t <= b_pi - b_mj
        A_ub = np.hstack([f.minus.A - f.plus.A[i], np.ones((f.minus.count, 1))])
        res = linprog(c, A_ub=A_ub, b_ub=f.plus.b[i] - f.minus.b, bounds=bounds, method="highs")
        best_hi = max(best_hi, -res.fun if res.status == 0 else np.inf)
    best_lo = np.inf
    c[-1] = 1.0
    for j in range(f.minus.count):  # min t s.t. t >= p_i - m_j  <=>  (a_pi - a_mj) z - t <= b_mj - b_pi
        A_ub = np.hstack([f.plus.A - f.minus.A[j], -np.ones((f.plus.count, 1))])
        res = linprog(c, A_ub=A_ub, b_ub=f.minus.b[j] - f.plus.b, bounds=bounds, method="highs")
        best_lo = min(best_lo, res.fun if res.status == 0 else -np.inf)
    lb0, ub0 = function_range(f, lo, hi)  # LP tolerance: never report outside the interval enclosure
    return max(best_lo - 1e-9 * (1 + abs(best_lo)), lb0), min(best_hi + 1e-9 * (1 + abs(best_hi)), ub0)


def reachable_boxes(functions: Sequence[Kripfganz], index: Sequence[np.ndarray], x0, u_lo, u_hi, x_lo, x_hi,
                    horizon: int, method: str = "interval") -> tuple[np.ndarray, np.ndarray]:
    """Boxes ``[X_lo[k], X_hi[k]]`` containing every ``x(k)``, ``k = 0..Np``, reachable from ``x0`` with
    inputs in ``[u_lo, u_hi]`` and states kept in ``[x_lo, x_hi]``.

    ``functions[s]`` is the model of state ``s`` over the variables ``z[index[s]]``, ``z = (x, u)``.
    Where the reachable set leaves the declared box entirely (the MPC is then infeasible), the box of
    that step and all later ones is the declared box.
    """
    return Propagator(functions, index, len(np.asarray(x0).reshape(-1)) + len(np.asarray(u_lo).reshape(-1)),
                      method).boxes(x0, u_lo, u_hi, x_lo, x_hi, horizon)


def per_step(u, horizon: int) -> np.ndarray:
    """An input bound, one for all steps ``(nu,)`` or one per step, as ``(horizon, nu)`` (contiguous)."""
    u = np.asarray(u, float)
    return np.ascontiguousarray(np.broadcast_to(u, (horizon, u.shape[-1])))


class Propagator:
    """:func:`reachable_boxes` with the rows of every state's :func:`function_range` (its modes ``p_i``,
    ``m_j`` and differences ``p_i - m_j``, over the function's own variables) in one row table, so one
    step of the interval propagation is one compiled call (:mod:`mmps.encode.boxjit`) giving the same
    floats as ``function_range`` state by state."""

    def __init__(self, functions: Sequence[Kripfganz], index: Sequence[np.ndarray], n: int, method: str = "interval"):
        if method not in ("interval", "lp"):
            raise EncodeError(f"unknown bound method {method!r}; expected 'interval' or 'lp'")
        self.functions, self.index, self.method = list(functions), [np.asarray(i) for i in index], method
        blocks, F = [], []
        for f, idx in zip(self.functions, self.index, strict=True):
            P, Q, at = f.plus.count, f.minus.count, sum(len(r[0]) for r in blocks)
            F.append((at, P, at + P, Q, at + P + Q))
            dA = (f.plus.A[:, None, :] - f.minus.A[None, :, :]).reshape(P * Q, -1)  # as function_range
            db = (f.plus.b[:, None] - f.minus.b[None, :]).ravel()
            blocks.append((np.concatenate([f.plus.A, f.minus.A, dA]), np.concatenate([f.plus.b, f.minus.b, db]), idx))
        self.table = boxjit.row_table(blocks)
        self.F = np.array(F, np.int64)

    def ranges(self, zlo: np.ndarray, zhi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Enclosures of every ``f_s`` over the box ``[zlo, zhi]`` (full ``z``), shape ``(nx,)`` each."""
        zlo, zhi = np.asarray(zlo, float), np.asarray(zhi, float)
        if self.method == "lp":
            out = [function_range(f, zlo[idx], zhi[idx], "lp") for f, idx in zip(self.functions, self.index,
                                                                                 strict=True)]
            return np.array([o[0] for o in out]), np.array([o[1] for o in out])
        R = self.table[0].shape[0]
        lb, ub = np.empty(R), np.empty(R)
        boxjit.row_ranges(*self.table, zlo, zhi, lb, ub)
        out = np.empty(len(self.functions)), np.empty(len(self.functions))
        boxjit.function_ranges(self.F, lb, ub, *out)
        return out

    def boxes(self, x0, u_lo, u_hi, x_lo, x_hi, horizon: int, offset=None,
              warm: tuple[np.ndarray, np.ndarray, int] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``u_lo``/``u_hi``: the input box, one for all steps ``(nu,)`` or one per step ``(Np, nu)``;
        ``x_lo``/``x_hi``: the state box, one for all steps ``(nx,)`` or one per step ``(Np + 1, nx)``;
        ``offset``: ``d`` in ``x(k+1) = f(z(k)) + d``, one for all steps ``(nx,)`` or one per step
        ``(horizon, nx)`` (``d(k)``: the boxes shift by it, exact as ``f``'s ranges are); ``warm = (Xlo,
        Xhi, j)``: boxes of the same ``x0``, inputs and offset whose steps ``< j`` these bounds keep, so
        propagation starts at step ``j``. Sets ``broken``: the first step set to the declared box (the
        reachable set left it; ``horizon + 1``: none)."""
        x0 = np.asarray(x0, float).reshape(-1)
        nx = x0.size
        x_lo = np.ascontiguousarray(np.broadcast_to(np.asarray(x_lo, float), (horizon + 1, nx)))
        x_hi = np.ascontiguousarray(np.broadcast_to(np.asarray(x_hi, float), (horizon + 1, nx)))
        Xlo, Xhi = np.empty((horizon + 1, nx)), np.empty((horizon + 1, nx))
        first = 0
        if warm is not None:
            first = max(warm[2] - 1, 0)
            Xlo[: first + 1], Xhi[: first + 1] = warm[0][: first + 1], warm[1][: first + 1]
        else:
            Xlo[0] = Xhi[0] = x0
        offset = (np.zeros((0, nx)) if offset is None
                  else np.ascontiguousarray(np.broadcast_to(np.asarray(offset, float), (horizon, nx))))
        u_lo, u_hi = (per_step(u, horizon) for u in (u_lo, u_hi))
        self.broken = self.run(u_lo, u_hi, offset, x_lo, x_hi, Xlo, Xhi, first)
        return Xlo, Xhi

    def run(self, u_lo: np.ndarray, u_hi: np.ndarray, offset: np.ndarray, x_lo: np.ndarray, x_hi: np.ndarray,
            Xlo: np.ndarray, Xhi: np.ndarray, first: int) -> int:
        """:meth:`boxes` on arrays in the kernels' form (the input boxes ``(Np, nu)``, ``offset`` ``(Np, nx)`` or
        ``(0, nx)``, the state boxes ``(Np + 1, nx)``), the boxes ``Xlo``/``Xhi`` ``(Np + 1, nx)`` written from
        step ``first + 1`` on; returns ``broken``."""
        horizon = Xlo.shape[0] - 1
        if self.method == "interval":
            return boxjit.propagate(*self.table, self.F, u_lo, u_hi, offset, x_lo, x_hi, Xlo, Xhi, first, horizon)
        broken = horizon + 1
        for k in range(first, horizon):
            lb, ub = self.ranges(np.concatenate([Xlo[k], u_lo[k]]), np.concatenate([Xhi[k], u_hi[k]]))
            broken = boxjit.next_box(lb, ub, k, offset, x_lo, x_hi, Xlo, Xhi, broken)
        return broken


class MpcTightener:
    """Per control step, the reachable boxes from the measured state and, from them, new big-M values
    (pairwise, per mode and step), fixings ``d_i = 0`` of dominated modes and tighter state bounds,
    written straight into the frozen ``mpc.model`` (and its encodings' ``M``, so provenance describes
    the model that is solved).

    Every change is valid for the problem with ``x(0) = x0``: the boxes contain every feasible
    ``z(k)``, so no feasible point is cut off (see the module docstring). Encodings other than the
    max encodings of dynamics and MMPS constraints (e.g. ellipsoids) keep their M values.
    ``state_bounds`` also sets the bounds of the ``x(k)`` columns to the boxes; ``relax_sides`` drops
    the rows of MMPS-constraint sides that the box implies (see the module docstring); ``rate_reach``
    propagates over each step's input reach under hard rate bounds instead of the declared input box.

    The maxes over the same variables are tightened together (:class:`_Stack`: one interval
    evaluation of every mode and pairwise difference for all steps). An update with ``cutoff`` after
    one without it for the same ``x0`` propagates and tightens only from the first step whose box the
    objective boxes cut: the steps before it have the same boxes, hence the same M and fixings.
    """

    def __init__(self, mpc, method: str = "interval", fix_modes: bool = True, state_bounds: bool = True,
                 relax_sides: bool = True, rate_reach: bool = True):
        if method not in ("interval", "lp"):
            raise EncodeError(f"unknown bound method {method!r}; expected 'interval' or 'lp'")
        arrays = mpc.model.freeze()
        self.mpc, self.arrays, self.method = mpc, arrays, method
        self.fix_modes, self.state_bounds, self.rate_reach = fix_modes, state_bounds, rate_reach
        nx = mpc.nx
        full = mpc.space
        self.functions = [f for f, _ in mpc.dynamics]
        self.index = [idx for _, idx in mpc.dynamics]
        self.x_lo, self.x_hi = mpc.declared_lo[:nx].copy(), mpc.declared_hi[:nx].copy()
        self.u_lo, self.u_hi = mpc.declared_lo[nx:].copy(), mpc.declared_hi[nx:].copy()
        self.n = full.n
        self._x_lo = np.ascontiguousarray(np.broadcast_to(self.x_lo, (mpc.horizon + 1, nx)))  # per step
        self._x_hi = np.ascontiguousarray(np.broadcast_to(self.x_hi, (mpc.horizon + 1, nx)))
        self._x_cols = np.ascontiguousarray(mpc.x_cols[1:])
        self._no_offset = np.zeros((0, nx))
        self.propagator = Propagator(self.functions, self.index, full.n, method)
        self.groups = []
        by_key = {}
        for key in mpc.encodings[0]:
            encs = [step[key] for step in mpc.encodings]
            if not hasattr(encs[0], "plus"):
                continue
            for side in ("plus", "minus"):
                maxes = [getattr(e, side) for e in encs]  # a single mode gets M = 0: provenance is the model
                by_key[key, side] = len(self.groups)
                self.groups.append(_Group(maxes, np.asarray(encs[0].z_index), arrays))
        self.sides = [_ConstraintSides([step[key] for step in mpc.encodings], arrays, by_key[key, "plus"],
                                       by_key[key, "minus"])
                      for key in mpc.encodings[0] if key.startswith("g[") and hasattr(mpc.encodings[0][key], "plus")
                      and not hasattr(mpc.encodings[0][key].plus, "codes")] if relax_sides else []
        stacks: dict[tuple, list[int]] = {}
        for i, g in enumerate(self.groups):
            stacks.setdefault(tuple(g.z_index.tolist()), []).append(i)
        self.stacks = [_Stack([self.groups[i] for i in members], [c for c in self.sides if c.plus in members],
                              members, arrays, mpc.horizon) for members in stacks.values()]
        self.declared_m = sum(float(g.M.sum()) for g in self.groups)
        self.X_lo = self.X_hi = None
        boxjit.warm()  # the kernels compiled (or loaded from numba's cache) with the controller, not in a step
        self._raw: tuple | None = None  # (x0, offset, unpadded boxes, broken step) of the last update without cutoff
        self.stats: dict[str, float] = {}

    def objective_boxes(self, cutoff: float) -> tuple[np.ndarray, np.ndarray] | None:
        """Per-step state boxes that every plan with objective ``<= cutoff`` lies in, ``(Np + 1, nx)``
        each (step 0 unbounded), or ``None`` where the objective is not a sum of nonnegative terms.

        The objective is ``offset + sum cost_j v_j`` with ``cost >= 0`` and ``v_j >= 0`` for every
        costed column, and ``e_x(k, s) >= |x_s(k) - x_ref,s(k)|``; so each term is at most
        ``cutoff - offset``, and ``|x_s(k) - x_ref,s(k)| <= (cutoff - offset) / Theta_s(k)``."""
        a, mpc = self.arrays, self.mpc
        lo, hi = np.empty((mpc.horizon + 1, mpc.nx)), np.empty((mpc.horizon + 1, mpc.nx))
        ok = boxjit.objective_boxes(a.cost, a.lb, mpc.ex_cols, np.asarray(mpc.xref, float), float(a.offset),
                                    float(cutoff), lo, hi)
        return (lo, hi) if ok else None

    def cutoff_tightens(self, cutoff: float) -> bool:
        """Whether the objective boxes of ``cutoff`` cut the current state boxes (from :meth:`update`)."""
        ob = self.objective_boxes(cutoff)
        return ob is not None and self.X_lo is not None and boxjit.cuts(*ob, self.X_lo, self.X_hi)

    def boxes(self, x0, cutoff: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(Z_lo, Z_hi)`` of shape ``(Np, n)``: the boxes of ``z(k) = (x(k), u(k))``, ``k = 0..Np-1``,
        and set ``self.X_lo, self.X_hi`` (``(Np + 1, nx)``). With ``cutoff`` (the objective of a known
        feasible plan) the boxes contain every plan at least as good (:meth:`objective_boxes`)."""
        return self._boxes(x0, cutoff)[:2]

    def _boxes(self, x0, cutoff: float | None) -> tuple[np.ndarray, np.ndarray, int]:
        """:meth:`boxes` and the first step ``j >= 1`` whose box may differ from the last update's
        (``1`` unless this is the cutoff pass after a plain one for the same ``x0``; ``Np + 1``: none)."""
        Np, nx = self.mpc.horizon, self.mpc.nx
        x0 = np.asarray(x0, float).reshape(-1)
        offset = self.mpc.offset
        x_lo, x_hi = self._x_lo, self._x_hi
        ob = None if cutoff is None else self.objective_boxes(cutoff)
        U_lo, U_hi = self.mpc.input_boxes(self.rate_reach)
        Rlo, Rhi = np.empty((Np + 1, nx)), np.empty((Np + 1, nx))
        first = 0
        if ob is not None:
            raw = self._raw
            warm = (raw is not None and np.array_equal(raw[0], x0) and _same(raw[1], offset)
                    and np.array_equal(raw[5], U_lo) and np.array_equal(raw[6], U_hi))
            R = raw[2:5] if warm else (ob[0], ob[1], Np + 1)
            j = boxjit.cut_boxes(self.x_lo, self.x_hi, *ob, *R)
            x_lo, x_hi = ob
            if warm:  # propagation starts at box j - 1, the raw one
                first = max(j - 1, 0)
                Rlo[: first + 1], Rhi[: first + 1] = R[0][: first + 1], R[1][: first + 1]
        if first == 0:
            Rlo[0] = Rhi[0] = x0
        broken = self.propagator.run(U_lo, U_hi, self._offset(), x_lo, x_hi, Rlo, Rhi, first)
        if cutoff is None:
            self._raw = (x0.copy(), None if offset is None else offset.copy(), Rlo, Rhi, broken, U_lo, U_hi)
        self.X_lo, self.X_hi = np.empty((Np + 1, nx)), np.empty((Np + 1, nx))
        Zlo, Zhi = np.empty((Np, self.n)), np.empty((Np, self.n))
        boxjit.padded(Rlo, Rhi, x0, U_lo, U_hi, self.X_lo, self.X_hi, Zlo, Zhi)
        return Zlo, Zhi, first + 1

    def _offset(self) -> np.ndarray:
        """The model's offset ``(Np, nx)``, or an empty array for none (as :func:`mmps.encode.boxjit.next_box`
        takes it)."""
        d = self.mpc.offset
        return self._no_offset if d is None else np.ascontiguousarray(d, float)

    def update(self, x0, cutoff: float | None = None) -> dict[str, float]:
        """Tighten for the measured state ``x0`` (and, with ``cutoff``, for the plans at least as good
        as a known one: the optimum is kept, worse plans may be cut off); returns statistics (sum of
        M against the declared-box sum, binaries fixed to 0, mean state-box width as a share of the
        declared width)."""
        Zlo, Zhi, first = self._boxes(x0, cutoff)
        a = self.arrays
        if first <= self.mpc.horizon:  # z(k) of step k lies in the box of x(k)
            for st in self.stacks:
                st.tighten(a, Zlo, Zhi, first - 1, self.fix_modes, self.mpc.box_updates)
        share = boxjit.state_bounds(self.X_lo, self.X_hi, self.x_lo, self.x_hi, self._x_cols, self.state_bounds, a.lb,
                                    a.ub)
        total_m = sum(boxjit.total(st.M) for st in self.stacks)  # padding holds 0
        self.stats = {"m_ratio": total_m / self.declared_m if self.declared_m else 1.0,
                      "fixed": sum(st.fixed for st in self.stacks),
                      "relaxed_sides": sum(int(c.lower_implied.sum() + c.upper_implied.sum()) for c in self.sides),
                      "box_share": share}
        return self.stats


def _same(a: np.ndarray | None, b: np.ndarray | None) -> bool:
    return (a is None and b is None) or (a is not None and b is not None and np.array_equal(a, b))


class _Stack:
    """The maxes over the same variables ``z_index``, tightened together: every mode ``phi_i`` and
    every pairwise difference ``phi_k - phi_i`` of every max (padded to the largest mode count; a
    missing mode has constant ``-inf``), and the differences ``p_i - m_j`` of the MMPS constraints
    whose sides these maxes are, stacked into one row table and bounded over every step's box by one
    compiled call (:func:`mmps.encode.boxjit.stack_tighten`). Row for row that is :func:`box_range`
    of each max alone (the same products and the same summation), so M, bounds and fixings are the
    same floats as :func:`big_m_pairwise` and :func:`dominated_modes` give.

    The results of every step are kept (``M``, ``y`` bounds, the upper bounds of the mode binaries,
    the boxes), so an update of some steps writes all of them with a few gathers; the encodings' ``M``,
    ``box_lo`` and ``box_hi`` are views of those arrays (linked again after :meth:`MpcModel.set_step_box`
    gave them arrays of their own, ``MpcModel.box_updates``)."""

    def __init__(self, groups: list[_Group], sides: list[_ConstraintSides], members: list[int], arrays, horizon: int):
        self.groups, self.sides, self.members = groups, sides, members
        self.z_index = groups[0].z_index
        G, P, n = len(groups), max(g.modes.count for g in groups), self.z_index.size
        self.shape = (G, P)
        Am, bm = np.zeros((G, P, n)), np.full((G, P), -np.inf)
        Ad, bd = np.zeros((G, P, P, n)), np.full((G, P, P), -np.inf)
        valid = np.zeros((G, P), bool)
        for i, g in enumerate(groups):
            c = g.modes.count
            Am[i, :c], bm[i, :c] = g.modes.A, g.modes.b
            Ad[i, :c, :c], bd[i, :c, :c] = g.Ad, g.bd
            valid[i, :c] = True
        self.valid, self.b = valid, np.where(valid, bm, 0.0)
        rows, consts = [Am.reshape(-1, n), Ad.reshape(-1, n)], [bm.ravel(), bd.ravel()]
        self.side_rows = []
        at = G * P + G * P * P
        for c in sides:  # the differences p_i - m_j of function_range
            f = c.function
            A = f.plus.A[:, None, :] - f.minus.A[None, :, :]
            rows.append(A.reshape(-1, n))
            consts.append((f.plus.b[:, None] - f.minus.b[None, :]).ravel())
            gp, gm = members.index(c.plus) * P, members.index(c.minus) * P  # their modes' first rows
            self.side_rows.append((at, f.plus.count, f.minus.count, gp, gm))
            at += f.plus.count * f.minus.count
        self.table = boxjit.row_table([(np.concatenate(rows), np.concatenate(consts), self.z_index)])
        self.counts = np.array([g.modes.count for g in groups], np.int64)
        # what every step writes, as flat (target, source in the (Np, G, P) results) pairs
        self.y = np.stack([g.y for g in groups], axis=1).ravel()  # (Np * G,)
        hi_rows = np.zeros((horizon, G, P), np.int64)
        pos = np.full((horizon, G, P), -1, np.int64)
        d = np.full((horizon, G, P), -1, np.int64)
        for i, g in enumerate(groups):
            c = g.modes.count
            hi_rows[:, i, :c] = g.hi_rows
            if not g.log:
                pos[:, i, :c], d[:, i, :c] = g.pos, g.d
        onehot = valid & np.array([not g.log for g in groups])[:, None]  # (G, P)
        fixable = onehot & np.array([g.modes.count > 1 for g in groups])[:, None]
        # a coefficient the builder dropped had M = 0 over the declared box, hence over any sub-box
        self.data_src = np.flatnonzero(pos >= 0)
        self.data_tgt = pos.ravel()[self.data_src]
        self.hi_src = np.flatnonzero(np.broadcast_to(onehot, pos.shape))
        self.hi_tgt = hi_rows.ravel()[self.hi_src]
        self.d_src = np.flatnonzero(np.broadcast_to(fixable, pos.shape))
        self.d_tgt = d.ravel()[self.d_src]
        self.fixable = fixable
        self.logs = [i for i, g in enumerate(groups) if g.log]
        self.M = np.zeros((horizon, G, P))
        self.y_lb, self.y_ub = np.zeros((horizon, G)), np.zeros((horizon, G))
        self.d_ub = np.ones((horizon, G, P))
        self.box_lo, self.box_hi = np.zeros((horizon, n)), np.zeros((horizon, n))
        self.fixed_steps = np.zeros(horizon, np.int64)
        self.side_arrays = _side_arrays(sides, self.side_rows, P, horizon)
        self._linked = -1  # the MpcModel.box_updates of the last link

    @property
    def fixed(self) -> int:
        return int(self.fixed_steps.sum())

    def tighten(self, a, Zlo: np.ndarray, Zhi: np.ndarray, k0: int, fix: bool, version: int) -> None:
        """Bound the steps ``k0..`` (boxes ``Zlo``/``Zhi`` of ``z(k)``, shape ``(Np, n)``) and write every
        step's M, ``y`` bounds and fixings, and the implied sides of the constraints."""
        boxjit.tighten_stack(*self.table, Zlo, Zhi, k0, self.z_index, self.counts, self.fixable, DOMINANCE_TOL, fix,
                             self.y_lb, self.y_ub, self.M, self.d_ub, self.fixed_steps, self.box_lo, self.box_hi,
                             self.y, self.b, self.data_src, self.data_tgt, self.hi_src, self.hi_tgt, self.d_src,
                             self.d_tgt, *self.side_arrays, a.lb, a.ub, a.data, a.row_lo, a.row_hi)
        for i in self.logs:
            self.groups[i].write_log(a, self.M[:, i, : self.groups[i].modes.count])
        self._link(version)

    def _link(self, version: int) -> None:
        """Point every encoding's ``M``, ``box_lo``, ``box_hi`` at this stack's rows, at the first update
        and after the model's encodings got arrays of their own (``version``: ``MpcModel.box_updates``)."""
        if self._linked == version:
            return
        for i, g in enumerate(self.groups):
            c = g.modes.count
            g.M = self.M[:, i, :c]
            for k, e in enumerate(g.maxes):
                e.M, e.box_lo, e.box_hi, e.m_rule = g.M[k], self.box_lo[k], self.box_hi[k], "pairwise"
        self._linked = version


def _side_arrays(sides: list[_ConstraintSides], side_rows: list[tuple], P: int, horizon: int) -> tuple:
    """The constraint sides of a stack as the arrays of :func:`mmps.encode.boxjit.relax_sides` (row arrays
    padded with ``-1`` to ``P`` modes); each side's ``lower_implied``/``upper_implied`` become views of
    their rows."""
    S = len(sides)
    g_lo, g_hi = np.zeros((S, horizon)), np.zeros((S, horizon))
    lower, upper = np.zeros((S, horizon), bool), np.zeros((S, horizon), bool)
    rows = [np.full((S, horizon, P), -1, np.int64) for _ in range(4)]
    p_lo_b, m_lo_b = np.zeros((S, horizon, P)), np.zeros((S, horizon, P))
    for j, c in enumerate(sides):
        g_lo[j], g_hi[j] = c.g_lo, c.g_hi
        for r, own in zip(rows, (c.p_hi_rows, c.m_hi_rows, c.p_lo_rows, c.m_lo_rows), strict=True):
            r[j, :, : own.shape[1]] = own
        p_lo_b[j, :, : c.p_lo_b.shape[1]], m_lo_b[j, :, : c.m_lo_b.shape[1]] = c.p_lo_b, c.m_lo_b
        c.lower_implied, c.upper_implied = lower[j], upper[j]
    return (np.array(side_rows, np.int64).reshape(S, 5), g_lo, g_hi, lower, upper, *rows, p_lo_b, m_lo_b)


class _ConstraintSides:
    """One MMPS constraint at every step: which of its sides the step's box implies, and the rows that
    only the other side needs (see "Implied constraint sides" in the module docstring). ``plus`` and
    ``minus``: the tightener's indices of its two maxes."""

    def __init__(self, encs, arrays, plus: int, minus: int):
        e0 = encs[0]
        self.encs, self.plus, self.minus = encs, plus, minus
        self.z_index = np.asarray(e0.z_index)
        self.function = Kripfganz(e0.plus.modes, e0.minus.modes)
        self.g_lo = np.array([arrays.row_lo[e.row] for e in encs])
        self.g_hi = np.array([arrays.row_hi[e.row] for e in encs])
        self.p_lo_rows = np.array([e.plus.lo_rows for e in encs], np.int64)
        self.p_hi_rows = np.array([e.plus.hi_rows for e in encs], np.int64)
        self.m_lo_rows = np.array([e.minus.lo_rows for e in encs], np.int64)
        self.m_hi_rows = np.array([e.minus.hi_rows for e in encs], np.int64)
        self.p_lo_b = arrays.row_lo[self.p_lo_rows].copy()
        self.m_lo_b = arrays.row_lo[self.m_lo_rows].copy()
        self.lower_implied = np.zeros(len(encs), bool)
        self.upper_implied = np.zeros(len(encs), bool)

    def free_sides(self, k: int) -> list:
        """The max encodings of step ``k`` whose binaries select nothing (their only rows dropped)."""
        e = self.encs[k]
        return ([e.plus] if self.lower_implied[k] else []) + ([e.minus] if self.upper_implied[k] else [])


class _Group:
    """One max (e.g. ``f[vx].max+``) at every step: its modes and where its M values live."""

    def __init__(self, maxes, z_index: np.ndarray, arrays):
        e0 = maxes[0]
        self.maxes = list(maxes)
        self.modes: ModeSet = e0.modes
        self.z_index = z_index
        self.Ad, self.bd = pairwise(self.modes)
        self.hi_rows = np.array([e.hi_rows for e in maxes], np.int64)
        self.y = np.array([e.y for e in maxes], np.int64)
        self.M = np.array([e.M for e in maxes], float)
        self.log = hasattr(e0, "codes")
        if self.log:  # hi row i: y - phi_i + sum_l sign_il M_i b_l <= b_i + n1_i M_i
            self.bits = np.array([e.bits for e in maxes], np.int64)  # (Np, L)
            self.sign = np.where(e0.codes == 1, 1.0, -1.0)  # (P, L)
            self.n1 = e0.codes.sum(axis=1)
            Np, P, L = len(maxes), self.modes.count, self.bits.shape[1]
            rows = np.broadcast_to(self.hi_rows[:, :, None], (Np, P, L))
            cols = np.broadcast_to(self.bits[:, None, :], (Np, P, L))
            self.pos = arrays.position(rows, cols, True) if L else np.zeros((Np, P, 0), np.int64)
        else:
            self.d = np.array([e.d for e in maxes], np.int64)
            self.pos = arrays.position(self.hi_rows, self.d, True)

    def write_log(self, a, M: np.ndarray) -> None:
        """The log encoding's rows for the M values ``M`` (``(Np, P)``; no fixings: a code is shared by
        modes)."""
        ok = self.pos >= 0
        a.data[self.pos[ok]] = (self.sign[None] * M[:, :, None])[ok]
        a.row_hi[self.hi_rows] = self.modes.b + self.n1 * M
