"""The paper's validation run (its section V) on our higher-fidelity plant.

    python scripts/validation_run.py [--out results/validation] [--controllers R-RMP R-BMP T-RMP T-BMP NL-1 NL-5]
                                     [--steps 60] [--mu 0.85] [--peak 8.21] [--horizon 10]

The paper drove its MILP controllers through the most aggressive double lane change of its handling-
limits scenario (maneuver 1 at mu = 0.85, steering scaled to the highest level) on IPG CarMaker's BMW
with its RealTime tire. Here: the same maneuver and level, its reference generated on the
higher-fidelity plant (``specs/highfidelity.yaml``, nominal friction) and scaled by
:func:`mmps.bench.runner.scaled_reference`, the plant at ``--mu``; every controller keeps its own
prediction model (nominal ``mu0``). Hybrid controllers run their default (``fast``) preset. Writes
``validation.md`` (a table of errors, times, violations and the largest g-g and Kamm ratios) and four
figures: states vs reference, inputs, axle forces against their Kamm circles (normalized by
``mu Fz`` of the axle at each step), and the g-g diagram with the ``mu g`` circle.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "specs" / "vehicle.yaml"
DEFAULT = ["R-RMP", "R-BMP", "T-RMP", "T-BMP", "NL-1", "NL-5", "NL-RTI"]


def run(controllers: list[str], steps: int, mu: float, peak: float, horizon: int, time_limit: float):
    from mmps.bench.runner import make_run_plant, problem_and_system, scaled_reference
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller
    from mmps.system import FrictionSchedule

    spec = str(SPEC)
    problem, system = problem_and_system(spec)
    ref, scale, achieved = scaled_reference(spec, 1, peak, "high-fidelity")
    out = {}
    for name in controllers:
        plant = make_run_plant(spec, "high-fidelity", FrictionSchedule.constant(mu))
        ctrl = make_controller(problem, name, horizon, time_limit=time_limit, system=system, jit=None)
        res = closed_loop(problem, ctrl, plant, ref, steps, x0=ref.states[0])
        names, Y = plant.outputs()
        out[name] = (res, dict(zip(names, Y.T, strict=True)))
        m = res.metrics
        print(f"{name:<7} error mean {m['error_mean']:6.2f} % max {m['error_max']:6.2f} %  time mean "
              f"{m['time_mean'] * 1e3:7.1f} ms max {m['time_max'] * 1e3:7.1f} ms  fallbacks {m['fallbacks']}  "
              f"violations {m['violations']}", file=sys.stderr)
    return ref, scale, achieved, out


def figures(ref, out, mu: float, folder: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    g = 9.81
    paths = []
    any_res = next(iter(out.values()))[0]
    t = any_res.times
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for i, (ax, label) in enumerate(zip(axes, ("vx (m/s)", "vy (m/s)", "r (rad/s)"), strict=True)):
        ax.plot(t, any_res.reference[:, i], "k--", lw=2, label="reference")
        for name, (res, _) in out.items():
            ax.plot(res.times, res.states[:, i], lw=1.2, label=name)
        ax.set_ylabel(label)
        ax.grid(True, ls=":")
    axes[0].legend(ncol=4, fontsize=8)
    axes[-1].set_xlabel("t (s)")
    fig.suptitle("states vs reference (higher-fidelity plant)")
    paths.append(_save(fig, folder / "validation-states.png"))
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for i, (ax, label) in enumerate(zip(axes, ("Fxf (N)", "Fxr (N)", "delta (rad)"), strict=True)):
        if ref.inputs is not None:
            ax.plot(ref.times[: len(t) - 1], ref.inputs[: len(t) - 1, i], "k--", lw=2, label="reference input")
        for name, (res, _) in out.items():
            ax.step(res.times[:-1], res.inputs[:, i], where="post", lw=1.2, label=name)
        ax.set_ylabel(label)
        ax.grid(True, ls=":")
    axes[0].legend(ncol=4, fontsize=8)
    axes[-1].set_xlabel("t (s)")
    fig.suptitle("inputs (commands)")
    paths.append(_save(fig, folder / "validation-inputs.png"))
    fig, axes = plt.subplots(1, 2, figsize=(10, 5))
    th = np.linspace(0, 2 * np.pi, 200)
    for ax, axle, fz in zip(axes, ("f", "r"), ("Fz_front", "Fz_rear"), strict=True):
        ax.plot(np.cos(th), np.sin(th), "r-", lw=1.5, label="Kamm circle mu Fz")
        for name, (_, y) in out.items():
            ax.plot(y[f"F_X{axle}"] / (mu * y[fz]), y[f"F_Y{axle}"] / (mu * y[fz]), lw=1.2, label=name)
        ax.set_aspect("equal")
        ax.set_xlabel(f"F_X{axle} / (mu Fz)")
        ax.set_ylabel(f"F_Y{axle} / (mu Fz)")
        ax.set_title("front axle" if axle == "f" else "rear axle")
        ax.grid(True, ls=":")
    axes[0].legend(fontsize=8)
    paths.append(_save(fig, folder / "validation-kamm.png"))
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(mu * g * np.cos(th), mu * g * np.sin(th), "r-", lw=1.5, label=f"mu g = {mu * g:.2f} m/s^2")
    for name, (_, y) in out.items():
        ax.plot(y["a_x"], y["a_y"], lw=1.2, label=name)
    ax.set_aspect("equal")
    ax.set_xlabel("a_x (m/s^2)")
    ax.set_ylabel("a_y (m/s^2)")
    ax.grid(True, ls=":")
    ax.legend(fontsize=8)
    ax.set_title("g-g diagram (plant accelerations)")
    paths.append(_save(fig, folder / "validation-gg.png"))
    return paths


def _save(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="results/validation")
    ap.add_argument("--controllers", nargs="*", default=DEFAULT)
    ap.add_argument("--steps", type=int, default=60, help="control steps (the reference covers 70)")
    ap.add_argument("--mu", type=float, default=0.85)
    ap.add_argument("--peak", type=float, default=8.21, help="the reference's peak acceleration (m/s^2)")
    ap.add_argument("--horizon", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=5.0)
    args = ap.parse_args(argv)
    folder = Path(args.out)
    folder.mkdir(parents=True, exist_ok=True)
    ref, scale, achieved, out = run(args.controllers, args.steps, args.mu, args.peak, args.horizon, args.time_limit)
    paths = figures(ref, out, args.mu, folder)
    rows = []
    for name, (res, y) in out.items():
        m = res.metrics
        gg = np.sqrt(y["a_x"] ** 2 + y["a_y"] ** 2) / (args.mu * 9.81)
        kf = np.hypot(y["F_Xf"], y["F_Yf"]) / (args.mu * y["Fz_front"])
        kr = np.hypot(y["F_Xr"], y["F_Yr"]) / (args.mu * y["Fz_rear"])
        rows.append(f"| {name} | {m['error_mean']:.2f} | {m['error_max']:.2f} | {m['time_mean'] * 1e3:.1f} | "
                    f"{m['time_max'] * 1e3:.1f} | {m['fallbacks']} | {m['violations']} | {gg.max():.3f} | "
                    f"{max(kf.max(), kr.max()):.3f} |")
    md = [f"# Validation run: maneuver 1 at peak {achieved:.2f} m/s^2 (steering x{scale:.3f}), mu = {args.mu:g}, "
          f"higher-fidelity plant, Np = {args.horizon}, {args.steps} steps", "",
          "| controller | error mean % | error max % | time mean ms | time max ms | fallbacks | violations | "
          "max g-g ratio | max Kamm ratio |", "| --- | --- | --- | --- | --- | --- | --- | --- | --- |", *rows, ""]
    md += [f"![{p.stem}]({p.name})" for p in paths]
    (folder / "validation.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
