"""``mmps solve SPEC``: solve one MPC problem of a spec and print the plan.

Prints the input sequence, the objective, the status, the active modes per step and the time; with
``--json`` one JSON object. Exit 0 with a solution, 1 without one (infeasible, limit, error), 2 on a
bad spec or option.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import sys

import numpy as np

from mmps.cli.common import check_model, count, gap, seconds
from mmps.cli.compile import add_selection_args, build
from mmps.cli.simulate import add_preset_arguments, stage_options
from mmps.errors import MmpsError

#: seconds; a big MILP otherwise runs for minutes without a word
DEFAULT_TIME_LIMIT = 60.0
#: the back ends' options that print their log
VERBOSE = {"highs": ("highs_options", {"output_flag": True}), "scip": ("scip_options", {"display/verblevel": 4})}


def register(subparsers) -> None:
    p = subparsers.add_parser("solve", help="solve one MPC problem of a spec and print the plan",
                              description="Compile and solve the MPC problem at the spec's initial state "
                                          "(or --x0) and print the input sequence, objective, status, active modes.")
    add_selection_args(p)
    p.add_argument("--solver", choices=["highs", "scip", "gurobi", "ipopt", "modebb"], default=None,
                   help="default: the controller's solver, else modebb (milp; highs with --encoding log), scip "
                        "(miqcp), ipopt (nlp)")
    p.add_argument("--x0", nargs="+", default=None, metavar="V",
                   help="initial state: one number per state in order, or NAME=VALUE pairs")
    p.add_argument("--time-limit", type=seconds, default=DEFAULT_TIME_LIMIT,
                   help=f"seconds (default {DEFAULT_TIME_LIMIT:g}; the status says when it was hit)")
    p.add_argument("--verbose", action="store_true", help="show the MIP solver's log (HiGHS, SCIP)")
    p.add_argument("--mip-gap", type=gap, default=None, help="relative MIP gap")
    p.add_argument("--threads", type=count, default=None)
    add_preset_arguments(p)
    p.set_defaults(run=run)


def parse_x0(tokens: list[str] | None, names: list[str], box=None):
    """The initial state from ``--x0`` tokens, checked inside the state box ``(lo, hi)`` when given."""
    x0 = _x0(tokens, names)
    if x0 is not None and box is not None:
        for name, v, lo, hi in zip(names, x0, *box, strict=True):
            if not np.isfinite(v) or not lo <= v <= hi:
                raise MmpsError(f"--x0: {name} = {v:g} is outside the state box [{lo:g}, {hi:g}]; the MPC problem "
                                "cannot start there")
    return x0


def _x0(tokens: list[str] | None, names: list[str]):
    if tokens is None:
        return None
    values: dict[str, float] = {}
    plain: list[float] = []
    for t in tokens:
        key, sep, val = t.partition("=")
        try:
            if sep:
                if key not in names:
                    raise MmpsError(f"--x0: unknown state {key!r}; the states are {names}")
                values[key] = float(val)
            else:
                plain.append(float(t))
        except ValueError:
            raise MmpsError(f"--x0: {t!r} is not a number or NAME=NUMBER") from None
    if plain and values:
        raise MmpsError("--x0: give either one number per state or NAME=VALUE pairs, not both")
    if plain:
        if len(plain) != len(names):
            raise MmpsError(f"--x0: expected {len(names)} numbers (states {names}), got {len(plain)}")
        return np.array(plain)
    missing = [n for n in names if n not in values]
    if missing:
        raise MmpsError(f"--x0: missing states {missing}")
    return np.array([values[n] for n in names])


def run(args: argparse.Namespace) -> int:
    from mmps.encode.compile import initial_state, reference_window, select
    from mmps.encode.mpc import size_warning
    from mmps.solvers import Solution, backend, check_capabilities, default_solver
    from mmps.solvers.quiet import silence_stdout
    from mmps.spec import load
    from mmps.spec.limits import check_horizon

    with contextlib.nullcontext() if args.verbose else silence_stdout():
        spec = load(args.spec)
        x0 = parse_x0(args.x0, spec.state_names, ([v.lo for v in spec.states], [v.hi for v in spec.states]))
        sel = select(spec, args.target, args.controller)
        if sel.target == "nlp" and args.mip_gap is not None:
            raise MmpsError("--mip-gap does not apply to target nlp: an NLP has no MIP gap")
        if sel.target == "nlp":
            problem, compiled, sel, horizon = build(args, x0)
        else:
            problem = spec
            horizon = hybrid_horizon(problem, args)
            check_horizon(problem, sel.controller, horizon, "--horizon")
            hard = size_warning(sel.model, sel.constraints, horizon, args.encoding)
            if hard:
                print(f"warning: {hard}", file=sys.stderr)
        if sel.target == "nlp" and (args.budget is not None or stage_options(args) or args.preset != "fast"):
            raise MmpsError("--preset, --budget, --integer-horizon and --stage choose how a hybrid controller solves "
                            "its MILP / MIQCP; this is an NLP")
        solver = args.solver or sel.solver or default_solver(sel.target, args.encoding)
        mod = backend(solver)
        if sel.target == "nlp":
            check_capabilities(solver, mod.CAPABILITIES, integer=False, quadratic=False, nonlinear=True,
                               target="nlp")
            x0v = x0 if x0 is not None else initial_state(problem)
            if x0v is None:
                raise MmpsError("no initial state: give --x0 or declare mpc: initial_state: in the spec")
            xref = reference_window(problem, horizon)
            if xref is None:
                xref = np.tile(x0v, (horizon, 1))
            ctrl = compiled.info.get("controller")
            if ctrl is not None:  # NL-1 / NL-5: the controller's own starts
                step = ctrl.solve(0, x0v, xref, None)
                ok = step.u_plan.size > 0
                sol = Solution(status=step.status, x=np.zeros(0) if ok else None, objective=step.objective,
                               time=step.solve_time, solver=ctrl.method, message=step.message)
                X = np.vstack([x0v[None], step.x_plan]) if ok else None
                U = step.u_plan if ok else None
            else:
                sol = mod.solve(compiled, x0v, xref, time_limit=args.time_limit)
                X = compiled.states_of(sol.x, x0v) if sol.x is not None else None
                U = compiled.inputs_of(sol.x) if sol.x is not None else None
            modes = None
        else:  # the controller resolves the back end as in a closed loop: --solver, the preset, the spec
            if args.solver:
                check_capabilities(solver, mod.CAPABILITIES, integer=True, quadratic=sel.target == "miqcp",
                                   nonlinear=False, target=sel.target)
            sol, X, U, modes, big_m = solve_hybrid(problem, sel, horizon, args.solver, x0, args)
            solver = sol.solver
    extra = {} if sel.target == "nlp" else {"preset": args.preset, "big_m": big_m}
    out = {"spec": problem.name, "target": sel.target, "solver": solver, "controller": sel.controller,
           "model": "nonlinear" if sel.nonlinear else sel.model.name, "horizon": horizon, "status": sol.status,
           "objective": None if not np.isfinite(sol.objective) else sol.objective,
           "gap": None if not np.isfinite(sol.gap) else sol.gap, "time": sol.time, "nodes": sol.nodes,
           "inputs": None if U is None else U.tolist(), "states": None if X is None else X.tolist(),
           "input_names": problem.input_names, "state_names": problem.state_names,
           "active_modes": None if modes is None else [{k: list(v) if isinstance(v, tuple) else v
                                                        for k, v in step.items()} for step in modes],
           "message": sol.message} | extra
    if args.json:
        print(json.dumps(out))
    else:
        print(format_result(out))
    return 0 if sol.has_solution else 1


def hybrid_horizon(problem, args) -> int:
    if args.horizon is not None:
        if args.horizon < 1:
            raise MmpsError(f"--horizon must be a positive integer, got {args.horizon}")
        return int(args.horizon)
    if problem.mpc is None:
        raise MmpsError("no horizon: give --horizon N or declare mpc: horizon: in the spec")
    return int(problem.mpc.horizon)


def solve_hybrid(problem, sel, horizon: int, solver: str | None, x0, args):
    """One step of the hybrid controller of the selection (the preset's stages; ``solver`` overrides
    the preset's and the spec's back end): ``(solution, X, U, modes per step, {"declared": M range
    over the declared box, "solved": M range of the solved model})``."""
    from mmps.encode.compile import initial_state, reference_window
    from mmps.mpc.hybrid import HybridController
    from mmps.spec.problem import ControllerSpec

    spec = ControllerSpec(sel.controller or "solve", sel.model.name, tuple(c.name for c in sel.constraints),
                          sel.target, sel.solver)
    options = {k: v for k, v in (("time_limit", args.time_limit), ("mip_gap", args.mip_gap),
                                 ("threads", args.threads), ("solver", solver)) if v is not None}
    ctrl = HybridController(problem, spec, horizon, preset=args.preset, budget=args.budget, encoding=args.encoding,
                            **options, **stage_options(args))
    if getattr(args, "verbose", False) and ctrl.solver in VERBOSE:  # the solver's log, over the preset's options
        key, value = VERBOSE[ctrl.solver]
        ctrl.options = dataclasses.replace(ctrl.options, **{key: {**(getattr(ctrl.options, key) or {}), **value}})
    x0 = initial_state(problem) if x0 is None else x0
    if x0 is None:
        raise MmpsError("no initial state: give --x0 or declare mpc: initial_state: in the spec")
    ref = reference_window(problem, horizon)
    ctrl.mpc.set_initial_state(x0)
    check_model(ctrl.mpc, f"controller {sel.controller}" if sel.controller else "the model", "solve",
                solved=None if ctrl.scaler is None else ctrl.scaler.refresh())
    declared = _m_range(ctrl.mpc.big_m_values())
    step = ctrl.solve(0, np.asarray(x0, float), np.tile(x0, (horizon, 1)) if ref is None else ref, None)
    ok = step.u_plan.size > 0
    from mmps.solvers import Solution

    sol = Solution(status=step.status, x=np.zeros(0) if ok else None, objective=step.objective, gap=step.gap,
                   time=step.solve_time, nodes=int(step.info.get("nodes", 0)), solver=ctrl.solver, message=step.message)
    X = np.vstack([np.asarray(x0, float)[None], step.x_plan]) if ok else None
    U = step.u_plan if ok else None
    modes = [{name: per_step[k] for name, per_step in step.modes.items()} for k in range(horizon)] if ok else None
    return sol, X, U, modes, {"declared": declared, "solved": _m_range(ctrl.mpc.big_m_values())}


def _m_range(M) -> dict:
    M = np.asarray(M, float)
    return {"min": float(M.min()) if M.size else 0.0, "max": float(M.max()) if M.size else 0.0}


def format_result(out: dict) -> str:
    lines = [f"{out['spec']}: {out['target']} with {out['solver']}, horizon {out['horizon']}: {out['status']}"
             f" ({out['message']}) in {out['time']:.3f} s"]
    if out["objective"] is not None:
        gap = f", gap {out['gap']:.2g}" if out["gap"] is not None else ""
        lines.append(f"  objective {out['objective']:.6g}{gap}, nodes {out['nodes']}")
    if out["inputs"] is not None:
        lines.append(f"  k  {'  '.join(f'{n:>10}' for n in out['input_names'])}  | modes")
        for k, u in enumerate(out["inputs"]):
            modes = ""
            if out["active_modes"] is not None:
                modes = " ".join(f"{n}={v}" for n, v in out["active_modes"][k].items())
            lines.append(f"  {k:<2} {'  '.join(f'{v:10.4g}' for v in u)}  | {modes}")
    return "\n".join(lines)
