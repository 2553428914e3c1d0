"""The error budget of a hybrid controller: where its closed-loop tracking error comes from.

For a controller ``C`` (prediction model ``M``, constraint approximation ``A``) on a plant ``P`` with
true model ``F_P`` and true constraints ``C_P``, let ``X(A')`` be the *exact-model* controller: the
plant's own model with constraints ``A'`` (nonlinear plant: NL-1 with ``F``; an MMPS plant: the MILP
with the plant's MMPS model). With ``E[.]`` the mean (and max) closed-loop tracking error on ``P``::

    E[C] = E[X(C_P)]                       floor: the exact-model controller with the true constraints
         + (E[X(A)] - E[X(C_P)])           constraint: what the approximation A costs an exact model
         + (E[C] - E[X(A)])                model: what the prediction model M costs (with its solver)

The three terms add up to the measured ``E[C]`` by construction (a telescoping sum of three measured
closed loops; :func:`error_budget` checks it against the separately measured run within
:data:`ADD_TOL`), and a term is zero when its part is exact: ``A = C_P`` makes ``X(A) = X(C_P)``, an
MMPS plant equal to ``M`` makes ``X(A) = C``. Under a friction offset the nonlinear ``F`` keeps
``mu0``, and on the higher-fidelity plant ``F`` is the spec's own (single-track) model, so there the floor
also holds the model error every controller shares.

Along ``C``'s own closed loop the budget also measures (no closed-loop counterfactual needed):

- **prediction**: one-step ``M(x_k, u_k) - F_P(x_k, u_k)`` and multi-step errors of ``M`` rolled out
  under the applied plan ``u_plan(k)`` against ``P``, per state in % of the state range, and in the
  tracking metric (``100 ||D(x_M - x_P)|| / ||D x_ref||``) per horizon step;
- **conservatism** of ``A``: at each ``x_k``, the share of the truly feasible inputs (uniform samples of
  the input box) that ``A`` accepts, the share of accepted inputs that are truly infeasible, and the
  distance of the applied ``u_k`` to the true and to ``A``'s boundary (unit-box input coordinates,
  the shortest of ``n_dirs`` rays).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from mmps.errors import MmpsError
from mmps.mpc.metrics import ZERO_REFERENCE, state_scaling
from mmps.mpc.nonlinear import NonlinearController
from mmps.mpc.plant import FamilyPlant, HybridPlant, Plant, SystemPlant, model_plant, violated
from mmps.mpc.result import LoopResult
from mmps.spec.problem import ControllerSpec, HybridConstraint, MmpsConstraint, Problem, Reference

#: the terms must add up to the measured closed-loop error within this (percentage points): they are
#: differences of measured closed loops, so only float rounding separates them
ADD_TOL = 1e-9
#: log-sum-exp temperature of a hybrid constraint in the NLP of X(A) (conservative by ``T log R``)
NLP_TEMPERATURE = 1e-4
TERMS = ("floor", "constraint", "model")


class ApproxConstrainedNL(NonlinearController):
    """NL-1 with the nonlinear prediction model and hybrid constraints ``A`` instead of the true ones
    (the smoothed, conservative form of :func:`mmps.encode.smooth.smooth_constraints`; exact for one
    ``-`` mode up to ``T log R+``)."""

    def __init__(self, problem: Problem, constraints: list[HybridConstraint], horizon: int, *, system=None,
                 name: str = "NL-A", time_limit: float | None = None, temperature: float = NLP_TEMPERATURE,
                 starts: int = 1, **options: Any):
        from mmps.encode.smooth import smooth_constraints

        n = len(problem.states)
        G, glo, ghi = smooth_constraints(constraints, problem.space, n, temperature)
        path = (G, (glo, ghi) if G is not None else None, [c.name for c in constraints] if G is not None else [])
        spec = ControllerSpec(name, "nonlinear", (), "nlp", starts=starts)
        super().__init__(problem, spec, horizon, time_limit=time_limit, system=system, path_constraints=path,
                         **options)


@dataclass
class PlantSetup:
    """The plant of a budget: ``"nonlinear"`` (friction ``mu``), ``"high-fidelity"`` (the plant beside the spec
    file ``spec``, :mod:`mmps.system.highfidelity`; no controller's model) or the name of a hybrid model used as
    an exact MMPS plant (its true constraints are then the controller's hybrid constraints)."""

    kind: str = "nonlinear"
    mu: float | None = None
    spec: str | None = None

    @property
    def nonlinear(self) -> bool:
        """A plant whose exact-model controller is NL-1 on the spec's own model (the floor)."""
        return self.kind in ("nonlinear", "high-fidelity")

    def build(self, problem: Problem, constraints: list[HybridConstraint], system=None) -> Plant:
        from mmps.mpc.factory import make_plant

        if self.kind == "nonlinear":
            return make_plant(problem, mu=self.mu, system=system)
        if self.kind == "high-fidelity":
            from mmps.bench.runner import make_run_plant
            from mmps.system import FrictionSchedule

            if self.spec is None:
                raise MmpsError("the high-fidelity plant needs the spec file it sits beside")
            return make_run_plant(self.spec, self.kind, FrictionSchedule.constant(self.mu))
        if self.kind not in problem.hybrid_models:
            raise MmpsError(f"plant {self.kind!r}: not 'nonlinear' nor a hybrid model of {problem.name!r} "
                            f"({', '.join(problem.hybrid_models)})")
        if self.mu is not None:
            raise MmpsError("a friction offset needs the nonlinear plant")
        return HybridPlant(problem, problem.hybrid_models[self.kind], constraints)


@dataclass
class Budget:
    """One controller, one reference, one plant: the three terms and the diagnostics."""

    controller: str
    plant: str
    mu: float | None
    horizon: int
    steps: int
    mean: dict[str, float]
    max: dict[str, float]
    measured: dict[str, float]
    runs: dict[str, dict[str, Any]]
    prediction: dict[str, Any] = field(default_factory=dict)
    conservatism: dict[str, Any] = field(default_factory=dict)
    split: dict[str, Any] = field(default_factory=dict)

    @property
    def dominant(self) -> str:
        """The term with the largest mean share (floor included)."""
        return max(TERMS, key=lambda t: self.mean[t])

    def as_dict(self) -> dict[str, Any]:
        return {"controller": self.controller, "plant": self.plant, "mu": self.mu, "horizon": self.horizon,
                "steps": self.steps, "mean": self.mean, "max": self.max, "measured": self.measured,
                "dominant": self.dominant, "runs": self.runs, "prediction": self.prediction,
                "conservatism": self.conservatism,
                "split": {k: v for k, v in self.split.items() if k.endswith("_mean")}}


def _terms(floor: LoopResult, approx: LoopResult, full: LoopResult, key: str) -> dict[str, float]:
    f, a, c = (float(r.metrics[key]) for r in (floor, approx, full))
    return {"floor": f, "constraint": a - f, "model": c - a, "total": c}


def _run_summary(r: LoopResult) -> dict[str, Any]:
    m = r.metrics
    return {"error_mean": m["error_mean"], "error_max": m["error_max"], "time_median_ms": 1e3 * m["time_median"],
            "violations": m["violations"], "fallbacks": m["fallbacks"]}


def exact_controllers(problem: Problem, spec: ControllerSpec, plant: PlantSetup, horizon: int, *, system=None,
                      **options: Any):
    """``(X(C_P), X(A))``: the exact-model controller with the true constraints and with ``A``, predicting with the
    problem's actuator lags (:mod:`mmps.mpc.actuators`) and estimating with the estimator options in ``options``
    (:data:`~mmps.mpc.stages.ESTIMATE_OPTIONS`) as the diagnosed controller does, so that only the model and the
    constraints differ between the three loops."""
    from mmps.mpc.factory import make_controller

    if plant.nonlinear:
        from mmps.mpc.actuators import predicting_actuators
        from mmps.mpc.stages import ESTIMATE_OPTIONS

        est = {k: v for k, v in options.items() if k in ESTIMATE_OPTIONS}

        # the floor is the spec's NL-1 when it declares one (its path-constraint form and options), so that
        # the floor is the NL-1 every benchmark reports
        nl1 = problem.controllers.get("NL-1")
        base = nl1 if nl1 is not None and nl1.target == "nlp" and nl1.model == "nonlinear" else \
            ControllerSpec("X-true", "nonlinear", ("nonlinear",), "nlp")

        def approx(p: Problem, s):
            # a controller without hybrid constraints keeps the true ones: then A is the truth
            cons = [p.hybrid_constraints[c] for c in spec.constraints if c in p.hybrid_constraints]
            return (ApproxConstrainedNL(p, cons, horizon, system=s, name="X-A", **est) if cons else
                    NonlinearController(p, replace(base, name="X-A"), horizon, system=s, **est))

        true = predicting_actuators(problem, system, lambda p, s: NonlinearController(
            p, replace(base, name="X-true"), horizon, system=s, **est))
        return true, predicting_actuators(problem, system, approx)
    # an MMPS plant: the MILP with the plant's model; its true constraints are the controller's ``A``
    names = tuple(spec.constraints)
    x_spec = ControllerSpec("X-true", plant.kind, names, spec.target, spec.solver)
    a_spec = ControllerSpec("X-A", plant.kind, names, spec.target, spec.solver)
    p2 = replace(problem, controllers={**problem.controllers, "X-true": x_spec, "X-A": a_spec})
    return (make_controller(p2, "X-true", horizon, **options), make_controller(p2, "X-A", horizon, **options))


def error_budget(problem: Problem, name: str, reference: Reference, *, steps: int | None = None,
                 horizon: int | None = None, plant: PlantSetup | None = None, system=None,
                 diagnostics: bool = True, n_inputs: int = 400, n_dirs: int = 48, seed: int = 0,
                 **options: Any) -> Budget:
    """The error budget of controller ``name`` tracking ``reference`` (module docstring).

    ``options`` go to :func:`mmps.mpc.factory.make_controller` for ``name`` (and for the exact MILP of an
    MMPS plant), e.g. ``preset="paper"`` or ``budget=0.05``; its estimator options (``offset=True``, ...) go to
    the exact-model controllers too.
    """
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller

    plant = plant or PlantSetup()
    if name not in problem.controllers:
        raise MmpsError(f"unknown controller {name!r} (valid: {', '.join(problem.controllers)})")
    spec = problem.controllers[name]
    horizon = int(horizon or (problem.mpc.horizon if problem.mpc else 10))
    steps = int(steps or (problem.mpc.steps if problem.mpc and problem.mpc.steps else len(reference.states) - 1))
    if problem.model is not None and system is None:
        from mmps.system import System

        system = System.from_problem(problem)
    cons = [problem.hybrid_constraints[c] for c in spec.constraints if c in problem.hybrid_constraints]
    P = plant.build(problem, cons, system)
    x0 = reference.states[0]
    ctrl = make_controller(problem, name, horizon, system=system, **options)
    xt, xa = exact_controllers(problem, spec, plant, horizon, system=system, **options)
    loops = {}
    for key, c in (("exact_true", xt), ("exact_A", xa), ("controller", ctrl)):
        loops[key] = closed_loop(problem, c, P, reference, steps, x0=x0)
    mean = _terms(loops["exact_true"], loops["exact_A"], loops["controller"], "error_mean")
    mx = _terms(loops["exact_true"], loops["exact_A"], loops["controller"], "error_max")
    measured = {"error_mean": float(loops["controller"].metrics["error_mean"]),
                "error_max": float(loops["controller"].metrics["error_max"])}
    total = sum(mean[t] for t in TERMS)
    if abs(total - measured["error_mean"]) > ADD_TOL * max(1.0, abs(total)):
        raise AssertionError(f"budget terms {total} do not add up to the measured {measured['error_mean']}")
    out = Budget(name, plant.kind, plant.mu, horizon, steps, mean, mx, measured,
                 {k: _run_summary(v) for k, v in loops.items()})
    own = model_plant(problem, spec.model, cons)  # the controller's own model (or family) as a plant
    if diagnostics and own is not None:
        if plant.nonlinear:  # cross-check, not a term: the controller on its own model as the plant
            out.runs["on_own_model"] = _run_summary(closed_loop(problem, ctrl, own, reference, steps, x0=x0))
        out.prediction = prediction_errors(problem, own, P, loops["controller"])
        out.split = step_split(problem, own, loops["controller"])
        if cons:
            out.conservatism = conservatism(problem, cons, P, loops["controller"], n_inputs, n_dirs, seed)
    return out


# ---------------------------------------------------------------------------------------- diagnostics
def prediction_errors(problem: Problem, model: HybridPlant | FamilyPlant, plant: Plant,
                      loop: LoopResult) -> dict[str, Any]:
    """One-step and multi-step (over the applied plan) errors of ``model`` against ``plant`` along ``loop``;
    each plan rolled out with ``model.at(x(k))``, the model the controller predicted with (a family's
    member of the measured state for the whole horizon, as in its MILP).

    Per state: RMSE in % of the state's range at horizon step ``j = 1`` and ``j = Np``; in the tracking
    metric: the mean over ``k`` of ``100 ||D (x_M(k+j|k) - x_P(k+j|k))|| / ||D x_ref(k+j)||`` per ``j``.
    """
    n = len(problem.states)
    span = problem.hi[:n] - problem.lo[:n]
    scale = state_scaling(problem.lo[:n], problem.hi[:n])
    Np = loop.horizon
    ref = loop.reference
    dev = []     # (k, j, nx) model minus plant
    metric = []  # (k, j)
    for rec in loop.records:
        U = np.asarray(rec.result.u_plan, float)
        if U.shape[0] != Np:
            continue
        U = np.clip(U, problem.lo[n:], problem.hi[n:])
        xm, xp = rec.x.copy(), rec.x.copy()
        M = model.at(rec.x)
        P = plant.fork(rec.k) if hasattr(plant, "fork") else plant  # a plant with hidden states goes on from k
        d, e = [], []
        for j in range(Np):
            xm, xp = M.step(rec.k + j, xm, U[j]), P.step(rec.k + j, xp, U[j])
            d.append(xm - xp)
            r = ref[min(rec.k + j + 1, len(ref) - 1)]
            num = float(np.linalg.norm((xm - xp) * scale))
            e.append(100.0 * num / max(float(np.linalg.norm(r * scale)), 1e-9))
        dev.append(d)
        metric.append(e)
    D = np.array(dev)
    E = np.array(metric)
    rmse = 100 * np.sqrt((D ** 2).mean(axis=0)) / span  # (Np, nx)
    names = problem.state_names
    return {"one_step_rmse_pct": {s: float(rmse[0, i]) for i, s in enumerate(names)},
            "one_step_max_pct": {s: float(100 * np.abs(D[:, 0, i]).max() / span[i]) for i, s in enumerate(names)},
            "horizon_rmse_pct": {s: float(rmse[-1, i]) for i, s in enumerate(names)},
            "tracking_metric_by_step": [float(v) for v in E.mean(axis=0)],
            "steps": int(len(D))}


def step_split(problem: Problem, model: HybridPlant | FamilyPlant, loop: LoopResult) -> dict[str, Any]:
    """The per-step split of the tracking error along ``loop``: ``e(k+1) = e_plan + e_pred`` exactly.

    With ``a = D (M(x_k, u_k) - x_ref(k+1))`` (where the model says the applied input leads) and
    ``b = D (x(k+1) - M(x_k, u_k))`` (the one-step prediction error), ``e = 100 ||a + b|| / ||D x_ref||``
    is split along the unit error direction ``w = (a + b)/||a + b||``: ``e_plan = 100 a.w / ||D x_ref||``,
    ``e_pred = 100 b.w / ||D x_ref||`` (their sum is ``e``; ``e_pred = 0`` when the model is the plant).
    """
    n = len(problem.states)
    scale = state_scaling(problem.lo[:n], problem.hi[:n])
    plan, pred, total = [], [], []
    for rec in loop.records:
        xm = model.at(rec.x).step(rec.k, rec.x, rec.u)
        a, b = (xm - rec.x_ref_next) * scale, (rec.x_next - xm) * scale
        den = float(np.linalg.norm(rec.x_ref_next * scale))
        den = den if den > ZERO_REFERENCE else 1.0
        norm = float(np.linalg.norm(a + b))
        w = (a + b) / norm if norm > 0 else np.zeros_like(a)
        plan.append(100 * float(a @ w) / den)
        pred.append(100 * float(b @ w) / den)
        total.append(rec.error)
    return {"plan_mean": float(np.mean(plan)), "prediction_mean": float(np.mean(pred)),
            "error_mean": float(np.mean(total)), "plan": plan, "prediction": pred}


def _true_ok(plant: Plant, k: int, x: np.ndarray, U: np.ndarray) -> np.ndarray:
    """Whether each input row of ``U`` satisfies the plant's true constraints at ``x``."""
    if isinstance(plant, SystemPlant):
        p = plant.params_at(k * plant.t_sc)
        V = np.asarray(plant.system.constraints_np(np.tile(x, (len(U), 1)), U, p), float)
        lo, hi = plant.constraint_lo - 1e-6, plant.constraint_hi + 1e-6
        return np.all(np.isfinite(V) & (lo <= V) & (hi >= V), axis=1)
    return np.array([not violated(plant.constraints(k, x, u), plant.constraint_lo, plant.constraint_hi) for u in U])


def _approx_ok(problem: Problem, cons: list[HybridConstraint], x: np.ndarray, U: np.ndarray) -> np.ndarray:
    """Whether each input row of ``U`` satisfies every hybrid constraint of ``cons`` at ``x``."""
    from mmps.fit.constraints import accepts

    Z = np.hstack([np.tile(x, (len(U), 1)), U])
    ok = np.ones(len(U), dtype=bool)
    for c in cons:
        space = c.function.space if isinstance(c, MmpsConstraint) else c.union.space
        ok &= accepts(c, Z[:, [problem.space.index(v) for v in space.names]])
    return ok


def _ray_distance(ok, u: np.ndarray, dirs: np.ndarray, half: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                  ts: np.ndarray) -> float:
    """Shortest distance (unit-box coordinates) from ``u`` to where ``ok`` first fails along the rays
    ``u + t d`` (``d`` unit in those coordinates); rays leaving the input box without failing do not count
    (the box is a bound, not the friction boundary); ``inf`` if none fails, 0 if ``u`` itself fails."""
    if not ok(u[None])[0]:
        return 0.0
    P = u[None, None, :] + ts[None, :, None] * dirs[:, None, :] * half
    inside = np.all((lo - 1e-12 <= P) & (hi + 1e-12 >= P), axis=2)
    good = ok(P.reshape(-1, len(u))).reshape(inside.shape) | ~inside
    fail = ~good
    first = np.where(fail.any(axis=1), ts[np.argmax(fail, axis=1)], np.inf)
    return float(first.min())


def conservatism(problem: Problem, cons: list[HybridConstraint], plant: Plant, loop: LoopResult,
                 n_inputs: int = 400, n_dirs: int = 48, seed: int = 0) -> dict[str, Any]:
    """How much of the true feasible input set ``A`` accepts along ``loop``, and how close ``u_k`` sits
    to each boundary (module docstring)."""
    n = len(problem.states)
    lo, hi = problem.lo[n:], problem.hi[n:]
    half = 0.5 * (hi - lo)
    rng = np.random.default_rng(seed)
    U = rng.uniform(lo, hi, size=(n_inputs, len(lo)))
    dirs = rng.normal(size=(n_dirs, len(lo)))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    ts = np.linspace(0.0, 2.0, 81)[1:]
    cov, ff, d_true, d_app = [], [], [], []
    for rec in loop.records:
        x = rec.x
        t_ok, a_ok = _true_ok(plant, rec.k, x, U), _approx_ok(problem, cons, x, U)
        cov.append(float(a_ok[t_ok].mean()) if t_ok.any() else np.nan)
        ff.append(float((~t_ok[a_ok]).mean()) if a_ok.any() else 0.0)
        u = np.clip(rec.u, lo, hi)
        d_true.append(_ray_distance(lambda V, x=x, k=rec.k: _true_ok(plant, k, x, V), u, dirs, half, lo, hi, ts))
        d_app.append(_ray_distance(lambda V, x=x: _approx_ok(problem, cons, x, V), u, dirs, half, lo, hi, ts))
    d_true, d_app = np.array(d_true), np.array(d_app)
    active = d_app <= ts[0]  # the applied input sits on A's boundary (within one ray step)
    return {"coverage_mean": float(np.nanmean(cov)), "coverage_min": float(np.nanmin(cov)),
            "false_feasible_mean": float(np.mean(ff)),
            "steps_on_A_boundary": int(active.sum()),
            "true_distance_when_on_A_median": float(np.median(d_true[active])) if active.any() else float("nan"),
            "true_distance_median": float(np.median(np.where(np.isfinite(d_true), d_true, 2.0))),
            "violations": int(np.sum(d_true == 0.0)),
            "steps": len(d_true)}
