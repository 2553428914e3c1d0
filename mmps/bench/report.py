"""``DIR/report.md`` with CSV tables and PNG figures from the results store in ``DIR``.

Only what the store holds is reported: a scenario without successful runs gets no section, a
maneuver without runs no figure. Beside our numbers stand the paper's where it publishes them
(:mod:`mmps.bench.paper`: the disturbance mean step times, the summary boxes).
"""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path
from typing import Any

from mmps.bench import claims, figures, paper
from mmps.bench.scenarios import SCENARIO_ORDER
from mmps.bench.store import Row, Store
from mmps.bench.tables import (
    RUN_COLUMNS,
    flat,
    markdown,
    mean_time_by_maneuver,
    ok_rows,
    summary_boxes,
    target_of,
    write_csv,
)
from mmps.errors import MmpsError

TITLES = {"ideal": "Ideal case", "offset": "Friction offset", "disturbance": "Friction disturbance",
          "limits": "Handling limits"}


def build_report(folder: str | Path, counts: dict[str, int] | None = None) -> list[Path]:
    """Write the CSV tables, PNG figures and ``report.md`` into ``folder``; returns the files written.
    ``counts`` (if given) receives ``rows`` (reported) and ``skipped`` (stored rows that could not be read)."""
    folder = Path(folder)
    if not (folder / "results.sqlite").is_file():
        raise MmpsError(f"{folder}: no results store (results.sqlite) here; run 'mmps bench --out {folder}' first")
    with Store(folder, readonly=True) as st:
        stored = st.rows()
        last = st.get_meta("last_sweep")
        unreadable = st.skipped
    rows = [r for r in stored if usable(r)]
    skipped = unreadable + len(stored) - len(rows)
    if counts is not None:
        counts.update(rows=len(rows), skipped=skipped)
    if not isinstance(last, dict) or not all(isinstance(last.get(k), (int, float)) for k in _LAST_NUMBERS):
        last = None
    figdir = folder / "figures"
    figdir.mkdir(exist_ok=True)
    written: list[Path] = [write_csv(folder / "runs.csv", (flat(r) for r in rows), RUN_COLUMNS)]
    by: dict[str, list[Row]] = defaultdict(list)
    for r in rows:  # runs on the higher-fidelity plant get their own sections ("offset-hf", ...)
        by[r.config.scenario + ("" if r.config.plant == "single-track" else "-hf")].append(r)
    n_ok = sum(r.status == "ok" for r in rows)
    md = ["# mmps benchmark report", "",
          f"Store `{folder / 'results.sqlite'}`: {len(rows)} runs, {n_ok} ok, {len(rows) - n_ok} failed. "
          f"Code versions: {', '.join(sorted({r.code_version for r in rows})) or '–'}; spec hashes: "
          f"{', '.join(sorted({r.spec_hash for r in rows})) or '–'}. All runs: [runs.csv](runs.csv).", "",
          "Errors are the relative tracking error in percent (`e(k) = 100 ||D(x - x_ref)|| / ||D x_ref||`, D the "
          "inverse state bounds); times are wall seconds per control step (model update + solve). The paper's "
          "numbers (MATLAB, Gurobi, KNITRO on a 4-core Xeon) stand beside ours where it publishes them.", "",
          preset_line(rows), ""]
    if skipped:
        md += [f"**{skipped} stored row(s) could not be read (damaged JSON, configuration or metrics) and are "
               "left out of every table below.**", ""]
    if last:
        md += [f"Last sweep (`mmps {last.get('command', 'bench')}`): {last['runs']} runs, {last['skipped']} already "
               f"stored, {last['ok']} ok, {last['failed']} failed, {last['lost']} lost, wall time "
               f"{last['wall_time']:.1f} s on {last['engine']} ({last.get('cpus')} CPUs, {last.get('machine')}).", ""]
    order = [s for s in SCENARIO_ORDER if s in by] + sorted(set(by) - set(SCENARIO_ORDER))
    for scen in order:
        rs = by[scen]
        if not ok_rows(rs):
            continue
        written.append(write_csv(folder / f"{scen}.csv", (flat(r) for r in rs), RUN_COLUMNS))
        base = rs[0].config.scenario
        title = TITLES.get(base, base) + (", high-fidelity plant" if scen != base else "")
        md += [f"## {title}", "", f"Runs: [{scen}.csv]({scen}.csv).", ""]
        section = _SECTIONS.get(base, _generic)
        sub = figdir if scen == base else figdir / "high-fidelity"
        sub.mkdir(exist_ok=True)
        md += section(rs, scen, folder, sub, written)
        md += _outcomes(rs)
    md += claims.section(rows)
    failed = [r for r in rows if r.status != "ok"]
    if failed:
        md += ["## Failed runs", "", markdown(["run", "error"], [[r.config.label(), (r.error or "").splitlines()[0]]
                                                               for r in failed]), ""]
    report = folder / "report.md"
    report.write_text("\n".join(md) + "\n")
    written.append(report)
    return written


