"""``mmps demo [SPEC]``: one example end to end, in seconds.

Validate the spec, compile its first MILP controller (binary count against the paper's formula,
big-M range), solve the MPC problem once with HiGHS and once with SCIP (the two optima must agree),
then run a short closed loop on the spec's own plant and print the metrics. The default spec is the
Bemporad-Morari PWA example shipped in ``examples/``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from mmps.errors import MmpsError

DEFAULT_SPEC = Path("examples") / "bemporad_morari.yaml"


def register(subparsers) -> None:
    p = subparsers.add_parser("demo", help="run one example end to end: compile, solve (HiGHS and SCIP), closed loop",
                              description=__doc__.split("\n\n")[1].replace("\n", " "))
    p.add_argument("spec", nargs="?", type=Path, default=None,
                   help=f"spec YAML with a milp controller (default: {DEFAULT_SPEC})")
    p.add_argument("--steps", type=int, default=None, help="closed-loop steps (default: the spec's mpc: steps)")
    p.set_defaults(run=run)


def default_spec() -> Path:
    for base in (Path.cwd(), Path(__file__).resolve().parents[2]):
        if (base / DEFAULT_SPEC).is_file():
            return base / DEFAULT_SPEC
    raise MmpsError(f"the built-in example {DEFAULT_SPEC} is not here; pass a spec: mmps demo SPEC")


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

    with silence_stdout():
        sols = {s: solve(model, s, SolveOptions(time_limit=30.0)) for s in ("highs", "scip")}
    for s, sol in sols.items():
        print(f"solve       {s:5s}: {sol.status}, objective {sol.objective:.6g}, {sol.time * 1e3:.1f} ms")
    limited = [s for s, sol in sols.items() if sol.status.startswith("time_limit")]
    if limited:
        print(f"compare     not compared: {', '.join(limited)} stopped at the 30 s time limit (no proven optimum)")
    objs = [sol.objective for sol in sols.values() if sol.status == "optimal"]
    if len(objs) == 2 and abs(objs[0] - objs[1]) > 1e-6 * max(1.0, abs(objs[0])):
        raise MmpsError(f"HiGHS and SCIP disagree on the optimum ({objs[0]} vs {objs[1]})")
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
