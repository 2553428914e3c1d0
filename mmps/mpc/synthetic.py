"""Random hybrid MPC problems as a complete :class:`Problem` (for tests and the real-time benchmark).

``synthetic_problem`` wraps :mod:`mmps.encode.synthetic`: an MMPS model with ``modes = (P+, P-)``
per state, an MMPS constraint with ``constraint_modes = (R+, R-)`` (or none), one MILP controller
``SYN``, and an MPC section whose reference is a rollout of the model itself under smooth random
inputs plus ``offset * sin(...)`` (so it is nearly reachable), ``steps`` long plus a tail for the horizon.
"""

from __future__ import annotations

import numpy as np

from mmps.encode.synthetic import random_mmps_constraint, random_model, variables
from mmps.expr import Space
from mmps.spec.problem import ControllerSpec, MpcSettings, Problem, Reference


def synthetic_problem(nx: int = 3, nu: int = 3, modes: tuple[int, int] = (2, 2),
                      constraint_modes: tuple[int, int] | None = (2, 2), steps: int = 40, tail: int = 30,
                      seed: int = 0, spread: float = 0.3, offset: float = 0.5) -> Problem:
    """See the module docstring; deterministic for a given ``seed``."""
    rng = np.random.default_rng(seed)
    states, inputs = variables(nx, nu)
    space = Space.of([v.name for v in states + inputs])
    model = random_model(space, nx, modes, rng, spread=spread, name="SYN")
    cons = {}
    if constraint_modes is not None:
        cons["region"] = random_mmps_constraint(space, constraint_modes, rng)
    ulo = np.array([v.lo for v in inputs])
    uhi = np.array([v.hi for v in inputs])
    n = steps + tail + 1
    t = np.arange(n)
    phase = rng.uniform(0, 2 * np.pi, nu)
    U = np.clip(0.6 * np.sin(2 * np.pi * t[:, None] / 25.0 + phase) * uhi, ulo, uhi)
    X = np.zeros((n, nx))
    xlo = np.array([v.lo for v in states])
    xhi = np.array([v.hi for v in states])
    for k in range(n - 1):
        z = np.concatenate([X[k], U[k]])[None]
        X[k + 1] = np.clip([model.outputs[v.name].evaluate(z)[0] for v in states], xlo, xhi)
    # an offset the model cannot follow exactly, so the tracking problem is not trivially zero-cost
    X = np.clip(X + offset * np.sin(2 * np.pi * t[:, None] / 15.0 + np.arange(nx)), xlo, xhi)
    ref = Reference(times=t.astype(float), states=X, inputs=U, source=f"synthetic rollout seed {seed}")
    mpc = MpcSettings(horizon=10, theta_x=np.ones(nx), theta_u=np.zeros(nu), reference=ref,
                      initial_state=X[0] + 0.5, steps=steps)
    ctrl = {"SYN": ControllerSpec("SYN", "SYN", tuple(cons), "milp")}  # the default back end
    return Problem(name=f"synthetic-{seed}", file=None, states=states, inputs=inputs,
                   hybrid_models={"SYN": model}, hybrid_constraints=cons, controllers=ctrl, mpc=mpc)
