"""Closed-loop anchors for grid C: the states and applied inputs of closed loops on the maneuvers.

``closed_loop_anchors(spec, runs)`` runs each ``(controller, maneuver, mu)`` of ``runs`` (``mu = None``:
the spec's friction) over the whole maneuver and stacks the rows ``(x_k, u_k)``; with deterministic
controllers (no time budget) the rows, and so every fit on them, are deterministic. They follow the
controllers, so a fit that must not move with them reads its rows from a file (``write_anchors`` /
``read_anchors``, ``mmps fit --save-anchors`` / ``--anchors-file``).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from mmps.spec.problem import Problem

#: the default anchor runs: where NL-1 and T-BMP drive on every maneuver, ideal and at mu = 0.7
DEFAULT_RUNS = tuple((c, m, mu) for c in ("NL-1", "T-BMP") for mu in (None, 0.7) for m in (1, 2, 3, 4, 5))


def closed_loop_anchors(spec: str, runs: Sequence[tuple[str, int, float | None]] = DEFAULT_RUNS,
                        horizon: int | None = None, problem: Problem | None = None,
                        **options: Any) -> np.ndarray:
    """Rows ``(x_k, u_k)`` of the closed loops ``runs`` (``options`` go to the MILP controllers)."""
    from mmps.bench.runner import maneuver_reference
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller, make_plant
    from mmps.spec import load
    from mmps.system import System
    from mmps.system.maneuvers import STEPS

    problem = problem or load(spec)
    system = System.from_problem(problem)
    rows = []
    for name, maneuver, mu in runs:
        ref = maneuver_reference(spec, maneuver)
        target = problem.controllers[name].target
        ctrl = make_controller(problem, name, horizon, system=system, **(options if target == "milp" else {}))
        res = closed_loop(problem, ctrl, make_plant(problem, mu=mu, system=system), ref, STEPS,
                          x0=ref.states[0])
        rows.append(np.hstack([res.states[:-1], res.inputs]))
    return np.vstack(rows)


def anchor_digest(anchors: np.ndarray) -> str:
    """SHA-256 (first 16 hex digits) of the anchor rows as float64, C order: what a fit file records."""
    import hashlib

    return hashlib.sha256(np.ascontiguousarray(anchors, dtype=np.float64).tobytes()).hexdigest()[:16]


def write_anchors(path: str | Path, anchors: np.ndarray, names: Sequence[str]) -> None:
    """The anchor rows as CSV: a header of the state and input ``names``, one row per ``(x_k, u_k)`` (17
    significant digits: reading them back gives the same floats)."""
    lines = [",".join(names)] + [",".join(f"{v:.17g}" for v in row) for row in np.asarray(anchors, float)]
    Path(path).write_text("\n".join(lines) + "\n")


def read_anchors(path: str | Path, names: Sequence[str]) -> np.ndarray:
    """Anchor rows from a CSV of :func:`write_anchors` (columns in any order, every name required); errors
    name the file, the line and the column."""
    import csv

    from mmps.errors import MmpsError

    p = Path(path)
    if not p.is_file():
        raise MmpsError(f"--anchors-file {p}: no such file")
    rows = list(csv.reader(p.read_text().splitlines()))
    if not rows:
        raise MmpsError(f"{p}: empty (expected a header {','.join(names)} and rows of numbers)")
    header = [c.strip() for c in rows[0]]
    missing = [n for n in names if n not in header]
    if missing or len(set(header)) != len(header):
        raise MmpsError(f"{p}: line 1: expected the columns {', '.join(names)} once each, found {', '.join(header)}")
    index = [header.index(n) for n in names]
    out = np.empty((len(rows) - 1, len(names)))
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise MmpsError(f"{p}: line {i}: {len(row)} values, expected {len(header)}")
        for j, (name, k) in enumerate(zip(names, index, strict=True)):
            try:
                out[i - 2, j] = float(row[k])
            except ValueError:
                raise MmpsError(f"{p}: line {i}, column {name!r}: expected a number") from None
            if not np.isfinite(out[i - 2, j]):
                raise MmpsError(f"{p}: line {i}, column {name!r}: expected a finite number")
    if not len(out):
        raise MmpsError(f"{p}: no anchor rows after the header")
    return out
