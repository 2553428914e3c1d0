"""Ranges of big-M values and matrix coefficients, with warnings past thresholds; the integrality
tolerance a big-M model needs.

A binary ``d`` with coefficient ``a`` in a row that also holds continuous columns (a big-M row
``y <= phi(z) + M (1 - d)``) is accepted by a MIP solver at ``d = tol`` (the integrality tolerance,
``1e-6`` by default in HiGHS ``mip_feasibility_tolerance`` and SCIP ``numerics/feastol``), which relaxes
the row by ``tol * |a|``. With ``M = 5.5e4`` (``examples/bemporad_morari.yaml``) that is ``0.055``: SCIP and
HiGHS with presolve off then report an "optimum" no integral point attains (docs/controller.md,
"Solver policy"; ``benchmarks/solver_agreement.py`` measures it).
:func:`integrality_tolerance` tightens the tolerance for such models; ERGO-Code/HiGHS#2866 and #3296 are
reports of wrong HiGHS answers on badly scaled big-M models, so the report warns past the thresholds.

Without explicit ``big_m`` values the report infers them from the model: every ``|a|`` of an integer
column in a linear or quadratic row that also has a continuous column.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from mmps.encode.model import LinearModel

#: warn when some M exceeds this (1e-6 integrality tolerance times M = 1e-2 of slack)
BIG_M_WARN = 1e4
#: warn when max |a| / min |a| over the nonzero matrix coefficients exceeds this
COEF_RATIO_WARN = 1e7
#: the integrality tolerance used when some M exceeds BIG_M_WARN (measured: benchmarks/solver_agreement.py)
TIGHT_INTEGRALITY = 1e-8
#: the solvers' default integrality tolerance (HiGHS and SCIP)
DEFAULT_INTEGRALITY = 1e-6
#: largest big-M a model may have: past it even the tightened integrality tolerance (1e-8) lets a nearly-zero
#: binary relax a row by more than 1e-2, and the solvers disagree (SCIP "infeasible" where HiGHS finds the optimum)
MAX_BIG_M = 1e6


def check_big_m(big_m, what: str) -> None:
    """Refuse M values above :data:`MAX_BIG_M` (``what`` names the model), wherever a model is built."""
    from mmps.errors import MmpsError

    M = np.asarray(big_m, float)
    big = float(M.max()) if M.size else 0.0
    if big > MAX_BIG_M:
        raise MmpsError(f"{what}: the largest big-M is {big:.3g} (limit {MAX_BIG_M:g}: past it a nearly-zero binary "
                        "relaxes a row by more than 1e-2 even at integrality tolerance 1e-8, and the solvers' answers "
                        "cannot be trusted); rescale the variables (units) or tighten the state and input bounds")


def _unwrap(model) -> tuple[LinearModel, np.ndarray | None]:
    """A :class:`LinearModel` and, for an ``MpcModel``, its M values."""
    if not isinstance(model, LinearModel) and hasattr(model, "model") and hasattr(model, "big_m_values"):
        return model.model, np.asarray(model.big_m_values(), float)
    return model, None


def binary_coefficients(model: LinearModel) -> np.ndarray:
    """``|a|`` of every integer column in a row (linear or quadratic) that also holds a continuous column:
    the amounts by which an integrality tolerance ``tol`` relaxes those rows, over ``tol``."""
    is_int = np.array(model.is_int, bool)
    if not is_int.any():
        return np.zeros(0)
    A = model.matrix().tocsr()
    entries = model.cache.get("mixed_binary_entries") if model.frozen else None
    if entries is None:  # a pattern property: kept for a frozen model, whose pattern never changes
        rows = np.repeat(np.arange(A.shape[0]), np.diff(A.indptr))
        on_int = is_int[A.indices]
        mixed = np.zeros(A.shape[0], bool)
        mixed[np.unique(rows[~on_int])] = True
        entries = on_int & mixed[rows]
        if model.frozen:
            model.cache["mixed_binary_entries"] = entries
    keep = entries & (A.data != 0)
    parts = [np.abs(A.data[keep])]
    for q in model.quad_rows:
        li = np.asarray(q.lin_idx, int)
        cont = (~is_int[li]).any() or (~is_int[np.asarray(q.q_row, int)]).any()
        if cont:
            sel = is_int[li] & (np.asarray(q.lin_val) != 0)
            parts.append(np.abs(np.asarray(q.lin_val, float)[sel]))
    return np.concatenate(parts)


def scaling_report(model, big_m: np.ndarray | None = None) -> dict:
    """``{"big_m": {min, max, count, source}, "coefficients": {min, max, ratio}, "warnings": [...]}`` of a
    :class:`LinearModel` or an ``MpcModel``; ``big_m`` defaults to the MpcModel's M values, else to
    :func:`binary_coefficients` (``source`` says which)."""
    model, own = _unwrap(model)
    A = model.matrix()
    mags = np.abs(A.data[A.data != 0])
    for q in model.quad_rows:
        mags = np.concatenate([mags, np.abs(q.q_val[q.q_val != 0]), np.abs(q.lin_val[q.lin_val != 0])])
    coef = {"min": float(mags.min()) if mags.size else 0.0, "max": float(mags.max()) if mags.size else 0.0}
    coef["ratio"] = coef["max"] / coef["min"] if coef["min"] > 0 else 0.0
    if big_m is not None:
        bm, source = np.asarray(big_m, float), "given"
    elif own is not None:
        bm, source = own, "encodings"
    else:
        bm, source = binary_coefficients(model), "binary coefficients"
    big = {"min": float(bm.min()) if bm.size else 0.0, "max": float(bm.max()) if bm.size else 0.0,
           "count": int(bm.size), "source": source}
    warnings = []
    if big["max"] > BIG_M_WARN:
        warnings.append(f"largest big-M is {big['max']:.3g} (> {BIG_M_WARN:g}): with the 1e-6 integrality "
                        f"tolerance a nearly-zero binary relaxes a row by up to {1e-6 * big['max']:.3g}; "
                        f"mmps solves it with integrality tolerance {TIGHT_INTEGRALITY:g}; rescale the variables "
                        "(units) or tighten the bounds")
    if coef["ratio"] > COEF_RATIO_WARN:
        warnings.append(f"matrix coefficients span {coef['min']:.3g} .. {coef['max']:.3g} (ratio "
                        f"{coef['ratio']:.3g} > {COEF_RATIO_WARN:g}); HiGHS may return wrong answers on badly "
                        "scaled big-M models (ERGO-Code/HiGHS#2866, #3296): rescale the variables or try --solver scip")
    return {"big_m": big, "coefficients": coef, "warnings": warnings}


def integrality_tolerance(model: LinearModel) -> float | None:
    """:data:`TIGHT_INTEGRALITY` when some binary coefficient in a mixed row exceeds :data:`BIG_M_WARN`
    (so ``1e-6 * M`` would exceed ``1e-2``), else ``None`` (keep the solver's default ``1e-6``)."""
    c = binary_coefficients(model)
    return TIGHT_INTEGRALITY if c.size and float(c.max()) > BIG_M_WARN else None


class Equilibrated:
    """A frozen linear model as a solver should see it: ``A~ = R A C``, ``c~ = C c``, column bounds
    ``/ C``, row bounds ``R``-scaled, so ``x = C x~`` and the objective is unchanged.

    ``R`` and ``C`` are powers of two (the scaling is exact in floating point) from a few rounds of
    geometric-mean equilibration over the nonzeros, ``r_i = 1 / sqrt(max_j |a~_ij| min_j |a~_ij|)`` and
    likewise per continuous column; integer columns keep ``C = 1`` (their bounds and integrality are
    those of the model) and rows over integer columns only keep ``R = 1`` (one-hot rows stay
    ``sum d = 1``). The pattern is fixed, so each step's :meth:`refresh` is a few vector
    products over the source's current values (M written by the tightener, bounds, reference).

    Rows are never scaled down (``R >= 1``), so a row the solver satisfies to its tolerance holds to
    that tolerance in the model's units (a row scaled by ``R < 1`` would be held to only ``1 / R``
    times it; docs/controller.md); a column scaled up by ``C`` has its bounds held to ``C`` times the tolerance,
    which the large-unit columns (forces in N) it is made for can take."""

    def __init__(self, source: LinearModel, rounds: int = 6):
        if not source.frozen:
            raise ValueError("internal: equilibrate a frozen model")
        if source.quad_rows:
            raise ValueError("internal: equilibration covers linear models (quadratic rows are not scaled)")
        self.source = source
        A = source.matrix()
        self.row_of = np.repeat(np.arange(A.shape[0]), np.diff(A.indptr))
        self.col, self.row = self._factors(A, np.asarray(source.is_int, bool), rounds)
        self.model = dataclasses.replace(source, _csr=A.copy(), cache={})
        self.refresh()

    def _factors(self, A, is_int: np.ndarray, rounds: int) -> tuple[np.ndarray, np.ndarray]:
        m, n = A.shape
        rows, cols, mag = self.row_of, A.indices, np.abs(A.data)
        keep = mag > 0
        integer_rows = np.ones(m, bool)  # rows over integer columns only (one-hot rows) stay as they are
        integer_rows[rows[~is_int[cols]]] = False
        rows, cols, logs = rows[keep], cols[keep], np.log2(mag[keep])
        lr, lc = np.zeros(m), np.zeros(n)
        for _ in range(rounds):
            v = logs + lr[rows] + lc[cols]
            step = -0.5 * (_reduce(np.maximum, rows, v, m, -np.inf) + _reduce(np.minimum, rows, v, m, np.inf))
            lr = np.maximum(lr + np.where(integer_rows, 0.0, step), 0.0)
            v = logs + lr[rows] + lc[cols]
            step = -0.5 * (_reduce(np.maximum, cols, v, n, -np.inf) + _reduce(np.minimum, cols, v, n, np.inf))
            lc += np.where(is_int, 0.0, step)
        return np.exp2(np.round(lc)), np.exp2(np.round(lr))

    def refresh(self) -> LinearModel:
        """The scaled model of the source's current values (in place; returned)."""
        s, t, C, R = self.source, self.model, self.col, self.row
        t.matrix().data[:] = s.data * R[self.row_of] * C[s.indices]
        t.lb, t.ub, t.cost = s.lb / C, s.ub / C, s.cost * C
        t.row_lo, t.row_hi = s.row_lo * R, s.row_hi * R
        return t

    def start(self, start: tuple | None) -> tuple | None:
        """A MIP start ``(index, values)`` in the scaled columns."""
        if start is None:
            return None
        idx = np.asarray(start[0])
        return idx, np.asarray(start[1], float) / self.col[idx]

    def unscale(self, x: np.ndarray | None) -> np.ndarray | None:
        """A scaled solution vector in the model's columns (``x = C x~``)."""
        return None if x is None else np.asarray(x, float) * self.col


def _reduce(op, index: np.ndarray, values: np.ndarray, size: int, empty: float) -> np.ndarray:
    """``op`` of ``values`` grouped by ``index`` (``0`` where a group is empty)."""
    out = np.full(size, empty)
    op.at(out, index, values)
    return np.where(np.isfinite(out), out, 0.0)
