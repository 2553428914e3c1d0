"""The ``hybrid:`` section: MMPS prediction models and hybrid constraint approximations.

A function of ``z`` is written either as an MMPS expression (lowered exactly to Kripfganz form and
pruned over the variable box) or as mode matrices ``{plus: {A, b}, minus: {A, b}}`` with
``f(z) = max(A+ z + b+) - max(A- z + b-)``, taken exactly as written (no pruning), optionally over a
subset ``variables`` of ``z`` (columns of ``A`` in that order; other variables get coefficient 0).
:func:`dump_hybrid_model` and :func:`dump_hybrid_constraint` write the mode-matrix form, which
:func:`mmps.spec.load` reads back to identical arrays.
"""

from __future__ import annotations

import warnings
from dataclasses import replace
from typing import Any

import numpy as np

from mmps.errors import ExprError, SpecWarning
from mmps.expr import EllipsoidUnion, Kripfganz, ModeSet, Space, check_positive_definite
from mmps.spec.check import Where, suggest
from mmps.spec.context import Scope
from mmps.spec.problem import EllipsoidConstraint, HybridConstraint, HybridModel, MmpsConstraint, ModelFamily
from mmps.spec.safeyaml import load_yaml

RESERVED_MODELS = ("nonlinear", "exact")
MODEL_KEYS = ("outputs", "fit", "description")
MMPS_CONSTRAINT_KEYS = ("mmps", "plus", "minus", "variables", "lo", "hi", "soft", "fit", "description")
ELLIPSOID_KEYS = ("ellipsoids", "variables", "fit", "description")
MAX_ELLIPSOIDS = 1000


def _external(scope: Scope, where: Where, raw: dict) -> tuple[Any, Where, str]:
    """Follow ``{file: path}``: the file's mapping, a :class:`Where` in it, and the source text."""
    where.mapping(raw, required=("file",))
    path = scope.file(where / "file", raw["file"])
    data = load_yaml(path, str(path), scope.lines.setdefault(str(path), {}))
    if isinstance(data, dict) and "file" in data:
        raise Where(str(path), "file", quiet=True).error("a referenced file cannot itself refer to another file")
    return data, Where(str(path), quiet=True), str(path)


def _variables(scope: Scope, where: Where, value: Any) -> list[str]:
    names = list(scope.space.names)
    if value is None:
        return names
    out = where.unique_names(value, names, "a list of variable names",
                             lambda name: f"{where.show(name)} is not a state or input"
                             + ("" if where.quiet else suggest(name, names)))
    if not out:
        raise where.error("expected at least one variable, found an empty list")
    return out


def _modeset(scope: Scope, where: Where, raw: Any, variables: list[str]) -> ModeSet:
    m = where.mapping(raw, required=("A", "b"), what="a mapping {A: matrix, b: vector}")
    A = (where / "A").matrix(m["A"], cols=len(variables))
    b = (where / "b").vector(m["b"])
    if len(b) != A.shape[0]:
        raise (where / "b").error(f"expected {A.shape[0]} numbers (one per row of A), found a list of {len(b)}")
    full = np.zeros((len(b), scope.space.n))
    for j, name in enumerate(variables):
        full[:, scope.space.index(name)] = A[:, j]
    return ModeSet(scope.space, full, b)


def _function(scope: Scope, where: Where, raw: Any, extra: tuple[str, ...] = ()) -> Kripfganz:
    """An MMPS expression or a mode-matrix mapping ``{plus, minus?, variables?}``."""
    if isinstance(raw, dict):
        m = where.mapping(raw, required=("plus",), optional=("minus", "variables") + extra,
                          what="an MMPS expression or a mapping {plus: {A, b}, minus: {A, b}}")
        variables = _variables(scope, where / "variables", m.get("variables"))
        plus = _modeset(scope, where / "plus", m["plus"], variables)
        if "minus" in m:
            minus = _modeset(scope, where / "minus", m["minus"], variables)
        else:
            minus = ModeSet(scope.space, np.zeros((1, scope.space.n)), np.zeros(1))
        return Kripfganz(plus, minus)
    return scope.kripfganz(where, raw)


