"""The NL baselines' levers side by side: NL-1 / NL-5 / NL-RTI variants (and hybrid peers) in one run.

Every variant drives its own copy of the plant over the same maneuver; the control steps are
interleaved (step k of every variant, then step k+1), so a load change on the machine hits all of
them alike. Printed per variant: median / p95 / max ms per step (wall), median CPU ms per step,
median and first-step IPOPT iterations, median iterations of the box starts and the steps a box
start won (NL-5), mean / max tracking error (%), fallbacks. The variants add the levers one at a time:

- ``paper``        the shipped form: max/min constraints, a slack for every variable with e >= 0, warm
                   IPOPT options at every start, primal start only, IPOPT's tol 1e-8, no jit;
- ``+split``       each friction ratio bounded on its own (``options.bounds``);
- ``+lean``        no slacks for zero weights, no e >= 0 bounds;
- ``+mult``        the shifted multipliers with the shifted primal start;
- ``+tol``         tol 1e-6 (and NL-5's box starts on IPOPT's cold-start options);
- ``NL-1``         + jit (the default NL-1);
- ``NL-5-paper``, ``NL-5-warmbox``, ``NL-5``: NL-5 in the paper form / with every lever but the box
  starts on the warm options / with every lever (box starts with IPOPT's cold-start options);
- NL-5's box-start levers, each on top of ``NL-5``: ``NL-5-vertex`` (the box starts at the vertices of
  the whole decision box, states too, instead of rollouts of a held box input), ``NL-5-rollwarm``
  (the rollouts on the warm options), ``NL-5-cap50`` / ``-cap25`` / ``-cap15`` (an IPOPT iteration cap
  per box start), ``NL-5-acc`` (acceptable tolerance 1e-4 after 3 iterations), ``NL-5-cap25acc``,
  ``NL-5-rollwarm-cap25`` (two levers together);
- ``NL-RTI``, ``NL-RTI-qpoases``: one SQP step per control step, QP by qrqp / by qpOASES.

Usage: ``python benchmarks/nonlinear.py [--maneuver 2] [--horizon 10] [--steps 40] [--variants ...]
[--hybrid T-BMP] [--plant single-track|high-fidelity]``. Results: docs/realtime.md, "The nonlinear
baselines at their best".
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "specs" / "vehicle.yaml"
PAPER = dict(split=False, lean=False, warm_multipliers=False, cold_box=False, jit=False,
             ipopt_options={"tol": 1e-8})
VARIANTS = {
    "paper": ("NL-1", PAPER),
    "+split": ("NL-1", {**PAPER, "split": True}),
    "+lean": ("NL-1", {**PAPER, "split": True, "lean": True}),
    "+mult": ("NL-1", {**PAPER, "split": True, "lean": True, "warm_multipliers": True}),
    "+tol": ("NL-1", {"jit": False}),
    "NL-1": ("NL-1", {}),
    "NL-5-paper": ("NL-5", PAPER),
    "NL-5-warmbox": ("NL-5", {"cold_box": False}),
    "NL-5-vertex": ("NL-5", {"box": "vertex"}),
    "NL-5-rollwarm": ("NL-5", {"cold_box": False}),
    "NL-5": ("NL-5", {}),
    "NL-5-cap50": ("NL-5", {"box_options": {"max_iter": 50}}),
    "NL-5-cap25": ("NL-5", {"box_options": {"max_iter": 25}}),
    "NL-5-cap15": ("NL-5", {"box_options": {"max_iter": 15}}),
    "NL-5-acc": ("NL-5", {"box_options": {"acceptable_tol": 1e-4, "acceptable_iter": 3}}),
    "NL-5-cap25acc": ("NL-5", {"box_options": {"max_iter": 25, "acceptable_tol": 1e-4, "acceptable_iter": 3}}),
    "NL-5-rollwarm-cap25": ("NL-5", {"cold_box": False, "box_options": {"max_iter": 25}}),
    "NL-RTI": ("NL-RTI", {}),
    "NL-RTI-qpoases": ("NL-RTI", {"rti_options": "qpoases"}),
}


def build(problem, system, name: str, horizon: int, time_limit: float | None):
    from mmps.mpc.factory import make_controller

    if name in VARIANTS:
        ctrl_name, opts = VARIANTS[name]
        opts = dict(opts)
        qp = opts.pop("rti_options", None)
        opts.setdefault("jit", None)
        ctrl = make_controller(problem, ctrl_name, horizon, time_limit=time_limit, system=system, **opts)
        if qp == "qpoases":
            from mmps.solvers.ipopt import RTI_QPOASES, NlpSolver

            ctrl.rti = NlpSolver(ctrl.nlp, method="rti", options=RTI_QPOASES, jit=ctrl.jit)
        return ctrl
    return make_controller(problem, name, horizon, time_limit=time_limit, system=system)  # the fast preset


def main(argv=None) -> int:
    from mmps.bench.runner import make_run_plant, maneuver_reference, problem_and_system
    from mmps.mpc.metrics import state_scaling, tracking_error

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--maneuver", type=int, default=2)
    ap.add_argument("--horizon", type=int, default=10)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--variants", nargs="*", default=list(VARIANTS))
    ap.add_argument("--hybrid", nargs="*", default=[], help="hybrid peers on the fast path, e.g. T-BMP")
    ap.add_argument("--plant", default="single-track", choices=["single-track", "high-fidelity"])
    ap.add_argument("--time-limit", type=float, default=5.0)
    args = ap.parse_args(argv)

    spec = str(SPEC)
    problem, system = problem_and_system(spec)
    ref = maneuver_reference(spec, args.maneuver, args.plant)
    names = list(args.variants) + list(args.hybrid)
    t_build = {}
    ctrls = {}
    for n in names:
        t0 = time.perf_counter()
        ctrls[n] = build(problem, system, n, args.horizon, args.time_limit)
        t_build[n] = time.perf_counter() - t0
        ctrls[n].reset()
    plants = {n: make_run_plant(spec, args.plant, None) for n in names}
    x = {n: np.asarray(ref.states[0], float).copy() for n in names}
    nx = len(problem.states)
    scale = state_scaling(problem.lo[:nx], problem.hi[:nx])
    rec = {n: {"t": [], "cpu": [], "it": [], "box": [], "err": [], "fb": 0, "won": 0} for n in names}
    for k in range(args.steps):
        window = ref.window(k, args.horizon)
        for n in names:
            t0, c0 = time.perf_counter(), time.process_time()
            res = ctrls[n].step(k, x[n], window)
            rec[n]["t"].append(time.perf_counter() - t0)
            rec[n]["cpu"].append(time.process_time() - c0)
            info = res.info or {}
            rec[n]["it"].append(info.get("iterations", np.nan))
            starts = info.get("starts", [])
            rec[n]["box"].append(sum(s["iterations"] for s in starts[1:]) if len(starts) > 1 else np.nan)
            rec[n]["won"] += info.get("best_start", "shifted") != "shifted"
            rec[n]["fb"] += bool(res.fallback)
            x[n] = plants[n].step(k, x[n], np.asarray(res.u_plan[0], float))
            rec[n]["err"].append(float(tracking_error(x[n], ref.states[min(k + 1, len(ref.states) - 1)], scale)[0]))
    print(f"maneuver {args.maneuver} ({ref.source}), Np = {args.horizon}, {args.steps} steps, plant {args.plant}, "
          "steps interleaved")
    print(f"{'variant':<13} {'build s':>7} {'med ms':>7} {'p95 ms':>7} {'max ms':>7} {'cpu med':>7} {'it med':>6} "
          f"{'it 1st':>6} {'box it':>6} {'box won':>7} {'err mean %':>10} {'err max %':>9} {'fb':>3}")
    for n in names:
        r = rec[n]
        t = np.array(r["t"]) * 1e3
        it = np.array(r["it"], float)
        box = np.array(r["box"], float)
        print(f"{n:<13} {t_build[n]:7.2f} {np.median(t):7.2f} {np.percentile(t, 95):7.2f} {t.max():7.2f} "
              f"{np.median(r['cpu']) * 1e3:7.2f} "
              f"{np.nanmedian(it) if np.isfinite(it).any() else float('nan'):6.0f} {it[0]:6.0f} "
              f"{np.nanmedian(box) if np.isfinite(box).any() else float('nan'):6.0f} {r['won']:7d} "
              f"{np.mean(r['err']):10.4f} {np.max(r['err']):9.4f} {r['fb']:3d}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
