"""Plants for the closed loop: what the controller's first input is applied to.

A :class:`Plant` advances the true system over one control step and reports the values of its true
constraints ``lo <= g(x, u) <= hi`` at the applied ``(x(k), u(k))``. :class:`HybridPlant` is an MMPS
prediction model used as its own plant (``x_s+ = max(A+ z + b+) - max(A- z + b-)``, ``z = (x, u)``),
the "perfect model" case of the examples (:class:`FamilyPlant`: a model family's); the nonlinear
vehicle plant comes from :mod:`mmps.system` through :class:`FunctionPlant`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Protocol, runtime_checkable

import numpy as np

from mmps.spec.problem import HybridConstraint, HybridModel, MmpsConstraint, ModelFamily, Problem

#: absolute tolerance of a true-constraint violation
VIOLATION_TOL = 1e-6


@runtime_checkable
class Plant(Protocol):
    constraint_names: list[str]
    constraint_lo: np.ndarray
    constraint_hi: np.ndarray

    def reset(self) -> None:
        """Start of a closed loop (e.g. restart a friction schedule)."""

    def step(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """``x(k+1)`` from ``x(k)`` with ``u(k)`` held over control step ``k``."""

    def constraints(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Values of the true constraints at ``(x(k), u(k))``."""


def violated(values: np.ndarray, lo: np.ndarray, hi: np.ndarray, tol: float = VIOLATION_TOL) -> bool:
    """True when some value leaves ``[lo - tol, hi + tol]`` (or is not finite)."""
    v = np.asarray(values, float)
    return bool(np.any(~np.isfinite(v)) or np.any(v < lo - tol) or np.any(v > hi + tol))