def hybrid_model(scope: Scope, where: Where, name: str, raw: Any, states: list[str]) -> HybridModel:
    source = "inline"
    if isinstance(raw, dict) and "file" in raw:
        raw, where, source = _external(scope, where, raw)
    m = where.mapping(raw, required=("outputs",), optional=MODEL_KEYS[1:],
                      what="a mapping {outputs: {state: function}} or {file: path}")
    w = where / "outputs"
    outs = w.mapping(m["outputs"], required=states, what="a mapping with one function per state")
    functions = {s: _function(scope, w / s, outs[s]) for s in states}
    fit = m.get("fit", {})
    if not isinstance(fit, dict):
        raise (where / "fit").expected("a mapping (free-form fit metadata)", fit)
    return HybridModel(name, functions, source, fit=fit)


def model_family(scope: Scope, where: Where, name: str, raw: Any, states: list[str]) -> ModelFamily:
    """``{family: {select: state, bands: [e_1, .., e_K], members: [model, ..]}}``: ``K + 1`` models, member
    ``i`` used in the band ``e_i <= x_select < e_(i+1)``; each member is what ``models:`` takes (``{file:
    path}`` or inline ``{outputs: ...}``); a member with fewer modes than another is padded to the largest
    counts (:func:`_padded`), so all share one MILP layout."""
    m = where.mapping(raw, required=("family",), optional=("description",))
    fw = where / "family"
    f = fw.mapping(m["family"], required=("select", "bands", "members"),
                   what="a mapping {select: state, bands: [band edges], members: [models]}")
    select = (fw / "select").text(f["select"])
    if select not in states:
        raise (fw / "select").error(f"the selector must be a state, found {fw.show(select)}{suggest(select, states)} "
                                    f"(states: {', '.join(states)})")
    index = states.index(select)
    lo, hi = scope.lo[index], scope.hi[index]
    bw = fw / "bands"
    bands = [scope.constant(bw.at(i), v) for i, v in enumerate(bw.sequence(f["bands"], "a list of band edges"))]
    for i, e in enumerate(bands):
        if not lo < e < hi:
            raise bw.at(i).error(f"a band edge must lie inside {select}'s bounds ({lo:g}, {hi:g}), found {e:g}")
        if i and not e > bands[i - 1]:
            raise bw.at(i).error(f"band edges must increase, found {e:g} after {bands[i - 1]:g}")
    mw = fw / "members"
    items = mw.sequence(f["members"], "a list of models (one per band)")
    if len(items) != len(bands) + 1:
        raise mw.error(f"{len(bands)} band edges make {len(bands) + 1} bands, so {len(bands) + 1} members; "
                       f"found {len(items)}")
    members = []
    for i, item in enumerate(items):
        if isinstance(item, dict) and "family" in item:
            raise mw.at(i).error("a member is a model ({file: path} or {outputs: ...}), not a family")
        members.append(hybrid_model(scope, mw.at(i), f"{name}{i + 1}", item, states))
    return ModelFamily(name, select, index, tuple(bands), tuple(_padded(scope, members)))


def _padded(scope: Scope, members: list[HybridModel]) -> list[HybridModel]:
    """The members with every state's function padded to the largest counts of any member (one MILP layout;
    :meth:`~mmps.expr.Kripfganz.padded`: the same functions on the box), recorded under ``fit["padded_from"]``."""
    names = list(scope.space.names)
    top = {s: tuple(max(m.modes[s][j] for m in members) for j in (0, 1)) for s in members[0].modes}
    out = []
    for m in members:
        if m.modes == top:
            out.append(m)
            continue
        outputs = {}
        for s, k in m.outputs.items():
            idx = [names.index(v) for v in k.space.names]
            outputs[s] = k.padded(*top[s], scope.lo[idx], scope.hi[idx])
        out.append(replace(m, outputs=outputs, fit={**m.fit, "padded_from": _counts(m)}))
    return out


def _counts(model: HybridModel) -> str:
    return ", ".join(f"{s} {p}+{m}" for s, (p, m) in model.modes.items())


