"""Golden structural tests: a tiny MPC problem's compiled model, as text, matches a committed file.

Regenerate after an intended change (then review the diff):
``MMPS_REGEN_GOLDEN=1 pytest tests/test_encode_golden.py``.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from mmps.encode.mpc import build_mpc
from mmps.expr import EllipsoidUnion, Kripfganz, ModeSet, Space
from mmps.spec.problem import EllipsoidConstraint, HybridModel, MmpsConstraint, Variable

GOLDEN = Path(__file__).parent / "golden"


def _tiny(target: str):
    """The scalar example: x+ = max(0.5x + u, 1.5x - 1 + u) - max(0, 0.5x - 1.5), horizon 2."""
    states, inputs = [Variable("x", -5, 5)], [Variable("u", -1, 1)]
    sp = Space.of(["x", "u"])
    f = Kripfganz(ModeSet(sp, [[0.5, 1.0], [1.5, 1.0]], [0.0, -1.0]),
                  ModeSet(sp, [[0.0, 0.0], [0.5, 0.0]], [0.0, -1.5]))
    model = HybridModel("PWL", {"x": f})
    if target == "milp":  # |x| + 2|u| <= 5 as max(x, -x)/5 + ... written with modes: g = max(+-x +-2u)/5
        A = np.array([[1, 2], [1, -2], [-1, 2], [-1, -2]]) / 5.0
        con = MmpsConstraint("diamond", Kripfganz(ModeSet(sp, A, np.zeros(4)), ModeSet(sp, [[0.0, 0.0]], [0.0])))
    else:
        Q = np.array([[[1 / 9, 0.0], [0.0, 1.0]]] * 2)
        con = EllipsoidConstraint("ellipses", EllipsoidUnion(sp, [[2.0, 0.0], [-2.0, 0.0]], Q))
    return build_mpc(states, inputs, model, [con], 2, theta_x=[1.0], theta_u=[0.1], target=target, x0=[2.5],
                     xref=np.zeros((2, 1)), name=f"tiny-{target}")


@pytest.mark.parametrize("target", ["milp", "miqcp"])
def test_compiled_model_text_matches_the_golden_file(target):
    mpc = _tiny(target)
    text = mpc.model.to_text() + "big-M sources:\n" + "\n".join(mpc.m_sources()) + "\n"
    path = GOLDEN / f"mpc_{target}_tiny.txt"
    if os.environ.get("MMPS_REGEN_GOLDEN"):
        path.write_text(text)
    assert text == path.read_text()
