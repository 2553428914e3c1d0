"""Do the MILP back ends agree? HiGHS variants against SCIP on the examples and on random problems.

Instances (all MILP, solved once each by every configuration, one thread per solver):

- ``bm``:   ``examples/bemporad_morari.yaml`` controller ``MMPS-box``, ``Np`` 2..6, ``x0`` uniform in the box;
- ``scalar``: ``examples/scalar.yaml`` controller ``exact-diamond``, ``Np`` 2..6, ``x0`` uniform in the box,
  the reference window from a random step;
- ``syn2``, ``syn4``: :func:`mmps.mpc.synthetic.synthetic_problem` of the vehicle's size (3 states, 3 inputs,
  2+2 / 4+4 modes per state, a 2+2-mode MMPS constraint), seeded, ``x0`` uniform in 0.6 x the box, the
  reference window from a random step; ``Np`` 3..10 (2+2) and 3..5 (4+4), short time limits.

Configurations: ``highs-0`` HiGHS's own defaults (what mmps used before), ``highs-nopre`` presolve off,
``highs-noenum`` the enumeration presolve rule off (``presolve_rule_off`` bit 16), ``highs-tol8``
``mip_feasibility_tolerance = 1e-8``, ``mmps`` the HiGHS back end as it ships (1e-8 only past the big-M
threshold, :func:`mmps.encode.scaling.integrality_tolerance`); ``scip-0`` SCIP's defaults, ``scip-tol8``
``numerics/feastol = 1e-8``, ``mmps-scip`` the SCIP back end as it ships.

The oracle is neither solver: every returned point's integer columns are rounded and the LP with them
fixed is solved (:func:`mmps.solvers.highs.fixed_integer_lp`): its optimum is what that integer assignment
really costs. ``best`` is the smallest such cost. With ``tol = 2e-4 |best| + 1e-5`` (above HiGHS's default
gaps, ``1e-4`` relative / ``1e-6`` absolute), a configuration is *wrong* on an instance when it claims
``optimal`` and its objective is off ``best`` by more than ``tol`` (*below*: lower than any integral point
found, i.e. it used the integrality tolerance to relax big-M rows) or its own point costs more than
``best + tol`` when rounded, or it claims ``infeasible`` while a point exists. *disag* counts instances where
it and ``scip-0`` both claim ``optimal`` and differ by more than ``tol``. *max err*: the largest
``|objective - best|`` over its optimal claims.
Times: median and p95 wall time per solve, and the geometric mean of the time ratio to ``highs-0`` over
instances where both proved optimality::

    python benchmarks/solver_agreement.py                   # the full table (~10 min on 2 cores)
    python benchmarks/solver_agreement.py --quick           # fewer samples
    python benchmarks/solver_agreement.py --json out.json   # also every solve, as JSON
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from functools import lru_cache
from multiprocessing import get_context
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

#: HiGHS option sets, each relative to HiGHS's own defaults (so they override mmps's defaults)
HIGHS_RESET = {"mip_feasibility_tolerance": 1e-6}
#: name -> (solver, highs_options or scip_options); ``mmps``/``mmps-scip`` are the back ends as they ship
CONFIGS: dict[str, tuple[str, dict]] = {
    "highs-0": ("highs", dict(HIGHS_RESET)),
    "highs-nopre": ("highs", {**HIGHS_RESET, "presolve": "off"}),
    "highs-noenum": ("highs", {**HIGHS_RESET, "presolve_rule_off": 1 << 16}),
    "highs-tol8": ("highs", {**HIGHS_RESET, "mip_feasibility_tolerance": 1e-8}),
    "mmps": ("highs", {}),
    "scip-0": ("scip", {"numerics/feastol": 1e-6}),
    "scip-tol8": ("scip", {"numerics/feastol": 1e-8}),
    "mmps-scip": ("scip", {}),
}
#: the configuration the ``disagree`` column compares against
REFERENCE = "scip-0"


def instances(quick: bool, seed: int) -> list[dict]:
    """The instance list (deterministic for ``seed``)."""
    rng = np.random.default_rng(seed)
    n_ex = 6 if quick else 30
    n_syn = 1 if quick else 2
    out = []
    for fam, spec, ctrl, horizons, n, tl in (
            ("bm", "examples/bemporad_morari.yaml", "MMPS-box", range(2, 7), n_ex, 20.0),
            ("scalar", "examples/scalar.yaml", "exact-diamond", range(2, 7), n_ex // 2, 20.0)):
        for Np in horizons:
            for _ in range(n):
                out.append({"family": fam, "spec": spec, "controller": ctrl, "Np": Np, "time_limit": tl,
                            "u": rng.uniform(0, 1, 8).tolist(), "k": int(rng.integers(0, 10))})
    for fam, modes, horizons, tl in (("syn2", (2, 2), range(3, 11), 3.0), ("syn4", (4, 4), range(3, 6), 3.0)):
        for Np in horizons:
            for s in range(n_syn):
                out.append({"family": fam, "modes": modes, "seed": 100 * Np + s, "Np": Np, "time_limit": tl,
                            "u": rng.uniform(0, 1, 8).tolist(), "k": int(rng.integers(0, 30))})
    return out


@lru_cache(maxsize=8)
def _spec(path: str):
    from mmps.spec import load

    return load(ROOT / path)


@lru_cache(maxsize=64)
def _synthetic(modes: tuple[int, int], seed: int):
    from mmps.mpc.synthetic import synthetic_problem

    return synthetic_problem(modes=modes, constraint_modes=(2, 2), seed=seed)


def build(inst: dict):
    """The compiled :class:`MpcModel` of an instance."""
    from mmps.encode.compile import compile_mpc

    if "spec" in inst:
        problem, ctrl, shrink = _spec(inst["spec"]), inst["controller"], 1.0
    else:
        problem, ctrl, shrink = _synthetic(tuple(inst["modes"]), inst["seed"]), "SYN", 0.6
    nx = len(problem.states)
    lo, hi = problem.lo[:nx], problem.hi[:nx]
    mid, half = (lo + hi) / 2, shrink * (hi - lo) / 2
    x0 = mid + half * (2 * np.asarray(inst["u"][:nx]) - 1)
    mpc, _ = compile_mpc(problem, controller=ctrl, horizon=inst["Np"], x0=x0)
    if problem.mpc is not None:
        mpc.set_reference(problem.mpc.reference.window(inst["k"], inst["Np"]))
    return mpc


def run_instance(inst: dict) -> dict:
    """Every configuration on one instance; the oracle verdicts."""
    from mmps.solvers import SolveOptions, solve
    from mmps.solvers.highs import fixed_integer_lp, integrality_violation

    mpc = build(inst)
    model = mpc.model
    res = {}
    for name, (solver, extra) in CONFIGS.items():
        key = "highs_options" if solver == "highs" else "scip_options"
        opts = SolveOptions(time_limit=inst["time_limit"], threads=1, **{key: extra})
        sol = solve(model, solver, opts)
        r = {"status": sol.status, "objective": sol.objective, "time": sol.time, "nodes": sol.nodes,
             "violation": float("nan"), "int_violation": float("nan"), "exact": float("nan")}
        if sol.x is not None:
            r["violation"], r["int_violation"] = model.violation(sol.x), integrality_violation(model, sol.x)
            fixed = fixed_integer_lp(model, sol.x, SolveOptions(threads=1))
            if fixed.status == "optimal":
                r["exact"] = fixed.objective
        res[name] = r
    exact = [r["exact"] for r in res.values() if np.isfinite(r["exact"])]
    best = min(exact) if exact else float("nan")
    tol = 2e-4 * abs(best) + 1e-5 if exact else 0.0
    ref = res[REFERENCE]
    for r in res.values():
        opt = r["status"] == "optimal"
        r["wrong"] = bool(exact) and ((opt and abs(r["objective"] - best) > tol)
                                      or (opt and not r["exact"] <= best + tol) or r["status"] == "infeasible")
        r["below"] = bool(exact) and opt and r["objective"] < best - tol
        r["disagree"] = opt and ref["status"] == "optimal" and abs(r["objective"] - ref["objective"]) > tol
        r["gap_to_best"] = abs(r["objective"] - best) if opt and exact else float("nan")
    return {"instance": inst, "best": best, "binaries": model.num_integers, "results": res}


def table(rows: list[dict]) -> str:
    """The agreement / time table: one line per (family, configuration) and an ``all`` block."""
    fams = sorted({r["instance"]["family"] for r in rows}, key=["bm", "scalar", "syn2", "syn4"].index)
    lines = [f"{'family':7s} {'config':12s} {'n':>4s} {'optim':>5s} {'t-lim':>5s} {'infea':>5s} {'wrong':>5s} "
             f"{'below':>5s} {'disag':>5s} {'max err':>8s} {'med ms':>7s} {'p95 ms':>7s} {'t/highs-0':>9s}"]
    for fam in [*fams, "all"]:
        sub = [r for r in rows if fam == "all" or r["instance"]["family"] == fam]
        for name in CONFIGS:
            rs = [r["results"][name] for r in sub]
            t = np.array([x["time"] for x in rs]) * 1e3
            err = [x["gap_to_best"] for x in rs if np.isfinite(x["gap_to_best"])]
            both = [(r["results"][name]["time"], r["results"]["highs-0"]["time"]) for r in sub
                    if r["results"][name]["status"] == "optimal" and r["results"]["highs-0"]["status"] == "optimal"]
            ratio = float(np.exp(np.mean([np.log(a / b) for a, b in both]))) if both else float("nan")
            lines.append(
                f"{fam:7s} {name:12s} {len(rs):4d} {sum(x['status'] == 'optimal' for x in rs):5d} "
                f"{sum(x['status'].startswith('time_limit') for x in rs):5d} "
                f"{sum(x['status'] == 'infeasible' for x in rs):5d} {sum(x['wrong'] for x in rs):5d} "
                f"{sum(x['below'] for x in rs):5d} {sum(x['disagree'] for x in rs):5d} "
                f"{max(err, default=0.0):8.1e} {np.median(t):7.1f} {np.percentile(t, 95):7.1f} {ratio:9.2f}")
        lines.append("")
    return "\n".join(lines)


def wrong_cases(rows: list[dict]) -> list[str]:
    """One line per instance some configuration got wrong."""
    out = []
    for r in rows:
        bad = [n for n, x in r["results"].items() if x["wrong"]]
        if bad:
            i = r["instance"]
            what = ", ".join(f"{n} {r['results'][n]['status']} {r['results'][n]['objective']:.6g}" for n in bad)
            out.append(f"  {i['family']} Np={i['Np']} u={np.round(i['u'][:3], 4).tolist()} k={i['k']}"
                       f"{' seed=' + str(i['seed']) if 'seed' in i else ''}: best {r['best']:.6g}; {what}")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="fewer samples (a smoke run)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=2, help="worker processes (each solver on one thread)")
    ap.add_argument("--json", type=Path, default=None, help="write every solve to this file")
    args = ap.parse_args(argv)
    insts = instances(args.quick, args.seed)
    with ProcessPoolExecutor(max_workers=args.jobs, mp_context=get_context("spawn")) as ex:
        rows = list(ex.map(run_instance, insts, chunksize=4))
    import highspy
    import pyscipopt

    print(f"{len(rows)} instances; HiGHS {highspy.Highs().version()}, SCIP {pyscipopt.Model().version()}; "
          f"one thread per solve, {args.jobs} processes")
    print(table(rows))
    cases = wrong_cases(rows)
    print(f"instances some configuration got wrong: {len(cases)}")
    print("\n".join(cases))
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1, default=float))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
