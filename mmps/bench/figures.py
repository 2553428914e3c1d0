"""PNG figures mirroring the paper's (matplotlib, Agg back end; one function per figure kind).

Every function takes store rows of one scenario and writes one PNG, or returns None when the rows
hold nothing to plot; the caller decides the file names.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

from mmps.bench import paper  # noqa: E402
from mmps.bench.store import Row  # noqa: E402
from mmps.bench.tables import curves, mean_time_by_maneuver, ok_rows, summary_boxes, target_of  # noqa: E402

ORDER = ["NL-1", "NL-5"] + [f"{m}-{c}" for c in ("RMP", "BMP", "REL", "BEL") for m in "RST"]
#: the paper's six in tab10's strongest colours, then the S models and the MIQCP controllers
_BY_PRIORITY = ["NL-1", "NL-5", "R-RMP", "R-BMP", "T-RMP", "T-BMP", "S-RMP", "S-BMP", "R-REL", "T-BEL",
                "R-BEL", "T-REL", "S-REL", "S-BEL"]
COLORS = {name: (plt.get_cmap("tab10")(i) if i < 10 else plt.get_cmap("Dark2")(i - 10))
          for i, name in enumerate(_BY_PRIORITY)}
#: errors below this (percent) are drawn at the axis floor: numerically exact tracking
ERROR_FLOOR = 1e-2
METRICS = (("error_mean", "mean rel. error (%)"), ("error_max", "max rel. error (%)"),
           ("time_mean", "mean step time (s)"))


def color(name: str):
    return COLORS.get(name, "black")


def _ordered(names: Iterable[str]) -> list[str]:
    names = set(names)
    return [n for n in ORDER if n in names] + sorted(names - set(ORDER))


def _save(fig, path: Path) -> Path:
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path


def _logy(ax) -> None:
    """Log scale with plain tick labels (2, 5, 10, 0.1), as the paper's axes."""
    ax.set_yscale("log")
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.grid(True, which="both", ls=":", lw=0.5)


def ideal(rows: list[Row], maneuver: int, path: Path) -> Path | None:
    """Mean error, max error and step time vs ``Np``: MILP panels left, MIQCP right, NLP in both."""
    rs = [r for r in ok_rows(rows) if r.config.maneuver == maneuver]
    if not rs:
        return None
    fam = {r.config.controller: target_of(r) for r in rs}
    panels = [p for p in ("milp", "miqcp") if p in fam.values()] or ["nlp"]
    fig, axes = plt.subplots(3, len(panels), figsize=(5.2 * len(panels), 8), squeeze=False, sharex=True,
                             layout="constrained")
    for j, panel in enumerate(panels):
        for i, (metric, label) in enumerate(METRICS):
            ax = axes[i][j]
            data = curves(rs, "horizon", metric)
            for name in _ordered(fam):
                if fam[name] not in (panel, "nlp") or (maneuver, name) not in data:
                    continue
                xs, ys = data[(maneuver, name)]
                ax.plot(xs, ys, "o-", color=color(name), label=name, lw=1.5, ms=4)
            _logy(ax)
            ax.set_ylabel(label)
            if i == 0:
                ax.set_title(f"maneuver {maneuver}, {panel.upper()} controllers")
            if i == 2:
                ax.set_xlabel("prediction horizon Np")
                ax.set_xticks(sorted({r.config.horizon for r in rs}))
        axes[0][j].legend(fontsize=7, ncol=2)
    return _save(fig, path)


def versus(rows: list[Row], maneuver: int, x: str, xlabel: str, path: Path, vline: float | None = None,
           title: str = "", xticks: tuple[float, ...] = ()) -> Path | None:
    """Mean error, max error and step time vs ``x`` (``mu`` or ``peak_acceleration``), one line per controller."""
    rs = [r for r in ok_rows(rows) if r.config.maneuver == maneuver]
    if not rs:
        return None
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8), layout="constrained")
    names = _ordered({r.config.controller for r in rs})
    for ax, (metric, label) in zip(axes, METRICS, strict=True):
        data = curves(rs, x, metric)
        for name in names:
            if (maneuver, name) in data:
                xs, ys = data[(maneuver, name)]
                ax.plot(xs, ys, "o-", color=color(name), label=name, lw=1.5, ms=4)
        if vline is not None:
            ax.axvline(vline, color="k", ls="--", lw=1)
        if xticks:
            ax.set_xticks(list(xticks), [f"{v:g}" for v in xticks])
        _logy(ax)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(label)
    axes[0].legend(fontsize=7, ncol=2)
    fig.suptitle(title or f"maneuver {maneuver}")
    return _save(fig, path)


