"""The shipped examples validate, and the claims their descriptions make hold numerically."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import EXAMPLES

from mmps.cli import main
from mmps.expr import evaluate
from mmps.spec import load

SPECS = sorted(EXAMPLES.glob("*.yaml"))


def test_there_are_examples():
    names = {p.name for p in SPECS}
    assert {"scalar.yaml", "bemporad_morari.yaml"} <= names


@pytest.mark.parametrize("path", SPECS, ids=[p.stem for p in SPECS])
def test_example_validates(path, capsys):
    assert main(["validate", str(path)]) == 0
    assert capsys.readouterr().out.startswith("ok ")
    p = load(path)
    assert p.mpc is not None and p.controllers and p.hybrid_constraints
    for c in p.controllers.values():
        assert c.model == "nonlinear" or c.model in p.hybrid_models


def true_step(p, Z):
    """The spec's nonlinear model evaluated with numpy at the rows of Z."""
    env = dict(p.parameters) | {n: Z[:, i] for i, n in enumerate(p.space.names)}
    for name, expr in p.definitions.items():
        env[name] = evaluate(expr, env)
    return np.column_stack([np.broadcast_to(evaluate(p.model.equations[s], env), len(Z)) for s in p.state_names])


def hybrid_step(p, model, Z):
    return np.column_stack([p.hybrid_models[model].outputs[s].evaluate(Z) for s in p.state_names])


def test_scalar_exact_model_equals_the_model():
    p = load(EXAMPLES / "scalar.yaml")
    Z = np.random.default_rng(0).uniform(p.lo, p.hi, (2000, 2))
    assert np.allclose(hybrid_step(p, "exact", Z), true_step(p, Z), rtol=1e-12, atol=1e-12)
    assert np.allclose(hybrid_step(p, "PWL", Z), true_step(p, Z), rtol=1e-12, atol=1e-12)
    ref = p.mpc.reference
    assert len(ref.states) == p.mpc.steps + p.mpc.horizon + 1


def test_bemporad_morari_parameters():
    p = load(EXAMPLES / "bemporad_morari.yaml")
    assert p.parameters["c"] == pytest.approx(0.4)
    assert p.parameters["s"] == pytest.approx(0.8 * np.sqrt(3) / 2)
    assert p.parameters["xmax"] == p.states[1].hi == -p.states[1].lo == 10
    assert p.parameters["D"] == pytest.approx(2 * p.parameters["s"] * 10)


def test_bemporad_morari_mmps_form_is_exact_outside_the_band():
    p = load(EXAMPLES / "bemporad_morari.yaml")
    eps = p.parameters["eps"]
    rng = np.random.default_rng(1)
    Z = rng.uniform(p.lo, p.hi, (20000, 3))
    Z[:200, 0] = 0.0  # the boundary x1 = 0 belongs to a = pi/3
    Z[200:400, 0] = -eps
    outside = (Z[:, 0] >= 0) | (Z[:, 0] <= -eps)
    true, mmps = true_step(p, Z), hybrid_step(p, "MMPS", Z)
    assert np.allclose(mmps[outside], true[outside], rtol=1e-9, atol=1e-9)
    # row 2 is continuous (s |x1| + c x2 + u): exact everywhere, band included
    assert np.allclose(mmps[:, 1], true[:, 1], rtol=1e-9, atol=1e-9)


def test_bemporad_morari_band_interpolates_between_the_pieces():
    p = load(EXAMPLES / "bemporad_morari.yaml")
    c, s, eps = p.parameters["c"], p.parameters["s"], p.parameters["eps"]
    rng = np.random.default_rng(2)
    Z = rng.uniform(p.lo, p.hi, (5000, 3))
    Z[:, 0] = rng.uniform(-eps, 0, 5000)
    h_plus, h_minus = c * Z[:, 0] - s * Z[:, 1], c * Z[:, 0] + s * Z[:, 1]
    f = hybrid_step(p, "MMPS", Z)[:, 0]
    lo, hi = np.minimum(h_plus, h_minus), np.maximum(h_plus, h_minus)
    assert np.all(f >= lo - 1e-9) and np.all(f <= hi + 1e-9)
    # the true map jumps by 2 s x2 across x1 = 0; the MMPS form is continuous there
    x2 = np.linspace(-10, 10, 11)
    left = np.column_stack([np.full(11, -1e-12), x2, np.zeros(11)])
    right = np.column_stack([np.zeros(11), x2, np.zeros(11)])
    assert np.allclose(true_step(p, right)[:, 0] - true_step(p, left)[:, 0], -2 * s * x2, atol=1e-9)
    assert np.allclose(hybrid_step(p, "MMPS", right)[:, 0] - hybrid_step(p, "MMPS", left)[:, 0], 0, atol=1e-6)
    # inside the band it is the documented formula h- + clip(h+ - h-, -w, w), w = D (x1 + eps)/eps
    w = p.parameters["D"] * (Z[:, 0] + eps) / eps
    assert np.allclose(f, h_minus + np.clip(h_plus - h_minus, -w, w), rtol=1e-9, atol=1e-9)
