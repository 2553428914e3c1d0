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
