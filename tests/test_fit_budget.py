"""The error budget (mmps.bench.budget): its terms add up to the measured closed-loop error, each is zero
when its part is exact, and its diagnostics vanish on an exact plant; grid C and refits are deterministic."""

from pathlib import Path

import numpy as np
import pytest

from mmps.bench.budget import ADD_TOL, TERMS, PlantSetup, error_budget
from mmps.bench.runner import maneuver_reference
from mmps.cli import main
from mmps.errors import MmpsError
from mmps.fit.pipeline import FitContext, FitSettings, fit_hybrid_model, load_for_fit
from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.spec import load

SPEC = Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml"
STEPS = 6
#: two closed loops of the same deterministic controller agree to this (percentage points)
RUN_TOL = 1e-6


@pytest.fixture(scope="module")
def problem():
    return load(SPEC)


@pytest.fixture(scope="module")
def ref():
    return maneuver_reference(str(SPEC), 3)


def _sum(b):
    return sum(b.mean[t] for t in TERMS)


def test_terms_add_up_to_a_separately_measured_closed_loop(problem, ref):
    b = error_budget(problem, "T-BMP", ref, steps=STEPS, n_inputs=50, n_dirs=8)
    assert abs(_sum(b) - b.mean["total"]) <= ADD_TOL
    assert abs(sum(b.max[t] for t in TERMS) - b.max["total"]) <= ADD_TOL
    again = closed_loop(problem, make_controller(problem, "T-BMP", 10), make_plant(problem), ref,
                        STEPS, x0=ref.states[0])
    assert abs(again.metrics["error_mean"] - _sum(b)) <= RUN_TOL
    sp = b.split
    assert abs(sp["plan_mean"] + sp["prediction_mean"] - b.measured["error_mean"]) <= ADD_TOL
    steps = zip(sp["plan"], sp["prediction"], again.records, strict=True)
    assert all(abs(p + q - r.error) <= 1e-9 for p, q, r in steps)
    # on the nonlinear plant the MMPS model is not exact: its term is not zero
    assert b.mean["model"] > 0.01
    assert b.prediction["one_step_rmse_pct"]["r"] > 0.01


def test_constraint_term_is_zero_with_the_true_constraint(problem, ref):
    """NL-1 uses the true constraints and the true model: both terms vanish, the floor is all."""
    b = error_budget(problem, "NL-1", ref, steps=STEPS)
    assert abs(b.mean["constraint"]) <= RUN_TOL and abs(b.mean["model"]) <= RUN_TOL
    assert abs(b.mean["floor"] - b.measured["error_mean"]) <= RUN_TOL


def test_model_and_constraint_terms_are_zero_on_an_exact_mmps_plant(problem, ref):
    """The plant is T-BMP's own model with BMP as its true constraint: model and constraint are exact."""
    b = error_budget(problem, "T-BMP", ref, steps=STEPS, plant=PlantSetup("T"), n_inputs=60,
                     n_dirs=8)
    assert abs(b.mean["model"]) <= RUN_TOL and abs(b.mean["constraint"]) <= RUN_TOL
    assert max(b.prediction["one_step_rmse_pct"].values()) <= 1e-9
    assert max(b.prediction["horizon_rmse_pct"].values()) <= 1e-9
    assert max(abs(v) for v in b.split["prediction"]) <= 1e-9
    c = b.conservatism
    assert c["coverage_mean"] == 1.0 and c["false_feasible_mean"] == 0.0 and c["violations"] == 0


def test_conservatism_sees_a_constraint_the_plant_does_not_have(problem, ref):
    """On the nonlinear plant BMP accepts most but not all truly feasible inputs (a real approximation)."""
    b = error_budget(problem, "T-BMP", ref, steps=3, n_inputs=200, n_dirs=8)
    c = b.conservatism
    assert 0.5 < c["coverage_mean"] < 1.0 or c["false_feasible_mean"] > 0.0


def test_bad_plant_is_a_clear_error(problem, ref):
    with pytest.raises(MmpsError, match="plant 'Q'"):
        error_budget(problem, "T-BMP", ref, steps=2, plant=PlantSetup("Q"))


