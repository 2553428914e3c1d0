"""Problems declared in Python: the same :class:`Problem` a YAML spec gives, checked by the same loader.

A :class:`ProblemBuilder` collects the sections of ``docs/spec.md`` as plain data (expressions as text:
sympy expressions are printed in the spec's expression language, strings are kept and go through the
safe parser) and :meth:`ProblemBuilder.build` runs the spec checker on it, so errors are the YAML
ones with the key path (``mpc.weights.states.v``) instead of a line number. ``problem.to_yaml()``
writes the spec that loads back to the same problem.

>>> import sympy as sp
>>> from mmps.spec.build import ProblemBuilder
>>> b = ProblemBuilder("integrator")
>>> x, u = b.state("x", -5, 5), b.input("u", -1, 1)
>>> b.model({"x": x + u})
>>> b.controller("exact-box", model="exact")
>>> b.mpc(horizon=3, weights={"states": {"x": 1.0}}, reference={"x": 0.0}, initial_state={"x": 2.0}, steps=5)
>>> p = b.build()
>>> p.hybrid_models["exact"].modes
{'x': (1, 1)}
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp
from sympy.printing.str import StrPrinter

from mmps.errors import SpecError
from mmps.spec.load import FORMAT_VERSION, load_mapping
from mmps.spec.problem import Problem


class _SpecPrinter(StrPrinter):
    """sympy -> the spec's expression language (``max``, ``min``, ``abs``; ``**`` powers)."""

    def _print_Max(self, e):  # noqa: N802 (sympy's printer protocol)
        return f"max({', '.join(self._print(a) for a in e.args)})"

    def _print_Min(self, e):  # noqa: N802
        return f"min({', '.join(self._print(a) for a in e.args)})"

    def _print_Abs(self, e):  # noqa: N802
        return f"abs({self._print(e.args[0])})"

    def _print_Exp1(self, e):  # noqa: N802
        return "exp(1)"

    def _print_Float(self, e):  # noqa: N802
        return repr(float(e))


def expression_text(value: Any) -> Any:
    """A spec expression: sympy printed as text, numbers and text unchanged (checked on build)."""
    if isinstance(value, sp.Basic):
        if value.is_Number:
            return float(value)
        return _SpecPrinter().doprint(value)
    return _plain(value)


