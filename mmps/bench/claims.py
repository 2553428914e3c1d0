"""The paper's claims checked against a results store: confirmed, refuted, or not tested by this store.

The claims are the ``claims:`` list of the team's ``paper-numbers.yaml`` (found by :func:`claims_file`).
Each claim we can test has a check here, matched by a phrase of its text (:data:`CHECKS`); a check
takes the store's successful runs of one plant and returns our numbers, the paper's and the runs
behind them, or ``None`` when the store lacks the runs it needs ("not tested by this store"). Claims
are checked per plant: on the single-track plant tracking its own references (the paper's ideal
setting for its models) and on the higher-fidelity plant. The thresholds that turn numbers into a
verdict are written in each check's ``rule`` and shown in the report.
"""

from __future__ import annotations

import os
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from mmps.bench.store import Row
from mmps.bench.tables import markdown, ok_rows

#: the environment variable naming the paper-numbers file
ENV = "MMPS_PAPER_NUMBERS"
MODELS = ("R", "S", "T")
#: the hybrid controllers the paper keeps after the ideal case (scenarios.yaml ``selected``): its claims
#: on "the hybrid controllers" of the disturbance and limits scenarios are about these four
SELECTED = ("R-RMP", "R-BMP", "T-RMP", "T-BMP")


@dataclass
class Verdict:
    """One claim's outcome: ``verdict`` in confirmed / refuted / not tested, numbers and runs behind it."""

    claim: str
    verdict: str
    ours: str = ""
    paper: str = ""
    rule: str = ""
    runs: str = ""


def claims_file() -> Path | None:
    """``$MMPS_PAPER_NUMBERS``, else ``reference/paper-numbers.yaml`` in the checkout or in the shared
    folder beside it, else None."""
    if os.environ.get(ENV):
        return Path(os.environ[ENV])
    root = Path(__file__).resolve().parents[2]
    for p in (root / "reference" / "paper-numbers.yaml", root.parent / "shared" / "reference" / "paper-numbers.yaml",
              root.parents[1] / "shared" / "reference" / "paper-numbers.yaml"):
        if p.is_file():
            return p
    return None


def load_claims(path: Path | None = None) -> list[str]:
    import yaml

    path = path or claims_file()
    if path is None or not Path(path).is_file():
        return []
    data = yaml.safe_load(Path(path).read_text()) or {}
    return [str(c) for c in data.get("claims") or []]


# ------------------------------------------------------------------ helpers
def _sel(rows: list[Row], scenario: str, **want) -> list[Row]:
    out = []
    for r in rows:
        c = r.config
        if c.scenario != scenario:
            continue
        if all((getattr(c, k) in v) if isinstance(v, (set, tuple, list)) else getattr(c, k) == v
               for k, v in want.items()):
            out.append(r)
    return out


def _model(controller: str) -> str | None:
    head = controller.split("-", 1)[0]
    return head if head in MODELS and "-" in controller else None


def _mean(rows: list[Row], key: str) -> float:
    return float(np.mean([r.metrics[key] for r in rows])) if rows else float("nan")


def _by(rows: list[Row], field: Callable[[Row], object]) -> dict[object, list[Row]]:
    out: dict[object, list[Row]] = defaultdict(list)
    for r in rows:
        out[field(r)].append(r)
    return out


def _runs(rows: list[Row]) -> str:
    ctrl = sorted({r.config.controller for r in rows})
    man = sorted({r.config.maneuver for r in rows})
    return f"{len(rows)} runs of {', '.join(ctrl)}; maneuvers {', '.join(map(str, man))}"


def _ok(flag: bool) -> str:
    return "confirmed" if flag else "refuted"


def _hybrid(c: str) -> bool:
    return _model(c) is not None


# ------------------------------------------------------------------ checks (rows of one plant, ok only)
def _milp_vs_miqcp(rows):
    rs = [r for r in _sel(rows, "ideal", maneuver=2) if r.metrics.get("target") in ("milp", "miqcp")]
    milp = [r for r in rs if r.metrics["target"] == "milp"]
    miqcp = [r for r in rs if r.metrics["target"] == "miqcp"]
    if not milp or not miqcp:
        return None
    e1, e2, t1, t2 = _mean(milp, "error_mean"), _mean(miqcp, "error_mean"), _mean(milp, "time_mean"), \
        _mean(miqcp, "time_mean")
    return (_ok(e1 < e2 and t1 < t2), f"MILP {e1:.2f} % / {t1:.3f} s, MIQCP {e2:.2f} % / {t2:.3f} s",
            "MILP more accurate and faster", "mean error and mean step time over all MILP vs all MIQCP runs",
            _runs(rs))


