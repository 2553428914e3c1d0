"""Closed-loop tracking error of the hybrid MILP controllers against NL-1, in one run (issue 17).

Runs every listed controller on maneuvers 3 and 5 at plant friction ``mu = 0.7`` (the offset case) and on
every maneuver with the nominal friction (the ideal case), ``Np = 10``, 40 control steps, on the
nonlinear plant. MILP controllers take the default preset (``fast``; ``--budget S`` per step to cap it); NL-1 is
compiled with ``--jit`` unless ``--no-jit``. Prints one row per (case, maneuver) with each controller's
mean / max tracking error (%) and median CPU time per step (ms, ``time.process_time``), the best hybrid's
mean against NL-1's (and against the best NL-1 variant of the run, e.g. ``NL-1+offset``), and the issue's
targets (mean within 1.2x of NL-1 on maneuvers 3 and 5 at mu = 0.7; below 2 % mean in the ideal case on every
maneuver); ``--plant high-fidelity`` runs both cases on the higher-fidelity plant and its references;
``--rate-bounds delta=0.05`` adds input-rate bounds to every controller of the run (NL and hybrid alike);
``--json FILE`` keeps the raw numbers::

    python benchmarks/model_accuracy.py                                   # T-BMP, C-BMP, U-BMP vs NL-1
    python benchmarks/model_accuracy.py --controllers T-BMP,C-BMP --cases ideal
    python benchmarks/model_accuracy.py --controllers NL-1,T-BMP,T-BMP+offset,U-BMP+offset   # offset-free
    python benchmarks/model_accuracy.py --plant high-fidelity --controllers NL-1,NL-1+offset,T-BMP+offset

A ``+offset`` suffix runs the controller, hybrid or NL, offset-free (its model's last one-step error added to the
predicted steps, ``mmps.mpc.stages.Estimate``); ``+gain=A`` filters the estimate (``offset_gain``), ``+decay=R``
lets it decay over the horizon (``offset_decay``): ``T-BMP+offset+gain=0.5+decay=0.8``; ``+realtime`` runs a
hybrid controller on the ``realtime`` preset, ``+ni=N`` with the integer horizon ``N``: ``U-BMP+offset+realtime+ni=2``.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

#: (case, plant mu, maneuvers)
CASES = {"offset": (0.7, (3, 5)), "ideal": (None, (1, 2, 3, 4, 5))}
TARGET_RATIO = 1.2
TARGET_IDEAL = 2.0


class CpuTimed:
    """The controller with the CPU time (``time.process_time``) of each ``step`` recorded: on a machine shared
    with other sessions the wall times in the loop's metrics are inflated, CPU time much less so."""

    def __init__(self, ctrl):
        self.ctrl, self.cpu = ctrl, []

    def step(self, *args, **kwargs):
        t0 = time.process_time()
        res = self.ctrl.step(*args, **kwargs)
        self.cpu.append(time.process_time() - t0)
        return res

    def __getattr__(self, name):
        return getattr(self.ctrl, name)


def with_mpc_terms(problem, rate_bounds: str | None = None, rate_weights: str | None = None,
                   actuator_lags: str | None = None):
    """:func:`mmps.spec.terms.with_mpc_terms` for these scripts' flags: a bad item stops the script with its
    message, no traceback."""
    from mmps.errors import MmpsError
    from mmps.spec.terms import with_mpc_terms as terms

    try:
        return terms(problem, rate_bounds, rate_weights, actuator_lags)
    except MmpsError as exc:
        raise SystemExit(str(exc)) from None


