"""Loading specs: what each section becomes, and the fitted-file round trip."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from conftest import EXAMPLES, MINIMAL

from mmps.errors import SpecError
from mmps.expr import parse
from mmps.spec import (
    EllipsoidConstraint,
    MmpsConstraint,
    dump_hybrid_constraint,
    dump_hybrid_model,
    evaluate_parameters,
    load,
    loads,
)


def test_minimal_spec():
    p = loads(MINIMAL)
    assert p.name == "tiny"
    assert p.state_names == ["x"] and p.input_names == ["u"]
    assert p.lo.tolist() == [-2, -1] and p.hi.tolist() == [2, 1]
    assert p.model is None and p.mpc is None and p.hybrid_models == {}


def test_parameters_definitions_model_outputs_constraints():
    p = loads(MINIMAL + """\
parameters:
  a: 2
  b: {value: "a**2 + 1", description: five}
definitions:
  d1: "a*x + u"
  d2: "sin(d1) * b"
model:
  kind: continuous
  sample_time: 0.05
  substeps: 5
  equations:
    x: "d2 - x"
outputs:
  y: "d1**2"
constraints:
  c: {expr: "y + x", hi: 3}
""")
    assert p.parameters == {"a": 2.0, "b": 5.0}
    assert p.definitions["d1"] == parse("a*x + u", {"a", "x", "u"})
    assert p.model.kind == "continuous" and p.model.sample_time == 0.05 and p.model.substeps == 5
    assert p.outputs["y"] == parse("d1**2", {"d1"})
    c = p.constraints["c"]
    assert c.lo == -np.inf and c.hi == 3.0
    assert "exact" not in p.hybrid_models  # continuous: no exact hybrid model
    assert evaluate_parameters(p, {"a": 3}) == {"a": 3.0, "b": 10.0}


def test_discrete_mmps_model_yields_exact_hybrid_model():
    p = loads(MINIMAL + """\
parameters: {k: 0.5}
definitions:
  s: "k*x + u"
model:
  kind: discrete
  equations:
    x: "max(s, -x) - min(0, x - 1)"
""")
    f = p.hybrid_models["exact"].outputs["x"]
    Z = np.random.default_rng(0).uniform(p.lo, p.hi, (500, 2))
    x, u = Z[:, 0], Z[:, 1]
    expected = np.maximum(0.5 * x + u, -x) - np.minimum(0, x - 1)
    assert np.allclose(f.evaluate(Z), expected, rtol=1e-12, atol=1e-12)


def test_nonlinear_discrete_model_has_no_exact_model():
    p = loads(MINIMAL + "model: {kind: discrete, equations: {x: 'x*u'}}\n")
    assert "exact" not in p.hybrid_models


def test_scalar_example_pieces():
    p = load(EXAMPLES / "scalar.yaml")
    Z = np.random.default_rng(1).uniform(p.lo, p.hi, (1000, 2))
    exact, pwl = p.hybrid_models["exact"].outputs["x"], p.hybrid_models["PWL"].outputs["x"]
    assert np.allclose(exact.evaluate(Z), pwl.evaluate(Z), atol=1e-12)
    assert isinstance(p.hybrid_constraints["diamond"], MmpsConstraint)
    assert isinstance(p.hybrid_constraints["ellipses"], EllipsoidConstraint)
    assert p.controllers["exact-diamond"].target == "milp"
    assert p.mpc.horizon == 3 and p.mpc.initial_state.tolist() == [2.5]


def test_round_trip_of_fitted_files(tmp_path):
    p = load(EXAMPLES / "scalar.yaml")
    model = p.hybrid_models["exact"]
    (tmp_path / "fitted").mkdir()
    fitted = dump_hybrid_model(model) | {"fit": {"method": "exact", "rmse": 0.0}}
    (tmp_path / "fitted" / "m.yaml").write_text(yaml.safe_dump(fitted))
    for name in ("diamond", "ellipses"):
        text = yaml.safe_dump(dump_hybrid_constraint(p.hybrid_constraints[name]))
        (tmp_path / "fitted" / f"{name}.yaml").write_text(text)
    spec = (EXAMPLES / "scalar.yaml").read_text().replace("hybrid:\n  models:\n", """hybrid:
  models:
    M: {file: fitted/m.yaml}
