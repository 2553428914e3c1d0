"""Constraint approximations on synthetic regions with known answers."""

import numpy as np
import pytest

from mmps.expr import Space
from mmps.fit.constraints import (
    RegionData,
    accepts,
    box_sampler,
    fit_ellipsoid_constraint,
    fit_mmps_constraint,
    rates,
    threshold,
)
from mmps.fit.sampling import BoxScaler, boundary_points, feasible, kmeans

LO, HI = np.array([-1.0, -100.0]), np.array([1.0, 100.0])
SPACE = Space.of(["a", "b"])


def g_square(Z):  # feasible region: a square, exactly MMPS with 4 + 1 modes
    return np.maximum(np.abs(Z[:, 0]), np.abs(Z[:, 1] / 100)) / 0.6


def g_disc(Z):  # feasible region: an ellipse in original units (a disc in the unit box)
    return np.sqrt(Z[:, 0] ** 2 + (Z[:, 1] / 100) ** 2) / 0.7


def _data(G, seed):
    rng = np.random.default_rng(seed)
    return [RegionData.draw(G, box_sampler(LO, HI), LO, HI, 1500, rng) for _ in range(3)]


def test_boundary_points_lie_on_the_boundary():
    rng = np.random.default_rng(0)
    A = rng.uniform(-0.3, 0.3, size=(50, 2)) * [1, 100]
    B = rng.uniform(0.9, 1.0, size=(50, 2)) * [1, 100]
    P = boundary_points(g_disc, A, B, iters=40)
    np.testing.assert_allclose(g_disc(P), 1.0, atol=1e-9)


def test_threshold_meets_budget():
    rng = np.random.default_rng(1)
    score = rng.uniform(size=1000)
    truth = score + 0.1 * rng.normal(size=1000) < 0.5
    tau = threshold(score, truth, 0.05)
    acc = score <= tau
    assert (~truth[acc]).mean() <= 0.05
    assert (~truth[score <= tau + 0.05]).mean() > 0.05  # and it is the largest such threshold (roughly)


@pytest.mark.parametrize("boundary", [False, True])
def test_mmps_constraint_on_polytope_region(boundary):
    data, calib, test = _data(g_square, 0)
    c = fit_mmps_constraint("X", g_square, SPACE, LO, HI, data, calib, (4, 1), boundary=boundary, ff_target=0.04)
    assert c.modes == (4, 1)
    r = rates(accepts(c, test.box), feasible(g_square, test.box))
    assert r["coverage"] > 0.9
    assert r["false_feasible"] < 0.07
    assert c.lo <= c.function.bounds(LO, HI)[0]  # the lower bound never cuts


@pytest.mark.parametrize("boundary", [False, True])
def test_ellipsoid_constraint_on_elliptic_region(boundary):
    data, calib, test = _data(g_disc, 2)
    c = fit_ellipsoid_constraint("E", g_disc, SPACE, LO, HI, data, calib, 1, boundary=boundary, ff_target=0.04)
    assert c.union.count == 1
    r = rates(accepts(c, test.box), feasible(g_disc, test.box))
    assert r["coverage"] > 0.9 and r["false_feasible"] < 0.07
    # calibration: the budget holds on the calibration points by construction
    assert rates(accepts(c, calib.box), feasible(g_disc, calib.box))["false_feasible"] <= 0.04 + 1e-12


def test_rates_definitions():
    acc = np.array([True, True, False, False, True])
    truth = np.array([True, False, True, False, True])
    r = rates(acc, truth)
    assert r["coverage"] == pytest.approx(2 / 3)
    assert r["false_feasible"] == pytest.approx(1 / 3)


def test_scaler_and_kmeans():
    sc = BoxScaler(LO, HI)
    Z = np.array([[0.5, -20.0]])
    np.testing.assert_allclose(sc.from_unit(sc.to_unit(Z)), Z)
    rng = np.random.default_rng(0)
    S = np.vstack([rng.normal(size=(50, 2)) * 0.1 + c for c in ([0, 0], [3, 3])])
    labels = kmeans(S, 2, rng)
    assert len(set(labels[:50])) == 1 and len(set(labels[50:])) == 1 and labels[0] != labels[-1]
