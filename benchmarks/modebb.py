"""The mode branch and bound (``mmps.solvers.modebb``) against HiGHS on the same per-step MILPs (issue 16).

Per case, the fast preset's closed loop (``HybridController``: tightening, fixed-mode LP incumbent,
local search, cutoff boxes) is run once and every step's tightened MILP, MIP start and solver
options recorded (a recording back end in ``ctrl.backend``); then each recorded step is solved by
both back ends, interleaved, from the same start: HiGHS as the controller calls it
(``mmps.solvers.highs.solve`` with the recorded options) and modebb (one persistent ``ModeBB``,
synced with the step's data). Printed per case and back end: step median /
p95 (ms), steps proven optimal, median nodes, and the largest objective difference on steps both proved::

    python benchmarks/modebb.py                                  # T-BMP Np 10 and 20, hard synthetic case
    python benchmarks/modebb.py --cases tbmp10 --steps 40 --rounds 3
    python benchmarks/modebb.py --closed-loop                    # also modebb as the controller's back end
    python benchmarks/modebb.py --cases tbmp10 --ablation        # modebb's levers one at a time
    python benchmarks/modebb.py --cases syn --ablation --levers "defaults,no dual bounds"

``--closed-loop`` runs the fast preset with HiGHS and with ``ModeBBBackend`` as ``ctrl.backend``
(the MIP session's back-end hook) on the same states (those of the HiGHS loop), interleaved per
step, and prints both step-time rows.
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

from dataclasses import replace  # noqa: E402

from mmps.mpc.hybrid import HybridController  # noqa: E402
from mmps.solvers import highs  # noqa: E402
from mmps.solvers.modebb import PSEUDOCOST_DECAY, ModeBB, ModeBBBackend, ModeBBOptions, mode_groups  # noqa: E402

KEYS = ("cost", "lb", "ub", "row_lo", "row_hi", "data")


class Recorder:
    """A back end that records each step's model data, start and options, then solves with HiGHS."""

    CAPABILITIES = highs.CAPABILITIES

    def __init__(self):
        self.shots = []

    def solve(self, model, options, start):
        self.shots.append({**{k: np.array(getattr(model, k), float) for k in KEYS}, "start": start,
                           "options": options})
        return highs.solve(model, options, start)


