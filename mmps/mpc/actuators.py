"""First-order actuators in the prediction: every controller predicts with the lagged inputs its commands produce.

A steering system or an axle torque follows its command with a lag, ``da/dt = (u - a) / tau`` (a data-sheet
time constant). ``mpc.actuator_lags: {u: tau}`` gives every controller of a problem a state ``<u>_act`` per
lagged input (:func:`with_actuators`), read wherever the model read ``u``:

- the nonlinear model, continuous: ``d<u>_act/dt = (u - <u>_act) / tau``, integrated with the model's RK4
  substeps (exact for the model); discrete: the MMPS form below;
- an MMPS model or constraint (one control step ``T``, the command held): ``u`` replaced by the lag's mean over
  the step, ``(1 - beta) a + beta u`` with ``beta = 1 - (tau / T)(1 - alpha)``, and ``a+ = alpha a + (1 - alpha) u``
  with ``alpha = exp(-T / tau)`` (exact for a held command).

The loop measures the plant's own states; :class:`ActuatorObserver` adds the actuators, propagated from the
commands it applied by the same ``a+ = alpha a + (1 - alpha) u``, from the controller's hold input at the start.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from mmps.errors import MmpsError
from mmps.expr import Kripfganz, Space
from mmps.expr.affine import ModeSet
from mmps.expr.parse import Expr, Num, Op, Sym
from mmps.spec.problem import (
    EllipsoidConstraint,
    HybridModel,
    MmpsConstraint,
    NonlinearModel,
    Problem,
    Variable,
)

SUFFIX = "_act"


def coefficients(tau: float, T: float) -> tuple[float, float]:
    """``(alpha, beta)``: the lag's decay over one step ``T`` and the weight of the command in its mean."""
    alpha = math.exp(-T / tau)
    return alpha, 1.0 - (tau / T) * (1.0 - alpha)


def sample_time(problem: Problem) -> float:
    """The control step the lags are discretized with (the nonlinear model's ``sample_time``)."""
    T = problem.model.sample_time if problem.model is not None else None
    if not T:
        raise MmpsError("mpc.actuator_lags needs the model's sample_time (the control step in seconds)")
    return float(T)


def with_actuators(problem: Problem, lags: dict[str, float]) -> Problem:
    """``problem`` with a state ``<u>_act`` per input ``u`` of ``lags`` (time constant in seconds), appended after
    its states, and every model, constraint, definition and output reading it in place of ``u`` (module doc);
    ellipsoid constraints are left out (:func:`check_supported`)."""
    T = sample_time(problem)
    bad = [u for u in lags if u not in problem.input_names]
    if bad:
        raise MmpsError(f"actuator lag of {bad[0]!r}: not an input ({', '.join(problem.input_names)})")
    taken = [f"{u}{SUFFIX}" for u in lags if f"{u}{SUFFIX}" in problem.state_names + list(problem.definitions)]
    if taken:
        raise MmpsError(f"actuator state {taken[0]!r}: the problem already has that name")
    coef = {u: coefficients(float(tau), T) for u, tau in lags.items()}
    act = {u: f"{u}{SUFFIX}" for u in lags}
    inputs = {v.name: v for v in problem.inputs}
    states = problem.states + [Variable(act[u], inputs[u].lo, inputs[u].hi, inputs[u].unit, f"actuator of {u}")
                               for u in lags]
    model = problem.model
    if model.kind == "continuous":
        mean = {u: Sym(act[u]) for u in lags}
        extra = {act[u]: Op("div", (Op("sub", (Sym(u), Sym(act[u]))), Num(float(lags[u])))) for u in lags}
    else:
        mean = {u: _affine({act[u]: 1 - b, u: b}) for u, (_, b) in coef.items()}
        extra = {act[u]: _affine({act[u]: a, u: 1 - a}) for u, (a, _) in coef.items()}
    equations = {s: _subs(e, mean) for s, e in model.equations.items()} | extra
    models = {n: _lag_model(m, coef, act) for n, m in problem.hybrid_models.items()}
    families = {n: replace(f, members=tuple(_lag_model(m, coef, act) for m in f.members))
                for n, f in problem.model_families.items()}
    mpc = problem.mpc
    if mpc is not None:
        ref = mpc.reference
        idx = [problem.input_names.index(u) for u in lags]
        start = np.zeros((len(ref.states), len(lags))) if ref.inputs is None else \
            np.vstack([ref.inputs[:, idx], ref.inputs[-1:, idx]])[: len(ref.states)]
        pad = np.zeros(len(lags))
        mpc = replace(mpc, theta_x=np.concatenate([mpc.theta_x, pad]),
                      reference=replace(ref, states=np.hstack([ref.states, start])),
                      initial_state=np.concatenate([mpc.initial_state, start[0]]),
                      theta_terminal=None if mpc.theta_terminal is None else np.concatenate([mpc.theta_terminal, pad]),
                      soft_states=None if mpc.soft_states is None else np.concatenate([mpc.soft_states, pad]),
                      actuator_lags=None)
    return replace(problem, states=states, model=NonlinearModel(model.kind, equations, model.sample_time,
                                                                model.substeps),
                   definitions={n: _subs(e, mean) for n, e in problem.definitions.items()},
                   outputs={n: _subs(e, mean) for n, e in problem.outputs.items()},
                   constraints={n: replace(c, expr=_subs(c.expr, mean)) for n, c in problem.constraints.items()},
                   hybrid_models=models, model_families=families,
                   hybrid_constraints={n: replace(c, function=_lag_function(c.function, coef))
                                       for n, c in problem.hybrid_constraints.items() if isinstance(c, MmpsConstraint)},
                   mpc=mpc, data=None)


