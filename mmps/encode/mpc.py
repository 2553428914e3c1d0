"""The hybrid MPC problem of the paper over a horizon, as a MILP or MIQCP (paper eqs. hmpcj-hmpcphi,
milp, miqp), built once, with the initial state and the reference as parameters.

Columns: ``t0.x[s]`` (``x(0)``, fixed by its bounds to the measured state), and for each step
``k = 0..Np-1`` a *block* created in the same order: ``t{k}.u[i]``, ``t{k}.e_u[i]``,
``t{k+1}.x[s]``, ``t{k+1}.e_x[s]``, then the encodings on ``z(k) = (x(k), u(k))``:
``t{k}.f[s].max+/-...`` (dynamics, one per state) and ``t{k}.g[name]...`` (hybrid constraints).

::

    min   sum_{k=1..Np} Theta_x e_x(k) + sum_{k=0..Np-1} Theta_u e_u(k)
    s.t.  -e_x(k) <= x(k) - x_ref(k) <= e_x(k)           rows t{k}.e_x[s].pos / .neg
          -e_u(k) <= u(k) - u_ref(k) <= e_u(k)           rows t{k}.e_u[i].pos / .neg  (u_ref = 0 in the paper)
          x_s(k+1) = max(phi_s+(z(k))) - max(phi_s-(z(k)))
          hybrid constraints on z(k), k = 0..Np-1
          x(k), u(k) within their declared bounds

Optional terms (all off by default; off, the model is exactly the paper's), each an exact l1 term with
nonnegative cost on nonnegative columns, created inside the step's block:

- input reference: ``u_ref(k)`` in the ``e_u`` rows' bounds (:meth:`MpcModel.set_input_reference`);
- input rate: ``Theta_du e_du(k)`` with ``-e_du(k) <= u(k) - u(k-1) <= e_du(k)`` (column ``t{k}.e_du[i]``,
  rows ``t{k}.e_du[i].pos/.neg``) and/or the bound ``|u(k) - u(k-1)| <= du_max`` (row ``t{k}.du[i]``);
  ``u(-1)`` is the previously applied input (:meth:`MpcModel.set_previous_input`; unknown: the
  step-0 rows are free);
- terminal weight: ``Theta_N`` replaces ``Theta_x`` as the cost of ``e_x(Np)``;
- soft state box: ``x(k)`` may leave its declared box ``[lo, hi]`` at cost ``W (s_lo + s_hi)`` with
  ``lo <= x(k) + s_lo - s_hi <= hi`` (columns ``t{k}.sx[s].lo/.hi``, row ``t{k}.sx[s]``); the hard box
  (columns' bounds, big-M boxes) is the declared box widened by ``margin`` times its width;
- soft MMPS constraint (``soft: W``): ``lo <= y+ - y- + s_lo - s_hi <= hi`` with costs ``W``
  (columns ``t{k}.g[name].soft.lo/.hi`` in the ``.range`` row). :meth:`MpcModel.violations` reports
  ``s_lo + s_hi`` per step: with ``W`` above the constraint's multiplier the penalty is exact;
- quadratic objective: the tracking and rate slacks enter squared, ``sum w e^2 <= t`` (quadratic row
  ``obj.squares``, column ``obj.t`` at cost 1), an MIQCP; the soft penalties stay l1.

Every term keeps the objective a sum of nonnegative costs on nonnegative columns, and the cost of
``e_x(k)`` is ``Theta_x`` (``Theta_N`` at ``k = Np``, 0 with the quadratic objective), so the cutoff
boxes ``|x_s(k) - x_ref,s(k)| <= J / cost`` of :mod:`mmps.encode.tighten` stay valid per step.

Binaries: ``Np (R+ + R- + sum_s (P_s+ + P_s-))`` (MILP) or ``Np (n_e + sum_s (P_s+ + P_s-))`` (MIQCP),
summing ``R+ + R-`` / ``n_e`` over the constraints (paper, Remark 1). The big-M box of step ``k`` is
the declared bounds, widened at ``k = 0`` to contain the measured state; :meth:`MpcModel.set_step_box`
replaces it (e.g. by bounds propagated from the measured state) and recomputes the M of that step.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from mmps.encode.model import INF, LinearModel, ModelUpdate, QuadRow, apply_update
from mmps.encode.registry import encoder
from mmps.errors import EncodeError
from mmps.expr import Space
from mmps.spec.problem import EllipsoidConstraint, HybridConstraint, HybridModel, MmpsConstraint, Variable

#: above this many binaries a MILP / MIQCP of this kind may take minutes per solve (docs/api.md)
HARD_BINARIES = 200


def size_warning(model: HybridModel, constraints: Sequence[HybridConstraint], horizon: int,
                 encoding: str = "onehot", limit: int = HARD_BINARIES) -> str | None:
    """A one-line warning naming the fixes when the binaries make branch and bound slow, else None."""
    n = expected_binaries(model, constraints, horizon, encoding)
    if n <= limit:
        return None
    modes = ", ".join(f"{s} {p}+{m}" for s, (p, m) in model.modes.items())
    return (f"{n} binaries ({n // horizon} per step x Np = {horizon}; modes {modes}): a solve may take "
            f"minutes. Fewer modes (`mmps fit` with fewer modes), a shorter horizon, the log encoding "
            f"(--encoding log) or a per-step budget (--budget S, budget=) keep it fast")


def expected_binaries(model: HybridModel, constraints: Sequence[HybridConstraint], horizon: int,
                      encoding: str = "onehot") -> int:
    """The paper's count (Remark 1) from the mode counts; with ``encoding="log"`` the logarithmic
    encoding's, ``ceil(log2 P)`` per max of the dynamics and the MMPS constraints."""
    if encoding == "log":
        from mmps.encode.logenc import codes

        def count(p: int) -> int:
            return codes(p).shape[1]
    else:
        def count(p: int) -> int:
            return p
    per_step = sum(count(p) + count(m) for p, m in model.modes.values())
    for c in constraints:
        per_step += sum(count(r) for r in c.modes) if isinstance(c, MmpsConstraint) else c.union.count
    return horizon * per_step