def _horizon(rows):
    rs = _sel(rows, "ideal")
    by = _by(rs, lambda r: r.config.horizon)
    if len(by) < 3:
        return None
    err = {h: _mean(v, "error_mean") for h, v in sorted(by.items())}
    best = min(err.values())
    suitable = min(h for h, e in err.items() if e <= 1.1 * best)
    return (_ok(suitable in (10, 15)), "mean error by Np: " + ", ".join(f"{h}: {e:.2f} %" for h, e in err.items())
            + f"; smallest Np within 10 % of the best: {suitable}", "Np = 10 or 15",
            "the smallest Np whose mean error is within 10 % of the best Np's is 10 or 15", _runs(rs))


def _t_model(rows):
    rs = [r for r in _sel(rows, "ideal") if _hybrid(r.config.controller)]
    by = _by(rs, lambda r: _model(r.config.controller))
    if not {"R", "T"} <= set(by) or len({r.config.horizon for r in rs}) < 2:
        return None
    err = {m: _mean(v, "error_mean") for m, v in by.items()}
    slope = {}
    for m, v in by.items():
        hs = _by(v, lambda r: r.config.horizon)
        if len(hs) >= 2:
            h = np.array(sorted(hs), float)
            slope[m] = float(np.polyfit(h, [_mean(hs[k], "time_mean") for k in sorted(hs)], 1)[0])
    ok = min(err, key=err.get) == "T" and min(slope, key=slope.get) == "T"
    return (_ok(ok), "mean error " + ", ".join(f"{m}: {e:.2f} %" for m, e in sorted(err.items())) + "; time slope "
            + ", ".join(f"{m}: {s * 1e3:.2f} ms per Np" for m, s in sorted(slope.items())),
            "T most accurate, T's time grows slowest", "T has the smallest mean error and the smallest slope of "
            "mean step time over Np (least squares)", _runs(rs))


def _t_cornering(rows):
    rs = [r for r in _sel(rows, "ideal", maneuver=(3, 4, 5)) if _model(r.config.controller) == "T"]
    if not rs:
        return None
    e, emax = _mean(rs, "error_mean"), max(r.metrics["error_max"] for r in rs)
    return (_ok(e < 4.5 and emax < 10), f"mean {e:.2f} %, max {emax:.2f} %", "mean < 4.5 %, max < 10 %",
            "mean over the T controllers' runs of maneuvers 3-5 below 4.5 %, largest max below 10 %", _runs(rs))


def _offset_times(rows):
    rs = _sel(rows, "offset")
    hyb = [r for r in rs if _hybrid(r.config.controller)]
    nl = [r for r in rs if r.config.controller.startswith("NL-")]
    if not hyb or not nl:
        return None
    spread = []
    for _, v in _by(hyb, lambda r: (r.config.controller, r.config.maneuver)).items():
        t = np.array([r.metrics["time_mean"] for r in v])
        if len(t) > 1:
            spread.append(float(t.std() / t.mean()))
    by_m = {m: _mean(v, "time_mean") for m, v in _by(nl, lambda r: r.config.maneuver).items()}
    if not spread or not {3, 5} & set(by_m) or 2 not in by_m:
        return None
    rises = all(by_m[m] > by_m[2] for m in (3, 5) if m in by_m)
    cv = max(spread)
    return (_ok(cv < 0.25 and rises), f"hybrid time spread over mu (largest std/mean) {cv:.2f}; NL mean time by "
            "maneuver " + ", ".join(f"M{m}: {t:.3f} s" for m, t in sorted(by_m.items())),
            "hybrid flat in mu; NL slower in M3, M5", "every hybrid (controller, maneuver) has std/mean of its mean "
            "step time over mu below 0.25, and the NL mean time in M3 and M5 exceeds M2's", _runs(rs))


def _nl5_vs_nl1(rows):
    a, b = _sel(rows, "offset", maneuver=5, controller="NL-5"), _sel(rows, "offset", maneuver=5, controller="NL-1")
    if not a or not b:
        return None
    ratio = _mean(a, "time_mean") / _mean(b, "time_mean")
    return (_ok(5 <= ratio <= 20), f"NL-5 / NL-1 time {ratio:.1f}x", "about 10x", "ratio of mean step times in "
            "[5, 20]", _runs(a + b))


