"""What every back end shares: the status vocabulary, the :class:`Solution`, options, capabilities.

Statuses (one vocabulary for all solvers):

- ``optimal``: a global optimum (within the relative MIP gap for MILP/MIQCP);
- ``locally_optimal``: a local optimum of an NLP (IPOPT);
- ``infeasible``: proven infeasible (or, for an NLP, the solver converged to a point of local infeasibility);
- ``time_limit_feasible``: a limit was hit with a feasible incumbent (``Solution.x`` is that incumbent);
- ``time_limit_infeasible``: a limit was hit without any feasible point (``Solution.x`` is ``None``);
- ``error``: anything else (numerical trouble, unbounded, solver failure); ``message`` says which.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mmps.errors import SolverError

STATUSES = ("optimal", "locally_optimal", "infeasible", "time_limit_feasible", "time_limit_infeasible", "error")
#: statuses with a usable solution vector
HAS_SOLUTION = ("optimal", "locally_optimal", "time_limit_feasible")


@dataclass
class Solution:
    """A back end's answer: ``x`` (model columns / NLP decision vector, ``None`` without a solution),
    ``objective``, ``status`` (see :data:`STATUSES`), relative ``gap``, wall ``time`` in seconds,
    branch-and-bound ``nodes`` and the solver's own status text in ``message``."""

    status: str
    x: np.ndarray | None = None
    objective: float = float("nan")
    gap: float = float("nan")
    time: float = float("nan")
    nodes: int = 0
    solver: str = ""
    message: str = ""
    info: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"internal: unknown status {self.status!r}")

    @property
    def has_solution(self) -> bool:
        return self.status in HAS_SOLUTION and self.x is not None


@dataclass(frozen=True)
class SolveOptions:
    """``time_limit`` (s), relative ``mip_gap``, ``threads`` (``None``: the solver's default);
    ``highs_options``: HiGHS option name -> value, set verbatim and winning over mmps's model-dependent
    choices (e.g. ``{"mip_feasibility_tolerance": 1e-6}`` keeps HiGHS's default integrality tolerance on a
    big-M model, ``{"presolve": "off"}``); ``scip_options``: SCIP parameter name -> value
    (``Model.setParam``), the same for SCIP. Each back end ignores the other's."""

    time_limit: float | None = None
    mip_gap: float | None = None
    threads: int | None = None
    verbose: bool = False
    highs_options: Mapping[str, Any] | None = None
    scip_options: Mapping[str, Any] | None = None

    def __post_init__(self) -> None:
        if self.time_limit is not None and not self.time_limit > 0:
            raise SolverError(f"time limit must be positive seconds, got {self.time_limit}")
        if self.mip_gap is not None and not 0 <= self.mip_gap < 1:
            raise SolverError(f"mip gap must be in [0, 1), got {self.mip_gap}")
        if self.threads is not None and not (isinstance(self.threads, int) and self.threads >= 1):
            raise SolverError(f"threads must be a positive integer, got {self.threads}")
        for what, opts in (("highs_options", self.highs_options), ("scip_options", self.scip_options)):
            if opts is not None and not (isinstance(opts, Mapping) and all(isinstance(k, str) for k in opts)):
                raise SolverError(f"{what} must map option names (str) to values, got {opts!r}")


def integrality_policy(model, user_options: Mapping[str, Any] | None, key: str) -> float | None:
    """The integrality tolerance mmps sets on a back end (option ``key``), or ``None`` to keep the
    solver's default: :func:`mmps.encode.scaling.integrality_tolerance` of the model as it is solved
    (its big-M coefficients now, e.g. after per-step tightening), unless the user sets ``key``.
    Every back end and every controller path applies this one rule (docs/solvers.md)."""
    from mmps.encode.scaling import integrality_tolerance

    if key in (user_options or {}) or not model.num_integers:
        return None
    return integrality_tolerance(model)


@dataclass(frozen=True)
class Capabilities:
    integer: bool = False
    quadratic_rows: bool = False
    nonlinear: bool = False


def check_capabilities(solver: str, caps: Capabilities, *, integer: bool, quadratic: bool, nonlinear: bool,
                       target: str = "") -> None:
    """Refuse a model the back end cannot take, naming the fix."""
    what = f"target {target!r}" if target else "the model"
    if quadratic and not caps.quadratic_rows:
        raise SolverError(f"{what} emits quadratic rows, which the {solver!r} back end cannot solve; use --solver scip")
    if nonlinear and not caps.nonlinear:
        raise SolverError(f"{what} is a nonlinear program, which the {solver!r} back end cannot solve; "
                          "use --solver ipopt")
    if not nonlinear and caps.nonlinear and not caps.integer:
        raise SolverError(f"{what} is a mixed-integer program, which the {solver!r} back end cannot solve; "
                          "use --solver highs or --solver scip")
    if integer and not caps.integer:
        raise SolverError(f"{what} has integer variables, which the {solver!r} back end cannot solve; "
                          "use --solver highs or --solver scip")
