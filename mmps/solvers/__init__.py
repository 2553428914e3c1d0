"""Thin back ends: HiGHS and SCIP for MILP/MIQCP models, IPOPT (CasADi) for NLPs; export to MPS/LP
(:mod:`~mmps.solvers.export`) and to Pyomo (:mod:`~mmps.solvers.pyomo_export`).

``solve(model, solver, options)`` checks the back end's capabilities before solving; every back end
returns a :class:`Solution` with one status vocabulary (:data:`STATUSES`).
"""

from __future__ import annotations

from mmps.encode.model import LinearModel
from mmps.errors import SolverError
from mmps.solvers.base import HAS_SOLUTION, STATUSES, Capabilities, Solution, SolveOptions, check_capabilities
from mmps.solvers.pyomo_export import to_pyomo

#: back ends for solver-neutral (linear / quadratic-row) models (gurobi only where gurobipy is licensed); modebb,
#: the mode branch and bound, takes MILPs of one-hot mode binaries only
MIP_SOLVERS = ("highs", "scip", "gurobi")
SOLVERS = ("highs", "scip", "gurobi", "ipopt", "modebb")


def backend(name: str):
    """The back-end module ``mmps.solvers.<name>``: each has ``CAPABILITIES`` and
    ``solve(model, options, start) -> Solution`` (IPOPT: on an NLP)."""
    if name == "highs":
        from mmps.solvers import highs as mod
    elif name == "scip":
        from mmps.solvers import scip as mod
    elif name == "gurobi":
        from mmps.solvers import gurobi as mod
    elif name == "ipopt":
        from mmps.solvers import ipopt as mod
    elif name == "modebb":
        from mmps.solvers import modebb as mod
    else:
        raise SolverError(f"unknown solver {name!r}; expected one of {list(SOLVERS)}")
    return mod


def default_solver(target: str, encoding: str = "onehot") -> str:
    """The back end of a problem whose controller and spec name none: for a MILP of one-hot mode binaries the mode
    branch and bound ``modebb`` (the same optima as HiGHS at a fraction of its time on MMPS-MPC, docs/modebb.md),
    for the logarithmic encoding HiGHS; SCIP for MIQCP, IPOPT for NLP."""
    if target == "milp":
        return "modebb" if encoding == "onehot" else "highs"
    return {"miqcp": "scip", "nlp": "ipopt"}[target]


def solve(model: LinearModel, solver: str = "highs", options: SolveOptions | None = None,
          start: tuple | None = None) -> Solution:
    """Solve a :class:`LinearModel` with the named back end (capabilities checked first)."""
    mod = backend(solver)
    check_capabilities(solver, mod.CAPABILITIES, integer=model.num_integers > 0, quadratic=model.is_quadratic,
                       nonlinear=False, target=model.name)
    return mod.solve(model, options, start)


__all__ = ["HAS_SOLUTION", "STATUSES", "Capabilities", "Solution", "SolveOptions", "check_capabilities",
           "backend", "default_solver", "solve", "to_pyomo", "MIP_SOLVERS", "SOLVERS"]
