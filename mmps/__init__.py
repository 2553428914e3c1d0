"""mmps: hybrid model predictive control with max-min-plus-scaling (MMPS) models.

Pipeline: ``spec`` (YAML) -> ``expr`` (MMPS / ellipsoid DSL) -> ``encode`` (MILP, MIQCP, NLP) ->
``solvers`` (HiGHS, SCIP, IPOPT) -> ``mpc`` (controllers, closed loop) -> ``bench`` (the paper's
comparison).
"""

from mmps.errors import EncodeError, ExprError, MmpsError, SolverError, SpecError

__version__ = "0.1.0"
__all__ = ["MmpsError", "ExprError", "SpecError", "EncodeError", "SolverError", "__version__"]