def test_cli_diagnose(capsys):
    assert main(["fit", str(SPEC), "--diagnose", "T-BMP", "--maneuver", "3", "--steps", "3"]) == 0
    out = capsys.readouterr().out
    assert "floor" in out and "constraint" in out and "dominant" in out
    assert main(["fit", str(SPEC), "--diagnose", "T-BMX", "--maneuver", "3"]) == 2
    assert "T-BMP" in capsys.readouterr().err
    # the estimator of the diagnosed controller, on the higher-fidelity plant and its own reference
    assert main(["fit", str(SPEC), "--diagnose", "T-BMP", "--maneuver", "3", "--steps", "2", "--plant",
                 "high-fidelity", "--stage", "offset=true", "--stage", "offset_gain=0.25"]) == 0
    out = capsys.readouterr().out
    assert "T-BMP offset=True offset_gain=0.25 maneuver 3" in out and "(high-fidelity plant)" in out


def test_grid_c_and_its_refit_are_deterministic_for_a_seed():
    s = FitSettings(samples=400, test_samples=100, restarts=2, closed_loop_length=5)
    rng = np.random.default_rng(0)
    problem = load_for_fit(SPEC)
    anchors = np.hstack([rng.uniform([15, -1, -0.1], [25, 1, 0.1], (30, 3)),
                         rng.uniform([-1000, 0, -0.05], [0, 2000, 0.05], (30, 3))])
    fits = []
    for _ in range(2):
        model, _ = fit_hybrid_model(FitContext(problem, s, anchors=anchors), "C")
        fits.append(model)
    for name in fits[0].outputs:
        a, b = fits[0].outputs[name], fits[1].outputs[name]
        assert np.array_equal(a.plus.A, b.plus.A) and np.array_equal(a.minus.b, b.minus.b)
    with pytest.raises(MmpsError, match="grid C"):
        FitContext(problem, s).grid("C", 100, 0)


@pytest.mark.slow
def test_cli_fits_a_named_grid_c_model_reproducibly(tmp_path):
    args = ["fit", str(SPEC), "--model", "C", "--name", "C-test", "--anchors", "T-BMP", "--anchor-mu", "none",
            "--anchor-maneuvers", "3", "--samples", "300", "--test-samples", "100", "--restarts", "1"]
    texts = []
    for d in ("a", "b"):
        assert main([*args, "--out", str(tmp_path / d)]) == 0
        text = (tmp_path / d / "model-C-test.yaml").read_text()
        texts.append("\n".join(ln for ln in text.splitlines() if "seconds" not in ln and "--out" not in ln))
    assert texts[0] == texts[1]
    assert "anchor_runs: T-BMP on maneuvers 3 at mu mu0" in texts[0]
    digest = [ln.split(":", 1)[1].strip() for ln in texts[0].splitlines() if "anchor_digest:" in ln]
    assert len(digest) == 1 and len(digest[0]) == 16  # the file names the anchors it was fitted on
    # the anchors saved, then read back instead of the loops: the same model
    saved = tmp_path / "anchors.csv"
    assert main([*args, "--out", str(tmp_path / "c"), "--save-anchors", str(saved)]) == 0
    assert main([*args, "--out", str(tmp_path / "d"), "--anchors-file", str(saved)]) == 0
    text = (tmp_path / "d" / "model-C-test.yaml").read_text()
    keep = [ln for ln in text.splitlines() if "seconds" not in ln and "--out" not in ln and "anchor_runs" not in ln]
    assert keep == [ln for ln in texts[0].splitlines() if "anchor_runs" not in ln]
    assert f"anchor_digest: {digest[0]}" in text and "anchor_runs: file anchors.csv" in text


