"""The scenario file is the paper's, and its expansion into runs is exact."""

from __future__ import annotations

from pathlib import Path

import pytest

from mmps.bench.scenarios import RunConfig, expand, load_scenarios, quick_variant, select
from mmps.errors import SpecError

ROOT = Path(__file__).resolve().parents[1]
SCEN = ROOT / "specs" / "scenarios.yaml"
ALL14 = ["NL-1", "NL-5"] + [f"{m}-{c}" for c in ("RMP", "BMP", "REL", "BEL") for m in "RST"]
ALL = ALL14 + ["NL-RTI"]  # the paper's 14 and our real-time iteration
SIX = ["NL-1", "NL-5", "R-RMP", "R-BMP", "T-RMP", "T-BMP"]


@pytest.fixture(scope="module")
def sf():
    return load_scenarios(SCEN)


def test_paper_scenarios(sf):
    assert sf.spec == (ROOT / "specs" / "vehicle.yaml").resolve()
    ideal, offset, dist, lim = (sf.scenarios[n] for n in ("ideal", "offset", "disturbance", "limits"))
    assert ideal.horizons == (5, 10, 15, 20, 25, 30) and ideal.maneuvers == (1, 2, 3, 4, 5)
    assert ideal.controllers == ("all",) and ideal.mu == (None,) and ideal.disturbance is None
    assert offset.horizons == (10,) and offset.maneuvers == (2, 3, 5)
    assert offset.mu == pytest.approx([0.70 + 0.05 * i for i in range(7)])
    assert dist.disturbance == (0.25, 0.5, 0.4) and dist.maneuvers == (1, 2, 3, 4, 5) and dist.mu == (None,)
    assert lim.mu == (0.85,) and lim.maneuvers == (1,)
    a = lim.peak_acceleration
    assert a[0] == pytest.approx(0.5 * 9.81) and max(a) <= 0.85 * 9.81 and list(a) == sorted(a)
    for s in (offset, dist, lim):
        assert list(s.controllers) == SIX
        assert s.plant == ("single-track", "high-fidelity")
    assert ideal.plant == ("single-track",)


def test_expand_counts_and_order(sf):
    runs = {s.name: expand(s, sf.spec, available=ALL14) for s in select(sf, "all")}
    assert {k: len(v) for k, v in runs.items()} == {"ideal": 14 * 5 * 6, "offset": 6 * 3 * 2 * 7,
                                                     "disturbance": 6 * 5 * 2, "limits": 6 * 5 * 2}
    ideal = runs["ideal"]
    assert len({r.canonical() for r in ideal}) == len(ideal)
    assert [r.controller for r in ideal[:30]] == ["NL-1"] * 30 and ideal[0].horizon == 5 and ideal[1].horizon == 10
    assert {r.controller for r in ideal} == set(ALL14)
    assert all(r.disturbance == (0.25, 0.5, 0.4) for r in runs["disturbance"])
    assert expand(sf.scenarios["ideal"], sf.spec, available=ALL14) == ideal  # pure: same input, same list


def test_controller_override_and_unknown(sf):
    runs = expand(sf.scenarios["offset"], sf.spec, controllers=["T-BEL"], available=ALL14)
    assert {r.controller for r in runs} == {"T-BEL"} and len(runs) == 42
    with pytest.raises(SpecError, match="unknown controller 'T-BPM'.*'T-BMP'"):
        expand(sf.scenarios["offset"], sf.spec, controllers=["T-BPM"], available=ALL14)
    with pytest.raises(SpecError, match="unknown scenario 'ofset'.*'offset'"):
        select(sf, "ofset")


def test_quick_variant(sf):
    q = {s.name: quick_variant(s, sf.quick) for s in select(sf, "all")}
    assert q["ideal"].maneuvers == (1, 2) and q["ideal"].horizons == (10,) and list(q["ideal"].controllers) == SIX
    assert q["offset"].maneuvers == (2,) and q["offset"].mu == (0.70,)
    assert q["limits"].maneuvers == (1,) and q["limits"].peak_acceleration == (8.21,) and q["limits"].mu == (0.85,)
    assert q["disturbance"].disturbance == (0.25, 0.5, 0.4)
    assert all(s.time_limit == sf.quick["time_limit"] for s in q.values())
    assert [len(expand(s, sf.spec, available=ALL14)) for s in q.values()] == [12, 12, 24, 12]
    limits = {(r.controller, r.time_limit) for r in expand(q["ideal"], sf.spec, available=ALL14)}
    nl = dict(sf.quick["time_limits"])
    assert limits == {(c, nl.get(c, sf.quick["time_limit"])) for c in SIX} and nl["NL-5"] > sf.quick["time_limit"]


