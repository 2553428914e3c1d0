"""``mmps report DIR``: CSV tables, PNG figures and report.md from a benchmark results store."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "report", help="tables, figures and report.md from an 'mmps bench' results folder",
        description="Write DIR/runs.csv, per-scenario CSV tables, DIR/figures/*.png mirroring the paper's figures "
                    "and DIR/report.md (our numbers beside the paper's) from DIR/results.sqlite.")
    p.add_argument("dir", type=Path, metavar="DIR", help="the folder 'mmps bench --out' wrote")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from mmps.bench.report import build_report

    counts: dict[str, int] = {}
    files = build_report(args.dir, counts)
    if counts.get("skipped"):
        print(f"mmps report: skipped {counts['skipped']} stored row(s) that could not be read (see report.md)",
              file=sys.stderr)
    n_png = sum(f.suffix == ".png" for f in files)
    n_csv = sum(f.suffix == ".csv" for f in files)
    print(f"wrote {n_csv} CSV tables, {n_png} figures and {args.dir / 'report.md'}")
    return 0
