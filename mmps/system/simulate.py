"""The plant: the continuous model integrated by RK4 at ``t_sm`` with zero-order-hold inputs over each
control step ``t_sc``, and a road friction that may change over time.

Control step ``k`` covers ``[k t_sc, (k+1) t_sc)``; input row ``k`` is held over it. It is made of
``t_sc / t_sm`` RK4 steps; in each, the friction parameter takes the schedule's value at the start of
that RK4 step (piecewise constant at the ``t_sm`` resolution).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from mmps.errors import MmpsError
from mmps.system.model import System


@dataclass(frozen=True)
class FrictionSchedule:
    """``mu(t)``: ``base`` everywhere except on half-open windows ``[t0, t1)`` with their own value
    (later windows win where they overlap). ``base=None`` keeps the spec's nominal value."""

    base: float | None = None
    windows: tuple[tuple[float, float, float], ...] = field(default_factory=tuple)

    @classmethod
    def constant(cls, mu: float | None) -> FrictionSchedule:
        return cls(base=mu)

    @classmethod
    def second_quarter(cls, duration: float, mu: float = 0.4, base: float | None = None) -> FrictionSchedule:
        """``mu`` during ``[duration/4, duration/2)`` (the paper's friction disturbance), ``base`` elsewhere."""
        return cls(base=base, windows=((duration / 4, duration / 2, mu),))

    def __call__(self, t: float, nominal: float) -> float:
        value = nominal if self.base is None else self.base
        for t0, t1, mu in self.windows:
            if t0 <= t < t1:
                value = mu
        return float(value)


@dataclass
class Trajectory:
    """A simulated run: ``states[k]`` at ``times[k]`` (``K+1`` rows), ``inputs[k]`` held on
    ``[times[k], times[k+1])``, and the constraint/output values and friction at ``(x_k, u_k)``
    (``K`` rows)."""

    times: np.ndarray
    states: np.ndarray
    inputs: np.ndarray
    friction: np.ndarray
    constraints: np.ndarray
    outputs: np.ndarray
    constraint_names: list[str]
    output_names: list[str]

    def output(self, name: str) -> np.ndarray:
        return self.outputs[:, self.output_names.index(name)]

    def constraint(self, name: str) -> np.ndarray:
        return self.constraints[:, self.constraint_names.index(name)]


def simulate(
    system: System,
    x0,
    inputs,
    friction: FrictionSchedule | float | None = None,
    *,
    t_sm: float | None = None,
    params: np.ndarray | None = None,
    friction_parameter: str = "mu0",
) -> Trajectory:
    """Integrate the plant from ``x0`` under ``inputs (K, nu)``: RK4 at ``t_sm`` (default the spec's
    ``sample_time/substeps``), ZOH over each control step ``t_sc = sample_time``, friction parameter
    from the schedule (a number means constant). Discrete models just iterate ``x+ = f(x, u)``."""
    U = np.atleast_2d(np.asarray(inputs, dtype=float))
    x = np.asarray(x0, dtype=float).ravel()
    if x.shape != (system.nx,) or U.shape[1] != system.nu:
        raise MmpsError(f"simulate: expected x0 of length {system.nx} and inputs of shape (K, {system.nu}), "
                        f"got {x.shape} and {U.shape}")
    p = system.p0.copy() if params is None else np.asarray(params, dtype=float).copy()
    schedule = friction if isinstance(friction, FrictionSchedule) else FrictionSchedule.constant(friction)
    has_mu = friction_parameter in system.param_names
    if not has_mu and (schedule.base is not None or schedule.windows):
        raise MmpsError(f"simulate: a friction schedule needs parameter {friction_parameter!r}; "
                        f"the spec declares {system.param_names}")
    imu = system.param_index(friction_parameter) if has_mu else None
    nominal = p[imu] if has_mu else 0.0
    K = len(U)
    t_sc = system.sample_time if system.kind == "continuous" else 1.0
    h = system.t_sm if t_sm is None else float(t_sm)
    n_sub = 1 if system.kind == "discrete" else int(round(t_sc / h))
    if system.kind == "continuous" and abs(n_sub * h - t_sc) > 1e-9 * t_sc:
        raise MmpsError(f"simulate: t_sm = {h} does not divide the control step {t_sc}")
    X = np.empty((K + 1, system.nx))
    X[0] = x
    mus = np.empty(K)
    P = np.empty((K, system.n_params))
    sub = system.casadi_substep if system.kind == "continuous" else system.casadi_step
    for k in range(K):
        for j in range(n_sub):
            if has_mu:
                p[imu] = schedule(k * t_sc + j * h, nominal)
            if j == 0:
                mus[k] = p[imu] if has_mu else np.nan
                P[k] = p
            x = np.asarray(sub(x, U[k], p, h) if system.kind == "continuous" else sub(x, U[k], p)).ravel()
        X[k + 1] = x
    return Trajectory(
        times=np.arange(K + 1) * t_sc,
        states=X,
        inputs=U,
        friction=mus,
        constraints=system.constraints_np(X[:-1], U, P),
        outputs=system.outputs_np(X[:-1], U, P),
        constraint_names=list(system.constraint_names),
        output_names=list(system.output_names),
    )
