"""The real run function on the vehicle: references, friction schedules, and the CLI end to end."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from mmps.bench.runner import (
    _problem_and_system,
    _schedule,
    maneuver_reference,
    peak_acceleration,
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
    _, system = _problem_and_system(SPEC)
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


def _linearized_spec(tmp_path: Path) -> Path:
    """The vehicle spec plus an affine (one-mode MMPS) model ``L`` linearized around maneuver 1's mean
    point and a one-constraint MILP controller ``L-BOX`` (|delta| <= 0.5 as an MMPS constraint)."""
    import shutil

    _, system = _problem_and_system(SPEC)
    ref = maneuver_reference(SPEC, 1)
    z0 = np.r_[ref.states[:40].mean(0), ref.inputs[:40].mean(0)]
    h = np.array([1e-3, 1e-3, 1e-4, 1.0, 1.0, 1e-5])

    def f(z):
        return np.asarray(system.step(z[:3], z[3:])).ravel()

    J = np.column_stack([(f(z0 + hi * e) - f(z0 - hi * e)) / (2 * hi) for hi, e in zip(h, np.eye(6), strict=True)])
    c = f(z0) - J @ z0
    names = ["vx", "vy", "r", "Fxf", "Fxr", "delta"]
    outs = "".join(f'        {s}: "{" + ".join(f"({J[k, i]:.12g})*{names[i]}" for i in range(6))} + ({c[k]:.12g})"\n'
                   for k, s in enumerate(names[:3]))
    box = '    box: {mmps: "max(2*delta, -2*delta)", lo: 0, hi: 1}\n'
    ctrl = "  L-BOX: {model: L, constraints: [box], target: milp}\n"
    shutil.copytree(ROOT / "specs" / "maneuvers", tmp_path / "maneuvers")
    text = (ROOT / "specs" / "vehicle.yaml").read_text()
    if "\nhybrid:\n" in text:  # the spec's own fitted section: keep it (and its files), add L and box to it
        shutil.copytree(ROOT / "specs" / "fitted", tmp_path / "fitted")
        text = text.replace("\n  models:\n", "\n  models:\n    L:\n      outputs:\n" + outs, 1)
        text = text.replace("\n  constraints:\n", "\n  constraints:\n" + box, 1)
        text = text.replace("\ncontrollers:\n", "\ncontrollers:\n" + ctrl, 1)
    else:
        hybrid = "hybrid:\n  models:\n    L:\n      outputs:\n" + outs + "  constraints:\n" + box
        text = text.replace("controllers:\n", hybrid + "\ncontrollers:\n" + ctrl, 1)
    spec = tmp_path / "vehicle.yaml"
    spec.write_text(text)
    return spec


def test_run_one_milp_controller_on_the_vehicle(tmp_path):
    spec = _linearized_spec(tmp_path)
    out = run_one(RunConfig("offset", str(spec), "L-BOX", 1, 5, mu=0.8, steps=4, time_limit=1.0))
    m, s = out["metrics"], out["series"]
    assert m["target"] == "milp" and m["steps"] == 4 and m["builds"] == 1
    assert s["mu"] == [0.8] * 4 and len(s["status"]) == 4 and m["error_mean"] < 5


def test_unreachable_peak_acceleration_is_a_clear_error():
    from mmps.errors import MmpsError

    with pytest.raises(MmpsError, match="no steering scale reaches a peak acceleration of 30"):
        scaled_reference(SPEC, 1, 30.0)
