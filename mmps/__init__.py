"""mmps: hybrid model predictive control with max-min-plus-scaling (MMPS) models.

Pipeline: ``spec`` (YAML) -> ``expr`` (MMPS / ellipsoid DSL) -> ``encode`` (MILP, MIQCP, NLP) ->
``solvers`` (HiGHS, SCIP, IPOPT) -> ``mpc`` (controllers, closed loop) -> ``bench`` (the paper's
comparison).

The public API (:mod:`mmps.api`, :mod:`mmps.spec.build`; docs/api.md)::

    problem = mmps.load("examples/scalar.yaml")          # or mmps.ProblemBuilder(...).build()
    ctrl = mmps.Controller(problem, "exact-diamond")      # compiled once
    step = ctrl.make_step(x0)                             # step.u, step.plan, step.status, ...
    result = mmps.closed_loop(ctrl, problem.plant())
"""

from mmps.errors import EncodeError, ExprError, MmpsError, SolverError, SpecError

__version__ = "0.1.0"

#: public names loaded on first use (``import mmps.expr`` stays light)
_LAZY = {
    "load": "mmps.api", "Controller": "mmps.api", "Step": "mmps.api", "Plan": "mmps.api",
    "closed_loop": "mmps.api", "Problem": "mmps.spec.problem",
    "ProblemBuilder": "mmps.spec.build", "problem_from_dict": "mmps.spec.build", "spec": "mmps.spec",
}

__all__ = ["MmpsError", "ExprError", "SpecError", "EncodeError", "SolverError", "__version__", *_LAZY]


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        module = importlib.import_module(_LAZY[name])
        value = module if module.__name__ == f"mmps.{name}" else getattr(module, name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'mmps' has no attribute {name!r}")