@pytest.mark.parametrize("content, message", [
    (None, "no such file"),
    ("vx,vy\n1,2\n", "expected the columns"),
    ("vx,vy,r,Fxf,Fxr,delta\n1,2,3,4,5\n", "line 2: 5 values"),
    ("vx,vy,r,Fxf,Fxr,delta\n1,2,x,4,5,6\n", "line 2, column 'r': expected a number"),
    ("vx,vy,r,Fxf,Fxr,delta\n", "no anchor rows"),
])
def test_a_bad_anchors_file_is_named_with_what_is_wrong(tmp_path, capsys, content, message):
    path = tmp_path / "anchors.csv"
    if content is not None:
        path.write_text(content)
    assert main(["fit", str(SPEC), "--model", "C", "--anchors-file", str(path), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    assert main(["fit", str(SPEC), "--model", "C,T", "--name", "X"]) == 2


def test_budget_on_the_high_fidelity_plant(problem):
    """On the higher-fidelity plant the floor is NL-1 on the spec's single-track model: NL-1's own budget is all
    floor, T-BMP's terms add up, and its prediction errors roll out from the loop's hidden states (the one-step
    error of the applied input is the loop's own, ``M(x_k, u_k) - x_{k+1}``)."""
    ref = maneuver_reference(str(SPEC), 3, "high-fidelity")
    hf = PlantSetup("high-fidelity", spec=str(SPEC))
    nl = error_budget(problem, "NL-1", ref, steps=3, plant=hf)
    assert abs(nl.mean["constraint"]) <= RUN_TOL and abs(nl.mean["model"]) <= RUN_TOL
    b = error_budget(problem, "T-BMP", ref, steps=4, plant=hf, n_inputs=30, n_dirs=4)
    assert abs(_sum(b) - b.measured["error_mean"]) <= ADD_TOL and b.plant == "high-fidelity"
    assert b.prediction["horizon_rmse_pct"]["r"] > 0.1
    with pytest.raises(MmpsError, match="spec file"):
        PlantSetup("high-fidelity").build(problem, [])


def test_with_actuator_lags_the_floor_predicts_them_too(problem):
    """The budget's exact runs predict with the problem's actuator lags as the diagnosed controller does, so NL-1's
    own budget with the lags is still all floor, and the floor is NL-1 with the lags (on the higher-fidelity plant,
    whose actuators lag, a different loop from NL-1 without them)."""
    from mmps.bench.runner import make_run_plant
    from mmps.spec.terms import with_mpc_terms

    ref = maneuver_reference(str(SPEC), 3, "high-fidelity")
    lagged = with_mpc_terms(problem, actuator_lags="delta=0.05,Fxf=0.08,Fxr=0.08")
    b = error_budget(lagged, "NL-1", ref, steps=3, plant=PlantSetup("high-fidelity", spec=str(SPEC)))
    assert abs(b.mean["constraint"]) <= RUN_TOL and abs(b.mean["model"]) <= RUN_TOL

    def loop(p):
        return closed_loop(p, make_controller(p, "NL-1", 10), make_run_plant(str(SPEC), "high-fidelity"), ref, 3,
                           x0=ref.states[0]).metrics["error_mean"]

    with_lags = loop(lagged)
    assert abs(b.mean["floor"] - with_lags) <= RUN_TOL
    assert abs(with_lags - loop(problem)) > 1e-3  # the lags change the loop


def test_with_the_offset_estimate_the_floor_estimates_too(problem):
    """A diagnosed controller's estimator options go to the exact runs too: NL-1 + offset's own budget is all floor,
    and the floor is NL-1 + offset's loop (a different loop from NL-1 without the estimate), so the estimate's gain
    is not booked to the model and constraint terms."""
    from mmps.bench.runner import make_run_plant

    ref = maneuver_reference(str(SPEC), 3, "high-fidelity")
    est = {"offset": True, "offset_gain": 1.0}
    b = error_budget(problem, "NL-1", ref, steps=4, plant=PlantSetup("high-fidelity", spec=str(SPEC)), **est)
    assert abs(b.mean["constraint"]) <= RUN_TOL and abs(b.mean["model"]) <= RUN_TOL

    def loop(**options):
        return closed_loop(problem, make_controller(problem, "NL-1", 10, **options),
                           make_run_plant(str(SPEC), "high-fidelity"), ref, 4, x0=ref.states[0]).metrics["error_mean"]

    with_offset = loop(**est)
    assert abs(b.mean["floor"] - with_offset) <= RUN_TOL
    assert abs(with_offset - loop()) > 10 * RUN_TOL  # the estimate changes the loop