def _recovery(rows):
    rs = _sel(rows, "disturbance", maneuver=1)
    if not rs:
        return None
    worst = {}
    for r in rs:
        mu = r.series.get("mu") or []
        err = r.series.get("error") or []
        low = [k for k, m in enumerate(mu) if m is not None and m < (r.config.disturbance or (0, 0, 1))[2] + 1e-9]
        if not low or low[-1] + 5 >= len(err):
            continue
        worst[r.config.controller] = max(worst.get(r.config.controller, 0.0), float(err[low[-1] + 5]))
    if not worst:
        return None
    return (_ok(all(v < 5 for v in worst.values())), "error five steps after the window: "
            + ", ".join(f"{c} {v:.2f} %" for c, v in sorted(worst.items())), "all below 5 %",
            "every controller's error five control steps after the last low-friction step is below 5 %", _runs(rs))


def _nl5_vs_hybrid(rows):
    rs = _sel(rows, "disturbance")
    nl5 = [r for r in rs if r.config.controller == "NL-5"]
    every = _by([r for r in rs if _hybrid(r.config.controller)], lambda r: r.config.controller)
    hyb = {c: v for c, v in every.items() if c in SELECTED}
    if not nl5 or not hyb:
        return None
    t5 = _mean(nl5, "time_mean")
    slowest = max(hyb, key=lambda c: _mean(hyb[c], "time_mean"))
    ratio = t5 / _mean(hyb[slowest], "time_mean")
    ours = f"NL-5 / {slowest} (slowest of the paper's four) {ratio:.1f}x"
    top = max(every, key=lambda c: _mean(every[c], "time_mean"))
    if top != slowest:
        ours += f"; NL-5 / {top} (slowest hybrid in the store) {t5 / _mean(every[top], 'time_mean'):.1f}x"
    return (_ok(ratio >= 5), ours, "10x", "ratio of mean step times at least 5, against the slowest of "
            + ", ".join(SELECTED), _runs(rs))


def _tbmp_summary(rows):
    out = []
    for scen in ("offset", "disturbance"):
        a, b = _sel(rows, scen, controller="T-BMP"), _sel(rows, scen, controller="NL-5")
        if a and b:
            out.append((scen, _mean(a, "error_mean"), _mean(b, "error_mean"), _mean(a, "time_mean"),
                        _mean(b, "time_mean"), a + b))
    if not out:
        return None
    ok = all(ta <= 0.1 * tb and ea <= eb + 1.5 for _, ea, eb, ta, tb, _ in out)
    ours = "; ".join(f"{s}: NL-5 {eb:.2f} % / {tb:.3f} s, T-BMP {ea:.2f} % / {ta:.3f} s"
                     for s, ea, eb, ta, tb, _ in out)
    return (_ok(ok), ours, "offset 8.7 -> 9.7 %, 10.2 -> 0.3 s; disturbance 9.5 -> 8.7 %, 8.3 -> 0.4 s",
            "in each scenario T-BMP takes at most 10 % of NL-5's time with at most 1.5 points more error",
            _runs([r for o in out for r in o[5]]))


def _limits_nl5(rows):
    rs = [r for r in _sel(rows, "limits") if (r.metrics.get("peak_acceleration_ref") or r.config.peak_acceleration
                                                  or 0) > 6.2]
    lv = _by(rs, lambda r: r.config.peak_acceleration)
    peers = ("T-BMP", "R-BMP", "R-RMP")
    checked, ok, ratios, lines = 0, True, [], []
    for a, v in sorted(lv.items()):
        c = {r.config.controller: r for r in v}
        if "NL-5" not in c or not all(p in c for p in peers):
            continue
        checked += 1
        n5 = c["NL-5"].metrics
        ok &= all(n5["error_mean"] > c[p].metrics["error_mean"] and n5["error_max"] > c[p].metrics["error_max"]
                  for p in peers)
        ratios.append(n5["time_mean"] / max(c[p].metrics["time_mean"] for p in peers))
        lines.append(f"a={a:g}: NL-5 {n5['error_mean']:.2f}/{n5['error_max']:.2f} %, best peer "
                     f"{min(c[p].metrics['error_mean'] for p in peers):.2f} %")
    if not checked:
        return None
    ok &= min(ratios) >= 10
    return (_ok(ok), "; ".join(lines) + f"; NL-5 time / slowest peer {min(ratios):.1f}-{max(ratios):.1f}x",
            "NL-5 worse (mean and max) than T-BMP, R-BMP, R-RMP, ~20x time", "at every level above 6.2 m/s^2, "
            "NL-5's mean and max error exceed each peer's and its time is at least 10x the slowest peer's", _runs(rs))


