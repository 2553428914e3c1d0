"""Load a spec (``docs/spec.md``) into a :class:`Problem`, checking everything on the way.

Sections are read in dependency order (parameters, states/inputs, definitions, model, outputs,
constraints, hybrid, controllers, mpc), whatever their order in the file. Every error is a
:class:`SpecError` naming the file, the key path, what was expected and what was found.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any

import numpy as np

from mmps.errors import ExprError, SpecError
from mmps.expr import Expr, Space, evaluate, substitute, to_mmps
from mmps.spec.check import Where, suggest
from mmps.spec.context import Scope, allowed_folders
from mmps.spec.hybrid import RESERVED_MODELS, hybrid_constraint, hybrid_model, model_family, mpc_terms, soft_weight
from mmps.spec.limits import MAX_HORIZON, check_horizon
from mmps.spec.problem import (
    ControllerSpec,
    EllipsoidConstraint,
    HybridModel,
    MpcSettings,
    NonlinearConstraint,
    NonlinearModel,
    Problem,
    Reference,
    Variable,
)
from mmps.spec.reference import read_csv_reference
from mmps.spec.safeyaml import line_of, loads_yaml, read_text

FORMAT_VERSION = 1
TOP_KEYS = ("mmps", "name", "description", "states", "inputs", "parameters", "definitions", "model",
            "constraints", "outputs", "hybrid", "controllers", "mpc", "scenarios")
MAX_VARIABLES = 1000
MAX_STEPS = 1_000_000
TARGETS = ("milp", "miqcp", "nlp")
#: the back ends that take each target (mmps.solvers)
SOLVERS = {"milp": ("highs", "scip", "gurobi", "modebb"), "miqcp": ("scip",), "nlp": ("ipopt",)}


def load(path: str | Path, allow: Iterable[str | Path] | None = None) -> Problem:
    """Read and check the spec file at ``path``; ``allow``: folders beyond the spec's own that its
    ``file:`` / ``csv:`` references may use (default: the ``MMPS_ALLOW_FILES`` environment variable)."""
    path = Path(path)
    return loads(read_text(path, str(path)), file=path, allow=allow)


def loads(text: str, file: str | Path | None = None, allow: Iterable[str | Path] | None = None) -> Problem:
    """Check a spec given as text; ``file`` names it in errors and anchors relative paths."""
    name = str(file) if file is not None else None
    base = Path(file).resolve().parent if file is not None else Path.cwd()
    scope = Scope(base, allowed_folders(allow))
    raw = loads_yaml(text, name, scope.lines.setdefault(name, {}))
    try:
        p = _Loader(Where(name), scope).problem(raw, Path(file) if file is not None else None)
    except SpecError as exc:
        line = line_of(scope.lines.get(exc.file, {}), exc.path)
        if line is None:
            raise
        raise SpecError(f"{exc.detail} (line {line})", file=exc.file, path=exc.path) from None
    p.data = raw
    return p


def load_mapping(data: Any, name: str | None = None, base: str | Path | None = None) -> Problem:
    """Check a spec given as plain Python data (what the YAML would parse to); errors name ``name`` and
    the key path; relative file paths are anchored at ``base`` (default: the working directory)."""
    p = _Loader(Where(name), Scope(Path(base).resolve() if base is not None else Path.cwd())).problem(data, None)
    p.data = data
    return p


def _opt(mapping: dict, key: str) -> Any:
    """An optional section: ``{}`` when absent or null (anything else is checked by its reader)."""
    value = mapping.get(key)
    return {} if value is None else value


class _Loader:
    def __init__(self, where: Where, scope: Scope):
        self.w, self.s = where, scope

    def problem(self, raw: Any, file: Path | None) -> Problem:
        w, s = self.w, self.s
        required = ("mmps", "name", "states", "inputs")
        top = w.mapping(raw, required=required, optional=[k for k in TOP_KEYS if k not in required],
                        what="a mapping (the spec's top-level keys)")
        version = top["mmps"]
        if version != FORMAT_VERSION:
            raise (w / "mmps").error(f"expected the format version {FORMAT_VERSION}, found {version!r}")
        name = (w / "name").text(top["name"])
        description = (w / "description").text(top["description"]) if "description" in top else ""
        params, param_exprs = self.parameters(_opt(top, "parameters"))
        states = self.variables("states", top["states"], "state", minimum=1)
        inputs = self.variables("inputs", _opt(top, "inputs"), "input", minimum=0)
        variables = states + inputs
        s.space = Space.of([v.name for v in variables])
        s.lo = np.array([v.lo for v in variables])
        s.hi = np.array([v.hi for v in variables])
        state_names = [v.name for v in states]
        p = Problem(name=name, file=file, states=states, inputs=inputs, parameters=params,
                    description=description, parameter_exprs=param_exprs)
        p.definitions = self.definitions(_opt(top, "definitions"))
        s.definitions = p.definitions
        # outputs are declared before the model and constraints are read so that constraints may use them
        out_raw = w.named(_opt(top, "outputs"), "a mapping of output names to expressions")
        for key in out_raw:
            s.declare(w / "outputs" / key, key, "output")
        if "model" in top:
            p.model = self.model(top["model"], state_names)
        p.outputs = self.outputs(out_raw)
        p.constraints = self.constraints(_opt(top, "constraints"))
        if p.model is not None and p.model.kind == "discrete":
            exact = self.exact(p.model, state_names)
            if exact is not None:
                p.hybrid_models["exact"] = exact
        self.hybrid(_opt(top, "hybrid"), p, state_names)
        p.controllers = self.controllers(_opt(top, "controllers"), p)
        if "mpc" in top:
            p.mpc = self.mpc(top["mpc"], p)
            for key in p.controllers:
                try:
                    check_horizon(p, key, p.mpc.horizon)
                except SpecError as exc:
                    raise (w / "mpc" / "horizon").error(exc.detail) from None
        p.scenarios = self.scenarios(_opt(top, "scenarios"))
        return p

    # --- declarations ------------------------------------------------------------------------------
    def parameters(self, raw: Any) -> tuple[dict[str, float], dict[str, Expr]]:
        w = self.w / "parameters"
        items = w.named(raw, "a mapping of parameter names to numbers or expressions")
        values: dict[str, float] = {}
        exprs: dict[str, Expr] = {}
        for key in items:  # declare all first so a forward reference gets a precise message
            self.s.declare(w / key, key, "parameter")
        for key, value in items.items():
            kw = w / key
            if isinstance(value, dict):
                m = kw.mapping(value, required=("value",), optional=("description", "unit"))
                value, kw = m["value"], kw / "value"
            expr = self.s.expression(kw, value, values, "numbers and earlier parameters")
            values[key] = Scope.value(kw, expr, values)
            exprs[key] = expr
            self.s.parameters[key] = values[key]
        return values, exprs

    def variables(self, section: str, raw: Any, kind: str, minimum: int) -> list[Variable]:
        w = self.w / section
        items = w.named(raw, f"a mapping of {kind} names to {{bounds: [lo, hi]}}")
        if len(items) < minimum:
            raise w.error(f"expected at least {minimum} {kind}, found none")
        if len(items) > MAX_VARIABLES:
            raise w.error(f"{len(items)} {kind}s (limit {MAX_VARIABLES})")
        out = []
        for key, value in items.items():
            kw = w / key
            self.s.declare(kw, key, kind)
            if isinstance(value, list):
                value = {"bounds": value}
            m = kw.mapping(value, required=("bounds",), optional=("unit", "description"),
                           what="a mapping {bounds: [lo, hi], unit, description} or a list [lo, hi]")
            bw = kw / "bounds"
            b = bw.sequence(m["bounds"], "a list [lo, hi]")
            if len(b) != 2:
                raise bw.error(f"expected a list [lo, hi], found a list of {len(b)}")
            lo, hi = self.s.constant(bw.at(0), b[0]), self.s.constant(bw.at(1), b[1])
            if not lo < hi:
                raise bw.error(f"expected lo < hi, found [{lo:g}, {hi:g}]")
            unit = (kw / "unit").text(m["unit"]) if "unit" in m else ""
            desc = (kw / "description").text(m["description"]) if "description" in m else ""
            out.append(Variable(key, lo, hi, unit, desc))
        return out

    def _base(self) -> list[str]:
        return list(self.s.space.names) + list(self.s.parameters)

    def definitions(self, raw: Any) -> dict[str, Expr]:
        w = self.w / "definitions"
        items = w.named(raw, "a mapping of definition names to expressions")
        for key in items:  # declare all first so a forward reference gets a precise message
            self.s.declare(w / key, key, "definition")
        out: dict[str, Expr] = {}
        for key, value in items.items():
            kw = w / key
            if isinstance(value, dict):
                m = kw.mapping(value, required=("expr",), optional=("description", "unit"))
                value, kw = m["expr"], kw / "expr"
            out[key] = self.s.expression(kw, value, self._base() + list(out),
                                         "states, inputs, parameters and earlier definitions")
        return out

    def model(self, raw: Any, states: list[str]) -> NonlinearModel:
        w = self.w / "model"
        m = w.mapping(raw, required=("kind", "equations"), optional=("sample_time", "substeps", "description"))
        kind = (w / "kind").choice(m["kind"], ("discrete", "continuous"))
        sample_time = None
        if "sample_time" in m:
            sample_time = self.s.constant(w / "sample_time", m["sample_time"])
            if sample_time <= 0:
                raise (w / "sample_time").error(f"expected a positive number, found {sample_time:g}")
        elif kind == "continuous":
            raise w.error("missing required key 'sample_time' (a continuous model needs the control step)")
        substeps = 1
        if "substeps" in m:
            substeps = (w / "substeps").integer(m["substeps"], 1, 10_000)
            if kind == "discrete" and substeps != 1:
                raise (w / "substeps").error("substeps only applies to continuous models")
        ew = w / "equations"
        eqs = ew.mapping(m["equations"], required=states, what="a mapping with one equation per state")
        allowed = self._base() + list(self.s.definitions)
        equations = {s: self.s.expression(ew / s, eqs[s], allowed, "states, inputs, parameters and definitions")
                     for s in states}
        return NonlinearModel(kind, equations, sample_time, substeps)

    def outputs(self, raw: dict[str, Any]) -> dict[str, Expr]:
        w = self.w / "outputs"
        out: dict[str, Expr] = {}
        for key, value in raw.items():
            allowed = self._base() + list(self.s.definitions) + list(out)
            out[key] = self.s.expression(w / key, value, allowed,
                                         "states, inputs, parameters, definitions and earlier outputs")
        return out

    def constraints(self, raw: Any) -> dict[str, NonlinearConstraint]:
        w = self.w / "constraints"
        items = w.named(raw, "a mapping of constraint names to {expr, lo, hi}")
        allowed = self._base() + list(self.s.definitions) + [k for k, v in self.s.kinds.items() if v == "output"]
        out = {}
        for key, value in items.items():
            kw = w / key
            m = kw.mapping(value, required=("expr",), optional=("lo", "hi", "soft", "description"),
                           what="a mapping {expr, lo, hi}")
            if "lo" not in m and "hi" not in m:
                raise kw.error("give at least one of lo and hi")
            expr = self.s.expression(kw / "expr", m["expr"], allowed,
                                     "states, inputs, parameters, definitions and outputs")
            lo = self.s.constant(kw / "lo", m["lo"]) if "lo" in m else -np.inf
            hi = self.s.constant(kw / "hi", m["hi"]) if "hi" in m else np.inf
            if lo > hi:
                raise kw.error(f"lo ({lo:g}) must not exceed hi ({hi:g})")
            soft = soft_weight(self.s, kw / "soft", m["soft"]) if "soft" in m else 0.0
            out[key] = NonlinearConstraint(key, expr, lo, hi, soft)
        return out

    def exact(self, model: NonlinearModel, states: list[str]) -> HybridModel | None:
        """The hybrid model ``exact`` when every equation of a discrete model is MMPS."""
        outputs = {}
        for s in states:
            full = substitute(model.equations[s], self.s.definitions)
            try:
                tree = to_mmps(full, self.s.space, self.s.parameters)
            except ExprError:
                return None
            outputs[s] = self.s.kripfganz_of(self.w / "model" / "equations" / s, tree)
        return HybridModel("exact", outputs, "model")

    # --- hybrid ------------------------------------------------------------------------------------
    def hybrid(self, raw: Any, p: Problem, states: list[str]) -> None:
        w = self.w / "hybrid"
        h = w.mapping(raw, optional=("models", "constraints"))
        mw = w / "models"
        for key, value in mw.named(_opt(h, "models"), "a mapping of model names to models").items():
            if key in RESERVED_MODELS:
                raise (mw / key).error(f"the model name {key!r} is reserved")
            if isinstance(value, dict) and "family" in value:
                p.model_families[key] = model_family(self.s, mw / key, key, value, states)
            else:
                p.hybrid_models[key] = hybrid_model(self.s, mw / key, key, value, states)
        cw = w / "constraints"
        for key, value in cw.named(_opt(h, "constraints"), "a mapping of constraint names").items():
            if key == "nonlinear":
                raise (cw / key).error("the constraint name 'nonlinear' is reserved")
            p.hybrid_constraints[key] = hybrid_constraint(self.s, cw / key, key, value)

    def controllers(self, raw: Any, p: Problem) -> dict[str, ControllerSpec]:
        w = self.w / "controllers"
        out = {}
        items = w.labels(raw, "a mapping of controller names to controllers")
        models = ["nonlinear"] + list(p.hybrid_models) + list(p.model_families)
        cons = ["nonlinear"] + list(p.hybrid_constraints)
        for key, value in items.items():
            kw = w / key
            m = kw.mapping(value, required=("model",),
                           optional=("constraints", "target", "solver", "starts", "options", "description"))
            model = (kw / "model").text(m["model"])
            if model not in models:
                raise (kw / "model").error(f"unknown model {model!r}{suggest(model, models)} "
                                           f"(known: {', '.join(models)})")
            cl = m.get("constraints", [])
            names = (kw / "constraints").unique_names(
                [cl] if isinstance(cl, str) else cl, cons, "a list of constraint names",
                lambda c: f"unknown constraint {c!r}{suggest(c, cons)} (known: {', '.join(cons)})")
            ellipsoids = any(isinstance(p.hybrid_constraints.get(c), EllipsoidConstraint) for c in names)
            if "target" in m:
                target = (kw / "target").choice(m["target"], TARGETS)
            else:
                target = "nlp" if model == "nonlinear" else "miqcp" if ellipsoids else "milp"
            if target != "nlp" and model == "nonlinear":
                raise (kw / "target").error(f"target {target} needs a hybrid model, found model 'nonlinear'")
            if target != "nlp" and "nonlinear" in names:
                raise (kw / "constraints").error(f"target {target} cannot take the 'nonlinear' constraints")
            if target == "milp" and ellipsoids:
                raise (kw / "target").error("ellipsoid constraints need target miqcp (or nlp), found milp")
            solver = (kw / "solver").choice(m["solver"], SOLVERS[target]) if "solver" in m else None
            starts = (kw / "starts").integer(m["starts"], 1, 1000) if "starts" in m else 1
            options = {}
            if "options" in m and target != "nlp":
                raise (kw / "options").error("solver options are not read from a spec (no back end would see "
                                             "them); remove the key, and set them in Python with SolveOptions("
                                             "highs_options=..., scip_options=...)")
            if "options" in m:
                options = self.nl_options(kw / "options", m["options"], p)
            out[key] = ControllerSpec(key, model, tuple(names), target, solver, starts, options)
        return out

    def nl_options(self, w, raw: Any, p: Problem) -> dict[str, Any]:
        """An NL controller's ``options``: ``method`` (ipopt | rti), ``bounds`` ({quantity: number})."""
        m = w.mapping(raw, optional=("method", "bounds"))
        out: dict[str, Any] = {}
        if "method" in m:
            out["method"] = (w / "method").choice(m["method"], ("ipopt", "rti"))
        if "bounds" in m:
            known = list(p.definitions) + list(getattr(p, "outputs", None) or {})
            bounds = {}
            for name, value in (w / "bounds").named(m["bounds"], "a mapping of quantities to numbers").items():
                if name not in known:
                    raise (w / "bounds" / name).error(f"unknown quantity {name!r}{suggest(name, known)} "
                                                      "(expected a definition or output of the spec)")
                bounds[name] = (w / "bounds" / name).number(value)
            out["bounds"] = bounds
        return out

    # --- mpc ---------------------------------------------------------------------------------------
    def mpc(self, raw: Any, p: Problem) -> MpcSettings:
        w = self.w / "mpc"
        m = w.mapping(raw, required=("horizon", "weights", "reference"),
                      optional=("initial_state", "steps", "rate_bounds", "soft_bounds", "objective",
                                "actuator_lags"))
        horizon = (w / "horizon").integer(m["horizon"], 1, MAX_HORIZON)
        ww = w / "weights"
        wm = ww.mapping(m["weights"], optional=("states", "inputs", "delta_inputs", "terminal"))
        theta_x = self.weights(ww / "states", _opt(wm, "states"), p.state_names)
        theta_u = self.weights(ww / "inputs", _opt(wm, "inputs"), p.input_names)
        terms = mpc_terms(self.s, w, m, wm, p)
        ref = self.reference(w / "reference", m["reference"], p)
        if "initial_state" in m:
            iw = w / "initial_state"
            im = iw.mapping(m["initial_state"], required=p.state_names, what="a mapping of every state to a number")
            x0 = np.array([self.s.constant(iw / s, im[s]) for s in p.state_names])
        else:
            x0 = np.array(ref.states[0], dtype=float)
        for v, x in zip(p.states, x0, strict=True):
            if not v.lo <= x <= v.hi:
                raise (w / "initial_state" / v.name).error(
                    f"initial value {x:g} is outside the bounds [{v.lo:g}, {v.hi:g}]")
        if "steps" in m:
            steps = (w / "steps").integer(m["steps"], 1, MAX_STEPS)
        elif len(ref.times) > 1:
            steps = len(ref.times) - 1
        else:
            raise w.error("missing required key 'steps' (a constant reference does not fix the length)")
        return MpcSettings(horizon, theta_x, theta_u, ref, x0, steps, **terms)

    def weights(self, w: Where, raw: Any, names: list[str]) -> np.ndarray:
        items = w.mapping(raw, optional=names, what="a mapping of names to weights")
        out = np.zeros(len(names))
        for i, n in enumerate(names):
            if n in items:
                out[i] = self.s.constant(w / n, items[n])
                if out[i] < 0:
                    raise (w / n).error(f"weights must be >= 0, found {out[i]:g}")
        return out

    def reference(self, w: Where, raw: Any, p: Problem) -> Reference:
        if isinstance(raw, dict) and "csv" in raw:
            m = w.mapping(raw, required=("csv",))
            path = self.s.file(w / "csv", m["csv"])
            dt = p.model.sample_time if p.model is not None else None
            return read_csv_reference(path, p.state_names, p.input_names, dt, w / "csv")
        m = w.mapping(raw, required=p.state_names, optional=p.input_names,
                      what="{csv: file} or a mapping of every state (and optionally inputs) to a number")
        x = np.array([[self.s.constant(w / s, m[s]) for s in p.state_names]])
        u = None
        if any(n in m for n in p.input_names):
            u = np.array([[self.s.constant(w / n, m[n]) if n in m else 0.0 for n in p.input_names]])
        return Reference(times=np.zeros(1), states=x, inputs=u, source="constant")

    def scenarios(self, raw: Any) -> dict[str, dict[str, Any]]:
        w = self.w / "scenarios"
        items = w.labels(raw, "a mapping of scenario names to mappings")
        for key, value in items.items():
            if not isinstance(value, dict):
                raise (w / key).expected("a mapping", value)
        return {k: dict(v) for k, v in items.items()}


def evaluate_parameters(problem: Problem, overrides: dict[str, float] | None = None) -> dict[str, float]:
    """Parameter values with some overridden (e.g. a scenario's ``mu0``); later parameters that are
    expressions of an overridden one are recomputed."""
    overrides = dict(overrides or {})
    unknown = [k for k in overrides if k not in problem.parameter_exprs]
    if unknown:
        raise SpecError(f"unknown parameter {unknown[0]!r}{suggest(unknown[0], problem.parameter_exprs)}")
    values: dict[str, float] = {}
    for key, expr in problem.parameter_exprs.items():
        values[key] = float(overrides[key]) if key in overrides else float(evaluate(expr, values))
    return values


__all__ = ["load", "loads", "load_mapping", "evaluate_parameters"]
