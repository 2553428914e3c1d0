"""The real-time path is reachable from the factory and the CLI, and refused where it does not apply."""

from pathlib import Path

import pytest

from mmps.cli import main
from mmps.errors import MmpsError
from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.mpc.realtime import RealtimeController
from mmps.spec import load

SCALAR = Path(__file__).resolve().parents[1] / "examples" / "scalar.yaml"


def test_budget_selects_the_realtime_controller_and_it_runs_in_closed_loop():
    problem = load(SCALAR)
    ctrl = make_controller(problem, "exact-diamond", budget=0.5)
    assert isinstance(ctrl, RealtimeController)
    result = closed_loop(problem, ctrl, make_plant(problem), steps=5)
    assert result.builds == 1
    assert result.metrics["fallbacks"] == 0


def test_realtime_refuses_miqcp_controllers():
    problem = load(SCALAR)
    with pytest.raises(MmpsError, match="MILP controllers"):
        make_controller(problem, "PWL-ellipses", realtime=True)


def test_cli_budget_on_a_miqcp_controller_exits_2(capsys):
    assert main(["simulate", str(SCALAR), "-c", "PWL-ellipses", "--budget", "0.05", "--no-progress"]) == 2
    assert "MILP controllers" in capsys.readouterr().err
