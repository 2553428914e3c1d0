"""The equilibrated model (mmps.encode.scaling.Equilibrated): exact power-of-two scaling, the same
problem, coefficient ranges the scaling report accepts, and the same closed-loop optima."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mmps.encode.model import LinearModel
from mmps.encode.scaling import COEF_RATIO_WARN, Equilibrated, scaling_report
from mmps.mpc import closed_loop
from mmps.mpc.factory import make_controller, make_plant
from mmps.solvers.modebb import one_hot_groups
from mmps.spec import load

ROOT = Path(__file__).resolve().parents[1]


def random_model(seed: int) -> LinearModel:
    """Rows of coefficients spanning 1e-8..1e6, some binaries in a one-hot row, finite bounds."""
    rng = np.random.default_rng(seed)
    m = LinearModel(name="random")
    n = int(rng.integers(3, 9))
    for j in range(n):
        w = 10.0 ** rng.uniform(-3, 4)
        m.add_var(f"x{j}", -w, w, cost=float(rng.normal()))
    d = [m.add_var(f"d{i}", 0, 1, integer=True) for i in range(2)]
    m.add_row("one", {d[0]: 1.0, d[1]: 1.0}, 1.0, 1.0)
    for i in range(int(rng.integers(2, 7))):
        cols = rng.choice(n, size=int(rng.integers(1, n + 1)), replace=False)
        coefs = {int(j): float(rng.choice([-1, 1]) * 10.0 ** rng.uniform(-8, 6)) for j in cols}
        coefs[d[i % 2]] = float(10.0 ** rng.uniform(-2, 3))
        lo = float(rng.normal() * 10)
        m.add_row(f"r{i}", coefs, lo, lo + float(rng.uniform(0, 100)))
    return m.freeze()


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 10**6))
def test_the_scaled_rows_of_any_point_are_the_rows_scaled_exactly(seed):
    m = random_model(seed)
    e = Equilibrated(m)
    s = e.model
    rng = np.random.default_rng(seed + 1)
    x = rng.uniform(m.lb, m.ub)
    x[m.integer] = np.round(x[m.integer])
    xs = x / e.col
    assert np.array_equal(e.unscale(xs), x)  # powers of two: no rounding anywhere
    assert np.array_equal(s.matrix() @ xs, e.row * (m.matrix() @ x))
    assert np.array_equal(s.row_lo, e.row * m.row_lo) and np.array_equal(s.row_hi, e.row * m.row_hi)
    assert np.array_equal(s.lb * e.col, m.lb) and np.array_equal(s.ub * e.col, m.ub)
    assert s.objective(xs) == pytest.approx(m.objective(x), rel=1e-12, abs=1e-12)
    assert np.all(e.col[m.integer] == 1.0) and np.array_equal(s.is_int, m.is_int)
    assert [g.tolist() for g in one_hot_groups(s)] == [g.tolist() for g in one_hot_groups(m)]
    assert np.all(np.log2(e.col) == np.round(np.log2(e.col))) and np.all(np.log2(e.row) == np.round(np.log2(e.row)))
    assert np.all(e.row >= 1.0)  # rows never scaled down: the solver's row tolerance holds in model units


def test_refresh_follows_the_source_values_in_place():
    m = random_model(3)
    e = Equilibrated(m)
    m.lb[0], m.row_hi[1] = -0.5, 7.0
    m.data[-1] *= 3.0
    s = e.refresh()
    assert s is e.model
    assert s.lb[0] * e.col[0] == -0.5 and s.row_hi[1] == 7.0 * e.row[1]
    last_row = int(np.searchsorted(m.indptr, m.data.size - 1, side="right") - 1)
    assert s.data[-1] == m.data[-1] * e.row[last_row] * e.col[m.indices[-1]]


def test_the_vehicle_milp_no_longer_warns_about_its_coefficient_range():
    from mmps.bench.runner import problem_and_system

    problem, _ = problem_and_system(str(ROOT / "specs" / "vehicle.yaml"))
    ctrl = make_controller(problem, "T-BMP", 5)
    raw = scaling_report(ctrl.model)["coefficients"]["ratio"]
    solved = scaling_report(ctrl.scaler.refresh())["coefficients"]["ratio"]
    assert raw > COEF_RATIO_WARN > solved


def test_scaled_and_unscaled_controllers_reach_the_same_optima():
    problem = load(ROOT / "examples" / "bemporad_morari.yaml")
    ref = problem.mpc.reference
    loop = closed_loop(problem, make_controller(problem, "MMPS-box", 4, scale=False), make_plant(problem), ref, 10)
    scaled = make_controller(problem, "MMPS-box", 4)
    assert scaled.scaler is not None
    for r in loop.records:
        res = scaled.step(r.k, r.x.copy(), ref.window(r.k, 4))
        assert res.status == "optimal"
        assert res.objective == pytest.approx(r.result.objective, rel=1e-7, abs=1e-9)
        assert scaled.model.violation(scaled.last_vector) < 1e-6
