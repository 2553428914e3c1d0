"""Result objects of the MPC layer: one solve (:class:`StepResult`), one closed-loop step
(:class:`StepRecord`) and a whole closed loop (:class:`LoopResult`).

Conventions: a plan over the horizon ``Np`` holds the inputs ``u(k), ..., u(k+Np-1)`` (``u_plan``,
shape ``(Np, m)``) and the predicted states ``x(k+1), ..., x(k+Np)`` (``x_plan``, shape ``(Np, n)``),
aligned with the reference window ``x_ref(k+1), ..., x_ref(k+Np)`` of :meth:`Reference.window`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

#: the one status vocabulary of the solver back ends
STATUSES = ("optimal", "locally_optimal", "infeasible", "time_limit_feasible", "time_limit_infeasible", "error")
#: statuses whose plan is applied; any other status makes the controller fall back to the shifted plan
USABLE = frozenset({"optimal", "locally_optimal", "time_limit_feasible"})


@dataclass
class StepResult:
    """What a controller returns for one control step.

    ``status`` is the solver's status of this step's solve; ``fallback`` is True when the plan is the
    shifted previous plan (the solve failed, timed out without an incumbent, or raised) rather than a
    new solution. ``solve_time`` is the solver's own wall time (s) summed over all its solves in this
    step; ``modes`` names the active modes of the applied plan (hybrid controllers), e.g.
    ``{"x1": [(0, 1), ...]}`` with one ``(+mode, -mode)`` pair per horizon step.
    """

    u_plan: np.ndarray
    x_plan: np.ndarray
    status: str
    objective: float = float("nan")
    gap: float = float("nan")
    modes: dict[str, Any] = field(default_factory=dict)
    solve_time: float = 0.0
    fallback: bool = False
    message: str = ""
    info: dict[str, Any] = field(default_factory=dict)

    @property
    def u(self) -> np.ndarray:
        """The input applied now, ``u(k) = u_plan[0]``."""
        return self.u_plan[0]


@dataclass
class StepRecord:
    """One control step of a closed loop: measured ``x(k)``, applied ``u(k)``, next state ``x(k+1)``."""

    k: int
    time: float
    x: np.ndarray
    u: np.ndarray
    x_next: np.ndarray
    x_ref_next: np.ndarray
    error: float
    step_time: float
    result: StepResult
    constraints: np.ndarray
    violated: bool


@dataclass
class LoopResult:
    """A whole closed loop: arrays over the steps and the metrics (see :func:`mmps.mpc.metrics.summarize`).

    ``states`` has ``K + 1`` rows ``x(0..K)``, ``inputs`` ``K`` rows, ``reference`` ``x_ref(0..K)``;
    ``errors[k]`` is the relative tracking error of ``x(k+1)`` against ``x_ref(k+1)`` in percent.
    """

    problem: str
    controller: str
    horizon: int
    state_names: list[str]
    input_names: list[str]
    constraint_names: list[str]
    times: np.ndarray
    states: np.ndarray
    inputs: np.ndarray
    reference: np.ndarray
    records: list[StepRecord]
    metrics: dict[str, Any]
    builds: int
    settings: dict[str, Any] = field(default_factory=dict)
    initial_error: float = float("nan")

    @property
    def errors(self) -> np.ndarray:
        return np.array([r.error for r in self.records])

    @property
    def step_times(self) -> np.ndarray:
        return np.array([r.step_time for r in self.records])

    @property
    def statuses(self) -> list[str]:
        return [r.result.status for r in self.records]

    @property
    def fallbacks(self) -> np.ndarray:
        return np.array([r.result.fallback for r in self.records], dtype=bool)

    @property
    def constraint_values(self) -> np.ndarray:
        """``(K, c)`` values of the plant's true constraints at ``(x(k), u(k))``."""
        c = len(self.constraint_names)
        return np.array([r.constraints for r in self.records]).reshape(len(self.records), c)
