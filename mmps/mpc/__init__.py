"""MPC over the horizon: controllers (hybrid MILP / MIQCP, NL-1, NL-5), the closed loop, metrics.

``make_controller(problem, name, horizon)`` and ``make_plant(problem, mu=..., disturbance=...)`` give
a spec's controllers and plant; ``closed_loop(problem, controller, plant, reference, steps)`` runs
them and returns a :class:`LoopResult` (writers in :mod:`mmps.mpc.io`, figures in :mod:`mmps.mpc.plots`).
"""

from mmps.mpc.controller import Controller, Plan, PlanController, shift
from mmps.mpc.factory import make_controller, make_plant
from mmps.mpc.loop import closed_loop
from mmps.mpc.metrics import state_scaling, summarize, tracking_error
from mmps.mpc.plant import FamilyPlant, FunctionPlant, HybridPlant, Plant, SystemPlant, violated
from mmps.mpc.result import STATUSES, USABLE, LoopResult, StepRecord, StepResult

__all__ = [
    "Controller", "Plan", "PlanController", "shift", "make_controller", "make_plant", "closed_loop",
    "state_scaling", "summarize", "tracking_error", "FamilyPlant", "FunctionPlant", "HybridPlant", "Plant",
    "SystemPlant", "violated", "STATUSES", "USABLE", "LoopResult", "StepRecord", "StepResult",
]
