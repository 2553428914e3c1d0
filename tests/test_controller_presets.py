"""Presets and stage options reach every hybrid controller from the factory and the CLI, and are
refused, with the reason, where they do not apply."""

from pathlib import Path

import numpy as np
import pytest

from mmps.cli import main
from mmps.errors import MmpsError
from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.mpc.hybrid import HybridController
from mmps.mpc.stages import FAST_HIGHS, FAST_SCIP
from mmps.spec import load

SCALAR = Path(__file__).resolve().parents[1] / "examples" / "scalar.yaml"
BM = Path(__file__).resolve().parents[1] / "examples" / "bemporad_morari.yaml"


@pytest.mark.parametrize("name", ["exact-diamond", "PWL-ellipses"])
def test_budget_runs_milp_and_miqcp_controllers_in_closed_loop(name):
    problem = load(SCALAR)
    ctrl = make_controller(problem, name, budget=0.5)
    assert isinstance(ctrl, HybridController) and ctrl.stages.budget.seconds == 0.5
    result = closed_loop(problem, ctrl, make_plant(problem), steps=5)
    assert result.builds == 1
    assert result.metrics["fallbacks"] == 0


def test_presets_set_their_stages():
    problem = load(SCALAR)
    fast = make_controller(problem, "exact-diamond")
    paper = make_controller(problem, "exact-diamond", preset="paper")
    assert fast.preset == "fast" and fast.tightener is not None and fast.search is not None
    assert dict(fast.options.highs_options) == FAST_HIGHS
    assert paper.preset == "paper" and paper.tightener is None and paper.search is None
    assert paper.options.highs_options is None and paper.stages.incumbent.incumbent == "shifted"
    miqcp = make_controller(problem, "PWL-ellipses")
    assert miqcp.solver == "scip" and miqcp.tightener is not None and miqcp.search is None
    assert miqcp.stages.incumbent.incumbent == "none" and dict(miqcp.options.scip_options) == FAST_SCIP


def test_the_back_end_is_modebb_unless_the_spec_or_the_caller_names_one():
    problem = load(BM)
    assert problem.controllers["MMPS-box"].solver is None  # the shipped specs name none
    assert make_controller(problem, "MMPS-box").solver == "modebb"
    assert make_controller(problem, "MMPS-box", preset="paper").solver == "modebb"
    assert make_controller(problem, "MMPS-box", encoding="log").solver == "highs"  # modebb branches on one-hot
    assert make_controller(problem, "MMPS-box", solver="highs").solver == "highs"
    assert make_controller(problem, "MMPS-disc").solver == "scip"
    named = load(SCALAR)  # exact-diamond says solver: highs
    assert named.controllers["exact-diamond"].solver == "highs"
    assert make_controller(named, "exact-diamond").solver == "highs"
    assert make_controller(named, "exact-diamond", solver="modebb").solver == "modebb"


def test_the_default_back_end_and_highs_agree_along_a_closed_loop():
    problem = load(BM)
    ours, theirs = (make_controller(problem, "MMPS-box", mip_gap=0.0, solver=s) for s in (None, "highs"))
    ref, x, plant = problem.mpc.reference, problem.mpc.initial_state, make_plant(problem)
    assert ours.solver == "modebb"
    for k in range(12):
        a, b = (c.step(k, x, ref.window(k, c.horizon)) for c in (ours, theirs))
        assert a.status == b.status == "optimal"
        assert abs(a.objective - b.objective) <= 1e-7 * max(1.0, abs(b.objective))
        x = plant.step(k, x, a.u)


def test_bad_presets_and_options_are_refused_with_the_fix():
    problem = load(SCALAR)
    with pytest.raises(MmpsError, match="did you mean 'paper'"):
        make_controller(problem, "exact-diamond", preset="papr")
    with pytest.raises(MmpsError, match="did you mean 'local_search'"):
        make_controller(problem, "exact-diamond", local_serch=0)
    with pytest.raises(MmpsError, match="quadratic"):
        make_controller(problem, "PWL-ellipses", incumbent="lp")
    with pytest.raises(MmpsError, match="NLP controller"):
        make_controller(load(BM), "NL-1", preset="paper")
    with pytest.raises(MmpsError, match="positive finite seconds"):
        make_controller(problem, "exact-diamond", budget=float("nan"))


def test_unknown_highs_option_is_refused_at_build_on_every_preset():
    problem = load(SCALAR)
    for preset in ("fast", "paper"):
        with pytest.raises(MmpsError, match="HiGHS refused option"):
            make_controller(problem, "exact-diamond", preset=preset, highs_options={"no_such_option": 1})


def test_cli_preset_paper_and_budget_on_a_miqcp_controller(capsys, tmp_path):
    assert main(["simulate", str(SCALAR), "-c", "PWL-ellipses", "--budget", "0.5", "--no-progress",
                 "--steps", "3", "--out", str(tmp_path)]) == 0
    assert main(["simulate", str(SCALAR), "-c", "exact-diamond", "--preset", "paper", "--no-progress",
                 "--steps", "3", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "scalar-exact-diamond-paper.json").is_file()
    with pytest.raises(SystemExit):  # the flag is gone: --preset fast is the default
        main(["simulate", str(SCALAR), "-c", "exact-diamond", "--realtime"])


def test_solve_json_reports_the_solved_m_range_beside_the_declared_one(capsys):
    import json

    assert main(["solve", str(BM), "--controller", "MMPS-box", "--json"]) == 0
    fast = json.loads(capsys.readouterr().out)
    assert main(["solve", str(BM), "--controller", "MMPS-box", "--json", "--preset", "paper"]) == 0
    paper = json.loads(capsys.readouterr().out)
    assert fast["preset"] == "fast" and paper["preset"] == "paper"
    assert fast["status"] == paper["status"] == "optimal"
    assert fast["objective"] == pytest.approx(paper["objective"], rel=1e-6)
    assert fast["big_m"]["declared"] == paper["big_m"]["declared"] == paper["big_m"]["solved"]
    assert fast["big_m"]["solved"]["max"] < 0.1 * fast["big_m"]["declared"]["max"]


@pytest.mark.parametrize("preset", ["fast", "paper"])
def test_rate_bounds_hold_in_a_plain_closed_loop(tmp_path, preset):
    """The controller itself hands u(-1) to the input-rate rows: in `mmps simulate`'s closed loop
    (no API wrapper) every applied input moves by at most the bound."""
    text = SCALAR.read_text().replace("mpc:\n  horizon: 3", "mpc:\n  horizon: 3\n  rate_bounds: {u: 0.2}")
    spec = tmp_path / "scalar.yaml"
    spec.write_text(text)
    (tmp_path / "scalar-reference.csv").write_text((SCALAR.parent / "scalar-reference.csv").read_text())
    problem = load(spec)
    assert problem.mpc.du_max is not None
    res = closed_loop(problem, make_controller(problem, "exact-diamond", preset=preset), make_plant(problem), steps=8)
    u = np.array([r.u[0] for r in res.records])
    assert res.metrics["fallbacks"] == 0
    assert np.all(np.abs(np.diff(u)) <= 0.2 + 1e-7) and np.abs(np.diff(u)).max() > 0.1


def test_an_unavailable_back_end_is_refused_when_the_controller_is_built():
    from mmps.solvers.gurobi import available

    if available():
        pytest.skip("gurobipy is installed and licensed here")
    with pytest.raises(MmpsError, match="gurobi back end needs gurobipy"):
        make_controller(load(SCALAR), "exact-diamond", solver="gurobi")
