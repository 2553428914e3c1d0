"""``mmps bench``: run the paper's scenarios as a resumable sweep (see docs/benchmark.md)."""

from __future__ import annotations

import argparse
import os
import platform
import sys
from datetime import datetime, timezone
from pathlib import Path

from mmps.cli.common import check_controller, count, horizon, output_dir, positive, scheduler
from mmps.errors import MmpsError

DEFAULT_SCENARIOS = Path("specs") / "scenarios.yaml"


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "bench", help="run the paper's benchmark scenarios (resumable, parallel)",
        description="Run the paper's driving scenarios: one closed-loop run per controller, maneuver, horizon and "
                    "friction setting, in parallel, each stored in OUT/results.sqlite as it finishes. A rerun "
                    "skips stored runs; --force reruns them. Then: mmps report OUT.")
    p.add_argument("--scenario", nargs="+", default=["all"], metavar="NAME",
                   help="ideal, offset, disturbance, limits or all (default: all)")
    p.add_argument("--controllers", nargs="+", metavar="NAME", help="controllers to run (default: the scenario's)")
    p.add_argument("--quick", action="store_true",
                   help="the reduced sweep of the scenario file's 'quick' section (Np=10, maneuvers 1-2, six "
                        "controllers, short time limits)")
    p.add_argument("--workers", type=count, default=os.cpu_count() or 1, metavar="N",
                   help="parallel runs (local processes, or LocalCluster workers with --scheduler local)")
    p.add_argument("--scheduler", type=scheduler, metavar="ADDRESS",
                   help="run on a Dask distributed cluster: a scheduler address (tcp://host:8786), or 'local' for a "
                        "LocalCluster of --workers processes")
    p.add_argument("--out", type=Path, metavar="DIR",
                   help="results folder (default: bench-results/quick or bench-results/full)")
    p.add_argument("--force", action="store_true", help="rerun runs already in the store")
    p.add_argument("--preset", default="fast", choices=("fast", "paper"),
                   help="hybrid controllers: 'fast' (default) or 'paper' (the paper's plain solve); same optimum, "
                        "docs/controller.md")
    p.add_argument("--scenarios-file", type=Path, metavar="FILE",
                   help=f"scenario definitions (default: {DEFAULT_SCENARIOS}, else the one shipped with mmps)")
    p.add_argument("--maneuvers", nargs="+", type=int, metavar="K", help="restrict to these maneuvers")
    p.add_argument("--horizons", nargs="+", type=horizon, metavar="NP", help="replace the scenario's horizons")
    p.add_argument("--steps", type=count, metavar="K", help="closed-loop steps per run (default: the whole maneuver)")
    p.add_argument("--time-limit", type=positive, metavar="S",
                   help="solver seconds per control step, for every controller (replaces the file's limits)")
    p.add_argument("--dry-run", action="store_true", help="list the runs (and which are stored) and exit")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(run=run)


def scenarios_file(given: Path | None) -> Path:
    if given is not None:
        return given
    if DEFAULT_SCENARIOS.is_file():
        return DEFAULT_SCENARIOS
    shipped = Path(__file__).resolve().parents[2] / DEFAULT_SCENARIOS
    if shipped.is_file():
        return shipped
    raise MmpsError(f"no scenario file: {DEFAULT_SCENARIOS} does not exist here; pass --scenarios-file FILE")


