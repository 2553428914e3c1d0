"""mmps.spec.terms: MPC terms given as ``input=value`` text for one run replace the spec's values of the inputs they
name and keep the others; a problem without an mpc section refuses them by name."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from mmps.errors import MmpsError
from mmps.spec import load
from mmps.spec.terms import with_mpc_terms

VEHICLE = Path(__file__).resolve().parents[1] / "specs" / "vehicle.yaml"


@pytest.fixture(scope="module")
def vehicle():
    return load(VEHICLE)


def test_terms_replace_the_named_inputs_and_keep_the_rest(vehicle):
    base = replace(vehicle, mpc=replace(vehicle.mpc, actuator_lags={"Fxf": 0.1}, du_max=np.array([100.0, np.inf, 1.0])))
    got = with_mpc_terms(base, rate_bounds="delta=0.05", actuator_lags="delta=0.05,Fxr=0.08").mpc
    np.testing.assert_array_equal(got.du_max, [100.0, np.inf, 0.05])
    assert got.actuator_lags == {"Fxf": 0.1, "delta": 0.05, "Fxr": 0.08}
    assert base.mpc.actuator_lags == {"Fxf": 0.1}  # the problem given is left as it was


def test_a_problem_without_mpc_refuses_the_terms(vehicle):
    bare = replace(vehicle, mpc=None)
    assert with_mpc_terms(bare) is bare
    with pytest.raises(MmpsError, match="no mpc section"):
        with_mpc_terms(bare, rate_weights="delta=0.1")
