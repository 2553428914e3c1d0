"""MMPS regression: exact recovery, exact unscaling, determinism, input checks."""

import numpy as np
import pytest

from mmps.errors import MmpsError
from mmps.expr import Space
from mmps.fit.model import add_identity, fit_model, model_errors
from mmps.fit.regress import MmpsRegressor

SCALE = np.array([1.0, 1000.0, 0.01])  # features in wildly different units


def _mmps_data(seed, n_plus, n_minus, n=1500):
    rng = np.random.default_rng(seed)
    A, b = rng.normal(size=(n_plus, 3)), rng.normal(size=n_plus)
    C, d = rng.normal(size=(n_minus, 3)), rng.normal(size=n_minus)
    Z = rng.uniform(-1, 1, size=(n, 3)) * SCALE
    S = Z / SCALE
    return Z, (S @ A.T + b).max(axis=1) - (S @ C.T + d).max(axis=1)


@pytest.mark.parametrize("seed,counts", [(1, (3, 2)), (2, (2, 2)), (3, (4, 1)), (4, (1, 3))])
def test_recovers_exact_mmps(seed, counts):
    Z, y = _mmps_data(seed, *counts)
    reg = MmpsRegressor(*counts, n_restarts=10, random_state=0).fit(Z, y)
    assert reg.kripfganz_.counts == counts
    Zt, yt = _mmps_data(seed, *counts, n=500)  # same function, fresh points
    assert np.max(np.abs(reg.predict(Zt) - yt)) < 1e-5 * (1 + np.abs(yt).max())


@pytest.mark.parametrize("clean", [0.0, 1e-4])
def test_unscaled_modes_equal_scaled_fit(monkeypatch, clean):
    """The returned Kripfganz form (original units) reproduces the internal standardized fit exactly,
    up to the dropped tiny coefficients (each moves f by at most CLEAN * std(y) per feature std)."""
    import mmps.fit.regress as regress

    monkeypatch.setattr(regress, "CLEAN", clean)
    rng = np.random.default_rng(5)
    Z = rng.uniform(-1, 1, size=(400, 3)) * SCALE + np.array([3.0, -200.0, 0.5])
    y = np.sin(Z[:, 0]) + 1e-3 * Z[:, 1] + 50 * np.abs(Z[:, 2] - 0.5)
    reg = MmpsRegressor(3, 2, n_restarts=3, random_state=1).fit(Z, y)
    mu, sigma = Z.mean(axis=0), Z.std(axis=0)
    ym, yc = y.mean(), y.std()
    X = np.hstack([(Z - mu) / sigma, np.ones((len(Z), 1))])
    P, M = reg._split(reg.theta_scaled_, 4)
    internal = yc * ((X @ P.T).max(axis=1) - (X @ M.T).max(axis=1)) + ym
    if clean == 0.0:
        np.testing.assert_allclose(reg.predict(Z), internal, rtol=1e-9, atol=1e-9 * np.abs(internal).max())
    else:
        S = np.abs((Z - mu) / sigma).max(axis=0)
        assert np.abs(reg.predict(Z) - internal).max() <= 2 * clean * yc * S.sum() + 1e-9 * np.abs(internal).max()
    assert reg.rmse_ < y.std()


def test_deterministic_for_a_seed():
    rng = np.random.default_rng(0)
    Z = rng.uniform(-1, 1, size=(300, 2))
    y = np.tanh(3 * Z[:, 0]) * Z[:, 1]
    a = MmpsRegressor(2, 2, n_restarts=4, random_state=7).fit(Z, y).kripfganz_
    b = MmpsRegressor(2, 2, n_restarts=4, random_state=7).fit(Z, y).kripfganz_
    np.testing.assert_array_equal(a.plus.A, b.plus.A)
    np.testing.assert_array_equal(a.minus.b, b.minus.b)


def test_more_modes_fit_better():
    rng = np.random.default_rng(3)
    Z = rng.uniform(-2, 2, size=(800, 2))
    y = np.sin(Z[:, 0]) + 0.3 * Z[:, 1] ** 2
    errs = [MmpsRegressor(k, k, n_restarts=5, random_state=0).fit(Z, y).rmse_ for k in (1, 2, 4)]
    assert errs[0] > errs[1] > errs[2]


def test_increment_fit_adds_state_exactly():
    rng = np.random.default_rng(4)
    space = Space.of(["x", "u"])
    Z = rng.uniform(-1, 1, size=(600, 2))
    Xn = (Z[:, 0] + np.maximum(0.1 * Z[:, 1], -0.2 * Z[:, 0]))[:, None]
    model = fit_model(Z, Xn, space, ["x"], {"x": (2, 1)}, n_restarts=5)
    e = model_errors(model, Z, Xn, ["x"], np.array([2.0]))
    assert e.max_abs[0] < 1e-6
    k = model["x"]
    np.testing.assert_allclose(add_identity(k, 1).evaluate(Z), k.evaluate(Z) + Z[:, 1])


@pytest.mark.parametrize("kwargs", [{"n_plus": 0}, {"n_minus": 1.5}, {"n_restarts": -1}])
def test_bad_settings_are_clear_errors(kwargs):
    with pytest.raises(MmpsError, match="parameter of MmpsRegressor must be"):
        MmpsRegressor(**kwargs).fit(np.zeros((5, 1)), np.zeros(5))


def test_shape_and_unfitted_errors():
    with pytest.raises(MmpsError, match="shape"):
        MmpsRegressor().fit(np.zeros((5, 2)), np.zeros(4))
    with pytest.raises(MmpsError, match="not fitted"):
        MmpsRegressor().predict(np.zeros((1, 2)))
