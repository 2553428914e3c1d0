"""Specs: the YAML format of ``docs/spec.md``, loaded into a :class:`Problem`.

``load(path)`` / ``loads(text, file=...)`` read and check a spec; ``dump_hybrid_model`` and
``dump_hybrid_constraint`` write fitted hybrid objects in the mode-matrix form ``load`` reads back.
"""

from mmps.spec.hybrid import dump_hybrid_constraint, dump_hybrid_model
from mmps.spec.load import evaluate_parameters, load, loads
from mmps.spec.problem import (
    ControllerSpec,
    EllipsoidConstraint,
    HybridConstraint,
    HybridModel,
    MmpsConstraint,
    ModelFamily,
    MpcSettings,
    NonlinearConstraint,
    NonlinearModel,
    Problem,
    Reference,
    Variable,
)

__all__ = [
    "load", "loads", "evaluate_parameters", "dump_hybrid_model", "dump_hybrid_constraint", "Problem",
    "Variable", "NonlinearModel", "NonlinearConstraint", "HybridModel", "ModelFamily", "MmpsConstraint",
    "EllipsoidConstraint", "HybridConstraint", "ControllerSpec", "Reference", "MpcSettings",
]
