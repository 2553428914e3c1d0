"""Ranges of big-M values and matrix coefficients, with warnings past thresholds.

HiGHS is known to return wrong answers on badly scaled big-M models (ERGO-Code/HiGHS#2866, #3296):
with the integrality tolerance ``1e-6`` (``mip_feasibility_tolerance``), a binary at ``1e-6`` relaxes a
row by ``1e-6 * M``, and a wide coefficient range makes the LP's tolerances relative to the wrong scale.
"""

from __future__ import annotations

import numpy as np

from mmps.encode.model import LinearModel

#: warn when some M exceeds this (1e-6 integrality tolerance times M = 1e-2 of slack)
BIG_M_WARN = 1e4
#: warn when max |a| / min |a| over the nonzero matrix coefficients exceeds this
COEF_RATIO_WARN = 1e7


def scaling_report(model: LinearModel, big_m: np.ndarray | None = None) -> dict:
    """``{"big_m": {min, max, count}, "coefficients": {min, max, ratio}, "warnings": [...]}``."""
    A = model.matrix()
    mags = np.abs(A.data[A.data != 0])
    for q in model.quad_rows:
        mags = np.concatenate([mags, np.abs(q.q_val[q.q_val != 0]), np.abs(q.lin_val[q.lin_val != 0])])
    coef = {"min": float(mags.min()) if mags.size else 0.0, "max": float(mags.max()) if mags.size else 0.0}
    coef["ratio"] = coef["max"] / coef["min"] if coef["min"] > 0 else 0.0
    bm = np.asarray(big_m if big_m is not None else [], float)
    big = {"min": float(bm.min()) if bm.size else 0.0, "max": float(bm.max()) if bm.size else 0.0,
           "count": int(bm.size)}
    warnings = []
    if big["max"] > BIG_M_WARN:
        warnings.append(f"largest big-M is {big['max']:.3g} (> {BIG_M_WARN:g}): with the 1e-6 integrality "
                        f"tolerance a nearly-zero binary relaxes a row by up to {1e-6 * big['max']:.3g}; "
                        "rescale the variables (units) or tighten the bounds")
    if coef["ratio"] > COEF_RATIO_WARN:
        warnings.append(f"matrix coefficients span {coef['min']:.3g} .. {coef['max']:.3g} (ratio "
                        f"{coef['ratio']:.3g} > {COEF_RATIO_WARN:g}); HiGHS may return wrong answers on badly "
                        "scaled big-M models (ERGO-Code/HiGHS#2866, #3296): rescale the variables or try --solver scip")
    return {"big_m": big, "coefficients": coef, "warnings": warnings}
