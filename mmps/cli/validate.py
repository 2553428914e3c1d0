"""``mmps validate SPEC``: load and check a spec, print a one-line summary (exit 0) or the error (exit 2)."""

from __future__ import annotations

import argparse

from mmps.spec import EllipsoidConstraint, Problem, load


def register(subparsers) -> None:
    p = subparsers.add_parser("validate", help="check a spec file and summarize it",
                              description="Load and check a spec; print a one-line summary or a clear error.")
    p.add_argument("spec", help="the spec YAML file")
    p.set_defaults(run=run)


def summary(p: Problem) -> str:
    """One line: states, inputs, model, hybrid functions and their mode counts, controllers."""
    parts = [f"{p.name}: {len(p.states)} states ({', '.join(p.state_names)})",
             f"{len(p.inputs)} inputs ({', '.join(p.input_names)})"]
    if p.model is not None:
        m = p.model
        timing = f", t_sc {m.sample_time:g} s, {m.substeps} substeps" if m.kind == "continuous" else ""
        parts.append(f"model {m.kind}{timing}")
    if p.definitions:
        parts.append(f"{len(p.definitions)} definitions")
    if p.constraints:
        parts.append(f"{len(p.constraints)} constraints")
    for name, hm in p.hybrid_models.items():
        modes = " ".join(f"{s} {a}+{b}" for s, (a, b) in hm.modes.items())
        parts.append(f"hybrid model {name} (modes {modes})")
    for name, f in p.model_families.items():
        modes = " ".join(f"{s} {a}+{b}" for s, (a, b) in f.modes.items())
        edges = ", ".join(f"{e:g}" for e in f.bands)
        parts.append(f"hybrid model family {name} ({len(f.members)} members by {f.select} at [{edges}], modes {modes})")
    for name, c in p.hybrid_constraints.items():
        if isinstance(c, EllipsoidConstraint):
            parts.append(f"hybrid constraint {name} ({c.union.count} ellipsoids)")
        else:
            a, b = c.modes
            parts.append(f"hybrid constraint {name} (modes {a}+{b})")
    if p.controllers:
        parts.append(f"controllers {', '.join(p.controllers)}")
    if p.mpc is not None:
        lags = p.mpc.actuator_lags
        parts.append(f"mpc Np={p.mpc.horizon}, {p.mpc.steps} steps"
                     + (", actuator lags " + ", ".join(f"{u} {t:g} s" for u, t in lags.items()) if lags else ""))
    return "; ".join(parts)


def run(args: argparse.Namespace) -> int:
    problem = load(args.spec)
    print(f"ok {summary(problem)}")
    return 0