def run(controllers: list[str], cases: list[str], budget: float | None, jit: bool, steps: int, horizon: int,
        spec: str, plant_name: str = "single-track", rate_bounds: str | None = None,
        rate_weights: str | None = None, actuator_lags: str | None = None) -> list[dict]:
    from mmps.bench.runner import maneuver_reference
    from mmps.spec import load
    from mmps.system import System

    problem = with_mpc_terms(load(spec), rate_bounds, rate_weights, actuator_lags)
    system = System.from_problem(problem)
    build = {c: per_run(problem, c, horizon, system, jit=jit, budget=budget) for c in controllers}
    rows = []
    for case in cases:
        mu, maneuvers = CASES[case]
        for m in maneuvers:
            ref = maneuver_reference(spec, m, plant_name)
            row = {"case": case, "mu": mu, "maneuver": m,
                   "results": {c: track(problem, build[c](), ref, spec, plant_name, mu, steps) for c in controllers}}
            rows.append(row)
            print(_line(row), flush=True)
    return rows


def per_run(problem, controller: str, horizon: int, system, jit: bool = True, budget: float | None = None):
    """A zero-argument callable giving the controller of the string ``controller`` for each closed loop: an NL one
    built once (compiled with ``jit``; its ``reset()`` at a loop's start forgets everything), a hybrid one built
    anew each time (``budget`` s per step unless the string says ``+budget=S``), so that no state of an earlier
    loop (incumbents, the search's step counter) carries over."""
    from mmps.mpc.factory import make_controller

    name, opts = variant(controller)
    if problem.controllers[name].target == "nlp":
        ctrl = make_controller(problem, name, horizon, system=system, jit=jit, **opts)
        return lambda: ctrl
    opts.setdefault("budget", budget)
    return lambda: make_controller(problem, name, horizon, **opts)


#: the step statuses where the solver's own optimality test passed (global for a MILP, local for an NLP); any
#: other step stopped at a time limit or budget, or failed
CERTIFIED = ("optimal", "locally_optimal")


def track(problem, ctrl, ref, spec: str, plant_name: str, mu: float | None, steps: int,
          plant_params: dict[str, float] | None = None) -> dict:
    """One closed loop of ``ctrl`` on ``ref`` (plant friction ``mu``, ``None``: nominal; ``plant_params``: values
    replaced in the higher-fidelity plant): mean / max tracking error (%), CPU and wall times per step (ms),
    violations, fallbacks and the steps whose solver did not pass its optimality test (:data:`CERTIFIED`)."""
    import numpy as np

    from mmps.bench.runner import make_run_plant
    from mmps.mpc import closed_loop
    from mmps.system import FrictionSchedule

    plant = make_run_plant(spec, plant_name, FrictionSchedule.constant(mu), plant_params)
    timed = CpuTimed(ctrl)
    r = closed_loop(problem, timed, plant, ref, steps, x0=ref.states[0])
    return {"mean": r.metrics["error_mean"], "max": r.metrics["error_max"],
            "cpu_median_ms": 1e3 * float(np.median(timed.cpu)), "cpu_p95_ms": 1e3 * float(np.percentile(timed.cpu, 95)),
            "median_ms": 1e3 * r.metrics["time_median"], "p95_ms": 1e3 * r.metrics["time_p95"],
            "violations": r.metrics["violations"], "fallbacks": r.metrics["fallbacks"],
            "unproven": sum(st not in CERTIFIED for st in r.statuses)}



#: the ``+key=value`` suffixes of a controller name: the Estimate stage's options, the integer horizon
SUFFIXES = {"gain": ("offset_gain", float), "decay": ("offset_decay", float), "ni": ("integer_horizon", int),
            "budget": ("budget", float)}