@dataclass
class MpcModel:
    """The compiled MPC problem and the index maps a controller needs (see the module docstring).

    Index arrays (all ``int32``): ``x_cols (Np+1, nx)``, ``u_cols (Np, nu)``, ``ex_cols (Np, nx)``
    (for ``x(1..Np)``), ``eu_cols (Np, nu)``, ``ex_rows_pos/neg (Np, nx)``, ``eu_rows_pos/neg (Np, nu)``,
    ``blocks (Np, block_size)``: the columns created for step ``k``, in the same order for every ``k``,
    ``integer_cols``: every binary.
    """

    model: LinearModel
    target: str
    horizon: int
    states: list[Variable]
    inputs: list[Variable]
    hybrid_model: HybridModel
    constraints: list[HybridConstraint]
    x_cols: np.ndarray
    u_cols: np.ndarray
    ex_cols: np.ndarray
    eu_cols: np.ndarray
    ex_rows_pos: np.ndarray
    ex_rows_neg: np.ndarray
    eu_rows_pos: np.ndarray
    eu_rows_neg: np.ndarray
    blocks: np.ndarray
    encodings: list[dict[str, object]]
    boxes: np.ndarray
    x0: np.ndarray = field(default_factory=lambda: np.zeros(0))
    xref: np.ndarray = field(default_factory=lambda: np.zeros(0))
    encoding: str = "onehot"
    #: ``{name: (Np, 2) slack columns}`` of the soft terms (``box[x]`` for a state, the constraint's name)
    soft_cols: dict[str, np.ndarray] = field(default_factory=dict)
    #: rows carrying ``u(-1)`` in their bounds: ``[(row, input, kind, value)]``, kind ``pos``/``neg``/``rate``
    prev_rows: list[tuple[int, int, str, float]] = field(default_factory=list)
    #: parameter changes made between steps, handed over with the next :meth:`set_initial_state`
    pending: ModelUpdate = field(default_factory=ModelUpdate)
    #: the offsets ``d(j)`` added to the predicted steps, ``(Np, nx)`` (:meth:`set_offset`)
    offset: np.ndarray | None = None
    #: how often a step's encodings got new ``M`` arrays from a box (:meth:`set_step_box`, the step-0
    #: widening of :meth:`set_initial_state`): the tightener links them to its own arrays again then
    box_updates: int = 0
    #: the hard input-rate bounds ``|u(k) - u(k-1)| <= du_max`` per input (``inf``: none), or None
    du_max: np.ndarray | None = None
    #: ``u(-1)`` as :meth:`set_previous_input` last set it (None: unknown)
    u_prev: np.ndarray | None = None

    # --- sizes -----------------------------------------------------------------------------------
    @property
    def nx(self) -> int:
        return len(self.states)

    @property
    def nu(self) -> int:
        return len(self.inputs)

    @property
    def space(self) -> Space:
        return Space.of([v.name for v in self.states + self.inputs])

    @cached_property
    def dynamics(self) -> list[tuple[object, np.ndarray]]:
        """``(f_s, positions of its variables in z = (x, u))`` of the hybrid model, per state."""
        names = self.space.names
        return [(f, np.array([names.index(n) for n in f.space.names]))
                for f in (self.hybrid_model.outputs[v.name] for v in self.states)]

    def predict(self, z: np.ndarray) -> np.ndarray:
        """One step of the hybrid model without the offset, ``f(z)`` for ``z = (x, u)``."""
        z = np.asarray(z, float)
        return np.array([float(f.evaluate(z[idx][None])[0]) for f, idx in self.dynamics])

    @property
    def integer_cols(self) -> np.ndarray:
        return self.model.integer

    @property
    def binaries_expected(self) -> int:
        return expected_binaries(self.hybrid_model, self.constraints, self.horizon, self.encoding)

    @property
    def declared_lo(self) -> np.ndarray:
        return np.array([v.lo for v in self.states + self.inputs], float)

    @property
    def declared_hi(self) -> np.ndarray:
        return np.array([v.hi for v in self.states + self.inputs], float)

    def input_boxes(self, reach: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """``(U_lo, U_hi)``, ``(Np, nu)``: boxes holding every feasible ``u(k)``. The declared input box, and with
        ``reach``, hard rate bounds and a known ``u(-1)`` within ``u(-1) -/+ (k + 1) du_max``: the rows ``|u(j) -
        u(j-1)| <= du_max`` of steps ``0..k`` add up to that (blocked moves change by 0 inside a block). A ``u(-1)``
        out of the box's reach leaves no feasible plan; the declared box is kept then, for the solver to say so."""
        lo, hi = self.declared_lo[self.nx:], self.declared_hi[self.nx:]
        U_lo, U_hi = np.tile(lo, (self.horizon, 1)), np.tile(hi, (self.horizon, 1))
        if reach and self.du_max is not None and self.u_prev is not None:
            moved = np.arange(1, self.horizon + 1)[:, None] * self.du_max[None, :]  # at most by step k
            R_lo, R_hi = np.maximum(U_lo, self.u_prev - moved), np.minimum(U_hi, self.u_prev + moved)
            if np.all(R_lo <= R_hi):
                return R_lo, R_hi
        return U_lo, U_hi

    def big_m_values(self) -> np.ndarray:
        return np.concatenate([e.M for step in self.encodings for e in step.values()])

    def m_sources(self) -> list[str]:
        return [line for step in self.encodings for e in step.values() for line in e.m_sources()]

    # --- parameters ------------------------------------------------------------------------------
    def set_initial_state(self, x0) -> ModelUpdate:
        """Fix ``x(0) = x0`` by its column bounds; widen the step-0 big-M box if ``x0`` leaves it."""
        x0 = _vector(x0, self.nx, "initial state")
        upd = ModelUpdate()
        for j, v in zip(self.x_cols[0], x0, strict=True):
            upd.col(j, v, v)
        box = self.boxes[0]
        if np.any(x0 < box[0, : self.nx]) or np.any(x0 > box[1, : self.nx]):
            box_lo, box_hi = box[0].copy(), box[1].copy()
            box_lo[: self.nx] = np.minimum(box_lo[: self.nx], x0)
            box_hi[: self.nx] = np.maximum(box_hi[: self.nx], x0)
            upd.extend(self._step_box_update(0, box_lo, box_hi))
        apply_update(self.model, upd)
        self.x0 = x0
        pending, self.pending = self.pending, ModelUpdate()
        return pending.extend(upd)

    def set_reference(self, xref, uref=None) -> ModelUpdate:
        """Set ``x_ref(1..Np)`` (shape ``(Np, nx)``) and optionally ``u_ref(0..Np-1)`` (``(Np, nu)``)."""
        xref = np.asarray(xref, float)
        upd = _slack_bounds(self.ex_rows_pos, self.ex_rows_neg, xref, "reference window")
        if uref is not None:
            upd.extend(_slack_bounds(self.eu_rows_pos, self.eu_rows_neg, uref, "input reference"))
        apply_update(self.model, upd)
        self.xref = xref
        return upd

    def set_input_reference(self, uref) -> ModelUpdate:
        """Set ``u_ref(0..Np-1)`` (shape ``(Np, nu)``); also handed over with the next :meth:`set_initial_state`."""
        upd = _slack_bounds(self.eu_rows_pos, self.eu_rows_neg, uref, "input reference")
        apply_update(self.model, upd)
        self.pending.extend(upd)
        return upd

    def set_previous_input(self, u_prev) -> ModelUpdate:
        """``u(-1)``, the input applied at the previous step, for the step-0 input-rate terms (None: unknown,
        those rows become free); also handed over with the next :meth:`set_initial_state`."""
        upd = ModelUpdate()
        u = None if u_prev is None else _vector(u_prev, self.nu, "previous input")
        self.u_prev = u
        if not self.prev_rows:
            return upd
        for row, i, kind, value in self.prev_rows:
            if u is None:
                upd.row(row, -INF, INF)
            elif kind == "pos":
                upd.row(row, -INF, u[i])
            elif kind == "neg":
                upd.row(row, u[i], INF)
            else:
                upd.row(row, u[i] - value, u[i] + value)
        apply_update(self.model, upd)
        self.pending.extend(upd)
        return upd

    def set_offset(self, d) -> ModelUpdate:
        """``x_s(j+1) = f_s(z(j)) + d_s(j)`` at every step ``j``: the dynamics rows' right-hand side
        (offset-free MPC; ``d = 0`` is the model as built). ``d``: one offset for every step ``(nx,)``
        or one per step ``(Np, nx)``; stored as ``(Np, nx)``. Also handed over with the next
        :meth:`set_initial_state`."""
        d = np.asarray(d, float)
        if d.ndim == 1:
            d = np.tile(_vector(d, self.nx, "offset"), (self.horizon, 1))
        if d.shape != (self.horizon, self.nx):
            raise EncodeError(f"the offset must have shape ({self.nx},) or ({self.horizon}, {self.nx}), got {d.shape}")
        if not np.all(np.isfinite(d)):
            raise EncodeError(f"the offset must be finite, got {d}")
        upd = ModelUpdate()
        for j, step in enumerate(self.encodings):
            for s, v in enumerate(self.states):
                upd.row(step[f"f[{v.name}]"].row, d[j, s], d[j, s])
        apply_update(self.model, upd)
        self.pending.extend(upd)
        self.offset = d
        return upd

    def violations(self, v) -> dict[str, np.ndarray]:
        """Per soft term, its l1 violation at each step, ``(Np,)`` (``box[x]``: ``x(1..Np)`` outside its box)."""
        v = np.asarray(v, float)
        return {name: v[cols].sum(axis=1) for name, cols in self.soft_cols.items()}

    def set_step_box(self, k: int, lo, hi) -> ModelUpdate:
        """Use the box ``[lo, hi]`` over ``z(k) = (x(k), u(k))`` for the big-M values of step ``k``.

        The caller must make sure every feasible ``z(k)`` lies in the box (e.g. by interval
        propagation from the measured state); the box does not constrain ``z(k)`` itself.
        """
        n = self.nx + self.nu
        lo, hi = _vector(lo, n, f"step {k} box lower bound"), _vector(hi, n, f"step {k} box upper bound")
        if np.any(lo > hi):
            raise EncodeError(f"step {k} box has lo > hi at {list(np.flatnonzero(lo > hi))}")
        upd = self._step_box_update(k, lo, hi)
        apply_update(self.model, upd)
        return upd

    def _step_box_update(self, k: int, lo: np.ndarray, hi: np.ndarray) -> ModelUpdate:
        upd = ModelUpdate()
        for enc in self.encodings[k].values():
            sub = enc.z_index
            upd.extend(enc.update_box(self.model, lo[sub], hi[sub]))
        self.boxes[k, 0], self.boxes[k, 1] = lo, hi
        self.box_updates += 1
        return upd

    # --- solutions -------------------------------------------------------------------------------
    def shifted_start(self, prev, x0=None) -> np.ndarray:
        """The previous solution shifted one step: block ``k`` takes block ``k+1``'s values, the last
        block keeps its own; ``x(0) = x0`` (default: the current initial state). A full vector; its
        binaries are ``start[integer_cols]`` (DESIGN section 5: a binaries-only start worked best)."""
        prev = np.asarray(prev, float)
        start = prev.copy()
        start[self.blocks[:-1].ravel()] = prev[self.blocks[1:].ravel()]
        start[self.x_cols[0]] = self.x0 if x0 is None else _vector(x0, self.nx, "initial state")
        return start

    def states_of(self, v) -> np.ndarray:
        """``x(0..Np)``, shape ``(Np+1, nx)``."""
        return np.asarray(v, float)[self.x_cols]

    def inputs_of(self, v) -> np.ndarray:
        """``u(0..Np-1)``, shape ``(Np, nu)``."""
        return np.asarray(v, float)[self.u_cols]

    def active_modes(self, v) -> list[dict[str, object]]:
        """Per step, ``{encoding name: active mode}`` (``(i+, i-)`` for a max difference, ``e`` for ellipsoids)."""
        by_name = self.active_modes_by_name(v)
        return [{name: modes[k] for name, modes in by_name.items()} for k in range(self.horizon)]

    def active_modes_by_name(self, v) -> dict[str, list]:
        """``{encoding name: [active mode at step k for k = 0..Np-1]}``: each encoding's ``active(v)``; the
        one-hot ones (a binary per mode) for all steps at once, ``argmax`` of their binaries."""
        v = np.asarray(v, float)
        out = {}
        for name, binaries in self._mode_binaries.items():
            if binaries is None:
                out[name] = [step[name].active(v) for step in self.encodings]
            elif len(binaries) == 1:
                out[name] = np.argmax(v[binaries[0]], axis=1).tolist()
            else:
                out[name] = list(zip(*(np.argmax(v[d], axis=1).tolist() for d in binaries), strict=True))
        return out

    @cached_property
    def _mode_binaries(self) -> dict[str, tuple[np.ndarray, ...] | None]:
        """Per encoding name, the ``(Np, P)`` binaries of its one-hot parts (one for a max or an ellipsoid
        union, plus and minus for a difference), or ``None`` (another encoding: asked step by step)."""
        from mmps.encode.bigm import MaxEncoding
        from mmps.encode.ellipsoid import EllipsoidEncoding

        argmax = (MaxEncoding.active, EllipsoidEncoding.active)  # int(argmax(v[d]))

        def one_hot(e) -> bool:
            return type(e).active in argmax and np.asarray(e.d).size > 0

        out: dict[str, tuple[np.ndarray, ...] | None] = {}
        for name in self.encodings[0]:
            encs = [step[name] for step in self.encodings]
            parts = [[e.plus, e.minus] if hasattr(e, "plus") else [e] for e in encs]
            if all(len(p) == len(parts[0]) and all(one_hot(x) for x in p) for p in parts):
                out[name] = tuple(np.array([p[i].d for p in parts], np.int64) for i in range(len(parts[0])))
            else:
                out[name] = None
        return out


def _slack_bounds(pos_rows: np.ndarray, neg_rows: np.ndarray, ref, what: str) -> ModelUpdate:
    """The reference ``r`` (one per row pair) as the bounds ``v - e <= r`` (``.pos``), ``v + e >= r`` (``.neg``)."""
    ref = np.asarray(ref, float)
    if ref.shape != pos_rows.shape or not np.all(np.isfinite(ref)):
        raise EncodeError(f"the {what} must be finite with shape {pos_rows.shape}, got {ref.shape}")
    r = ref.ravel()
    idx, lo, hi = np.empty(2 * r.size, np.int64), np.empty(2 * r.size), np.empty(2 * r.size)
    idx[0::2], idx[1::2] = pos_rows.ravel(), neg_rows.ravel()  # the pos and the neg row of each entry in turn
    lo[0::2], lo[1::2] = -INF, r
    hi[0::2], hi[1::2] = r, INF
    upd = ModelUpdate()
    upd.rows(idx, lo, hi)
    return upd


def _vector(v, n: int, what: str) -> np.ndarray:
    v = np.asarray(v, float).reshape(-1)
    if v.shape != (n,) or not np.all(np.isfinite(v)):
        raise EncodeError(f"the {what} must be {n} finite numbers, got {v.tolist()}")
    return v


def _sub_index(space: Space, full: Space, what: str) -> np.ndarray:
    missing = [s for s in space.names if s not in full.names]
    if missing:
        raise EncodeError(f"{what} uses variables {missing} that are not states or inputs {list(full.names)}")
    return np.array([full.names.index(s) for s in space.names], dtype=np.int64)


def _tracked(m: LinearModel, k: int, kind: str, v: Variable, weight: float) -> tuple[int, int, int, int]:
    """``t{k}.{kind}[name]`` in its bounds, its l1 slack ``e`` (cost ``weight``) and the rows
    ``v - e <= ref`` (``.pos``) and ``v + e >= ref`` (``.neg``); the reference enters as row bounds."""
    label = "state" if kind == "x" else "input"
    col = m.add_var(f"t{k}.{kind}[{v.name}]", v.lo, v.hi, source=(label, k, v.name))
    e = m.add_var(f"t{k}.e_{kind}[{v.name}]", 0.0, INF, cost=weight, source=("slack", k, v.name))
    src = ("objective", k, v.name)
    pos = m.add_row(f"t{k}.e_{kind}[{v.name}].pos", {col: 1.0, e: -1.0}, -INF, 0.0, source=src)
    neg = m.add_row(f"t{k}.e_{kind}[{v.name}].neg", {col: 1.0, e: 1.0}, 0.0, INF, source=src)
    return col, e, pos, neg


def _optional(v, n: int, what: str) -> np.ndarray | None:
    """A nonnegative weight / bound vector, or None when absent or all zero (the term is then not built)."""
    if v is None:
        return None
    v = _vector(v, n, what) if np.ndim(v) else np.full(n, float(v))
    if np.any(v < 0):
        raise EncodeError(f"the {what} must be >= 0, got {v.tolist()}")
    return v if np.any(v > 0) else None


def _rate_bounds(v, n: int) -> np.ndarray | None:
    """Positive input-rate bounds per input (``inf``: none), or None when there are none."""
    if v is None:
        return None
    v = np.broadcast_to(np.asarray(v, float), (n,)).astype(float)
    if np.any(np.isnan(v)) or np.any(v <= 0):
        raise EncodeError(f"the input-rate bounds must be > 0 (inf: none), got {v.tolist()}")
    return None if np.all(np.isinf(v)) else v


def build_mpc(states: Sequence[Variable], inputs: Sequence[Variable], hybrid_model: HybridModel,
              constraints: Sequence[HybridConstraint], horizon: int, *, theta_x=None, theta_u=None,
              target: str = "milp", x0=None, xref=None, name: str = "mpc", encoding: str = "onehot",
              uref=None, theta_du=None, du_max=None, theta_terminal=None, soft_states=None,
              soft_margin: float = 0.1, objective: str = "l1", move_blocking: int | None = None) -> MpcModel:
    """Compile the MPC problem once; see the module docstring. ``theta_x`` defaults to ones, ``theta_u``
    to zeros; ``x0`` to the box centre, ``xref`` to ``x0`` held over the horizon, ``uref`` to 0;
    ``encoding`` of the mode choices: ``"onehot"`` (the paper's, default) or ``"log"``
    (:mod:`mmps.encode.logenc`). Optional terms (None or zeros: not built): ``theta_du`` and ``du_max``
    (per input), ``theta_terminal`` (per state), ``soft_states`` (weight per state, hard box widened by
    ``soft_margin`` of its width); soft MMPS constraints come with the constraint (``soft``).
    ``objective="quadratic"``: the tracking and rate terms squared (``sum w e^2``, an epigraph quadratic
    row: an MIQCP, for SCIP; the soft penalties stay l1, which keeps them exact). ``move_blocking`` ``b``:
    rows ``u(k) = u(k-1)`` for every ``k`` not a multiple of ``b`` (inputs held over blocks of ``b``
    steps; a restriction of the problem, not an equivalent)."""
    states, inputs, constraints = list(states), list(inputs), list(constraints)
    if target not in ("milp", "miqcp"):
        raise EncodeError(f"build_mpc compiles milp or miqcp, got {target!r} (use mmps.encode.nlp for nlp)")
    if not isinstance(horizon, (int, np.integer)) or horizon < 1:
        raise EncodeError(f"the horizon must be a positive integer, got {horizon!r}")
    if move_blocking is not None and (not isinstance(move_blocking, (int, np.integer)) or move_blocking < 1):
        raise EncodeError(f"move_blocking must be a positive integer (steps per block), got {move_blocking!r}")
    nx, nu = len(states), len(inputs)
    full = Space.of([v.name for v in states + inputs])
    names = [v.name for v in states]
    if set(hybrid_model.outputs) != set(names):
        raise EncodeError(f"hybrid model {hybrid_model.name!r} must give one function per state {names}, "
                          f"got {list(hybrid_model.outputs)}")
    theta_x = np.ones(nx) if theta_x is None else _vector(theta_x, nx, "state weights Theta_x")
    theta_u = np.zeros(nu) if theta_u is None else _vector(theta_u, nu, "input weights Theta_u")
    theta_du = _optional(theta_du, nu, "input-rate weights Theta_du")
    du_max = _rate_bounds(du_max, nu)
    theta_terminal = None if theta_terminal is None else _vector(theta_terminal, nx, "terminal weights")
    soft_states = _optional(soft_states, nx, "soft state-bound weights")
    soft_box = None
    if soft_states is not None:
        soft_box = [(v.lo, v.hi) for v in states]
        states = [_widened(v, soft_margin) if w > 0 else v for v, w in zip(states, soft_states, strict=True)]
    lo = np.array([v.lo for v in states + inputs], float)
    hi = np.array([v.hi for v in states + inputs], float)
    # (what, its positions in z, its encoder, the encoding's name suffix)
    dynamics = encoder(target, "dynamics", encoding)
    parts = [(hybrid_model.outputs[s], _sub_index(hybrid_model.outputs[s].space, full,
                                                  f"model {hybrid_model.name!r}[{s}]"), dynamics, f"f[{s}]")
             for s in names]
    parts += [(c, _sub_index(c.union.space if isinstance(c, EllipsoidConstraint) else c.function.space, full,
                             f"constraint {c.name!r}"), encoder(target, c, encoding), f"g[{c.name}]")
              for c in constraints]

    m = LinearModel(name=name)
    x_cols = np.zeros((horizon + 1, nx), np.int32)
    u_cols, eu_cols, eu_pos, eu_neg = (np.zeros((horizon, nu), np.int32) for _ in range(4))
    ex_cols, ex_pos, ex_neg = (np.zeros((horizon, nx), np.int32) for _ in range(3))
    for s, v in enumerate(states):
        x_cols[0, s] = m.add_var(f"t0.x[{v.name}]", v.lo, v.hi, source=("state", 0, v.name))
    if objective not in ("l1", "quadratic"):
        raise EncodeError(f"the objective is 'l1' or 'quadratic', got {objective!r}")
    lin = 1.0 if objective == "l1" else 0.0  # quadratic: the slacks' squares go into one epigraph row
    squares: list[tuple[int, float]] = []
    blocks, encodings = [], []
    soft_cols: dict[str, list] = {}
    prev_rows: list[tuple[int, int, str, float]] = []
    for k in range(horizon):
        first = m.num_cols
        for i, v in enumerate(inputs):
            u_cols[k, i], eu_cols[k, i], eu_pos[k, i], eu_neg[k, i] = _tracked(m, k, "u", v, lin * theta_u[i])
            squares.append((int(eu_cols[k, i]), theta_u[i]))
        if move_blocking is not None and k % move_blocking:
            for i, v in enumerate(inputs):
                m.add_row(f"t{k}.block[{v.name}]", {int(u_cols[k, i]): 1.0, int(u_cols[k - 1, i]): -1.0}, 0.0, 0.0,
                          source=("block", k, v.name))
        if theta_du is not None or du_max is not None:
            rows, e_du = _rate_terms(m, k, inputs, u_cols, theta_du, None if theta_du is None else lin * theta_du,
                                     du_max)
            prev_rows += rows
            squares += [(j, theta_du[i]) for i, j in e_du.items()]
        for s, v in enumerate(states):
            weight = theta_x[s] if theta_terminal is None or k < horizon - 1 else theta_terminal[s]
            x_cols[k + 1, s], ex_cols[k, s], ex_pos[k, s], ex_neg[k, s] = _tracked(m, k + 1, "x", v, lin * weight)
            squares.append((int(ex_cols[k, s]), weight))
            if soft_states is not None and soft_states[s] > 0:
                soft_cols.setdefault(f"box[{v.name}]", []).append(
                    _soft_row(m, f"t{k + 1}.sx[{v.name}]", {int(x_cols[k + 1, s]): 1.0}, *soft_box[s], soft_states[s]))
        z = np.concatenate([x_cols[k], u_cols[k]])
        step: dict[str, object] = {}
        for j, (obj, idx, fn, label) in enumerate(parts):
            if j < nx:  # x_s(k+1) = f_s(z(k))
                enc = fn(m, obj, z[idx], lo[idx], hi[idx], int(x_cols[k + 1, j]), f"t{k}.{label}",
                         source=hybrid_model.name)
            else:
                enc = fn(m, obj, z[idx], lo[idx], hi[idx], f"t{k}.{label}")
                if getattr(obj, "soft", None):
                    soft_cols.setdefault(obj.name, []).append(_soften(m, enc, f"t{k}.{label}", obj))
            enc.z_index = idx
            step[label] = enc
        encodings.append(step)
        blocks.append(np.arange(first, m.num_cols, dtype=np.int32))
    if objective == "quadratic":
        _epigraph(m, [(j, w) for j, w in squares if w > 0])
    boxes = np.tile(np.stack([lo, hi])[None], (horizon, 1, 1))
    mpc = MpcModel(m, target, horizon, states, inputs, hybrid_model, constraints, x_cols, u_cols, ex_cols,
                   eu_cols, ex_pos, ex_neg, eu_pos, eu_neg, np.stack(blocks), encodings, boxes, encoding=encoding,
                   soft_cols={k: np.array(v, np.int32) for k, v in soft_cols.items()}, prev_rows=prev_rows,
                   du_max=du_max)
    if x0 is None:
        x0 = np.where(np.isfinite(lo[:nx] + hi[:nx]), 0.5 * (lo[:nx] + hi[:nx]), 0.0)
    m.freeze()
    mpc.set_initial_state(x0)
    mpc.set_reference(np.tile(mpc.x0, (horizon, 1)) if xref is None else xref, uref)
    mpc.set_previous_input(None)
    mpc.pending = ModelUpdate()
    return mpc


def _epigraph(m: LinearModel, squares: list[tuple[int, float]]) -> None:
    """``sum_j w_j e_j^2 <= t`` (quadratic row ``obj.squares``) with ``t`` (column ``obj.t``) at cost 1: since
    ``e_j >= |x - x_ref|`` and the square grows on ``e >= 0``, ``t = sum w (x - x_ref)^2`` at the optimum."""
    t = m.add_var("obj.t", 0.0, INF, cost=1.0, source=("objective", "quadratic", None))
    idx = np.array([j for j, _ in squares], np.int64)
    m.add_quad_row(QuadRow("obj.squares", idx, idx, np.array([w for _, w in squares], float),
                           np.array([t], np.int64), np.array([-1.0]), 0.0, source=("objective", "quadratic", None)))


def _widened(v: Variable, margin: float) -> Variable:
    """``v`` with its box widened by ``margin`` times its width on each side (the hard box of a soft bound)."""
    if not margin >= 0:
        raise EncodeError(f"the soft-bound margin must be >= 0, got {margin}")
    pad = margin * (v.hi - v.lo)
    return Variable(v.name, v.lo - pad, v.hi + pad, v.unit, v.description)


def _soft_row(m: LinearModel, name: str, coefs: dict[int, float], lo: float, hi: float, weight: float) -> list[int]:
    """``lo <= coefs . z + s_lo - s_hi <= hi`` with slacks ``s_lo, s_hi >= 0`` at cost ``weight``; the slacks."""
    s_lo = m.add_var(f"{name}.lo", 0.0, INF, cost=weight, source=("soft", name, "lo"))
    s_hi = m.add_var(f"{name}.hi", 0.0, INF, cost=weight, source=("soft", name, "hi"))
    m.add_row(name, {**coefs, s_lo: 1.0, s_hi: -1.0}, lo, hi, source=("soft", name, None))
    return [s_lo, s_hi]


def _soften(m: LinearModel, enc, name: str, c: HybridConstraint) -> list[int]:
    """Put the slacks ``+ s_lo - s_hi`` (cost ``c.soft``) into an MMPS constraint's ``.range`` row."""
    if not isinstance(c, MmpsConstraint):
        raise EncodeError(f"constraint {c.name!r}: soft constraints are MMPS constraints (lo <= g <= hi); "
                          "an ellipsoid union cannot be softened")
    s_lo = m.add_var(f"{name}.soft.lo", 0.0, INF, cost=float(c.soft), source=("soft", c.name, "lo"))
    s_hi = m.add_var(f"{name}.soft.hi", 0.0, INF, cost=float(c.soft), source=("soft", c.name, "hi"))
    m.set_coef(enc.row, s_lo, 1.0)
    m.set_coef(enc.row, s_hi, -1.0)
    return [s_lo, s_hi]


def _rate_terms(m: LinearModel, k: int, inputs: Sequence[Variable], u_cols: np.ndarray, weighted, theta_du,
                du_max) -> tuple[list[tuple[int, int, str, float]], dict[int, int]]:
    """The input-rate terms of step ``k`` (see the module docstring): the step-0 rows that carry ``u(-1)``
    and ``{input: its e_du column}``; ``weighted`` says which inputs have a rate weight, ``theta_du`` is its
    l1 cost (zeros for a quadratic objective)."""
    prev: list[tuple[int, int, str, float]] = []
    cols: dict[int, int] = {}
    for i, v in enumerate(inputs):
        d = {int(u_cols[k, i]): 1.0}
        if k > 0:
            d[int(u_cols[k - 1, i])] = -1.0
        if weighted is not None and weighted[i] > 0:
            e = cols[i] = m.add_var(f"t{k}.e_du[{v.name}]", 0.0, INF, cost=theta_du[i], source=("slack", k, v.name))
            pos = m.add_row(f"t{k}.e_du[{v.name}].pos", {**d, e: -1.0}, -INF, 0.0, source=("rate", k, v.name))
            neg = m.add_row(f"t{k}.e_du[{v.name}].neg", {**d, e: 1.0}, 0.0, INF, source=("rate", k, v.name))
            if k == 0:
                prev += [(pos, i, "pos", 0.0), (neg, i, "neg", 0.0)]
        if du_max is not None and np.isfinite(du_max[i]):
            r = m.add_row(f"t{k}.du[{v.name}]", d, -du_max[i], du_max[i], source=("rate", k, v.name))
            if k == 0:
                prev.append((r, i, "rate", float(du_max[i])))
    return prev, cols


def mpc_terms(problem, horizon: int | None = None) -> dict[str, object]:
    """The :func:`build_mpc` keyword arguments of a problem's ``mpc:`` section (weights, the input
    reference of step 0 over ``horizon`` when an input is weighted, the optional terms); ``{}`` without
    a section."""
    mpc = problem.mpc
    if mpc is None:
        return {}
    out: dict[str, object] = {"theta_x": mpc.theta_x, "theta_u": mpc.theta_u, "theta_du": mpc.theta_du,
                              "du_max": mpc.du_max, "theta_terminal": mpc.theta_terminal,
                              "soft_states": mpc.soft_states, "soft_margin": mpc.soft_margin,
                              "objective": mpc.objective}
    ref = mpc.reference
    if ref.inputs is not None and np.any(np.asarray(mpc.theta_u) > 0):
        idx = np.minimum(np.arange(mpc.horizon if horizon is None else horizon), len(ref.inputs) - 1)
        out["uref"] = np.asarray(ref.inputs, float)[idx]
    return out
