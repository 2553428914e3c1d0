"""Figures of a closed loop (matplotlib, Agg back end, PNG files).

- :func:`plot_time`: states vs reference, inputs, tracking error and step time over time.
- :func:`plot_gg`: the g-g diagram (longitudinal vs lateral acceleration) with the friction circle.
- :func:`plot_kamm`: the Kamm circles (tyre force ``F_x`` vs ``F_y`` per axle) with the limit circle.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from mmps.mpc.result import LoopResult


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_time(result: LoopResult, path: str | Path) -> Path:
    """One PNG: a panel per state (closed loop and reference), per input, the error and the step time."""
    plt = _plt()
    n, m = len(result.state_names), len(result.input_names)
    rows = n + m + 2
    fig, axes = plt.subplots(rows, 1, figsize=(8, 1.7 * rows), sharex=True)
    t = result.times
    fb = result.fallbacks
    for i, name in enumerate(result.state_names):
        ax = axes[i]
        ax.plot(t, result.reference[:, i], "k--", lw=1, label="reference")
        ax.plot(t, result.states[:, i], "C0", lw=1.5, label=result.controller)
        ax.set_ylabel(name)
    axes[0].legend(loc="best", fontsize=7)
    tk = t[:-1]
    for j, name in enumerate(result.input_names):
        ax = axes[n + j]
        u = result.inputs[:, j]
        ax.step(t, np.append(u, u[-1:]), "C1", where="post", lw=1.2)  # u(k) held on [t_k, t_k+1)
        ax.set_ylabel(name)
    ax = axes[n + m]
    ax.plot(t[1:], result.errors, "C3", lw=1.2)
    ax.set_ylabel("error [%]")
    ax = axes[n + m + 1]
    st = np.maximum(result.step_times, 1e-6)
    ax.semilogy(tk, st, "C2.-", lw=1)
    if fb.any():
        ax.semilogy(tk[fb], st[fb], "rx", label="fallback")
        ax.legend(loc="best", fontsize=7)
    ax.set_ylabel("step time [s]")
    ax.set_xlabel("t [s]")
    e = result.metrics
    fig.suptitle(f"{result.problem}: {result.controller}, Np={result.horizon}; error mean {e['error_mean']:.2f} %, "
                 f"max {e['error_max']:.2f} %; median step {e['time_median'] * 1e3:.1f} ms", fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


def plot_gg(series: Mapping[str, tuple[Sequence[float], Sequence[float]]], limit: float, path: str | Path,
            title: str = "g-g diagram") -> Path:
    """``series[label] = (a_x, a_y)`` in m/s^2; ``limit`` the radius ``mu g`` of the friction circle."""
    plt = _plt()
    fig, ax = plt.subplots(figsize=(5, 5))
    _circle(ax, limit, f"mu g = {limit:.2f} m/s^2")
    for i, (label, (ax_, ay_)) in enumerate(series.items()):
        ax.plot(ay_, ax_, f"C{i}.-", lw=1, ms=3, label=label)
    ax.set_xlabel("a_y [m/s^2]")
    ax.set_ylabel("a_x [m/s^2]")
    ax.set_aspect("equal")
    ax.legend(loc="best", fontsize=7)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


def plot_kamm(axles: Mapping[str, tuple[Sequence[float], Sequence[float], float]], path: str | Path,
              title: str = "Kamm circles") -> Path:
    """``axles[name] = (F_x, F_y, radius)`` in N; one panel per axle with its circle ``mu F_z``."""
    plt = _plt()
    k = len(axles)
    fig, axes = plt.subplots(1, k, figsize=(4.5 * k, 4.5), squeeze=False)
    for ax, (name, (fx, fy, radius)) in zip(axes[0], axles.items(), strict=True):
        _circle(ax, radius / 1e3, f"mu F_z = {radius / 1e3:.1f} kN")
        ax.plot(np.asarray(fy) / 1e3, np.asarray(fx) / 1e3, "C0.-", lw=1, ms=3, label="closed loop")
        ax.set_xlabel("F_y [kN]")
        ax.set_ylabel("F_x [kN]")
        ax.set_title(name, fontsize=9)
        ax.set_aspect("equal")
        ax.legend(loc="best", fontsize=7)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


def _circle(ax, r: float, label: str) -> None:
    """A dashed circle of radius ``r`` (in the axes' units) around the origin."""
    th = np.linspace(0, 2 * np.pi, 200)
    ax.plot(r * np.cos(th), r * np.sin(th), "k--", lw=0.8, label=label)


def _save(fig, path: str | Path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    _plt().close(fig)
    return path


def plot_vehicle(result: LoopResult, system, plant, out_dir: str | Path, stem: str) -> list[Path]:
    """g-g and Kamm plots of a vehicle closed loop, when the system declares the quantities they need
    (``ax``, ``ay``, ``Fyf``, ``Fyr``, ``Fzf``, ``Fzr``, ``mu_f``, ``mu_r``; inputs ``Fxf``, ``Fxr``).

    Values at ``(x(k), u(k))`` with the plant's parameters at the start of each step; the circles use
    the smallest friction seen (``min(mu_f, mu_r) g`` and ``mu_a F_za``)."""
    need = ["ax", "ay", "Fyf", "Fyr", "Fzf", "Fzr", "mu_f", "mu_r"]
    if any(n not in system.definitions for n in need) or not {"Fxf", "Fxr"} <= set(system.input_names):
        return []
    X, U = result.states[:-1], result.inputs
    P = np.array([plant.params_at(k * plant.t_sc) for k in range(len(U))]) if hasattr(plant, "params_at") else None
    V = system.eval_np(need, X, U, P)
    val = dict(zip(need, V.T, strict=True))
    g = float(system.p0[system.param_index("g")]) if "g" in system.param_names else 9.81
    out = Path(out_dir)
    mu = np.minimum(val["mu_f"], val["mu_r"])
    paths = [plot_gg({result.controller: (val["ax"], val["ay"])}, float(mu.min() * g), out / f"{stem}-gg.png",
                     title=f"g-g: {result.controller}, Np={result.horizon}")]
    fx = {"front": U[:, system.input_names.index("Fxf")], "rear": U[:, system.input_names.index("Fxr")]}
    axles = {"front": (fx["front"], val["Fyf"], float((val["mu_f"] * val["Fzf"]).min())),
             "rear": (fx["rear"], val["Fyr"], float((val["mu_r"] * val["Fzr"]).min()))}
    paths.append(plot_kamm(axles, out / f"{stem}-kamm.png", title=f"Kamm circles: {result.controller}"))
    return paths
