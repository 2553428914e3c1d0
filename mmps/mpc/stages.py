"""The stages of a hybrid MPC step, as small option objects, and the named presets that combine them.

A step of :class:`~mmps.mpc.hybrid.HybridController` runs, in order:

1. :class:`Tightening`: reachable boxes from the measured state give per-step big-M, dominated modes
   fixed off, tighter state bounds and implied constraint sides dropped (all exact,
   :mod:`mmps.encode.tighten`); ``cutoff`` tightens again inside the incumbent's objective level;
2. :class:`Incumbent`: the MIP start: none, the shifted previous plan (its binaries or the whole
   vector), or the LP with the modes fixed (shifted plan's modes, else a rollout's) improved by a
   mode-switching local search (:mod:`mmps.mpc.search`);
3. :class:`Restriction`: inexact levers, off by default: the modes of the steps past an integer
   horizon fixed to the incumbent's, blocked input moves; a restricted step reports ``exact: False``;
4. :class:`Budget`: an optional wall-time budget for the whole step; the solver gets what is left and
   the best incumbent is applied when it runs out;
5. :class:`Session`: the MIP back end (HiGHS, SCIP, Gurobi) with its options, through the one
   back-end contract ``solve(model, options, start)`` (:mod:`mmps.solvers`).

Presets (:data:`PRESETS`): ``fast`` (the default everywhere) and ``paper`` (the paper's plain solve:
declared-box M, the shifted binaries as MIP start, the solver's default options). Measurements
behind the choices are in ``docs/controller.md``.
"""

from __future__ import annotations

import dataclasses
import difflib
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mmps.errors import MmpsError

#: HiGHS options of the fast preset: with a good incumbent the primal heuristics, the restarts, the
#: root reduced-cost heuristic and the analytic centre (an interior-point solve at the root, for the
#: centring heuristics) only delay the proof (docs/controller.md)
FAST_HIGHS = {"mip_heuristic_effort": 0.0, "mip_heuristic_run_rins": False, "mip_heuristic_run_rens": False,
              "mip_heuristic_run_feasibility_jump": False, "mip_heuristic_run_root_reduced_cost": False,
              "mip_allow_restart": False, "mip_find_analytic_centre": False}
#: SCIP parameters of the fast preset: the MPEC heuristic (NLP solves on a complementarity
#: reformulation) and root separation beyond 3 rounds cost more than they save here (docs/controller.md)
FAST_SCIP = {"heuristics/mpec/freq": -1, "separating/maxroundsroot": 3}


def _choice(what: str, value: str, valid: tuple[str, ...]) -> None:
    if value not in valid:
        raise MmpsError(f"{what} must be one of {', '.join(map(repr, valid))}, got {value!r}")


@dataclass(frozen=True)
class Tightening:
    """``tighten``: ``none`` (declared-box M), ``interval`` or ``lp`` (exact ranges, slower);
    ``fix_modes`` fixes dominated modes off; ``relax_sides`` drops implied constraint sides;
    ``cutoff`` re-tightens inside ``|x_s(k) - ref| <= J / Theta_s`` for the incumbent's ``J``;
    ``rate_reach`` propagates over each step's input reach from ``u(-1)`` under hard rate bounds
    (:meth:`mmps.encode.mpc.MpcModel.input_boxes`; off: the declared input box, for ablation)."""

    tighten: str = "interval"
    fix_modes: bool = True
    relax_sides: bool = True
    cutoff: bool = True
    rate_reach: bool = True

    def __post_init__(self) -> None:
        _choice("tighten", self.tighten, ("none", "interval", "lp"))


@dataclass(frozen=True)
class Incumbent:
    """``incumbent``: ``none``, ``shifted`` (the shifted previous solution; ``start`` says whether its
    ``binaries`` or the ``full`` vector) or ``lp`` (fixed-mode LP plus local search: at most
    ``local_search`` rounds of ``candidates`` moves, the first ``enumerate_steps`` steps enumerated,
    light after ``quiet_steps`` steps nothing improved, at most ``search_share`` of a budget)."""

    incumbent: str = "lp"
    start: str = "binaries"
    local_search: int = 5
    candidates: int = 8
    enumerate_steps: int = 1
    quiet_steps: int = 3
    search_share: float = 0.5

    def __post_init__(self) -> None:
        _choice("incumbent", self.incumbent, ("none", "shifted", "lp"))
        _choice("incumbent start", self.start, ("binaries", "full"))
        if not 0.0 < self.search_share <= 1.0:
            raise MmpsError(f"search_share must be in (0, 1], got {self.search_share}")


