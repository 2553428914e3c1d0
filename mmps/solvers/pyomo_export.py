"""The solver-neutral model as a Pyomo ``ConcreteModel`` (for any solver Pyomo drives).

Columns become ``m.v[j]`` (bounds, ``Binary``/``Integers``/``Reals``), rows ``m.rows[i]`` as
``lo <= a'v <= hi`` (a row with both bounds infinite is left out), quadratic rows ``m.quad[q]``, the
objective ``m.obj``; the original names are kept in ``m.col_names`` / ``m.row_names`` (Pyomo
component names cannot hold ``[`` ``]`` freely).
"""

from __future__ import annotations

from mmps.encode.model import INF, LinearModel


def to_pyomo(model: LinearModel):
    """A Pyomo ``ConcreteModel`` equal to ``model``."""
    import pyomo.environ as pyo

    m = pyo.ConcreteModel(name=model.name)
    n = model.num_cols

    def domain(_, j):
        if not model.is_int[j]:
            return pyo.Reals
        return pyo.Binary if (model.lb[j], model.ub[j]) == (0.0, 1.0) else pyo.Integers

    def bounds(_, j):
        lo, hi = model.lb[j], model.ub[j]
        return (None if lo == -INF else lo, None if hi == INF else hi)

    m.v = pyo.Var(range(n), domain=domain, bounds=bounds)
    A = model.matrix()

    def row(_, i):
        sl = slice(A.indptr[i], A.indptr[i + 1])
        expr = sum(float(a) * m.v[int(j)] for j, a in zip(A.indices[sl], A.data[sl], strict=True))
        lo, hi = model.row_lo[i], model.row_hi[i]
        if lo == -INF and hi == INF:  # a row relaxed away (e.g. an implied constraint side): no constraint
            return pyo.Constraint.Skip
        return (None if lo == -INF else lo, expr, None if hi == INF else hi)

    m.rows = pyo.Constraint(range(model.num_rows), rule=row)

    def quad(_, k):
        q = model.quad_rows[k]
        expr = sum(float(c) * m.v[int(i)] * m.v[int(j)] for i, j, c in zip(q.q_row, q.q_col, q.q_val, strict=True))
        expr += sum(float(c) * m.v[int(j)] for j, c in zip(q.lin_idx, q.lin_val, strict=True))
        return expr <= q.rhs

    m.quad = pyo.Constraint(range(len(model.quad_rows)), rule=quad)
    m.obj = pyo.Objective(expr=sum(c * m.v[j] for j, c in enumerate(model.cost) if c != 0) + model.offset)
    m.col_names = list(model.col_names)
    m.row_names = list(model.row_names)
    return m