def _affine(terms: dict[str, float]) -> Expr:
    out: Expr | None = None
    for name, c in terms.items():
        t = Op("mul", (Num(float(c)), Sym(name)))
        out = t if out is None else Op("add", (out, t))
    return out


def _subs(e: Expr, mapping: dict[str, Expr]) -> Expr:
    """``e`` with every symbol of ``mapping`` replaced by its expression."""
    if isinstance(e, Sym):
        return mapping.get(e.name, e)
    if isinstance(e, Op):
        return Op(e.name, tuple(_subs(a, mapping) for a in e.args))
    return e


def _lag_modes(ms: ModeSet, coef: dict[str, tuple[float, float]]) -> ModeSet:
    """The modes with each lagged input's column split: ``1 - beta`` onto its actuator, ``beta`` onto the command."""
    names = list(ms.space.names)
    lagged = [u for u in coef if u in names]
    if not lagged:
        return ms
    new = [f"{n}{SUFFIX}" if n in coef else n for n in names] + lagged
    A = np.zeros((ms.A.shape[0], len(new)))
    for j, n in enumerate(names):
        if n in coef:
            b = coef[n][1]
            A[:, new.index(f"{n}{SUFFIX}")] += (1 - b) * ms.A[:, j]
            A[:, new.index(n)] += b * ms.A[:, j]
        else:
            A[:, j] = ms.A[:, j]
    return ModeSet(Space.of(new), A, ms.b)


def _lag_function(k: Kripfganz, coef) -> Kripfganz:
    return Kripfganz(_lag_modes(k.plus, coef), _lag_modes(k.minus, coef))


def _lag_model(m: HybridModel, coef, act: dict[str, str]) -> HybridModel:
    outputs = {s: _lag_function(k, coef) for s, k in m.outputs.items()}
    for u, (a, _) in coef.items():  # a+ = alpha a + (1 - alpha) u: one affine mode
        space = Space.of([act[u], u])
        outputs[act[u]] = Kripfganz(ModeSet(space, np.array([[a, 1 - a]]), np.zeros(1)),
                                    ModeSet(space, np.zeros((1, 2)), np.zeros(1)))
    return replace(m, outputs=outputs)


def check_supported(problem: Problem, constraints) -> None:
    """Refuse a controller whose constraints include an ellipsoid union: the lags are built for MMPS forms only
    (:func:`with_actuators` leaves the ellipsoid constraints out)."""
    ell = [c for c in constraints if isinstance(problem.hybrid_constraints.get(c), EllipsoidConstraint)]
    if ell:
        raise MmpsError(f"hybrid constraint {ell[0]!r}: mpc.actuator_lags are built for MMPS constraints, "
                        "not ellipsoid unions")


def predicting_actuators(problem: Problem, system, build):
    """``build(p, system)``: a controller of ``p``. Without ``mpc.actuator_lags``, ``build(problem, system)``; with
    them, ``build`` on :func:`with_actuators`'s problem (and its system) in an :class:`ActuatorObserver`, so that
    every controller, the factory's or a diagnostic's, predicts with the same actuators."""
    lags = problem.mpc.actuator_lags if problem.mpc is not None else None
    if not lags:
        return build(problem, system)
    from mmps.system import System

    lagged = with_actuators(problem, lags)
    return ActuatorObserver(build(lagged, System.from_problem(lagged)), problem, lags)


class ActuatorObserver:
    """A controller of :func:`with_actuators`'s problem in the loop of the problem without the actuators: it adds
    the actuator states to the measured ones, ``a+ = alpha a + (1 - alpha) u`` from the commands applied (clipped
    to the input box, as the loop applies them), from the controller's hold input at the first step."""

    def __init__(self, inner, problem: Problem, lags: dict[str, float]):
        T = sample_time(problem)
        self.inner = inner
        self.n = len(problem.states)
        self.idx = np.array([problem.input_names.index(u) for u in lags])
        self.alpha = np.array([coefficients(float(lags[u]), T)[0] for u in lags])
        n = self.n
        self.ulo, self.uhi = problem.lo[n:], problem.hi[n:]
        hold = np.asarray(getattr(inner, "u_hold", np.clip(np.zeros(len(self.ulo)), self.ulo, self.uhi)), float)
        self.start = hold[self.idx]
        self.a: np.ndarray | None = None

    def __getattr__(self, name: str) -> Any:
        return getattr(self.inner, name)

    def reset(self) -> None:
        self.inner.reset()
        self.a = None

    def step(self, k: int, x_measured: np.ndarray, ref_window: np.ndarray):
        a = self.start if self.a is None else self.a
        window = np.hstack([ref_window, np.tile(a, (len(ref_window), 1))])  # actuators weigh 0 in the cost
        res = self.inner.step(k, np.concatenate([np.asarray(x_measured, float), a]), window)
        u = np.clip(np.asarray(res.u_plan, float)[0], self.ulo, self.uhi)
        self.a = self.alpha * a + (1 - self.alpha) * u[self.idx]
        x_plan = np.asarray(res.x_plan, float)
        return replace(res, x_plan=x_plan[:, : self.n]) if x_plan.ndim == 2 else res
