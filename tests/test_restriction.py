"""The inexact levers (mmps.mpc.stages.Restriction): each is a restriction of the exact MPC problem,
never below its optimum, the identity where it restricts nothing, labelled inexact, and undone
before the next step."""

from pathlib import Path

import numpy as np
import pytest

from mmps.errors import MmpsError
from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.spec import load

ROOT = Path(__file__).resolve().parents[1]
BM = ROOT / "examples" / "bemporad_morari.yaml"
NP = 4


@pytest.fixture(scope="module")
def exact_loop():
    problem = load(BM)
    ctrl = make_controller(problem, "MMPS-box", NP)
    loop = closed_loop(problem, ctrl, make_plant(problem), problem.mpc.reference, 12)
    return problem, loop


def _replay(problem, loop, **options):
    ctrl = make_controller(problem, "MMPS-box", NP, **options)
    ref = problem.mpc.reference
    return ctrl, [ctrl.step(r.k, r.x.copy(), ref.window(r.k, NP)) for r in loop.records]


@pytest.mark.parametrize("ni", [0, 1, 2])
def test_integer_horizon_is_never_below_the_exact_optimum_and_is_labelled(exact_loop, ni):
    problem, loop = exact_loop
    ctrl, results = _replay(problem, loop, integer_horizon=ni)
    for rec, res in zip(loop.records, results, strict=True):
        assert res.status == "optimal"
        assert res.objective >= rec.result.objective - 1e-7 * (1 + abs(rec.result.objective))
    assert all(res.info["exact"] is False for res in results[1:])  # from step 1 on there is a plan to fix to
    # the fixed tail: every binary of steps >= Ni equals the start's (the shifted previous plan's modes
    # improved by the search); the last result's binaries are integral and within the model's bounds
    v = ctrl.last_vector
    tail = np.concatenate(ctrl.step_binaries[ni:])
    assert np.all(np.abs(v[tail] - np.round(v[tail])) < 1e-9)


def test_an_integer_horizon_of_the_whole_horizon_is_the_exact_problem(exact_loop):
    problem, loop = exact_loop
    _, results = _replay(problem, loop, integer_horizon=NP)
    for rec, res in zip(loop.records, results, strict=True):
        assert res.info["exact"] is True
        assert res.objective == pytest.approx(rec.result.objective, rel=1e-7, abs=1e-9)


def test_the_fixed_modes_are_released_before_the_next_step(exact_loop):
    problem, loop = exact_loop
    ctrl, _ = _replay(problem, loop, integer_horizon=0)
    ctrl.stages = ctrl.stages.with_options(integer_horizon=None)  # the same object, now exact
    ref = problem.mpc.reference
    for rec in loop.records[:6]:
        res = ctrl.step(rec.k, rec.x.copy(), ref.window(rec.k, NP))
        assert res.info["exact"] is True
        assert res.objective == pytest.approx(rec.result.objective, rel=1e-7, abs=1e-9)


def test_move_blocking_holds_inputs_over_blocks_and_restricts_the_problem(exact_loop):
    problem, loop = exact_loop
    _, results = _replay(problem, loop, move_blocking=2)
    for rec, res in zip(loop.records, results, strict=True):
        u = np.asarray(res.u_plan)
        assert np.allclose(u[1], u[0], atol=1e-7) and np.allclose(u[3], u[2], atol=1e-7)
        assert res.objective >= rec.result.objective - 1e-7 * (1 + abs(rec.result.objective))
        assert res.info["exact"] is False
    _, ones = _replay(problem, loop, move_blocking=1)  # blocks of one step: no row, the exact problem
    for rec, res in zip(loop.records, ones, strict=True):
        assert res.info["exact"] is True
        assert res.objective == pytest.approx(rec.result.objective, rel=1e-7, abs=1e-9)


@pytest.mark.parametrize("options", [{"integer_horizon": -1}, {"integer_horizon": True}, {"move_blocking": 0},
                                     {"move_blocking": 1.5}])
def test_bad_restriction_options_are_refused_by_name(options):
    with pytest.raises(MmpsError, match=next(iter(options))):
        make_controller(load(BM), "MMPS-box", NP, **options)


def test_modebb_is_a_hybrid_back_end_by_name_with_the_same_optima(exact_loop):
    problem, loop = exact_loop
    ctrl, results = _replay(problem, loop, solver="modebb")
    assert ctrl.solver == "modebb" and type(ctrl.backend).__name__ == "ModeBBBackend"
    for rec, res in zip(loop.records, results, strict=True):
        assert res.status == "optimal" and res.info["solver"] == "modebb"
        assert res.objective == pytest.approx(rec.result.objective, rel=1e-7, abs=1e-9)


def test_the_cli_takes_stage_options_by_name(tmp_path, capsys):
    import json

    from mmps.cli import main

    argv = ["simulate", str(BM), "-c", "MMPS-box", "-N", str(NP), "--steps", "3", "--out", str(tmp_path),
            "--no-progress", "--json", "--solver", "modebb", "--integer-horizon", "1",
            "--stage", "local_search=0", "--stage", "cutoff=false"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["settings"]["stage_options"] == {"local_search": 0, "cutoff": False, "integer_horizon": 1}
    with pytest.raises(SystemExit) as stop:  # argparse's own exit for a bad option value
        main([*argv[:-2], "--stage", "cutof=false"])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "did you mean 'cutoff'?" in err and "Traceback" not in err


def test_the_realtime_preset_is_modebb_with_a_labelled_integer_horizon(exact_loop):
    from mmps.mpc.stages import REALTIME_NI, preset_stages

    problem, loop = exact_loop
    ctrl, results = _replay(problem, loop, preset="realtime")
    assert ctrl.solver == "modebb" and ctrl.stages.restriction.integer_horizon == REALTIME_NI
    assert ctrl.stages.incumbent.local_search == 0 and not ctrl.stages.tightening.cutoff
    for rec, res in zip(loop.records, results, strict=True):
        assert res.status == "optimal"
        assert res.objective >= rec.result.objective - 1e-7 * (1 + abs(rec.result.objective))
    assert any(res.info["exact"] is False for res in results)  # Ni < Np = 4: restricted, and says so
    miqcp = preset_stages("realtime", "miqcp")  # no modebb for quadratic rows: the spec's solver decides
    assert miqcp.session.solver is None and miqcp.restriction.integer_horizon == REALTIME_NI


def test_solve_takes_the_presets_back_end_unless_a_solver_is_given(capsys):
    import json

    from mmps.cli import main

    for argv, expected in (([], "modebb"), (["--solver", "highs"], "highs")):
        assert main(["solve", str(BM), "--controller", "MMPS-box", "--preset", "realtime", "--json", *argv]) == 0
        out = json.loads(capsys.readouterr().out)
        assert out["solver"] == expected and out["status"] == "optimal"


def test_nl_controllers_take_the_estimators_stage_options_and_refuse_the_others(tmp_path, capsys):
    import json

    from mmps.cli import main

    problem = load(BM)
    nl = next(name for name, c in problem.controllers.items() if c.target == "nlp")
    argv = ["simulate", str(BM), "-c", nl, "-N", str(NP), "--steps", "3", "--out", str(tmp_path), "--no-progress",
            "--json"]
    assert main([*argv, "--stage", "offset=true", "--stage", "offset_decay=0.5"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["settings"]["stage_options"] == {"offset": True, "offset_decay": 0.5}
    assert main([*argv, "--stage", "local_search=0", "--force"]) == 2
    err = capsys.readouterr().err
    assert "local_search" in err and "NLP controller" in err and "Traceback" not in err
