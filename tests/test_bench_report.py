"""The report builds from a small store: CSV tables, valid PNG figures, the paper's numbers beside ours."""

from __future__ import annotations

import concurrent.futures as cf
import csv

import matplotlib.image as mpimg
import pytest
from test_bench_toy import toy_run

from mmps.bench.report import build_report
from mmps.bench.scenarios import RunConfig
from mmps.bench.store import Store
from mmps.bench.sweep import run_sweep
from mmps.errors import MmpsError

PNG = b"\x89PNG\r\n\x1a\n"


def small_store(folder):
    runs = []
    for c in ("NL-5", "T-BMP", "T-BEL"):
        runs += [RunConfig("ideal", "s", c, 1, h, steps=20, preset=None if c == "NL-5" else "fast") for h in (5, 10)]
        runs += [RunConfig("offset", "s", c, 2, 10, mu=mu, steps=20) for mu in (0.7, 1.0)]
        runs += [RunConfig("disturbance", "s", c, m, 10, disturbance=(0.25, 0.5, 0.4)) for m in (1, 2)]
        runs += [RunConfig("limits", "s", c, 1, 10, mu=0.85, peak_acceleration=a, steps=20) for a in (4.9, 8.2)]
    runs.append(RunConfig("ideal", "s", "BROKEN", 1, 5))
    with Store(folder) as st, cf.ThreadPoolExecutor(2) as ex:
        s = run_sweep(runs, st, toy_run, code_version="v", spec_hashes={"s": "h"}, executor=ex, progress=False)
    assert s.ok == len(runs) - 1 and s.failed == 1
    return len(runs)


def test_report_from_small_store(tmp_path):
    n = small_store(tmp_path)
    files = build_report(tmp_path)
    pngs = [f for f in files if f.suffix == ".png"]
    names = {f.name for f in pngs}
    assert names == {"ideal-maneuver-1.png", "offset-maneuver-2.png", "summary-offset.png",
                     "disturbance-maneuver-1.png", "disturbance-maneuver-2.png", "disturbance-times.png",
                     "summary-disturbance.png", "limits-maneuver-1.png"}
    for f in pngs:
        assert f.read_bytes()[:8] == PNG, f
        img = mpimg.imread(f)
        assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100
    with open(tmp_path / "runs.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == n and sum(r["status"] == "failed" for r in rows) == 1
    md = (tmp_path / "report.md").read_text()
    for title in ("## Ideal case", "## Friction offset", "## Friction disturbance", "## Handling limits",
                  "## Failed runs"):
        assert title in md
    assert "Hybrid controllers' preset: `fast` (4 runs), `unrecorded` (12 runs)" in md
    assert {r["preset"] for r in rows if r["controller"] == "T-BMP"} == {"fast", ""}
    assert "(6.39)" in md and "(4.68)" in md  # the paper's NL-5 disturbance times for M1, M2 beside ours
    assert "| NL-5 | 2 |" in md and "10.2" in md  # offset summary: NL-5's paper point 10.20 s
    for f in files:
        if f.suffix == ".png":
            assert f"]({f.relative_to(tmp_path).as_posix()})" in md


def test_report_only_for_what_the_store_holds(tmp_path):
    with Store(tmp_path) as st, cf.ThreadPoolExecutor(1) as ex:
        run_sweep([RunConfig("ideal", "s", "T-BMP", 3, 10, steps=10)], st, toy_run, code_version="v",
                  spec_hashes={"s": "h"}, executor=ex, progress=False)
    files = build_report(tmp_path)
    assert sorted(f.name for f in files if f.suffix == ".png") == ["ideal-maneuver-3.png"]
    md = (tmp_path / "report.md").read_text()
    assert "## Ideal case" in md and "Friction" not in md


def test_report_without_store_is_a_clear_error(tmp_path):
    with pytest.raises(MmpsError, match="no results store"):
        build_report(tmp_path)