def preset_line(rows: list[Row]) -> str:
    """Which preset produced the hybrid controllers' rows (``docs/controller.md``)."""
    counts: dict[str, int] = defaultdict(int)
    for r in rows:
        if target_of(r) in ("milp", "miqcp"):
            counts[r.config.preset or "unrecorded"] += 1
    if not counts:
        return "No hybrid-controller runs."
    return ("Hybrid controllers' preset: " + ", ".join(f"`{p}` ({n} runs)" for p, n in sorted(counts.items()))
            + " (`fast`: per-step tightening and the LP incumbent; `paper`: the paper's plain solve; same optimum). "
            "Each run's preset is in runs.csv.")


#: numbers the "last sweep" line needs
_LAST_NUMBERS = ("runs", "skipped", "ok", "failed", "lost", "wall_time")
#: metrics every ok row's tables need, as numbers (None allowed: a metric not measured)
_NEEDED = ("error_mean", "error_max", "time_mean")


def _number(v: Any) -> bool:
    return v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))


def usable(row: Row) -> bool:
    """A row the tables and figures can take: ok rows with numeric metrics and equal-length numeric series."""
    if row.status not in ("ok", "failed") or not isinstance(row.error, (str, type(None))):
        return False
    if row.status != "ok":
        return True
    if not all(_number(row.metrics.get(k)) for k in _NEEDED) or not isinstance(row.metrics.get("statuses", {}), dict):
        return False
    series = [row.series.get(k) for k in ("t", "error", "mu") if k in row.series]
    numeric = all(isinstance(v, list) and all(_number(x) for x in v) for v in series)
    return numeric and len({len(v) for v in series}) <= 1


def _fig(written: list[Path], folder: Path, path: Path | None, caption: str) -> list[str]:
    if path is None:
        return []
    written.append(path)
    return [f"![{caption}]({path.relative_to(folder).as_posix()})", ""]


def _grid(rs: list[Row], maneuver: int, x: str, fmt: str) -> str:
    """Controllers x values of ``x``; each cell ``mean / max error (%) / mean time (s)``."""
    cells: dict[str, dict[Any, str]] = defaultdict(dict)
    xs = set()
    for r in ok_rows(rs):
        if r.config.maneuver != maneuver:
            continue
        xv = getattr(r.config, x)
        xs.add(xv)
        m = r.metrics
        cells[r.config.controller][xv] = f"{m['error_mean']:.2f} / {m['error_max']:.2f} / {m['time_mean']:.3f}"
    cols = sorted(xs, key=lambda v: (v is None, v))
    head = ["controller"] + [fmt.format(v) if v is not None else "nominal" for v in cols]
    return markdown(head, [[c] + [cells[c].get(v, "–") for v in cols] for c in figures._ordered(cells)])


def _maneuvers(rs: list[Row]) -> list[int]:
    return sorted({r.config.maneuver for r in ok_rows(rs)})


def _ideal(rs, scen, folder, figdir, written) -> list[str]:
    md = ["Cells: mean error (%) / max error (%) / mean step time (s), per prediction horizon Np.", ""]
    for m in _maneuvers(rs):
        md += [f"### Maneuver {m}", "", _grid(rs, m, "horizon", "Np={}"), ""]
        md += _fig(written, folder, figures.ideal(rs, m, figdir / f"ideal-maneuver-{m}.png"),
                   f"ideal case, maneuver {m}")
    return md


def _offset(rs, scen, folder, figdir, written) -> list[str]:
    md = ["Cells: mean error (%) / max error (%) / mean step time (s), per road friction mu of the plant.", ""]
    for m in _maneuvers(rs):
        md += [f"### Maneuver {m}", "", _grid(rs, m, "mu", "mu={:.2f}"), ""]
        md += _fig(written, folder, figures.versus(rs, m, "mu", "road friction mu", figdir / f"offset-maneuver-{m}.png",
                                                   title=f"friction offset, maneuver {m}"), f"offset, maneuver {m}")
    md += _summary(rs, scen, folder, figdir, written)
    return md


def _disturbance(rs, scen, folder, figdir, written) -> list[str]:
    md = []
    for m in _maneuvers(rs):
        md += _fig(written, folder, figures.disturbance(rs, m, figdir / f"disturbance-maneuver-{m}.png"),
                   f"disturbance, maneuver {m}")
    ours = mean_time_by_maneuver(rs)
    ms = sorted({m for d in ours.values() for m in d})
    body = []
    for c in figures._ordered(ours):
        ref = paper.DISTURBANCE_MEAN_STEP_TIME.get(c)
        body.append([c] + [f"{ours[c][m]:.3f}" + (f" ({ref[m - 1]:.2f})" if ref else "") if m in ours[c] else "–"
                           for m in ms])
    md += ["Mean step time (s) per maneuver, ours (paper's in parentheses):", "",
           markdown(["controller"] + [f"M{m}" for m in ms], body), ""]
    md += _fig(written, folder, figures.disturbance_times(rs, figdir / "disturbance-times.png"),
               "disturbance: mean step times")
    errs = defaultdict(dict)
    for r in ok_rows(rs):
        errs[r.config.controller][r.config.maneuver] = f"{r.metrics['error_mean']:.2f} / {r.metrics['error_max']:.2f}"
    md += ["Mean / max error (%) per maneuver:", "",
           markdown(["controller"] + [f"M{m}" for m in ms], [[c] + [errs[c].get(m, "–") for m in ms]
                                                             for c in figures._ordered(errs)]), ""]
    md += _summary(rs, scen, folder, figdir, written)
    return md


