"""HiGHS and SCIP agree on MILP optima, including big-M models where the 1e-6 integrality tolerance lied.

The independent check is :func:`fixed_integer_lp`: round the returned integers, fix them, solve the LP.
Its optimum is what that integer assignment really costs, so a claimed optimum below it (beyond the gap)
used fractional binaries inside the tolerance. ``benchmarks/solver_agreement.py`` has the measurements.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mmps.encode import scaling
from mmps.encode.compile import compile_mpc
from mmps.encode.scaling import BIG_M_WARN, TIGHT_INTEGRALITY, binary_coefficients, scaling_report
from mmps.errors import SolverError
from mmps.mpc.synthetic import synthetic_problem
from mmps.solvers import SolveOptions, solve
from mmps.solvers import highs as highs_backend
from mmps.solvers import scip as scip_backend
from mmps.solvers.highs import fixed_integer_lp, integrality_violation
from mmps.spec import load

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "bemporad_morari.yaml"
#: the example's optimum at its own initial state, horizon 3 (SCIP's default answer was 0.566120)
BM_OPTIMUM = 0.581306


@pytest.fixture(scope="module")
def bm():
    return load(EXAMPLE)


def _bm_mpc(problem, Np=None, x0=None):
    mpc, _ = compile_mpc(problem, controller="MMPS-box", horizon=Np, x0=x0)
    return mpc


def _tol(value: float) -> float:
    return 2e-4 * abs(value) + 1e-5  # above HiGHS's default gaps (1e-4 relative, 1e-6 absolute)


def _check_agree_and_exact(model, time_limit=30.0):
    """Both back ends claim optimality, agree, and each claim is what its own integer assignment costs."""
    sols = {s: solve(model, s, SolveOptions(time_limit=time_limit, threads=1)) for s in ("highs", "scip")}
    for s, sol in sols.items():
        assert sol.status == "optimal", s
        exact = fixed_integer_lp(model, sol.x)
        assert exact.status == "optimal"
        assert sol.objective == pytest.approx(exact.objective, abs=_tol(exact.objective)), s
        assert model.violation(sol.x) <= 1e-6
    h, s = sols["highs"].objective, sols["scip"].objective
    assert h == pytest.approx(s, abs=_tol(s))
    return sols


def test_bemporad_morari_highs_and_scip_agree_on_the_true_optimum(bm):
    mpc = _bm_mpc(bm)
    sols = _check_agree_and_exact(mpc.model)
    assert sols["highs"].objective == pytest.approx(BM_OPTIMUM, abs=1e-6)
    # the same optimum at much tighter tolerances, from either solver (an independent computation)
    tight_h = solve(mpc.model, "highs", SolveOptions(highs_options={"mip_feasibility_tolerance": 1e-9,
                                                                   "presolve": "off"}))
    tight_s = solve(mpc.model, "scip", SolveOptions(scip_options={"numerics/feastol": 1e-9}))
    assert tight_h.objective == pytest.approx(BM_OPTIMUM, abs=1e-6)
    assert tight_s.objective == pytest.approx(BM_OPTIMUM, abs=1e-6)


def test_the_old_answer_is_not_attainable_by_integral_binaries(bm):
    """SCIP at its default tolerance returns binaries ~1e-6 off 0/1; rounded, that point costs more than
    the optimum, so its claimed 0.566 was below every integral point (whatever SCIP returns, the rounded
    point of any solver can never beat the optimum)."""
    mpc = _bm_mpc(bm)
    sol = solve(mpc.model, "scip", SolveOptions(scip_options={"numerics/feastol": 1e-6}))
    exact = fixed_integer_lp(mpc.model, sol.x)
    assert exact.objective >= BM_OPTIMUM - 1e-6
    if integrality_violation(mpc.model, sol.x) > 1e-9:  # the tolerance was used: the claim is off its point
        assert sol.objective < exact.objective


# initial states of benchmarks/solver_agreement.py (seed 0) where HiGHS's or SCIP's defaults claimed an
# optimum below every integral point: (Np, x0, which defaults were wrong)
DISAGREED = [
    (4, [2.0773931548150557, 0.30320733805284306]),     # HiGHS presolve off, SCIP
    (5, [1.5463717048965346, 0.3208695968041049]),      # HiGHS presolve off, HiGHS enumeration off
    (6, [-5.693941639878879, -7.27627506665113]),       # HiGHS defaults
    (6, [3.1500521029950725, -2.7360755189491552]),     # HiGHS defaults, presolve off, SCIP
]


@pytest.mark.parametrize("Np, x0", DISAGREED)
def test_example_initial_states_where_the_defaults_were_wrong_now_agree(bm, Np, x0):
    _check_agree_and_exact(_bm_mpc(bm, Np, np.array(x0)).model)


@pytest.mark.parametrize("seed", [300, 301])
def test_seeded_random_problems_agree(seed):
    p = synthetic_problem(modes=(2, 2), constraint_modes=(2, 2), seed=seed)
    mpc, _ = compile_mpc(p, controller="SYN", horizon=3)
    mpc.set_reference(p.mpc.reference.window(5, 3))
    assert scaling.integrality_tolerance(mpc.model) is None  # small M: the solvers' defaults are kept
    _check_agree_and_exact(mpc.model)


def test_scaling_report_warns_on_the_example_without_being_given_the_m_values(bm):
    mpc = _bm_mpc(bm)
    M = mpc.big_m_values()
    assert M.max() > BIG_M_WARN
    for rep in (scaling_report(mpc.model), scaling_report(mpc), scaling_report(mpc.model, M)):
        assert rep["big_m"]["max"] == pytest.approx(M.max())
        assert any("largest big-M" in w for w in rep["warnings"])
    assert scaling_report(mpc)["big_m"]["count"] == M.size
    # inferred from the model: exactly the nonzero M values of the encodings (zeros are dropped from rows)
    np.testing.assert_allclose(np.sort(binary_coefficients(mpc.model)), np.sort(M[M != 0]))
    assert scaling.integrality_tolerance(mpc.model) == TIGHT_INTEGRALITY


def test_model_dependent_options_and_overrides(bm):
    mpc = _bm_mpc(bm)
    h = highs_backend.new_highs(SolveOptions())
    highs_backend.apply_model_options(h, mpc.model)
    assert h.getOptionValue("mip_feasibility_tolerance")[1] == pytest.approx(TIGHT_INTEGRALITY)
    user = SolveOptions(highs_options={"mip_feasibility_tolerance": 1e-6, "presolve": "off"})
    h = highs_backend.new_highs(user)
    highs_backend.apply_model_options(h, mpc.model, user)
    assert h.getOptionValue("mip_feasibility_tolerance")[1] == pytest.approx(1e-6)
    assert h.getOptionValue("presolve")[1] == "off"
    s, _ = scip_backend.to_scip(mpc.model)
    assert s.getParam("numerics/feastol") == pytest.approx(TIGHT_INTEGRALITY)
    s, _ = scip_backend.to_scip(mpc.model, SolveOptions(scip_options={"numerics/feastol": 1e-6}))
    assert s.getParam("numerics/feastol") == pytest.approx(1e-6)
    small = synthetic_problem(modes=(2, 2), constraint_modes=(2, 2), seed=300)
    m, _ = compile_mpc(small, controller="SYN", horizon=2)
    h = highs_backend.new_highs(SolveOptions())
    highs_backend.apply_model_options(h, m.model)
    assert h.getOptionValue("mip_feasibility_tolerance")[1] == pytest.approx(1e-6)


def test_bad_solver_options_are_refused_clearly():
    with pytest.raises(SolverError, match="HiGHS refused option presolve_rul=1"):
        highs_backend.new_highs(SolveOptions(highs_options={"presolve_rul": 1}))
    with pytest.raises(SolverError, match="highs_options must map option names"):
        SolveOptions(highs_options=[("presolve", "off")])
    with pytest.raises(SolverError, match="scip_options must map option names"):
        SolveOptions(scip_options={1: 2})
    with pytest.raises(SolverError, match="SCIP refused parameter numerics/feastl"):
        scip_backend.to_scip(_tiny(), SolveOptions(scip_options={"numerics/feastl": 1e-8}))


def _tiny():
    from mmps.encode.model import LinearModel

    m = LinearModel()
    m.add_var("a", 0, 1, integer=True, cost=1.0)
    return m
