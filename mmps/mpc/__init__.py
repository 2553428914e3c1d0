"""MPC over the horizon: controllers (hybrid MILP / MIQCP, NL-1, NL-5), the closed loop, metrics."""

from mmps.mpc.controller import Controller, Plan, PlanController, shift
from mmps.mpc.loop import closed_loop
from mmps.mpc.metrics import state_scaling, summarize, tracking_error
from mmps.mpc.plant import FunctionPlant, HybridPlant, Plant, SystemPlant, violated
from mmps.mpc.result import STATUSES, USABLE, LoopResult, StepRecord, StepResult

__all__ = [
    "Controller", "Plan", "PlanController", "shift", "closed_loop", "state_scaling", "summarize",
    "tracking_error", "FunctionPlant", "HybridPlant", "Plant", "SystemPlant", "violated", "STATUSES", "USABLE",
    "LoopResult", "StepRecord", "StepResult",
]
