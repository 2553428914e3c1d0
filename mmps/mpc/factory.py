"""Controllers and plants by name, for the CLI and the benchmark.

``make_controller(problem, name, horizon)`` builds the controller a spec declares under ``name``
(``controllers:`` section): ``target: nlp`` gives :class:`~mmps.mpc.nonlinear.NonlinearController`
(``starts`` 1 = NL-1, 5 = NL-5); ``milp`` / ``miqcp`` give :class:`~mmps.mpc.hybrid.HybridController`
(:class:`~mmps.mpc.family.FamilyController` for a model family).
``make_plant(problem, mu=..., disturbance=...)`` gives the plant: the spec's nonlinear model if it has
one (with the friction schedule), otherwise its (single, or ``exact``) hybrid model.
"""

from __future__ import annotations

import difflib
from typing import Any

from mmps.errors import MmpsError
from mmps.mpc.controller import Controller
from mmps.mpc.plant import HybridPlant, Plant, SystemPlant
from mmps.mpc.stages import ESTIMATE_OPTIONS, stage_option_names
from mmps.spec.problem import Problem

#: the paper's friction disturbance: mu = 0.4 during the second quarter of the maneuver
DISTURBANCE_MU = 0.4


def controller_names(problem: Problem) -> list[str]:
    return list(problem.controllers)


def unknown(kind: str, got: Any, valid: list[str]) -> MmpsError:
    hint = difflib.get_close_matches(str(got), valid, n=1, cutoff=0.5)
    more = f"; did you mean {hint[0]!r}?" if hint else ""
    return MmpsError(f"unknown {kind} {got!r}{more} (valid: {', '.join(valid) if valid else 'none declared'})")


def make_controller(problem: Problem, name: str, horizon: int | None = None, *, time_limit: float | None = None,
                    mip_gap: float | None = None, solver: str | None = None, system=None, seed: int = 0,
                    jit: bool | None = None, preset: str = "fast", budget: float | None = None,
                    **options: Any) -> Controller:
    """The controller ``name`` of ``problem`` over horizon ``horizon`` (default: the spec's ``mpc.horizon``).

    Hybrid (MILP / MIQCP) controllers take ``preset`` (``fast``, default, or ``paper``), ``budget``
    (seconds per step) and stage options by name (:class:`~mmps.mpc.hybrid.HybridController`);
    NL controllers take ``jit`` (``None``: on when a C compiler is on the PATH), ``seed`` and their own
    options. An option that does not apply to the
    controller's kind is refused with the reason."""
    if name not in problem.controllers:
        raise unknown("controller", name, controller_names(problem))
    spec = problem.controllers[name]
    if horizon is None:
        if problem.mpc is None:
            raise MmpsError(f"problem {problem.name!r} has no mpc section; give the horizon")
        horizon = problem.mpc.horizon
    if int(horizon) < 1:
        raise MmpsError(f"the horizon must be at least 1, got {horizon}")
    if problem.mpc is not None and problem.mpc.actuator_lags:  # predict with the actuators (mmps.mpc.actuators)
        from mmps.mpc.actuators import check_supported, predicting_actuators

        check_supported(problem, spec.constraints)
        return predicting_actuators(problem, system, lambda p, s: make_controller(
            p, name, horizon, time_limit=time_limit, mip_gap=mip_gap, solver=solver,
            system=s if spec.target == "nlp" else None, seed=seed, jit=jit, preset=preset, budget=budget, **options))
    if spec.target == "nlp":
        hybrid_only = sorted(set(options) & stage_option_names() - ESTIMATE_OPTIONS)  # NL takes the estimator
        if preset != "fast" or budget is not None or hybrid_only:
            what = ", ".join(hybrid_only) or "--preset, --budget"
            raise MmpsError(f"{what}: these choose how a hybrid controller solves its MILP / MIQCP; "
                            f"{name!r} is an NLP controller")
        from mmps.mpc.nonlinear import NonlinearController

        return NonlinearController(problem, spec, int(horizon), time_limit=time_limit, system=system, seed=seed,
                                   jit=jit, **options)
    if jit:
        raise MmpsError(f"jit compiles NLP functions; controller {name!r} is a {spec.target} controller")
    from mmps.mpc.family import FamilyController
    from mmps.mpc.hybrid import HybridController

    overrides = {k: v for k, v in (("time_limit", time_limit), ("mip_gap", mip_gap), ("solver", solver))
                 if v is not None}
    kind = FamilyController if spec.model in problem.model_families else HybridController
    return kind(problem, spec, int(horizon), preset=preset, budget=budget, **overrides, **options)


def make_plant(problem: Problem, *, mu: float | None = None, disturbance: bool = False, duration: float | None = None,
               system=None) -> Plant:
    """The plant of ``problem``: its nonlinear system (friction ``mu``, or the disturbance schedule over
    ``duration`` seconds), else its hybrid model (``exact`` or the only one) with all hybrid constraints."""
    if problem.model is not None:
        from mmps.system import FrictionSchedule, System

        system = system or System.from_problem(problem)
        if disturbance:
            if duration is None:
                raise MmpsError("the friction disturbance needs the maneuver duration")
            friction = FrictionSchedule.second_quarter(duration, DISTURBANCE_MU, base=mu)
        else:
            friction = FrictionSchedule.constant(mu)
        if (mu is not None or disturbance) and "mu0" not in system.param_names:
            raise MmpsError(f"--mu / --disturbance change the parameter 'mu0', which {problem.name!r} does not declare")
        return SystemPlant(system, friction)
    if mu is not None or disturbance:
        raise MmpsError(f"--mu / --disturbance need a nonlinear model with friction; {problem.name!r} has none")
    models = problem.hybrid_models
    if not models:
        raise MmpsError(f"problem {problem.name!r} has neither a model nor a hybrid model to simulate")
    if "exact" in models:
        model = models["exact"]
    elif len(models) == 1:
        model = next(iter(models.values()))
    else:
        raise MmpsError(f"problem {problem.name!r} has several hybrid models {list(models)} and no nonlinear "
                        "model; name one 'exact' to use it as the plant")
    return HybridPlant(problem, model, list(problem.hybrid_constraints.values()))
