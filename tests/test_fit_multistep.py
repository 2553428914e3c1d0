"""The multi-step fit (mmps.fit.multistep): its loss equals an independent rollout's, its gradient equals
finite differences, fine-tuning lowers the loss, a refit is deterministic for a seed; the shipped model U
loads and its controllers build."""

from pathlib import Path

import numpy as np
import pytest

from mmps.expr import Kripfganz, ModeSet, Space
from mmps.fit.multistep import RolloutLoss, Segments, fine_tune, rollout_errors
from mmps.fit.pipeline import FitContext, FitSettings, fit_hybrid_model, load_for_fit

SPEC = Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml"


def _toy(rng):
    """A 2-state, 1-input MMPS model (2+2 and 1+2 modes) and segments of a nonlinear map."""
    space = Space.of(["a", "b", "u"])

    def k(p, m):
        return Kripfganz(ModeSet(space, rng.normal(size=(p, 3)) * 0.2, rng.normal(size=p) * 0.1),
                         ModeSet(space, rng.normal(size=(m, 3)) * 0.2, rng.normal(size=m) * 0.1))
    model = {"a": k(2, 2), "b": k(1, 2)}
    X0 = rng.uniform(-1, 1, size=(40, 2))
    U = rng.uniform(-1, 1, size=(40, 5, 1))
    X = [X0]
    for j in range(5):
        x = X[-1]
        X.append(np.column_stack([0.9 * x[:, 0] + 0.2 * np.tanh(x[:, 1] + U[:, j, 0]),
                                  0.8 * x[:, 1] + 0.1 * np.abs(x[:, 0])]))
    return space, model, Segments(np.stack(X, axis=1), U)


def _independent_loss(model, seg, scale):
    """The loss by plain per-segment loops (no vectorization, no shared code with the module)."""
    total = 0.0
    for n in range(len(seg)):
        x = seg.X[n, 0].copy()
        for j in range(seg.horizon):
            z = np.concatenate([x, seg.U[n, j]])
            x = np.array([max(k.plus.A @ z + k.plus.b) - max(k.minus.A @ z + k.minus.b) for k in model.values()])
            total += float(np.sum(((x - seg.X[n, j + 1]) * scale) ** 2))
    return total / (len(seg) * seg.horizon)


def test_loss_equals_an_independent_rollout_and_gradient_equals_finite_differences():
    rng = np.random.default_rng(3)
    space, model, seg = _toy(rng)
    states, scale, span = ["a", "b"], np.array([1.0, 2.0]), np.array([2.0, 0.5])
    Z = np.concatenate([seg.X[:, :-1].reshape(-1, 2), seg.U.reshape(-1, 1)], axis=1)
    f = RolloutLoss(seg, states, {s: model[s].counts for s in states}, scale, span, Z.mean(0), Z.std(0))
    theta = f.pack(model)
    loss, grad = f(theta)
    ref = _independent_loss(model, seg, scale)
    assert loss == pytest.approx(ref, rel=1e-12)
    assert rollout_errors(model, states, seg, scale, span)["loss"] == pytest.approx(ref, rel=1e-12)
    back = f.unpack(theta, space)  # the round trip (without cleaned coefficients here: all are large)
    assert _independent_loss(back, seg, scale) == pytest.approx(ref, rel=1e-9)
    for _ in range(4):
        d = rng.normal(size=theta.size)
        h = 1e-6
        fd = (f(theta + h * d)[0] - f(theta - h * d)[0]) / (2 * h)
        assert grad @ d == pytest.approx(fd, rel=1e-4, abs=1e-9)


def test_fine_tune_lowers_the_loss_it_reports():
    rng = np.random.default_rng(4)
    space, model, seg = _toy(rng)
    scale, span = np.ones(2), np.ones(2)
    tuned, info = fine_tune(model, ["a", "b"], seg, scale, span, space, max_iter=100)
    assert info["loss_after"] < 0.5 * info["loss_before"]
    assert info["loss_before"] == pytest.approx(_independent_loss(model, seg, scale), rel=1e-12)
    assert info["loss_after"] == pytest.approx(_independent_loss(tuned, seg, scale), rel=1e-12)
    assert all(tuned[s].counts == model[s].counts for s in model)


