"""The public API: ``load``, ``Controller`` (``make_step``), ``closed_loop`` and ``Problem.plant()``.

A :class:`Controller` compiles the MPC problem of one of a spec's controllers once; each call of
:meth:`Controller.make_step` measures nothing itself: it takes the current state, plans over the
horizon and returns a :class:`Step` (``u`` to apply now, the ``plan``, ``status``, ``objective``,
``modes``, ``time``). The step counter and the reference window are kept by the controller: the
spec's reference by default, or a constant target, a trajectory (one row per step) or a callable
``k -> x_ref(k)``.

>>> import mmps
>>> problem = mmps.load("examples/scalar.yaml")
>>> ctrl = mmps.Controller(problem, "exact-diamond")
>>> step = ctrl.make_step([2.5])
>>> step.status, step.u.shape, step.plan.states.shape
('optimal', (1,), (4, 1))
>>> result = mmps.closed_loop(ctrl, problem.plant(), steps=5)
>>> result.states.shape
(6, 1)
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

import mmps.spec
from mmps.encode.mpc import size_warning
from mmps.errors import MmpsError, SpecWarning
from mmps.mpc import loop
from mmps.mpc.factory import make_controller
from mmps.mpc.plant import Plant
from mmps.mpc.result import LoopResult, StepResult
from mmps.spec.problem import Problem, Reference

ReferenceLike = Reference | np.ndarray | list | tuple | Callable[[int], Any] | None


def load(path: str | Path) -> Problem:
    """Read and check the spec at ``path`` (``docs/spec.md``); errors name the file, key path and line.

    >>> import mmps
    >>> mmps.load("examples/scalar.yaml").state_names
    ['x']
    """
    return mmps.spec.load(path)


@dataclass
class Plan:
    """The predicted trajectory: ``states`` ``x(k..k+Np)`` (``Np + 1`` rows, the first the measured
    state) and ``inputs`` ``u(k..k+Np-1)`` (``Np`` rows)."""

    states: np.ndarray
    inputs: np.ndarray


@dataclass
class Step:
    """One call of :meth:`Controller.make_step`.

    ``u``: the input to apply now; ``plan``: the predicted states and inputs; ``status``: the solver's
    status (``optimal``, ``time_limit_feasible``, ``infeasible``, ...); ``objective``; ``modes``: the
    active modes per hybrid function and horizon step (hybrid controllers); ``time``: wall time of the
    step (s); ``fallback``: True when the plan is the shifted previous plan because the solve failed;
    ``violation``: per horizon step, the l1 violation of each soft constraint (empty when there are
    none); ``k``: the step index; ``result``: the controller's raw :class:`StepResult`.
    """

    u: np.ndarray
    plan: Plan
    status: str
    objective: float
    modes: dict[str, Any]
    time: float
    fallback: bool
    k: int
    violation: dict[str, np.ndarray] = field(default_factory=dict)
    result: StepResult | None = None


class Controller:
    """The spec's controller ``name`` over ``horizon`` (default: the spec's ``mpc.horizon``), compiled once.

    ``reference``: what to track (see :meth:`make_step`); default the spec's ``mpc.reference``.
    Other keyword ``options`` go to :func:`mmps.mpc.factory.make_controller` (e.g. ``time_limit``,
    ``solver``, ``budget``, ``preset``). The object also satisfies the closed-loop controller protocol
    (``reset``, ``step(k, x, ref_window)``), so :func:`mmps.mpc.closed_loop` accepts it.

    >>> import mmps
    >>> ctrl = mmps.Controller(mmps.load("examples/scalar.yaml"), "exact-diamond", horizon=2, reference=[0.0])
    >>> [round(float(ctrl.make_step([2.0]).u[0]), 6) for _ in range(2)], ctrl.k
    ([-1.0, -1.0], 2)
    """

    def __init__(self, problem: Problem, name: str | None = None, horizon: int | None = None, *,
                 reference: ReferenceLike = None, **options: Any):
        if name is None:
            if len(problem.controllers) != 1:
                raise MmpsError(f"problem {problem.name!r} declares controllers {list(problem.controllers)}; "
                                "name one")
            name = next(iter(problem.controllers))
        self.problem = problem
        self.inner = make_controller(problem, name, horizon, **options)
        self.name, self.horizon = self.inner.name, self.inner.horizon
        self.reference = reference
        self.k = 0
        if self.mpc is not None:
            m = self.mpc
            hard = size_warning(m.hybrid_model, m.constraints, m.horizon, m.encoding)
            if hard:
                warnings.warn(f"controller {self.name!r}: {hard}", RuntimeWarning, stacklevel=2)
        missing = ignored_terms(problem, self.mpc, problem.controllers[name].target)
        if missing:
            warnings.warn(f"controller {self.name!r} does not use the spec's {', '.join(missing)}", SpecWarning,
                          stacklevel=2)

    @property
    def builds(self) -> int:
        return int(getattr(self.inner, "builds", 0))

    @property
    def mpc(self):
        """The compiled MILP / MIQCP problem (:class:`mmps.encode.mpc.MpcModel`), or None for NLP controllers."""
        return getattr(self.inner, "mpc", None)

    def reset(self) -> None:
        """Start again at step 0 and forget the previous plan (the compiled model is kept)."""
        self.inner.reset()
        self.k = 0

    # --- the closed-loop protocol ----------------------------------------------------------------
    def step(self, k: int, x_measured, ref_window) -> StepResult:
        """Plan at step ``k`` from ``x_measured`` to track ``ref_window`` ``(Np, nx)`` (the protocol call)."""
        return self._advance(k, x_measured, ref_window, self.reference)

    def _advance(self, k: int, x, window, ref: ReferenceLike) -> StepResult:
        """Set this step's input reference (when ``ref`` has inputs) and plan (the controller itself
        hands the previously applied input to the input-rate terms)."""
        mpc = self.mpc
        if not callable(ref):
            uref = _input_window(self._reference(ref), k, self.horizon, len(self.problem.inputs))
            if uref is not None and mpc is not None:
                mpc.set_input_reference(uref)
            elif uref is not None and hasattr(self.inner, "set_input_reference"):
                self.inner.set_input_reference(uref)
        res = self.inner.step(k, np.asarray(x, float), np.asarray(window, float))
        self.k = k + 1
        return res

    def make_step(self, x0, reference: ReferenceLike = None) -> Step:
        """Plan from the current state ``x0`` at the controller's step ``k`` (then ``k += 1``).

        ``reference`` (for this step; default the controller's): a constant target ``(nx,)``, a
        trajectory ``(T, nx)`` indexed by the step (last row held), a :class:`Reference`, or a callable
        ``k -> x_ref(k)``. The window tracked is ``x_ref(k+1..k+Np)``.
        """
        n = len(self.problem.states)
        x0 = np.asarray(x0, float).reshape(-1)
        if x0.shape != (n,):
            raise MmpsError(f"x0 must have {n} entries {self.problem.state_names}, got {x0.size}")
        ref = self.reference if reference is None else reference
        k = self.k
        if callable(ref):  # sample only the window
            window = as_reference(self.problem, [ref(j) for j in range(k + 1, k + 1 + self.horizon)], 0).states
        else:
            window = self._reference(ref).window(k, self.horizon)
        t0 = time.perf_counter()
        res = self._advance(k, x0, window, ref)
        elapsed = time.perf_counter() - t0
        mpc, vec = self.mpc, getattr(self.inner, "last_vector", None)
        violation = mpc.violations(vec) if mpc is not None and vec is not None and not res.fallback else {}
        states = np.vstack([x0[None, :], np.asarray(res.x_plan, float).reshape(-1, n)])
        return Step(u=np.asarray(res.u_plan, float)[0].copy(), plan=Plan(states, np.asarray(res.u_plan, float)),
                    status=res.status, objective=float(res.objective), modes=dict(res.modes), time=elapsed,
                    fallback=bool(res.fallback), k=k, violation=violation, result=res)

    def _reference(self, ref: ReferenceLike) -> Reference:
        return as_reference(self.problem, ref, self.k + self.horizon + 1)


def ignored_terms(problem: Problem, mpc, target: str) -> list[str]:
    """The optional MPC terms of the spec that the built controller does not contain (NLP controllers
    build all of them; a hybrid controller has them when its builder passes
    :func:`mmps.encode.mpc.mpc_terms`)."""
    s = problem.mpc
    if s is None:
        return []
    wanted = {"input-rate weights": s.theta_du is not None and np.any(s.theta_du > 0),
              "input-rate bounds": s.du_max is not None and np.any(np.isfinite(s.du_max)),
              "terminal weights": s.theta_terminal is not None,
              "soft state bounds": s.soft_states is not None and np.any(s.soft_states > 0),
              "quadratic objective": s.objective == "quadratic"}
    if target == "nlp":  # the NLP builds every term (mmps.encode.nlp); options.bounds replace the constraints
        return []
    if mpc is None:
        return []
    cols, rows = mpc.model.col_names, mpc.model.row_names
    cost_N = np.asarray(mpc.model.cost)[mpc.ex_cols[-1]]
    built = {"input-rate weights": any(n.startswith("t0.e_du[") for n in cols),
             "input-rate bounds": any(n.startswith("t0.du[") for n in rows),
             "terminal weights": mpc.model.is_quadratic or s.theta_terminal is not None
             and np.allclose(cost_N, s.theta_terminal),
             "soft state bounds": any(k.startswith("box[") for k in mpc.soft_cols),
             "quadratic objective": mpc.model.is_quadratic}
    return [k for k, v in wanted.items() if v and not built[k]]


def as_reference(problem: Problem, ref: ReferenceLike, length: int) -> Reference:
    """A :class:`Reference` from ``None`` (the spec's), a :class:`Reference`, a constant ``(nx,)``, a
    trajectory ``(T, nx)`` or a callable ``k -> x_ref(k)`` (sampled at ``k = 0..length-1``)."""
    n = len(problem.states)
    if ref is None:
        if problem.mpc is None:
            raise MmpsError(f"problem {problem.name!r} has no mpc reference; pass reference=")
        return problem.mpc.reference
    if isinstance(ref, Reference):
        return ref
    if callable(ref):
        rows = np.array([np.asarray(ref(k), float).reshape(-1) for k in range(max(length, 1))])
    else:
        rows = np.atleast_2d(np.asarray(ref, float))
    if rows.ndim != 2 or rows.shape[1] != n or not np.all(np.isfinite(rows)):
        raise MmpsError(f"the reference must give {n} finite numbers {problem.state_names} per step, "
                        f"got shape {rows.shape}")
    return Reference(times=np.arange(len(rows), dtype=float), states=rows, source="python")


def _input_window(ref: Reference, k: int, horizon: int, m: int) -> np.ndarray | None:
    """``u_ref(k..k+Np-1)``, holding the last row; None when the reference has no inputs."""
    if ref.inputs is None or m == 0:
        return None
    idx = np.minimum(np.arange(k, k + horizon), len(ref.inputs) - 1)
    return np.asarray(ref.inputs, float)[idx]


def closed_loop(ctrl: Controller, plant: Plant | None = None, steps: int | None = None, *, x0=None,
                reference: ReferenceLike = None, progress: bool = False) -> LoopResult:
    """Run ``ctrl`` on ``plant`` (default ``ctrl.problem.plant()``) for ``steps`` control steps (default
    the spec's ``mpc.steps``) from ``x0`` (default the spec's initial state), tracking ``reference``
    (default the controller's). Returns a :class:`~mmps.mpc.LoopResult` (``states``, ``inputs``,
    ``metrics``, ``records``; writers in :mod:`mmps.mpc.io`, figures in :mod:`mmps.mpc.plots`).

    >>> import mmps
    >>> problem = mmps.load("examples/scalar.yaml")
    >>> result = mmps.closed_loop(mmps.Controller(problem, "exact-diamond"), steps=3)
    >>> len(result.records)
    3
    """
    problem = ctrl.problem
    mpc = problem.mpc
    if steps is None and mpc is None:
        raise MmpsError(f"problem {problem.name!r} has no mpc section; pass steps=")
    n_steps = int(steps if steps is not None else mpc.steps)
    chosen = ctrl.reference if reference is None else reference
    ref = as_reference(problem, chosen, n_steps + ctrl.horizon + 1)
    saved = ctrl.reference
    ctrl.reference = ref
    try:
        return loop.closed_loop(problem, ctrl, plant if plant is not None else problem.plant(), ref, n_steps, x0=x0,
                         progress=progress)
    finally:
        ctrl.reference = saved


__all__ = ["load", "Controller", "Step", "Plan", "closed_loop", "as_reference"]
