"""Accuracy against mode count: fit each state with several ``(P+, P-)`` (on the same mirrored
training set as :func:`mmps.fit.pipeline.fit_hybrid_model`) and measure one-step errors."""

from __future__ import annotations

import time

import numpy as np

from mmps.fit.model import add_identity
from mmps.fit.regress import MmpsRegressor

COUNTS = ((1, 1), (2, 1), (2, 2), (3, 2), (3, 3), (4, 2), (4, 4))


def sweep_modes(ctx, grid: str, counts=COUNTS) -> list[dict]:
    """Rows ``{state, modes, T_rmse_pct, T_max_pct, man_rmse_pct, man_max_pct, seconds}``."""
    s = ctx.settings
    train = ctx.grid(grid, s.samples, s.seed)
    Z, Xn = ctx.mirrored(train.Z, train.Xn)
    test = ctx.grid("T", s.test_samples, s.seed + 1000)
    MZ, MXn = ctx.maneuver_samples()
    rows = []
    for i, name in enumerate(ctx.states):
        for p, m in counts:
            t0 = time.perf_counter()
            reg = MmpsRegressor(p, m, n_restarts=s.restarts, random_state=s.seed + i, space=ctx.problem.space)
            reg.fit(Z, Xn[:, i] - Z[:, i])
            k = add_identity(reg.kripfganz_, i)
            sec = time.perf_counter() - t0
            eT = k.evaluate(test.Z) - test.Xn[:, i]
            eM = k.evaluate(MZ) - MXn[:, i] if len(MZ) else np.zeros(1)
            span = ctx.span[i]
            rows.append({"state": name, "modes": f"{p}+{m}", "seconds": round(sec, 2),
                         "T_rmse_pct": float(100 * np.sqrt(np.mean(eT ** 2)) / span),
                         "T_max_pct": float(100 * np.abs(eT).max() / span),
                         "man_rmse_pct": float(100 * np.sqrt(np.mean(eM ** 2)) / span),
                         "man_max_pct": float(100 * np.abs(eM).max() / span)})
    return rows
