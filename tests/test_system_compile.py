"""mmps.system on small specs: CasADi and numpy forms agree with closed forms, RK4 substeps, parameter
vectors, the plant's friction schedule and its errors."""

from __future__ import annotations

import numpy as np
import pytest

from mmps.errors import MmpsError, SpecError
from mmps.spec import loads
from mmps.system import FrictionSchedule, System, rk4, simulate

CONTINUOUS = """
mmps: 1
name: decay
states: {x: {bounds: [-10, 10]}}
inputs: {u: {bounds: [-1, 1]}}
parameters: {a: 2.0, mu0: 1.0}
definitions: {rate: "-a*x"}
model: {kind: continuous, sample_time: 0.1, substeps: 4, equations: {x: "rate + mu0*u"}}
constraints: {c: {expr: "x**2 + u", lo: -1, hi: 1}}
outputs: {twice: "2*x"}
"""

DISCRETE = """
mmps: 1
name: pwa
states: {x1: {bounds: [-5, 5]}, x2: {bounds: [-5, 5]}}
inputs: {u: {bounds: [-1, 1]}}
model: {kind: discrete, equations: {x1: "max(0.5*x1 - x2, -x1) + u", x2: "0.8*x1"}}
"""


@pytest.fixture(scope="module")
def decay() -> System:
    return System.from_problem(loads(CONTINUOUS))


def test_continuous_step_is_rk4_substeps_of_the_linear_ode(decay):
    x, u = 1.5, 0.3
    h = 0.1 / 4
    # RK4 on dx/dt = -a x + u is the 4th-order Taylor polynomial of exp(-a h), applied 4 times
    a = 2.0
    z = -a * h
    step = 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24
    xs = u / a + (x - u / a) * step**4
    assert decay.step([x], [u])[0] == pytest.approx(xs, rel=1e-13)
    assert decay.step_np(np.array([[x]]), np.array([[u]]))[0, 0] == pytest.approx(xs, rel=1e-13)
    assert abs(xs - (u / a + (x - u / a) * np.exp(-a * 0.1))) < 1e-5


def test_parameters_are_an_input_vector(decay):
    assert decay.param_names == ["a", "mu0"]
    p = decay.params(a=0.5)
    np.testing.assert_allclose(decay.rhs([1.0], [0.0], p), [-0.5])
    # per-point parameter rows in numpy
    P = np.array([[2.0, 1.0], [0.5, 1.0]])
    np.testing.assert_allclose(decay.rhs_np(np.ones((2, 1)), np.zeros((2, 1)), P)[:, 0], [-2.0, -0.5])
    with pytest.raises(SpecError, match="unknown parameter 'b'"):
        decay.params(b=1.0)


def test_constraints_and_outputs(decay):
    X, U = np.array([[2.0], [-1.0]]), np.array([[0.5], [0.0]])
    np.testing.assert_allclose(decay.constraints_np(X, U)[:, 0], [4.5, 1.0])
    np.testing.assert_allclose(decay.outputs_np(X, U)[:, 0], [4.0, -2.0])
    np.testing.assert_allclose(decay.constraints([2.0], [0.5]), [4.5])
    assert decay.constraint_names == ["c"] and list(decay.constraint_lo) == [-1.0]
    np.testing.assert_allclose(decay.eval_np(["rate", "twice", "c"], X, U), [[-4.0, 4.0, 4.5], [2.0, -2.0, 1.0]])


def test_casadi_jacobian_matches_the_closed_form(decay):
    import casadi as ca

    x, u = ca.SX.sym("x"), ca.SX.sym("u")
    J = ca.Function("J", [x, u], [ca.jacobian(decay.casadi_step(x, u, decay.p0), ca.vertcat(x, u))])
    z = -2.0 * 0.025
    s4 = (1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24) ** 4
    np.testing.assert_allclose(np.asarray(J(0.7, 0.2)), [[s4, (1 - s4) / 2.0]], rtol=1e-12)


