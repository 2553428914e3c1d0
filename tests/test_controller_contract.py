"""The controller contract over every kind the factory makes, the two presets' agreement, and the
provenance of the solved model (one model: what is reported is what was solved)."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.solvers.base import STATUSES
from mmps.spec import load

ROOT = Path(__file__).resolve().parents[1]
SCALAR, BM, VEHICLE = ROOT / "examples" / "scalar.yaml", ROOT / "examples" / "bemporad_morari.yaml", \
    ROOT / "specs" / "vehicle.yaml"


@pytest.mark.parametrize("spec,name", [(SCALAR, "exact-diamond"), (SCALAR, "PWL-ellipses"), (BM, "MMPS-box"),
                                       (BM, "NL-1")])
def test_step_returns_inputs_in_the_box_a_known_status_and_the_documented_fallback(spec, name):
    problem = load(spec)
    ctrl = make_controller(problem, name, 3)
    n = len(problem.states)
    lo, hi = problem.lo[n:], problem.hi[n:]
    x0 = np.asarray(problem.mpc.initial_state, float)
    window = problem.mpc.reference.window(0, 3)
    first = ctrl.step(0, x0, window)
    assert first.status in STATUSES and not first.fallback
    assert first.u_plan.shape == (3, len(problem.inputs))
    assert np.all(first.u_plan >= lo - 1e-7) and np.all(first.u_plan <= hi + 1e-7)
    # a state far outside the state box makes the problem infeasible (or unsolvable): the shifted plan
    far = np.where(np.isfinite(problem.hi[:n]), problem.hi[:n] + 10 * (1 + np.abs(problem.hi[:n])), 1e6)
    bad = ctrl.step(1, far, window)
    assert bad.status in STATUSES and bad.status not in ("optimal", "locally_optimal")
    assert bad.fallback and np.allclose(bad.u_plan[:-1], first.u_plan[1:])
    ctrl.reset()
    cold = make_controller(problem, name, 3).step(0, far, window)
    assert cold.fallback and np.allclose(cold.u_plan, np.clip(0.0, lo, hi))  # no plan yet: the held input


def _agreement():
    spec = importlib.util.spec_from_file_location("preset_agreement", ROOT / "benchmarks" / "preset_agreement.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.agreement


def _agree(problem, name, Np, steps, reference, fast_kw=None, paper_kw=None):
    rows = _agreement()(problem, name, Np, steps, reference, fast_kw, paper_kw)
    bad = [r for r in rows if not r["agree"]]
    assert not bad, (name, bad[:3])
    return len(rows)


def test_fast_and_paper_reach_the_same_optimum_on_bemporad_morari_with_and_without_presolve():
    problem = load(BM)
    ref = problem.mpc.reference
    for name in ("MMPS-box", "MMPS-disc"):
        assert _agree(problem, name, 4, 40, ref) == 40
        off = {"highs_options": {"presolve": "off"}}
        assert _agree(problem, name, 4, 10, ref, fast_kw=off, paper_kw=off) == 10


def _vehicle():
    from mmps.bench.runner import maneuver_reference

    return load(VEHICLE), maneuver_reference(str(VEHICLE), 2)


MILP = ["R-RMP", "R-BMP", "S-RMP", "S-BMP", "T-RMP", "T-BMP"]
MIQCP = ["R-REL", "R-BEL", "S-REL", "S-BEL", "T-REL", "T-BEL"]


@pytest.mark.slow
@pytest.mark.parametrize("name", MILP)
def test_fast_and_paper_agree_on_40_closed_loop_states_of_each_vehicle_milp_controller(name):
    problem, ref = _vehicle()
    assert _agree(problem, name, 5, 40, ref) == 40


@pytest.mark.slow
@pytest.mark.parametrize("name", MIQCP)
def test_fast_and_paper_agree_on_closed_loop_states_of_each_vehicle_miqcp_controller(name):
    """SCIP takes ~0.5 s per MIQCP step here: 8 states per controller in CI; the 40-state run of all
    12 controllers is ``benchmarks/preset_agreement.py`` (docs/controller.md)."""
    problem, ref = _vehicle()
    assert _agree(problem, name, 5, 8, ref) == 8


@pytest.mark.parametrize("name", ["T-BMP", "T-RMP"])
def test_per_step_m_never_exceeds_the_declared_box_m_and_provenance_is_the_solved_model(name):
    problem, ref = _vehicle()
    paper = make_controller(problem, name, 5, preset="paper")
    fast = make_controller(problem, name, 5)
    declared = paper.mpc.big_m_values()
    for k in (0, 10, 20, 30):
        fast.step(k, ref.states[k], ref.window(k, 5))
        M = fast.mpc.big_m_values()
        assert M.shape == declared.shape and np.all(declared + 1e-9 >= M) and M.sum() < declared.sum()
        model = fast.model
        # every max's M is the coefficient of its binary in its hi row, and its row bound, in the solved model
        for step in fast.mpc.encodings:
            for enc in step.values():
                for side in (getattr(enc, "plus", None), getattr(enc, "minus", None)):
                    if side is None or side.modes.count < 2:
                        continue
                    for i, row in enumerate(side.hi_rows):
                        coef = model.coef(int(row), int(side.d[i]))
                        assert coef == pytest.approx(side.M[i], abs=1e-12)
                        if np.isfinite(model.row_hi[row]):
                            assert model.row_hi[row] == pytest.approx(side.modes.b[i] + side.M[i], abs=1e-9)
        assert all("pairwise" in line for line in fast.mpc.m_sources())
        # the report and the export read the same arrays the back end solved
        from mmps.encode.scaling import scaling_report

        assert scaling_report(fast.mpc)["big_m"]["max"] == pytest.approx(float(M.max()))
        assert np.array_equal(model.matrix().data, model.data)


@pytest.mark.parametrize("spec,name", [(SCALAR, "exact-diamond"), (SCALAR, "PWL-ellipses"), (BM, "MMPS-box")])
def test_a_reset_controller_steps_exactly_as_a_new_one(spec, name):
    problem = load(spec)
    used = make_controller(problem, name, 3)
    closed_loop(problem, used, make_plant(problem), steps=6)
    used.reset()
    again = closed_loop(problem, used, make_plant(problem), steps=6)
    fresh = closed_loop(problem, make_controller(problem, name, 3), make_plant(problem), steps=6)
    assert [r.u.tolist() for r in again.records] == [r.u.tolist() for r in fresh.records]