def test_runconfig_roundtrip():
    c = RunConfig("disturbance", "s.yaml", "T-BMP", 3, 10, None, (0.25, 0.5, 0.4), None, 40, 0.5)
    assert RunConfig.from_dict(c.to_dict()) == c
    assert "mu=0.4@[0.25,0.5)" in c.label()


@pytest.mark.parametrize("text, match", [
    ("mmps-scenarios: 2\nspec: v.yaml\nscenarios: {a: {}}", "format version"),
    ("mmps-scenarios: 1\nspec: v.yaml\nscenarios: {a: {horizon: [5]}}", "did you mean 'horizons'"),
    ("mmps-scenarios: 1\nspec: v.yaml\nscenarios: {a: {controllers: [x], maneuvers: [1]}}", "a.horizons: missing"),
    ("mmps-scenarios: 1\nspec: v.yaml\ndefaults: {controllers: [x], maneuvers: [1], horizons: [0]}\n"
     "scenarios: {a: {}}", r"horizons\[0\]: expected a positive integer"),
    ("mmps-scenarios: 1\nspec: v.yaml\ndefaults: {controllers: [x], maneuvers: [1], horizons: [5]}\n"
     "scenarios: {a: {disturbance: {mu: 0.4, window: [0.5, 0.25]}}}", "window"),
    ("mmps-scenarios: 1\nspec: v.yaml\ndefaults: {controllers: [x], maneuvers: [1], horizons: [5]}\n"
     "scenarios: {a: {}}\nquick: {scenarios: {b: {mu: [1]}}}", "no scenario 'b'"),
    ("mmps-scenarios: 1\nspec: v.yaml\ndefaults: {controllers: [x], maneuvers: [1], horizons: [5]}\n"
     "scenarios: {a: {time_limits: {x: -1}}}", "a.time_limits: expected a mapping of controller names"),
    ("mmps-scenarios: 1\nspec: v.yaml\ndefaults: {controllers: [x], maneuvers: [1], horizons: [5]}\n"
     "scenarios: {a: {}}\nquick: {scenarios: {a: {mus: [1]}}}", "did you mean 'mu'"),
])
def test_bad_scenario_files(tmp_path, text, match):
    p = tmp_path / "s.yaml"
    p.write_text(text)
    with pytest.raises(SpecError, match=match):
        load_scenarios(p)


def test_the_vehicle_spec_declares_the_14_controllers_and_nl_rti(sf):
    """The paper's 14 and NL-RTI are declared (later issues add controllers, e.g. C-RMP, C-BMP); ``all``
    takes every one."""
    from mmps.spec import load

    available = list(load(sf.spec).controllers)
    assert set(ALL) <= set(available)
    assert len(expand(sf.scenarios["ideal"], sf.spec, available=available)) == len(available) * 5 * 6


def test_the_plant_axis_keeps_old_store_keys_and_names_a_bad_plant(sf, tmp_path):
    runs = expand(sf.scenarios["limits"], sf.spec, available=ALL14)
    single = [r for r in runs if r.plant == "single-track"]
    high = [r for r in runs if r.plant == "high-fidelity"]
    assert len(single) == len(high) == 30
    assert all('"plant"' not in r.canonical() for r in single)  # the key a store made before the axis existed
    assert all('"plant":"high-fidelity"' in r.canonical() and "high-fidelity" in r.label() for r in high)
    assert RunConfig.from_dict(high[0].to_dict()) == high[0]
    p = tmp_path / "s.yaml"
    p.write_text("mmps-scenarios: 1\nspec: v.yaml\ndefaults: {controllers: [x], maneuvers: [1], horizons: [5]}\n"
                 "scenarios: {a: {plant: [high-fidelty]}}")
    with pytest.raises(SpecError, match=r"a.plant\[0\]: unknown plant 'high-fidelty'; did you mean 'high-fidelity'"):
        load_scenarios(p)
