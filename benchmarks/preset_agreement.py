"""Do the ``fast`` and ``paper`` presets reach the same optimum? One closed loop of the fast preset per
controller; the paper preset then solves each of its states (with its own warm start) and the two
objectives are compared. Prints one row per controller; exit 1 if any state disagrees::

    python benchmarks/preset_agreement.py                       # the 12 vehicle hybrid controllers, Np 5, 40 states
    python benchmarks/preset_agreement.py --controllers T-BEL --steps 10

Both presets run with a relative MIP gap of 1e-9 and (HiGHS) an absolute gap of 1e-10, so "optimal"
means optimal to far below the comparison tolerance (1e-6 relative, with a 1e-6 absolute floor: the
row feasibility tolerance 1e-7 times the weights).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

REL, ABS = 1e-6, 1e-6
VEHICLE_HYBRID = ["R-RMP", "R-BMP", "S-RMP", "S-BMP", "T-RMP", "T-BMP",
                  "R-REL", "R-BEL", "S-REL", "S-BEL", "T-REL", "T-BEL"]


def agreement(problem, name: str, horizon: int, steps: int, reference, fast_options=None,
              paper_options=None) -> list[dict]:
    """Per closed-loop state of the fast preset: both statuses and objectives, and whether they agree."""
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller, make_plant

    milp = problem.controllers[name].target == "milp"

    def options(kw):
        kw = {"mip_gap": 1e-9, **(kw or {})}
        if milp:
            kw["highs_options"] = {"mip_abs_gap": 1e-10, **kw.get("highs_options", {})}
        return kw

    fast = make_controller(problem, name, horizon, **options(fast_options))
    res = closed_loop(problem, fast, make_plant(problem), reference, steps, x0=reference.states[0])
    paper = make_controller(problem, name, horizon, preset="paper", **options(paper_options))
    rows = []
    for r in res.records:
        b = paper.step(r.k, r.x, reference.window(r.k, horizon))
        a = r.result
        same = abs(a.objective - b.objective) <= max(REL * abs(b.objective), ABS)
        rows.append({"k": r.k, "fast": a.status, "paper": b.status, "J_fast": a.objective, "J_paper": b.objective,
                     "agree": bool(same and a.status == b.status == "optimal")})
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--controllers", default=",".join(VEHICLE_HYBRID))
    ap.add_argument("--horizon", type=int, default=5)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--maneuver", type=int, default=2)
    args = ap.parse_args(argv)
    from mmps.bench.runner import maneuver_reference
    from mmps.spec import load

    problem = load(args.spec)
    ref = maneuver_reference(args.spec, args.maneuver)
    print("| controller | states | both optimal | agree | worst relative difference | seconds |")
    print("| --- | --- | --- | --- | --- | --- |")
    bad = 0
    for name in args.controllers.split(","):
        t0 = time.perf_counter()
        rows = agreement(problem, name, args.horizon, args.steps, ref)
        worst = max(abs(r["J_fast"] - r["J_paper"]) / max(abs(r["J_paper"]), 1e-12) for r in rows)
        both = sum(r["fast"] == r["paper"] == "optimal" for r in rows)
        ok = sum(r["agree"] for r in rows)
        bad += len(rows) - ok
        print(f"| {name} | {len(rows)} | {both} | {ok} | {worst:.2e} | {time.perf_counter() - t0:.0f} |", flush=True)
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
