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

from mmps.spec.check import MAX_MAGNITUDE, Where
from mmps.spec.problem import Reference
from mmps.spec.safeyaml import read_text

#: most data rows of a reference CSV, and most points of its resampled control grid (checked before allocating)
MAX_ROWS = 100_000


def _rows(text: str, fw: Where) -> list[list[str]]:
    """The non-blank rows; a malformed file is refused without quoting it."""
    reader = csv.reader(io.StringIO(text))
    try:
        rows = list(reader)
    except csv.Error:
        raise fw.error(f"line {reader.line_num}: not readable as CSV (a field longer than {csv.field_size_limit()} "
                       "characters, a NUL byte or a stray quote)") from None
    return [r for r in rows if r and any(c.strip() for c in r)]


def _grid_points(t0: float, t1: float, sample_time: float, fw: Where) -> int:
    """Points of the control grid ``t0 + k * sample_time`` up to ``t1``, refused above :data:`MAX_ROWS`."""
    span = (t1 - t0) / sample_time
    if not math.isfinite(span) or span + 1 > MAX_ROWS:
        raise fw.error(f"the time column spans {t1 - t0:.6g} s: {span:.3g} steps of the sample time {sample_time:g} s "
                       f"(limit {MAX_ROWS} points)")
    return int(math.floor(span + 1e-9)) + 1


def read_csv_reference(path: Path, states: list[str], inputs: list[str], sample_time: float | None,
                       where: Where) -> Reference:
    """Read a reference CSV (module docstring); error messages name lines and columns, never the file's text."""
    name = str(path)
    text = read_text(path, name)
    fw = Where(name, quiet=True)
    if text.count("\n") > MAX_ROWS + 1:  # before parsing: a 5 MB file can hold millions of short rows
        raise fw.error(f"more than {MAX_ROWS} rows (limit {MAX_ROWS})")
    rows = _rows(text, fw)
    if not rows:
        raise where.error(f"the reference file {name} is empty")
    header = [c.strip() for c in rows[0]]
    known = ["t"] + states + inputs
    for j, c in enumerate(header, start=1):
        if c not in known:
            raise fw.error(f"line 1: header column {j} is not t, a state or an input (expected names: "
                           f"{', '.join(known)})")
    if len(set(header)) != len(header):
        raise fw.error("line 1: duplicate column names in the header")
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
                raise fw.error(f"line {i}, column {header[j]!r}: expected a number") from None
            if not math.isfinite(v) or abs(v) > MAX_MAGNITUDE:
                raise fw.error(f"line {i}, column {header[j]!r}: expected a finite number of magnitude at most "
                               f"{MAX_MAGNITUDE:g}")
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
        grid = t[0] + sample_time * np.arange(_grid_points(t[0], t[-1], sample_time, fw))
        on_grid = len(grid) == len(t) and np.allclose(grid, t, rtol=0, atol=1e-9 * max(1.0, abs(t[-1])))
        if not on_grid:
            X = np.column_stack([np.interp(grid, t, X[:, i]) for i in range(X.shape[1])])
            if U is not None:
                U = np.column_stack([np.interp(grid, t, U[:, i]) for i in range(U.shape[1])])
            t = grid
    return Reference(times=t, states=X, inputs=U, source=name)
