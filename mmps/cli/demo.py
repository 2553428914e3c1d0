"""``mmps demo [SPEC]``: one example end to end, in seconds.

Validate the spec, compile its first MILP controller (binary count against the paper's formula,
big-M range), solve the MPC problem once with HiGHS and once with SCIP (the two optima must agree),
then run a short closed loop on the spec's own plant and print the metrics. The default spec is the
Bemporad-Morari PWA example shipped in ``examples/``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from mmps.cli.common import check_model, count, fail
from mmps.errors import MmpsError

DEFAULT_SPEC = Path("examples") / "bemporad_morari.yaml"


def register(subparsers) -> None:
    p = subparsers.add_parser("demo", help="run one example end to end: compile, solve (HiGHS and SCIP), closed loop",
                              description=__doc__.split("\n\n")[1].replace("\n", " "))
    p.add_argument("spec", nargs="?", type=Path, default=None,
                   help=f"spec YAML with a milp controller (default: {DEFAULT_SPEC})")
    p.add_argument("--steps", type=count, default=None, help="closed-loop steps (default: the spec's mpc: steps)")
    p.set_defaults(run=run)


def default_spec() -> Path:
    for base in (Path.cwd(), Path(__file__).resolve().parents[2]):
        if (base / DEFAULT_SPEC).is_file():
            return base / DEFAULT_SPEC
    raise MmpsError(f"the built-in example {DEFAULT_SPEC} is not here; pass a spec: mmps demo SPEC")


#: seconds each solver gets for the demo's one MPC problem
TIME_LIMIT = 30.0
NAMES = {"highs": "HiGHS", "scip": "SCIP"}


def verdict(sols: dict, big_m: float) -> str | None:
    """Why the two solvers' answers cannot be trusted (a solve outcome: exit 1): an error, one infeasible
    while the other finds a point, or two different optima; ``None`` when both proved the same optimum or
    a time limit stopped one (then nothing is compared)."""
    if any(sol.status.startswith("time_limit") for sol in sols.values()):
        return None  # not a disagreement: the caller says which solver stopped at the time limit
    broken = [s for s, sol in sols.items() if sol.status == "error"]
    if broken:
        return f"{NAMES[broken[0]]} failed: {sols[broken[0]].message}"
    found = {s: sol for s, sol in sols.items() if sol.has_solution}
    fix = f"the model is numerically fragile (largest big-M {big_m:.3g}): rescale the variables or tighten the bounds"
    if len(found) == 1:
        (s, sol), = found.items()
        other = next(o for o in sols if o != s)
        return (f"{NAMES[other]} says infeasible while {NAMES[s]} finds a point with objective {sol.objective:.6g}; "
                f"{fix}")
    if not found:
        return "both solvers say the MPC problem is infeasible at the spec's initial state"
    a, b = (found[s].objective for s in ("highs", "scip"))
    if abs(a - b) > 1e-6 * max(1.0, abs(a)):
        return f"HiGHS and SCIP disagree on the optimum ({a:.9g} vs {b:.9g}); {fix}"
    return None


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from mmps.encode.compile import compile_mpc
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller, make_plant
    from mmps.solvers import SolveOptions, solve
    from mmps.solvers.quiet import silence_stdout
    from mmps.spec import load

    path = args.spec or default_spec()
    problem = load(path)
    milp = [n for n, c in problem.controllers.items() if c.target == "milp"]
    if not milp:
        raise MmpsError(f"{path}: the demo needs a controller with target: milp; the spec declares "
                        f"{sorted(problem.controllers) or 'none'}")
    name = milp[0]
    print(f"spec        {path}  ({problem.name}: states {problem.state_names}, inputs {problem.input_names})")

    with silence_stdout():
        mpc, sel = compile_mpc(problem, controller=name)
    model = mpc.model
    binaries = model.num_integers
    m_values = np.asarray(mpc.big_m_values(), float)
    print(f"compile     controller {name}: milp, Np={mpc.horizon}, {model.num_cols} variables, "
          f"{binaries} binaries (paper's formula: {mpc.binaries_expected}), {model.num_rows} rows, "
          f"big-M in [{m_values.min():.3g}, {m_values.max():.3g}]")

    check_model(mpc, f"controller {name}", "demo")
    with silence_stdout():
        sols = {s: solve(model, s, SolveOptions(time_limit=TIME_LIMIT)) for s in ("highs", "scip")}
    for s, sol in sols.items():
        print(f"solve       {s:5s}: {sol.status}, objective {sol.objective:.6g}, {sol.time * 1e3:.1f} ms")
    limited = [NAMES[s] for s, sol in sols.items() if sol.status.startswith("time_limit")]
    if limited:
        print(f"compare     not compared: {', '.join(limited)} stopped at the {TIME_LIMIT:g} s time limit "
              "(no proven optimum)")
    problem_text = verdict(sols, float(m_values.max()))
    if problem_text is not None:
        return fail("demo", problem_text, 1)
    first = sols["highs"]
    if first.has_solution:
        u = mpc.inputs_of(first.x)
        print(f"plan        u(0..{mpc.horizon - 1}) = {np.array2string(np.asarray(u).ravel(), precision=4)}")

    with silence_stdout():
        controller = make_controller(problem, name)
        plant = make_plant(problem)
        result = closed_loop(problem, controller, plant, steps=args.steps)
    m = result.metrics
    print(f"closed loop {len(result.records)} steps on the spec's plant: tracking error mean {m['error_mean']:.3g} %, "
          f"max {m['error_max']:.3g} %; step time median {m['time_median'] * 1e3:.1f} ms, "
          f"p95 {m['time_p95'] * 1e3:.1f} ms; fallbacks {m['fallbacks']}, violations {m['violations']}, "
          f"model builds {result.builds}")
    print(f"final state {np.array2string(result.states[-1], precision=4)}, "
          f"reference {np.array2string(result.reference[-1], precision=4)}")
    return 0
