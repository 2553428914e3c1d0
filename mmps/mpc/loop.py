"""The closed loop: measure, plan, apply the first input for one control step, record.

At step ``k = 0..K-1``: ``res = controller.step(k, x(k), x_ref(k+1..k+Np))``; ``u(k) = res.u_plan[0]``
clipped to the input box; ``x(k+1) = plant.step(k, x(k), u(k))``. The step time is the wall time of
``controller.step`` (model update + solve + fallback handling). A failing solve is the controller's
business (it falls back and says so); the loop stops early only on Ctrl-C, after the step in progress,
with the steps done and ``settings["partial"]`` in the result.
"""

from __future__ import annotations

import signal
import threading
import time
from typing import Any

import numpy as np

from mmps.errors import MmpsError
from mmps.mpc.controller import Controller
from mmps.mpc.metrics import state_scaling, summarize, tracking_error
from mmps.mpc.plant import Plant, violated
from mmps.mpc.result import LoopResult, StepRecord
from mmps.spec.problem import Problem, Reference


def closed_loop(
    problem: Problem,
    controller: Controller,
    plant: Plant,
    reference: Reference | None = None,
    steps: int | None = None,
    *,
    x0: np.ndarray | None = None,
    sample_time: float | None = None,
    progress: bool = False,
    settings: dict[str, Any] | None = None,
) -> LoopResult:
    """Run ``steps`` control steps of ``controller`` on ``plant`` tracking ``reference``.

    Defaults come from ``problem.mpc`` (reference, steps, initial state; the initial state falls back
    to the first reference row). ``progress`` shows a tqdm bar on stderr.
    """
    mpc = problem.mpc
    reference = reference if reference is not None else (mpc.reference if mpc else None)
    if reference is None:
        raise MmpsError(f"problem {problem.name!r} has no mpc reference; pass reference=")
    steps = int(steps if steps is not None else (mpc.steps if mpc else len(reference.states) - 1))
    if steps < 1:
        raise MmpsError(f"steps must be at least 1, got {steps}")
    if x0 is None:
        x0 = mpc.initial_state if mpc is not None and mpc.initial_state is not None else reference.states[0]
    x = np.asarray(x0, float).copy()
    n, m = len(problem.states), len(problem.inputs)
    if x.shape != (n,):
        raise MmpsError(f"initial state must have {n} entries {problem.state_names}, got shape {x.shape}")
    ulo, uhi = problem.lo[n:], problem.hi[n:]
    scale = state_scaling(problem.lo[:n], problem.hi[:n])
    dt = sample_time if sample_time is not None else _sample_time(problem, reference)
    ref_at = _reference_at(reference)

    controller.reset()
    plant.reset()
    records: list[StepRecord] = []
    iterator = range(steps)
    if progress:
        from tqdm import tqdm

        iterator = tqdm(iterator, desc=f"{controller.name} Np={controller.horizon}", unit="step", leave=False)
    states = [x.copy()]
    stop = _Interrupt()
    with stop:
        for k in iterator:
            if stop.requested:
                break
            x = _one_step(k, x, controller, plant, reference, ref_at, scale, ulo, uhi, m, dt, records, states, stop)
            if progress:
                r = records[-1]
                iterator.set_postfix(err=f"{r.error:.2f}%", t=f"{r.step_time * 1e3:.0f}ms",
                                     status=r.result.status[:12])
    done = len(records)
    settings = dict(settings or {})
    if stop.requested:
        if done == 0:
            raise KeyboardInterrupt
        settings["partial"] = {"steps_done": done, "steps_planned": steps, "reason": "interrupted (Ctrl-C)"}
    metrics = summarize([r.error for r in records], [r.step_time for r in records],
                        [r.result.fallback for r in records], [r.violated for r in records],
                        [r.result.status for r in records], [r.result.solve_time for r in records],
                        [r.result.info.get("exact") is False for r in records])
    return LoopResult(
        problem=problem.name, controller=controller.name, horizon=controller.horizon,
        state_names=problem.state_names, input_names=problem.input_names,
        constraint_names=list(plant.constraint_names),
        times=np.arange(done + 1) * dt, states=np.array(states),
        inputs=np.array([r.u for r in records]), reference=np.array([ref_at(k) for k in range(done + 1)]),
        records=records, metrics=metrics, builds=int(getattr(controller, "builds", 0)),
        settings=settings,
        initial_error=float(tracking_error(states[0], ref_at(0), scale)[0]),
    )


def _one_step(k, x, controller, plant, reference, ref_at, scale, ulo, uhi, m, dt, records, states, stop):
    """Plan, apply and record step ``k``; returns ``x(k+1)``."""
    window = reference.window(k, controller.horizon)
    t0 = time.perf_counter()
    res = controller.step(k, x.copy(), window)
    step_time = time.perf_counter() - t0
    if _solver_interrupted(res):  # IPOPT took the Ctrl-C for itself and stopped its solve: stop the loop too
        stop.requested = True
    u = np.clip(np.asarray(res.u_plan, float)[0].reshape(m), ulo, uhi)
    cons = plant.constraints(k, x, u)
    x_next = plant.step(k, x, u)
    x_ref_next = ref_at(k + 1)
    err = float(tracking_error(x_next, x_ref_next, scale)[0])
    records.append(StepRecord(k, k * dt, x.copy(), u, x_next.copy(), x_ref_next, err, step_time, res, cons,
                              violated(cons, plant.constraint_lo, plant.constraint_hi)))
    states.append(x_next.copy())
    return x_next


def _solver_interrupted(res) -> bool:
    text = f"{getattr(res, 'status', '')} {getattr(res, 'message', '')}".lower()
    return "user_requested_stop" in text or "user requested stop" in text


class _Interrupt:
    """While inside: the first Ctrl-C (SIGINT) asks the loop to stop after the current step (the steps done
    are kept and marked partial); a second one interrupts at once. Outside the main thread, or with SIGINT
    ignored: no change."""

    def __init__(self) -> None:
        self.requested = False
        self._previous = None

    def _handler(self, signum, frame) -> None:
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True

    def __enter__(self) -> _Interrupt:
        # an ignored SIGINT (a sweep's worker: its driver handles Ctrl-C) stays ignored
        main = threading.current_thread() is threading.main_thread()
        if main and signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:
            self._previous = signal.signal(signal.SIGINT, self._handler)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._previous is not None:
            signal.signal(signal.SIGINT, self._previous)


def _sample_time(problem: Problem, reference: Reference) -> float:
    if problem.model is not None and problem.model.sample_time:
        return float(problem.model.sample_time)
    t = np.asarray(reference.times, float)
    return float(t[1] - t[0]) if t.size > 1 and t[1] > t[0] else 1.0


def _reference_at(reference: Reference):
    last = len(reference.states) - 1

    def at(k: int) -> np.ndarray:
        return np.asarray(reference.states[min(k, last)], float)

    return at