def modebb_backend(ctrl) -> ModeBBBackend:
    """modebb as ``ctrl``'s back end, the pseudocosts following the shifted horizon (docs/modebb.md)."""
    return ModeBBBackend(shift=len(mode_groups(ctrl.mpc)) // ctrl.mpc.horizon)


def case(name: str, steps: int):
    """``(problem, controller spec, horizon, reference, plant, x0, steps)`` of a named case."""
    if name == "syn":
        from mmps.mpc import HybridPlant
        from mmps.mpc.synthetic import synthetic_problem

        p = synthetic_problem(modes=(4, 4), constraint_modes=(2, 2), seed=1, steps=min(steps, 10))
        plant = HybridPlant(p, p.hybrid_models["SYN"], list(p.hybrid_constraints.values()))
        return p, p.controllers["SYN"], 10, p.mpc.reference, plant, p.mpc.initial_state, min(steps, 10)
    from mmps.bench.runner import maneuver_reference, problem_and_system
    from mmps.mpc import SystemPlant

    spec = str(ROOT / "specs" / "vehicle.yaml")
    problem, system = problem_and_system(spec)
    ref = maneuver_reference(spec, 2)
    horizon = int(name.removeprefix("tbmp"))
    return problem, problem.controllers["T-BMP"], horizon, ref, SystemPlant(system), ref.states[0], steps


def capture(problem, ctrl, ref, plant, x0, steps):
    """The fast preset's closed loop; per step the tightened model data, the MIP start, the options."""
    from mmps.mpc import closed_loop

    backend, rec = ctrl.backend, Recorder()
    ctrl.backend = rec
    closed_loop(problem, ctrl, plant, ref, steps, x0=x0)
    ctrl.backend = backend
    return rec.shots


def replay(ctrl, shots, time_limit: float, rounds: int):
    """Both back ends on every recorded step, interleaved; ``{path: [(wall s, CPU s, Solution), ...]}``."""
    a = ctrl.model
    groups = mode_groups(ctrl.mpc)
    bb = ModeBB(a, groups, 1, len(groups) // ctrl.mpc.horizon)
    out = {"highs": [], "modebb": []}
    for _ in range(rounds):
        for shot in shots:
            for k in KEYS:
                getattr(a, k)[:] = shot[k]
            t0, c0 = time.perf_counter(), time.process_time()
            h = highs.solve(a, replace(shot["options"], time_limit=time_limit), shot["start"])
            out["highs"].append((time.perf_counter() - t0, time.process_time() - c0, h))
            t0, c0 = time.perf_counter(), time.process_time()
            m = bb.solve(shot["start"], ModeBBOptions(time_limit=time_limit))
            out["modebb"].append((time.perf_counter() - t0, time.process_time() - c0, m))
    return out


def rows(name: str, res) -> list[str]:
    lines = []
    both = [(h, m) for (_, _, h), (_, _, m) in zip(res["highs"], res["modebb"], strict=True)
            if h.status == m.status == "optimal"]
    diff = max((abs(h.objective - m.objective) / max(1.0, abs(h.objective)) for h, m in both), default=float("nan"))
    for path, runs in res.items():
        t = 1e3 * np.array([s for s, _, _ in runs])
        c = 1e3 * np.array([s for _, s, _ in runs])
        proven = sum(sol.status == "optimal" for _, _, sol in runs)
        nodes = np.median([sol.nodes for _, _, sol in runs])
        lines.append(f"| {name} | {path} | {np.median(t):.1f} | {np.percentile(t, 95):.1f} | {t.max():.1f} | "
                     f"{np.median(c):.1f} | {np.percentile(c, 95):.1f} | {proven}/{len(runs)} | {nodes:.0f} | "
                     f"{diff:.1e} |")
    return lines


#: one-lever changes against the defaults (``--ablation``)
ABLATION = {"defaults": {}, "fractional branching": {"branching": "fractional"},
            "no parent basis": {"parent_basis": False}, "no root basis": {"root_basis": False},
            "no dual bounds": {"dual_bounds": False}, "no reduced-cost fixing": {"reduced_cost_fixing": False},
            "pseudocosts not shifted": {"shift": 0}, "full node LP (not reduced)": {"reduce": False},
            "no aggregation": {"aggregate": False}, "no l1 split": {"split": False},
            "no complements": {"complement": False}, "no row merge": {"merge": False},
            "pseudocosts not decayed": {"decay": 1.0}}


def ablation_rows(label: str, ctrl, shots, time_limit: float, names=None) -> list[str]:
    """modebb with one lever changed, on the recorded steps (a fresh ``ModeBB`` per lever set, steps in
    order, the lever sets interleaved step by step so that they share the machine's load); nodes, LPs
    and simplex iterations summed over the steps (these do not depend on the machine's speed).
    ``names``: the rows of ``ABLATION`` to run (all if ``None``)."""
    groups = mode_groups(ctrl.mpc)
    a = ctrl.model
    sets = {name: dict(levers) for name, levers in ABLATION.items() if names is None or name in names}
    bbs = {name: ModeBB(a, groups, 1, levers.pop("shift", len(groups) // ctrl.mpc.horizon),
                        levers.pop("decay", PSEUDOCOST_DECAY)) for name, levers in sets.items()}
    t, sols = {name: [] for name in sets}, {name: [] for name in sets}
    for shot in shots:
        for k in KEYS:
            getattr(a, k)[:] = shot[k]
        for name, levers in sets.items():
            c0 = time.process_time()
            sols[name].append(bbs[name].solve(shot["start"], ModeBBOptions(time_limit=time_limit, **levers)))
            t[name].append(time.process_time() - c0)
    out = []
    for name in sets:
        c, ss = 1e3 * np.array(t[name]), sols[name]
        out.append(f"| {label} | {name} | {np.median(c):.1f} | {np.percentile(c, 95):.1f} | {c.sum():.0f} | "
                   f"{sum(s.status == 'optimal' for s in ss)}/{len(ss)} | {sum(s.nodes for s in ss)} | "
                   f"{sum(s.info['lps'] for s in ss)} | {sum(s.info['iterations'] for s in ss)} |")
    return out


def closed_loop_rows(name: str, problem, spec, horizon, ref, plant, x0, steps, time_limit) -> list[str]:
    """The fast preset with HiGHS and with modebb as its back end, stepped on the same states (the HiGHS
    loop's), interleaved."""
    a = HybridController(problem, spec, horizon, time_limit=time_limit, mip_gap=1e-9)
    b = HybridController(problem, spec, horizon, time_limit=time_limit, mip_gap=1e-9)
    b.backend = modebb_backend(b)
    ta, tb, sa, sb, diff = [], [], [], [], 0.0
    x = np.asarray(x0, float)
    for k in range(steps):
        w = ref.window(k, horizon)
        t0 = time.perf_counter()
        ra = a.step(k, x, w)
        ta.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        rb = b.step(k, x, w)
        tb.append(time.perf_counter() - t0)
        sa.append(ra.status)
        sb.append(rb.status)
        if ra.status == rb.status == "optimal":
            diff = max(diff, abs(ra.objective - rb.objective) / max(1.0, abs(ra.objective)))
        if not ra.u.size:
            break
        x = plant.step(k, x, ra.u)
    out = []
    for path, t, s in (("fast (HiGHS)", ta, sa), ("fast + modebb", tb, sb)):
        t = 1e3 * np.array(t)
        out.append(f"| {name} | {path} | {np.median(t):.1f} | {np.percentile(t, 95):.1f} | {t.max():.1f} | - | - | "
                   f"{s.count('optimal')}/{len(s)} | - | {diff:.1e} |")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", default="tbmp10,tbmp20,syn", help="tbmp<Np> (T-BMP, maneuver 2) and/or syn")
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--rounds", type=int, default=1, help="replays of the recorded steps")
    ap.add_argument("--time-limit", type=float, default=5.0, help="per step and back end (s)")
    ap.add_argument("--closed-loop", action="store_true")
    ap.add_argument("--ablation", action="store_true", help="modebb's levers one at a time on the recorded steps")
    ap.add_argument("--levers", help="with --ablation: only these rows (comma-separated names of ABLATION)")
    args = ap.parse_args(argv)
    unknown = set() if args.levers is None else set(args.levers.split(",")) - set(ABLATION)
    if unknown:
        ap.error(f"--levers: unknown rows {sorted(unknown)}; known: {', '.join(ABLATION)}")
    from importlib.metadata import version

    print(f"# modebb vs HiGHS on the same per-step MILPs: maneuver 2, time limit {args.time_limit} s per step, "
          f"1 thread, HiGHS {version('highspy')}\n")
    print("| case | back end | median ms | p95 ms | max ms | CPU median ms | CPU p95 ms | proven | nodes (median) | "
          "max rel. objective diff |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    recorded = []
    for name in [c for c in args.cases.split(",") if c]:
        problem, spec, horizon, ref, plant, x0, steps = case(name, args.steps)
        label = f"{'SYN 4+4' if name == 'syn' else 'T-BMP'} Np={horizon}"
        ctrl = HybridController(problem, spec, horizon, time_limit=args.time_limit, mip_gap=1e-9)
        shots = capture(problem, ctrl, ref, plant, x0, steps)
        recorded.append((label, ctrl, shots))
        for line in rows(label, replay(ctrl, shots, args.time_limit, args.rounds)):
            print(line, flush=True)
        if args.closed_loop:
            for line in closed_loop_rows(label + " loop", problem, spec, horizon, ref, plant, x0, steps,
                                         args.time_limit):
                print(line, flush=True)
    if args.ablation:
        print("\n## modebb's levers, one at a time (CPU ms; nodes, LPs, simplex iterations summed over the steps)\n")
        print("| case | levers | CPU median ms | CPU p95 ms | CPU sum ms | proven | nodes | LPs | simplex iterations |")
        print("|---|---|---|---|---|---|---|---|---|")
        for label, ctrl, shots in recorded:
            for line in ablation_rows(label, ctrl, shots, args.time_limit,
                                      None if args.levers is None else args.levers.split(",")):
                print(line, flush=True)
    load = os.getloadavg()
    print(f"\nload average {load[0]:.1f} / {load[1]:.1f} on {os.cpu_count()} cores at the end")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
