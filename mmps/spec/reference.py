"""Reference trajectories: a constant mapping or a CSV file with columns ``t`` and state names.

CSV: a header row ``t, <states...>[, <inputs...>]`` (any column order; every state required;
inputs optional, missing inputs are 0 when any input is given), then numeric rows with strictly
increasing ``t``. When the model has a ``sample_time`` the rows are resampled by linear
interpolation onto the control grid ``t_0 + k * sample_time`` up to the last ``t`` (rows already on the
grid are kept exactly).
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np

from mmps.spec.check import Where, suggest
from mmps.spec.problem import Reference
from mmps.spec.safeyaml import read_text

MAX_ROWS = 1_000_000


def read_csv_reference(path: Path, states: list[str], inputs: list[str], sample_time: float | None,
                       where: Where) -> Reference:
    name = str(path)
    text = read_text(path, name)
    rows = list(csv.reader(io.StringIO(text)))
    rows = [r for r in rows if r and any(c.strip() for c in r)]
    fw = Where(name)
    if not rows:
        raise where.error(f"the reference file {name} is empty")
    header = [c.strip() for c in rows[0]]
    known = ["t"] + states + inputs
    for c in header:
        if c not in known:
            raise fw.error(f"unknown column {c!r}{suggest(c, known)} (columns: t, states, optionally inputs)")
    if len(set(header)) != len(header):
        raise fw.error("duplicate column names in the header")
    missing = [c for c in ["t"] + states if c not in header]
    if missing:
        raise fw.error(f"missing column(s) {', '.join(missing)} (need t and every state)")
    if len(rows) - 1 > MAX_ROWS:
        raise fw.error(f"{len(rows) - 1} rows (limit {MAX_ROWS})")
    if len(rows) < 2:
        raise fw.error("no data rows after the header")
    data = np.empty((len(rows) - 1, len(header)))
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise fw.error(f"line {i}: {len(row)} values, expected {len(header)}")
        for j, cell in enumerate(row):
            try:
                v = float(cell)
            except ValueError:
                raise fw.error(f"line {i}, column {header[j]!r}: expected a number, found {cell.strip()!r}") from None
            if not math.isfinite(v):
                raise fw.error(f"line {i}, column {header[j]!r}: expected a finite number, found {cell.strip()!r}")
            data[i - 2, j] = v
    col = {c: data[:, j] for j, c in enumerate(header)}
    t = col["t"]
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0)) + 3
        raise fw.error(f"line {k}: t must increase strictly")
    X = np.column_stack([col[s] for s in states])
    has_u = any(u in col for u in inputs)
    U = np.column_stack([col.get(u, np.zeros_like(t)) for u in inputs]) if has_u and inputs else None
    if sample_time is not None and len(t) > 1:
        grid = t[0] + sample_time * np.arange(int(math.floor((t[-1] - t[0]) / sample_time + 1e-9)) + 1)
        on_grid = len(grid) == len(t) and np.allclose(grid, t, rtol=0, atol=1e-9 * max(1.0, abs(t[-1])))
        if not on_grid:
            X = np.column_stack([np.interp(grid, t, X[:, i]) for i in range(X.shape[1])])
            if U is not None:
                U = np.column_stack([np.interp(grid, t, U[:, i]) for i in range(U.shape[1])])
            t = grid
    return Reference(times=t, states=X, inputs=U, source=name)
