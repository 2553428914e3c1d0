"""Inexact levers (issue 16 item 3): the integer horizon and move blocking against the exact optimum.

Per controller and horizon, the exact fast preset's closed loop on the nonlinear vehicle plant
(maneuver 2) is run once; every lever (:class:`mmps.mpc.stages.Restriction`) is then stepped on that
loop's measured states (its own warm starts; the vehicle spec has no input-rate term, so ``u(-1)``
does not enter), and its step objective compared with the exact one: the suboptimality
``(J_lever - J_exact) / J_exact`` on the same states. Each lever also runs its own closed loop, for
its tracking error. Times are CPU (``time.process_time``) of ``controller.step``, levers
interleaved with the exact controller state by state::

    python benchmarks/restriction.py                                   # T-BMP Np 10 and 20
    python benchmarks/restriction.py --controllers T-BMP,R-BMP --horizons 10 --levers exact,ni1,ni2,mb2
    python benchmarks/restriction.py --backend modebb                  # modebb as the MIP back end

Levers: ``exact``; ``niN`` the integer horizon ``Ni = N``; ``mbB`` move blocking in blocks of ``B``;
each may add ``+nosearch`` (no local search after the first incumbent) and ``+nocut`` (no
re-tightening at the incumbent's objective): ``ni2+nosearch+nocut``.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


#: stage options a lever may add with ``+`` (``ni2+nosearch+nocut``): the incumbent stage's parts
EXTRAS = {"nosearch": {"local_search": 0}, "nocut": {"cutoff": False}}


def lever_options(lever: str) -> dict:
    """The :class:`~mmps.mpc.hybrid.HybridController` options of a lever name."""
    name, *extras = lever.split("+")
    out: dict = {}
    for extra in extras:
        if extra not in EXTRAS:
            raise SystemExit(f"unknown lever part {extra!r}: {', '.join(EXTRAS)}")
        out.update(EXTRAS[extra])
    if name == "exact":
        return out
    if name.startswith("ni"):
        return {**out, "integer_horizon": int(name[2:])}
    if name.startswith("mb"):
        return {**out, "move_blocking": int(name[2:])}
    raise SystemExit(f"unknown lever {lever!r}: exact, niN or mbB, each with +nosearch / +nocut")


def controller(problem, name: str, horizon: int, lever: str, backend: str):
    from mmps.mpc.hybrid import HybridController

    ctrl = HybridController(problem, problem.controllers[name], horizon, **lever_options(lever))
    if backend == "modebb":
        from mmps.solvers.modebb import ModeBBBackend, mode_groups

        ctrl.backend = ModeBBBackend(shift=len(mode_groups(ctrl.mpc)) // ctrl.mpc.horizon)
    return ctrl


def rows(problem, system, ref, name: str, horizon: int, levers: list[str], steps: int, backend: str) -> list[dict]:
    from mmps.mpc import SystemPlant, closed_loop

    ctrls = {lv: controller(problem, name, horizon, lv, backend) for lv in levers}
    exact = controller(problem, name, horizon, "exact", backend)
    loop = closed_loop(problem, exact, SystemPlant(system), ref, steps, x0=ref.states[0])
    for c in ctrls.values():
        c.reset()
    cpu = {lv: [] for lv in levers}
    obj = {lv: [] for lv in levers}
    for rec in loop.records:
        window = ref.window(rec.k, horizon)
        for lv, c in ctrls.items():
            t = time.process_time()
            res = c.step(rec.k, rec.x.copy(), window)
            cpu[lv].append(time.process_time() - t)
            obj[lv].append(res.objective if res.status in ("optimal", "time_limit_feasible") and not res.fallback
                           else np.nan)
    j_exact = np.array([r.result.objective for r in loop.records], float)
    out = []
    for lv, c in ctrls.items():
        own = closed_loop(problem, c, SystemPlant(system), ref, steps, x0=ref.states[0])
        sub = (np.array(obj[lv]) - j_exact) / np.maximum(np.abs(j_exact), 1e-12)
        t = np.array(cpu[lv]) * 1e3
        out.append({"controller": name, "Np": horizon, "lever": lv, "backend": backend,
                    "cpu_median": np.median(t), "cpu_p95": np.percentile(t, 95),
                    "sub_max": 100 * np.nanmax(sub), "sub_mean": 100 * np.nanmean(sub),
                    "same": int(np.sum(sub <= 1e-7)), "n": len(sub), "below": int(np.sum(sub < -1e-6)),
                    "err_mean": own.metrics["error_mean"], "err_max": own.metrics["error_max"],
                    "statuses": own.metrics.get("statuses", {})})
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--controllers", default="T-BMP")
    ap.add_argument("--horizons", default="10,20")
    ap.add_argument("--levers", default="exact,ni1,ni2,ni3,ni5,mb2")
    ap.add_argument("--backend", choices=("highs", "modebb"), default="highs")
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--maneuver", type=int, default=2)
    args = ap.parse_args(argv)
    from mmps.bench.runner import maneuver_reference, problem_and_system

    spec = str(ROOT / "specs" / "vehicle.yaml")
    problem, system = problem_and_system(spec)
    ref = maneuver_reference(spec, args.maneuver)
    table = []
    for name in args.controllers.split(","):
        for h in (int(v) for v in args.horizons.split(",")):
            table += rows(problem, system, ref, name, h, args.levers.split(","), args.steps, args.backend)
            print(f"# {name} Np={h} done", file=sys.stderr, flush=True)
    print(f"# restriction levers: vehicle, maneuver {args.maneuver}, {args.steps} steps, back end {args.backend}, "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores at the end")
    print("| controller | Np | lever | CPU median ms | CPU p95 ms | suboptimality max % | mean % | steps at the "
          "exact optimum | err mean % | err max % | statuses |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in table:
        print(f"| {r['controller']} | {r['Np']} | {r['lever']} | {r['cpu_median']:.1f} | {r['cpu_p95']:.1f} | "
              f"{r['sub_max']:.3f} | {r['sub_mean']:.4f} | {r['same']}/{r['n']} | {r['err_mean']:.2f} | "
              f"{r['err_max']:.2f} | {r['statuses']} |")
        if r["below"]:
            print(f"  ! {r['below']} steps below the exact optimum (a lever is a restriction: check)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
