"""Peer path (b): the hybrid MPC MILP written in Pyomo GDP, big-M-transformed by Pyomo, solved by HiGHS.

Rebuilt from the hybrid model at every control step, as a Pyomo user would write it::

    x(0) = x0;  -e <= x(k) - x_ref(k) <= e;  -e_u <= u(k) <= e_u;  min sum Theta_x e_x + Theta_u e_u
    y >= phi_i(z(k))  for all i;   Disjunction_i [ y <= phi_i(z(k)) ]          (each max)
    x_s(k+1) = y+ - y-;   lo <= g+ - g- <= hi                                  (dynamics, MMPS constraints)

with ``y`` bounded by ``[max_i lb(phi_i), max_i ub(phi_i)]`` over the declared box, so the M that
``gdp.bigm`` derives by interval arithmetic, ``ub(y - phi_i)``, is the paper's (and mmps's default).
Solved through Pyomo's APPSI HiGHS interface (``highspy``). Ellipsoid constraints are not supported.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from mmps.errors import SolverError
from mmps.spec.problem import MmpsConstraint


@dataclass
class PeerSolution:
    """A peer's answer: status (mmps vocabulary), objective, ``U (Np, nu)``, ``X (Np+1, nx)``, times (s)."""

    status: str
    objective: float
    U: np.ndarray | None
    X: np.ndarray | None
    build_time: float
    solve_time: float
    gap: float = float("nan")

    @property
    def has_solution(self) -> bool:
        return self.U is not None


def build(states, inputs, model, constraints, horizon: int, x0, xref, theta_x, theta_u):
    """The Pyomo ``ConcreteModel`` (before the big-M transformation)."""
    import pyomo.environ as pe
    from pyomo.gdp import Disjunction

    nx, nu, Np = len(states), len(inputs), int(horizon)
    names = [v.name for v in states + inputs]
    lo = np.array([v.lo for v in states + inputs], float)
    hi = np.array([v.hi for v in states + inputs], float)
    x0 = np.asarray(x0, float)
    m = pe.ConcreteModel()
    m.K, m.S, m.I = pe.RangeSet(0, Np), pe.RangeSet(0, nx - 1), pe.RangeSet(0, nu - 1)
    m.K1 = pe.RangeSet(0, Np - 1)
    m.x = pe.Var(m.K, m.S, bounds=lambda _, k, s: (float(lo[s]), float(hi[s])))
    m.u = pe.Var(m.K1, m.I, bounds=lambda _, k, i: (float(lo[nx + i]), float(hi[nx + i])))
    m.ex = pe.Var(m.K1, m.S, domain=pe.NonNegativeReals)
    m.eu = pe.Var(m.K1, m.I, domain=pe.NonNegativeReals)
    for s in range(nx):
        m.x[0, s].fix(float(x0[s]))
    m.c = pe.ConstraintList()
    for k in range(Np):
        for s in range(nx):
            m.c.add(m.x[k + 1, s] - float(xref[k, s]) <= m.ex[k, s])
            m.c.add(float(xref[k, s]) - m.x[k + 1, s] <= m.ex[k, s])
        for i in range(nu):
            m.c.add(m.u[k, i] <= m.eu[k, i])
            m.c.add(-m.u[k, i] <= m.eu[k, i])
    m.obj = pe.Objective(expr=sum(float(theta_x[s]) * m.ex[k, s] for k in range(Np) for s in range(nx))
                         + sum(float(theta_u[i]) * m.eu[k, i] for k in range(Np) for i in range(nu)))
    m.blocks = pe.Block(pe.Any)
    count = 0

    def zvar(k, j):
        return m.x[k, j] if j < nx else m.u[k, j - nx]

    def max_of(blk, ms, idx, k, tag):
        """``y = max_i phi_i(z(k))`` in GDP form; returns the block's ``y``."""
        sub_lo, sub_hi = lo[idx], hi[idx]
        lb, ub = ms.mode_bounds(sub_lo, sub_hi)
        y = pe.Var(bounds=(float(lb.max()), float(ub.max())))
        blk.add_component(f"y_{tag}", y)

        def phi(i):
            return sum(float(a) * zvar(k, int(j)) for a, j in zip(ms.A[i], idx, strict=True) if a != 0) + float(ms.b[i])

        lows = pe.ConstraintList()
        blk.add_component(f"lo_{tag}", lows)
        for i in range(ms.count):
            lows.add(y >= phi(i))
        blk.add_component(f"modes_{tag}", Disjunction(expr=[[y <= phi(i)] for i in range(ms.count)]))
        return y

    for k in range(Np):
        for s, v in enumerate(states):
            f = model.outputs[v.name]
            idx = np.array([names.index(n) for n in f.space.names])
            blk = m.blocks[count]
            count += 1
            yp = max_of(blk, f.plus, idx, k, "p")
            ym = max_of(blk, f.minus, idx, k, "m")
            blk.dyn = pe.Constraint(expr=m.x[k + 1, s] == yp - ym)
        for c in constraints:
            if not isinstance(c, MmpsConstraint):
                raise SolverError(f"the Pyomo GDP peer supports MMPS constraints only, got {c.name!r}")
            f = c.function
            idx = np.array([names.index(n) for n in f.space.names])
            blk = m.blocks[count]
            count += 1
            yp = max_of(blk, f.plus, idx, k, "p")
            ym = max_of(blk, f.minus, idx, k, "m")
            blk.rng = pe.Constraint(expr=pe.inequality(float(c.lo), yp - ym, float(c.hi)))
    return m


