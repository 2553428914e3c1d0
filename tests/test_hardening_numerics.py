"""Numerics: the big-M limit and warnings wherever a model is built, and ``mmps demo``'s verdict (exit 1
when the two solvers' answers cannot be trusted)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from mmps.cli import main
from mmps.cli.demo import verdict
from mmps.encode.scaling import MAX_BIG_M
from mmps.solvers.base import Solution

ROOT = Path(__file__).resolve().parent.parent
BM = ROOT / "examples" / "bemporad_morari.yaml"


def sol(status: str, objective: float = float("nan")) -> Solution:
    has = status in ("optimal", "time_limit_feasible")
    return Solution(status=status, x=np.zeros(1) if has else None, objective=objective)


@pytest.mark.parametrize("highs,scip,message", [
    (sol("optimal", 1.0), sol("optimal", 1.0), None),
    (sol("optimal", 1.0), sol("optimal", 1.0 + 1e-9), None),
    (sol("optimal", 1.0), sol("optimal", 1.1), "disagree on the optimum"),
    (sol("optimal", 1.0), sol("infeasible"), "SCIP says infeasible while HiGHS finds a point"),
    (sol("infeasible"), sol("optimal", 2.0), "HiGHS says infeasible while SCIP finds a point"),
    (sol("optimal", 1.0), sol("time_limit_infeasible"), None),  # not compared (said by the demo)
    (sol("time_limit_feasible", 1.0), sol("optimal", 2.0), None),
    (sol("infeasible"), sol("infeasible"), "both solvers say the MPC problem is infeasible"),
    (sol("error"), sol("optimal", 1.0), "HiGHS failed"),
])
def test_demo_verdict(highs, scip, message):
    got = verdict({"highs": highs, "scip": scip}, 5e4)
    assert got is None if message is None else message in got


def test_demo_says_time_limit_and_does_not_compare(monkeypatch, capsys):
    import mmps.solvers as solvers

    real = solvers.solve

    def scip_stops(model, name, options=None):
        return sol("time_limit_infeasible") if name == "scip" else real(model, name, options)

    monkeypatch.setattr(solvers, "solve", scip_stops)
    assert main(["demo", str(BM), "--steps", "2"]) == 0
    out = capsys.readouterr().out
    assert "not compared: SCIP stopped at the 30 s time limit" in out and "infeasible while" not in out


def test_demo_exits_1_when_a_solver_says_infeasible(monkeypatch, capsys):
    import mmps.solvers as solvers

    real = solvers.solve

    def scip_says_infeasible(model, name, options=None):
        return sol("infeasible") if name == "scip" else real(model, name, options)

    monkeypatch.setattr(solvers, "solve", scip_says_infeasible)
    assert main(["demo", str(BM)]) == 1
    err = capsys.readouterr().err
    assert "SCIP says infeasible while HiGHS finds a point" in err and "Traceback" not in err


@pytest.fixture
def fragile(tmp_path) -> Path:
    """Bemporad-Morari with a 1e-9 wide interpolation band: big-M far above the limit."""
    path = tmp_path / "fragile.yaml"
    path.write_text(BM.read_text().replace("eps: 0.01 ", "eps: 1e-9 "))
    return path


@pytest.mark.parametrize("argv", [["demo"], ["compile"], ["solve"], ["simulate", "-c", "MMPS-box", "--steps", "2"]])
def test_big_m_limit_holds_wherever_a_model_is_built(fragile, tmp_path, capsys, argv):
    extra = ["--out", str(tmp_path / "o")] if argv[0] == "simulate" else []
    assert main([argv[0], str(fragile), *argv[1:], *extra]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"limit {MAX_BIG_M:g}" in err and "rescale the variables" in err


def test_big_m_limit_holds_in_the_library_too(fragile):
    import mmps
    from mmps.errors import MmpsError

    with pytest.raises(MmpsError, match=re.escape(f"limit {MAX_BIG_M:g}")):
        mmps.Controller(mmps.load(fragile), "MMPS-box", horizon=3)


@pytest.mark.parametrize("argv", [["solve", str(BM)], ["simulate", str(BM), "-c", "MMPS-box", "--steps", "1"]])
def test_big_m_warnings_appear_in_solve_and_simulate(tmp_path, capsys, argv):
    extra = ["--out", str(tmp_path / "o"), "--no-progress"] if argv[0] == "simulate" else []
    assert main([*argv, *extra]) == 0
    err = capsys.readouterr().err
    assert "warning: " in err and "largest big-M is 5.55e+04" in err
