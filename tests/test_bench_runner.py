"""The real run function on the vehicle: references, friction schedules, and the CLI end to end."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from mmps.bench.runner import (
    _schedule,
    maneuver_reference,
    peak_acceleration,
    problem_and_system,
    run_one,
    scaled_reference,
)
from mmps.bench.scenarios import RunConfig
from mmps.bench.store import Store
from mmps.cli import main

ROOT = Path(__file__).resolve().parents[1]
SPEC = str(ROOT / "specs" / "vehicle.yaml")


def test_schedule_windows_are_fractions_of_the_maneuver():
    s = _schedule(RunConfig("disturbance", SPEC, "NL-1", 1, 10, mu=0.9, disturbance=(0.25, 0.5, 0.4)), 2.0)
    assert [s(t, 1.076) for t in (0.0, 0.49, 0.5, 0.99, 1.0)] == [0.9, 0.9, 0.4, 0.4, 0.9]
    assert _schedule(RunConfig("ideal", SPEC, "NL-1", 1, 10), 2.0)(0.7, 1.076) == 1.076


def test_scaled_reference_hits_the_target_and_scale_one_is_the_shipped_maneuver():
    _, system = problem_and_system(SPEC)
    ref = maneuver_reference(SPEC, 1)
    peak = peak_acceleration(system, ref.states, ref.inputs)
    same, scale, got = scaled_reference(SPEC, 1, peak)
    assert scale == pytest.approx(1.0, abs=2e-3) and got == pytest.approx(peak, rel=1e-3)
    assert np.allclose(same.states[:41], ref.states[:41], rtol=1e-3, atol=1e-3)
    hard, scale, got = scaled_reference(SPEC, 1, 7.14)
    assert got == pytest.approx(7.14, rel=1e-3) and scale > 1
    assert np.allclose(hard.inputs[:40, 2], np.clip(scale * ref.inputs[:40, 2], -0.5, 0.5))
    assert got == pytest.approx(peak_acceleration(system, hard.states, hard.inputs))


def test_run_one_vehicle_disturbance_series():
    out = run_one(RunConfig("disturbance", SPEC, "NL-1", 1, 5, disturbance=(0.25, 0.5, 0.4), steps=12,
                            time_limit=0.2).to_dict())
    m, s = out["metrics"], out["series"]
    assert m["steps"] == 12 and m["target"] == "nlp" and len(s["error"]) == 12
    assert s["mu"][:10] == [pytest.approx(1.076)] * 10 and s["mu"][10:] == [0.4, 0.4]
    assert s["t"][0] == pytest.approx(0.05) and m["error_max"] == pytest.approx(max(s["error"]))
    assert m["error_mean"] >= 0 and all(t > 0 for t in s["step_time"])


def test_cli_bench_then_report(tmp_path, capsys):
    scen = tmp_path / "scen.yaml"
    scen.write_text(f"mmps-scenarios: 1\nspec: {SPEC}\n"
                    "scenarios:\n  ideal: {controllers: [NL-1], maneuvers: [1, 2], horizons: [5], steps: 2,"
                    " time_limit: 0.2}\n")
    out = tmp_path / "out"
    args = ["bench", "--scenarios-file", str(scen), "--out", str(out), "--no-progress"]
    assert main(args + ["--dry-run"]) == 0
    assert capsys.readouterr().out.count("todo") == 2
    assert main(args + ["--workers", "1", "--scheduler", "local"]) == 0
    assert main(args + ["--dry-run"]) == 0
    assert capsys.readouterr().out.count("stored") == 2
    assert main(args + ["--workers", "1"]) == 0  # resumes: nothing to do
    assert "2 already stored" in capsys.readouterr().err
    with Store(out) as st:
        assert st.count() == 2 and st.get_meta("last_sweep")["skipped"] == 2
    assert main(["report", str(out)]) == 0
    with open(out / "runs.csv") as fh:
        assert [r["status"] for r in csv.DictReader(fh)] == ["ok", "ok"]
    assert (out / "figures" / "ideal-maneuver-1.png").read_bytes()[:4] == b"\x89PNG"
    assert main(args + ["--controllers", "NL-9"]) == 2
    assert "unknown controller 'NL-9'" in capsys.readouterr().err


def test_run_one_fitted_milp_controller_on_the_vehicle():
    out = run_one(RunConfig("offset", SPEC, "T-BMP", 1, 5, mu=0.8, steps=4, time_limit=0.5))
    m, s = out["metrics"], out["series"]
    assert m["target"] == "milp" and m["steps"] == 4 and m["builds"] == 1
    assert s["mu"] == [0.8] * 4 and len(s["status"]) == 4 and np.isfinite(m["error_mean"])


def test_unreachable_peak_acceleration_is_a_clear_error():
    from mmps.errors import MmpsError

    with pytest.raises(MmpsError, match="no steering scale reaches a peak acceleration of 30"):
        scaled_reference(SPEC, 1, 30.0)


def test_runs_carry_the_preset_and_old_stores_are_read_as_their_presets():
    """The preset is part of a run's identity and of its metrics; a config stored before presets
    existed reads as ``paper`` (a plain run) or ``fast`` (a ``realtime`` run). Both presets prove every
    step optimal; that the fast preset's tightened MILP has the plain one's optimum is tested on the model
    (tests/test_realtime_tighten.py). T-BMP's optimum is not unique (``Fxf``'s l1 weight is 0), so which
    optimal vertex a preset returns can move its trajectory a little (docs/modebb.md, the ties)."""
    from mmps.bench.store import run_key

    fast = RunConfig("ideal", SPEC, "T-BMP", 2, 5, steps=6, time_limit=30.0, preset="fast")
    paper = RunConfig("ideal", SPEC, "T-BMP", 2, 5, steps=6, time_limit=30.0, preset="paper")
    assert RunConfig.from_dict(fast.to_dict()) == fast and RunConfig.from_dict(paper.to_dict()) == paper
    assert run_key(fast, "v", "h") != run_key(paper, "v", "h")
    assert "preset=paper" in paper.label()
    legacy = {k: v for k, v in paper.to_dict().items() if k != "preset"}
    assert RunConfig.from_dict(legacy).preset == "paper"
    assert RunConfig.from_dict(legacy | {"realtime": True}).preset == "fast"
    a, b = run_one(fast), run_one(paper)
    assert a["metrics"]["preset"] == "fast" and b["metrics"]["preset"] == "paper"
    assert a["metrics"]["statuses"] == b["metrics"]["statuses"] == {"optimal": 6}
    assert a["metrics"]["error_mean"] == pytest.approx(b["metrics"]["error_mean"], rel=0.1)
    nl = run_one(RunConfig("ideal", SPEC, "NL-1", 2, 5, steps=2, time_limit=5.0))
    assert nl["metrics"]["target"] == "nlp" and nl["metrics"]["preset"] is None
