"""Closed-loop metrics (DESIGN.md section 3).

Relative tracking error per step, in percent:
``e(k) = 100 * ||D (x(k) - x_ref(k))||_2 / ||D x_ref(k)||_2`` with ``D = diag(1 / max(|lo_i|, |hi_i|))``
the inverse of the state bound magnitudes. Where ``||D x_ref(k)||_2`` is (numerically) zero, e.g. a
regulation to the origin, the denominator is 1: the error is then the scaled absolute error in percent.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from typing import Any

import numpy as np

#: below this the reference is treated as zero and the error is absolute (denominator 1)
ZERO_REFERENCE = 1e-9


def state_scaling(lo: Sequence[float], hi: Sequence[float]) -> np.ndarray:
    """``D_ii = 1 / max(|lo_i|, |hi_i|)`` (1 where both bounds are 0 or infinite)."""
    mag = np.maximum(np.abs(np.asarray(lo, float)), np.abs(np.asarray(hi, float)))
    ok = np.isfinite(mag) & (mag > 0)
    return np.where(ok, 1.0 / np.where(ok, mag, 1.0), 1.0)


def tracking_error(x: np.ndarray, x_ref: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """``e(k)`` in percent for rows ``x[k]``, ``x_ref[k]`` (also works for single vectors)."""
    x, x_ref = np.atleast_2d(x), np.atleast_2d(x_ref)
    num = np.linalg.norm((x - x_ref) * scale, axis=1)
    den = np.linalg.norm(x_ref * scale, axis=1)
    den = np.where(den > ZERO_REFERENCE, den, 1.0)
    return 100.0 * num / den


def summarize(
    errors: Sequence[float],
    step_times: Sequence[float],
    fallbacks: Sequence[bool],
    violated: Sequence[bool],
    statuses: Sequence[str],
    solve_times: Sequence[float] | None = None,
    restricted: Sequence[bool] | None = None,
) -> dict[str, Any]:
    """Mean / max error; mean / median / p95 / max step time; fallback and violation counts; with
    ``restricted``, how many steps an inexact lever solved (their optimum is the restricted problem's)."""
    e = np.asarray(errors, float)
    t = np.asarray(step_times, float)

    def stat(a: np.ndarray, f) -> float:
        return float(f(a)) if a.size else float("nan")

    out: dict[str, Any] = {
        "steps": int(e.size),
        "error_mean": stat(e, np.mean),
        "error_max": stat(e, np.max),
        "time_mean": stat(t, np.mean),
        "time_median": stat(t, np.median),
        "time_p95": stat(t, lambda a: np.percentile(a, 95)),
        "time_max": stat(t, np.max),
        "fallbacks": int(np.sum(np.asarray(fallbacks, bool))),
        "violations": int(np.sum(np.asarray(violated, bool))),
        "statuses": dict(sorted(Counter(statuses).items())),
    }
    if solve_times is not None:
        s = np.asarray(solve_times, float)
        out["solve_time_median"] = stat(s, np.median)
    if restricted is not None:
        out["restricted"] = int(np.sum(np.asarray(restricted, bool)))
    return out
