"""benchmarks/anchor_loops.py: the training draw may not be a validation draw, and the rows are every
controller's closed-loop ``(x_k, u_k)`` in order (the anchors grid C samples around)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SPEC = str(ROOT / "specs" / "vehicle.yaml")


def _module():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    spec = importlib.util.spec_from_file_location("anchor_loops", ROOT / "benchmarks" / "anchor_loops.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


al = _module()


@pytest.mark.parametrize("seed", [0, 1])
def test_a_validation_draw_is_refused_as_training_loops(seed, tmp_path):
    with pytest.raises(SystemExit, match=f"--seed {seed} draws validation maneuvers"):
        al.main(["--controller", "T-BMP", "--seed", str(seed), "--out", str(tmp_path / "a.csv")])
    assert not (tmp_path / "a.csv").exists()


def test_rows_are_each_controllers_loops_in_order():
    one, lines_one = al.loop_rows(SPEC, ["T-BMP"], 1, 11, steps=2, horizon=3)
    two, lines_two = al.loop_rows(SPEC, ["T-BMP", "T-BMP+offset"], 1, 11, steps=2, horizon=3)
    loops = 5 + 2  # every maneuver at nominal friction, maneuvers 3 and 5 at mu 0.7
    assert one.shape == (2 * loops, 6) and two.shape == (4 * loops, 6)
    np.testing.assert_array_equal(two[: len(one)], one)  # the first controller's loops come first, unchanged
    assert len(lines_two) == 2 * loops and lines_two[loops].startswith("T-BMP+offset mu0 m1")
    assert lines_one == lines_two[:loops]