class FunctionPlant:
    """A plant from plain callables: ``step(k, x, u) -> x+`` and ``constraints(k, x, u) -> values``."""

    def __init__(self, step: Callable, constraints: Callable | None = None, names: Sequence[str] = (),
                 lo: Sequence[float] = (), hi: Sequence[float] = (), reset: Callable | None = None):
        self._step, self._cons, self._reset = step, constraints, reset
        self.constraint_names = list(names)
        self.constraint_lo = np.asarray(lo, float).reshape(-1)
        self.constraint_hi = np.asarray(hi, float).reshape(-1)

    def reset(self) -> None:
        if self._reset is not None:
            self._reset()

    def step(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        return np.asarray(self._step(k, x, u), float).reshape(-1)

    def constraints(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        if self._cons is None:
            return np.zeros(0)
        return np.asarray(self._cons(k, x, u), float).reshape(-1)


class HybridPlant:
    """An MMPS model as the plant; its true constraints are the given hybrid constraints.

    An MMPS constraint contributes ``g(z) = max(gamma+) - max(gamma-)`` with its ``[lo, hi]``; an
    ellipsoid union contributes ``min_e omega_e(z)`` with bounds ``(-inf, 0]`` (inside some ellipsoid).
    """

    def __init__(self, problem: Problem, model: HybridModel, constraints: Sequence[HybridConstraint] = ()):
        space = problem.space
        self.states = problem.state_names
        for s in self.states:
            if s not in model.outputs:
                raise ValueError(f"hybrid model {model.name!r} has no function for state {s!r}")
        self._f = [model.outputs[s] for s in self.states]
        for f in self._f:
            if f.space != space:
                raise ValueError(f"hybrid model {model.name!r} must be over z = {list(space.names)}")
        self._cons = list(constraints)
        self._idx = [[space.index(n) for n in _space_of(c).names] for c in self._cons]
        self.constraint_names = [c.name for c in self._cons]
        self.constraint_lo = np.array([c.lo if isinstance(c, MmpsConstraint) else -np.inf for c in self._cons])
        self.constraint_hi = np.array([c.hi if isinstance(c, MmpsConstraint) else 0.0 for c in self._cons])

    def reset(self) -> None:
        pass

    def at(self, x: np.ndarray) -> HybridPlant:
        """The MMPS model that predicts from the state ``x``: this one (a family's: its band's member)."""
        return self

    def step(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        z = np.concatenate([x, u])[None, :]
        return np.array([float(f.evaluate(z)[0]) for f in self._f])

    def constraints(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        z = np.concatenate([x, u])
        out = []
        for c, idx in zip(self._cons, self._idx, strict=True):
            zc = z[idx][None, :]
            out.append(float(c.function.evaluate(zc)[0]) if isinstance(c, MmpsConstraint)
                       else float(c.union.evaluate(zc)[0]))
        return np.array(out)


class FamilyPlant:
    """A model family as the plant: the member of the band holding ``x`` steps it (``at(x)``), with the
    given hybrid constraints as its true ones (a family controller's own model, for diagnostics)."""

    def __init__(self, problem: Problem, family: ModelFamily, constraints: Sequence[HybridConstraint] = ()):
        self.family = family
        self.members = [HybridPlant(problem, m, constraints) for m in family.members]
        first = self.members[0]
        self.constraint_names, self.constraint_lo, self.constraint_hi = (first.constraint_names, first.constraint_lo,
                                                                         first.constraint_hi)

    def reset(self) -> None:
        pass

    def at(self, x: np.ndarray) -> HybridPlant:
        return self.members[self.family.member_of(x)]

    def step(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        return self.at(x).step(k, x, u)

    def constraints(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        return self.at(x).constraints(k, x, u)


def model_plant(problem: Problem, name: str,
                constraints: Sequence[HybridConstraint] = ()) -> HybridPlant | FamilyPlant | None:
    """The hybrid model (or model family) ``name`` as a plant; None for any other name (``nonlinear``)."""
    if name in problem.model_families:
        return FamilyPlant(problem, problem.model_families[name], constraints)
    if name in problem.hybrid_models:
        return HybridPlant(problem, problem.hybrid_models[name], constraints)
    return None


def _space_of(c: HybridConstraint):
    return c.function.space if isinstance(c, MmpsConstraint) else c.union.space



class SystemPlant:
    """The nonlinear system of a spec (:class:`mmps.system.System`) as the plant.

    Continuous models: ``substeps`` RK4 steps of ``t_sm`` per control step with the input held, the
    friction parameter taken from ``friction`` (a :class:`mmps.system.FrictionSchedule`, a number for
    a constant, or None for the spec's value) at the start of each RK4 step, as
    :func:`mmps.system.simulate` does. Discrete models iterate ``x+ = f(x, u)``. The true constraints
    are the spec's nonlinear constraints, evaluated with the friction at the start of the step.
    """

    def __init__(self, system, friction=None, friction_parameter: str = "mu0"):
        from mmps.system import FrictionSchedule

        self.system = system
        self.schedule = friction if isinstance(friction, FrictionSchedule) else FrictionSchedule.constant(friction)
        self.imu = system.param_names.index(friction_parameter) if friction_parameter in system.param_names else None
        if self.imu is None and (self.schedule.base is not None or self.schedule.windows):
            raise ValueError(f"a friction schedule needs parameter {friction_parameter!r}; "
                             f"the spec declares {system.param_names}")
        self.constraint_names = list(system.constraint_names)
        self.constraint_lo = np.asarray(system.constraint_lo, float)
        self.constraint_hi = np.asarray(system.constraint_hi, float)
        self.continuous = system.kind == "continuous"
        self.t_sc = float(system.sample_time) if self.continuous else 1.0
        self.n_sub = int(system.substeps) if self.continuous else 1

    def reset(self) -> None:
        pass

    def params_at(self, t: float) -> np.ndarray:
        p = self.system.p0.copy()
        if self.imu is not None:
            p[self.imu] = self.schedule(t, self.system.p0[self.imu])
        return p

    def step(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        x = np.asarray(x, float)
        if not self.continuous:
            return np.asarray(self.system.casadi_step(x, u, self.params_at(k)), float).ravel()
        h = self.t_sc / self.n_sub
        sub = self.system.casadi_substep
        for j in range(self.n_sub):
            x = np.asarray(sub(x, u, self.params_at(k * self.t_sc + j * h), h), float).ravel()
        return x

    def constraints(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        p = self.params_at(k * self.t_sc)
        return np.asarray(self.system.constraints_np(np.asarray(x, float)[None], np.asarray(u, float)[None], p),
                          float).ravel()
