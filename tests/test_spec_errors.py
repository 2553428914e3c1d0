# ruff: noqa: E501  (pinned messages are long by nature)
"""Broken specs: each gives one SpecError with a pinned message (file, key path, expected vs found)."""

from __future__ import annotations

import pytest
from conftest import MINIMAL as M

from mmps.errors import SpecError
from mmps.spec import loads

#: messages pinned by their start only (an absolute path; libyaml and PyYAML word syntax errors differently;
#: numpy words its floating-point errors)
PREFIX_ONLY = {"hyb_file", "yaml_syntax", "eq_log0"}

CASES = [
    ('version', M.replace("mmps: 1", "mmps: 2"),
     'spec.yaml: mmps: expected the format version 1, found 2 (line 1)'),
    ('top_typo', M + "paramters: {a: 1}\n",
     "spec.yaml: paramters: unknown key 'paramters'; did you mean 'parameters'? (allowed here: mmps, name, states, inputs, description, parameters, definitions, model, constraints, outputs, hybrid, controllers, mpc, scenarios) (line 7)"),
    ('missing_states', "mmps: 1\nname: a\ninputs: {}\n",
     "spec.yaml: missing required key 'states'"),
    ('bounds_order', M.replace("[-2, 2]", "[2, -2]"),
     'spec.yaml: states.x.bounds: expected lo < hi, found [2, -2] (line 4)'),
    ('bounds_len', M.replace("[-2, 2]", "[1]"),
     'spec.yaml: states.x.bounds: expected a list [lo, hi], found a list of 1 (line 4)'),
    ('bounds_text', M.replace("[-2, 2]", "[-2, big]"),
     "spec.yaml: states.x.bounds[1]: unknown name 'big' in 'big' (line 4)"),
    ('state_key_typo', M.replace("{bounds: [-2, 2]}", "{bound: [-2, 2]}"),
     "spec.yaml: states.x.bound: unknown key 'bound'; did you mean 'bounds'? (allowed here: bounds, unit, description) (line 4)"),
    ('dup_name', M.replace("u: {bounds", "x: {bounds"),
     "spec.yaml: inputs.x: 'x' is already declared as a state; names must be unique (line 6)"),
    ('bad_name', M.replace("u: {bounds", "2u: {bounds"),
     "spec.yaml: inputs.2u: '2u' is not a valid name (letters, digits and _, not starting with a digit) (line 6)"),
    ('reserved', M.replace("u: {bounds", "pi: {bounds"),
     "spec.yaml: inputs.pi: 'pi' is reserved (a function, a constant or the CSV time column) (line 6)"),
    ('param_unknown', M + "parameters: {a: 1, b: 'a + c'}\n",
     "spec.yaml: parameters.b: unknown name 'c' in 'a + c' (line 7)"),
    ('param_forward', M + "parameters: {a: 'b', b: 1}\n",
     "spec.yaml: parameters.a: 'b' (a parameter) cannot be used here: only numbers and earlier parameters (line 7)"),
    ('param_div0', M + "parameters: {a: 0, b: '1/a'}\n",
     'spec.yaml: parameters.b: cannot evaluate to a number: float division by zero (line 7)'),
    ('eq_div0', M + "parameters: {a: 0}\nmodel: {kind: discrete, equations: {x: 'x + 1/0 + u'}}\n",
     'spec.yaml: model.equations.x: cannot evaluate to a number: float division by zero (line 8)'),
    ('eq_div_param0', M + "parameters: {a: 0}\nmodel: {kind: discrete, equations: {x: 'x/a + u'}}\n",
     'spec.yaml: model.equations.x: divides by a, which is 0 (line 8)'),
    ('eq_log0', M + "model: {kind: discrete, equations: {x: 'x*log(0) + u'}}\n",
     'spec.yaml: model.equations.x: cannot evaluate to a number: '),
    ('def_forward', M + "definitions: {d1: 'd2 + x', d2: 'x'}\n",
     "spec.yaml: definitions.d1: 'd2' (a definition) cannot be used here: only states, inputs, parameters and earlier definitions (line 7)"),
    ('eq_typo', M + "model: {kind: discrete, equations: {x: 'x + uu'}}\n",
     "spec.yaml: model.equations.x: unknown name 'uu' in 'x + uu'; did you mean 'u'? (line 7)"),
    ('eq_missing', M + "model: {kind: discrete, equations: {}}\n",
     "spec.yaml: model.equations: missing required key 'x' (line 7)"),
    ('eq_extra', M + "model: {kind: discrete, equations: {x: x, y: x}}\n",
     "spec.yaml: model.equations.y: unknown key 'y' (allowed here: x) (line 7)"),
    ('kind', M + "model: {kind: discret, equations: {x: x}}\n",
     "spec.yaml: model.kind: expected one of discrete, continuous, found the text 'discret'; did you mean 'discrete'? (line 7)"),
    ('cont_no_dt', M + "model: {kind: continuous, equations: {x: x}}\n",
     "spec.yaml: model: missing required key 'sample_time' (a continuous model needs the control step) (line 7)"),
    ('hyb_not_mmps', M + "hybrid: {models: {H: {outputs: {x: 'x*u'}}}}\n",
     'spec.yaml: hybrid.models.H.outputs.x: not an MMPS expression: (x * u) multiplies two expressions of the variables; MMPS only scales by constants (in (x * u)) (line 7)'),
    ('hyb_def_not_mmps', M + "definitions: {s: 'sin(x)'}\nhybrid: {models: {H: {outputs: {x: 'max(s, u)'}}}}\n",
     "spec.yaml: hybrid.models.H.outputs.x: uses the definition 's', which is not MMPS (only max, min, +, - and scaling by constants): not an MMPS expression: sin(x) uses sin, which is not max-min-plus-scaling (in max(sin(x), u)) (line 8)"),
    ('hyb_shape', M + "hybrid: {models: {H: {outputs: {x: {plus: {A: [[1, 0, 0]], b: [0]}}}}}}\n",
     'spec.yaml: hybrid.models.H.outputs.x.plus.A[0]: expected a list of 2 numbers, found a list of 3 (line 7)'),
    ('hyb_b_len', M + "hybrid: {models: {H: {outputs: {x: {plus: {A: [[1, 0]], b: [0, 1]}}}}}}\n",
     'spec.yaml: hybrid.models.H.outputs.x.plus.b: expected 1 numbers (one per row of A), found a list of 2 (line 7)'),
    ('hyb_reserved', M + "hybrid: {models: {exact: {outputs: {x: x}}}}\n",
     "spec.yaml: hybrid.models.exact: the model name 'exact' is reserved (line 7)"),
    ('hyb_file', M + "hybrid: {models: {H: {file: nowhere.yaml}}}\n",
     'spec.yaml: hybrid.models.H.file: file not found: '),
    ('ell_not_pd', M + "hybrid: {constraints: {E: {ellipsoids: [{center: [0, 0], Q: [[1, 0], [0, -1]]}]}}}\n",
     "spec.yaml: hybrid.constraints.E.ellipsoids[0].Q: Q must be positive definite (smallest eigenvalue -1); an ellipsoid needs Q = L L' with L invertible (line 7)"),
    ('ell_var', M + "hybrid: {constraints: {E: {variables: [y], ellipsoids: [{center: [0], Q: [[1]]}]}}}\n",
     "spec.yaml: hybrid.constraints.E.variables[0]: 'y' is not a state or input (line 7)"),
    ('hc_kind', M + "hybrid: {constraints: {C: {expr: x}}}\n",
     "spec.yaml: hybrid.constraints.C: expected one of the keys mmps (an MMPS expression), plus/minus (mode matrices) or ellipsoids, found keys ['expr'] (line 7)"),
    ('ctrl_model', M + "controllers: {C: {model: exat}}\n",
     "spec.yaml: controllers.C.model: unknown model 'exat' (known: nonlinear) (line 7)"),
    ('ctrl_milp_ell', M + "hybrid: {models: {H: {outputs: {x: x}}}, constraints: {E: {ellipsoids: [{center: [0, 0], Q: [[1, 0], [0, 1]]}]}}}\ncontrollers: {C: {model: H, constraints: [E], target: milp}}\n",
     'spec.yaml: controllers.C.target: ellipsoid constraints need target miqcp (or nlp), found milp (line 8)'),
    ('ctrl_dup_constraint', M + "hybrid: {constraints: {B: {mmps: 'abs(x)/2'}}}\ncontrollers: {C: {model: nonlinear, constraints: [B, B], target: nlp}}\n",
     "spec.yaml: controllers.C.constraints[1]: 'B' is listed twice (line 8)"),
    ('ctrl_nl_milp', M + "controllers: {C: {model: nonlinear, target: milp}}\n",
     "spec.yaml: controllers.C.target: target milp needs a hybrid model, found model 'nonlinear' (line 7)"),
    ('mpc_weight', M + "mpc: {horizon: 2, weights: {states: {y: 1}}, reference: {x: 0}, steps: 3}\n",
     "spec.yaml: mpc.weights.states.y: unknown key 'y' (allowed here: x) (line 7)"),
    ('mpc_neg_weight', M + "mpc: {horizon: 2, weights: {states: {x: -1}}, reference: {x: 0}, steps: 3}\n",
     'spec.yaml: mpc.weights.states.x: weights must be >= 0, found -1 (line 7)'),
    ('mpc_horizon', M + "mpc: {horizon: 0, weights: {}, reference: {x: 0}, steps: 3}\n",
     'spec.yaml: mpc.horizon: expected an integer in 1..1000, found 0 (line 7)'),
    ('mpc_x0', M + "mpc: {horizon: 2, weights: {}, reference: {x: 0}, initial_state: {x: 9}, steps: 3}\n",
     'spec.yaml: mpc.initial_state.x: initial value 9 is outside the bounds [-2, 2] (line 7)'),
    ('mpc_ref_missing', M + "mpc: {horizon: 2, weights: {}, reference: {}, steps: 3}\n",
     "spec.yaml: mpc.reference: missing required key 'x' (line 7)"),
    ('mpc_steps', M + "mpc: {horizon: 2, weights: {}, reference: {x: 0}}\n",
     "spec.yaml: mpc: missing required key 'steps' (a constant reference does not fix the length) (line 7)"),
    ('constraint_nolohi', M + "constraints: {c: {expr: x}}\n",
     'spec.yaml: constraints.c: give at least one of lo and hi (line 7)'),
    ('dup_key', M + "parameters: {a: 1, a: 2}\n",
     "spec.yaml: duplicate key 'a' at line 7"),
    ('yaml_syntax', M + "parameters: {a: [1, 2}\n",
     "spec.yaml: invalid YAML (line 7, column 22): "),
    ('not_mapping', "- 1\n- 2\n",
     "spec.yaml: expected a mapping (the spec's top-level keys), found a list of 2"),
    ('empty', "",
     "spec.yaml: expected a mapping (the spec's top-level keys), found nothing (null)"),
    ('unsafe_expr', M + "model: {kind: discrete, equations: {x: \"__import__('os').system('touch /tmp/pwned')\"}}\n",
     'spec.yaml: model.equations.x: only these functions may be called: abs, atan, atan2, cos, exp, log, max, min, sin, sqrt, tan, tanh, where: "__import__(\'os\').system(\'touch /tmp/pwned\')" in "__import__(\'os\').system(\'touch /tmp/pwned\')" (line 7)'),
]


@pytest.mark.parametrize("name,text,message", CASES, ids=[c[0] for c in CASES])
def test_broken_spec_message(name, text, message):
    with pytest.raises(SpecError) as info:
        loads(text, file="spec.yaml")
    if name in PREFIX_ONLY:
        assert str(info.value).startswith(message)
    else:
        assert str(info.value) == message
    assert info.value.file == "spec.yaml"


def test_error_carries_path():
    with pytest.raises(SpecError) as info:
        loads(M + "model: {kind: discrete, equations: {x: 'x + uu'}}\n", file="s.yaml")
    assert info.value.path == "model.equations.x"
    assert "did you mean 'u'?" in info.value.detail
