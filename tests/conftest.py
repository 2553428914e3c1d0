"""Shared fixtures for the spec and expression tests, and the exact fixed-mode LP the solver tests hold to."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
#: the reference LPs solved to 1e-10 (HiGHS's default 1e-7 feasibility tolerance moves a vehicle
#: optimum of 0.0065 by 1.4e-9)
TIGHT = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}


def fixed_lp(a, cols, vals):
    """The LP of model ``a`` with columns ``cols`` fixed to ``vals`` on a fresh HiGHS object solved to
    :data:`TIGHT`: its optimal point, or ``None`` if it is not optimal."""
    import highspy

    from mmps.solvers.base import SolveOptions
    from mmps.solvers.highs import lp_of, new_highs

    h = new_highs(SolveOptions(threads=1, highs_options=TIGHT))
    lp = lp_of(a, integer=False)
    lb, ub = np.array(a.lb, float), np.array(a.ub, float)
    lb[cols] = ub[cols] = vals
    lp.col_lower_, lp.col_upper_ = lb, ub
    h.passModel(lp)
    h.run()
    if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
        return None
    return np.array(h.getSolution().col_value)

#: a minimal valid spec; tests extend or break it
MINIMAL = """\
mmps: 1
name: tiny
states:
  x: {bounds: [-2, 2]}
inputs:
  u: {bounds: [-1, 1]}
"""


@pytest.fixture
def write(tmp_path):
    """``write(name, text) -> Path`` in a fresh temporary folder."""

    def _write(name: str, text: str) -> Path:
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        return path

    return _write


def output_range(model, col: int) -> list[float]:
    """``[min, max]`` of column ``col`` over the feasible set of ``model`` (two HiGHS solves): the oracle
    that an encoding with its inputs fixed leaves exactly one feasible output value."""
    from mmps.solvers import highs

    out = []
    for sign in (1.0, -1.0):
        model.cost = [0.0] * model.num_cols
        model.cost[col] = sign
        sol = highs.solve(model)
        assert sol.status == "optimal"
        out.append(sol.x[col])
    return out


@pytest.fixture(autouse=True, scope="session")
def _jit_cache(tmp_path_factory):
    """Compiled NLP code goes to a temporary cache; automatic jit is off (one test turns it on), so the
    suite does not spend minutes compiling every NLP it builds."""
    mp = pytest.MonkeyPatch()
    mp.setenv("MMPS_CACHE_DIR", str(tmp_path_factory.mktemp("mmps-cache")))
    mp.setenv("MMPS_JIT", "0")
    yield
    mp.undo()
