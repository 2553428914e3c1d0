"""The shipped reference maneuvers: replayed through the plant they reproduce their CSVs, they are the
committed profiles' output, feasible for the model, and near the paper's Table II; the CLI prints the
table and draws Figure 1. The validation variants are none of them, inside the box, and deterministic."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mmps.bench.runner import maneuver_reference
from mmps.cli import main
from mmps.spec import load
from mmps.system import System, simulate
from mmps.system.maneuvers import (
    COLUMNS,
    EXTENSION,
    MANEUVERS,
    SIZE,
    STEPS,
    csv_metrics,
    generate,
    maneuver_path,
    read_csv,
    validation_maneuvers,
)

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


def test_a_generated_run_is_the_reference_its_csv_holds(system):
    ours = generate(system, MANEUVERS[2]).reference()
    shipped = maneuver_reference(str(SPEC), 2)
    np.testing.assert_allclose(ours.times, shipped.times, atol=1e-9)
    np.testing.assert_allclose(ours.states, shipped.states, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(ours.inputs, shipped.inputs, rtol=1e-10, atol=1e-10)


def test_validation_variants_are_new_admissible_and_deterministic(system):
    spread = 0.15
    runs = validation_maneuvers(system, per_maneuver=2, spread=spread, seed=3)
    assert [g.maneuver.number for g in runs] == [n for n in sorted(MANEUVERS) for _ in range(2)]
    lo, hi = system.problem.lo, system.problem.hi
    for g in runs:
        test = MANEUVERS[g.maneuver.number]
        keys = SIZE[test.shape]
        f = np.array([g.maneuver.p[k] / test.p[k] for k in keys if test.p[k]] + [g.maneuver.vx0 / test.vx0])
        assert np.all(np.abs(f - 1) <= spread + 1e-12) and np.max(np.abs(f - 1)) >= spread / 3
        assert all(g.maneuver.p[k] == v for k, v in test.p.items() if k not in keys)  # the timings stay
        Z = np.hstack([g.trajectory.states[:-1], g.trajectory.inputs])
        assert np.all(lo <= Z) and np.all(hi >= Z)
    again = validation_maneuvers(system, per_maneuver=2, spread=spread, seed=3)
    assert all(np.array_equal(a.trajectory.states, b.trajectory.states) for a, b in zip(runs, again, strict=True))
    other = validation_maneuvers(system, per_maneuver=2, spread=spread, seed=4)
    assert not np.array_equal(runs[0].trajectory.states, other[0].trajectory.states)
