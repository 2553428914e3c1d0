"""The vehicle spec against an independent hand-written implementation of the paper's model, and the
physics checks (straight driving, linear-bicycle understeer gradient, integrator convergence)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mmps.spec import load
from mmps.system import FrictionSchedule, System, simulate

SPEC = Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml"

# the paper's Table IV, typed again here (independent of the spec)
M, IZZ, LF, LR = 1970.0, 3498.0, 1.4778, 1.4102
CAF, CAR, CKF, CKR = 126784.0, 213983.0, 315000.0, 286700.0
MU0, ER, G = 1.076, 0.01, 9.81
EPS_LAM, EPS_SLIP, EPS_G = 1.0, 1e-3, 1e-3  # the documented guards (docs/vehicle.md)


def hand_model(x, u, mu0=MU0):
    """Appendix of the paper, with our documented decisions, written out by hand."""
    vx, vy, r = x
    fxf, fxr, d = u
    fz = {"f": M * G * LR / (LF + LR), "r": M * G * LF / (LF + LR)}
    alpha = {"f": d - np.arctan((vy + LF * r) / vx), "r": -np.arctan((vy - LR * r) / vx)}
    kappa = {"f": fxf / CKF, "r": fxr / CKR}
    ca, ck = {"f": CAF, "r": CAR}, {"f": CKF, "r": CKR}
    mu, fy = {}, {}
    for a in "fr":
        ta = np.tan(alpha[a])
        slip = np.sqrt(kappa[a] ** 2 + ta**2 + EPS_SLIP**2) - EPS_SLIP
        mu[a] = mu0 * (1 - ER * vx * slip)
        lam = mu[a] * fz[a] * (1 - kappa[a]) / (2 * np.sqrt((ck[a] * kappa[a]) ** 2 + (ca[a] * ta) ** 2 + EPS_LAM**2))
        f = lam * (2 - lam) if lam < 1 else 1.0
        fy[a] = ca[a] / (1 - kappa[a]) * f * alpha[a]
    dvx = (fxf * np.cos(d) - fy["f"] * np.sin(d) + fxr) / M + vy * r
    dvy = (fxf * np.sin(d) + fy["f"] * np.cos(d) + fy["r"]) / M - vx * r
    dr = (fxf * np.sin(d) * LF + fy["f"] * np.cos(d) * LF - fy["r"] * LR) / IZZ
    ax, ay = dvx - vy * r, dvy + vx * r
    q_gg = (ax**2 + ay**2) / (min(mu["f"], mu["r"]) * G) ** 2
    q_kf = (fxf**2 + fy["f"] ** 2) / (mu["f"] * fz["f"]) ** 2
    q_kr = (fxr**2 + fy["r"] ** 2) / (mu["r"] * fz["r"]) ** 2
    cons = [q_gg, q_kf, q_kr, np.sqrt(max(q_gg, q_kf, q_kr) + EPS_G**2)]
    return np.array([dvx, dvy, dr]), np.array(cons), {"Fyf": fy["f"], "Fyr": fy["r"], "lam_sat": None}


# hand-picked points: straight, mild corner, braking in a corner, saturated rear (drift), saturated front
POINTS = [
    ([30.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
    ([25.0, -0.3, 0.15], [0.0, 500.0, 0.03]),
    ([36.0, 0.8, -0.2], [-3000.0, -1500.0, -0.05]),
    ([20.0, -3.0, 0.45], [0.0, 5000.0, 0.05]),
    ([12.0, 1.5, -0.5], [-5000.0, -5000.0, -0.45]),
    ([50.0, 10.0, 0.6], [-2500.0, 5000.0, 0.5]),
]


@pytest.fixture(scope="module")
def system() -> System:
    return System.from_problem(load(SPEC))


def test_spec_loads_with_the_papers_variables_and_parameters(system):
    p = system.problem
    assert p.state_names == ["vx", "vy", "r"] and p.input_names == ["Fxf", "Fxr", "delta"]
    np.testing.assert_array_equal(p.lo, [5, -10, -0.6, -5000, -5000, -0.5])
    np.testing.assert_array_equal(p.hi, [50, 10, 0.6, 0, 5000, 0.5])
    want = {"m": M, "Izz": IZZ, "lf": LF, "lr": LR, "C_alpha_f": CAF, "C_alpha_r": CAR, "C_kappa_f": CKF,
            "C_kappa_r": CKR, "mu0": MU0, "e_r": ER, "g": G}
    assert {k: p.parameters[k] for k in want} == want
    assert system.kind == "continuous" and system.sample_time == 0.05 and system.substeps == 5
    assert system.constraint_names == ["g_g", "kamm_front", "kamm_rear", "G"]
    assert p.mpc.horizon == 10 and p.mpc.steps == 40


@pytest.mark.parametrize("x,u", POINTS)
def test_derivatives_and_constraints_match_the_hand_model(system, x, u):
    dx, cons, _ = hand_model(np.array(x), np.array(u))
    np.testing.assert_allclose(system.rhs(x, u), dx, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(system.rhs_np(np.array([x]), np.array([u]))[0], dx, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(system.constraints(x, u), cons, rtol=1e-9, atol=1e-12)


def test_friction_parameter_changes_the_model_without_rebuilding(system):
    x, u = POINTS[3]
    for mu in (0.4, 0.8):
        dx, _, _ = hand_model(np.array(x), np.array(u), mu0=mu)
        np.testing.assert_allclose(system.rhs(x, u, system.params(mu0=mu)), dx, rtol=1e-9, atol=1e-9)
    assert not np.allclose(system.rhs(x, u, system.params(mu0=0.4)), system.rhs(x, u))


def test_zero_slip_guard_keeps_jacobians_finite_and_changes_little(system):
    import casadi as ca

    xs, us = ca.SX.sym("x", 3), ca.SX.sym("u", 3)
    z = ca.vertcat(xs, us)
    jac = ca.Function("J", [xs, us], [ca.jacobian(system.casadi_step(xs, us, system.p0), z),
                                      ca.jacobian(system.casadi_constraints(xs, us, system.p0), z)])
    for x, u in POINTS[:2] + [([5.0, 0.0, 0.0], [0.0, 0.0, 0.0])]:
        for j in jac(x, u):
            assert np.all(np.isfinite(np.asarray(j)))
    # away from zero slip, dropping the Dugoff guard (eps_lam -> 0) changes the model by < 1e-7 relative
    p_raw = system.params(eps_lam=0.0)
    for x, u in POINTS[1:]:
        np.testing.assert_allclose(system.rhs(x, u, p_raw), system.rhs(x, u), rtol=1e-7, atol=1e-9)
    # the slip smoothing moves the friction by at most mu0 e_r vx eps_slip (documented bound)
    X = np.array([x for x, _ in POINTS])
    U = np.array([u for _, u in POINTS])
    names = ["mu_front", "mu_rear"]
    diff = system.eval_np(names, X, U, system.params(eps_slip=0.0)) - system.eval_np(names, X, U)
    assert np.all(np.abs(diff) <= (MU0 * ER * EPS_SLIP * X[:, :1]) + 1e-15)


def test_numpy_and_casadi_agree_on_random_box_points(system):
    rng = np.random.default_rng(7)
    lo, hi = system.problem.lo, system.problem.hi
    Z = lo + (hi - lo) * rng.random((200, 6))
    X, U = Z[:, :3], Z[:, 3:]
    F_np = system.step_np(X, U)
    F_ca = np.asarray(system.casadi_step.map(len(Z))(X.T, U.T, system.p0)).T
    np.testing.assert_allclose(F_np, F_ca, rtol=1e-10, atol=1e-10)
    G_np = system.constraints_np(X, U)
    G_ca = np.asarray(system.casadi_constraints.map(len(Z))(X.T, U.T, system.p0)).T
    np.testing.assert_allclose(G_np, G_ca, rtol=1e-10, atol=1e-12)
    assert np.all(np.isfinite(F_np)) and np.all(np.isfinite(G_np))


def test_straight_driving_keeps_vy_and_r_zero(system):
    tr = simulate(system, [30.0, 0.0, 0.0], np.zeros((40, 3)))
    np.testing.assert_array_equal(tr.states[:, 1:], 0.0)
    np.testing.assert_allclose(tr.states[:, 0], 30.0, rtol=0, atol=1e-12)
    # and a rear drive force accelerates it straight: dvx = Fxr/m
    tr = simulate(system, [20.0, 0.0, 0.0], np.tile([0.0, 1970.0, 0.0], (40, 1)))
    np.testing.assert_array_equal(tr.states[:, 1:], 0.0)
    np.testing.assert_allclose(tr.states[-1, 0], 20.0 + 1.0 * 2.0, rtol=1e-12)


@pytest.mark.parametrize("vx", [15.0, 30.0])
def test_steady_cornering_matches_the_linear_bicycle_understeer_gradient(system, vx):
    """Linear bicycle (small slip, Fy = C alpha): delta = (L + K vx^2) r / vx with the understeer
    gradient K = m (lr/C_alpha_f - lf/C_alpha_r) / L [rad s^2/m]."""
    from scipy.optimize import fsolve

    delta = 0.002
    L = LF + LR
    K = M * (LR / CAF - LF / CAR) / L
    r_lin = vx * delta / (L + K * vx**2)
    u = np.array([0.0, 0.0, delta])
    vy, r = fsolve(lambda z: system.rhs([vx, z[0], z[1]], u)[1:], [0.0, r_lin], xtol=1e-13)
    assert r == pytest.approx(r_lin, rel=1e-3)
    beta_lin = (LR - LF * M * vx**2 / (CAR * L)) * r_lin / vx  # steady sideslip of the linear bicycle
    assert np.arctan(vy / vx) == pytest.approx(beta_lin, rel=2e-3)


def _test_inputs(k: int = 40) -> np.ndarray:
    t = np.arange(k) * 0.05
    return np.stack([-2000 * np.ones(k), 1500 * np.sin(np.pi * t), 0.06 * np.sin(np.pi * t)], axis=1)


def test_integrator_converges_when_the_step_is_halved(system):
    """RK4 is 4th order: over 2 s of an aggressive input, halving t_sm = 0.01 s changes the states
    by less than 1e-6 of their bound magnitudes."""
    U = _test_inputs()
    x0 = [30.0, 0.0, 0.0]
    a = simulate(system, x0, U).states
    b = simulate(system, x0, U, t_sm=0.005).states
    c = simulate(system, x0, U, t_sm=0.0025).states
    scale = np.array([50.0, 10.0, 0.6])
    e1, e2 = np.abs((a - b) / scale).max(), np.abs((b - c) / scale).max()
    assert e1 < 1e-6
    assert e2 < e1 / 8  # roughly 2^4 per halving
    assert np.abs(a[:, 1]).max() > 0.3  # the run did corner


def test_plant_matches_an_adaptive_ode_solver(system):
    from scipy.integrate import solve_ivp

    U = _test_inputs()
    x = np.array([30.0, 0.0, 0.0])
    tr = simulate(system, x, U)
    for k, u in enumerate(U):
        x = solve_ivp(lambda t, y, u=u: hand_model(y, u)[0], (0, 0.05), x, rtol=1e-11, atol=1e-11).y[:, -1]
        # RK4 at t_sm = 0.01 s: below 1e-6 of the state bound magnitudes over the 2 s
        assert np.abs((tr.states[k + 1] - x) / [50.0, 10.0, 0.6]).max() < 1e-6


def test_friction_schedule_second_quarter(system):
    U = _test_inputs()
    sched = FrictionSchedule.second_quarter(2.0, mu=0.4)
    tr = simulate(system, [30.0, 0.0, 0.0], U, sched)
    np.testing.assert_array_equal(tr.friction[:10], MU0)
    np.testing.assert_array_equal(tr.friction[10:20], 0.4)
    np.testing.assert_array_equal(tr.friction[20:], MU0)
    nominal = simulate(system, [30.0, 0.0, 0.0], U)
    np.testing.assert_array_equal(tr.states[:11], nominal.states[:11])
    assert np.abs(tr.states[20:] - nominal.states[20:]).max() > 1e-3
