"""benchmarks/controller_choice.py: candidate strings checked before any closed loop, the fixed ranking, the
merge of saved runs, the higher-fidelity references (the closed loops themselves are the benchmark, not tested here)."""

from __future__ import annotations

import argparse
import importlib.util
from pathlib import Path
from types import SimpleNamespace

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _module():
    spec = importlib.util.spec_from_file_location("controller_choice", ROOT / "benchmarks" / "controller_choice.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


cc = _module()
PROBLEM = SimpleNamespace(controllers={"NL-1": SimpleNamespace(target="nlp"), "V-BMP": SimpleNamespace(target="milp"),
                                       "F-BMP": SimpleNamespace(target="milp")})


def test_candidates_are_parsed_and_bad_ones_refused_by_name():
    assert cc.parse_candidates(" V-BMP+offset+gain=1+decay=0.8 ,F-BMP", PROBLEM) == ["V-BMP+offset+gain=1+decay=0.8",
                                                                                    "F-BMP"]
    assert cc.parse_candidates("NL-1+offset+gain=1", PROBLEM) == ["NL-1+offset+gain=1"]  # the baseline, tuned alike
    assert cc.parse_candidates("V-BMP+offset+budget=0.02", PROBLEM) == ["V-BMP+offset+budget=0.02"]
    for text, words in [("V-BMP,X-BMP", "'X-BMP'"), ("V-BMP,,F-BMP", "empty"),
                        ("F-BMP,F-BMP", "twice"), ("V-BMP+gain=1", r"need \+offset"), ("V-BMP+offst", "'offst'"),
                        ("NL-1+budget=0.02", "an NLP")]:
        with pytest.raises(SystemExit, match=words):
            cc.parse_candidates(text, PROBLEM)


def _score(met: int, mean: float, cpu: float) -> dict:
    return {"met": met, "mean": mean, "cpu_median_ms": cpu}


def test_ranking_is_met_runs_then_mean_then_cpu():
    scores = {"a": _score(15, 1.0, 1), "b": _score(16, 3.0, 90), "c": _score(16, 2.0, 90), "d": _score(16, 2.0, 50)}
    assert cc.ranked(scores) == ["d", "c", "b", "a"]


def test_merge_joins_disjoint_runs_of_the_same_cases_only():
    part = {"cases": ["mu0 m1", "mu 0.7 m3"], "nl": {"NL-1": [None, 8.0], "NL-1+offset": [None, 7.5]}}
    a, b = {**part, "scores": {"x": _score(1, 1, 1)}}, {**part, "scores": {"y": _score(2, 1, 1)}}
    assert list(cc.merged([a, b])["scores"]) == ["x", "y"]
    with pytest.raises(SystemExit, match="two parts"):
        cc.merged([a, a])
    other = {**b, "nl": {"NL-1": [None, 8.1], "NL-1+offset": [None, 7.5]}}
    with pytest.raises(SystemExit, match="other validation cases, plant, rate terms or NL references"):
        cc.merged([a, other])
    with pytest.raises(SystemExit, match="plant"):
        cc.merged([a, {**b, "plant": "high-fidelity"}])  # a part without "plant" ran the single-track plant


def test_high_fidelity_reference_of_a_test_maneuver_is_the_shipped_file():
    """``plant_reference`` drives the higher-fidelity plant as ``scripts/make_maneuvers.py`` did for the test's
    references: for test maneuvers 1 and 4 (a cornering one with the pre-roll) it gives the shipped files."""
    import numpy as np

    from mmps.bench.runner import maneuver_reference, problem_and_system
    from mmps.system.maneuvers import MANEUVERS, generate

    spec = str(ROOT / "specs" / "vehicle.yaml")
    _, system = problem_and_system(spec)
    for m in (1, 4):
        got = cc.plant_reference(spec, "high-fidelity", generate(system, MANEUVERS[m]))
        shipped = maneuver_reference(spec, m, "high-fidelity")
        np.testing.assert_allclose(got.states, shipped.states, rtol=0, atol=1e-6)
        np.testing.assert_allclose(got.inputs, shipped.inputs, rtol=0, atol=1e-6)


def test_best_nl_merge_rejudges_every_run_against_the_best_reference_of_any_part():
    cases = ["mu0 m1", "mu 0.7 m3"]
    a = {"cases": cases, "nl": {"NL-1": [None, 8.0], "NL-1+offset": [None, 9.0]},
         "scores": {"x": {"means": [1.0, 9.5], "met_runs": [True, True], "met": 2, "mean": 5.25, "cpu_median_ms": 1}}}
    b = {"cases": cases, "rate_bounds": "delta=0.05", "nl": {"NL-1": [None, 7.0], "NL-1+offset": [None, 7.5]},
         "scores": {"x": {"means": [2.5, 8.0], "met_runs": [False, True], "met": 1, "mean": 5.25, "cpu_median_ms": 1}}}
    run = cc.rescored([a, b])
    assert run["nl"]["best NL"] == [None, 7.0]
    assert run["scores"]["x"]["met_runs"] == [True, False]  # 9.5 > 1.2 x 7.0: the other part's NL was better
    assert run["scores"]["x [rate delta=0.05]"]["met"] == 1
    assert cc.header("candidate", cases, run["nl"]).endswith("| best NL |  | 7.00 | | | |")
    assert cc.header("candidate", cases, a["nl"]).endswith("| NL-1 / NL-1+offset |  | 8.00 / 9.00 | | | |")
    with pytest.raises(SystemExit, match="other validation cases"):
        cc.rescored([a, {**b, "cases": ["mu0 m2", "mu 0.7 m3"]}])


def test_rate_terms_of_a_run_are_the_specs_rate_terms(tmp_path):
    """``--rate-bounds delta=0.05 --rate-weights delta=0.2 --actuator-lags delta=0.3`` give every controller of a run
    the MPC settings a spec with ``mpc.rate_bounds: {delta: 0.05}``, ``mpc.weights.delta_inputs: {delta: 0.2}`` and
    ``mpc.actuator_lags: {delta: 0.3}`` would; a bad item is refused by name."""
    import model_accuracy as ma  # beside controller_choice (its sys.path entry)
    import numpy as np
    import yaml

    from mmps.spec import load
    text = (ROOT / "examples" / "bemporad_morari.yaml").read_text()
    data = yaml.safe_load(text)
    problem = load(ROOT / "examples" / "bemporad_morari.yaml")
    u = problem.input_names[0]
    data["mpc"]["rate_bounds"] = {u: 0.05}
    data["mpc"]["weights"]["delta_inputs"] = {u: 0.2}
    path = tmp_path / "rated.yaml"
    data["mpc"]["actuator_lags"] = {u: 0.3}
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    expected = load(path).mpc
    got = ma.with_mpc_terms(problem, f"{u}=0.05", f"{u}=0.2", f"{u}=0.3").mpc
    np.testing.assert_array_equal(got.du_max, expected.du_max)
    np.testing.assert_array_equal(got.theta_du, expected.theta_du)
    assert got.actuator_lags == expected.actuator_lags == {u: 0.3}
    only = ma.with_mpc_terms(problem, rate_weights=f"{u}=0").mpc
    assert only.du_max is None and np.all(only.theta_du == 0)  # a zero weight is allowed, a zero bound is not
    assert ma.with_mpc_terms(problem) is problem
    for bounds, weights, words in [("nope=1", None, "--rate-bounds 'nope=1': 'nope' is not an input"),
                                   (f"{u}=-1", None, "positive number"), (f"{u}=x", None, "positive"),
                                   (f"{u}=0", None, "positive"), (None, f"{u}=-0.1", "--rate-weights .* nonnegative"),
                                   (None, f"{u}=inf", "nonnegative")]:
        with pytest.raises(SystemExit, match=words):
            ma.with_mpc_terms(problem, bounds, weights)


def test_merge_refuses_parts_of_other_rate_terms_and_tags_them():
    cases = ["mu0 m1"]
    score = {"means": [1.0], "met_runs": [True], "met": 1, "mean": 1.0, "cpu_median_ms": 1}
    a = {"cases": cases, "nl": {"NL-1": [None]}, "rate_bounds": "delta=0.05", "scores": {"x": score}}
    b = {**a, "rate_weights": "delta=0.2", "scores": {"y": score}}
    assert cc._rate_tag(b) == " [rate delta=0.05; rate weights delta=0.2]"
    with pytest.raises(SystemExit, match="rate terms"):
        cc.merged([a, b])
    assert set(cc.rescored([a, b])["scores"]) == {"x [rate delta=0.05]", "y [rate delta=0.05; rate weights delta=0.2]"}


def test_several_validation_draws_keep_their_runs_apart():
    """``--validation-seed 0,1``: the second draw's runs follow the first's, every label says its seed, and a single
    draw keeps the labels saved runs were made with (so they still merge)."""
    from mmps.bench.runner import problem_and_system

    _, system = problem_and_system(str(ROOT / "specs" / "vehicle.yaml"))
    one, one_labels = cc.validation_cases(system, 1, (0,))
    both, labels = cc.validation_cases(system, 1, (0, 1))
    assert one_labels == [cc.case_label(mu, g) for mu, g in one] == [cc.case_label(mu, g) for mu, g in both[:len(one)]]
    assert len(both) == 2 * len(one) == len(set(labels))
    assert labels[0] == f"seed 0 {one_labels[0]}" and labels[len(one)].startswith("seed 1 ")
    assert both[0][1].maneuver != both[len(one)][1].maneuver  # another draw, not the same variant again
    assert cc.parse_seeds("0,1") == (0, 1)
    for bad in ("0,0", "a", "0,,1"):
        with pytest.raises(argparse.ArgumentTypeError):
            cc.parse_seeds(bad)


def test_budget_suffix_reaches_the_hybrid_controller_and_the_run_default_does_not_override_it():
    from model_accuracy import per_run

    from mmps.bench.runner import problem_and_system

    problem, system = problem_and_system(str(ROOT / "specs" / "vehicle.yaml"))
    assert per_run(problem, "T-BMP+budget=0.02", 3, system, budget=0.5)().stages.budget.seconds == 0.02
    assert per_run(problem, "T-BMP", 3, system, budget=0.5)().stages.budget.seconds == 0.5
    assert per_run(problem, "T-BMP", 3, system)().stages.budget.seconds is None
