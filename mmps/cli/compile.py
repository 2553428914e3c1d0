"""``mmps compile SPEC --target milp|miqcp|nlp``: build the MPC problem once and print its size.

With ``--json`` one JSON object: ``target, horizon, variables, binaries, encoding, binaries_expected``
(the paper's formula from the mode counts; with ``--encoding log`` the logarithmic encoding's),
``constraints, modes`` (per state ``[P+, P-]``),
``constraint_modes`` (``[R+, R-]``) or ``ellipsoids`` (``n_e``), ``big_m {min, max}``, ``file``.
"""

from __future__ import annotations

import argparse
import json

from mmps.cli.common import check_model, claim, horizon, output_file, positive
from mmps.errors import EncodeError, MmpsError


def add_selection_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("spec", help="the spec YAML file")
    p.add_argument("--target", choices=["milp", "miqcp", "nlp"], default=None,
                   help="milp (big-M, MMPS constraints), miqcp (ellipsoid unions) or nlp (log-sum-exp smoothing); "
                        "default: the controller's target, else milp")
    p.add_argument("--horizon", type=horizon, default=None,
                   help="prediction horizon Np (default: the spec's mpc: horizon)")
    p.add_argument("--controller", default=None, help="use this controller's hybrid model and constraints")
    p.add_argument("--temperature", type=positive, default=None, help="log-sum-exp temperature T of the nlp target "
                   "(error at most T log P per max; default 0.01)")
    p.add_argument("--encoding", choices=["onehot", "log"], default="onehot",
                   help="mode choice of every max: one binary per mode (the paper's, default) or ceil(log2 P) "
                        "binaries (milp / miqcp)")
    p.add_argument("--json", action="store_true", help="print one JSON object (and nothing else) on stdout")


def register(subparsers) -> None:
    p = subparsers.add_parser("compile", help="compile the hybrid MPC problem (MILP / MIQCP / NLP) and report its size",
                              description="Build the MPC problem of a spec once and print its size; optionally "
                                          "write it as .mps or .lp.")
    add_selection_args(p)
    p.add_argument("-o", "--output", default=None, metavar="FILE.mps|FILE.lp", help="write the model to this file")
    p.add_argument("--show-m", action="store_true", help="print every big-M value and how it was computed")
    p.add_argument("--force", action="store_true", help="replace an existing -o file")
    p.set_defaults(run=run)


def build(args: argparse.Namespace, x0=None):
    """``(problem, compiled, selection, horizon)`` for the parsed arguments."""
    from mmps.encode.compile import DEFAULT_TEMPERATURE, compile_mpc, compile_nlp, select
    from mmps.spec import load
    from mmps.spec.limits import check_horizon

    problem = load(args.spec)
    first = select(problem, args.target, args.controller)
    target = first.target
    if args.temperature is not None and target != "nlp":
        raise MmpsError(f"--temperature does not apply to target {target}: it smooths the maxes of the nlp target")
    if getattr(args, "encoding", "onehot") != "onehot" and target == "nlp":
        raise MmpsError("--encoding does not apply to target nlp: it encodes the mode choice of milp / miqcp")
    if args.horizon is not None:
        check_horizon(problem, first.controller, args.horizon, "--horizon")
    if target == "nlp":
        sel = select(problem, "nlp", args.controller)
        if sel.nonlinear:  # NL-1 / NL-5 / NL-RTI: the controller builds its NLP and keeps its solvers
            from mmps.mpc.factory import make_controller

            ctrl = make_controller(problem, args.controller, args.horizon, jit=None)
            ctrl.nlp.info["controller"] = ctrl
            return problem, ctrl.nlp, sel, ctrl.nlp.horizon
        T = DEFAULT_TEMPERATURE if args.temperature is None else args.temperature
        compiled, sel = compile_nlp(problem, args.horizon, args.controller, temperature=T)
        return problem, compiled, sel, compiled.horizon
    compiled, sel = compile_mpc(problem, target, args.horizon, args.controller, x0=x0,
                                encoding=getattr(args, "encoding", "onehot"))
    return problem, compiled, sel, compiled.horizon


def run(args: argparse.Namespace) -> int:
    from mmps.encode.compile import summary
    from mmps.solvers.quiet import silence_stdout

    target = output_file(args.output) if args.output else None
    if target is not None:
        claim([target], args.force)
    with silence_stdout():
        problem, compiled, sel, horizon = build(args)
        if sel.target != "nlp":  # the summary lists the warnings; the limit holds before anything is written
            check_model(compiled, f"controller {sel.controller}" if sel.controller else "the model", "compile",
                        warn=False)
        path = None
        if target is not None:
            if sel.target == "nlp":
                raise EncodeError("an NLP cannot be written as .mps/.lp; use --target milp or --target miqcp")
            from mmps.solvers.export import export_model

            path = str(export_model(compiled.model, target))
            if not target.is_file():
                raise MmpsError(f"-o {target}: the writer reported no error but wrote no file")
        info = summary(problem, sel.target, horizon, sel, compiled, path)
    if args.json:
        print(json.dumps(info, indent=None, sort_keys=False))
        return 0
    print(format_summary(info))
    if args.show_m and sel.target != "nlp":
        print("big-M sources:")
        for line in compiled.m_sources():
            print(f"  {line}")
    return 0


def format_summary(info: dict) -> str:
    cons = ", ".join(info["hybrid_constraints"]) or "none"
    lines = [f"{info['spec']}: {info['target']} over horizon {info['horizon']}, model {info['model']}, "
             f"hybrid constraints {cons}" + (f" (controller {info['controller']})" if info["controller"] else "")]
    if info["modes"]:
        lines.append("  modes per state: " + ", ".join(f"{s} {p}+{m}" for s, (p, m) in info["modes"].items()))
    if info.get("constraint_modes"):
        cm = info["constraint_modes"].items()
        lines.append("  constraint modes: " + ", ".join(f"{n} {p}+{m}" for n, (p, m) in cm))
    if info.get("ellipsoids"):
        lines.append("  ellipsoids: " + ", ".join(f"{n} {k}" for n, k in info["ellipsoids"].items()))
    formula = f" (paper's formula: {info['binaries_expected']})" if info["target"] != "nlp" else ""
    lines.append(f"  variables {info['variables']}, binaries {info['binaries']}{formula}, "
                 f"constraints {info['constraints']}")
    if info.get("big_m"):
        bm, co = info["big_m"], info["coefficients"]
        lines.append(f"  big-M in [{bm['min']:.4g}, {bm['max']:.4g}], |matrix coefficients| in "
                     f"[{co['min']:.3g}, {co['max']:.3g}]")
    if info.get("temperature") is not None:
        lines.append(f"  log-sum-exp temperature {info['temperature']:g}")
    for w in info.get("warnings", []):
        lines.append(f"  warning: {w}")
    if info.get("file"):
        lines.append(f"  wrote {info['file']}")
    return "\n".join(lines)
