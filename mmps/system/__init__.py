"""The nonlinear system a spec declares: compiled model (CasADi and numpy), plant simulator."""

from mmps.system.model import System, rk4
from mmps.system.simulate import FrictionSchedule, Trajectory, simulate

__all__ = ["System", "rk4", "FrictionSchedule", "Trajectory", "simulate"]
