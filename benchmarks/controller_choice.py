"""The best hybrid controller chosen without the test (issue 17): candidates judged on validation closed loops.

A candidate is any controller string of ``benchmarks/model_accuracy.py`` (model or family, constraint
approximation, estimator settings: ``V-BMP+offset``, ``F-BMP+offset+gain=1+decay=0.8``, ``U-BMP+offset+realtime``;
an NL one such as ``NL-1+offset+gain=1`` tunes the baseline alike).
Each tracks the validation maneuvers (:func:`mmps.system.maneuvers.validation_maneuvers`: variants of the five
with their sizes and speeds scaled, none of them a benchmark reference), every variant at nominal friction and
those of maneuvers 3 and 5 at ``mu = 0.7`` beside NL-1 and NL-1 + offset, ``Np = 10``, 40 steps, the same loop
as the benchmark (:func:`model_accuracy.track`). A run meets the issue's rule when its mean tracking error is
below 2 % (nominal) or within 1.2x the better NL-1 (mu 0.7). The ranking, fixed before any run: most runs
meeting the rule, then the lower mean of the means, then the lower median CPU ms per step; the first is the
choice, to be run on the test afterwards (``benchmarks/model_accuracy.py``)::

    python benchmarks/controller_choice.py                                   # the default candidates
    python benchmarks/controller_choice.py --candidates V-BMP+offset,F-BMP+offset --json out.json
    python benchmarks/controller_choice.py --validation-seed 0,1 --candidates ...    # two draws, one ranking (42 runs)

``benchmarks/band_edges.py --closed-loop`` judges band edges of a family with the same :class:`Validation`.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))  # model_accuracy, also when imported from elsewhere

#: the candidates, fixed before the run: every model / family with the estimator's defaults, V and F (the two
#: that met six or seven targets on the test) each on the same gain x decay grid
GRID = [f"+offset+gain={g}+decay={d}" for g in ("0.25", "0.5", "1") for d in ("0.6", "0.8", "1")]
CANDIDATES = ",".join(["V-BMP", "F-BMP", "T-BMP+offset", "T-BMP+offset+gain=1+decay=0.8", "U-BMP+offset",
                       "C-BMP+offset", *(f"{m}{g}" for m in ("V-BMP", "F-BMP") for g in GRID)])
#: the issue's rule per closed loop (benchmarks/model_accuracy.py): nominal below 2 %, mu 0.7 within 1.2x NL-1
TARGET_IDEAL, TARGET_RATIO = 2.0, 1.2


def parse_candidates(text: str, problem) -> list[str]:
    """The comma-separated candidate strings, each checked before any closed loop runs: a known suffix
    (:func:`model_accuracy.variant`), a controller of the spec, no duplicates. An NL candidate (``NL-1+offset+gain=1``)
    tunes the baseline the same way: judged against the same NL-1 and NL-1 + offset runs."""
    from model_accuracy import variant

    out = [c.strip() for c in text.split(",")]
    if not all(out):
        raise SystemExit(f"--candidates {text!r}: an empty candidate (two commas, or one at an end)")
    for c in out:
        name, opts = variant(c)
        if name not in problem.controllers:
            raise SystemExit(f"candidate {c!r}: no controller {name!r} in the spec ({', '.join(problem.controllers)})")
        if "budget" in opts and problem.controllers[name].target == "nlp":
            raise SystemExit(f"candidate {c!r}: +budget is a hybrid controller's time budget, {name!r} is an NLP")
    dup = sorted({c for c in out if out.count(c) > 1})
    if dup:
        raise SystemExit(f"candidate {dup[0]!r} given twice")
    return out


def ranked(scores: dict[str, dict]) -> list[str]:
    """The candidates best first: most runs meeting the rule, then the lower mean of the means, then the lower
    median CPU ms per step."""
    return sorted(scores, key=lambda c: (-scores[c]["met"], scores[c]["mean"], scores[c]["cpu_median_ms"]))


def loop_cases(system, per_maneuver: int, seed: int) -> list[tuple]:
    """``(plant mu, generated maneuver)`` per closed loop: every variant of
    :func:`mmps.system.maneuvers.validation_maneuvers` at nominal friction (``None``), those of the offset case's
    maneuvers (3 and 5) at its ``mu``."""
    from model_accuracy import CASES

    from mmps.system.maneuvers import validation_maneuvers

    generated = validation_maneuvers(system, per_maneuver, seed=seed)
    mu_offset, offset_maneuvers = CASES["offset"]
    return [(None, g) for g in generated] + [(mu_offset, g) for g in generated
                                             if g.maneuver.number in offset_maneuvers]


def validation_cases(system, per_maneuver: int, seeds: tuple[int, ...]) -> tuple[list[tuple], list[str]]:
    """The closed loops of every draw in ``seeds`` (:func:`loop_cases`, one draw after the other) and their labels;
    with more than one draw each label says its seed (``seed 1 mu0 m1 variant 2``), so the draws' runs stay apart."""
    cases: list[tuple] = []
    labels: list[str] = []
    for seed in seeds:
        drawn = loop_cases(system, per_maneuver, seed)
        cases += drawn
        labels += [(f"seed {seed} " if len(seeds) > 1 else "") + case_label(mu, g) for mu, g in drawn]
    return cases, labels