def plan(args: argparse.Namespace):
    """The scenario file, the runs to do and the spec hashes, from the command line."""
    from dataclasses import replace

    from mmps.bench import expand, load_scenarios, quick_variant, select, spec_hash
    from mmps.spec import load

    sf = load_scenarios(scenarios_file(args.scenarios_file))
    if not sf.spec.is_file():
        raise MmpsError(f"{sf.file}: its spec {sf.spec} does not exist")
    problem = load(sf.spec)
    available = list(problem.controllers)
    hybrid = [n for n, c in problem.controllers.items() if c.target in ("milp", "miqcp")]
    names = args.scenario if args.scenario != ["all"] else "all"
    runs = []
    for scen in select(sf, names):
        if args.quick:
            scen = quick_variant(scen, sf.quick)
        if args.maneuvers:
            scen = replace(scen, maneuvers=tuple(m for m in scen.maneuvers if m in set(args.maneuvers)))
        if args.horizons:
            scen = replace(scen, horizons=tuple(args.horizons))
        if args.steps is not None:
            scen = replace(scen, steps=args.steps)
        if args.time_limit is not None:
            scen = replace(scen, time_limit=args.time_limit, time_limits=())
        runs += expand(scen, sf.spec, controllers=args.controllers, available=available, hybrid=hybrid,
                       preset=getattr(args, "preset", "fast"))
    for name, value in (("--workers", args.workers), ("--steps", args.steps), ("--time-limit", args.time_limit)):
        if value is not None and value <= 0:
            raise MmpsError(f"{name} must be positive, got {value}")
    if not runs:
        raise MmpsError("the selection holds no runs (check --maneuvers against the scenarios' maneuvers)")
    for name in dict.fromkeys(c.controller for c in runs):  # big-M limit and warnings, before any run
        check_controller(problem, name, min(c.horizon for c in runs if c.controller == name), "bench",
                         getattr(args, "preset", "fast"))
    return sf, longest_first(runs, problem), {str(sf.spec): spec_hash(sf.spec)}


def longest_first(runs: list, problem) -> list:
    """Runs ordered by a bound on their solver time, largest first (the LPT rule: the sweep's tail is
    then a short run): ``steps x time limit x starts`` (NL-5 makes five solves per step)."""

    def bound(c) -> float:
        starts = problem.controllers[c.controller].starts
        return (c.steps or 40) * (c.time_limit or 60.0) * starts * (1 + c.horizon / 100)

    return sorted(runs, key=bound, reverse=True)


def run(args: argparse.Namespace) -> int:
    from mmps.bench import Store, code_version, open_executor, run_key, run_sweep
    from mmps.bench.runner import run_one

    sf, runs, hashes = plan(args)
    out = output_dir(args.out or Path("bench-results") / ("quick" if args.quick else "full"))
    cv = code_version()
    with Store(out) as store:
        if args.dry_run:
            stored = store.keys()
            for c in runs:
                mark = "stored" if run_key(c, cv, hashes[c.spec]) in stored else "todo"
                print(f"{mark:6} {c.label()}")
            print(f"{len(runs)} runs, code {cv}, spec {hashes[str(sf.spec)]}")
            return 0
        engine = f"dask {args.scheduler}" if args.scheduler else f"{args.workers} local processes"
        print(f"mmps bench: {len(runs)} runs on {engine}; results in {store.path}", file=sys.stderr)
        started = datetime.now(timezone.utc).isoformat(timespec="seconds")
        with open_executor(args.workers, args.scheduler) as ex:
            s = run_sweep(runs, store, run_one, code_version=cv, spec_hashes=hashes, executor=ex, force=args.force,
                          progress=not args.no_progress, check_versions=True)
        store.set_meta("last_sweep", {
            "started": started, "wall_time": s.wall_time, "engine": engine, "workers": args.workers,
            "runs": s.total, "skipped": s.skipped, "ok": s.ok, "failed": s.failed, "lost": s.lost,
            "quick": args.quick, "scenarios": args.scenario, "code_version": cv, "machine": platform.platform(),
            "cpus": os.cpu_count(), "command": " ".join(sys.argv[1:]),
        })
    print(f"{s.total} runs: {s.skipped} already stored, {s.ok} ok, {s.failed} failed, {s.lost} lost "
          f"in {s.wall_time:.1f} s", file=sys.stderr)
    for line in s.failures[:10]:
        print(f"  failed: {line}", file=sys.stderr)
    if len(s.failures) > 10:
        print(f"  ... and {len(s.failures) - 10} more (see mmps report {out})", file=sys.stderr)
    print(f"next: mmps report {out}", file=sys.stderr)
    return 0 if s.failed == 0 and s.lost == 0 else 1