def hybrid_constraint(scope: Scope, where: Where, name: str, raw: Any) -> HybridConstraint:
    source = "inline"
    if isinstance(raw, dict) and "file" in raw:
        raw, where, source = _external(scope, where, raw)
    if not isinstance(raw, dict):
        raise where.expected("a mapping {mmps: expr, lo, hi}, {plus, minus, lo, hi} or {ellipsoids: [...]}", raw)
    fit = raw.get("fit", {})
    if not isinstance(fit, dict):
        raise (where / "fit").expected("a mapping (free-form fit metadata)", fit)
    if "ellipsoids" in raw:
        if "soft" in raw:
            raise (where / "soft").error("an ellipsoid union cannot be soft (its violation is not linear); "
                                         "approximate the region by an MMPS constraint to soften it")
        m = where.mapping(raw, required=("ellipsoids",), optional=ELLIPSOID_KEYS[1:])
        return EllipsoidConstraint(name, _ellipsoids(scope, where, m), source, fit=fit)
    if "mmps" in raw:
        m = where.mapping(raw, required=("mmps",), optional=("lo", "hi", "soft", "fit", "description"))
        function = scope.kripfganz(where / "mmps", m["mmps"])
    elif "plus" in raw:
        m = where.mapping(raw, required=("plus",), optional=("minus", "variables", "lo", "hi", "soft", "fit",
                                                             "description"))
        function = _function(scope, where, {k: m[k] for k in ("plus", "minus", "variables") if k in m})
    else:
        keys = f"{len(raw)} other key(s)" if where.quiet else f"keys {sorted(raw)}"
        raise where.error("expected one of the keys mmps (an MMPS expression), plus/minus (mode matrices) "
                          f"or ellipsoids, found {keys}")
    if "lo" not in m:
        warnings.warn(f"{where.file or '<spec>'}: {where.path}: lo not given; a hybrid constraint's lo defaults to 0 "
                      "(the paper's 0 <= g <= 1), unlike a true constraint's -inf: write lo explicitly",
                      SpecWarning, stacklevel=2)
    lo = scope.constant(where / "lo", m.get("lo", 0.0))
    hi = scope.constant(where / "hi", m.get("hi", 1.0))
    if lo > hi:
        raise where.error(f"lo ({lo:g}) must not exceed hi ({hi:g})")
    soft = soft_weight(scope, where / "soft", m["soft"]) if "soft" in m else 0.0
    return MmpsConstraint(name, function, lo, hi, source, fit=fit, soft=soft)


def soft_weight(scope: Scope, where: Where, raw: Any) -> float:
    """The weight ``W > 0`` of a soft constraint's l1 penalty."""
    w = scope.constant(where, raw)
    if not w > 0:
        raise where.error(f"expected a positive penalty weight, found {w:g}")
    return w


def _ellipsoids(scope: Scope, where: Where, m: dict) -> EllipsoidUnion:
    variables = _variables(scope, where / "variables", m.get("variables"))
    n = len(variables)
    items = (where / "ellipsoids").sequence(m["ellipsoids"], "a list of {center, Q}")
    if not items:
        raise (where / "ellipsoids").error("expected at least one ellipsoid, found an empty list")
    if len(items) > MAX_ELLIPSOIDS:
        raise (where / "ellipsoids").error(f"{len(items)} ellipsoids (limit {MAX_ELLIPSOIDS})")
    centers, Qs = [], []
    for e, item in enumerate(items):
        w = (where / "ellipsoids").at(e)
        em = w.mapping(item, required=("center", "Q"))
        centers.append((w / "center").vector(em["center"], n))
        Q = (w / "Q").matrix(em["Q"], rows=n, cols=n)
        try:
            check_positive_definite(Q, "Q")
        except ExprError as exc:
            raise (w / "Q").error(str(exc)) from None
        Qs.append(Q)
    try:
        return EllipsoidUnion(Space.of(variables), np.array(centers), np.array(Qs))
    except ExprError as exc:
        raise (where / "ellipsoids").error(str(exc)) from None


# --- dumping -------------------------------------------------------------------------------------
def _floats(a: np.ndarray) -> list:
    return np.asarray(a, dtype=float).tolist()


