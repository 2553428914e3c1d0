"""Where a hybrid MPC step's time goes outside the MIP back end (issue 16), optionally side by side
with another checkout of mmps in the same process.

T-BMP, maneuver 2, closed loop on the nonlinear vehicle plant. Per path, CPU medians
(``time.process_time``) of: the whole ``controller.step``, the back end's ``solve``, the rest
(``outside``), the tightening (``MpcTightener.update``, both passes), the incumbent stage
(``ModeSearch.first_incumbent`` + ``improve``, their LPs included), and the controller's own split
(``info``: ``prep_time``, ``model_time``, ``lp_time``; wall clock), and the step's 95th percentile::

    python benchmarks/step_overhead.py                                  # every path, Np 10
    python benchmarks/step_overhead.py --baseline /work/main --reps 3   # and main's code beside it

With ``--baseline DIR`` the ``mmps`` package of ``DIR`` is copied to a temporary directory as
``mmps_base`` (its absolute imports renamed) and both controllers are stepped alternately on the
same states (the plant takes this tree's input, which must equal the baseline's: checked and printed).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

#: the measured paths: HybridController options
PATHS = {
    "fast-highs": {"solver": "highs"},
    "fast": {},
    "ni2": {"integer_horizon": 2, "cutoff": False},
    "realtime": {"preset": "realtime"},
}
SPEC = ROOT / "specs" / "vehicle.yaml"
PARTS = ("step", "backend", "outside", "tighten", "incumbent", "prep_time", "model_time", "lp_time")


def baseline_package(src: Path) -> str:
    """Copy ``src/mmps`` to a temporary directory as ``mmps_base``; returns the directory for sys.path."""
    tmp = Path(tempfile.mkdtemp(prefix="mmps-base-"))
    dst = tmp / "mmps_base"
    shutil.copytree(src / "mmps", dst, ignore=shutil.ignore_patterns("__pycache__"))
    pattern = re.compile(r"\bmmps(?=\.(?:expr|spec|encode|solvers|system|fit|mpc|bench|cli|api|errors)\b)")
    for path in dst.rglob("*.py"):
        text = path.read_text()
        new = pattern.sub("mmps_base", text).replace("from mmps import", "from mmps_base import")
        if new != text:
            path.write_text(new)
    return str(tmp)


class Timed:
    """A controller with CPU timers around its back end, tightener and incumbent stage."""

    def __init__(self, pkg: str, options: dict, horizon: int):
        runner = __import__(f"{pkg}.bench.runner", fromlist=["problem_and_system"])
        hybrid = __import__(f"{pkg}.mpc.hybrid", fromlist=["HybridController"])
        self.problem, _ = runner.problem_and_system(str(SPEC))
        self.ctrl = hybrid.HybridController(self.problem, self.problem.controllers["T-BMP"], horizon, **options)
        self.clock = {"backend": 0.0, "tighten": 0.0, "incumbent": 0.0}
        self.samples: dict[str, list[float]] = {p: [] for p in PARTS}
        c = self.ctrl
        self._wrap(c.backend, "solve", "backend")
        if c.tightener is not None:
            self._wrap(c.tightener, "update", "tighten")
        if c.search is not None:
            self._wrap(c.search, "first_incumbent", "incumbent")
            self._wrap(c.search, "improve", "incumbent")

    def _wrap(self, obj, name: str, part: str) -> None:
        f = getattr(obj, name)

        def timed(*a, **kw):
            t = time.process_time()
            try:
                return f(*a, **kw)
            finally:
                self.clock[part] += time.process_time() - t

        setattr(obj, name, timed)

    def step(self, k: int, x: np.ndarray, window: np.ndarray):
        for part in self.clock:
            self.clock[part] = 0.0
        t = time.process_time()
        res = self.ctrl.step(k, x.copy(), window)
        step = time.process_time() - t
        s = self.samples
        s["step"].append(step)
        s["outside"].append(step - self.clock["backend"])
        for part, value in self.clock.items():
            s[part].append(value)
        for key in ("prep_time", "model_time", "lp_time"):
            s[key].append(res.info.get(key, np.nan))
        return res


def run(path: str, horizon: int, steps: int, reps: int, base: str | None) -> dict:
    from mmps.bench.runner import maneuver_reference, problem_and_system
    from mmps.mpc import SystemPlant

    problem, system = problem_and_system(str(SPEC))
    ref = maneuver_reference(str(SPEC), 2)
    n = len(problem.states)
    trees = {"this": [], "baseline": []}
    same, worst = True, 0.0
    for _ in range(reps):
        ctrls = {"this": Timed("mmps", PATHS[path], horizon)}
        if base:
            ctrls["baseline"] = Timed("mmps_base", PATHS[path], horizon)
        plant = SystemPlant(system)
        plant.reset()
        x = np.asarray(ref.states[0], float).copy()
        for k in range(steps):
            window = ref.window(k, horizon)
            order = list(ctrls) if k % 2 == 0 else list(reversed(ctrls))
            res = {name: ctrls[name].step(k, x, window) for name in order}
            u = np.asarray(res["this"].u_plan, float)[0]
            if base:
                same &= bool(np.array_equal(u, np.asarray(res["baseline"].u_plan, float)[0]))
                j0, j1 = res["baseline"].objective, res["this"].objective
                worst = max(worst, abs(j0 - j1) / max(1.0, abs(j0)))
            x = plant.step(k, x, np.clip(u, problem.lo[n:], problem.hi[n:]))
        for name, c in ctrls.items():
            trees[name].append(c.samples)
    out: dict = {"path": path, "Np": horizon, "steps": steps * reps}
    for name, runs in trees.items():
        if runs:
            out[name] = {p: round(1000 * float(np.nanmedian(np.concatenate([r[p] for r in runs]))), 3) for p in PARTS}
            out[name]["step_p95"] = round(1000 * float(np.percentile(np.concatenate([r["step"] for r in runs]), 95)), 3)
    if base:
        out["inputs_identical"], out["max_rel_objective_diff"] = same, worst
    return out


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--paths", default=",".join(PATHS), help=f"comma-separated, of {', '.join(PATHS)}")
    ap.add_argument("--horizon", type=int, default=10)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--reps", type=int, default=1, help="closed loops per path (fresh controllers)")
    ap.add_argument("--baseline", type=Path, help="another checkout of mmps, stepped beside this one")
    args = ap.parse_args(argv)
    paths = args.paths.split(",")
    unknown = [p for p in paths if p not in PATHS]
    if unknown:
        raise SystemExit(f"unknown path(s) {unknown}: {', '.join(PATHS)}")
    base = None
    if args.baseline is not None:
        if not (args.baseline / "mmps" / "__init__.py").is_file():
            raise SystemExit(f"--baseline {args.baseline}: no mmps package there")
        sys.path.insert(0, baseline_package(args.baseline))
        base = str(args.baseline)
    print(f"CPU medians in ms (info times: wall); T-BMP maneuver 2; load {os.getloadavg()[0]:.1f}")
    for path in paths:
        out = run(path, args.horizon, args.steps, args.reps, base)
        print(json.dumps(out))
        if base:
            a, b = out["baseline"], out["this"]
            print("  " + "  ".join(f"{p} {b[p] / a[p]:.2f}x" for p in PARTS if a[p] > 0))


if __name__ == "__main__":
    main()