def parse_seeds(text: str) -> tuple[int, ...]:
    """``"0"`` or ``"0,1"``: the validation draws of one run (argparse type)."""
    try:
        seeds = tuple(int(t) for t in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: comma-separated integers expected, e.g. 0,1") from None
    if len(set(seeds)) != len(seeds):
        raise argparse.ArgumentTypeError(f"{text!r}: a seed given twice")
    return seeds


def plant_reference(spec: str, plant_name: str, g, params: dict[str, float] | None = None):
    """The closed loop's reference for the generated maneuver ``g`` on ``plant_name``: its own single-track run,
    or the higher-fidelity plant (its parameter values ``params`` replaced) driven by its input profile from the
    same start (:func:`mmps.system.highfidelity.generate_reference`, as ``scripts/make_maneuvers.py`` makes the
    test's)."""
    if plant_name == "single-track":
        return g.reference()
    from mmps.bench.runner import make_run_plant
    from mmps.system.highfidelity import generate_reference
    from mmps.system.maneuvers import Generated

    tr = generate_reference(make_run_plant(spec, plant_name, params=params), g.maneuver, g.trajectory.states[0])
    return Generated(g.maneuver, tr).reference()


def case_label(mu, g) -> str:
    """``mu0 m1 variant 1`` / ``mu 0.7 m3 variant 2``: a loop of :func:`loop_cases`."""
    return f"{'mu0' if mu is None else f'mu {mu:g}'} m{g.maneuver.number} {g.maneuver.name.rsplit(', ', 1)[-1]}"


class Validation:
    """The validation closed loops on ``plant`` (``single-track`` or ``high-fidelity``): variants of every maneuver
    at nominal friction, those of 3 and 5 at ``mu = 0.7``, for one draw (``seed``) or several (a tuple of seeds, one
    ranking over all of their runs); NL-1 and NL-1 + offset run once per ``mu = 0.7`` case (the ratio's reference)."""

    def __init__(self, spec: str, per_maneuver: int, seed: int | tuple[int, ...], steps: int = 40, horizon: int = 10,
                 plant: str = "single-track", rate_bounds: str | None = None, rate_weights: str | None = None,
                 actuator_lags: str | None = None):
        from model_accuracy import per_run, track, with_mpc_terms

        from mmps.bench.runner import problem_and_system

        self.spec, self.steps, self.horizon, self.track, self.per_run = spec, steps, horizon, track, per_run
        self.plant = plant
        problem, self.system = problem_and_system(spec)
        self.problem = with_mpc_terms(problem, rate_bounds, rate_weights, actuator_lags)
        self.cases, self._labels = validation_cases(self.system, per_maneuver,
                                                    (seed,) if isinstance(seed, int) else tuple(seed))
        self.refs = [plant_reference(spec, plant, g) for _, g in self.cases]
        self.nl = {}
        for c in ("NL-1", "NL-1+offset"):
            ctrl = per_run(self.problem, c, horizon, self.system)()
            self.nl[c] = [track(self.problem, ctrl, ref, spec, plant, mu, steps)["mean"] if mu is not None else None
                          for (mu, _), ref in zip(self.cases, self.refs, strict=True)]

    def score(self, controller: str, problem=None) -> dict:
        """The closed loops of ``controller`` (a model_accuracy controller string) in ``problem`` (default the
        spec's): per run the mean error, whether it meets the rule, its median CPU ms per step; the count of
        runs meeting the rule, the mean of the means, the median of the runs' median CPU ms, the worst run's p95 CPU
        ms and the steps whose solver did not pass its own optimality test (a ``+budget=S`` or time-limit stop)."""
        import numpy as np

        problem = self.problem if problem is None else problem
        build = self.per_run(problem, controller, self.horizon, self.system)  # NL compiled once, as the references
        means, met, cpu, p95, unproven = [], [], [], [], []
        for i, ((mu, _), ref) in enumerate(zip(self.cases, self.refs, strict=True)):
            r = self.track(problem, build(), ref, self.spec, self.plant, mu, self.steps)
            e = r["mean"]
            ok = e < TARGET_IDEAL if mu is None else e <= TARGET_RATIO * min(v[i] for v in self.nl.values())
            means.append(e)
            met.append(bool(ok))
            cpu.append(r["cpu_median_ms"])
            p95.append(r["cpu_p95_ms"])
            unproven.append(r["unproven"])
        return {"means": means, "met_runs": met, "cpu_ms": cpu, "cpu_p95": p95, "unproven": unproven,
                "met": int(sum(met)), "mean": float(np.mean(means)), "cpu_median_ms": float(np.median(cpu)),
                "cpu_p95_max_ms": float(np.max(p95)), "unproven_steps": int(sum(unproven))}

    def labels(self) -> list[str]:
        return list(self._labels)


def header(what: str, labels: list[str], nl: dict[str, list]) -> str:
    """The table's head and its row of NL references (NL-1 / NL-1 + offset: the mu 0.7 runs' denominators)."""
    cells = ("" if v[0] is None else " / ".join(f"{a:.2f}" for a in v) for v in zip(*nl.values(), strict=True))
    return (f"| {what} | " + " | ".join(labels) + " | met | mean | CPU ms |\n|---|" + "---|" * len(labels)
            + f"---|---|---|\n| {' / '.join(nl)} | " + " | ".join(cells) + " | | | |")


def line(label: str, c: dict) -> str:
    """One candidate's row: every run's mean (x: misses the rule), the count, the mean of means, the CPU ms."""
    cells = " | ".join(f"{e:.2f}{'' if ok else ' x'}" for e, ok in zip(c["means"], c["met_runs"], strict=True))
    return f"| {label} | {cells} | {c['met']} | {c['mean']:.2f} | {c['cpu_median_ms']:.0f} |"


def _plant(part: dict) -> str:
    """A saved run's plant (runs saved before the plant was recorded ran the single-track one)."""
    return part.get("plant", "single-track")


#: a saved run's MPC settings beyond the spec's: its key, and its name in a candidate's tag
MPC_TERMS = {"rate_bounds": "rate", "rate_weights": "rate weights", "actuator_lags": "lags"}


def _rate_tag(part: dict) -> str:
    """`` [rate delta=0.05]`` / `` [rate delta=0.05; rate weights delta=0.2; lags delta=0.05]`` for a saved run made
    with ``--rate-bounds`` / ``--rate-weights`` / ``--actuator-lags``, else empty."""
    tags = [f"{name} {part[key]}" for key, name in MPC_TERMS.items() if part.get(key)]
    return f" [{'; '.join(tags)}]" if tags else ""


def merged(parts: list[dict]) -> dict:
    """Saved runs (``--json``) of disjoint candidate sets joined into one, refused unless they ran the same
    validation cases with the same NL references (the rule's denominators)."""
    out = {"cases": parts[0]["cases"], "plant": _plant(parts[0]), "nl": parts[0]["nl"], "scores": {}}
    for i, p in enumerate(parts):
        if (p["cases"] != out["cases"] or p["nl"] != out["nl"] or _plant(p) != out["plant"]
                or _rate_tag(p) != _rate_tag(parts[0])):
            raise SystemExit(f"--merge: part {i + 1} ran other validation cases, plant, rate terms or NL references "
                             "than part 1")
        for c, s in p["scores"].items():
            if c in out["scores"]:
                raise SystemExit(f"--merge: candidate {c!r} is in two parts")
            out["scores"][c] = s
    return out


def rescored(parts: list[dict]) -> dict:
    """Saved runs of the same cases and plant made under other MPC settings (``--rate-bounds``, ``--rate-weights``,
    ``--actuator-lags``) joined into one: each candidate named with its run's terms, every run's rule re-applied
    against the best of all the parts' NL references (per ``mu = 0.7`` run the lowest NL-1 / NL-1 + offset mean of
    any part)."""
    base = parts[0]
    nl: dict[str, list] = {}
    for i, p in enumerate(parts):
        if p["cases"] != base["cases"] or _plant(p) != _plant(base):
            raise SystemExit(f"--merge --best-nl: part {i + 1} ran other validation cases or plant than part 1")
        nl.update({f"{c}{_rate_tag(p)}": v for c, v in p["nl"].items()})
    best = [None if v[0] is None else min(v) for v in zip(*nl.values(), strict=True)]
    out = {"cases": base["cases"], "plant": _plant(base), "nl": {"best NL": best}, "scores": {}}
    for p in parts:
        tag = _rate_tag(p)
        for c, sc in p["scores"].items():
            ok = [e < TARGET_IDEAL if b is None else e <= TARGET_RATIO * b
                  for e, b in zip(sc["means"], best, strict=True)]
            if f"{c}{tag}" in out["scores"]:
                raise SystemExit(f"--merge --best-nl: candidate {c!r}{tag} is in two parts")
            out["scores"][f"{c}{tag}"] = {**sc, "met_runs": ok, "met": int(sum(ok))}
    out["nl_all"] = nl
    return out


def report(run: dict, note: str) -> list[str]:
    """The table of every candidate and the ranking; returns the ranking."""
    print(f"# {len(run['scores'])} candidates on {len(run['cases'])} validation runs ({note}); mean tracking error %, "
          "x: the run misses the rule\n")
    print(header("candidate", run["cases"], run["nl"]))
    for c, s in run["scores"].items():
        print(line(c, s))
    order = ranked(run["scores"])
    print("\nranking (most runs meeting the rule, then the lower mean of means, then the lower median CPU ms):")
    for i, c in enumerate(order, 1):
        s = run["scores"][c]
        tail = (f" (worst p95 {s['cpu_p95_max_ms']:.0f} ms, {s['unproven_steps']} steps unproven)"
                if "cpu_p95_max_ms" in s else "")  # runs saved before the tail was recorded lack it
        print(f"{i:2d}. {c}: {s['met']} of {len(run['cases'])}, mean {s['mean']:.2f} %, {s['cpu_median_ms']:.0f} ms"
              f"{tail}")
    print(f"\nchoice: {order[0]}")
    return order


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--candidates", default=CANDIDATES,
                    help="comma-separated controller strings (default: %(default)s)")
    ap.add_argument("--per-maneuver", type=int, default=3, help="validation variants per maneuver (default 3)")
    ap.add_argument("--validation-seed", type=parse_seeds, default=(0,), metavar="S[,S..]",
                    help="the validation draw, or several (0,1: one ranking over both draws' runs; default 0)")
    ap.add_argument("--plant", default="single-track", choices=("single-track", "high-fidelity"),
                    help="the closed loops' plant; high-fidelity: each variant's reference generated on it too")
    ap.add_argument("--rate-bounds", default=None, metavar="U=R,..",
                    help="input-rate bounds for every controller of the run (NL references too), e.g. delta=0.05")
    ap.add_argument("--rate-weights", default=None, metavar="U=W,..",
                    help="l1 input-rate weights for every controller of the run (NL references too), e.g. delta=0.2")
    ap.add_argument("--actuator-lags", default=None, metavar="U=TAU,..",
                    help="actuator time constants (s) every controller of the run predicts with (NL references too)")
    ap.add_argument("--json", default=None, metavar="FILE")
    ap.add_argument("--merge", nargs="+", default=None, metavar="JSON",
                    help="no closed loops: join saved runs of disjoint candidate sets and rank them together")
    ap.add_argument("--best-nl", action="store_true",
                    help="with --merge: parts of other MPC settings (--rate-bounds, --rate-weights, --actuator-lags), "
                    "every run judged against the best NL reference of any part")
    args = ap.parse_args(argv)

    if args.merge:
        parts = [json.loads(Path(f).read_text()) for f in args.merge]
        run = rescored(parts) if args.best_nl else merged(parts)
        note = f"merged from {len(args.merge)} runs" + (", against the best NL of any" if args.best_nl else "")
    else:
        from mmps.spec import load

        candidates = parse_candidates(args.candidates, load(args.spec))
        judge = Validation(args.spec, args.per_maneuver, args.validation_seed, plant=args.plant,
                           rate_bounds=args.rate_bounds, rate_weights=args.rate_weights,
                           actuator_lags=args.actuator_lags)
        print(header("candidate", judge.labels(), judge.nl), flush=True)
        scores = {}
        for c in candidates:
            scores[c] = judge.score(c)
            print(line(c, scores[c]), flush=True)
        run = {"cases": judge.labels(), "plant": args.plant, "nl": judge.nl, "scores": scores}
        run.update({key: getattr(args, key) for key in MPC_TERMS if getattr(args, key)})
        seeds = ",".join(map(str, args.validation_seed))
        note = (f"{args.per_maneuver} variants per maneuver, seed {seeds}, {args.plant} plant"
                f"{_rate_tag(run)}")
        print()
    run["ranking"] = report(run, note)
    if args.json:
        Path(args.json).write_text(json.dumps(run, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
