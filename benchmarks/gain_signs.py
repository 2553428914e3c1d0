"""Does a fitted model respond to each input with the right sign? (issue 17: a check before closed loops)

For each hybrid model of a spec (a family: each member on its band of the selecting state), held-out T-grid
samples of the fit's domain (:meth:`mmps.fit.pipeline.FitContext.grid`, the member's band only) and, per state and
input, the % of them where the model's one-step change for a step of the input has another sign than the nonlinear
model's (:func:`mmps.fit.model.gain_sign_errors`). Two refits of UFG's high-speed member lost maneuver 4 in closed
loop with fit errors close to UG3's, and had the most wrong-signed steering gains on the yaw rate
(benchmarks/results/hf-choice/, round 13)::

    python benchmarks/gain_signs.py                      # every hybrid model and family of specs/vehicle.yaml
    python benchmarks/gain_signs.py --models UF,UFG --samples 2000
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def rows(spec: str, names: list[str] | None, samples: int, seed: int, share: float) -> list[dict]:
    """One row per model or family member: its name, band and ``{state: {input: wrong %}}``."""
    from mmps.fit.model import gain_sign_errors
    from mmps.fit.pipeline import FitContext, FitSettings, load_for_fit
    from mmps.spec import load

    problem = load(spec)
    ctx = FitContext(load_for_fit(spec), FitSettings())
    nx = len(problem.states)
    u_lo, u_hi = problem.lo[nx:], problem.hi[nx:]
    singles, families = problem.hybrid_models, problem.model_families
    names = names or [*singles, *families]
    unknown = [n for n in names if n not in singles and n not in families]
    if unknown:
        declared = ", ".join([*singles, *families])
        raise SystemExit(f"{spec}: no hybrid model or family {unknown[0]!r} (declared: {declared})")
    out = []
    for name in names:
        if name in singles:
            parts = [(name, None, singles[name], ctx)]
        else:
            fam = families[name]
            edges = [ctx.lo[fam.index], *fam.bands, ctx.hi[fam.index]]
            parts = [(f"{name}{i + 1}", (edges[i], edges[i + 1]), m,
                      ctx.band(fam.index, (edges[i], edges[i + 1]), (edges[i], edges[i + 1])))
                     for i, m in enumerate(fam.members)]
        for label, band, model, c in parts:
            Z = c.grid("T", samples, seed).Z
            signs = gain_sign_errors(model.outputs, Z, c.step, problem.state_names, problem.input_names, u_lo, u_hi,
                                     share)
            out.append({"model": label, "band": band, "n": len(Z), "wrong_pct": signs})
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--models", default=None, help="comma-separated hybrid models or families (default: all)")
    ap.add_argument("--samples", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=1000, help="of the T-grid samples (the fit's held-out seed)")
    ap.add_argument("--share", type=float, default=0.1, help="the input step, as a share of the input's range")
    args = ap.parse_args(argv)
    names = [n.strip() for n in args.models.split(",") if n.strip()] if args.models else None
    out = rows(args.spec, names, args.samples, args.seed, args.share)
    pairs = [(s, u) for s, d in out[0]["wrong_pct"].items() for u in d]
    print(f"# wrong-signed one-step responses, % of held-out T-grid points (input step {args.share:g} of its range)\n")
    print("| model | band | n | " + " | ".join(f"{s} / {u}" for s, u in pairs) + " |")
    print("|---|---|---|" + "---|" * len(pairs))
    for r in out:
        band = "" if r["band"] is None else f"{r['band'][0]:g}-{r['band'][1]:g}"
        cells = " | ".join(f"{r['wrong_pct'][s][u]:.1f}" for s, u in pairs)
        print(f"| {r['model']} | {band} | {r['n']} | {cells} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