def variant(c: str) -> tuple[str, dict]:
    """``"T-BMP+offset+decay=0.8"`` -> ``("T-BMP", {"offset": True, "offset_decay": 0.8})``; ``+realtime``:
    the ``realtime`` preset (hybrid controllers), ``+ni=N`` its (or ``fast``'s) integer horizon, ``+budget=S`` a
    hybrid controller's time budget per step (s; the best plan found when it is up), ``+modebb`` the mode branch
    and bound as the exact back end (the default), ``+highs`` HiGHS."""
    name, *extras = c.split("+")
    opts: dict = {}
    for e in extras:
        key, _, value = e.partition("=")
        if e == "offset":
            opts["offset"] = True
        elif e == "realtime":
            opts["preset"] = "realtime"
        elif e in ("modebb", "highs"):
            opts["solver"] = e
        elif key in SUFFIXES and value:
            opts[SUFFIXES[key][0]] = SUFFIXES[key][1](value)
        else:
            raise SystemExit(f"unknown controller suffix {e!r} in {c!r}: +offset, +gain=A, +decay=R, +realtime, "
                             "+ni=N, +budget=S, +modebb, +highs")
    if {"offset_gain", "offset_decay"} & set(opts) and not opts.get("offset"):
        raise SystemExit(f"{c!r}: +gain / +decay need +offset")
    return name, opts


def _line(row: dict) -> str:
    res = row["results"]
    hyb = {c: v for c, v in res.items() if not c.startswith("NL")}
    best = min(hyb, key=lambda c: hyb[c]["mean"]) if hyb else None
    cells = "  ".join(f"{c} {v['mean']:6.2f} / {v['max']:6.2f} % {v['cpu_median_ms']:5.0f} ms" for c, v in res.items())
    tail = ""
    if best is not None:
        b = hyb[best]["mean"]
        if row["case"] == "offset" and "NL-1" in res:
            # against NL-1 and, for a fair comparison, against its best variant (e.g. NL-1+offset) in the run
            nl = min((c for c in res if c.split("+")[0] == "NL-1"), key=lambda c: res[c]["mean"])
            for ref in dict.fromkeys(("NL-1", nl)):
                ratio = b / res[ref]["mean"]
                verdict = "met" if ratio <= TARGET_RATIO else "missed"
                tail += f"  best {best}: {ratio:.2f}x {ref} ({verdict} {TARGET_RATIO}x)"
        elif row["case"] == "ideal":
            tail = f"  best {best}: {b:.2f} % ({'met' if b < TARGET_IDEAL else 'missed'} < {TARGET_IDEAL} %)"
    mu = "mu0" if row["mu"] is None else f"mu {row['mu']:g}"
    return f"{row['case']:<7} m{row['maneuver']} {mu:<7} {cells}{tail}"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--controllers", default="NL-1,T-BMP,C-BMP,U-BMP", help="comma-separated (default %(default)s)")
    p.add_argument("--cases", default="offset,ideal", help="offset and/or ideal (default %(default)s)")
    p.add_argument("--budget", type=float, default=None, help="MILP time budget per step in s (default: none)")
    p.add_argument("--no-jit", action="store_true", help="NL-1 without the C compilation")
    p.add_argument("--steps", type=int, default=40)
    p.add_argument("--horizon", type=int, default=10)
    p.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    p.add_argument("--plant", default="single-track", choices=("single-track", "high-fidelity"),
                   help="the closed loop's plant and its references (default %(default)s)")
    p.add_argument("--rate-bounds", default=None, metavar="U=R,..",
                   help="input-rate bounds |u(k) - u(k-1)| <= R for every controller of the run, e.g. delta=0.05")
    p.add_argument("--rate-weights", default=None, metavar="U=W,..",
                   help="l1 input-rate weights W |u(k) - u(k-1)| for every controller of the run, e.g. delta=0.2")
    p.add_argument("--actuator-lags", default=None, metavar="U=TAU,..",
                   help="first-order actuator time constants (s) every controller of the run predicts with, "
                   "e.g. delta=0.05,Fxf=0.08,Fxr=0.08")
    p.add_argument("--json", default=None, metavar="FILE", help="write the raw numbers here")
    a = p.parse_args(argv)
    rows = run([c.strip() for c in a.controllers.split(",") if c.strip()],
               [c.strip() for c in a.cases.split(",") if c.strip()], a.budget, not a.no_jit, a.steps, a.horizon,
               a.spec, a.plant, a.rate_bounds, a.rate_weights, a.actuator_lags)
    if a.json:
        Path(a.json).write_text(json.dumps(rows, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
