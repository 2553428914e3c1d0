"""Model families by operating region (``hybrid: models: F: {family: ...}``, mmps.mpc.family): the spec's
checks name file and key path; a one-member family steps exactly as the plain controller of its member;
the member follows the measured state's band, every step is the exact optimum of the member used, and the
offset estimate is measured with that member; on the family itself as the plant the prediction is exact."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from mmps.cli import main
from mmps.errors import SpecError
from mmps.mpc import FamilyPlant, HybridPlant, closed_loop
from mmps.mpc.factory import make_controller
from mmps.mpc.family import FamilyController
from mmps.mpc.hybrid import HybridController
from mmps.spec import loads

ROOT = Path(__file__).resolve().parents[1]
SCALAR = ROOT / "examples" / "scalar.yaml"
NP = 3
#: the scalar example's PWL model and a second member that differs from it (shifted + modes)
PWL = {"outputs": {"x": {"plus": {"A": [[0.5, 1.0], [1.5, 1.0]], "b": [0.0, -1.0]},
                         "minus": {"A": [[0.0, 0.0], [0.5, 0.0]], "b": [0.0, -1.5]}}}}
OTHER = {"outputs": {"x": {"plus": {"A": [[0.6, 1.0], [1.4, 1.0]], "b": [0.1, -0.8]},
                           "minus": {"A": [[0.0, 0.0], [0.5, 0.0]], "b": [0.0, -1.5]}}}}


def _spec(family: dict | None = None) -> str:
    raw = yaml.safe_load(SCALAR.read_text())
    models = raw["hybrid"]["models"]
    models["ONE"] = {"family": {"select": "x", "bands": [], "members": [PWL]}}
    models["F"] = family or {"family": {"select": "x", "bands": [1.0], "members": [PWL, OTHER]}}
    raw["controllers"].update({"PWL-diamond": {"model": "PWL", "constraints": ["diamond"], "target": "milp"},
                               "ONE-diamond": {"model": "ONE", "constraints": ["diamond"], "target": "milp"},
                               "F-diamond": {"model": "F", "constraints": ["diamond"], "target": "milp"}})
    return yaml.safe_dump(raw, sort_keys=False)


@pytest.fixture(scope="module")
def problem():
    return loads(_spec(), file=SCALAR)


def _family_plant(problem, family):
    """The family as the plant: the member of the state's band steps it (an exact MMPS plant for F)."""
    return FamilyPlant(problem, family)


# --- the controller ---------------------------------------------------------------------------------
@pytest.mark.parametrize("options", [{}, {"preset": "paper"}, {"preset": "realtime"}, {"offset": True},
                                     {"budget": 5.0}])
def test_a_one_member_family_steps_as_the_plain_controller(problem, options):
    plant = HybridPlant(problem, problem.hybrid_models["exact"], [])
    ref = problem.mpc.reference
    plain = closed_loop(problem, make_controller(problem, "PWL-diamond", NP, **options), plant, ref, 10)
    ctrl = make_controller(problem, "ONE-diamond", NP, **options)
    assert isinstance(ctrl, FamilyController) and ctrl.builds == 1
    fam = closed_loop(problem, ctrl, plant, ref, 10)
    assert np.array_equal(fam.states, plain.states) and np.array_equal(fam.inputs, plain.inputs)
    for a, b in zip(fam.records, plain.records, strict=True):
        assert a.result.objective == b.result.objective and a.result.info["member"] == 1


def test_the_member_follows_the_band_and_each_step_is_the_members_optimum(problem):
    family = problem.model_families["F"]
    ctrl = make_controller(problem, "F-diamond", NP)
    assert ctrl.builds == 2
    loop = closed_loop(problem, ctrl, _family_plant(problem, family), problem.mpc.reference, 10)
    used = [r.result.info["member"] for r in loop.records]
    assert used == [family.member_of(r.x) + 1 for r in loop.records]
    assert set(used) == {1, 2}  # the loop crosses the edge x = 1 (2.5 -> 0 -> 2)
    spec = problem.controllers["F-diamond"]
    plain = [HybridController(problem, spec, NP, model=m) for m in family.members]  # each member on its own
    for r in loop.records:
        ref = problem.mpc.reference.window(r.k, NP)
        own = plain[r.result.info["member"] - 1].step(r.k, r.x, ref)
        assert r.result.objective == pytest.approx(own.objective, rel=1e-7, abs=1e-9)
        # the family as the plant: the plan's first state is the plant's next state (the member used is the plant's)
        assert np.allclose(r.result.x_plan[0], r.x_next, atol=1e-7)


