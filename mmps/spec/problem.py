"""The problem a spec declares, as plain data: what the loader produces and everything consumes.

Variables ``z = (x, u)``: states then inputs, in the order the spec declares them. Expressions are
kept as the parser's IR (:mod:`mmps.expr.parse`); hybrid objects are already in Kripfganz form or
ellipsoid unions over the space ``z`` (or a named subset of it).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np

from mmps.expr import EllipsoidUnion, Expr, Kripfganz, Space


@dataclass(frozen=True)
class Variable:
    """A state or input with its box ``lo <= v <= hi``."""

    name: str
    lo: float
    hi: float
    unit: str = ""
    description: str = ""


@dataclass(frozen=True)
class NonlinearModel:
    """The true model. ``discrete``: ``x+ = f(x, u)``. ``continuous``: ``dx/dt = f(x, u)``,
    integrated by RK4 with ``substeps`` steps per control step ``sample_time`` (input held)."""

    kind: Literal["discrete", "continuous"]
    equations: dict[str, Expr]
    sample_time: float | None = None
    substeps: int = 1


@dataclass(frozen=True)
class NonlinearConstraint:
    """``lo <= expr(x, u) <= hi`` on the true model (``soft > 0``: an l1 penalty of that weight)."""

    name: str
    expr: Expr
    lo: float
    hi: float
    soft: float = 0.0


@dataclass(frozen=True)
class HybridModel:
    """An MMPS prediction model: ``x_s+ = f_s(x, u)`` in Kripfganz form for each state ``s``."""

    name: str
    outputs: dict[str, Kripfganz]
    source: str = ""
    fit: dict[str, Any] = field(default_factory=dict)  # free-form metadata of a fitted model

    @property
    def modes(self) -> dict[str, tuple[int, int]]:
        """``{state: (P_s+, P_s-)}``."""
        return {s: k.counts for s, k in self.outputs.items()}


@dataclass(frozen=True)
class ModelFamily:
    """MMPS prediction models by operating region: member ``i`` (0-based) predicts when the measured state
    ``select`` lies in band ``i``, ``bands[i-1] <= x_select < bands[i]`` (``bands`` increasing, the outer
    bands open); ``len(members) = len(bands) + 1``. The members have the same mode counts, so their MPC
    problems have the same variables (a plan of one member is a start for another)."""

    name: str
    select: str
    index: int  # the position of ``select`` among the states
    bands: tuple[float, ...]
    members: tuple[HybridModel, ...]

    @property
    def modes(self) -> dict[str, tuple[int, int]]:
        """``{state: (P_s+, P_s-)}``, the same for every member."""
        return self.members[0].modes

    def member_of(self, x: np.ndarray) -> int:
        """The member (0-based) of the band holding ``x[index]``."""
        return int(np.searchsorted(self.bands, float(np.asarray(x, float)[self.index]), side="right"))


@dataclass(frozen=True)
class MmpsConstraint:
    """``lo <= g(z) <= hi`` with ``g = max(gamma+) - max(gamma-)`` (a union of polytopes); ``soft > 0``:
    an exact l1 penalty ``soft * violation`` instead of a hard constraint."""

    name: str
    function: Kripfganz
    lo: float = 0.0
    hi: float = 1.0
    source: str = ""
    fit: dict[str, Any] = field(default_factory=dict)
    soft: float = 0.0

    @property
    def modes(self) -> tuple[int, int]:
        """``(R+, R-)``."""
        return self.function.counts


@dataclass(frozen=True)
class EllipsoidConstraint:
    """``z`` (restricted to ``union.space``) lies in at least one ellipsoid of the union."""

    name: str
    union: EllipsoidUnion
    source: str = ""
    fit: dict[str, Any] = field(default_factory=dict)


HybridConstraint = MmpsConstraint | EllipsoidConstraint


@dataclass(frozen=True)
class ControllerSpec:
    """A named controller: a prediction model paired with constraints, and how to solve it.

    ``model`` is ``"nonlinear"`` or the name of a hybrid model; ``constraints`` names hybrid
    constraints (or ``["nonlinear"]``); ``target`` is ``milp``, ``miqcp`` or ``nlp``. ``options``
    (NL controllers only, read by :class:`mmps.mpc.nonlinear.NonlinearController`): ``method``
    (``ipopt`` or ``rti``) and ``bounds`` (named spec quantities, each ``<= value``, as the NLP's path
    constraints instead of ``constraints``).
    """

    name: str
    model: str
    constraints: tuple[str, ...]
    target: Literal["milp", "miqcp", "nlp"]
    solver: str | None = None
    starts: int = 1
    options: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Reference:
    """A reference trajectory sampled at the control steps: ``states[k]``, ``inputs[k]`` at ``times[k]``."""

    times: np.ndarray
    states: np.ndarray
    inputs: np.ndarray | None = None
    source: str = ""

    def window(self, k: int, horizon: int) -> np.ndarray:
        """``x_ref(k+1), ..., x_ref(k+Np)``, holding the last sample past the end; ``(Np, n)``."""
        idx = np.minimum(np.arange(k + 1, k + 1 + horizon), len(self.states) - 1)
        return self.states[idx]


@dataclass(frozen=True)
class MpcSettings:
    """The MPC problem of the paper: horizon ``Np``, diagonal weights ``Theta_x``, ``Theta_u``; and the
    optional terms (None: absent; :func:`mmps.encode.mpc.build_mpc`): input-rate weights ``theta_du``
    and bounds ``du_max``, terminal weights ``theta_terminal``, soft state-box weights ``soft_states``
    (hard box widened by ``soft_margin`` of its width), ``objective`` ``l1`` (the paper's) or ``quadratic``."""

    horizon: int
    theta_x: np.ndarray
    theta_u: np.ndarray
    reference: Reference
    initial_state: np.ndarray
    steps: int
    theta_du: np.ndarray | None = None
    du_max: np.ndarray | None = None
    theta_terminal: np.ndarray | None = None
    soft_states: np.ndarray | None = None
    soft_margin: float = 0.1
    objective: Literal["l1", "quadratic"] = "l1"
    #: first-order actuator time constants ``{input: tau}`` in seconds (:mod:`mmps.mpc.actuators`)
    actuator_lags: dict[str, float] | None = None


@dataclass
class Problem:
    """Everything a spec declares."""

    name: str
    file: Path | None
    states: list[Variable]
    inputs: list[Variable]
    parameters: dict[str, float] = field(default_factory=dict)
    definitions: dict[str, Expr] = field(default_factory=dict)
    model: NonlinearModel | None = None
    constraints: dict[str, NonlinearConstraint] = field(default_factory=dict)
    hybrid_models: dict[str, HybridModel] = field(default_factory=dict)
    #: hybrid models that are families by operating region (``hybrid: models: F: {family: ...}``)
    model_families: dict[str, ModelFamily] = field(default_factory=dict)
    hybrid_constraints: dict[str, HybridConstraint] = field(default_factory=dict)
    controllers: dict[str, ControllerSpec] = field(default_factory=dict)
    mpc: MpcSettings | None = None
    scenarios: dict[str, dict[str, Any]] = field(default_factory=dict)
    description: str = ""
    outputs: dict[str, Expr] = field(default_factory=dict)
    #: the parameters as written (numbers as ``Num``), in order: re-evaluate with overrides via
    #: :func:`mmps.spec.evaluate_parameters`
    parameter_exprs: dict[str, Expr] = field(default_factory=dict)
    #: the checked spec as plain data (what its YAML parses to), for :meth:`to_yaml`
    data: dict[str, Any] | None = field(default=None, repr=False, compare=False)

    def to_yaml(self) -> str:
        """The spec as YAML text that :func:`mmps.spec.loads` reads back to the same problem (relative
        file references resolve against the same folder). Needs a problem from a spec or a builder.

        >>> from mmps.spec import load, loads
        >>> p = load("examples/scalar.yaml")
        >>> loads(p.to_yaml(), file="examples/copy.yaml").controllers == p.controllers
        True
        """
        import yaml

        if self.data is None:
            from mmps.errors import SpecError

            raise SpecError(f"problem {self.name!r} was not made from a spec or a ProblemBuilder; nothing to write")
        return yaml.safe_dump(self.data, sort_keys=False, allow_unicode=True)

    def plant(self, **options: Any):
        """The plant to simulate this problem on: its nonlinear model, else its hybrid model
        (:func:`mmps.mpc.factory.make_plant`; options ``mu``, ``disturbance``, ``duration``).

        >>> from mmps.spec import load
        >>> plant = load("examples/scalar.yaml").plant()
        >>> float(plant.step(0, [2.5], [0.0])[0])      # x+ = max(0.5 x + u, 1.5 x - 1 + u) - max(0, 0.5 (x - 3))
        2.75
        """
        from mmps.mpc.factory import make_plant  # the one upward call: a convenience of the public API

        return make_plant(self, **options)

    @property
    def variables(self) -> list[Variable]:
        return self.states + self.inputs

    @property
    def space(self) -> Space:
        """``z = (x, u)``."""
        return Space.of([v.name for v in self.variables])

    @property
    def state_names(self) -> list[str]:
        return [v.name for v in self.states]

    @property
    def input_names(self) -> list[str]:
        return [v.name for v in self.inputs]

    @property
    def lo(self) -> np.ndarray:
        return np.array([v.lo for v in self.variables], dtype=float)

    @property
    def hi(self) -> np.ndarray:
        return np.array([v.hi for v in self.variables], dtype=float)
