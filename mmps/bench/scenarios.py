"""The paper's driving scenarios and their expansion into closed-loop runs.

A scenario file (``specs/scenarios.yaml``) names the spec and, per scenario, the lists to sweep:
controllers, maneuvers, horizons ``Np``, the ``plant`` (``single-track``: the spec's nonlinear model
tracking its own-model references; ``high-fidelity``: :mod:`mmps.system.highfidelity` tracking the
references generated on it), the plant's road friction ``mu`` (``null`` = the spec's ``mu0``), an
optional friction disturbance ``{mu, window: [f0, f1]}`` (``mu`` holds for ``f0*T <= t < f1*T`` of
the maneuver's duration ``T``) and optional reference peak accelerations (handling limits).
:func:`expand` is the cross product, in a fixed order; it reads no other file.
"""

from __future__ import annotations

import json
from collections.abc import Collection
from dataclasses import asdict, dataclass, field, replace
from difflib import get_close_matches
from itertools import product
from pathlib import Path
from typing import Any

import yaml

from mmps.errors import SpecError

#: the keys a scenario (and ``defaults``) may set
SCENARIO_KEYS = (
    "description", "controllers", "maneuvers", "horizons", "plant", "mu", "disturbance", "peak_acceleration",
    "steps", "time_limit", "time_limits",
)
QUICK_KEYS = ("horizons", "maneuvers", "controllers", "time_limit", "time_limits", "steps", "scenarios")
#: what ``quick.scenarios.<name>`` may replace
QUICK_SCENARIO_KEYS = ("horizons", "maneuvers", "controllers", "plant", "mu", "peak_acceleration", "time_limit",
                       "steps")
#: the plants a scenario may name (the first is the default, left out of a run's identity)
PLANTS = ("single-track", "high-fidelity")
#: ``--scenario all`` runs these, in this order
SCENARIO_ORDER = ("ideal", "offset", "disturbance", "limits")


@dataclass(frozen=True)
class RunConfig:
    """One closed-loop run: everything that decides its result (besides code and spec versions).

    ``mu``: the plant's road friction (``None``: the spec's nominal ``mu0``); ``disturbance``:
    ``(f0, f1, mu)``, the plant's friction is ``mu`` for ``f0*T <= t < f1*T``; ``peak_acceleration``:
    scale the maneuver's steering so the reference's peak ``sqrt(ax^2 + ay^2)`` is this (m/s^2);
    ``steps``: closed-loop steps (``None``: the whole maneuver); ``time_limit``: solver seconds per step;
    ``preset``: the hybrid controllers' preset (``fast`` or ``paper``, :mod:`mmps.mpc.stages`; ``None``
    for NL controllers, which have none). Stores written before presets existed are read as
    ``paper`` (their plain runs) and ``fast`` (their ``realtime`` runs); their keys are not rewritten
    (a key also hashes the code version, so new code reruns them anyway); ``plant``: :data:`PLANTS`,
    left out of the run's identity when it is the default ``single-track``, so single-track runs keep
    their keys.
    """

    scenario: str
    spec: str
    controller: str
    maneuver: int
    horizon: int
    mu: float | None = None
    disturbance: tuple[float, float, float] | None = None
    peak_acceleration: float | None = None
    steps: int | None = None
    time_limit: float | None = None
    preset: str | None = None
    plant: str = PLANTS[0]

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        if d["disturbance"] is not None:
            d["disturbance"] = list(d["disturbance"])
        if d["plant"] == PLANTS[0]:
            del d["plant"]
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> RunConfig:
        d = dict(d)
        if "preset" not in d:  # a store from before presets: plain runs were the paper's solve
            d["preset"] = "fast" if d.pop("realtime", False) else "paper"
        if d.get("disturbance") is not None:
            d["disturbance"] = tuple(float(v) for v in d["disturbance"])
        return cls(**d)

    def canonical(self) -> str:
        """Canonical JSON (sorted keys, no spaces): the run's identity in the store."""
        return json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"))

    def label(self) -> str:
        parts = [self.scenario, self.controller, f"M{self.maneuver}", f"Np={self.horizon}"]
        if self.plant != PLANTS[0]:
            parts.append(self.plant)
        if self.mu is not None:
            parts.append(f"mu={self.mu:g}")
        if self.disturbance is not None:
            parts.append("mu={2:g}@[{0:g},{1:g})".format(*self.disturbance))
        if self.peak_acceleration is not None:
            parts.append(f"a={self.peak_acceleration:g}")
        if self.time_limit is not None:
            parts.append(f"limit={self.time_limit:g}s")
        if self.preset is not None:
            parts.append(f"preset={self.preset}")
        return " ".join(parts)


