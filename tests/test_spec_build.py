"""Problems built in Python equal the same problems loaded from YAML (same compiled model); errors carry
key paths; ``to_yaml`` round-trips."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from conftest import ROOT

from mmps.encode.compile import compile_mpc
from mmps.errors import SpecError
from mmps.spec import load, loads
from mmps.spec.build import ProblemBuilder, problem_from_dict

EXAMPLES = ROOT / "examples"


def _scalar(symbolic: bool) -> ProblemBuilder:
    """examples/scalar.yaml, written in Python (sympy expressions or the spec's text)."""
    b = ProblemBuilder("scalar")
    x = b.state("x", -5, 5, description="the state")
    u = b.input("u", -1, 1, description="the input")
    a_low, a_high = b.parameter("a_low", 0.5), b.parameter("a_high", 1.5)
    kink = b.parameter("kink", 2 * a_high - 2 if symbolic else "2*a_high - 2")
    if symbolic:
        b.model({x: sp.Max(a_low * x + u, a_high * x - kink + u) - sp.Max(0, sp.Rational(1, 2) * (x - 3))})
        b.output("x_abs", sp.Abs(x))
        b.hybrid_constraint("diamond", (sp.Abs(x) + 2 * sp.Abs(u)) / 5, lo=0, hi=1)
    else:
        b.model({"x": "max(a_low*x + u, a_high*x - kink + u) - max(0, 0.5*(x - 3))"})
        b.output("x_abs", "abs(x)")
        b.hybrid_constraint("diamond", "(abs(x) + 2*abs(u))/5", lo=0, hi=1)
    b.hybrid_model("PWL", {"x": {"plus": {"A": np.array([[0.5, 1.0], [1.5, 1.0]]), "b": [0.0, -1.0]},
                                 "minus": {"A": [[0.0, 0.0], [0.5, 0.0]], "b": [0.0, -1.5]}}})
    Q = [[0.111, 0.0], [0.0, 1.0]]
    b.hybrid_constraint("ellipses", variables=["x", "u"], ellipsoids=[{"center": [2.0, 0.0], "Q": Q},
                                                                      {"center": [-2.0, 0.0], "Q": Q}])
    b.controller("exact-diamond", model="exact", constraints=["diamond"], target="milp", solver="highs")
    b.controller("PWL-ellipses", model="PWL", constraints=["ellipses"], target="miqcp", solver="scip")
    b.controller("NL-1", model="nonlinear", target="nlp", starts=1)
    b.mpc(horizon=3, weights={"states": {"x": 1.0}, "inputs": {"u": 0.1}}, reference={"csv": "scalar-reference.csv"},
          initial_state={"x": 2.5}, steps=10)
    return b


def _compiled(p, controller):
    mpc, _ = compile_mpc(p, controller=controller)
    return mpc.model.to_text() + "\n".join(mpc.m_sources())


@pytest.mark.parametrize("controller", ["exact-diamond", "PWL-ellipses"])
def test_a_problem_built_from_text_equals_the_yaml_one(controller):
    yaml_p = load(EXAMPLES / "scalar.yaml")
    py_p = _scalar(symbolic=False).build(base=EXAMPLES)
    assert _compiled(py_p, controller) == _compiled(yaml_p, controller)
    assert py_p.controllers == yaml_p.controllers and py_p.parameters == yaml_p.parameters
    assert np.array_equal(py_p.mpc.reference.states, yaml_p.mpc.reference.states)


def test_a_problem_built_from_sympy_has_the_same_functions_and_round_trips():
    p = _scalar(symbolic=True).build(base=EXAMPLES)
    ref = load(EXAMPLES / "scalar.yaml")
    Z = np.random.default_rng(0).uniform(ref.lo, ref.hi, (200, 2))
    f, g = p.hybrid_models["exact"].outputs["x"], ref.hybrid_models["exact"].outputs["x"]
    assert np.allclose(f.evaluate(Z), g.evaluate(Z))
    assert np.allclose(p.hybrid_constraints["diamond"].function.evaluate(Z),
                       ref.hybrid_constraints["diamond"].function.evaluate(Z))
    again = loads(p.to_yaml(), file=EXAMPLES / "from-python.yaml")
    for c in ("exact-diamond", "PWL-ellipses"):
        assert _compiled(again, c) == _compiled(p, c)


def test_to_yaml_of_a_loaded_spec_round_trips():
    p = load(EXAMPLES / "bemporad_morari.yaml")
    again = loads(p.to_yaml(), file=EXAMPLES / "copy.yaml")
    c = next(n for n, s in p.controllers.items() if s.target == "milp")
    assert _compiled(again, c) == _compiled(p, c)


def test_python_errors_name_the_key_path_and_no_line():
    b = _scalar(symbolic=False)
    b.data["mpc"]["weights"]["states"]["x"] = -1.0
    with pytest.raises(SpecError) as exc:
        b.build(base=EXAMPLES)
    assert exc.value.path == "mpc.weights.states.x" and "line" not in str(exc.value)
    b = ProblemBuilder("bad")
    x = b.state("x", -1, 1)
    b.model({x: x * sp.Symbol("y")})
    with pytest.raises(SpecError, match="model.equations.x") as exc:
        b.build()
    assert "'y'" in str(exc.value)
    with pytest.raises(SpecError, match="expected a mapping"):
        problem_from_dict([1, 2])


def test_strings_go_through_the_safe_parser():
    b = ProblemBuilder("hostile")
    b.state("x", -1, 1)
    b.model({"x": "__import__('os').getcwd()"})
    with pytest.raises(SpecError, match="model.equations.x"):
        b.build()


def test_an_unknown_solver_name_is_refused_with_a_suggestion():
    b = ProblemBuilder("s")
    b.state("x", -1, 1)
    b.input("u", -1, 1)
    b.model({"x": "x + u"})
    b.controller("C", model="exact", solver="hihgs")
    with pytest.raises(SpecError, match=r"controllers.C.solver: expected one of highs, scip, gurobi.*'highs'"):
        b.build()
    b.controller("C", model="exact", target="milp", solver="ipopt")
    with pytest.raises(SpecError, match="controllers.C.solver"):
        b.build()


def test_compile_suggests_a_close_controller_name():
    from mmps.errors import EncodeError

    with pytest.raises(EncodeError, match="did you mean 'exact-diamond'"):
        compile_mpc(load(EXAMPLES / "scalar.yaml"), controller="exact-diamon")


def test_an_omitted_hybrid_lo_warns_and_names_the_key_path():
    from mmps.errors import SpecWarning

    b = ProblemBuilder("w")
    b.state("x", -1, 1)
    b.input("u", -1, 1)
    b.hybrid_constraint("c", "abs(x)", hi=0.5)
    with pytest.warns(SpecWarning, match=r"hybrid.constraints.c: lo not given"):
        p = b.build()
    assert p.hybrid_constraints["c"].lo == 0.0