def disturbance(rows: list[Row], maneuver: int, path: Path) -> Path | None:
    """Tracking error vs time, the disturbed window shaded."""
    rs = [r for r in ok_rows(rows) if r.config.maneuver == maneuver and r.series.get("error")]
    if not rs:
        return None
    fig, ax = plt.subplots(figsize=(7, 3.8), layout="constrained")
    for r in sorted(rs, key=lambda r: _ordered([x.config.controller for x in rs]).index(r.config.controller)):
        ax.plot(r.series["t"], r.series["error"], color=color(r.config.controller), label=r.config.controller, lw=1.5)
    shaded = _window(rs[0])
    if shaded is not None:
        ax.axvspan(*shaded[:2], color="0.85", zorder=0, label=f"mu = {shaded[2]:g}")
    _logy(ax)
    ax.set_ylim(bottom=max(ax.get_ylim()[0], ERROR_FLOOR))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("rel. error (%)")
    ax.set_title(f"friction disturbance, maneuver {maneuver}")
    ax.legend(fontsize=7, ncol=2)
    return _save(fig, path)


def _window(row: Row) -> tuple[float, float, float] | None:
    """The disturbed time window from the run's friction series (where ``mu`` differs from its first value)."""
    t, mu = row.series.get("t"), row.series.get("mu")
    if not t or not mu or row.config.disturbance is None:
        return None
    dt = t[1] - t[0] if len(t) > 1 else 0.05
    hit = [k for k, m in enumerate(mu) if m is not None and abs(m - row.config.disturbance[2]) < 1e-12]
    if not hit:
        return None
    return t[hit[0]] - dt, t[hit[-1]], row.config.disturbance[2]


def disturbance_times(rows: list[Row], path: Path) -> Path | None:
    """Mean step time per maneuver and controller (bars), the paper's values as black markers."""
    ours = mean_time_by_maneuver(rows)
    if not ours:
        return None
    names = _ordered(ours)
    maneuvers = sorted({m for d in ours.values() for m in d})
    fig, ax = plt.subplots(figsize=(8, 3.8), layout="constrained")
    w = 0.8 / len(names)
    for i, name in enumerate(names):
        xs = [maneuvers.index(m) + (i - (len(names) - 1) / 2) * w for m in ours[name]]
        ax.bar(xs, list(ours[name].values()), width=w, color=color(name), label=name)
        ref = paper.DISTURBANCE_MEAN_STEP_TIME.get(name)
        if ref:
            px = [maneuvers.index(m) + (i - (len(names) - 1) / 2) * w for m in ours[name]]
            ax.plot(px, [ref[m - 1] for m in ours[name]], "k_", ms=9, mew=2)
    ax.plot([], [], "k_", ms=9, mew=2, label="paper")
    ax.set_xticks(range(len(maneuvers)), [f"M{m}" for m in maneuvers])
    _logy(ax)
    ax.set_ylabel("mean step time (s)")
    ax.set_title("friction disturbance: mean computation time per control step")
    ax.legend(fontsize=7, ncol=4)
    return _save(fig, path)


def _visible(r: tuple[float, float], pad: float = 0.04) -> tuple[float, float]:
    """A range widened to at least +-4 % on a log axis, so that a one-run box still shows."""
    lo, hi = r
    return min(lo, hi / (1 + pad)), max(hi, lo * (1 + pad))


def summary(rows: list[Row], scenario: str, path: Path) -> Path | None:
    """Error vs time boxes per controller (ours filled, the paper's dashed outline), mean points as squares."""
    boxes = summary_boxes(rows)
    if not boxes:
        return None
    ref = paper.SUMMARY.get(scenario, {})
    fig, ax = plt.subplots(figsize=(7, 5), layout="constrained")
    for name in _ordered(boxes):
        b = boxes[name]
        (t0, t1), (e0, e1) = _visible(b["time_range"]), _visible(b["err_range"])
        ax.add_patch(Rectangle((t0, e0), t1 - t0, e1 - e0, color=color(name), alpha=0.25))
        ax.plot(b["time_mean"], b["err_mean"], "s", color=color(name), label=f"{name} (ours)")
        if name in ref:
            p = ref[name]
            (pt0, pt1), (pe0, pe1) = p["time_range"], sorted(p["err_range"])
            ax.add_patch(Rectangle((pt0, pe0), pt1 - pt0, pe1 - pe0, fill=False, ls="--", ec=color(name)))
            ax.plot(p["time_mean"], p["err_mean"], "s", mfc="none", mec=color(name))
    ax.plot([], [], "s", mfc="none", mec="k", label="paper (dashed boxes)")
    ax.set_xscale("log")
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    _logy(ax)
    ax.autoscale_view()
    ax.set_xlabel("computation time per step (s)")
    ax.set_ylabel("rel. error (%)")
    ax.set_title(f"{scenario}: error vs computation time over all runs")
    ax.legend(fontsize=7, ncol=2, loc="best")
    return _save(fig, path)