def _summary(rs, scen, folder, figdir, written) -> list[str]:
    boxes = summary_boxes(rs)
    ref = paper.SUMMARY.get(scen, {})
    body = []
    for c in figures._ordered(boxes):
        b, p = boxes[c], ref.get(c)
        body.append([c, b["runs"], f"{b['time_mean']:.3f}", p and p["time_mean"], f"{b['err_mean']:.2f}",
                     p and p["err_mean"], "{:.3f}-{:.3f}".format(*b["time_range"]),
                     p and "{}-{}".format(*p["time_range"]), "{:.2f}-{:.2f}".format(*b["err_range"]),
                     p and "{}-{}".format(*sorted(p["err_range"]))])
    cols = ["controller", "runs", "time_mean", "err_mean", "time_min", "time_max", "err_min", "err_max"]
    written.append(write_csv(folder / f"summary-{scen}.csv", (
        {"controller": c, "runs": b["runs"], "time_mean": b["time_mean"], "err_mean": b["err_mean"],
         "time_min": b["time_range"][0], "time_max": b["time_range"][1], "err_min": b["err_range"][0],
         "err_max": b["err_range"][1]} for c, b in boxes.items()), cols))
    md = [f"### Summary: error vs computation time ({scen})", "",
          "Per controller over this scenario's runs: mean of the runs' mean step times and mean errors, and "
          "their ranges (the paper's Fig. comp).", "",
          markdown(["controller", "runs", "time (s)", "paper", "error (%)", "paper", "time range", "paper",
                    "error range", "paper"], body), ""]
    return md + _fig(written, folder, figures.summary(rs, scen, figdir / f"summary-{scen}.png"), f"summary {scen}")


def _limits(rs, scen, folder, figdir, written) -> list[str]:
    md = ["Cells: mean error (%) / max error (%) / mean step time (s), per target peak acceleration of the "
          "reference (m/s^2); the figures use the reference's achieved peak.", ""]
    mus = {r.config.mu for r in rs if r.config.mu is not None}
    mu_g = 9.81 * min(mus) if mus else paper.LIMITS_MU_G
    for m in _maneuvers(rs):
        md += [f"### Maneuver {m}", "", _grid(rs, m, "peak_acceleration", "{:.2f}"), ""]
        md += _fig(written, folder, figures.versus(rs, m, "peak_acceleration", "peak |a| of the reference (m/s^2)",
                                                   figdir / f"limits-maneuver-{m}.png", vline=mu_g,
                                                   xticks=(0.5 * 9.81, *paper.LIMITS_TICKS),
                                                   title=f"handling limits, maneuver {m} (dashed: mu g)"),
                   f"handling limits, maneuver {m}")
    return md


def _outcomes(rs: list[Row]) -> list[str]:
    """Per controller: how often the plan was a fallback, true-constraint violations, solver statuses."""
    acc: dict[str, dict[str, Any]] = defaultdict(lambda: {"runs": 0, "steps": 0, "fallbacks": 0, "violations": 0,
                                                          "statuses": defaultdict(int)})
    for r in ok_rows(rs):
        a = acc[r.config.controller]
        a["runs"] += 1
        a["steps"] += int(r.metrics.get("steps") or 0)
        a["fallbacks"] += int(r.metrics.get("fallbacks") or 0)
        a["violations"] += int(r.metrics.get("violations") or 0)
        for k, v in (r.metrics.get("statuses") or {}).items():
            a["statuses"][k] += int(v)
    body = [[c, a["runs"], a["steps"], f"{100 * a['fallbacks'] / max(a['steps'], 1):.0f} %", a["violations"],
             ", ".join(f"{k} {v}" for k, v in sorted(a["statuses"].items()))] for c, a in
            ((c, acc[c]) for c in figures._ordered(acc))]
    return ["Solver outcomes (steps whose applied plan is the shifted previous one = fallback; steps violating a "
            "true constraint of the plant):", "",
            markdown(["controller", "runs", "steps", "fallback", "violations", "statuses"], body), ""]


def _generic(rs, scen, folder, figdir, written) -> list[str]:
    md = []
    for m in _maneuvers(rs):
        md += [f"### Maneuver {m}", "", _grid(rs, m, "horizon", "Np={}"), ""]
    return md


_SECTIONS = {"ideal": _ideal, "offset": _offset, "disturbance": _disturbance, "limits": _limits}