@dataclass(frozen=True)
class Scenario:
    """One scenario's sweep lists (``controllers == ("all",)`` means every controller of the spec)."""

    name: str
    description: str
    controllers: tuple[str, ...]
    maneuvers: tuple[int, ...]
    horizons: tuple[int, ...]
    plant: tuple[str, ...] = (PLANTS[0],)
    mu: tuple[float | None, ...] = (None,)
    disturbance: tuple[float, float, float] | None = None
    peak_acceleration: tuple[float | None, ...] = (None,)
    steps: int | None = None
    time_limit: float | None = None
    time_limits: tuple[tuple[str, float], ...] = ()

    def limit_for(self, controller: str) -> float | None:
        """``time_limits[controller]`` if given, else ``time_limit``."""
        return dict(self.time_limits).get(controller, self.time_limit)


@dataclass(frozen=True)
class ScenarioFile:
    """A loaded scenario file: the spec path (absolute), the scenarios, and the ``--quick`` overrides."""

    file: Path
    spec: Path
    scenarios: dict[str, Scenario]
    quick: dict[str, Any] = field(default_factory=dict)


def _err(file: Path, path: str, message: str) -> SpecError:
    return SpecError(message, file=str(file), path=path)


def _check_keys(d: dict, allowed: tuple[str, ...], file: Path, path: str) -> None:
    for key in d:
        if key not in allowed:
            close = get_close_matches(str(key), allowed, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else f"; expected one of {', '.join(allowed)}"
            raise _err(file, f"{path}.{key}", f"unknown key '{key}'{hint}")


def _list(value: Any, kind: type, file: Path, path: str, allow_none: bool = False) -> tuple:
    items = value if isinstance(value, list) else [value]
    out = []
    for i, v in enumerate(items):
        if v is None and allow_none:
            out.append(None)
        elif kind is float and isinstance(v, (int, float)) and not isinstance(v, bool):
            out.append(float(v))
        elif (kind is int and isinstance(v, int) and not isinstance(v, bool) and v > 0) or (
                kind is str and isinstance(v, str) and v):
            out.append(v)
        else:
            what = {float: "a number", int: "a positive integer", str: "a name"}[kind]
            raise _err(file, f"{path}[{i}]", f"expected {what}{' or null' if allow_none else ''}, got {v!r}")
    if not out:
        raise _err(file, path, "expected a non-empty list")
    return tuple(out)


def _scenario(name: str, d: dict, file: Path) -> Scenario:
    path = f"scenarios.{name}"
    dist = None
    if d.get("disturbance") is not None:
        raw = d["disturbance"]
        ok = isinstance(raw, dict) and set(raw) == {"mu", "window"} and isinstance(raw["window"], list)
        if ok:
            w = _list(raw["window"], float, file, f"{path}.disturbance.window")
            ok = len(w) == 2 and 0 <= w[0] < w[1] <= 1 and isinstance(raw["mu"], (int, float))
        if not ok:
            raise _err(file, f"{path}.disturbance", f"expected {{mu: 0.4, window: [0.25, 0.5]}} with "
                       f"0 <= window[0] < window[1] <= 1, got {raw!r}")
        dist = (w[0], w[1], float(raw["mu"]))
    steps = d.get("steps")
    if steps is not None and not (isinstance(steps, int) and steps > 0):
        raise _err(file, f"{path}.steps", f"expected a positive integer or null, got {steps!r}")
    tl = d.get("time_limit")
    if tl is not None and not (isinstance(tl, (int, float)) and tl > 0):
        raise _err(file, f"{path}.time_limit", f"expected a positive number of seconds or null, got {tl!r}")
    return Scenario(
        name=name,
        description=str(d.get("description", "")),
        controllers=_list(d["controllers"], str, file, f"{path}.controllers"),
        maneuvers=_list(d["maneuvers"], int, file, f"{path}.maneuvers"),
        horizons=_list(d["horizons"], int, file, f"{path}.horizons"),
        plant=_plants(d.get("plant", PLANTS[0]), file, f"{path}.plant"),
        mu=_list(d.get("mu"), float, file, f"{path}.mu", allow_none=True),
        disturbance=dist,
        peak_acceleration=_list(d.get("peak_acceleration"), float, file, f"{path}.peak_acceleration",
                                allow_none=True),
        steps=steps,
        time_limit=None if tl is None else float(tl),
        time_limits=_limits(d.get("time_limits"), file, f"{path}.time_limits"),
    )


def _plants(raw: Any, file: Path, path: str) -> tuple[str, ...]:
    names = _list(raw, str, file, path)
    for i, n in enumerate(names):
        if n not in PLANTS:
            close = get_close_matches(n, PLANTS, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise _err(file, f"{path}[{i}]", f"unknown plant '{n}'{hint} (expected one of {', '.join(PLANTS)})")
    return names


def _limits(raw: Any, file: Path, path: str) -> tuple[tuple[str, float], ...]:
    """``{controller: seconds}`` overriding ``time_limit`` per controller (e.g. a longer one for NLPs)."""
    if raw is None:
        return ()
    ok = isinstance(raw, dict) and all(isinstance(k, str) and isinstance(v, (int, float)) and not isinstance(v, bool)
                                       and v > 0 for k, v in raw.items())
    if not ok:
        raise _err(file, path, f"expected a mapping of controller names to positive seconds, got {raw!r}")
    return tuple(sorted((k, float(v)) for k, v in raw.items()))


def load_scenarios(path: str | Path) -> ScenarioFile:
    """Read and check a scenario file; every error names the file, the key path and what was expected."""
    file = Path(path)
    try:
        data = yaml.safe_load(file.read_text())
    except OSError as exc:
        raise SpecError(f"cannot read the scenario file: {exc.strerror}", file=str(file)) from None
    except yaml.YAMLError as exc:
        raise SpecError(f"not valid YAML: {exc}", file=str(file)) from None
    if not isinstance(data, dict) or data.get("mmps-scenarios") != 1:
        raise _err(file, "mmps-scenarios", "expected a mapping with 'mmps-scenarios: 1' (the format version)")
    _check_keys(data, ("mmps-scenarios", "spec", "selected", "defaults", "scenarios", "quick"), file, "")
    if not isinstance(data.get("spec"), str):
        raise _err(file, "spec", "expected the path of the spec file (relative to the scenario file)")
    defaults = data.get("defaults") or {}
    _check_keys(defaults, SCENARIO_KEYS, file, "defaults")
    raw = data.get("scenarios")
    if not isinstance(raw, dict) or not raw:
        raise _err(file, "scenarios", "expected a mapping of scenario names to their sweeps")
    scenarios = {}
    for name, body in raw.items():
        body = body or {}
        if not isinstance(body, dict):
            raise _err(file, f"scenarios.{name}", f"expected a mapping, got {body!r}")
        _check_keys(body, SCENARIO_KEYS, file, f"scenarios.{name}")
        merged = {**defaults, **body}
        for key in ("controllers", "maneuvers", "horizons"):
            if key not in merged:
                raise _err(file, f"scenarios.{name}.{key}", "missing (set it here or under 'defaults')")
        scenarios[str(name)] = _scenario(str(name), merged, file)
    quick = data.get("quick") or {}
    _check_keys(quick, QUICK_KEYS, file, "quick")
    for name, body in (quick.get("scenarios") or {}).items():
        if name not in scenarios:
            raise _err(file, f"quick.scenarios.{name}", f"no scenario '{name}' (declared: {', '.join(scenarios)})")
        _check_keys(body or {}, QUICK_SCENARIO_KEYS, file, f"quick.scenarios.{name}")
    return ScenarioFile(file=file, spec=(file.parent / data["spec"]).resolve(), scenarios=scenarios, quick=quick)


def quick_variant(scenario: Scenario, quick: dict[str, Any]) -> Scenario:
    """The ``--quick`` form of a scenario: the quick lists replace its own (maneuvers are intersected
    with its own; if none is left, its first maneuver is kept), then ``quick.scenarios.<name>``
    replaces any of its lists (e.g. a single friction value)."""
    changes: dict[str, Any] = {}
    if "horizons" in quick:
        changes["horizons"] = tuple(quick["horizons"])
    if "maneuvers" in quick:
        kept = tuple(m for m in scenario.maneuvers if m in set(quick["maneuvers"]))
        changes["maneuvers"] = kept or scenario.maneuvers[:1]
    if "controllers" in quick:
        changes["controllers"] = tuple(quick["controllers"])
    for key in ("time_limit", "steps"):
        if key in quick:
            changes[key] = quick[key]
    if "time_limits" in quick:
        changes["time_limits"] = _limits(quick["time_limits"], Path("quick"), "quick.time_limits")
    own = (quick.get("scenarios") or {}).get(scenario.name) or {}
    for key, value in own.items():
        if key in ("time_limit", "steps"):
            changes[key] = value
        else:
            items = value if isinstance(value, list) else [value]
            changes[key] = tuple(float(v) if key in ("mu", "peak_acceleration") and v is not None else v
                                 for v in items)
    return replace(scenario, **changes)


def expand(scenario: Scenario, spec: str | Path, *, controllers: list[str] | None = None,
           available: list[str] | None = None, hybrid: Collection[str] = (), preset: str = "fast") -> list[RunConfig]:
    """The scenario's runs: the product controllers x maneuvers x horizons x plants x mu x peak accelerations.

    ``controllers`` overrides the scenario's list; ``available`` (the spec's controller names, in
    order) resolves ``all`` and rejects unknown names with a close-match hint; the controllers named
    in ``hybrid`` (MILP / MIQCP ones) run with ``preset`` (:attr:`RunConfig.preset`).
    """
    names = list(controllers) if controllers else list(scenario.controllers)
    if names == ["all"]:
        if available is None:
            raise SpecError(f"scenario '{scenario.name}' asks for all controllers; pass the spec's list")
        names = list(available)
    if available is not None:
        for n in names:
            if n not in available:
                close = get_close_matches(n, available, n=1)
                hint = f"did you mean '{close[0]}'?" if close else f"the spec declares {', '.join(available)}"
                raise SpecError(f"unknown controller '{n}' for scenario '{scenario.name}': {hint}")
    return [
        RunConfig(scenario=scenario.name, spec=str(spec), controller=c, maneuver=m, horizon=h, mu=mu,
                  disturbance=scenario.disturbance, peak_acceleration=a, steps=scenario.steps,
                  time_limit=scenario.limit_for(c), preset=preset if c in hybrid else None, plant=pl)
        for c, m, h, pl, mu, a in product(names, scenario.maneuvers, scenario.horizons, scenario.plant, scenario.mu,
                                          scenario.peak_acceleration)
    ]


def select(sf: ScenarioFile, which: str | list[str]) -> list[Scenario]:
    """Scenarios by name (``all``: the paper's four in order, then any others the file declares)."""
    names = [which] if isinstance(which, str) else list(which)
    if names == ["all"]:
        names = [n for n in SCENARIO_ORDER if n in sf.scenarios] + [n for n in sf.scenarios if n not in SCENARIO_ORDER]
    out = []
    for n in names:
        if n not in sf.scenarios:
            close = get_close_matches(n, list(sf.scenarios), n=1)
            hint = f"did you mean '{close[0]}'?" if close else f"the file declares {', '.join(sf.scenarios)}"
            raise SpecError(f"unknown scenario '{n}': {hint}", file=str(sf.file))
        out.append(sf.scenarios[n])
    return out
