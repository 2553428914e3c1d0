"""``mmps simulate`` on the scalar example: output files, metrics, clear errors with exit code 2."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from mmps.cli import main

SCALAR = str(Path(__file__).resolve().parent.parent / "examples" / "scalar.yaml")


def test_simulate_writes_trajectory_summary_and_plots(tmp_path, capsys):
    rc = main(["simulate", SCALAR, "--controller", "exact-diamond", "--horizon", "3", "--steps", "6",
               "--out", str(tmp_path), "--plot", "--no-progress"])
    assert rc == 0
    out = capsys.readouterr().out
    assert "tracking error" in out and "fallbacks        0" in out
    files = sorted(p.name for p in tmp_path.iterdir())
    stem = "scalar-exact-diamond-Np3"
    assert files == [f"{stem}-time.png", f"{stem}.csv", f"{stem}.json"]
    rows = list(csv.DictReader((tmp_path / f"{stem}.csv").open()))
    assert len(rows) == 7 and rows[0]["x"] == "2.5"
    summary = json.loads((tmp_path / f"{stem}.json").read_text())
    assert summary["builds"] == 1 and summary["steps"] == 6 and summary["metrics"]["fallbacks"] == 0


def test_simulate_json_output_is_clean(tmp_path, capsys):
    rc = main(["simulate", SCALAR, "-c", "NL-1", "--steps", "3", "--out", str(tmp_path), "--json", "--no-progress"])
    assert rc == 0
    data = json.loads(capsys.readouterr().out)
    assert data["controller"] == "NL-1" and len(data["files"]) == 2


@pytest.mark.parametrize("argv, message", [
    (["--controller", "T-BMP"], "unknown controller 'T-BMP'"),
    (["--controller", "exact-diamond", "--maneuver", "2"], "unknown maneuver 2"),
    (["--controller", "exact-diamond", "--mu", "0.8"], "--mu / --disturbance"),
    (["--controller", "exact-diamond", "--horizon", "0"], "--horizon/-N: expected a whole number >= 1"),
    (["--controller", "exact-diamond", "--rate-bounds", "v=1"], "--rate-bounds 'v=1': 'v' is not an input (u)"),
    (["--controller", "NL-1", "--rate-weights", "u=-1"], "u's value must be a nonnegative number"),
])
def test_simulate_errors_exit_2(tmp_path, capsys, argv, message):
    try:
        rc = main(["simulate", SCALAR, *argv, "--out", str(tmp_path), "--no-progress"])
    except SystemExit as exc:  # refused by the option parser
        rc = exc.code
    assert rc == 2
    err = capsys.readouterr().err
    assert message in err
    if "controller" in message:
        assert "exact-diamond, PWL-ellipses, NL-1" in err


def test_unknown_option_exit_2(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["simulate", SCALAR, "--controller", "NL-1", "--bogus"])
    assert exc.value.code == 2


def test_rate_bound_flag_bounds_the_applied_moves_and_keeps_its_own_files(tmp_path):
    """``--rate-bounds u=0.05`` is the spec's ``mpc.rate_bounds`` for one run: every applied move is within it (the
    unbounded run moves more), and the run's files carry a digest of the terms."""
    def moves(extra):
        rc = main(["simulate", SCALAR, "-c", "exact-diamond", "--horizon", "3", "--steps", "6", *extra,
                   "--out", str(tmp_path), "--no-progress"])
        assert rc == 0
        [f] = [p for p in tmp_path.glob("*.csv") if ("mpc" in p.name) == bool(extra)]
        u = [float(r["u"]) for r in csv.DictReader(f.open()) if r["u"] != ""]
        return float(np.max(np.abs(np.diff(u))))

    assert moves([]) > 0.05
    assert moves(["--rate-bounds", "u=0.05"]) <= 0.05 + 1e-9
