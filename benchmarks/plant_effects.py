"""Which effect of the higher-fidelity plant limits the controllers (issue 17): the validation closed loops on
that plant as it is and with its effects switched off one at a time.

The plant (``specs/highfidelity.yaml``) differs from the single-track model every controller predicts with by
its actuators (a steering lag and rate limit, lagged axle forces), its load transfer (CoG height, lagged behind
the accelerations) and its tires (a combined-slip Magic Formula on four wheels). Each variant below replaces
parameter values of the plant; every loop's reference is regenerated on that variant, as the validation's
references are on the plant itself (:func:`controller_choice.plant_reference`). A controller whose error falls
when an effect goes is limited by that effect; what stays is the tires' share and the controller's own::

    python benchmarks/plant_effects.py                                       # NL-1, NL-1 + offset, the hf choice
    python benchmarks/plant_effects.py --controllers NL-1,UF-BMP+offset --rate-bounds delta=0.05 --json out.json
    python benchmarks/plant_effects.py --controllers NL-1+offset --rate-bounds delta=0.05 \\
        --actuator-lags delta=0.05,Fxf=0.08,Fxr=0.08 --variants "as is,no steering rate limit"
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

#: the plant variants: parameter values replaced (lags of 5 ms, one RK4 substep, stand in for none)
NO_LAGS = {"tau_delta": 0.005, "rate_delta": 100.0, "tau_F": 0.005}
NO_LOAD_TRANSFER = {"h": 0.0, "tau_lt": 0.005}
#: the steering lag kept, its rate limit gone: what a linear actuator prediction (``--actuator-lags``) misses
NO_RATE_LIMIT = {"rate_delta": 100.0}
VARIANTS = {"as is": {}, "no actuator lags": NO_LAGS, "no load transfer": NO_LOAD_TRANSFER,
            "neither": {**NO_LAGS, **NO_LOAD_TRANSFER}, "no steering rate limit": NO_RATE_LIMIT}


def run(spec: str, controllers: list[str], variants: dict[str, dict], per_maneuver: int, seed: int,
        rate_bounds: str | None, rate_weights: str | None, steps: int = 40, horizon: int = 10,
        actuator_lags: str | None = None) -> dict:
    """Per variant and controller the mean tracking error (%) of every validation loop, and its median CPU ms."""
    import numpy as np
    from controller_choice import plant_reference, validation_cases
    from model_accuracy import per_run, track, with_mpc_terms

    from mmps.bench.runner import problem_and_system

    problem, system = problem_and_system(spec)
    problem = with_mpc_terms(problem, rate_bounds, rate_weights, actuator_lags)
    cases, labels = validation_cases(system, per_maneuver, (seed,))
    out = {"cases": labels, "variants": {}}
    for vname, params in variants.items():
        refs = [plant_reference(spec, "high-fidelity", g, params) for _, g in cases]
        res = out["variants"][vname] = {"params": params, "controllers": {}}
        for c in controllers:
            build = per_run(problem, c, horizon, system)
            runs = [track(problem, build(), ref, spec, "high-fidelity", mu, steps, params)
                    for (mu, _), ref in zip(cases, refs, strict=True)]
            res["controllers"][c] = {"means": [r["mean"] for r in runs],
                                     "cpu_median_ms": float(np.median([r["cpu_median_ms"] for r in runs]))}
            print(line(vname, c, out["cases"], res["controllers"][c]), flush=True)
    return out


def line(vname: str, controller: str, cases: list[str], r: dict) -> str:
    """``variant | controller | mean of the nominal loops | of the mu 0.7 loops | per maneuver (nominal) | CPU``."""
    import numpy as np

    nominal = [e for e, c in zip(r["means"], cases, strict=True) if c.startswith("mu0")]
    offset = [e for e, c in zip(r["means"], cases, strict=True) if not c.startswith("mu0")]
    per = {}
    for e, c in zip(r["means"], cases, strict=True):
        if c.startswith("mu0"):
            per.setdefault(c.split()[1], []).append(e)
    cells = " ".join(f"{m} {np.mean(v):.2f}" for m, v in per.items())
    off = f"{np.mean(offset):.2f}" if offset else ""
    return f"| {vname} | {controller} | {np.mean(nominal):.2f} | {off} | {cells} | {r['cpu_median_ms']:.0f} ms |"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--controllers", default="NL-1,NL-1+offset,UF-BMP+offset+gain=0.25+decay=0.8",
                    help="comma-separated controller strings of model_accuracy.py (default %(default)s)")
    ap.add_argument("--variants", default=",".join(VARIANTS), help=f"of: {', '.join(VARIANTS)} (default: all)")
    ap.add_argument("--per-maneuver", type=int, default=3)
    ap.add_argument("--validation-seed", type=int, default=0)
    ap.add_argument("--rate-bounds", default=None, metavar="U=R,..")
    ap.add_argument("--rate-weights", default=None, metavar="U=W,..")
    ap.add_argument("--actuator-lags", default=None, metavar="U=TAU,..",
                    help="actuator time constants every controller predicts with (model_accuracy.py)")
    ap.add_argument("--json", default=None, metavar="FILE")
    args = ap.parse_args(argv)
    names = [v.strip() for v in args.variants.split(",")]
    unknown = [v for v in names if v not in VARIANTS]
    if unknown:
        raise SystemExit(f"--variants: {unknown[0]!r} is not one of {', '.join(VARIANTS)}")
    controllers = [c.strip() for c in args.controllers.split(",") if c.strip()]
    print("| plant | controller | mean %, nominal | mean %, mu 0.7 | nominal, per maneuver | median CPU |",
          "|---|---|---|---|---|---|", sep="\n", flush=True)
    out = run(args.spec, controllers, {v: VARIANTS[v] for v in names}, args.per_maneuver, args.validation_seed,
              args.rate_bounds, args.rate_weights, actuator_lags=args.actuator_lags)
    out.update(rate_bounds=args.rate_bounds, rate_weights=args.rate_weights, actuator_lags=args.actuator_lags)
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
