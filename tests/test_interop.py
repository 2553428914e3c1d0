"""Interop: scipy.optimize.milp on the model's matrix, LP export with readable names, Pyomo export."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import ROOT
from scipy.optimize import Bounds, LinearConstraint, milp

from mmps.encode.compile import compile_mpc
from mmps.solvers import solve, to_pyomo
from mmps.solvers.export import export_model
from mmps.spec import load


@pytest.fixture(scope="module")
def mpc():
    return compile_mpc(load(ROOT / "examples" / "scalar.yaml"), controller="exact-diamond")[0]


@pytest.mark.parametrize("x0", [2.5, -4.0, 0.3])
def test_scipy_milp_on_the_matrix_gets_the_highs_optimum(mpc, x0):
    mpc.set_initial_state([x0])
    model = mpc.model
    a, A = model.arrays(), model.matrix()
    integrality = np.zeros(model.num_cols)
    integrality[a["integer"]] = 1
    res = milp(a["cost"], constraints=LinearConstraint(A, a["row_lo"], a["row_hi"]), bounds=Bounds(a["lb"], a["ub"]),
               integrality=integrality)
    ours = solve(model, "highs")
    assert res.status == 0 and ours.status == "optimal"
    assert res.fun + model.offset == pytest.approx(ours.objective, abs=1e-6)


def test_lp_export_keeps_readable_names_and_the_optimum(mpc, tmp_path):
    import highspy

    mpc.set_initial_state([2.5])
    path = export_model(mpc.model, tmp_path / "m.lp")
    text = path.read_text()
    assert "t1.x(x)" in text and "t0.f(x).maxp(1).d" in text and " c0 " not in text
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.readModel(str(path))
    h.run()
    assert h.getInfo().objective_function_value == pytest.approx(solve(mpc.model, "highs").objective, abs=1e-6)


def test_pyomo_export_has_the_model_structure(mpc):
    m = to_pyomo(mpc.model)
    assert len(m.v) == mpc.model.num_cols and len(m.rows) == mpc.model.num_rows
    assert m.col_names == mpc.model.col_names


def test_pyomo_export_skips_rows_without_bounds(mpc):
    import copy

    m2 = copy.deepcopy(mpc.model)
    m2.row_lo[0], m2.row_hi[0] = -np.inf, np.inf
    p = to_pyomo(m2)
    assert 0 not in p.rows and len(p.rows) == m2.num_rows - 1
