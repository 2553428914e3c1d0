"""Shared fixtures for the spec and expression tests."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"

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
