"""``mmps maneuvers SPEC``: the reference maneuvers shipped with a spec, as the paper's Table II (ours
next to the paper's), and with ``--plot DIR`` the paper's Figure 1 for them."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from mmps.cli.common import output_dir
from mmps.errors import MmpsError


def register(subparsers) -> None:
    p = subparsers.add_parser("maneuvers", help="table (ours vs paper) and figures of the reference maneuvers",
                              description=__doc__)
    p.add_argument("spec", help="the vehicle spec (e.g. specs/vehicle.yaml)")
    p.add_argument("--dir", default=None, help="directory of maneuver-<n>.csv (default: maneuvers/ next to the spec)")
    p.add_argument("--plot", metavar="DIR", default=None, help="write gg.png, beta_r.png, kamm.png, states.png, "
                   "inputs.png into DIR")
    p.add_argument("--json", action="store_true", help="print the table as JSON")
    p.set_defaults(run=run)


def _fmt(span, digits: int = 2) -> str:
    return f"{span[0]:.{digits}f}-{span[1]:.{digits}f}"


def run(args: argparse.Namespace) -> int:
    from mmps.spec import load
    from mmps.system import System
    from mmps.system.maneuvers import MANEUVERS, csv_metrics, maneuver_path, read_csv

    folder = output_dir(args.plot, "--plot") if args.plot else None  # checked before any work
    problem = load(args.spec)
    system = System.from_problem(problem)
    missing = [o for o in ("gg_ratio", "beta_r", "kamm_f", "kamm_r", "a_x", "a_y", "beta", "F_yf", "F_yr")
               if o not in system.output_names]
    if missing:
        raise MmpsError(f"{args.spec}: the maneuver table needs the outputs {missing}; "
                        "declare them under 'outputs:' as in specs/vehicle.yaml")
    directory = Path(args.dir) if args.dir else Path(args.spec).parent / "maneuvers"
    rows = {}
    for n, m in MANEUVERS.items():
        path = maneuver_path(directory, n)
        if not path.is_file():
            raise MmpsError(f"{path}: no such maneuver file; regenerate with `python scripts/make_maneuvers.py`")
        rows[n] = {"name": m.name, "ours": csv_metrics(system, path),
                   "paper": {"vx_kmh": m.vx_kmh, "gg": m.gg, "beta_r": m.beta_r, "kamm": m.kamm}}
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        print(f"{'No.':<4}{'maneuver':<24}{'vx km/h':>14}{'g-g':>22}{'beta-r':>22}{'Kamm':>22}")
        print(f"{'':<28}{'ours / paper':>14}" + f"{'ours / paper':>22}" * 3)
        for n, row in rows.items():
            o, p = row["ours"], row["paper"]
            cells = [f"{_fmt(o[k])} / {_fmt(p[k], 1)}" for k in ("gg", "beta_r", "kamm")]
            vx = f"{o['vx_kmh']:.1f} / {p['vx_kmh']:.0f}"
            print(f"{n:<4}{row['name']:<24}{vx:>14}" + "".join(f"{c:>22}" for c in cells))
    if args.plot:
        from mmps.system.plots import plot_maneuvers

        runs = {}
        for n in MANEUVERS:
            t, X, U = read_csv(maneuver_path(directory, n))
            Y = system.outputs_np(X, U)
            d = {"t": t, **{k: X[:, i] for i, k in enumerate(system.state_names)},
                 **{k: U[:, i] for i, k in enumerate(system.input_names)},
                 **{k: Y[:, i] for i, k in enumerate(system.output_names)}}
            runs[n] = d
        before = {p for p in folder.iterdir() if p.is_file()}
        for path in plot_maneuvers(runs, folder):
            print(f"{'replaced' if path in before else 'wrote'} {path}")
    return 0
