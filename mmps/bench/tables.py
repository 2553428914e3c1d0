"""Tables from the results store: one flat row per run, and the aggregates the paper plots.

Summary boxes (the paper's Fig. comp), per controller over a scenario's successful runs: the mean
point is (mean of the runs' mean step times, mean of the runs' mean errors); the box spans the
runs' mean step times and the runs' mean errors (min to max). This reading reproduces the paper's
disturbance times exactly from its per-maneuver bars (e.g. NL-1: mean 2.43 s, range 0.39-7.33 s).
"""

from __future__ import annotations

import csv
from collections import defaultdict
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from mmps.bench.store import Row

RUN_COLUMNS = [
    "scenario", "controller", "target", "backend", "preset", "maneuver", "horizon", "mu", "disturbance",
    "peak_acceleration", "peak_acceleration_ref", "steps", "time_limit", "status", "error_mean", "error_max",
    "time_mean", "time_p95", "time_max", "fallbacks", "violations", "build_time", "wall_time", "code_version",
    "spec_hash", "failure",
]


def target_of(row: Row) -> str:
    """``nlp``, ``milp`` or ``miqcp``: as the run reports it, else from the paper's naming."""
    t = row.metrics.get("target")
    if t:
        return str(t)
    name = row.config.controller
    if name.startswith("NL"):
        return "nlp"
    if name.endswith(("RMP", "BMP")):
        return "milp"
    if name.endswith(("REL", "BEL")):
        return "miqcp"
    return "other"


def flat(row: Row) -> dict[str, Any]:
    c, m = row.config, row.metrics
    return {
        "scenario": c.scenario, "controller": c.controller, "target": target_of(row), "backend": m.get("backend"),
        "preset": c.preset,
        "maneuver": c.maneuver,
        "horizon": c.horizon, "mu": c.mu,
        "disturbance": None if c.disturbance is None else "mu={2:g} on [{0:g},{1:g})T".format(*c.disturbance),
        "peak_acceleration": c.peak_acceleration, "peak_acceleration_ref": m.get("peak_acceleration_ref"),
        "steps": m.get("steps", c.steps), "time_limit": c.time_limit, "status": row.status,
        **{k: m.get(k) for k in ("error_mean", "error_max", "time_mean", "time_p95", "time_max", "fallbacks",
                                  "violations", "build_time")},
        "wall_time": row.wall_time, "code_version": row.code_version, "spec_hash": row.spec_hash,
        "failure": (row.error or "").splitlines()[0] if row.error else None,
    }


def write_csv(path: Path, rows: Iterable[dict[str, Any]], columns: list[str]) -> Path:
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: _fmt(r.get(k)) for k in columns})
    return path


def _fmt(v: Any) -> Any:
    if isinstance(v, float):
        return f"{v:.6g}"
    return "" if v is None else v


def ok_rows(rows: Iterable[Row]) -> list[Row]:
    return [r for r in rows if r.status == "ok" and r.metrics.get("error_mean") is not None]


def summary_boxes(rows: Iterable[Row]) -> dict[str, dict[str, Any]]:
    """Per controller: ``time_mean``, ``err_mean``, ``time_range``, ``err_range``, ``runs`` (see module doc)."""
    by: dict[str, list[Row]] = defaultdict(list)
    for r in ok_rows(rows):
        by[r.config.controller].append(r)
    out = {}
    for name, rs in by.items():
        t = np.array([r.metrics["time_mean"] for r in rs], float)
        e = np.array([r.metrics["error_mean"] for r in rs], float)
        out[name] = {"time_mean": float(t.mean()), "err_mean": float(e.mean()),
                     "time_range": (float(t.min()), float(t.max())), "err_range": (float(e.min()), float(e.max())),
                     "runs": len(rs)}
    return out


def mean_time_by_maneuver(rows: Iterable[Row]) -> dict[str, dict[int, float]]:
    """``{controller: {maneuver: mean step time}}`` (mean over the runs of that maneuver)."""
    acc: dict[str, dict[int, list[float]]] = defaultdict(lambda: defaultdict(list))
    for r in ok_rows(rows):
        acc[r.config.controller][r.config.maneuver].append(r.metrics["time_mean"])
    return {c: {m: float(np.mean(v)) for m, v in sorted(d.items())} for c, d in acc.items()}


def curves(rows: Iterable[Row], x: str, metric: str) -> dict[tuple[int, str], tuple[list[float], list[float]]]:
    """``{(maneuver, controller): (xs, ys)}`` sorted by ``x`` (``horizon``, ``mu`` or ``peak_acceleration``;
    for the latter the reference's achieved peak is the abscissa when the run reports it)."""
    acc: dict[tuple[int, str], list[tuple[float, float]]] = defaultdict(list)
    for r in ok_rows(rows):
        if x == "peak_acceleration":
            xv = r.metrics.get("peak_acceleration_ref") or r.config.peak_acceleration
        else:
            xv = getattr(r.config, x)
        y = r.metrics.get(metric)
        if xv is None or y is None:
            continue
        acc[(r.config.maneuver, r.config.controller)].append((float(xv), float(y)))
    return {k: ([p[0] for p in sorted(v)], [p[1] for p in sorted(v)]) for k, v in acc.items()}


def markdown(header: list[str], body: list[list[Any]]) -> str:
    """A GitHub-flavoured markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    for row in body:
        lines.append("| " + " | ".join(_cell(v) for v in row) + " |")
    return "\n".join(lines)


def _cell(v: Any) -> str:
    if v is None:
        return "–"
    if isinstance(v, float):
        return f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}"
    return str(v)
