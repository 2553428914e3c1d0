"""The compiled interval arithmetic (mmps.encode.boxjit) against numpy's: the same summation, so the
same floats, bit for bit; and the tightener's bookkeeping around it (re-linking the encodings'
M after set_step_box, the statistics)."""

import numpy as np
import pytest
from test_tighten_exact import _mpc, _reference_boxes  # the step-by-step references

from mmps.encode import boxjit
from mmps.encode.tighten import MpcTightener, Propagator, function_range
from mmps.expr.affine import box_range
from mmps.mpc.synthetic import synthetic_problem


def test_pairwise_sum_is_numpys_sum():
    rng = np.random.default_rng(0)
    for n in [*range(0, 40), 127, 128, 129, 255, 256, 257, 1000, 4099]:
        for _ in range(5):
            t = rng.standard_normal(n) * 10.0 ** rng.uniform(-6, 6, n)
            assert 0.0 + boxjit._pairwise(t, 0, n) == t.sum()


@pytest.mark.parametrize("n", [1, 3, 6, 7, 8, 9, 16, 21, 40])
def test_row_ranges_are_box_range_bit_for_bit(n):
    """Random rows with zeros (left out below 8 variables, kept above), boxes with infinite sides."""
    rng = np.random.default_rng(n)
    R, width = 30, n + 3
    A = rng.standard_normal((R, n)) * 10.0 ** rng.uniform(-3, 3, (R, n))
    A[rng.random((R, n)) < 0.4] = 0.0
    b = rng.standard_normal(R)
    idx = rng.permutation(width)[:n]  # the rows' variables in a scattered order
    table = boxjit.row_table([(A, b, idx)])
    for _ in range(20):
        lo = rng.uniform(-5, 0, width)
        hi = lo + rng.uniform(0, 5, width)
        lo[rng.random(width) < 0.1] = -np.inf
        hi[rng.random(width) < 0.1] = np.inf
        lb, ub = np.empty(R), np.empty(R)
        boxjit.row_ranges(*table, lo, hi, lb, ub)
        ref_lb, ref_ub = box_range(A, b, lo[idx], hi[idx])
        assert np.array_equal(lb, ref_lb, equal_nan=True) and np.array_equal(ub, ref_ub, equal_nan=True)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_one_box_ranges_are_function_range_bit_for_bit(seed):
    p = synthetic_problem(modes=(3, 2), constraint_modes=(2, 2), seed=seed)
    fs = [p.hybrid_models["SYN"].outputs[s] for s in p.state_names]
    n = p.space.n
    index = [np.arange(n)] * len(fs)
    prop = Propagator(fs, index, n)
    rng = np.random.default_rng(seed)
    for _ in range(20):
        lo = rng.uniform(-3, 0, n)
        hi = lo + rng.uniform(0, 3, n)
        lb, ub = prop.ranges(lo, hi)
        ref = np.array([function_range(f, lo[i], hi[i]) for f, i in zip(fs, index, strict=True)])
        assert np.array_equal(lb, ref[:, 0]) and np.array_equal(ub, ref[:, 1])


@pytest.mark.parametrize("offset", [False, True])
def test_propagated_boxes_are_the_step_by_step_reference_bit_for_bit(offset):
    """Including states that leave the declared box (the later steps then take it) and offsets."""
    p, mpc = _mpc((2, 2), (2, 2), "onehot", 7, Np=6)
    t = MpcTightener(mpc)
    nx, Np = mpc.nx, mpc.horizon
    rng = np.random.default_rng(1)
    broken = 0
    for trial in range(10):
        x0 = rng.uniform(p.lo[:nx], p.hi[:nx])
        x_lo = np.broadcast_to(t.x_lo, (Np + 1, nx)).copy()
        x_hi = np.broadcast_to(t.x_hi, (Np + 1, nx)).copy()
        d = rng.uniform(-0.1, 0.1, (Np, nx)) if offset else None
        if trial % 3 == 2:  # a box at step 4 beyond the reachable one: that step and the later ones break
            x_lo[4] = x_hi[4] = t.propagator.boxes(x0, t.u_lo, t.u_hi, x_lo, x_hi, Np, d)[1][4] + 1.0
        Xlo, Xhi = t.propagator.boxes(x0, t.u_lo, t.u_hi, x_lo, x_hi, Np, d)
        Rlo, Rhi = _reference_boxes(t, x0, x_lo, x_hi, d)
        broken += t.propagator.broken <= Np
        assert np.array_equal(Xlo, Rlo) and np.array_equal(Xhi, Rhi)
    assert broken > 0  # the declared-box branch ran


def test_encodings_are_linked_again_after_set_step_box():
    """set_step_box gives the step's encodings M arrays of their own; the next update points them at the
    tightened values again (what m_sources and big_m_values report)."""
    p, mpc = _mpc((2, 2), (2, 2), "onehot", 2)
    t = MpcTightener(mpc)
    x0 = 0.5 * (p.lo[: mpc.nx] + p.hi[: mpc.nx])
    mpc.set_initial_state(x0)
    t.update(x0)
    before = mpc.big_m_values().copy()
    n = mpc.nx + mpc.nu
    mpc.set_step_box(0, p.lo[:n], p.hi[:n])  # the declared box: larger M
    assert np.sum(mpc.big_m_values()) > np.sum(before)
    t.update(x0)
    assert np.array_equal(mpc.big_m_values(), before)
    for g in t.groups:
        assert all(any(np.shares_memory(e.M, st.M) for st in t.stacks) for e in g.maxes)


def test_statistics_are_numpys():
    p, mpc = _mpc((3, 1), (3, 2), "onehot", 4)
    t = MpcTightener(mpc)
    rng = np.random.default_rng(2)
    for _ in range(4):
        x0 = rng.uniform(p.lo[: mpc.nx], p.hi[: mpc.nx])
        mpc.set_initial_state(x0)
        stats = t.update(x0)
        width = (t.X_hi[1:] - t.X_lo[1:]) / np.where(t.x_hi > t.x_lo, t.x_hi - t.x_lo, 1.0)
        assert stats["box_share"] == float(np.clip(width, 0, 1).mean())
        assert stats["m_ratio"] == sum(float(st.M.sum()) for st in t.stacks) / t.declared_m
        assert np.array_equal(t.arrays.lb[mpc.x_cols[1:]], np.maximum(t.X_lo[1:], t.x_lo))
        assert np.array_equal(t.arrays.ub[mpc.x_cols[1:]], np.minimum(t.X_hi[1:], t.x_hi))