""").replace("  constraints:\n    diamond:", """  constraints:
    D2: {file: fitted/diamond.yaml}
    E2: {file: fitted/ellipses.yaml}
    diamond:""")
    (tmp_path / "spec.yaml").write_text(spec)
    (tmp_path / "scalar-reference.csv").write_text((EXAMPLES / "scalar-reference.csv").read_text())
    q = load(tmp_path / "spec.yaml")
    back = q.hybrid_models["M"]
    assert back.fit == {"method": "exact", "rmse": 0.0}
    assert back.source.endswith("m.yaml")
    for s, k in model.outputs.items():
        assert np.array_equal(back.outputs[s].plus.A, k.plus.A) and np.array_equal(back.outputs[s].plus.b, k.plus.b)
        assert np.array_equal(back.outputs[s].minus.A, k.minus.A)
        assert np.array_equal(back.outputs[s].minus.b, k.minus.b)
    d, d2 = p.hybrid_constraints["diamond"], q.hybrid_constraints["D2"]
    assert np.array_equal(d.function.plus.A, d2.function.plus.A) and (d.lo, d.hi) == (d2.lo, d2.hi)
    e, e2 = p.hybrid_constraints["ellipses"], q.hybrid_constraints["E2"]
    assert np.array_equal(e.union.Q, e2.union.Q) and np.array_equal(e.union.centers, e2.union.centers)


def test_modes_over_a_subset_of_variables():
    p = loads(MINIMAL + """\
hybrid:
  models:
    M:
      outputs:
        x: {variables: [u], plus: {A: [[1.0], [-1.0]], b: [0, 0]}}
""")
    k = p.hybrid_models["M"].outputs["x"]
    assert k.plus.A.tolist() == [[0.0, 1.0], [0.0, -1.0]]
    assert k.counts == (2, 1)


def test_csv_reference_resampled_to_control_grid(write):
    write("ref.csv", "t,x,u\n0,0,0\n0.1,1,0.5\n0.2,2,1\n")
    path = write("spec.yaml", MINIMAL + """\
model: {kind: continuous, sample_time: 0.05, equations: {x: u}}
mpc:
  horizon: 2
  weights: {states: {x: 1}}
  reference: {csv: ref.csv}
""")
    p = load(path)
    ref = p.mpc.reference
    assert np.allclose(ref.times, [0, 0.05, 0.1, 0.15, 0.2])
    assert np.allclose(ref.states[:, 0], [0, 0.5, 1, 1.5, 2])
    assert np.allclose(ref.inputs[:, 0], [0, 0.25, 0.5, 0.75, 1])
    assert p.mpc.steps == 4 and p.mpc.initial_state.tolist() == [0.0]
    assert p.mpc.theta_x.tolist() == [1.0] and p.mpc.theta_u.tolist() == [0.0]


@pytest.mark.parametrize("target,cons,expected", [(None, "[box]", "milp"), (None, "[ell]", "miqcp")])
def test_controller_target_inferred(target, cons, expected):
    p = loads(MINIMAL + f"""\
model: {{kind: discrete, equations: {{x: "max(x, u)"}}}}
hybrid:
  constraints:
    box: {{mmps: "abs(x)/2"}}
    ell: {{ellipsoids: [{{center: [0, 0], Q: [[1, 0], [0, 1]]}}]}}
controllers:
  C: {{model: exact, constraints: {cons}}}
""")
    assert p.controllers["C"].target == expected


def test_dump_makes_numpy_fit_metadata_plain():
    import dataclasses

    p = load(EXAMPLES / "scalar.yaml")
    model = dataclasses.replace(p.hybrid_models["exact"], fit={"rmse": np.float64(0.5), "w": np.arange(2)})
    text = yaml.safe_dump(dump_hybrid_model(model))
    assert yaml.safe_load(text)["fit"] == {"rmse": 0.5, "w": [0, 1]}


def test_errors_name_the_line_also_in_referenced_files(write):
    write("fitted/m.yaml", "outputs:\n  x:\n    plus: {A: [[1, 0]], b: [0]}\n    minus: {A: [[1]], b: [0]}\n")
    spec = write("s.yaml", MINIMAL + "hybrid:\n  models:\n    M: {file: fitted/m.yaml}\n")
    with pytest.raises(SpecError) as info:
        load(spec)
    assert info.value.file == str(spec.parent / "fitted" / "m.yaml")
    assert info.value.path == "outputs.x.minus.A[0]"
    assert str(info.value).endswith("expected a list of 2 numbers, found a list of 1 (line 4)")