def _plain(value: Any) -> Any:
    """numpy / sympy values as plain YAML-safe Python (lists, floats); anything else unchanged."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, sp.Basic):
        return expression_text(value)
    return value


def _drop_none(**items: Any) -> dict[str, Any]:
    return {k: _plain(v) for k, v in items.items() if v is not None}


class ProblemBuilder:
    """Collect a spec's sections from Python, then :meth:`build` the checked :class:`Problem`.

    ``state`` / ``input`` / ``parameter`` / ``definition`` return a sympy symbol to write expressions
    with (or write them as text). Each section method mirrors its YAML section (``docs/spec.md``).
    """

    def __init__(self, name: str, description: str | None = None):
        self.data: dict[str, Any] = {"mmps": FORMAT_VERSION, "name": name}
        if description:
            self.data["description"] = description
        self.data.update(states={}, inputs={})

    def _section(self, key: str) -> dict[str, Any]:
        return self.data.setdefault(key, {})

    # --- declarations ------------------------------------------------------------------------------
    def state(self, name: str, lo: float, hi: float, unit: str | None = None,
              description: str | None = None) -> sp.Symbol:
        self._section("states")[name] = _drop_none(bounds=[lo, hi], unit=unit, description=description)
        return sp.Symbol(name, real=True)

    def input(self, name: str, lo: float, hi: float, unit: str | None = None,
              description: str | None = None) -> sp.Symbol:
        self._section("inputs")[name] = _drop_none(bounds=[lo, hi], unit=unit, description=description)
        return sp.Symbol(name, real=True)

    def parameter(self, name: str, value: Any) -> sp.Symbol:
        self._section("parameters")[name] = expression_text(value)
        return sp.Symbol(name, real=True)

    def definition(self, name: str, expr: Any) -> sp.Symbol:
        self._section("definitions")[name] = expression_text(expr)
        return sp.Symbol(name, real=True)

    def output(self, name: str, expr: Any) -> sp.Symbol:
        self._section("outputs")[name] = expression_text(expr)
        return sp.Symbol(name, real=True)

    # --- models and constraints ----------------------------------------------------------------------
    def model(self, equations: Mapping[Any, Any], kind: str = "discrete", sample_time: float | None = None,
              substeps: int | None = None) -> None:
        """``x+ = f(x, u)`` (``discrete``) or ``dx/dt = f(x, u)`` (``continuous``, RK4 over ``sample_time``)."""
        self.data["model"] = _drop_none(kind=kind, sample_time=sample_time, substeps=substeps,
                                        equations={str(k): expression_text(v) for k, v in equations.items()})

    def constraint(self, name: str, expr: Any, lo: float | None = None, hi: float | None = None,
                   soft: float | None = None) -> None:
        """``lo <= expr <= hi`` on the true model."""
        self._section("constraints")[name] = _drop_none(expr=expression_text(expr), lo=lo, hi=hi, soft=soft)

    def hybrid_model(self, name: str, outputs: Mapping[Any, Any]) -> None:
        """An MMPS prediction model: ``{state: MMPS expression or {plus: {A, b}, minus: {A, b}}}``."""
        models = self._section("hybrid").setdefault("models", {})
        models[name] = {"outputs": {str(k): expression_text(v) for k, v in outputs.items()}}

    def hybrid_constraint(self, name: str, mmps: Any = None, *, lo: float | None = None, hi: float | None = None,
                          soft: float | None = None, ellipsoids: Sequence[Mapping[str, Any]] | None = None,
                          variables: Sequence[str] | None = None, **modes: Any) -> None:
        """``lo <= g(z) <= hi`` with ``g`` an MMPS expression (``mmps``) or mode matrices (``plus``,
        ``minus``), or a union of ``ellipsoids`` (``[{center, Q}]``) over ``variables``."""
        body = _drop_none(mmps=None if mmps is None else expression_text(mmps), ellipsoids=ellipsoids,
                          variables=None if variables is None else list(variables), **modes, lo=lo, hi=hi, soft=soft)
        self._section("hybrid").setdefault("constraints", {})[name] = body

    def controller(self, name: str, model: str, constraints: Sequence[str] = (), target: str | None = None,
                   solver: str | None = None, starts: int | None = None) -> None:
        self._section("controllers")[name] = _drop_none(model=model, constraints=list(constraints), target=target,
                                                        solver=solver, starts=starts)

    def mpc(self, horizon: int, weights: Mapping[str, Any], reference: Mapping[str, Any],
            initial_state: Mapping[str, float] | None = None, steps: int | None = None, **terms: Any) -> None:
        """The ``mpc:`` section; ``terms``: ``rate_bounds``, ``soft_bounds``, ``objective``, ``actuator_lags``
        (``docs/spec.md``)."""
        self.data["mpc"] = _drop_none(horizon=horizon, weights=weights, reference=reference,
                                      initial_state=initial_state, steps=steps, **terms)

    # --- result ------------------------------------------------------------------------------------
    def build(self, base: str | Path | None = None) -> Problem:
        """The checked :class:`Problem` (errors as for YAML, named ``<python>`` with the key path);
        ``base`` anchors relative files (a reference CSV), default the working directory."""
        return problem_from_dict(self.data, base=base)


def problem_from_dict(data: Mapping[str, Any], base: str | Path | None = None) -> Problem:
    """A :class:`Problem` from a spec as Python data (sympy expressions allowed), checked as YAML is."""
    if not isinstance(data, Mapping):
        raise SpecError(f"expected a mapping (the spec's top-level keys), found a {type(data).__name__}",
                        file="<python>")
    return load_mapping(_plain(dict(data)), name="<python>", base=base)


__all__ = ["ProblemBuilder", "problem_from_dict", "expression_text"]
