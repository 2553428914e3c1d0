"""The big-M encodings reproduce the MMPS value exactly and cut off no feasible point."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import output_range
from hypothesis import given, settings
from hypothesis import strategies as st

from mmps.encode.bigm import encode_max
from mmps.encode.difference import encode_dynamics, encode_mmps_constraint
from mmps.encode.model import LinearModel
from mmps.errors import EncodeError
from mmps.expr import Kripfganz, ModeSet, Space
from mmps.solvers import highs


def _random_modes(rng, space, p):
    return ModeSet(space, rng.normal(0, 2, (p, space.n)), rng.normal(0, 1, p))


def _fixed_z(model, z, names):
    return [model.add_var(f"z[{n}]", v, v) for n, v in zip(names, z, strict=True)]




@pytest.mark.parametrize("seed", range(12))
def test_max_with_fixed_inputs_has_the_mmps_value_as_only_output(seed):
    rng = np.random.default_rng(seed)
    space = Space.of(["a", "b", "c"])
    lo, hi = -rng.uniform(0.5, 3, 3), rng.uniform(0.5, 3, 3)
    f = Kripfganz(_random_modes(rng, space, rng.integers(1, 5)), _random_modes(rng, space, rng.integers(1, 5)))
    z = rng.uniform(lo, hi)
    m = LinearModel()
    zc = _fixed_z(m, z, space.names)
    x = m.add_var("x", -1e3, 1e3)
    encode_dynamics(m, f, zc, lo, hi, x, "f")
    value = float(f.evaluate(z[None])[0])
    xmin, xmax = output_range(m, x)
    assert xmin == pytest.approx(value, abs=1e-6)
    assert xmax == pytest.approx(value, abs=1e-6)


@pytest.mark.parametrize("seed", range(8))
def test_no_feasible_point_is_cut_off_by_the_m_values(seed):
    """At random points of the box, the true (z, y, d) satisfies every row, for every tie choice."""
    rng = np.random.default_rng(100 + seed)
    space = Space.of(["a", "b"])
    lo, hi = -rng.uniform(0.5, 4, 2), rng.uniform(0.5, 4, 2)
    modes = _random_modes(rng, space, 5)
    m = LinearModel()
    zc = [m.add_var(f"z[{n}]", lo[i], hi[i]) for i, n in enumerate(space.names)]
    enc = encode_max(m, modes, zc, lo, hi, "g")
    # the box corners are the worst case of the interval M
    corners = np.array(np.meshgrid(*zip(lo, hi, strict=True))).reshape(2, -1).T
    for z in np.vstack([rng.uniform(lo, hi, (200, 2)), corners]):
        vals = modes.values(z[None])[0]
        v = np.zeros(m.num_cols)
        v[zc] = z
        v[enc.y] = vals.max()
        v[enc.d[int(np.argmax(vals))]] = 1.0
        assert m.violation(v) <= 1e-9
    # and the M are tight: some box point makes each row active with d_i = 0
    lb, ub = modes.mode_bounds(lo, hi)
    np.testing.assert_allclose(enc.M, ub.max() - lb)


def test_mmps_constraint_feasibility_matches_the_function():
    rng = np.random.default_rng(7)
    space = Space.of(["a", "b"])
    lo, hi = np.array([-2.0, -2.0]), np.array([2.0, 2.0])
    f = Kripfganz(_random_modes(rng, space, 3), _random_modes(rng, space, 2))
    for z in rng.uniform(lo, hi, (10, 2)):
        m = LinearModel()
        zc = _fixed_z(m, z, space.names)
        encode_mmps_constraint(m, f, zc, lo, hi, -0.5, 0.5, "g")
        inside = -0.5 <= f.evaluate(z[None])[0] <= 0.5
        assert (highs.solve(m).status == "optimal") == inside


def test_unbounded_variable_is_an_error_naming_it_and_the_fix():
    space = Space.of(["a", "b"])
    modes = ModeSet(space, np.array([[1.0, 0.0], [0.0, 1.0]]), np.zeros(2))
    m = LinearModel()
    with pytest.raises(EncodeError, match=r"\['b'\].*infinite bound.*bounds: \[lo, hi\]"):
        encode_max(m, modes, [0, 1], [-1, -1], [1, np.inf], "g")
    # a variable that no mode uses may be unbounded
    modes0 = ModeSet(space, np.array([[1.0, 0.0], [2.0, 0.0]]), np.zeros(2))
    enc = encode_max(LinearModel(), modes0, [0, 1], [-1, -np.inf], [1, np.inf], "g")
    assert np.all(np.isfinite(enc.M))


def test_every_m_prints_its_source():
    space = Space.of(["a", "b"])
    modes = ModeSet(space, np.array([[1.0, 0.0], [0.0, -2.0]]), np.array([0.0, 1.0]))
    enc = encode_max(LinearModel(), modes, [0, 1], [-1, 0], [1, 2], "t0.f[x].max+")
    lines = enc.m_sources()
    # phi_0 in [-1, 1], phi_1 in [-3, 1]: ub(max) = 1, M = (2, 4)
    assert lines[0] == ("t0.f[x].max+[0]: M = 2 = ub(max_k phi_k) 1 (mode 0) - lb(phi_0) -1, interval bounds over "
                        "the box {a in [-1, 1], b in [0, 2]}")
    assert lines[1].startswith("t0.f[x].max+[1]: M = 4 = ")


def test_update_box_recomputes_m_and_keeps_the_value_exact():
    rng = np.random.default_rng(3)
    space = Space.of(["a", "b"])
    modes = _random_modes(rng, space, 4)
    z = np.array([0.3, -0.2])
    m = LinearModel()
    zc = _fixed_z(m, z, space.names)
    enc = encode_max(m, modes, zc, [-5, -5], [5, 5], "g")
    big = enc.M.copy()
    from mmps.encode.model import apply_update

    apply_update(m, enc.update_box(m, [0, -0.5], [0.5, 0]))
    assert np.all(big > enc.M)
    lo_, hi_ = output_range(m, enc.y)
    assert lo_ == pytest.approx(modes.max(z[None])[0], abs=1e-7)
    assert hi_ == pytest.approx(modes.max(z[None])[0], abs=1e-7)


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(1, 5), st.integers(1, 5))
def test_fixed_input_law_holds_for_random_functions(seed, p, q):
    """Property form of the first test: any Kripfganz function, any point of any box."""
    rng = np.random.default_rng(seed)
    space = Space.of(["a", "b"])
    lo = -rng.uniform(0.1, 10, 2)
    hi = lo + rng.uniform(0.1, 20, 2)
    f = Kripfganz(_random_modes(rng, space, p), _random_modes(rng, space, q))
    z = rng.uniform(lo, hi)
    m = LinearModel()
    x = m.add_var("x", -1e4, 1e4)
    encode_dynamics(m, f, _fixed_z(m, z, space.names), lo, hi, x, "f")
    value = float(f.evaluate(z[None])[0])
    assert output_range(m, x) == pytest.approx([value, value], abs=1e-6 * (1 + abs(value)))


def test_ties_and_kinks_keep_the_value_unique():
    """Duplicate modes and a point on a kink (two modes equal there) still give exactly one output."""
    space = Space.of(["a"])
    plus = ModeSet(space, [[1.0], [1.0], [-1.0]], [0.0, 0.0, 0.0])  # |a| with a duplicated mode
    minus = ModeSet(space, [[0.0]], [0.0])
    for z in (0.0, 1e-9, -2.0, 3.0):
        m = LinearModel()
        x = m.add_var("x", -10, 10)
        encode_dynamics(m, Kripfganz(plus, minus), _fixed_z(m, [z], ["a"]), [-3], [3], x, "f")
        assert output_range(m, x) == pytest.approx([abs(z), abs(z)], abs=1e-7)
