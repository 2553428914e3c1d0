"""Back ends: one status vocabulary, capabilities checked first, options, export that others read."""

from __future__ import annotations

import numpy as np
import pytest

from mmps.encode.model import INF, LinearModel
from mmps.encode.mpc import build_mpc
from mmps.encode.synthetic import random_ellipsoids, random_mmps_constraint, random_model, variables
from mmps.errors import SolverError
from mmps.expr import Space
from mmps.solvers import SolveOptions, backend, highs, scip, solve
from mmps.solvers.export import export_model


def _knapsack(infeasible: bool = False) -> LinearModel:
    """max 5a + 4b + 3c  s.t. 2a + 3b + c <= 5, 4a + b + 2c <= 11, 3a + 4b + 2c <= 8, binaries: a = b = 1, 9."""
    m = LinearModel(name="knap")
    a, b, c = (m.add_var(n, 0, 1, integer=True, cost=-w) for n, w in (("a", 5), ("b", 4), ("c", 3)))
    m.add_row("r1", {a: 2, b: 3, c: 1}, -INF, 5)
    m.add_row("r2", {a: 4, b: 1, c: 2}, -INF, 11)
    m.add_row("r3", {a: 3, b: 4, c: 2}, -INF, 8)
    if infeasible:
        m.add_row("r4", {a: 1, b: 1, c: 1}, 3.5, INF)
    return m


@pytest.mark.parametrize("name", ["highs", "scip"])
def test_statuses_optimal_and_infeasible(name):
    sol = solve(_knapsack(), name)
    assert sol.status == "optimal" and sol.has_solution
    assert sol.objective == pytest.approx(-9.0)
    np.testing.assert_allclose(sol.x, [1, 1, 0], atol=1e-9)
    bad = solve(_knapsack(infeasible=True), name)
    assert bad.status == "infeasible" and bad.x is None and not bad.has_solution


def _hard_model():
    rng = np.random.default_rng(0)
    S, I = variables(3, 3)
    sp = Space.of([v.name for v in S + I])
    return build_mpc(S, I, random_model(sp, 3, (4, 4), rng), [], 10, x0=[1, -1, 0.5],
                     xref=rng.uniform(-3, 3, (10, 3))).model


@pytest.mark.parametrize("name", ["highs", "scip"])
def test_time_limit_statuses(name):
    sol = solve(_hard_model(), name, SolveOptions(time_limit=0.05))
    assert sol.status in ("time_limit_feasible", "time_limit_infeasible")
    assert (sol.x is not None) == (sol.status == "time_limit_feasible")


def test_quadratic_model_to_highs_is_refused_naming_the_fix():
    rng = np.random.default_rng(0)
    S, I = variables(2, 1)
    sp = Space.of([v.name for v in S + I])
    mpc = build_mpc(S, I, random_model(sp, 2, (2, 2), rng), [random_ellipsoids(sp, 2, rng)], 2, target="miqcp")
    with pytest.raises(SolverError, match="quadratic rows, which the 'highs' back end cannot solve; use --solver scip"):
        solve(mpc.model, "highs")
    assert scip.solve(mpc.model).status in ("optimal", "infeasible")


def test_unknown_solver_and_bad_options():
    with pytest.raises(SolverError, match=r"unknown solver 'cplex'; expected one of \['highs', 'scip', 'gurobi', "):
        backend("cplex")
    with pytest.raises(SolverError, match="time limit must be positive"):
        SolveOptions(time_limit=0)
    with pytest.raises(SolverError, match="mip gap"):
        SolveOptions(mip_gap=2)
    with pytest.raises(SolverError, match="threads"):
        SolveOptions(threads=0)


def test_options_pass_through_to_highs():
    h = highs.new_highs(SolveOptions(time_limit=3.0, mip_gap=0.02, threads=1))
    assert h.getOptionValue("time_limit")[1] == 3.0
    assert h.getOptionValue("mip_rel_gap")[1] == 0.02
    assert h.getOptionValue("output_flag")[1] is False


def _mpc_model(seed=3):
    rng = np.random.default_rng(seed)
    S, I = variables(2, 1)
    sp = Space.of([v.name for v in S + I])
    return build_mpc(S, I, random_model(sp, 2, (2, 2), rng), [random_mmps_constraint(sp, (2, 2), rng)], 3,
                     theta_u=[0.1], x0=[1.0, -1.0], xref=rng.uniform(-2, 2, (3, 2))).model


@pytest.mark.parametrize("suffix", [".mps", ".lp"])
def test_exported_model_read_back_gives_the_same_optimum(tmp_path, suffix):
    import pyscipopt

    model = _mpc_model()
    ref = highs.solve(model)
    path = export_model(model, tmp_path / f"m{suffix}")
    h = highs.new_highs()
    h.readModel(str(path))
    h.run()
    assert h.getInfo().objective_function_value == pytest.approx(ref.objective, abs=1e-7)
    s = pyscipopt.Model()
    s.hideOutput()
    s.readProblem(str(path))
    s.optimize()
    assert s.getStatus() == "optimal"
    assert s.getObjVal() == pytest.approx(ref.objective, abs=1e-6)


def test_quadratic_model_exports_through_scip(tmp_path):
    import pyscipopt

    rng = np.random.default_rng(1)
    S, I = variables(2, 1)
    sp = Space.of([v.name for v in S + I])
    model = build_mpc(S, I, random_model(sp, 2, (1, 1), rng, spread=0.1), [random_ellipsoids(sp, 2, rng)], 2,
                      target="miqcp", x0=[1.0, 0.0], xref=np.ones((2, 2))).model
    ref = scip.solve(model)
    path = export_model(model, tmp_path / "q.lp")
    s = pyscipopt.Model()
    s.hideOutput()
    s.readProblem(str(path))
    s.optimize()
    assert s.getObjVal() == pytest.approx(ref.objective, abs=1e-6)
    with pytest.raises(SolverError, match="must end in .mps or .lp"):
        export_model(model, tmp_path / "q.txt")


def test_mip_start_is_accepted_by_both_back_ends():
    model = _knapsack()
    for mod in (highs, scip):
        sol = mod.solve(model, start=(np.array([0, 1, 2], np.int32), np.array([1.0, 0.0, 1.0])))
        assert sol.status == "optimal" and sol.objective == pytest.approx(-9.0)


def test_highs_thread_counts_can_change_within_a_process():
    """HiGHS fixes its global thread pool at the first run; a later different count must still solve."""
    for threads in (None, 1, 1, 2, None, 1):
        assert highs.solve(_knapsack(), SolveOptions(threads=threads)).status == "optimal"


def test_pyomo_export_solves_to_the_same_optimum():
    pyo = pytest.importorskip("pyomo.environ")
    from mmps.solvers.pyomo_export import to_pyomo

    model = _mpc_model()
    ref = highs.solve(model)
    pm = to_pyomo(model)
    assert len(pm.v) == model.num_cols and len(pm.rows) == model.num_rows
    solver = pyo.SolverFactory("appsi_highs")
    if not solver.available(exception_flag=False):
        pytest.skip("Pyomo's HiGHS interface is not available")
    solver.solve(pm)
    assert pyo.value(pm.obj) == pytest.approx(ref.objective, abs=1e-6)
