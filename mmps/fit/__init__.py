"""Hybridization: sampling grids R, S, T; MMPS regression; constraint approximations RMP, BMP, REL, BEL.

``MmpsRegressor`` fits ``max(plus) - max(minus)`` (sklearn-style); :mod:`mmps.fit.pipeline` applies it
to a spec's nonlinear problem (``mmps fit``). See ``docs/hybridization.md`` for the choices and numbers.
"""

from mmps.fit.constraints import RegionData, accepts, fit_ellipsoid_constraint, fit_mmps_constraint, rates
from mmps.fit.grids import Samples, grid_r, grid_s, grid_t
from mmps.fit.model import ModelErrors, add_identity, fit_model, model_errors
from mmps.fit.regress import MmpsRegressor

__all__ = [
    "MmpsRegressor", "Samples", "grid_r", "grid_s", "grid_t", "fit_model", "add_identity", "model_errors",
    "ModelErrors", "RegionData", "accepts", "rates", "fit_mmps_constraint", "fit_ellipsoid_constraint",
]
