"""Real-time hybrid MPC benchmark (issue 8): step times of mmps's MILP path against its peers.

Closed loops over maneuver 2's 40 control steps on the nonlinear vehicle plant (nominal friction),
one per (controller, Np, path), measured in one run on this machine, one thread per solver::

    python benchmarks/realtime.py                                 # T-BMP, T-RMP, R-BMP at Np 5, 10, 15
    python benchmarks/realtime.py --controllers T-BMP --horizons 10 --steps 10
    python benchmarks/realtime.py --synthetic --modes 2,2         # no fitted models needed

Paths (``--paths``), all but the peers and NL through :class:`mmps.mpc.hybrid.HybridController`
(:data:`HYBRID_PATHS`, one lever each over the ``fast`` preset):

- ``paper``       the ``paper`` preset on HiGHS (declared-box M, shifted binaries as MIP start, HiGHS defaults);
- ``fast-none``   the fast preset on HiGHS without tightening and incumbent (HiGHS defaults);
- ``fast-boxes``  + reachable boxes: per-step pairwise M, dominated modes fixed off, implied constraint
  sides dropped (no incumbent, HiGHS defaults);
- ``fast-highs``  + the fixed-mode LP incumbent with the local search (MILP; MIQCP: the shifted binaries), the
  cutoff boxes and :data:`mmps.mpc.stages.FAST_HIGHS`: the ``fast`` preset with HiGHS as its back end;
- ``fast``        the ``fast`` preset, the default: for one-hot MILPs the mode branch and bound ``modebb`` as
  the back end (exact; MIQCP: SCIP);
- ``fast-nosides``, ``fast-nocut``, ``fast-nosearch``, ``fast-fullsearch``, ``fast-highs-defaults``: HiGHS's
  path without the implied-side relaxation, the cutoff boxes, the local search, with the full search at every
  step, with HiGHS's default settings;
- ``fast-lp`` (LP-exact boxes), ``fast-log`` (logarithmic encoding), ``fast-scip``, ``fast-gurobi``,
  ``fast-noscale`` (the model as built, not equilibrated), ``fast-noreach`` (the declared input box in the
  tightening instead of each step's reach under ``--rate-bounds``);
- ``fast-ni2``    inexact: the integer horizon ``Ni = 2`` (the later steps' modes fixed to the incumbent's);
- ``fast-offset`` offset-free: the model's last one-step error added to the prediction (``Estimate``);
- ``realtime``: the ``realtime``
  preset (inexact: modebb with ``Ni = 3``, no local search and no cutoff re-tightening; docs/controller.md),
  ``realtime-offset`` the same with the offset estimate (issue 17's controllers at their real-time setting);
- ``rt``          ``fast`` with a per-step budget (``--budget``, default 50 ms): the best incumbent at the
  budget (``rt-gurobi``: the same on Gurobi);
- ``pyomo``    Pyomo GDP + gdp.bigm rebuilt every step, HiGHS (APPSI);
- ``cvxpy``    cvxpy with hand-written big-M, x0/reference as parameters, HiGHS (``cvxpy-rebuild``: rebuilt);
- ``NL-1``, ``NL-5``  the nonlinear-model controllers (CasADi + IPOPT).

Columns: median / p95 step time (ms), ratio of the median to path ``fast``'s, modelling share over
the solvers' own time (mmps's paths: writing ``x(0)`` and the reference and handing model and
start to the solver; other paths: everything but the solvers' time), mmps's preparation share
(tightening, incumbent search, bookkeeping: the rest of the step), median B&B nodes, mean gap, steps
with the LP incumbent and its median time from the step's start, mean M against the declared-box M,
binaries fixed per step, constraint sides dropped per step (implied by the box), mean / max
tracking error (%), fallbacks and statuses, and the machine-speed probe taken just before the row
(:func:`probe_ms`; compare rows only at similar probe values).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))  # model_accuracy's flags

#: the hybrid paths: HybridController options over the fast preset (one lever each, docs/controller.md)
HYBRID_PATHS = {
    "paper": {"preset": "paper", "solver": "highs"},
    "fast-none": {"tighten": "none", "incumbent": "none", "highs_options": None, "solver": "highs"},
    "fast-boxes": {"incumbent": "none", "highs_options": None, "solver": "highs"},
    "fast-highs": {"solver": "highs"},
    "fast": {},
    "fast-nosides": {"relax_sides": False, "solver": "highs"},
    "fast-nocut": {"cutoff": False, "solver": "highs"},
    "fast-nosearch": {"local_search": 0, "solver": "highs"},
    "fast-fullsearch": {"quiet_steps": 10**9, "solver": "highs"},
    "fast-highs-defaults": {"highs_options": None, "solver": "highs"},
    "fast-lp": {"tighten": "lp"},
    "fast-log": {"encoding": "log"},
    "fast-scip": {"solver": "scip"},
    "fast-gurobi": {"solver": "gurobi"},
    "fast-noscale": {"scale": False},
    "fast-noreach": {"rate_reach": False},
    "fast-ni2": {"integer_horizon": 2},
    "fast-offset": {"offset": True},
    "realtime": {"preset": "realtime"},
    "realtime-offset": {"preset": "realtime", "offset": True},
    "rt": {"budget": None},
    "rt-gurobi": {"budget": None, "solver": "gurobi"},
}
PATHS = (*HYBRID_PATHS, "pyomo", "cvxpy", "cvxpy-rebuild", "NL-1", "NL-5")
DEFAULT_PATHS = ("paper", "fast-none", "fast-boxes", "fast-highs", "fast", "fast-log", "fast-scip", "fast-gurobi",
                 "realtime", "rt", "pyomo", "cvxpy", "NL-1", "NL-5")


def make(path: str, problem, name: str, Np: int, args, system=None):
    """The controller of ``path`` for controller ``name`` of ``problem`` at horizon ``Np``."""
    from mmps.mpc.factory import make_controller
    from mmps.mpc.peers import PeerController

    spec = problem.controllers[name]
    common = dict(time_limit=args.time_limit, mip_gap=args.mip_gap)
    if path in HYBRID_PATHS:
        options = dict(HYBRID_PATHS[path])
        if "budget" in options:
            options.update(budget=args.budget, search_share=args.search_share)
        return make_controller(problem, name, Np, **common, **options)
    if path in ("pyomo", "cvxpy", "cvxpy-rebuild"):
        return PeerController(problem, spec, Np, path, **common)
    if path in ("NL-1", "NL-5"):
        return make_controller(problem, path, Np, time_limit=args.time_limit, system=system)
    raise SystemExit(f"unknown path {path!r}; expected one of {', '.join(PATHS)}")


def case(args):
    """``(problem, reference, plant factory, system, controller names)`` for the vehicle or synthetic case."""
    if args.synthetic:
        from mmps.mpc import HybridPlant
        from mmps.mpc.synthetic import synthetic_problem

        modes = tuple(int(v) for v in args.modes.split(","))
        cmodes = tuple(int(v) for v in args.constraint_modes.split(",")) if args.constraint_modes else None
        p = synthetic_problem(modes=modes, constraint_modes=cmodes, steps=args.steps, seed=args.seed)
        return p, p.mpc.reference, lambda: HybridPlant(p, p.hybrid_models["SYN"],
                                                       list(p.hybrid_constraints.values())), None, ["SYN"]
    from mmps.bench.runner import maneuver_reference, problem_and_system
    from mmps.mpc import SystemPlant

    spec = str(Path(args.spec).resolve())
    from model_accuracy import with_mpc_terms

    problem, system = problem_and_system(spec)
    problem = with_mpc_terms(problem, args.rate_bounds, None, args.actuator_lags)
    names = [c for c in args.controllers.split(",") if c]
    missing = [c for c in names if c not in problem.controllers]
    if missing:
        raise SystemExit(f"{args.spec} declares no controller(s) {missing} (declared: {sorted(problem.controllers)});"
                         " fit the hybrid models first (mmps fit) or run with --synthetic")
    ref = maneuver_reference(spec, args.maneuver)
    return problem, ref, lambda: SystemPlant(system), system, names


def probe_ms(repeats: int = 5) -> float:
    """Median time (ms) of a fixed CPU workload (a Python loop and a small dense solve): the machine's
    speed at the time of a run. A shared virtual machine's speed drifts by up to ~1.7x within
    minutes here, so every row carries the probe taken just before it."""
    times = []
    rng = np.random.default_rng(0)
    A = rng.standard_normal((120, 120)) + 120 * np.eye(120)
    for _ in range(repeats):
        t0 = time.perf_counter()
        acc = 0
        for i in range(60000):
            acc += i * i
        for _ in range(20):
            np.linalg.solve(A, A[:, 0])
        times.append(time.perf_counter() - t0)
    return 1e3 * float(np.median(times))


def run(path, problem, ref, plant_factory, system, name, Np, args) -> dict:
    from mmps.mpc import closed_loop

    probe = probe_ms()
    t0 = time.perf_counter()
    try:
        ctrl = make(path, problem, name, Np, args, system)
    except Exception as exc:  # noqa: BLE001 (report and continue: a missing licence, an unsupported model)
        return {"path": path, "controller": name, "Np": Np, "error": f"{type(exc).__name__}: {exc}"}
    build = time.perf_counter() - t0
    nl = path.startswith("NL")
    res = closed_loop(problem, ctrl, plant_factory(), ref, args.steps, x0=ref.states[0])
    recs = res.records
    info = [r.result.info for r in recs]
    t = np.array([r.step_time for r in recs])
    solver = np.array([r.result.solve_time for r in recs])
    row = {"path": path, "controller": name, "Np": Np, "build_s": build, "probe_ms": probe,
           "median_ms": 1e3 * float(np.median(t)), "p95_ms": 1e3 * float(np.percentile(t, 95)),
           "max_ms": 1e3 * float(t.max()), "solver_ms": 1e3 * float(np.median(solver)),
           "model_share": float((t.sum() - solver.sum()) / max(solver.sum(), 1e-12)),
           "prep_share": float("nan"),
           "nodes": float(np.median([i.get("nodes", 0) for i in info])),
           "gap": float(np.nanmean([r.result.gap if np.isfinite(r.result.gap) else np.nan for r in recs]))
           if not nl else float("nan"),
           "objective": float(np.nanmean([r.result.objective for r in recs])),
           "error_mean": res.metrics["error_mean"], "error_max": res.metrics["error_max"],
           "fallbacks": res.metrics["fallbacks"], "statuses": res.metrics["statuses"],
           "step_ms": (1e3 * t).round(2).tolist()}
    if info and "prep_time" in info[0]:  # mmps's paths: the model layer apart from the preparation
        model = float(sum(i["model_time"] for i in info))
        row["model_share"] = model / max(solver.sum(), 1e-12)
        row["prep_share"] = float((t.sum() - solver.sum() - model) / max(solver.sum(), 1e-12))
    inc = [i for i in info if i.get("incumbent", "none") in ("shifted modes", "rollout modes")]
    row["lp_incumbent"] = f"{len(inc)}/{len(info)}" if "incumbent" in (info[0] if info else {}) else ""
    row["t_first_ms"] = 1e3 * float(np.median([i["t_first"] for i in inc])) if inc else float("nan")
    row["m_ratio"] = float(np.mean([i["m_ratio"] for i in info])) if info and "m_ratio" in info[0] else float("nan")
    row["fixed"] = float(np.mean([i["fixed"] for i in info])) if info and "fixed" in info[0] else float("nan")
    row["relaxed"] = (float(np.mean([i["relaxed_sides"] for i in info])) if info and "relaxed_sides" in info[0]
                      else float("nan"))
    if path.startswith("rt") and args.check_rt:
        row.update(rt_suboptimality(problem, name, Np, args, recs))
    mpc = getattr(ctrl, "mpc", None)
    row["binaries"] = int(mpc.model.num_integers) if mpc is not None else None
    return row


def rt_suboptimality(problem, name, Np, args, recs) -> dict:
    """Re-solve every step of the budgeted loop at the state it met, to optimality (path ``a``, untimed),
    and compare the objective of the plan the budget applied: ``(J_rt - J*) / max(J*, 1e-9)``."""
    ctrl = make("fast", problem, name, Np, args)
    sub, proven = [], 0
    for r in recs:
        opt = ctrl.step(r.k, r.x, problem_reference_window(args, r, Np))
        if opt.status == "optimal" and np.isfinite(r.result.objective):
            proven += 1
            sub.append((r.result.objective - opt.objective) / max(abs(opt.objective), 1e-9))
    sub = np.array(sub) if sub else np.array([np.nan])
    return {"rt_subopt_mean": float(np.mean(sub)), "rt_subopt_max": float(np.max(sub)),
            "rt_exact": int(np.sum(sub <= 1e-4)), "rt_checked": proven}


def problem_reference_window(args, record, Np):
    return args.reference.window(record.k, Np)


def fmt(v, spec=".1f") -> str:
    if v is None or (isinstance(v, float) and not np.isfinite(v)):
        return "-"
    return format(v, spec)


def table(rows: list[dict]) -> str:
    head = ("| controller | Np | path | median ms | p95 ms | x (a) | model/solver | prep/solver | nodes | gap "
            "| LP inc. | t_inc ms | M/M0 | fixed/bin | sides off | err mean % | err max % | fallbacks | statuses "
            "| probe ms |")
    out = [head, "|" + "---|" * (head.count("|") - 1)]
    ref = {(r["controller"], r["Np"]): r["median_ms"] for r in rows if r.get("path") == "fast" and "error" not in r}
    for r in rows:
        if "error" in r:
            out.append(f"| {r['controller']} | {r['Np']} | {r['path']} | {r['error'][:80]} |" + " |" * 16)
            continue
        a = ref.get((r["controller"], r["Np"]))
        ratio = r["median_ms"] / a if a else float("nan")
        st = ", ".join(f"{k}: {v}" for k, v in r["statuses"].items())
        fixed = f"{fmt(r['fixed'], '.0f')}/{r['binaries']}" if r.get("binaries") else "-"
        out.append(f"| {r['controller']} | {r['Np']} | {r['path']} | {fmt(r['median_ms'])} | {fmt(r['p95_ms'])} | "
                   f"{fmt(ratio, '.2f')} | {fmt(r['model_share'], '.1%')} | {fmt(r.get('prep_share'), '.1%')} | "
                   f"{fmt(r['nodes'], '.0f')} | "
                   f"{fmt(r['gap'], '.2%')} | {r['lp_incumbent'] or '-'} | {fmt(r['t_first_ms'], '.2f')} | "
                   f"{fmt(r['m_ratio'], '.2f')} | {fixed} | {fmt(r.get('relaxed'), '.0f')} | "
                   f"{fmt(r['error_mean'], '.2f')} | {fmt(r['error_max'], '.2f')} | {r['fallbacks']} | {st} | "
                   f"{fmt(r.get('probe_ms'))} |")
    return "\n".join(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--controllers", default="T-BMP,T-RMP,R-BMP")
    ap.add_argument("--horizons", default="5,10,15")
    ap.add_argument("--paths", default=",".join(DEFAULT_PATHS))
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--maneuver", type=int, default=2)
    ap.add_argument("--time-limit", type=float, default=10.0, help="per step and solver (s) for every path")
    ap.add_argument("--mip-gap", type=float, default=None, help="relative MIP gap (default: each solver's)")
    ap.add_argument("--budget", type=float, default=0.05, help="per-step budget of path rt (s)")
    ap.add_argument("--search-share", type=float, default=0.5,
                    help="path rt: share of the budget for the mode local search (the MILP gets the rest)")
    ap.add_argument("--rate-bounds", default=None, metavar="U=R,..",
                    help="input-rate bounds for every controller (the vehicle), e.g. delta=0.05")
    ap.add_argument("--actuator-lags", default=None, metavar="U=TAU,..",
                    help="actuator time constants every controller predicts with (the vehicle)")
    ap.add_argument("--synthetic", action="store_true", help="a random MMPS model instead of the vehicle")
    ap.add_argument("--modes", default="2,2", help="synthetic: (P+, P-) per state")
    ap.add_argument("--constraint-modes", default="2,2", help="synthetic: (R+, R-) of the constraint ('' for none)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--check-rt", action="store_true",
                    help="re-solve every step of path rt to optimality (untimed) and report its suboptimality")
    ap.add_argument("--json", help="write the rows (with per-step times) to this file, after every row")
    ap.add_argument("--resume", action="store_true",
                    help="with --json: keep the rows already in that file and run only the missing ones")
    args = ap.parse_args(argv)
    problem, ref, plant_factory, system, names = case(args)
    args.reference = ref
    paths = [p for p in args.paths.split(",") if p]
    if any(p.startswith("NL") for p in paths) and "NL-1" not in problem.controllers:
        paths = [p for p in paths if not p.startswith("NL")]
        print("(no NL controllers in this problem: NL-1 / NL-5 skipped)", file=sys.stderr)
    rows = []
    done = {}
    terms = {"rate_bounds": args.rate_bounds, "actuator_lags": args.actuator_lags}
    if args.resume and args.json and Path(args.json).exists():  # rows of an interrupted run of the same job
        done = {(r["path"], r["controller"], r["Np"]): r for r in json.loads(Path(args.json).read_text())
                if r.get("terms", dict.fromkeys(terms)) == terms}
    horizons = [int(h) for h in args.horizons.split(",")]
    for Np in horizons:
        for name in names:
            for path in paths:
                if path.startswith("NL") and name != names[0]:
                    continue  # NL controllers do not depend on the hybrid controller
                row = done.get((path, name, Np))
                if row is None:
                    row = run(path, problem, ref, plant_factory, system, name, Np, args) | {"terms": terms}
                rows.append(row)
                if args.json:  # as it goes, atomically: an interrupted run keeps its rows (--resume)
                    tmp = Path(args.json).with_suffix(".part")
                    tmp.write_text(json.dumps(rows, indent=1, default=float))
                    tmp.replace(args.json)
                print(f"{row['controller']:>6} Np={Np:<3} {path:>8}: "
                      + (row["error"] if "error" in row else
                         f"median {row['median_ms']:8.1f} ms  p95 {row['p95_ms']:8.1f} ms  "
                         f"err {row['error_mean']:.2f}/{row['error_max']:.2f} %  {row['statuses']}"),
                      file=sys.stderr, flush=True)
    from mmps.solvers.highs import new_highs

    h = new_highs()
    version = f"{h.versionMajor()}.{h.versionMinor()}.{h.versionPatch()}"
    load = os.getloadavg()
    print(f"# real-time benchmark: {problem.name}, maneuver {args.maneuver}, {args.steps} steps, time limit "
          f"{args.time_limit:g} s, budget {1e3 * args.budget:g} ms (path rt), OMP_NUM_THREADS="
          f"{os.environ.get('OMP_NUM_THREADS')}, solvers on 1 thread, HiGHS {version}, "
          + "".join(f"{k.replace('_', ' ')} {v}, " for k, v in terms.items() if v) + "load average "
          f"{load[0]:.1f} / {load[1]:.1f} on {os.cpu_count()} cores at the end\n")
    print(table(rows))
    checked = [r for r in rows if "rt_checked" in r]
    if checked:
        print("\nbudgeted steps against the proven optimum at the same state (path rt, re-solved untimed):\n")
        print("| controller | Np | path | steps proven | within 0.01 % | mean suboptimality | max suboptimality |")
        print("|---|---|---|---|---|---|---|")
        for r in checked:
            print(f"| {r['controller']} | {r['Np']} | {r['path']} | {r['rt_checked']} | {r['rt_exact']} | "
                  f"{fmt(r['rt_subopt_mean'], '.2%')} | {fmt(r['rt_subopt_max'], '.2%')} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