def test_the_offset_estimate_uses_the_member_that_predicts(problem):
    family = problem.model_families["F"]
    ctrl = make_controller(problem, "F-diamond", NP, offset=True, offset_gain=1.0)
    plant = _family_plant(problem, family)
    ref = problem.mpc.reference
    plain = [HybridController(problem, problem.controllers["F-diamond"], NP, model=m) for m in family.members]
    switches = 0
    prev = None
    for k in range(10):
        x = plant.step(k, prev[0], prev[1]) if prev else problem.mpc.initial_state.copy()
        res = ctrl.step(k, x, ref.window(k, NP))
        i = res.info["member"] - 1
        if prev is not None:
            e = x - plain[i].mpc.predict(np.concatenate([prev[0], prev[1]]))  # member i's own one-step error
            assert np.allclose(ctrl.mpc.offset[0], e, atol=1e-9)
            switches += family.member_of(prev[0]) != i
        prev = (x, res.u_plan[0])
    assert switches >= 1  # at a switch the plant stepped with the other member: the estimate is not zero there


def test_an_infeasible_step_falls_back_and_the_next_member_starts_from_the_shifted_plan(problem):
    ctrl = make_controller(problem, "F-diamond", NP)
    ref = np.zeros((NP, 1))
    first = ctrl.step(0, np.array([2.5]), ref)
    res = ctrl.step(1, np.array([6.0]), ref)  # |x| + 2|u| <= 5 cannot hold at x = 6: infeasible, fallback
    assert res.fallback and res.status == "infeasible" and res.info["member"] == 2
    assert np.allclose(res.u_plan[:2], first.u_plan[1:])
    again = ctrl.step(2, np.array([0.5]), ref)  # member 1, started from the applied (shifted) plan's modes
    assert not again.fallback and again.status == "optimal" and again.info["member"] == 1
    assert again.info["incumbent"] == "shifted modes"


def test_the_family_plant_steps_with_the_member_of_the_state(problem):
    family = problem.model_families["F"]
    plant, u = FamilyPlant(problem, family), np.array([0.3])
    for x in (np.array([0.2]), np.array([2.5])):
        own = HybridPlant(problem, family.members[family.member_of(x)])
        assert np.array_equal(plant.step(0, x, u), own.step(0, x, u)) and plant.at(x) is plant.members[int(x[0] > 1)]


def test_the_error_budget_diagnoses_a_family_controller_with_the_member_it_used(problem):
    from mmps.bench.budget import error_budget, prediction_errors, step_split

    b = error_budget(problem, "F-diamond", problem.mpc.reference, steps=8, horizon=NP, n_inputs=20, n_dirs=4)
    assert b.split and b.prediction and "on_own_model" in b.runs
    sp = b.split
    assert abs(sp["plan_mean"] + sp["prediction_mean"] - b.measured["error_mean"]) <= 1e-9
    # on the family as the plant the member of x(k) predicts the next state exactly; one member alone does not
    family = FamilyPlant(problem, problem.model_families["F"])
    loop = closed_loop(problem, make_controller(problem, "F-diamond", NP), family, problem.mpc.reference, 10)
    assert prediction_errors(problem, family, family, loop)["one_step_max_pct"]["x"] < 1e-9
    assert max(map(abs, step_split(problem, family, loop)["prediction"])) < 1e-9
    single = HybridPlant(problem, problem.model_families["F"].members[0])
    assert prediction_errors(problem, single, family, loop)["one_step_max_pct"]["x"] > 0.1


def test_reset_makes_the_family_step_as_newly_built(problem):
    plant = _family_plant(problem, problem.model_families["F"])
    ctrl = make_controller(problem, "F-diamond", NP, offset=True)
    first = closed_loop(problem, ctrl, plant, problem.mpc.reference, 10)
    again = closed_loop(problem, ctrl, plant, problem.mpc.reference, 10)  # the loop resets the controller
    assert np.array_equal(first.states, again.states) and ctrl.builds == 2


# --- the spec ---------------------------------------------------------------------------------------
def _family(**changes) -> dict:
    f = {"select": "x", "bands": [1.0], "members": [PWL, OTHER]}
    f.update(changes)
    return {"family": f}


THREE_MODES = {"outputs": {"x": {"plus": {"A": [[0.5, 1.0], [1.5, 1.0], [1.0, 1.0]], "b": [0.0, -1.0, -0.5]},
                                 "minus": {"A": [[0.0, 0.0], [0.5, 0.0]], "b": [0.0, -1.5]}}}}
