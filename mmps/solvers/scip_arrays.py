"""SCIP on an :class:`~mmps.encode.arrays.ArrayModel` (rebuilt per solve through
:func:`mmps.solvers.scip.solve`; the rebuild is the modelling cost SCIP pays in the benchmark)."""

from __future__ import annotations

from mmps.encode.model import LinearModel
from mmps.solvers.base import Solution, SolveOptions


def to_linear_model(a) -> LinearModel:
    """A :class:`LinearModel` with the array model's current data (unnamed columns and rows)."""
    m = LinearModel(name="arrays")
    m.col_names = [f"c{j}" for j in range(a.num_cols)]
    m.col_source = [None] * a.num_cols
    m.lb, m.ub, m.cost = a.lb.tolist(), a.ub.tolist(), a.cost.tolist()
    m.is_int = a.is_int.tolist()
    m.offset = a.offset
    m.row_names = [f"r{i}" for i in range(a.num_rows)]
    m.row_source = [None] * a.num_rows
    m.row_lo, m.row_hi = a.row_lo.tolist(), a.row_hi.tolist()
    m._coef = [dict(zip(a.indices[a.indptr[i]:a.indptr[i + 1]].tolist(), a.data[a.indptr[i]:a.indptr[i + 1]].tolist(),
                        strict=True)) for i in range(a.num_rows)]
    return m


def solve_arrays(a, options: SolveOptions, start: tuple | None = None) -> Solution:
    from mmps.solvers import scip

    return scip.solve(to_linear_model(a), options, start)
