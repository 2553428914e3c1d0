"""Closed-loop anchors for grid C: the states and applied inputs of closed loops on the maneuvers.

``closed_loop_anchors(spec, runs)`` runs each ``(controller, maneuver, mu)`` of ``runs`` (``mu = None``:
the spec's friction) over the whole maneuver and stacks the rows ``(x_k, u_k)``; with deterministic
controllers (no time budget) the rows, and so every fit on them, are deterministic.
"""

from __future__ import annotations

from collections.abc import Sequence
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