BAD = [
    (_family(select="u"), "hybrid.models.F.family.select", "the selector must be a state, found 'u'"),
    (_family(select="xx"), "hybrid.models.F.family.select", "did you mean 'x'?"),
    (_family(bands=[1.0, 0.5], members=[PWL, PWL, PWL]), "hybrid.models.F.family.bands[1]",
     "band edges must increase, found 0.5 after 1"),
    (_family(bands=[7]), "hybrid.models.F.family.bands[0]", "a band edge must lie inside x's bounds (-5, 5), found 7"),
    (_family(bands="1"), "hybrid.models.F.family.bands", "expected a list of band edges"),
    (_family(members=[PWL]), "hybrid.models.F.family.members", "1 band edges make 2 bands, so 2 members; found 1"),
    (_family(members=[_family(), PWL]), "hybrid.models.F.family.members[0]", "a member is a model"),
    ({"family": {"select": "x", "bands": [1.0]}}, "hybrid.models.F.family", "missing required key 'members'"),
]


def test_members_of_fewer_modes_are_padded_to_one_layout_and_solve_as_before():
    """A member with 2+2 modes beside one with 3+2: padded to 3+2, the same function on the box (random points),
    recorded under ``fit``; the family's MILP on the padded member has the optimum of the member's own MILP."""
    import numpy as np

    p = loads(_spec(_family(members=[PWL, THREE_MODES])), file=SCALAR)
    small, big = p.model_families["F"].members
    assert small.modes == big.modes == {"x": (3, 2)} and small.fit["padded_from"] == "x 2+2"
    plain = p.hybrid_models["PWL"].outputs["x"]
    Z = np.random.default_rng(0).uniform(p.lo, p.hi, (500, len(p.lo)))
    np.testing.assert_array_equal(small.outputs["x"].evaluate(Z), plain.evaluate(Z))
    for x0 in (-2.0, 0.5):  # both in the padded member's band (x < 1)
        fam = make_controller(p, "F-diamond", NP).step(0, np.array([x0]), p.mpc.reference.window(0, NP))
        own = make_controller(p, "PWL-diamond", NP).step(0, np.array([x0]), p.mpc.reference.window(0, NP))
        assert fam.status == own.status == "optimal" and fam.info["member"] == 1
        assert fam.objective == pytest.approx(own.objective, rel=1e-9, abs=1e-9)
    assert big.fit.get("padded_from") is None


@pytest.mark.parametrize("family, path, message", BAD, ids=[f"case{i}" for i in range(len(BAD))])
def test_a_bad_family_names_the_file_and_key_path(family, path, message):
    with pytest.raises(SpecError) as err:
        loads(_spec(family), file=SCALAR)
    assert err.value.file == str(SCALAR) and err.value.path == path
    assert message in str(err.value)


def test_a_bad_member_file_is_named_and_the_cli_prints_no_traceback(tmp_path, capsys):
    member = tmp_path / "model-F2.yaml"
    member.write_text(yaml.safe_dump({"outputs": {"x": {"plus": {"A": [[0.5, 1.0, 2.0]], "b": [0.0]}}}}))
    spec = _write(tmp_path, _spec(_family(members=[PWL, {"file": str(member)}])))
    with pytest.raises(SpecError) as err:
        loads(spec.read_text(), file=spec, allow=[tmp_path])
    assert err.value.file == str(member) and err.value.path == "outputs.x.plus.A[0]"
    assert main(["validate", str(spec)]) == 2
    out = capsys.readouterr()
    assert str(member) in out.err and "Traceback" not in out.err + out.out


def _write(folder: Path, text: str) -> Path:
    """The spec in ``folder``, with the reference CSV it names beside it."""
    shutil.copy(SCALAR.parent / "scalar-reference.csv", folder)
    path = folder / "spec.yaml"
    path.write_text(text)
    return path


def test_validate_compile_and_simulate_describe_a_family(tmp_path, capsys):
    path = _write(tmp_path, _spec())
    assert main(["validate", str(path)]) == 0
    assert "hybrid model family F (2 members by x at [1], modes x 2+2)" in capsys.readouterr().out
    assert main(["compile", str(path), "--controller", "F-diamond", "--horizon", "3", "--json"]) == 0
    capsys.readouterr()
    assert main(["simulate", str(path), "--controller", "F-diamond", "--out", str(tmp_path / "out")]) == 0
    assert "steps per member of the model family: 1: " in capsys.readouterr().out
