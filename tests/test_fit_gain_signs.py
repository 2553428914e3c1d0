"""The input-gain sign check (mmps.fit.model.gain_sign_errors) and its script (benchmarks/gain_signs.py)."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from mmps.expr import Kripfganz, ModeSet, Space
from mmps.fit.model import gain_sign_errors

ROOT = Path(__file__).resolve().parents[1]
SPACE = Space.of(["x", "u"])


def _affine(a: float) -> Kripfganz:
    """``x + a u`` in Kripfganz form (one mode each side)."""
    return Kripfganz(ModeSet(SPACE, np.array([[1.0, a]]), np.zeros(1)), ModeSet(SPACE, np.zeros((1, 2)), np.zeros(1)))


def _step(X, U):
    return X + 0.5 * U + 0.1 * U ** 2


@pytest.mark.parametrize("a, wrong", [(0.5, 0.0), (-0.2, 100.0), (0.0, 0.0)])
def test_an_input_gain_of_the_wrong_sign_is_counted_and_none_is_not(a, wrong):
    """The true gain ``0.5 + 0.2 u > 0`` on ``[-1, 1]``: a positive model gain is right everywhere, a negative one
    wrong everywhere, a model without the input (change 0) is not counted as wrong; points at the top of the input
    box step down, with the same sign convention."""
    Z = np.random.default_rng(0).uniform(-1, 1, (300, 2))
    Z[:20, 1] = 1.0  # the top of the box: the step goes down
    out = gain_sign_errors({"x": _affine(a)}, Z, _step, ["x"], ["u"], np.array([-1.0]), np.array([1.0]))
    assert out["x"]["u"] == pytest.approx(wrong)


def test_the_script_reports_every_member_of_a_family(capsys):
    spec = importlib.util.spec_from_file_location("gain_signs", ROOT / "benchmarks" / "gain_signs.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod.main(["--models", "UFG", "--samples", "200"]) == 0
    out = capsys.readouterr().out
    assert "| UFG1 | 5-27 |" in out and "| UFG3 | 37-50 |" in out and "r / delta" in out
    with pytest.raises(SystemExit, match="no hybrid model or family 'Q'"):
        mod.main(["--models", "Q"])
