"""The controller contract and the shifted-plan fallback shared by every MPC controller.

A :class:`Controller` is built once (``builds`` counts the model builds) and then, per control step,
``step(k, x_measured, ref_window) -> StepResult``. :class:`PlanController` implements ``step`` for
controllers that solve an optimization problem: it passes the shifted previous plan as the warm start
and, when the solve fails (status not in :data:`USABLE`, non-finite values, or a solver exception),
returns the shifted previous plan instead and marks ``fallback=True`` (the paper's strategy, after
Chowdhri et al. 2021). A failed step never raises.
"""

from __future__ import annotations

import time
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from mmps.errors import MmpsError
from mmps.mpc.result import USABLE, StepResult


@runtime_checkable
class Controller(Protocol):
    """What the closed loop needs from a controller."""

    name: str
    horizon: int
    builds: int

    def reset(self) -> None:
        """Forget the previous plan (start of a closed loop); keeps the built model."""

    def step(self, k: int, x_measured: np.ndarray, ref_window: np.ndarray) -> StepResult:
        """Plan from ``x(k) = x_measured`` to track ``ref_window = x_ref(k+1..k+Np)`` (shape ``(Np, n)``)."""


@dataclass
class Plan:
    """A plan ``u(k..k+Np-1)``, ``x(k+1..k+Np)`` (the warm start / fallback currency)."""

    u: np.ndarray
    x: np.ndarray

    def shifted(self) -> Plan:
        """Drop the first step and repeat the last: ``u(k+1..k+Np-1), u(k+Np-1)``, same for ``x``."""
        return Plan(shift(self.u), shift(self.x))


def shift(a: np.ndarray) -> np.ndarray:
    """``[a_1, ..., a_{N-1}, a_{N-1}]`` for rows ``a_0..a_{N-1}``."""
    a = np.asarray(a, float)
    return np.vstack([a[1:], a[-1:]]) if len(a) > 1 else a.copy()


class PlanController(ABC):
    """Base of the optimization-based controllers: warm start and fallback around :meth:`solve`.

    Subclasses implement :meth:`solve` returning a :class:`StepResult` (``fallback`` ignored) and
    increment ``self.builds`` when they build their model.
    """

    #: exceptions of a solve that are turned into status ``error`` (anything else is a bug and raises)
    SOLVE_ERRORS: tuple[type[BaseException], ...] = (MmpsError, RuntimeError, ArithmeticError)

    def __init__(self, name: str, horizon: int, u_hold: np.ndarray):
        self.name = name
        self.horizon = int(horizon)
        self.builds = 0
        self.u_hold = np.asarray(u_hold, float)
        self.previous: Plan | None = None

    def reset(self) -> None:
        self.previous = None

    def warm_start(self, x_measured: np.ndarray) -> Plan | None:
        """The shifted previous plan, or None at the first step."""
        return None if self.previous is None else self.previous.shifted()

    @abstractmethod
    def solve(self, k: int, x0: np.ndarray, ref_window: np.ndarray, warm: Plan | None) -> StepResult:
        """Solve the MPC problem at step ``k`` from ``x0``; ``warm`` is the shifted previous plan."""

    def step(self, k: int, x_measured: np.ndarray, ref_window: np.ndarray) -> StepResult:
        x0 = np.asarray(x_measured, float)
        ref = np.asarray(ref_window, float)
        warm = self.warm_start(x0)
        t0 = time.perf_counter()
        try:
            res = self.solve(k, x0, ref, warm)
        except self.SOLVE_ERRORS as exc:
            res = StepResult(np.empty((0, 0)), np.empty((0, 0)), "error", message=f"{type(exc).__name__}: {exc}",
                             solve_time=time.perf_counter() - t0)
        if res.status in USABLE and _plan_ok(res, self.horizon, self.u_hold.size):
            res.fallback = False
            self.previous = Plan(np.asarray(res.u_plan, float), np.asarray(res.x_plan, float))
            return res
        return self._fallback(res, x0, warm)

    def _fallback(self, failed: StepResult, x0: np.ndarray, warm: Plan | None) -> StepResult:
        """Apply the shifted previous plan; at the first step, hold ``u_hold`` and predict ``x0``."""
        if warm is None:
            warm = Plan(np.tile(self.u_hold, (self.horizon, 1)), np.tile(x0, (self.horizon, 1)))
            why = "no previous plan: holding the default input"
        else:
            why = "using the shifted previous plan"
        self.previous = warm
        msg = f"{failed.status}: {why}" + (f" ({failed.message})" if failed.message else "")
        return StepResult(warm.u.copy(), warm.x.copy(), failed.status, objective=failed.objective, gap=failed.gap,
                          solve_time=failed.solve_time, fallback=True, message=msg, info=failed.info)


def _plan_ok(res: StepResult, horizon: int, m: int) -> bool:
    u = np.asarray(res.u_plan, float)
    x = np.asarray(res.x_plan, float)
    return u.shape[0] == horizon and u.ndim == 2 and u.shape[1] == m and x.shape[0] == horizon \
        and bool(np.all(np.isfinite(u))) and bool(np.all(np.isfinite(x)))