def _boundary(rows):
    rs = _sel(rows, "limits")
    if not rs:
        return None
    top = max(r.config.peak_acceleration or 0 for r in rs)
    at = [r for r in rs if (r.config.peak_acceleration or 0) == top]
    milp = [r for r in at if r.metrics.get("target") == "milp"]
    nlp = [r for r in at if r.metrics.get("target") == "nlp"]
    if not milp or not nlp:
        return None
    bm = min(milp, key=lambda r: r.metrics["error_mean"])
    bn = min(nlp, key=lambda r: r.metrics["error_mean"])
    er = bm.metrics["error_mean"] / bn.metrics["error_mean"]
    tr = bm.metrics["time_mean"] / bn.metrics["time_mean"]
    return (_ok(er < 1 and tr < 0.1), f"at a={top:g}: best MILP {bm.config.controller} has {100 * er:.0f} % of best "
            f"NLP {bn.config.controller}'s error and {100 * tr:.0f} % of its time", "30 % of the error, 95 % "
            "less time", "the best MILP controller's mean error is below the best NLP's and its time below 10 % of "
            "it", _runs(at))


def _tbmp_best(rows):
    rs = [r for r in _sel(rows, "limits") if r.config.controller in SELECTED]
    by = _by(rs, lambda r: r.config.controller)
    if "T-BMP" not in by or len(by) < 2 or len({r.config.peak_acceleration for r in rs}) < 2:
        return None
    steady, growth = {}, {}
    for c, v in by.items():
        v = sorted(v, key=lambda r: r.config.peak_acceleration or 0)
        steady[c] = float(np.std([r.metrics["time_mean"] for r in v]))
        growth[c] = v[-1].metrics["error_mean"] - v[0].metrics["error_mean"]
    ok = min(steady, key=steady.get) == "T-BMP" and min(growth, key=growth.get) == "T-BMP"
    return (_ok(ok), "time std " + ", ".join(f"{c} {s * 1e3:.1f} ms" for c, s in sorted(steady.items()))
            + "; error growth " + ", ".join(f"{c} {g:+.2f}" for c, g in sorted(growth.items())),
            "T-BMP steadiest, least error growth", "T-BMP has the smallest std of mean step time over the levels "
            "and the smallest error growth from the lowest to the highest level among " + ", ".join(SELECTED),
            _runs(rs))


#: phrase of the claim text -> its check
CHECKS: dict[str, Callable] = {
    "MILP controllers beat MIQCP": _milp_vs_miqcp,
    "Suitable horizon": _horizon,
    "T model yields the best accuracy": _t_model,
    "cornering maneuvers 3-5": _t_cornering,
    "time does not vary with friction offset": _offset_times,
    "NL-5 costs about 10x NL-1": _nl5_vs_nl1,
    "recover below 5 %": _recovery,
    "NL-5 needs 10x the time": _nl5_vs_hybrid,
    "Offset summary": _tbmp_summary,
    "Handling limits (mu = 0.85)": _limits_nl5,
    "At the acceleration boundary": _boundary,
    "T-BMP is the best hybrid controller": _tbmp_best,
}


def check(claims: list[str], rows: list[Row]) -> list[Verdict]:
    """Each claim against ``rows`` (one plant's runs)."""
    rows = ok_rows(rows)
    out = []
    for text in claims:
        fn = next((f for phrase, f in CHECKS.items() if phrase in text), None)
        if fn is None:
            out.append(Verdict(text, "not tested", rule="no check implemented"))
            continue
        res = fn(rows)
        if res is None:
            out.append(Verdict(text, "not tested", rule="this store lacks the runs the check needs"))
        else:
            verdict, ours, paper, rule, runs = res
            out.append(Verdict(text, verdict, ours, paper, rule, runs))
    return out


def section(rows: list[Row], claims: list[str] | None = None) -> list[str]:
    """The report's markdown section: per plant in the store, each claim's verdict with the numbers."""
    claims = load_claims() if claims is None else claims
    md = ["## The paper's claims", ""]
    if not claims:
        return md + [f"No claims file found (set ${ENV} to the team's paper-numbers.yaml).", ""]
    md += ["Each claim of `paper-numbers.yaml` against this store's runs, per plant: confirmed or refuted by the "
           "rule shown, or not tested when the store lacks the runs. Single-track: the prediction models' own "
           "nonlinear model tracking references it generated (the own-model case); high-fidelity: a plant and "
           "references no controller was built from.", ""]
    plants = sorted({r.config.plant for r in rows}, key=lambda p: p != "single-track") or ["single-track"]
    for plant in plants:
        vs = check(claims, [r for r in rows if r.config.plant == plant])
        counts = {k: sum(v.verdict == k for v in vs) for k in ("confirmed", "refuted", "not tested")}
        md += [f"### Plant: {plant}", "", ", ".join(f"{v} {k}" for k, v in counts.items()) + ".", "",
               markdown(["claim", "verdict", "ours", "paper", "rule", "runs"],
                        [[v.claim, f"**{v.verdict}**", v.ours, v.paper, v.rule, v.runs] for v in vs]), ""]
    return md
