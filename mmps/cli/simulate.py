"""``mmps simulate SPEC --controller NAME [--maneuver N] [--horizon NP] ...``: one closed loop.

Prints the metrics, writes the trajectory CSV and a JSON summary to ``--out`` (default
``results/simulate``), and with ``--plot`` the time plots and (vehicle) the g-g and Kamm plots.
"""

from __future__ import annotations

import argparse
import difflib
import hashlib
import json
import sys
from pathlib import Path

from mmps.cli.common import (
    add_mpc_term_arguments,
    check_controller,
    claim,
    count,
    count_or_zero,
    gap,
    horizon,
    inside,
    output_dir,
    positive,
    refuse_flags,
    safe_name,
    seconds,
)
from mmps.errors import MmpsError

#: flags that apply to one kind of controller only: ``flag -> (kinds, why)``
APPLIES = {
    "--mip-gap": ({"hybrid"}, "an NLP has no MIP gap"),
    "--solver": ({"hybrid"}, "NL controllers always solve with IPOPT"),
    "--budget": ({"hybrid"}, "the per-step budget is a hybrid controller's"),
    "--integer-horizon": ({"hybrid"}, "the integer horizon restricts a hybrid controller's mode choices"),
    "--stage": ({"hybrid", "NL"}, "NL controllers take only the estimator's (offset, offset_gain, offset_decay)"),
    "--jit": ({"NL"}, "only the NLP's functions are compiled"),
}
#: the files one run writes, by suffix (plots only with --plot; g-g and Kamm only for a vehicle model)
OUTPUTS = (".csv", ".json", "-time.png", "-gg.png", "-kamm.png")


def add_preset_arguments(p) -> None:
    """``--preset``, ``--budget``, ``--integer-horizon`` and ``--stage`` of the hybrid controllers (simulate,
    solve; bench takes the first two)."""
    from mmps.mpc.stages import PRESETS

    p.add_argument("--preset", default="fast", choices=PRESETS,
                   help="hybrid controllers: 'fast' (per-step tightened big-M, fixed-mode LP incumbent with a local "
                        "search; default) or 'paper' (the paper's plain solve: declared-box M, shifted binaries as "
                        "start); both reach the same optimum")
    p.add_argument("--budget", type=positive, metavar="S",
                   help="hybrid controllers: a wall-time budget per step in seconds (e.g. 0.05); the best incumbent "
                        "is applied when it runs out")
    p.add_argument("--integer-horizon", type=count_or_zero, metavar="Ni",
                   help="hybrid controllers, inexact: optimise the modes of the first Ni steps only, the rest "
                        "fixed to the incumbent's (docs/controller.md, 'Inexact levers')")
    p.add_argument("--stage", action="append", type=stage_option, default=[], metavar="KEY=VALUE",
                   help="hybrid controllers: any stage option by name (docs/controller.md), e.g. local_search=0, "
                        "cutoff=false, tighten=lp; repeatable")


def stage_option(text: str) -> tuple[str, object]:
    """``KEY=VALUE`` of ``--stage``: a stage field and a number, ``true``/``false``, ``none`` or a word."""
    from mmps.mpc.stages import stage_option_names

    key, sep, raw = text.partition("=")
    names = stage_option_names() - {"highs_options", "scip_options"}
    if not sep or key not in names:
        hint = difflib.get_close_matches(key, sorted(names), n=1)
        more = f"; did you mean {hint[0]!r}?" if hint else ""
        raise argparse.ArgumentTypeError(f"expected KEY=VALUE with a stage option as KEY, found {text!r}{more} "
                                         f"(options: {', '.join(sorted(names))})")
    word = raw.strip().lower()
    if word in ("true", "false"):
        return key, word == "true"
    if word == "none":
        return key, None
    for kind in (int, float):
        try:
            return key, kind(raw)
        except ValueError:
            pass
    return key, raw.strip()


def stage_options(args) -> dict:
    """The stage options given on the command line: ``--integer-horizon`` and every ``--stage``."""
    ni = getattr(args, "integer_horizon", None)
    return dict(getattr(args, "stage", [])) | ({} if ni is None else {"integer_horizon": ni})


