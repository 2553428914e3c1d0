"""The scaling report: M and coefficient ranges, warnings past the thresholds."""

from __future__ import annotations

import numpy as np
import pytest

from mmps.encode.model import LinearModel
from mmps.encode.mpc import build_mpc
from mmps.encode.scaling import BIG_M_WARN, COEF_RATIO_WARN, scaling_report
from mmps.errors import EncodeError
from mmps.expr import Kripfganz, ModeSet, Space
from mmps.spec.problem import HybridModel, Variable


def _mpc(scale: float):
    sp = Space.of(["x", "F"])
    f = Kripfganz(ModeSet(sp, [[0.5, 1e-4], [0.9, 2e-4]], [0.0, 0.1]), ModeSet(sp, [[0.0, 0.0]], [0.0]))
    inputs = [Variable("F", -5000 * scale, 5000 * scale)]
    return build_mpc([Variable("x", -50, 50)], inputs, HybridModel("m", {"x": f}), [], 2)


def test_report_gives_ranges_and_no_warning_for_a_well_scaled_model():
    mpc = _mpc(1.0)
    rep = scaling_report(mpc.model, mpc.big_m_values())
    assert rep["big_m"]["count"] == 2 * 3
    assert rep["big_m"]["max"] == pytest.approx(mpc.big_m_values().max())
    assert rep["coefficients"]["min"] == pytest.approx(1e-4)
    assert rep["warnings"] == []


def test_large_m_and_wide_coefficients_warn():
    mpc = _mpc(1e5)  # F up to 5e8: M ~ 1e5, coefficients 1e-4 .. 1e5
    rep = scaling_report(mpc.model, mpc.big_m_values())
    assert rep["big_m"]["max"] > BIG_M_WARN
    assert any("largest big-M" in w for w in rep["warnings"])
    m = LinearModel()
    a, b = m.add_var("a", 0, 1), m.add_var("b", 0, 1)
    m.add_row("r", {a: 1e-5, b: 1e4}, -1, 1)
    rep = scaling_report(m)
    assert rep["coefficients"]["ratio"] > COEF_RATIO_WARN
    assert any("HiGHS may return wrong answers" in w and "--solver scip" in w for w in rep["warnings"])


def test_hybrid_functions_over_unknown_variables_are_refused():
    sp = Space.of(["x", "w"])
    f = Kripfganz(ModeSet(sp, [[1.0, 1.0]], [0.0]), ModeSet(sp, [[0.0, 0.0]], [0.0]))
    with pytest.raises(EncodeError, match=r"uses variables \['w'\] that are not states or inputs"):
        build_mpc([Variable("x", -1, 1)], [Variable("u", -1, 1)], HybridModel("m", {"x": f}), [], 2)
    g = Kripfganz(ModeSet(Space.of(["x"]), [[1.0]], [0.0]), ModeSet(Space.of(["x"]), [[0.0]], [0.0]))
    with pytest.raises(EncodeError, match="one function per state"):
        build_mpc([Variable("x", -1, 1), Variable("y", -1, 1)], [Variable("u", -1, 1)],
                  HybridModel("m", {"x": g}), [], 2)
    mpc = build_mpc([Variable("x", -1, 1)], [Variable("u", -1, 1)], HybridModel("m", {"x": g}), [], 2)
    assert mpc.model.num_integers == 2 * 2  # a function over a subset of z is fine
    with pytest.raises(EncodeError, match="positive integer"):
        build_mpc([Variable("x", -1, 1)], [Variable("u", -1, 1)], HybridModel("m", {"x": g}), [], 0)
    with pytest.raises(EncodeError, match="reference window"):
        mpc.set_reference(np.zeros((3, 1)))
