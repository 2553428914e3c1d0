"""A small real run function for the benchmark machinery's tests (the vehicle loop is too slow for CI).

``toy_run`` is a closed loop of a scalar plant ``x+ = x + dt mu(t) u`` with a saturated one-step
controller ``u = sat(g (r(k+1) - x) / dt)`` whose gain ``g = 1 - exp(-10/Np)`` depends on the horizon,
tracking ``r(t) = 1 + a sin(2 pi t / T)``; it returns the metrics and series a real run returns.
"""

from __future__ import annotations

import math
import time

import numpy as np


def toy_run(config: dict) -> dict:
    if config["controller"] == "BROKEN":
        raise ValueError("this controller always fails")
    steps = config["steps"] or 40
    dt, T = 0.05, 2.0
    amp = 0.5 if config["peak_acceleration"] is None else config["peak_acceleration"] / 10.0
    gain = 1.0 - math.exp(-10.0 / config["horizon"])
    umax = 20.0 if config["controller"].startswith("NL") else 15.0
    base = 1.0 if config["mu"] is None else config["mu"]
    x, errors, times, mus = 1.0, [], [], []
    for k in range(steps):
        t0 = time.perf_counter()
        r_next = 1.0 + amp * math.sin(2 * math.pi * (k + 1) * dt / T)
        u = max(-umax, min(umax, gain * (r_next - x) / dt))
        times.append(time.perf_counter() - t0)
        mu = base
        if config["disturbance"] is not None:
            f0, f1, mu_d = config["disturbance"]
            if f0 * T <= k * dt < f1 * T:
                mu = mu_d
        x = x + dt * mu * u
        errors.append(100.0 * abs(x - r_next) / abs(r_next))
        mus.append(mu)
    e, t = np.array(errors), np.array(times)
    metrics = {"steps": steps, "error_mean": float(e.mean()), "error_max": float(e.max()),
               "time_mean": float(t.mean()), "time_p95": float(np.percentile(t, 95)), "time_max": float(t.max()),
               "fallbacks": 0, "violations": 0, "peak_acceleration_ref": config["peak_acceleration"]}
    series = {"t": [dt * (k + 1) for k in range(steps)], "error": errors, "step_time": times, "mu": mus}
    return {"metrics": metrics, "series": series}


def _config(**kw) -> dict:
    base = {"scenario": "ideal", "spec": "x", "controller": "NL-1", "maneuver": 1, "horizon": 10, "mu": None,
            "disturbance": None, "peak_acceleration": None, "steps": 10, "time_limit": None}
    return {**base, **kw}


def test_toy_run_tracks_its_reference_exactly_when_unsaturated():
    # with mu = 1 and no saturation, x(k+1) = x + g (r - x): the error is (1 - g) |r - x(k)| / r
    out = toy_run(_config(horizon=10, steps=5))
    g = 1.0 - math.exp(-1.0)
    x, expected = 1.0, []
    for k in range(5):
        r = 1.0 + 0.5 * math.sin(2 * math.pi * (k + 1) * 0.05 / 2.0)
        x = x + g * (r - x)
        expected.append(100 * abs(x - r) / r)
    assert np.allclose(out["series"]["error"], expected)
    assert out["metrics"]["error_max"] == max(expected)


def test_toy_run_disturbance_window_lowers_friction():
    out = toy_run(_config(disturbance=[0.25, 0.5, 0.4], steps=40))
    mus = np.array(out["series"]["mu"])
    assert np.all(mus[10:20] == 0.4) and np.all(mus[:10] == 1.0) and np.all(mus[20:] == 1.0)
