"""Grid C anchors from a controller's own closed loops on training maneuvers (issue 17: fit where it drives).

Runs one controller string of ``benchmarks/model_accuracy.py`` (``U-BMP+offset+gain=1+decay=0.8+modebb``) on
training maneuvers, :func:`mmps.system.maneuvers.validation_maneuvers` drawn with a seed of their own (so
neither the validation loops of ``benchmarks/controller_choice.py``, seed 0, nor the benchmark's references),
every variant at nominal friction and those of maneuvers 3 and 5 at ``mu = 0.7``; the loops' rows
``(x_k, u_k)`` are appended to a base anchors file and written as the CSV ``mmps fit --anchors-file`` reads::

    python benchmarks/anchor_loops.py --controller U-BMP+offset+gain=1+decay=0.8+modebb --seed 11 \\
        --base specs/fitted/anchors-C.csv --out anchors-U1.csv
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))


def loop_rows(spec: str, controller: str, per_maneuver: int, seed: int, steps: int, horizon: int):
    """The rows ``(x_k, u_k)`` of ``controller``'s loops on the training maneuvers, and a line per loop."""
    import numpy as np
    from controller_choice import case_label, loop_cases
    from model_accuracy import variant

    from mmps.bench.runner import make_run_plant, problem_and_system
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller
    from mmps.system import FrictionSchedule

    problem, system = problem_and_system(spec)
    name, options = variant(controller)
    rows, lines = [], []
    for mu, g in loop_cases(system, per_maneuver, seed):
        ref = g.reference()
        ctrl = make_controller(problem, name, horizon, **options)
        r = closed_loop(problem, ctrl, make_run_plant(spec, "single-track", FrictionSchedule.constant(mu)), ref,
                        steps, x0=ref.states[0])
        rows.append(np.hstack([r.states[:-1], r.inputs]))
        lines.append(f"{case_label(mu, g)}: {len(r.inputs)} rows, mean error {r.metrics['error_mean']:.2f} %")
    return np.vstack(rows), lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--controller", required=True, help="a model_accuracy controller string")
    ap.add_argument("--per-maneuver", type=int, default=2)
    ap.add_argument("--seed", type=int, required=True, help="the training maneuvers' seed (not validation's 0)")
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--horizon", type=int, default=10)
    ap.add_argument("--base", default=None, help="anchors CSV the new rows are appended to")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    if args.seed == 0:
        raise SystemExit("--seed 0 draws the validation maneuvers of benchmarks/controller_choice.py; take another")

    import numpy as np

    from mmps.bench.anchors import read_anchors, write_anchors
    from mmps.bench.runner import problem_and_system

    problem, _ = problem_and_system(args.spec)
    names = [v.name for v in (*problem.states, *problem.inputs)]
    rows, lines = loop_rows(args.spec, args.controller, args.per_maneuver, args.seed, args.steps, args.horizon)
    print("\n".join(lines))
    if args.base:
        rows = np.vstack([read_anchors(args.base, names), rows])
    write_anchors(args.out, rows, names)
    print(f"{args.out}: {len(rows)} rows")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
