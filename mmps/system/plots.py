"""The paper's Figure 1 for our maneuvers (matplotlib, Agg): the g-g diagram with the safe (5 m/s^2)
and limit (8 m/s^2) circles, the beta-r plane with its box (|beta| <= 0.08 rad, |r| <= 0.32 rad/s),
the front/rear Kamm circles (8 kN), and time plots of states and inputs. The 2 s maneuver is drawn
solid, its 1.5 s extension dotted."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mmps.system.maneuvers import STEPS

#: the envelopes the paper draws in Figure 1 (reference/paper-numbers.yaml, ``envelopes``)
GG_SAFE, GG_LIMIT, BETA_MAX, R_MAX, KAMM_KN = 5.0, 8.0, 0.08, 0.32, 8.0
COLORS = {1: "tab:cyan", 2: "tab:pink", 3: "tab:blue", 4: "tab:orange", 5: "tab:purple"}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _two_part(ax, x, y, color, label, style="-"):
    ax.plot(x[: STEPS + 1], y[: STEPS + 1], style, color=color, lw=2, label=label)
    ax.plot(x[STEPS:], y[STEPS:], ":", color=color, lw=1.2)


def plot_maneuvers(runs: dict[int, dict[str, np.ndarray]], directory: Path) -> list[Path]:
    """``runs[n]`` holds arrays ``t, vx, vy, r, Fxf, Fxr, delta, a_x, a_y, beta, F_yf, F_yr`` (one value per
    CSV row). Writes ``gg.png``, ``beta_r.png``, ``kamm.png``, ``states.png``, ``inputs.png``."""
    plt = _pyplot()
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    written = []

    def save(fig, name):
        path = directory / name
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)

    fig, ax = plt.subplots(figsize=(5, 5))
    ax.add_patch(plt.Circle((0, 0), GG_LIMIT, color="red", alpha=0.1, ls="--", label=f"limit {GG_LIMIT:g} m/s²"))
    ax.add_patch(plt.Circle((0, 0), GG_SAFE, color="green", alpha=0.15, ls="--", label=f"safe {GG_SAFE:g} m/s²"))
    for n, d in runs.items():
        _two_part(ax, d["a_x"], d["a_y"], COLORS.get(n), f"Man. {n}")
    ax.set(xlim=(-10, 10), ylim=(-10, 10), xlabel="$a_x$ (m/s²)", ylabel="$a_y$ (m/s²)", title="g-g diagram",
           aspect="equal")
    ax.grid(ls="--", alpha=0.5)
    ax.legend(fontsize=7, loc="lower left")
    save(fig, "gg.png")

    fig, ax = plt.subplots(figsize=(5, 5))
    ax.add_patch(plt.Rectangle((-BETA_MAX, -R_MAX), 2 * BETA_MAX, 2 * R_MAX, color="green", alpha=0.15, ls="--"))
    for n, d in runs.items():
        _two_part(ax, d["beta"], d["r"], COLORS.get(n), f"Man. {n}")
    ax.set(xlim=(-0.1, 0.1), ylim=(-0.8, 0.8), xlabel=r"$\beta$ (rad)", ylabel="$r$ (rad/s)",
           title=r"$\beta$-$r$ plane")
    ax.grid(ls="--", alpha=0.5)
    ax.legend(fontsize=7)
    save(fig, "beta_r.png")

    fig, ax = plt.subplots(figsize=(6, 5))
    ax.add_patch(plt.Circle((0, 0), KAMM_KN, color="green", alpha=0.12, ls="--"))
    for n, d in runs.items():
        _two_part(ax, d["Fxf"] / 1e3, d["F_yf"] / 1e3, COLORS.get(n), f"Man. {n} front", "--")
        _two_part(ax, d["Fxr"] / 1e3, d["F_yr"] / 1e3, COLORS.get(n), f"Man. {n} rear")
    ax.set(xlim=(-11, 11), ylim=(-11, 11), xlabel="$F_x$ (kN)", ylabel="$F_y$ (kN)", title="Kamm circles",
           aspect="equal")
    ax.grid(ls="--", alpha=0.5)
    ax.legend(fontsize=6, loc="center left", bbox_to_anchor=(1.0, 0.5))
    save(fig, "kamm.png")

    for name, keys, units in (("states.png", ["vx", "vy", "r"], ["m/s", "m/s", "rad/s"]),
                              ("inputs.png", ["Fxf", "Fxr", "delta"], ["N", "N", "rad"])):
        fig, axes = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
        for ax, key, unit in zip(axes, keys, units, strict=True):
            for n, d in runs.items():
                style = "steps-post" if name == "inputs.png" else "default"
                ax.plot(d["t"], d[key], color=COLORS.get(n), lw=1.5, drawstyle=style, label=f"Man. {n}")
            ax.axvline(STEPS * (d["t"][1] - d["t"][0]), color="gray", lw=0.8, ls=":")
            ax.set_ylabel(f"{key} ({unit})")
            ax.grid(ls="--", alpha=0.5)
        axes[0].legend(fontsize=7, ncol=5)
        axes[-1].set_xlabel("t (s)")
        save(fig, name)
    return written