def test_fine_tune_keeps_the_zeros_it_is_told_to_keep():
    """A zero piece and a variable a piece leaves out stay exactly zero with ``keep_zeros`` (the sparsity of the
    MILP the model compiles to), and move without it."""
    rng = np.random.default_rng(4)
    space, model, seg = _toy(rng)
    a, b = model["a"], model["b"]
    A_plus = np.array(a.plus.A, float)
    A_plus[1, 2] = 0.0  # the input left out of a's second + piece
    A_minus = np.array(b.minus.A, float)
    b_minus = np.array(b.minus.b, float)
    A_minus[0], b_minus[0] = 0.0, 0.0  # b's first - piece the zero function
    model = {"a": Kripfganz(ModeSet(space, A_plus, a.plus.b), a.minus),
             "b": Kripfganz(b.plus, ModeSet(space, A_minus, b_minus))}
    scale, span = np.ones(2), np.ones(2)
    kept, info = fine_tune(model, ["a", "b"], seg, scale, span, space, max_iter=100, keep_zeros=True)
    free, _ = fine_tune(model, ["a", "b"], seg, scale, span, space, max_iter=100)
    assert info["loss_after"] < info["loss_before"]
    assert kept["a"].plus.A[1, 2] == 0.0 and free["a"].plus.A[1, 2] != 0.0
    assert not np.any(kept["b"].minus.A[0]) and kept["b"].minus.b[0] == 0.0
    assert np.any(free["b"].minus.A[0])


def test_multistep_refit_is_deterministic_and_reported():
    s = FitSettings(samples=400, test_samples=100, restarts=1, closed_loop_length=5, multistep=3,
                    multistep_segments=60, modes={"r": (2, 2), "vy": (2, 1)})
    rng = np.random.default_rng(0)
    problem = load_for_fit(SPEC)
    anchors = np.hstack([rng.uniform([15, -1, -0.1], [25, 1, 0.1], (30, 3)),
                         rng.uniform([-1000, 0, -0.05], [0, 2000, 0.05], (30, 3))])
    fits = [fit_hybrid_model(FitContext(problem, s, anchors=anchors), "C") for _ in range(2)]
    for name in fits[0][0].outputs:
        a, b = fits[0][0].outputs[name], fits[1][0].outputs[name]
        assert np.array_equal(a.plus.A, b.plus.A) and np.array_equal(a.minus.b, b.minus.b)
    ms = fits[0][1]["multistep"]
    assert ms["horizon"] == 3 and ms["segments"] == 120  # mirrored
    assert ms["train_loss"]["loss_after"] <= ms["train_loss"]["loss_before"]
    assert set(ms["maneuvers"]["tuned"]["rmse_pct_jH"]) == {"vx", "vy", "r"}


@pytest.mark.parametrize("model, modes", [("U", {"vx": (1, 1), "vy": (2, 2), "r": (4, 4)}),
                                          ("V", {"vx": (1, 1), "vy": (1, 1), "r": (2, 2)})])
def test_shipped_multistep_models_load_and_their_controllers_build(model, modes):
    from mmps.mpc.factory import make_controller
    from mmps.spec import load

    problem = load(SPEC)
    m = problem.hybrid_models[model]
    assert m.modes == modes
    assert m.fit["settings"]["multistep"] == 10
    for name in (f"{model}-BMP", f"{model}-RMP"):
        ctrl = make_controller(problem, name, 3)
        assert ctrl is not None


def test_cli_refuses_bad_multistep_options(capsys):
    from mmps.cli import main

    assert main(["fit", str(SPEC), "--model", "T", "--multistep", "-1"]) == 2
    assert "--multistep" in capsys.readouterr().err


def test_cli_multistep_fit_writes_and_reports(tmp_path, capsys):
    import yaml

    from mmps.cli import main

    args = ["fit", str(SPEC), "--model", "T", "--samples", "300", "--test-samples", "100", "--restarts", "1",
            "--multistep", "2", "--multistep-segments", "50", "--out", str(tmp_path)]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "multi-step fit over H=2" in out and "maneuvers, tuned" in out
    fit = yaml.safe_load((tmp_path / "model-T.yaml").read_text())["fit"]
    assert fit["settings"]["multistep"] == 2 and fit["report"]["multistep"]["segments"] == 100