def _plain(obj: Any) -> Any:
    """Fit metadata as plain YAML-safe Python (numpy scalars and arrays converted)."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def dump_function(k: Kripfganz) -> dict[str, Any]:
    """``{variables, plus: {A, b}, minus: {A, b}}`` of a Kripfganz form (plain lists of floats)."""
    return {
        "variables": list(k.space.names),
        "plus": {"A": _floats(k.plus.A), "b": _floats(k.plus.b)},
        "minus": {"A": _floats(k.minus.A), "b": _floats(k.minus.b)},
    }


def dump_hybrid_model(model: HybridModel) -> dict[str, Any]:
    """The mapping a fitted model file holds: ``{outputs: {state: modes}, fit: {...}}``."""
    out: dict[str, Any] = {"outputs": {s: dump_function(k) for s, k in model.outputs.items()}}
    if model.fit:
        out["fit"] = _plain(model.fit)
    return out


def dump_hybrid_constraint(c: HybridConstraint) -> dict[str, Any]:
    """The mapping a fitted constraint file holds (modes with ``lo``/``hi``, or ``ellipsoids``)."""
    if isinstance(c, EllipsoidConstraint):
        u = c.union
        out: dict[str, Any] = {
            "variables": list(u.space.names),
            "ellipsoids": [{"center": _floats(u.centers[e]), "Q": _floats(u.Q[e])} for e in range(u.count)],
        }
    else:
        out = {**dump_function(c.function), "lo": float(c.lo), "hi": float(c.hi)}
        if c.soft:
            out["soft"] = float(c.soft)
    if c.fit:
        out["fit"] = _plain(c.fit)
    return out


# --- the optional MPC terms (mpc: section) -------------------------------------------------------
def _per_name(scope: Scope, where: Where, raw: Any, names: list[str], positive: bool) -> dict[str, float]:
    items = where.mapping(raw, optional=names, what="a mapping of names to numbers")
    out = {}
    for n, v in items.items():
        x = scope.constant(where / n, v)
        if x < 0 or (positive and x == 0):
            raise (where / n).error(f"expected a {'positive' if positive else 'nonnegative'} number, found {x:g}")
        out[n] = x
    return out


def mpc_terms(scope: Scope, where: Where, m: dict, weights: dict, p) -> dict[str, Any]:
    """The optional terms of ``mpc:`` as :class:`~mmps.spec.problem.MpcSettings` fields:
    ``weights: {delta_inputs: {u: w}, terminal: {x: w}}`` (terminal: states not listed keep ``Theta_x``),
    ``rate_bounds: {u: R}``, ``soft_bounds: {states: W | {x: W}, margin: 0.1}``, ``objective: l1 | quadratic``,
    ``actuator_lags: {u: tau}`` (seconds)."""
    xs, us = p.state_names, p.input_names
    out: dict[str, Any] = {}
    if "objective" in m:
        out["objective"] = (where / "objective").choice(m["objective"], ("l1", "quadratic"))
    if weights.get("delta_inputs") is not None:
        d = _per_name(scope, where / "weights" / "delta_inputs", weights["delta_inputs"], us, False)
        out["theta_du"] = np.array([d.get(u, 0.0) for u in us])
    if weights.get("terminal") is not None:
        t = _per_name(scope, where / "weights" / "terminal", weights["terminal"], xs, False)
        theta_x = weights.get("states") or {}
        out["theta_terminal"] = np.array([t[s] if s in t else scope.constant(where / "weights" / "states" / s,
                                                                             theta_x.get(s, 0.0)) for s in xs])
    if m.get("rate_bounds") is not None:
        r = _per_name(scope, where / "rate_bounds", m["rate_bounds"], us, True)
        out["du_max"] = np.array([r.get(u, np.inf) for u in us])
    if m.get("actuator_lags") is not None:
        out["actuator_lags"] = _per_name(scope, where / "actuator_lags", m["actuator_lags"], us, True)
    if m.get("soft_bounds") is not None:
        sw = where / "soft_bounds"
        sb = sw.mapping(m["soft_bounds"], required=("states",), optional=("margin",),
                        what="a mapping {states: W or {state: W}, margin: fraction of the box width}")
        raw = sb["states"]
        if isinstance(raw, dict):
            ws = _per_name(scope, sw / "states", raw, xs, True)
            out["soft_states"] = np.array([ws.get(s, 0.0) for s in xs])
        else:
            out["soft_states"] = np.full(len(xs), soft_weight(scope, sw / "states", raw))
        if "margin" in sb:
            margin = scope.constant(sw / "margin", sb["margin"])
            if margin <= 0:
                raise (sw / "margin").error(f"expected a positive fraction of the box width, found {margin:g}")
            out["soft_margin"] = margin
    return out
