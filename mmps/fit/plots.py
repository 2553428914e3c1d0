"""Figures of fitted objects: one-step predictions along the maneuvers; constraint approximations
in the g-g plane and the two Kamm planes against the true region (matplotlib, Agg)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mmps.errors import MmpsError
from mmps.fit.constraints import accepts
from mmps.fit.sampling import feasible

#: outputs / definitions of the vehicle spec the constraint figure needs
PLANE_NAMES = ["a_x", "a_y", "F_yf", "F_yr", "mu_front", "mu_rear", "Fzf", "Fzr", "g"]


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_model(ctx, model, path: Path) -> Path:
    """Per maneuver (rows) and state (columns): true ``x(k+1) = F(x(k), u(k))`` and the model's one-step
    prediction ``f(x(k), u(k))``."""
    if not ctx.maneuvers:
        raise MmpsError("--plot for a model needs the maneuvers (maneuvers/maneuver-<n>.csv next to the spec)")
    plt = _pyplot()
    n = len(ctx.maneuvers)
    fig, axes = plt.subplots(n, ctx.nx, figsize=(4 * ctx.nx, 2.2 * n), squeeze=False, sharex=True)
    dt = ctx.problem.model.sample_time or 1.0
    for row, (m, Z) in enumerate(ctx.maneuvers.items()):
        Xn = ctx.step(Z[:, : ctx.nx], Z[:, ctx.nx:])
        t = dt * np.arange(1, len(Z) + 1)
        for col, s in enumerate(ctx.states):
            ax = axes[row, col]
            ax.plot(t, Xn[:, col], "k-", lw=1.5, label="nonlinear F")
            ax.plot(t, model.outputs[s].evaluate(Z), "r--", lw=1.2, label=f"MMPS {model.name}")
            if row == 0:
                ax.set_title(s)
            if col == 0:
                ax.set_ylabel(f"man. {m}")
    axes[0, 0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.suptitle(f"one-step prediction along the maneuvers, model {model.name}")
    fig.tight_layout()
    return _save(fig, path, plt)


def plot_constraint(ctx, c, path: Path, n: int = 4000) -> Path:
    """Held-out samples drawn in the g-g plane and the front/rear Kamm planes (normalized by the
    friction limit; the unit circle is the true boundary of each), coloured by the approximation's
    verdict against the truth."""
    missing = [k for k in PLANE_NAMES if k not in ctx.system.output_names and k not in ctx.problem.definitions
               and k not in ctx.problem.parameters]
    if missing:
        raise MmpsError(f"--plot for a constraint needs {missing} among the spec's outputs/definitions")
    plt = _pyplot()
    rng = np.random.default_rng([ctx.settings.seed, 77])
    Z = ctx.mixed_sampler(ctx.settings.trajectory_share)(n, rng)
    nx = ctx.nx
    names = [k for k in PLANE_NAMES if k != "g"]
    V = dict(zip(names, ctx.system.eval_np(names, Z[:, :nx], Z[:, nx:]).T, strict=True))
    g = ctx.problem.parameters.get("g", 9.81)
    mu = np.minimum(V["mu_front"], V["mu_rear"])
    planes = [
        ("g-g", V["a_x"] / (mu * g), V["a_y"] / (mu * g), "a_x / (mu g)", "a_y / (mu g)"),
        ("Kamm front", Z[:, nx] / (V["mu_front"] * V["Fzf"]), V["F_yf"] / (V["mu_front"] * V["Fzf"]),
         "F_xf / (mu_f F_zf)", "F_yf / (mu_f F_zf)"),
        ("Kamm rear", Z[:, nx + 1] / (V["mu_rear"] * V["Fzr"]), V["F_yr"] / (V["mu_rear"] * V["Fzr"]),
         "F_xr / (mu_r F_zr)", "F_yr / (mu_r F_zr)"),
    ]
    truth, acc = feasible(ctx.G, Z), accepts(c, Z)
    groups = [(truth & acc, "tab:green", "feasible, accepted"), (truth & ~acc, "tab:orange", "feasible, rejected"),
              (~truth & acc, "tab:red", "infeasible, accepted (false feasible)"),
              (~truth & ~acc, "0.6", "infeasible, rejected")]
    fig, axes = plt.subplots(1, 3, figsize=(15, 5))
    circle = np.linspace(0, 2 * np.pi, 200)
    for ax, (title, x, y, xl, yl) in zip(axes, planes, strict=True):
        for mask, color, label in groups:
            ax.scatter(x[mask], y[mask], s=3, color=color, label=f"{label} ({mask.sum()})")
        ax.plot(np.cos(circle), np.sin(circle), "k-", lw=1)
        for mz, Zm in ctx.maneuvers.items():
            W = dict(zip(names, ctx.system.eval_np(names, Zm[:, :nx], Zm[:, nx:]).T, strict=True))
            idx = {"g-g": 0, "Kamm front": 1, "Kamm rear": 2}[title]
            mm = np.minimum(W["mu_front"], W["mu_rear"])
            xy = [(W["a_x"] / (mm * g), W["a_y"] / (mm * g)),
                  (Zm[:, nx] / (W["mu_front"] * W["Fzf"]), W["F_yf"] / (W["mu_front"] * W["Fzf"])),
                  (Zm[:, nx + 1] / (W["mu_rear"] * W["Fzr"]), W["F_yr"] / (W["mu_rear"] * W["Fzr"]))][idx]
            ax.plot(*xy, "b-", lw=1, label="maneuvers" if mz == 1 else None)
        ax.set_title(title)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.set_aspect("equal")
        ax.set_xlim(-1.3, 1.3)
        ax.set_ylim(-1.3, 1.3)
    axes[0].legend(fontsize=7, loc="lower left", markerscale=3)
    fig.suptitle(f"constraint approximation {c.name}: verdict on held-out samples (unit circle: true boundary of "
                 "each plane; G is their max)")
    fig.tight_layout()
    return _save(fig, path, plt)


def _save(fig, path: Path, plt) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
