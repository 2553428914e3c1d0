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
    rows = np.repeat(np.arange(A.shape[0]), np.diff(A.indptr))
    on_int = is_int[A.indices]
    mixed = np.zeros(A.shape[0], bool)
    mixed[np.unique(rows[~on_int])] = True
    keep = on_int & mixed[rows] & (A.data != 0)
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
