"""Fit an MMPS prediction model ``x_s+ ~ f_s(x, u)`` per state, and measure its one-step error.

Each state is fitted on its *increment* ``d_s(z) = F_s(z) - x_s`` (small and smooth next to ``x_s``
itself), and ``x_s`` is added back exactly: ``x_s + max(phi+) - max(phi-) = max(phi+ + x_s) - max(phi-)``,
i.e. the coefficient of ``x_s`` in every ``+`` mode grows by one.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from mmps.expr import Kripfganz, ModeSet, Space
from mmps.fit.regress import MmpsRegressor


def fit_model(Z: np.ndarray, Xn: np.ndarray, space: Space, states: list[str],
              counts: Mapping[str, tuple[int, int]], n_restarts: int = 10, max_iter: int = 50,
              seed: int = 0, progress: Callable | None = None) -> dict[str, Kripfganz]:
    """One Kripfganz form per state from samples ``Z = (x, u)`` and successors ``Xn``."""
    out: dict[str, Kripfganz] = {}
    for s, name in enumerate(states):
        p, m = counts[name]
        reg = MmpsRegressor(p, m, n_restarts=n_restarts, max_iter=max_iter, random_state=seed + s, space=space)
        reg.fit(Z, Xn[:, s] - Z[:, s])
        out[name] = add_identity(reg.kripfganz_, s)
        if progress is not None:
            progress(name)
    return out


def add_identity(k: Kripfganz, index: int) -> Kripfganz:
    """``z_index + k(z)`` in Kripfganz form (exact: the ``+`` modes gain ``z_index``)."""
    A = np.array(k.plus.A)
    A[:, index] += 1.0
    return Kripfganz(ModeSet(k.space, A, k.plus.b), k.minus)


@dataclass(frozen=True)
class ModelErrors:
    """One-step errors per state, in state units and as a share of the state's range ``hi - lo``."""

    states: list[str]
    rmse: np.ndarray
    max_abs: np.ndarray
    span: np.ndarray
    n: int

    @property
    def rmse_pct(self) -> np.ndarray:
        return 100 * self.rmse / self.span

    @property
    def max_pct(self) -> np.ndarray:
        return 100 * self.max_abs / self.span

    def as_dict(self) -> dict:
        return {s: {"rmse": float(self.rmse[i]), "max": float(self.max_abs[i]),
                    "rmse_pct": float(self.rmse_pct[i]), "max_pct": float(self.max_pct[i])}
                for i, s in enumerate(self.states)} | {"n": self.n}


def model_errors(model: Mapping[str, Kripfganz], Z: np.ndarray, Xn: np.ndarray, states: list[str],
                 span: np.ndarray) -> ModelErrors:
    """RMSE and max error of ``f_s(z)`` against the true successors ``Xn[:, s]``."""
    E = np.column_stack([model[s].evaluate(Z) - Xn[:, i] for i, s in enumerate(states)])
    return ModelErrors(list(states), np.sqrt((E ** 2).mean(axis=0)), np.abs(E).max(axis=0),
                       np.asarray(span, float), len(Z))


def gain_sign_errors(model: Mapping[str, Kripfganz], Z: np.ndarray, step: Callable[[np.ndarray, np.ndarray],
                     np.ndarray], states: list[str], inputs: list[str], u_lo: np.ndarray, u_hi: np.ndarray,
                     share: float = 0.1, tol: float = 1e-3) -> dict[str, dict[str, float]]:
    """Per state ``s`` and input ``u``, the % of points ``z`` of ``Z`` where the model's one-step response to
    ``u + h`` (``h`` = ``share`` of ``u``'s range, kept inside its box) does not have the sign of the true one.

    Only points where the true change ``F_s(z + h e_u) - F_s(z)`` exceeds ``tol`` times the state's range
    ``max - min`` over ``Z`` count, and only an opposite sign is wrong (a model without the input there, change
    0, is not). A model can fit one-step errors well and still get an input's gain wrong where a controller
    steers with it."""
    nx = len(states)
    base = step(Z[:, :nx], Z[:, nx:])
    at_z = {s: model[s].evaluate(Z) for s in states}
    span = np.maximum(Z[:, :nx].max(axis=0) - Z[:, :nx].min(axis=0), 1e-12)
    out: dict[str, dict[str, float]] = {s: {} for s in states}
    for j, u in enumerate(inputs):
        h = share * (u_hi[j] - u_lo[j])
        Zp = Z.copy()
        up = Z[:, nx + j] + h
        Zp[:, nx + j] = np.where(up <= u_hi[j], up, Z[:, nx + j] - h)  # at the top of the box, step down
        sign = np.where(up <= u_hi[j], 1.0, -1.0)
        true = sign[:, None] * (step(Zp[:, :nx], Zp[:, nx:]) - base)
        for i, s in enumerate(states):
            mod = sign * (model[s].evaluate(Zp) - at_z[s])
            clear = np.abs(true[:, i]) > tol * span[i]
            wrong = mod[clear] * true[clear, i] < 0
            out[s][u] = float(100 * wrong.mean()) if clear.any() else float("nan")
    return out