def test_discrete_model_step_is_f():
    s = System.from_problem(loads(DISCRETE))
    X = np.array([[1.0, 2.0], [-1.0, 0.5]])
    U = np.array([[0.1], [-0.2]])
    want = np.stack([np.maximum(0.5 * X[:, 0] - X[:, 1], -X[:, 0]) + U[:, 0], 0.8 * X[:, 0]], axis=1)
    np.testing.assert_allclose(s.step_np(X, U), want)
    np.testing.assert_allclose(s.step(X[0], U[0]), want[0])
    tr = simulate(s, [1.0, 2.0], [[0.1], [0.0]])
    np.testing.assert_allclose(tr.states[1], want[0])
    with pytest.raises(MmpsError, match="needs parameter 'mu0'"):
        simulate(s, [1.0, 2.0], [[0.1]], 0.5)


def test_plant_friction_schedule_and_shape_errors(decay):
    sched = FrictionSchedule(base=1.0, windows=((0.1, 0.2, 0.0),))
    assert [sched(t, 9.0) for t in (0.0, 0.1, 0.15, 0.2)] == [1.0, 0.0, 0.0, 1.0]
    assert FrictionSchedule.constant(None)(0.3, 0.7) == 0.7
    tr = simulate(decay, [0.0], np.ones((3, 1)), sched)
    np.testing.assert_array_equal(tr.friction, [1.0, 0.0, 1.0])
    assert tr.states[2, 0] == pytest.approx(tr.states[1, 0] * np.exp(-0.2), rel=1e-6)  # no input in step 2
    with pytest.raises(MmpsError, match="expected x0 of length 1"):
        simulate(decay, [0.0, 1.0], np.ones((3, 1)))
    with pytest.raises(MmpsError, match="does not divide"):
        simulate(decay, [0.0], np.ones((3, 1)), t_sm=0.03)


def test_rk4_helper_on_numpy():
    out = rk4(lambda x, u, p: -x, np.array([1.0]), None, None, 0.1)
    assert out[0] == pytest.approx(1 - 0.1 + 0.01 / 2 - 0.001 / 6 + 0.0001 / 24)


def test_a_spec_without_a_model_is_refused():
    p = loads("mmps: 1\nname: n\nstates: {x: {bounds: [0, 1]}}\ninputs: {u: {bounds: [0, 1]}}\n")
    with pytest.raises(SpecError, match="no 'model:' section"):
        System.from_problem(p)


def test_numpy_blocks_give_the_same_values_as_one_block():
    s = System.from_problem(loads(CONTINUOUS))
    rng = np.random.default_rng(3)
    X, U = rng.uniform(-10, 10, (1001, 1)), rng.uniform(-1, 1, (1001, 1))
    P = np.column_stack([rng.uniform(0.5, 3.0, 1001), np.ones(1001)])
    whole = s.step_np(X, U, P), s.constraints_np(X, U, P), s.outputs_np(X, U, P)
    s.chunk = 64
    blocks = s.step_np(X, U, P), s.constraints_np(X, U, P), s.outputs_np(X, U, P)
    for a, b in zip(whole, blocks, strict=True):
        np.testing.assert_array_equal(a, b)
    # and the per-row parameters are used: each row decays with its own rate
    z = -P[:, 0] * 0.025
    s4 = (1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24) ** 4
    np.testing.assert_allclose(blocks[0][:, 0], U[:, 0] / P[:, 0] + (X[:, 0] - U[:, 0] / P[:, 0]) * s4, rtol=1e-12)


def test_constraints_and_outputs_may_use_outputs():
    spec = CONTINUOUS.replace('outputs: {twice: "2*x"}', 'outputs: {twice: "2*x", four: "2*twice"}').replace(
        'constraints: {c: {expr: "x**2 + u", lo: -1, hi: 1}}', 'constraints: {c: {expr: "four + u", lo: -1, hi: 1}}')
    s = System.from_problem(loads(spec))
    X, U = np.array([[1.5]]), np.array([[0.5]])
    np.testing.assert_allclose(s.constraints_np(X, U), [[6.5]])
    np.testing.assert_allclose(s.constraints(X[0], U[0]), [6.5])
    np.testing.assert_allclose(s.outputs_np(X, U), [[3.0, 6.0]])
    with pytest.raises(MmpsError, match=r"unknown name\(s\) \['nope'\]"):
        s.eval_np(["four", "nope"], X, U)
