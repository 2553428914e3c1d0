"""Grid C anchors from controllers' own closed loops on training maneuvers (issue 17: fit where they drive).

Runs controller strings of ``benchmarks/model_accuracy.py`` (``U-BMP+offset+gain=1+decay=0.8+modebb``,
comma-separated) on training maneuvers, :func:`mmps.system.maneuvers.validation_maneuvers` drawn with a seed of
their own (so neither the validation draws of ``benchmarks/controller_choice.py``, seeds 0 and 1, nor the
benchmark's references), every variant at nominal friction and those of maneuvers 3 and 5 at ``mu = 0.7``, on
the single-track or the higher-fidelity plant (references as ``controller_choice.py`` makes them), with the
same MPC terms flags; the loops' rows ``(x_k, u_k)`` are appended to a base anchors file and written as the CSV
``mmps fit --anchors-file`` reads::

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

#: the draws of ``benchmarks/controller_choice.py`` (``--validation-seed``) the training loops must not reuse
VALIDATION_SEEDS = (0, 1)


def loop_rows(spec: str, controllers: list[str], per_maneuver: int, seed: int, steps: int, horizon: int,
              plant: str = "single-track", rate_bounds: str | None = None, rate_weights: str | None = None,
              actuator_lags: str | None = None):
    """The rows ``(x_k, u_k)`` of each controller's loops on the training maneuvers (on ``plant``, with the MPC
    terms of :func:`model_accuracy.with_mpc_terms`), and a line per loop."""
    import numpy as np
    from controller_choice import case_label, loop_cases, plant_reference
    from model_accuracy import per_run, with_mpc_terms

    from mmps.bench.runner import make_run_plant, problem_and_system
    from mmps.mpc import closed_loop
    from mmps.system import FrictionSchedule

    problem, system = problem_and_system(spec)
    problem = with_mpc_terms(problem, rate_bounds, rate_weights, actuator_lags)
    cases = loop_cases(system, per_maneuver, seed)
    refs = [plant_reference(spec, plant, g) for _, g in cases]
    rows, lines = [], []
    for controller in controllers:
        build = per_run(problem, controller, horizon, system)
        for (mu, g), ref in zip(cases, refs, strict=True):
            r = closed_loop(problem, build(), make_run_plant(spec, plant, FrictionSchedule.constant(mu)), ref,
                            steps, x0=ref.states[0])
            rows.append(np.hstack([r.states[:-1], r.inputs]))
            lines.append(f"{controller} {case_label(mu, g)}: {len(r.inputs)} rows, "
                         f"mean error {r.metrics['error_mean']:.2f} %")
    return np.vstack(rows), lines


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--controller", required=True, help="model_accuracy controller strings, comma-separated")
    ap.add_argument("--per-maneuver", type=int, default=2)
    ap.add_argument("--seed", type=int, required=True, help="the training maneuvers' seed (not validation's 0, 1)")
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--horizon", type=int, default=10)
    ap.add_argument("--plant", choices=("single-track", "high-fidelity"), default="single-track")
    ap.add_argument("--rate-bounds", default=None, help="as benchmarks/model_accuracy.py")
    ap.add_argument("--rate-weights", default=None, help="as benchmarks/model_accuracy.py")
    ap.add_argument("--actuator-lags", default=None, help="as benchmarks/model_accuracy.py")
    ap.add_argument("--base", default=None, help="anchors CSV the new rows are appended to")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    if args.seed in VALIDATION_SEEDS:
        raise SystemExit(f"--seed {args.seed} draws validation maneuvers of benchmarks/controller_choice.py; "
                         "take another")

    import numpy as np

    from mmps.bench.anchors import read_anchors, write_anchors
    from mmps.bench.runner import problem_and_system

    problem, _ = problem_and_system(args.spec)
    names = [v.name for v in (*problem.states, *problem.inputs)]
    rows, lines = loop_rows(args.spec, args.controller.split(","), args.per_maneuver, args.seed, args.steps,
                            args.horizon, args.plant, args.rate_bounds, args.rate_weights, args.actuator_lags)
    print("\n".join(lines))
    if args.base:
        rows = np.vstack([read_anchors(args.base, names), rows])
    write_anchors(args.out, rows, names)
    print(f"{args.out}: {len(rows)} rows")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