def solve(states, inputs, model, constraints, horizon: int, x0, xref, theta_x, theta_u, *,
          time_limit: float | None = None, mip_gap: float | None = None, threads: int = 1) -> PeerSolution:
    """Build, transform (``gdp.bigm``) and solve; ``solve_time`` is HiGHS's own run time, ``build_time``
    everything else (build, transformation, loading into HiGHS, reading the solution)."""
    import pyomo.environ as pe
    from pyomo.contrib.appsi.base import TerminationCondition as Term
    from pyomo.contrib.appsi.solvers import Highs

    from mmps.solvers.quiet import silence_stdout

    t0 = time.perf_counter()
    m = build(states, inputs, model, constraints, horizon, x0, xref, theta_x, theta_u)
    pe.TransformationFactory("gdp.bigm").apply_to(m)
    t1 = time.perf_counter()
    opt = Highs()
    opt.highs_options = {"threads": int(threads)}
    if time_limit is not None:
        opt.config.time_limit = float(time_limit)
    if mip_gap is not None:
        opt.config.mip_gap = float(mip_gap)
    opt.config.load_solution = False
    with silence_stdout():
        res = opt.solve(m)
    t2 = time.perf_counter()
    run = _highs_run_time(opt)
    solver_time = run if run is not None else t2 - t1
    build_time = (t1 - t0) + (t2 - t1 - solver_time)  # Pyomo's own work: build, transform, load into HiGHS
    tc = res.termination_condition
    has = res.best_feasible_objective is not None
    if tc == Term.optimal:
        status = "optimal"
    elif tc == Term.infeasible:
        status = "infeasible"
    elif tc == Term.maxTimeLimit:
        status = "time_limit_feasible" if has else "time_limit_infeasible"
    else:
        status = "error"
    if status not in ("optimal", "time_limit_feasible"):
        return PeerSolution(status, float("nan"), None, None, build_time, solver_time)
    res.solution_loader.load_vars()
    nx, nu = len(states), len(inputs)
    X = np.array([[pe.value(m.x[k, s]) for s in range(nx)] for k in range(horizon + 1)], float)
    U = np.array([[pe.value(m.u[k, i]) for i in range(nu)] for k in range(horizon)], float)
    bound = res.best_objective_bound
    obj = float(res.best_feasible_objective)
    gap = abs(obj - bound) / max(abs(obj), 1e-10) if bound is not None else float("nan")
    return PeerSolution(status, obj, U, X, build_time, solver_time, gap)


def _highs_run_time(opt) -> float | None:
    """HiGHS's own run time of the last solve (a fresh ``Highs`` per APPSI model), if reachable."""
    h = getattr(opt, "_solver_model", None)
    try:
        return float(h.getRunTime())
    except (AttributeError, TypeError):
        return None
