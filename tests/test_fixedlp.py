"""The fixed-mode LPs of the incumbent stage (mmps.solvers.fixedlp): every fixing's optimum equals a fresh
HiGHS solve of the same LP (1e-9 relative), infeasible fixings are reported as such, and so along a closed
loop of F-BMP, whose fixed-mode LPs have reduced costs of ~1e-12 to 1e-9 on columns without an upper bound
(counting them as 0 let the kernel's bound pass the optimum by up to 1e-7 relative: a costless column, an
input's l1 term of weight 0, can move by 1e4 there), and where the kernel settles most of them itself."""

from pathlib import Path

import numpy as np
from conftest import fixed_lp
from hypothesis import given, settings
from hypothesis import strategies as st

from mmps.bench.runner import maneuver_reference, problem_and_system
from mmps.encode.mpc import build_mpc
from mmps.encode.synthetic import random_mmps_constraint, random_model, variables
from mmps.expr import Space
from mmps.mpc import SystemPlant
from mmps.mpc.factory import make_controller
from mmps.solvers import fixedlp

SPEC = str(Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml")


def _agree(lp, a, cols, vals) -> None:
    handed_back = lp.fallbacks
    x, _ = lp.solve(cols, vals)
    ref = fixed_lp(a, cols, vals)
    assert (x is None) == (ref is None)
    if x is not None:
        best = a.objective(ref)
        assert abs(a.objective(x) - best) <= 1e-9 * max(1.0, abs(best)), (a.objective(x), best)
        if lp.fallbacks == handed_back:  # the kernel's rows hold to its 1e-9 relative to their bounds (HiGHS's
            assert _relative_violation(a, x) <= 1e-8  # hold to 1e-9 in its scaled space, 5e-5 seen unscaled)
        assert np.array_equal(x[cols], vals)


def _relative_violation(a, x) -> float:
    act = np.bincount(np.repeat(np.arange(a.num_rows), np.diff(a.indptr)), a.data * x[a.indices], a.num_rows)
    lo, hi = np.asarray(a.row_lo, float), np.asarray(a.row_hi, float)
    with np.errstate(invalid="ignore"):
        rows = np.maximum(np.where(np.isfinite(lo), (lo - act) / (1 + np.abs(lo)), 0.0),
                          np.where(np.isfinite(hi), (act - hi) / (1 + np.abs(hi)), 0.0))
    cols = np.maximum(np.asarray(a.lb, float) - x, x - np.asarray(a.ub, float))
    return float(max(rows.max(initial=0.0), cols.max(initial=0.0)))


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10**6))
def test_every_fixing_agrees_with_highs(seed):
    rng = np.random.default_rng(seed)
    states, inputs = variables(2, 1)
    space = Space.of([v.name for v in states + inputs])
    model = random_model(space, 2, (2, 2), rng)
    mpc = build_mpc(states, inputs, model, [random_mmps_constraint(space, (2, 1), rng)], 3,
                    x0=rng.uniform(-2, 2, 2), xref=rng.uniform(-3, 3, (3, 2)))
    a, cols = mpc.model, mpc.integer_cols
    lp = fixedlp.FixedModeLp(a, cols)
    groups = [np.asarray(side.d) for step in mpc.encodings for enc in step.values() for side in (enc.plus, enc.minus)]
    for _ in range(8):  # a chain of fixings, each from the last one's basis
        vals = np.zeros(a.num_cols)
        for g in groups:
            vals[g[rng.integers(g.size)]] = 1.0
        _agree(lp, a, cols, vals[cols])


def test_fixed_mode_lps_along_an_f_bmp_loop():
    problem, system = problem_and_system(SPEC)
    ref = maneuver_reference(SPEC, 1)
    ctrl = make_controller(problem, "F-BMP", 10, mip_gap=1e-9, solver="highs")  # HiGHS: its local search chains LPs
    seen = []
    solve = fixedlp.FixedModeLp.solve

    def checked(self, cols, vals):
        seen.append((self, np.array(cols), np.array(vals)))
        return solve(self, cols, vals)

    fixedlp.FixedModeLp.solve = checked
    try:
        plant, x = SystemPlant(system), ref.states[0].copy()
        settled = total = 0
        for k in range(12):
            res = ctrl.step(k, x, ref.window(k, 10))
            checks, seen[:] = list(seen), []
            for lp, cols, vals in checks:  # again, from where the loop left the kernel, against HiGHS
                lp.sync()  # the model as the step left it (the incumbent stage syncs at each change)
                handed_back = lp.fallbacks
                _agree(lp, lp.a, cols, vals)
                settled += lp.fallbacks == handed_back
                total += 1
            seen.clear()
            x = plant.step(k, x, res.u)
    finally:
        fixedlp.FixedModeLp.solve = solve
    assert total > 50 and settled > total / 2, (settled, total)
