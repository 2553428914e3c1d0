"""MPC terms given on a command line for one run, as ``input=value,..`` text: the spec's ``mpc.rate_bounds``,
``mpc.weights.delta_inputs`` and ``mpc.actuator_lags`` for every controller of the run, NL and hybrid alike (a spec
gives both the same problem, so a flag does too)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from mmps.errors import MmpsError

#: the flags of :func:`with_mpc_terms`, by keyword
FLAGS = {"rate_bounds": "--rate-bounds", "rate_weights": "--rate-weights", "actuator_lags": "--actuator-lags"}


def with_mpc_terms(problem, rate_bounds: str | None = None, rate_weights: str | None = None,
                   actuator_lags: str | None = None):
    """``problem`` with MPC terms added to its settings: the bounds ``|u(k) - u(k-1)| <= R`` of
    ``"delta=0.05,Fxr=500"``, the l1 weights ``w |u(k) - u(k-1)|`` of ``"delta=0.2"`` and the actuator time constants
    of ``"delta=0.05"`` in seconds (:mod:`mmps.mpc.actuators`); each replaces the spec's value for the inputs it
    names. ``None``: as is (the same object)."""
    mpc = problem.mpc
    if mpc is None and (rate_bounds or rate_weights or actuator_lags):
        raise MmpsError(f"{problem.name} has no mpc section for {', '.join(FLAGS.values())} to add to")
    names = problem.input_names
    if rate_bounds:
        du = np.full(len(names), np.inf) if mpc.du_max is None else np.array(mpc.du_max, float)
        for u, v in per_input(problem, rate_bounds, FLAGS["rate_bounds"], strict=True).items():
            du[names.index(u)] = v
        mpc = replace(mpc, du_max=du)
    if rate_weights:
        w = np.zeros(len(names)) if mpc.theta_du is None else np.array(mpc.theta_du, float)
        for u, v in per_input(problem, rate_weights, FLAGS["rate_weights"], strict=False).items():
            w[names.index(u)] = v
        mpc = replace(mpc, theta_du=w)
    if actuator_lags:
        lags = {**(mpc.actuator_lags or {}), **per_input(problem, actuator_lags, FLAGS["actuator_lags"], strict=True)}
        mpc = replace(mpc, actuator_lags=lags)
    return problem if mpc is problem.mpc else replace(problem, mpc=mpc)


def per_input(problem, text: str, flag: str, strict: bool) -> dict[str, float]:
    """The ``input=value`` items of ``text`` in their order; each name an input, each value a positive
    (``strict``) or nonnegative finite number."""
    names = problem.input_names
    out = {}
    for item in text.split(","):
        key, _, value = item.partition("=")
        key = key.strip()
        if key not in names:
            raise MmpsError(f"{flag} {text!r}: {key!r} is not an input ({', '.join(names)})")
        try:
            v = float(value)
        except ValueError:
            v = float("nan")
        if not (v > 0 if strict else v >= 0) or v == float("inf"):
            kind = "a positive" if strict else "a nonnegative"
            raise MmpsError(f"{flag} {text!r}: {key}'s value must be {kind} number, got {value!r}")
        out[key] = v
    return out
