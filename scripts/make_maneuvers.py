"""Regenerate the reference maneuvers ``specs/maneuvers/maneuver-<n>.csv`` (deterministic).

    python scripts/make_maneuvers.py [--spec specs/vehicle.yaml] [--out specs/maneuvers]
    python scripts/make_maneuvers.py --tune 3     # re-run the offline search for maneuver 3's numbers
    python scripts/make_maneuvers.py --plant high-fidelity   # specs/maneuvers-hf/: no controller's model

The default (``--plant single-track``) drives the single-track model every prediction model is built
from: the "own-model" references. ``--plant high-fidelity`` drives the higher-fidelity plant
(``specs/highfidelity.yaml``) with the same input profiles (mmps.system.highfidelity.generate_reference).

The profiles and their numbers live in :data:`mmps.system.maneuvers.MANEUVERS`; generating drives the
plant with them (no randomness). ``--tune`` is how those numbers were found: a Nelder-Mead search over
the listed profile numbers minimizing the squared distance of (average vx / 10 km/h, the g-g, beta-r and
Kamm range ends) to the paper's Table II, with penalties for leaving the state/input box or the
constraint region (G > 1) anywhere in the 3.5 s. It prints the numbers to paste into MANEUVERS.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

from mmps.spec import loads
from mmps.system import System
from mmps.system.highfidelity import REFERENCE_DIR, generate_reference, make_plant
from mmps.system.maneuvers import MANEUVERS, generate, maneuver_path, write_csv

#: profile numbers the search may move, per maneuver
TUNABLE = {
    1: ["A", "Fb", "Fr", "tb", "vx0"],
    2: ["A", "Fb", "Fr", "vx0"],
    3: ["d1", "t1", "d2", "t2", "t3", "Fr1", "vx0"],
    4: ["d0", "d1", "Fb", "Fr0", "Fr1", "vx0"],
    5: ["d0", "d1", "Fb", "Fr0", "Fr1", "vx0"],
}


def _with(m, names, values):
    p = dict(m.p)
    vx0 = m.vx0
    for n, v in zip(names, values, strict=True):
        if n == "vx0":
            vx0 = float(v)
        else:
            p[n] = float(v)
    return dataclasses.replace(m, p=p, vx0=vx0)


def loss(system: System, m) -> float:
    try:
        g = generate(system, m)
    except Exception:  # a failed quasi-steady solve or a blown-up run: reject the point
        return 1e6
    tr = g.trajectory
    tb = g.table()
    if not np.all(np.isfinite(tr.states)):
        return 1e6
    err = ((tb["vx_kmh"] - m.vx_kmh) / 10.0) ** 2
    for key in ("gg", "beta_r", "kamm"):
        err += sum((a - b) ** 2 for a, b in zip(tb[key], getattr(m, key), strict=True))
    lo, hi = system.problem.lo, system.problem.hi
    Z = np.hstack([tr.states[:-1], tr.inputs])
    err += 100 * float(np.sum((np.maximum(0, Z - hi) ** 2 + np.maximum(0, lo - Z) ** 2) / (hi - lo) ** 2))
    err += 100 * float(np.sum(np.maximum(0, tr.constraint("G") - 0.999) ** 2))
    return err


def tune(system: System, number: int, start: dict[str, float] | None = None) -> None:
    from scipy.optimize import minimize

    m = MANEUVERS[number]
    names = TUNABLE[number]
    if start:
        unknown = sorted(set(start) - set(names))
        if unknown:
            raise SystemExit(f"--start: maneuver {number} tunes {names}, not {unknown}")
        m = _with(m, list(start), list(start.values()))
    x0 = np.array([m.vx0 if n == "vx0" else m.p[n] for n in names])
    typical = {"F": 1000.0, "d": 0.01, "A": 0.01, "t": 0.2, "T": 0.2, "v": 1.0}  # by the name's first letter
    scale = np.maximum(np.abs(x0), [typical[n[0]] for n in names])
    res = minimize(lambda s: loss(system, _with(m, names, s * scale)), x0 / scale, method="Nelder-Mead",
                   options={"maxfev": 400, "xatol": 1e-3, "fatol": 1e-5})
    best = _with(m, names, res.x * scale)
    print(f"maneuver {number}: loss {loss(system, m):.4g} -> {res.fun:.4g}")
    print({n: round(float(v), 4) for n, v in zip(names, res.x * scale, strict=True)})
    print(generate(system, best).table())


def _load_without_reference(path: str):
    """The spec, with its ``mpc:`` section dropped: that section names a reference CSV which this script
    writes, so regeneration must not depend on it."""
    import yaml

    data = yaml.safe_load(Path(path).read_text())
    data.pop("mpc", None)
    return loads(yaml.safe_dump(data, sort_keys=False), file=path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--spec", default="specs/vehicle.yaml")
    ap.add_argument("--out", default=None, help="directory of the CSVs (default: maneuvers/ next to the spec)")
    ap.add_argument("--tune", type=int, choices=sorted(MANEUVERS), help="search the profile numbers of one maneuver")
    ap.add_argument("--start", nargs="*", default=[], metavar="NAME=VALUE", help="start the search here (with --tune)")
    ap.add_argument("--plant", choices=["single-track", "high-fidelity"], default="single-track",
                    help="the model that generates the references (default: %(default)s, the own-model case)")
    args = ap.parse_args(argv)
    system = System.from_problem(_load_without_reference(args.spec))
    if args.tune:
        tune(system, args.tune, {k: float(v) for k, v in (s.split("=", 1) for s in args.start)})
        return 0
    hf = args.plant == "high-fidelity"
    default = REFERENCE_DIR if hf else "maneuvers"
    out = Path(args.out) if args.out else Path(args.spec).parent / default
    out.mkdir(parents=True, exist_ok=True)
    plant = make_plant(args.spec, system.problem) if hf else None
    for n, m in MANEUVERS.items():
        path = maneuver_path(out, n)
        own = generate(system, m).trajectory
        write_csv(path, generate_reference(plant, m, own.states[0]) if hf else own)
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
