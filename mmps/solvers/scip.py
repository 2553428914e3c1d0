"""SCIP back end (``pyscipopt``) for MILP and MIQCP models (convex quadratic rows).

SCIP solves on one thread (``threads`` is accepted and ignored: SCIP's concurrent mode is not used);
``time_limit`` is ``limits/time``, ``mip_gap`` is ``limits/gap``. A gap-limit stop is ``optimal``
(within the requested gap), as HiGHS reports it. The integrality policy of
:func:`mmps.solvers.base.integrality_policy` sets ``numerics/feastol`` (docs/controller.md);
``SolveOptions.scip_options`` sets any parameter, winning over that.
"""

from __future__ import annotations

import time

import numpy as np

from mmps.encode.model import INF, LinearModel
from mmps.errors import SolverError
from mmps.solvers.base import Capabilities, Solution, SolveOptions, check_capabilities, integrality_policy

NAME = "scip"
CAPABILITIES = Capabilities(integer=True, quadratic_rows=True, nonlinear=False)


def file_name(name: str) -> str:
    """A name the LP file format accepts: ``[ ]`` open quadratic sections and ``+ -`` are operators
    there, so ``t0.f[x].max+[2].d`` is written ``t0.f(x).maxp(2).d``."""
    return name.translate(_FILE_CHARS)


_FILE_CHARS = str.maketrans({"[": "(", "]": ")", "+": "p", "-": "m"})


def to_scip(model: LinearModel, options: SolveOptions | None = None, names=str):
    """A ``pyscipopt.Model`` of ``model`` and its variables in column order (``names`` maps names)."""
    import pyscipopt as ps
    from pyscipopt.scip import Expr, Term  # Expr from a term dict: operator chains rebuild the sum at every +

    opts = options or SolveOptions()
    s = ps.Model(model.name)
    if not opts.verbose:
        s.hideOutput()
    if opts.time_limit is not None:
        s.setParam("limits/time", float(opts.time_limit))
    if opts.mip_gap is not None:
        s.setParam("limits/gap", float(opts.mip_gap))
    tol = integrality_policy(model, opts.scip_options, "numerics/feastol")
    if tol is not None:
        s.setParam("numerics/feastol", float(tol))
    for key, value in (opts.scip_options or {}).items():
        try:
            s.setParam(key, value)
        except Exception as exc:  # pyscipopt raises KeyError / ValueError / its own errors
            raise SolverError(f"SCIP refused parameter {key}={value!r}: {exc}") from None
    big = s.infinity()

    def fin(v: float) -> float | None:
        return None if abs(v) == INF else v

    xs = [s.addVar(name=names(n), vtype="I" if i else "C", lb=fin(lo), ub=fin(hi), obj=c)
          for n, lo, hi, i, c in zip(model.col_names, model.lb, model.ub, model.is_int, model.cost, strict=True)]
    A = model.matrix()
    for r in range(model.num_rows):
        lo, hi = model.row_lo[r], model.row_hi[r]
        sl = slice(A.indptr[r], A.indptr[r + 1])
        expr = Expr({Term(xs[j]): float(a) for j, a in zip(A.indices[sl], A.data[sl], strict=True)})
        cons = expr <= (hi if hi != INF else big)
        s.addCons(lo <= cons if lo != -INF else cons, name=names(model.row_names[r]))
    for q in model.quad_rows:
        terms: dict = {}
        for i, j, c in zip(q.q_row, q.q_col, q.q_val, strict=True):
            key = Term(xs[i], xs[j])  # Term sorts its variables: (i, j) and (j, i) are one key
            terms[key] = terms.get(key, 0.0) + float(c)
        for j, c in zip(q.lin_idx, q.lin_val, strict=True):
            key = Term(xs[j])
            terms[key] = terms.get(key, 0.0) + float(c)
        s.addCons(Expr(terms) <= q.rhs, name=names(q.name))
    if model.offset:
        s.addObjoffset(model.offset)
    return s, xs


def solve(model: LinearModel, options: SolveOptions | None = None, start: tuple | None = None) -> Solution:
    """Solve on a new SCIP model. ``start``: ``(index, values)``, a (partial) MIP start."""
    check_capabilities(NAME, CAPABILITIES, integer=model.num_integers > 0, quadratic=model.is_quadratic,
                       nonlinear=False, target=model.name)
    s, xs = to_scip(model, options)
    if start is not None:
        sol = s.createPartialSol()
        for j, v in zip(*start, strict=True):
            s.setSolVal(sol, xs[int(j)], float(v))
        s.addSol(sol)
    t0 = time.perf_counter()
    s.optimize()
    elapsed = time.perf_counter() - t0
    st = s.getStatus()
    has = s.getNSols() > 0
    if st in ("optimal", "gaplimit"):
        status = "optimal"
    elif st == "infeasible":
        status = "infeasible"
    elif st in ("timelimit", "nodelimit", "totalnodelimit", "stallnodelimit", "memlimit", "sollimit",
                "bestsollimit", "userinterrupt", "restartlimit"):
        status = "time_limit_feasible" if has else "time_limit_infeasible"
    else:
        status = "error"
    x = None
    if has and status != "error" and status != "infeasible":
        best = s.getBestSol()
        x = np.array([s.getSolVal(best, v) for v in xs], float)
    return Solution(status=status, x=x, objective=float(s.getObjVal()) if x is not None else float("nan"),
                    gap=float(s.getGap()) if x is not None else float("inf"), time=elapsed,
                    nodes=int(s.getNNodes()), solver=NAME, message=st)


def write(model: LinearModel, path: str) -> None:
    """Write ``model`` (quadratic rows included) as ``.mps`` or ``.lp`` through SCIP; brackets in
    names become parentheses (:func:`file_name`)."""
    s, _ = to_scip(model, names=file_name)
    s.writeProblem(str(path), trans=False, verbose=False)
