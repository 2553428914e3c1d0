"""Band edges of a model family judged without a closed loop (issue 17): the held-out rollout loss.

Each candidate edge set is fitted as ``mmps fit --model C --bands vx=...`` fits it (the same options; the
anchor loops run once and are shared), and scored by its ``H``-step rollout loss on segments around every
anchor of grid C, each segment rolled out by the member of its first state
(:func:`mmps.fit.family.held_out_errors`; none of the members' training or held-out segments). The loss
along the reference maneuvers' own windows is printed beside it; choosing by that one, or by the closed
loops of ``benchmarks/model_accuracy.py``, would choose on the benchmark's test. ``none`` is one model over
the whole range (model V's settings).

``--closed-loop`` also judges each candidate in closed loop, still without the test: the controller
(default ``F-BMP+offset``, the spec of ``benchmarks/model_accuracy.py``) with the candidate family tracks
validation maneuvers (:func:`mmps.system.maneuvers.validation_maneuvers`: variants of the five with their
sizes and speeds scaled, none of them a benchmark reference), every variant at nominal friction and those of
maneuvers 3 and 5 at ``mu = 0.7`` beside NL-1 and NL-1 + offset. A candidate's score is the number of runs
meeting the issue's rule (nominal: mean < 2 %; mu 0.7: mean within 1.2x the better NL-1), ties broken by the
mean of the means (then the median CPU ms per step); the best score is the closed-loop choice
(:class:`controller_choice.Validation`, which also judges any controller string)::

    python benchmarks/band_edges.py                              # the shipped family F's settings
    python benchmarks/band_edges.py --edges "none;27,37;28,40" --json out.json
    python benchmarks/band_edges.py --closed-loop                # and the validation closed loops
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

#: the shipped family's fit options (docs/hybridization.md, "Model family by speed band")
FIT = ["--model", "C", "--restarts", "10", "--closed-loop-noise", "0.01,0.15", "--multistep", "10"]
CANDIDATES = "none;27,37;28,40;25,35;30,40;24,38"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--select", default="vx", help="the state the bands are on (default vx)")
    ap.add_argument("--edges", default=CANDIDATES, help=f"candidate edge sets, ';'-separated (default {CANDIDATES!r})")
    ap.add_argument("--margin", type=float, default=None, help="--band-margin of the fit (default: the fit's)")
    ap.add_argument("--closed-loop", action="store_true", help="also judge each candidate on validation closed loops")
    ap.add_argument("--controller", default="F-BMP+offset", help="the closed loop's controller (default %(default)s)")
    ap.add_argument("--per-maneuver", type=int, default=3, help="validation variants per maneuver (default 3)")
    ap.add_argument("--validation-seed", type=int, default=0)
    ap.add_argument("--json", default=None, metavar="FILE")
    args = ap.parse_args(argv)

    from mmps.cli import build_parser
    from mmps.cli.fit import context
    from mmps.fit.family import DEFAULT_MARGIN, fit_family

    candidates = [[] if c.strip() == "none" else [float(v) for v in c.split(",")] for c in args.edges.split(";")]
    fit_args = build_parser().parse_args(["fit", args.spec, *FIT, "--out", str(ROOT / "specs" / "fitted")])
    t0 = time.process_time()
    ctx = context(fit_args)[0]
    print(f"# band edges on {args.select}, judged by the held-out rollout loss (grid C anchors: {len(ctx.anchors)} "
          f"rows, {time.process_time() - t0:.0f} s CPU)\n")
    print("| edges | maneuver rows per member | held-out loss | held-out r RMSE j=1 / j=H (% range) | "
          "maneuvers loss | maneuvers r RMSE j=H | fit CPU s |")
    print("|---|---|---|---|---|---|---|")
    margin = DEFAULT_MARGIN if args.margin is None else args.margin
    rows, families = [], []
    for edges in candidates:
        t0 = time.process_time()
        members, report = fit_family(ctx, "C", args.select, edges, "F", margin)
        families.append(members)
        fam = report["family"]
        held, man = fam["held_out"], fam["multistep"]
        rows.append({"edges": edges, "rows_per_member": fam["rows_per_member"], "held_out": held, "maneuvers": man,
                     "seconds": time.process_time() - t0})
        print(f"| {_label(edges)} | {fam['rows_per_member']} | {held['loss']:.5f} | {held['rmse_pct_j1']['r']:.3f} / "
              f"{held['rmse_pct_jH']['r']:.2f} | {man['loss']:.5f} | {man['rmse_pct_jH']['r']:.2f} | "
              f"{rows[-1]['seconds']:.0f} |", flush=True)
    best = min(rows, key=lambda r: r["held_out"]["loss"])
    print(f"\nlowest held-out loss: edges {best['edges'] or 'none'} ({best['held_out']['loss']:.5f})")
    if args.closed_loop:
        from controller_choice import Validation, header, line, ranked

        judge = Validation(args.spec, args.per_maneuver, args.validation_seed)
        print(f"\n# closed loops of {args.controller} on {len(judge.cases)} validation runs "
              f"({args.per_maneuver} variants per maneuver, seed {args.validation_seed})\n")
        print(header("edges", judge.labels(), judge.nl))
        for row, members in zip(rows, families, strict=True):
            problem = with_family(judge.problem, args.controller, args.select, row["edges"], members)
            row["closed_loop"] = judge.score(args.controller, problem)
            print(line(_label(row["edges"]), row["closed_loop"]), flush=True)
        pick = rows[ranked(dict(enumerate(r["closed_loop"] for r in rows)))[0]]
        print(f"\nclosed-loop choice: edges {pick['edges'] or 'none'} ({pick['closed_loop']['met']} of "
              f"{len(judge.cases)} runs meet the rule, mean of means {pick['closed_loop']['mean']:.2f} %)")
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))
    return 0


def _label(edges: list[float]) -> str:
    return ", ".join(f"{e:g}" for e in edges) or "none (one model)"


def with_family(problem, controller: str, select: str, edges: list[float], members):
    """``problem`` with the model of ``controller`` replaced by the family of ``members`` on ``select``."""
    from dataclasses import replace

    from model_accuracy import variant

    from mmps.spec.problem import ModelFamily

    model = problem.controllers[variant(controller)[0]].model
    fam = ModelFamily(model, select, problem.state_names.index(select), tuple(edges), tuple(members))
    return replace(problem, model_families={**problem.model_families, model: fam})


if __name__ == "__main__":
    raise SystemExit(main())