@dataclass(frozen=True)
class Restriction:
    """Inexact levers (``None``: off, the exact problem). ``integer_horizon`` ``Ni``: the binaries of
    steps ``k >= Ni`` fixed to the incumbent's (the lp incumbent, else the shifted previous plan), so
    only the first ``Ni`` steps' modes are optimised; ``move_blocking`` ``b``: ``u(k) = u(k-1)``
    inside blocks of ``b`` steps (rows built with the model). Either gives an upper bound on the
    exact optimum; ``benchmarks/restriction.py`` measures the suboptimality."""

    integer_horizon: int | None = None
    move_blocking: int | None = None

    def __post_init__(self) -> None:
        for name, least, what in (("integer_horizon", 0, "a nonnegative"), ("move_blocking", 1, "a positive")):
            v = getattr(self, name)
            if v is not None and (isinstance(v, bool) or not isinstance(v, int) or v < least):
                raise MmpsError(f"{name} must be {what} integer or None, got {v!r}")

    @property
    def blocks(self) -> bool:
        """Whether the model is built with move-blocking rows (blocks of one step restrict nothing)."""
        return self.move_blocking not in (None, 1)


@dataclass(frozen=True)
class Estimate:
    """``offset``: offset-free MPC. Each step measures the model's last one-step error at the measured
    state, ``e(k) = x(k) - f(x(k-1), u(k-1))``, filters it, ``d(k) = (1 - a) d(k-1) + a e(k)``
    (``a = offset_gain``; ``d(0) = 0``; ``a = 1``: the raw error), and adds ``rho^j d(k)`` to the
    predicted step ``j = 0..Np-1``, ``x(j+1) = f(z(j)) + rho^j d(k)`` (``rho = offset_decay``; ``1``: a
    constant offset, ``0``: the first step only), in the tightening's boxes too; off: the model as
    fitted. Both defaults are measured (docs/hybridization.md, "Offset-free MPC")."""

    offset: bool = False
    offset_gain: float = 0.5
    offset_decay: float = 0.8

    def __post_init__(self) -> None:
        if not 0.0 < self.offset_gain <= 1.0:
            raise MmpsError(f"offset_gain must be in (0, 1], got {self.offset_gain}")
        if not 0.0 <= self.offset_decay <= 1.0:
            raise MmpsError(f"offset_decay must be in [0, 1], got {self.offset_decay}")

    def filtered(self, d, error):
        """``d(k) = (1 - a) d(k-1) + a e(k)``."""
        return (1.0 - self.offset_gain) * np.asarray(d, float) + self.offset_gain * np.asarray(error, float)

    def profile(self, d, horizon: int):
        """``(horizon, nx)``: ``rho^j d`` for the predicted steps ``j = 0..horizon-1``."""
        return np.power(self.offset_decay, np.arange(horizon))[:, None] * np.asarray(d, float)[None, :]


@dataclass(frozen=True)
class Budget:
    """``seconds`` of wall time per step (``None``: no budget, the solver's time limit only); the
    solver gets ``(1 - margin)`` of what is left after the incumbent stage (HiGHS overshoots)."""

    seconds: float | None = None
    margin: float = 0.3

    def __post_init__(self) -> None:
        if self.seconds is not None and not (self.seconds > 0 and self.seconds < float("inf")):
            raise MmpsError(f"the time budget must be positive finite seconds, got {self.seconds}")
        if not 0.0 <= self.margin < 1.0:
            raise MmpsError(f"budget margin must be in [0, 1), got {self.margin}")


