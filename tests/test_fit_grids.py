"""Sampling grids R, S, T on a toy system: reproducible, inside the box, true successors."""

import numpy as np

from mmps.fit.grids import grid_r, grid_s, grid_t

LO, HI = np.array([-2.0, -2.0, -1.0]), np.array([2.0, 2.0, 1.0])


def step(X, U):  # a damped nonlinear oscillator, one control step
    x, v = X[:, 0], X[:, 1]
    return np.column_stack([x + 0.1 * v, v + 0.1 * (-np.sin(x) - 0.5 * v + U[:, 0])])


def test_grids_are_reproducible_and_consistent():
    grids = [
        lambda s: grid_r(step, LO, HI, 2, 300, seed=s),
        lambda s: grid_s(step, lambda v: np.column_stack([0 * v, v]), (-1, 1), LO, HI, 2, 300, seed=s),
        lambda s: grid_t(step, LO, HI, 2, 300, seed=s, domain=lambda X: np.abs(X[:, 0]) <= 1.5),
    ]
    for make in grids:
        a, b, c = make(3), make(3), make(4)
        np.testing.assert_array_equal(a.Z, b.Z)
        assert not np.array_equal(a.Z, c.Z)
        assert len(a) == 300
        assert np.all(a.Z >= LO) and np.all(a.Z <= HI)
        np.testing.assert_allclose(a.Xn, step(a.Z[:, :2], a.Z[:, 2:]))
    t = grids[2](0)
    assert np.all(np.abs(t.Z[:, 0]) <= 1.5)
