"""The shipped reference maneuvers: replayed through the plant they reproduce their CSVs, they are the
committed profiles' output, feasible for the model, and near the paper's Table II; the CLI prints the
table and draws Figure 1."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mmps.cli import main
from mmps.spec import load
from mmps.system import System, simulate
from mmps.system.maneuvers import COLUMNS, EXTENSION, MANEUVERS, STEPS, csv_metrics, generate, maneuver_path, read_csv

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "specs" / "vehicle.yaml"
DIR = ROOT / "specs" / "maneuvers"
SCALE = np.array([50.0, 10.0, 0.6])


@pytest.fixture(scope="module")
def system() -> System:
    return System.from_problem(load(SPEC))


@pytest.mark.parametrize("n", sorted(MANEUVERS))
def test_replaying_the_inputs_reproduces_the_csv(system, n):
    t, X, U = read_csv(maneuver_path(DIR, n))
    assert X.shape == (STEPS + EXTENSION + 1, 3) and U.shape == X.shape
    np.testing.assert_allclose(t, np.arange(len(t)) * 0.05, atol=1e-9)
    tr = simulate(system, X[0], U[:-1])
    assert np.abs((tr.states - X) / SCALE).max() < 1e-9


@pytest.mark.parametrize("n", sorted(MANEUVERS))
def test_csv_is_the_committed_profile_and_feasible(system, n):
    _, X, U = read_csv(maneuver_path(DIR, n))
    tr = generate(system, MANEUVERS[n]).trajectory
    assert np.abs((tr.states - X) / SCALE).max() < 1e-9
    np.testing.assert_allclose(tr.inputs, U[:-1], rtol=1e-11, atol=1e-9)
    lo, hi = system.problem.lo, system.problem.hi
    Z = np.hstack([X, U])
    assert np.all((lo <= Z) & (hi >= Z))
    G = system.constraints_np(X, U)
    assert np.all(G[:, :3] <= 1.0) and np.all(G[:, 3] <= 1.0)


@pytest.mark.parametrize("n", sorted(MANEUVERS))
def test_maneuver_lands_near_the_papers_table(system, n):
    m = MANEUVERS[n]
    ours = csv_metrics(system, maneuver_path(DIR, n))
    assert abs(ours["vx_kmh"] - m.vx_kmh) < 2.0
    for key in ("gg", "beta_r", "kamm"):
        for a, b in zip(ours[key], getattr(m, key), strict=True):
            assert abs(a - b) <= 0.25, (key, ours[key], getattr(m, key))


def test_csv_header_is_checked(tmp_path):
    bad = tmp_path / "m.csv"
    bad.write_text("t,vx,vy\n0,1,2\n")
    with pytest.raises(Exception, match="expected the header"):
        read_csv(bad)
    assert COLUMNS == ["t", "vx", "vy", "r", "Fxf", "Fxr", "delta"]


def test_cli_prints_the_table_and_draws_figure_1(tmp_path, capsys):
    assert main(["maneuvers", str(SPEC), "--plot", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    for m in MANEUVERS.values():
        assert m.name in out
    for name in ("gg.png", "beta_r.png", "kamm.png", "states.png", "inputs.png"):
        assert (tmp_path / name).stat().st_size > 10_000


def test_cli_reports_a_missing_maneuver_directory(tmp_path, capsys):
    assert main(["maneuvers", str(SPEC), "--dir", str(tmp_path)]) == 2
    assert "no such maneuver file" in capsys.readouterr().err