def register(subparsers) -> None:
    p = subparsers.add_parser("simulate", help="run one controller in closed loop on the spec's plant",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spec", help="spec YAML file")
    p.add_argument("--controller", "-c", required=True, help="a controller the spec declares (e.g. T-BMP, NL-1)")
    p.add_argument("--maneuver", "-m", type=int, help="maneuver number: <spec dir>/maneuvers/maneuver-N.csv "
                   "(default: the spec's own mpc reference)")
    p.add_argument("--horizon", "-N", type=horizon, help="prediction horizon Np (default: the spec's mpc.horizon)")
    fr = p.add_mutually_exclusive_group()
    fr.add_argument("--mu", type=positive, help="road friction of the plant (the prediction model keeps mu0)")
    fr.add_argument("--disturbance", action="store_true",
                    help="friction disturbance: mu = 0.4 during the second quarter of the maneuver")
    p.add_argument("--plant", choices=["single-track", "high-fidelity"], default="single-track",
                   help="the plant: the spec's model (default) or highfidelity.yaml beside it, which then also "
                        "gives the maneuvers (maneuvers-hf/)")
    p.add_argument("--steps", type=count, help="control steps (default: the spec's mpc.steps, or the reference)")
    p.add_argument("--time-limit", type=seconds, help="solver time limit per control step in seconds")
    p.add_argument("--mip-gap", type=gap, help="relative MIP gap of the hybrid controllers")
    p.add_argument("--solver", help="back end of a hybrid controller, overriding the spec (MILP: modebb, the mode "
                        "branch and bound, by default; highs, scip, gurobi; MIQCP: scip)")
    p.add_argument("--jit", action=argparse.BooleanOptionalAction, default=None,
                   help="NL controllers: compile the NLP's derivatives with the C compiler (default: when one is "
                        "on the PATH; built once per machine, cached by the NLP's hash)")
    add_preset_arguments(p)
    add_mpc_term_arguments(p)
    p.add_argument("--out", default="results/simulate", help="output directory (default: %(default)s)")
    p.add_argument("--plot", action="store_true", help="also write PNG plots")
    p.add_argument("--force", action="store_true", help="replace the files of an earlier run with the same name")
    p.add_argument("--json", action="store_true", help="print the summary as JSON instead of a table")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(run=run)


def maneuver_files(spec: Path, folder: str = "maneuvers") -> dict[int, Path]:
    """``{N: path}`` of ``<spec dir>/<folder>/maneuver-N.csv``."""
    out = {}
    for f in sorted((spec.parent / folder).glob("maneuver-*.csv")):
        tail = f.stem.split("-", 1)[1]
        if tail.isdigit():
            out[int(tail)] = f
    return dict(sorted(out.items()))


def load_reference(problem, spec: Path, maneuver: int, folder: str = "maneuvers"):
    from mmps.spec.check import Where
    from mmps.spec.reference import read_csv_reference

    files = maneuver_files(spec, folder)
    if maneuver not in files:
        valid = ", ".join(str(k) for k in files) or f"none (no {spec.parent / folder}/maneuver-N.csv)"
        raise MmpsError(f"unknown maneuver {maneuver} for {spec} (valid: {valid})")
    dt = problem.model.sample_time if problem.model is not None else None
    return read_csv_reference(files[maneuver], problem.state_names, problem.input_names, dt,
                              Where(str(files[maneuver])))


def run(args: argparse.Namespace) -> int:
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import controller_names, make_controller, make_plant, unknown
    from mmps.mpc.io import summary, write_csv, write_json
    from mmps.spec import load
    from mmps.spec.limits import check_horizon
    from mmps.spec.terms import with_mpc_terms

    spec = Path(args.spec)
    problem = with_mpc_terms(load(spec), args.rate_bounds, args.rate_weights, args.actuator_lags)
    if args.controller not in problem.controllers:
        raise unknown("controller", args.controller, controller_names(problem))
    refuse_flags(args, "NL" if problem.controllers[args.controller].target == "nlp" else "hybrid", APPLIES)
    if args.mu is not None and not 0 < args.mu <= 2:
        raise MmpsError(f"--mu must be in (0, 2], got {args.mu}")
    hf = args.plant == "high-fidelity"
    if args.maneuver is not None:
        from mmps.system.highfidelity import REFERENCE_DIR

        reference = load_reference(problem, spec, args.maneuver, REFERENCE_DIR if hf else "maneuvers")
    elif problem.mpc is not None:
        reference = problem.mpc.reference
    else:
        raise MmpsError(f"{spec} has no mpc reference; give --maneuver (valid: "
                        f"{', '.join(map(str, maneuver_files(spec))) or 'none'})")
    if args.steps is not None:
        steps = args.steps
    elif problem.mpc is not None and problem.mpc.steps:
        steps = problem.mpc.steps
    else:
        steps = len(reference.states) - 1
    horizon = args.horizon or (problem.mpc.horizon if problem.mpc else None)
    if horizon is None:
        raise MmpsError(f"{spec} has no mpc.horizon; give --horizon")
    check_horizon(problem, args.controller, horizon, "--horizon")
    options = stage_options(args)
    check_controller(problem, args.controller, horizon, "simulate", args.preset, options)
    out = output_dir(args.out)
    stem = safe_name(_stem(problem.name, args))
    files = {suffix: inside(out, stem + suffix) for suffix in OUTPUTS}
    claim(files.values(), args.force)
    system = None
    if problem.model is not None:
        from mmps.system import System

        system = System.from_problem(problem)
    dt = problem.model.sample_time if problem.model is not None and problem.model.sample_time else 1.0
    # the disturbance window is a quarter of the whole maneuver (mpc.steps), whatever --steps says
    duration = (problem.mpc.steps if problem.mpc is not None and problem.mpc.steps else steps) * dt
    plant = make_plant(problem, mu=args.mu, disturbance=args.disturbance, duration=duration, system=system)
    model_view = plant
    if hf:
        from mmps.system.highfidelity import make_plant as high_fidelity_plant

        plant = high_fidelity_plant(spec, problem, plant.schedule)  # the same friction schedule
    controller = make_controller(problem, args.controller, horizon, time_limit=args.time_limit,
                                 mip_gap=args.mip_gap, solver=args.solver, system=system, jit=args.jit,
                                 preset=args.preset, budget=args.budget, **options)
    x0 = reference.states[0] if args.maneuver is not None else None
    settings = {"spec": str(spec), "maneuver": args.maneuver, "mu": args.mu, "disturbance": args.disturbance,
                "time_limit": args.time_limit, "mip_gap": args.mip_gap, "solver": args.solver, "jit": args.jit,
                "preset": args.preset, "budget": args.budget, "plant": args.plant,
                "stage_options": options}
    result = closed_loop(problem, controller, plant, reference, steps, x0=x0, progress=not args.no_progress,
                         settings=settings)
    paths = [write_csv(result, files[".csv"]), write_json(result, files[".json"])]
    if args.plot:
        from mmps.mpc.plots import plot_time, plot_vehicle

        paths.append(plot_time(result, files["-time.png"]))
        if system is not None:
            paths.extend(plot_vehicle(result, system, model_view, out, stem))
    if args.json:
        json.dump(summary(result) | {"files": [str(p) for p in paths]}, sys.stdout, indent=2)
        print()
    else:
        print(format_metrics(result))
        for p in paths:
            print(f"wrote {p}")
    partial = result.settings.get("partial")
    if partial:
        print(f"mmps simulate: interrupted after {partial['steps_done']} of {partial['steps_planned']} steps; "
              "the files hold the steps done (marked partial in the JSON)", file=sys.stderr)
        return 130
    return 0


def _stem(name: str, args) -> str:
    parts = [name, args.controller, f"Np{args.horizon}" if args.horizon else "", ]
    if args.maneuver is not None:
        parts.append(f"m{args.maneuver}")
    if args.plant != "single-track":
        parts.append("hf")
    if args.mu is not None:
        parts.append(f"mu{args.mu:g}")
    if args.disturbance:
        parts.append("dist")
    if args.preset != "fast":
        parts.append(args.preset)
    if args.budget is not None:
        parts.append(f"rt{args.budget * 1e3:g}ms")
    if getattr(args, "integer_horizon", None) is not None:
        parts.append(f"ni{args.integer_horizon}")
    if getattr(args, "stage", None):  # a short digest: runs with other stage options keep their own files
        parts.append("st" + hashlib.sha256(repr(sorted(args.stage)).encode()).hexdigest()[:6])
    from mmps.spec.terms import FLAGS

    terms = [getattr(args, k, None) for k in FLAGS]
    if any(terms):  # the same for the MPC terms of the run
        parts.append("mpc" + hashlib.sha256(repr(terms).encode()).hexdigest()[:6])
    return "-".join(p for p in parts if p)


def format_metrics(result) -> str:
    m = result.metrics
    ms = 1e3
    lines = [
        f"{result.problem}: {result.controller}, Np = {result.horizon}, {m['steps']} steps, "
        f"{result.builds} model build(s)",
        f"  tracking error   mean {m['error_mean']:.3f} %   max {m['error_max']:.3f} %",
        f"  step time        mean {m['time_mean'] * ms:.1f} ms   median {m['time_median'] * ms:.1f} ms   "
        f"p95 {m['time_p95'] * ms:.1f} ms   max {m['time_max'] * ms:.1f} ms",
        f"  fallbacks        {m['fallbacks']}",
        f"  violations       {m['violations']} step(s) with a true constraint violated",
        "  statuses         " + ", ".join(f"{k}: {v}" for k, v in m["statuses"].items()),
    ]
    members = [r.result.info["member"] for r in result.records if "member" in r.result.info]
    if members:  # a model family: which member predicted how often
        counts = ", ".join(f"{i}: {members.count(i)}" for i in sorted(set(members)))
        lines.append(f"  members          steps per member of the model family: {counts}")
    if m.get("restricted"):
        lines.append(f"  inexact          {m['restricted']} step(s) solved restricted (integer horizon / move "
                     "blocking): optimal for the restricted problem, not proven for the full one")
    return "\n".join(lines)