@dataclass(frozen=True)
class Session:
    """The MIP back end: ``solver`` (``None``: :func:`mmps.solvers.default_solver`, modebb for one-hot MILP),
    ``time_limit`` (s per step), relative ``mip_gap``, ``threads``, verbatim ``highs_options`` / ``scip_options``
    (validated when the controller is built), and ``scale``: hand the back end the equilibrated model
    (:class:`mmps.encode.scaling.Equilibrated`, power-of-two row and column factors; MILP only)."""

    solver: str | None = None
    scale: bool = False
    time_limit: float | None = None
    mip_gap: float | None = None
    threads: int | None = 1
    highs_options: Mapping[str, Any] = field(default_factory=dict)
    scip_options: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Stages:
    """One option object per stage (see the module docstring)."""

    tightening: Tightening = Tightening()
    incumbent: Incumbent = Incumbent()
    restriction: Restriction = Restriction()
    estimate: Estimate = Estimate()
    budget: Budget = Budget()
    session: Session = Session()

    def _parts(self) -> dict[str, Any]:
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def _owners(self) -> dict[str, str]:
        """``{option name: the stage that holds it}``."""
        return {f.name: stage for stage, obj in self._parts().items() for f in dataclasses.fields(obj)}

    def with_options(self, **options: Any) -> Stages:
        """A copy with single fields changed by name (``local_search=0``, ``tighten="lp"``...); an
        unknown name is refused with the closest valid one. ``highs_options`` / ``scip_options`` are
        merged over the preset's (``None`` clears them: the solver's defaults)."""
        parts = self._parts()
        owner = self._owners()
        changes: dict[str, dict[str, Any]] = {}
        for key, value in options.items():
            if key not in owner:
                hint = difflib.get_close_matches(key, list(owner), n=1)
                more = f"; did you mean {hint[0]!r}?" if hint else ""
                raise MmpsError(f"unknown hybrid controller option {key!r}{more} (valid: {', '.join(sorted(owner))})")
            if key in ("highs_options", "scip_options"):
                value = {} if value is None else {**getattr(parts[owner[key]], key), **value}
            changes.setdefault(owner[key], {})[key] = value
        return dataclasses.replace(self, **{stage: dataclasses.replace(parts[stage], **kw)
                                            for stage, kw in changes.items()})


PRESETS = ("fast", "paper", "realtime")
#: the realtime preset's integer horizon, the smallest that kept the exact optimum on every recorded state
#: (docs/controller.md, "Inexact levers")
REALTIME_NI = 3
#: the options of the Estimate stage, which the NL controllers take too (:mod:`mmps.mpc.nonlinear`)
ESTIMATE_OPTIONS = frozenset(f.name for f in dataclasses.fields(Estimate))


def stage_option_names() -> set[str]:
    """Every stage field a hybrid controller takes by name."""
    return set(Stages()._owners())


def preset_stages(name: str, target: str = "milp") -> Stages:
    """The stages of preset ``name`` for ``target`` (``milp`` or ``miqcp``).

    ``fast``: interval tightening with cutoff boxes, :data:`FAST_HIGHS` and :data:`FAST_SCIP`, the
    equilibrated model (MILP); for
    MILP the fixed-mode LP incumbent with the local search (without it when the back end is ``modebb``,
    whose own dive toward the start's modes costs less); for MIQCP no start (its fixed-mode
    problem is a QCP, not an LP, and SCIP completing a partial start cost more than it saved).
    ``paper``: no tightening, the shifted binaries, solver defaults.
    ``realtime`` (inexact, each step labelled): ``fast`` with the integer horizon ``Ni =``
    :data:`REALTIME_NI`, the first incumbent without local search or cutoff re-tightening and, for MILP,
    the mode branch and bound ``modebb`` as the back end."""
    if name == "fast":
        session = Session(highs_options=dict(FAST_HIGHS), scip_options=dict(FAST_SCIP), scale=True)
        return Stages(Tightening(), Incumbent(incumbent="none" if target == "miqcp" else "lp"), session=session)
    if name == "paper":
        return Stages(Tightening(tighten="none"), Incumbent(incumbent="shifted"))
    if name == "realtime":
        solver = {"solver": "modebb"} if target == "milp" else {}
        return preset_stages("fast", target).with_options(integer_horizon=REALTIME_NI, local_search=0, cutoff=False,
                                                          **solver)
    hint = difflib.get_close_matches(str(name), PRESETS, n=1)
    raise MmpsError(f"unknown preset {name!r}" + (f"; did you mean {hint[0]!r}?" if hint else "")
                    + f" (valid: {', '.join(PRESETS)})")
