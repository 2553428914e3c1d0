"""Writers of a closed loop: the trajectory as CSV and a JSON summary.

CSV: one row per time ``k = 0..K``: ``k, t``, the states ``x(k)``, the reference ``ref_<s> = x_ref(k)``,
``error`` (``e(k)`` in percent; ``e(0)`` is not part of the metrics), then for the step taken at ``k``
(empty in the last row): inputs ``u(k)``, ``status``, ``fallback``, ``objective``, ``gap``,
``solve_time``, ``step_time`` (s), the true constraint values ``c_<name>``, ``violated``, the active
modes of the applied first step (``modes``) and, for a controller with soft terms, each term's l1
violation at that step in its plan (``soft_<name>``).
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from mmps.mpc.result import LoopResult


def write_csv(result: LoopResult, path: str | Path) -> Path:
    """Write the trajectory (see the module docstring); returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    sn, un, cn = result.state_names, result.input_names, result.constraint_names
    header = (["k", "t"] + sn + [f"ref_{s}" for s in sn] + ["error"] + un
              + ["status", "fallback", "objective", "gap", "solve_time", "step_time"]
              + [f"c_{c}" for c in cn] + ["violated", "modes"])
    soft = list(dict.fromkeys(name for r in result.records for name in r.result.info.get("soft", {})))
    header += [f"soft_{name}" for name in soft]
    errors = [result.initial_error] + [r.error for r in result.records]
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for k in range(len(result.states)):
            row: list[Any] = [k, _num(result.times[k])] + [_num(v) for v in result.states[k]]
            row += [_num(v) for v in result.reference[k]] + [_num(errors[k])]
            if k < len(result.records):
                r = result.records[k]
                s = r.result
                row += [_num(v) for v in r.u] + [s.status, int(s.fallback), _num(s.objective), _num(s.gap),
                                                 _num(s.solve_time), _num(r.step_time)]
                row += [_num(v) for v in r.constraints] + [int(r.violated), _modes_text(s.modes)]
                given = s.info.get("soft", {})
                row += [_num(given[name]) if name in given else "" for name in soft]
            else:
                row += [""] * (len(un) + 6 + len(cn) + 2 + len(soft))
            w.writerow(row)
    return path


def summary(result: LoopResult) -> dict[str, Any]:
    """The JSON-ready summary: identification, settings, metrics and model builds."""
    return _clean({
        "problem": result.problem, "controller": result.controller, "horizon": result.horizon,
        "steps": len(result.records), "builds": result.builds, "settings": result.settings,
        "metrics": result.metrics,
        "fallback_steps": [r.k for r in result.records if r.result.fallback],
        "violation_steps": [r.k for r in result.records if r.violated],
        # solver messages of the steps that did not end at an optimum (or fell back)
        "messages": {str(r.k): r.result.message for r in result.records if r.result.message and _notable(r)},
    })


def _notable(r) -> bool:
    return r.result.fallback or r.result.status not in ("optimal", "locally_optimal")


def write_json(result: LoopResult, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(summary(result), indent=2, sort_keys=False) + "\n")
    return path


def _modes_text(modes: dict[str, Any]) -> str:
    """``x1:2/0 x2:1/1``: the ``(+, -)`` modes of the first plan step per function."""
    parts = []
    for name, seq in modes.items():
        first = seq[0] if isinstance(seq, list | tuple) and seq and isinstance(seq[0], list | tuple) else seq
        if isinstance(first, list | tuple):
            parts.append(f"{name}:" + "/".join(str(int(i)) for i in first))
        else:
            parts.append(f"{name}:{first}")
    return " ".join(parts)


def _num(v: Any) -> Any:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return v
    return "" if math.isnan(f) else repr(f) if not f.is_integer() else str(int(f)) if abs(f) < 1e15 else repr(f)


def _clean(obj: Any) -> Any:
    """JSON-safe copy: numpy scalars and arrays to Python, NaN/inf to None."""
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_clean(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _clean(obj.tolist())
    if isinstance(obj, np.generic):
        obj = obj.item()
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj
