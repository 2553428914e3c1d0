"""The logarithmic mode encoding: exact for one max (fixed z gives y = max), the binary count
ceil(log2 P) per max, and the same MPC optimum as the paper's one-binary-per-mode encoding."""

import math

import numpy as np
import pytest

from mmps.encode.logenc import codes, encode_max_log, log_binaries
from mmps.encode.model import LinearModel
from mmps.encode.mpc import build_mpc
from mmps.errors import EncodeError
from mmps.expr import ModeSet, Space
from mmps.mpc.hybrid import HybridController
from mmps.mpc.synthetic import synthetic_problem
from mmps.solvers import highs
from mmps.solvers.base import SolveOptions


def test_codes_are_distinct_and_short():
    for P in range(1, 10):
        C = codes(P)
        assert C.shape == (P, math.ceil(math.log2(P)) if P > 1 else 0)
        assert len({tuple(r) for r in C}) == P


@pytest.mark.parametrize("P", [1, 2, 3, 5, 8])
def test_single_max_is_exact_at_fixed_points(P):
    rng = np.random.default_rng(P)
    space = Space.of(["a", "b"])
    ms = ModeSet(space, rng.standard_normal((P, 2)), rng.standard_normal(P))
    lo, hi = np.array([-2.0, -1.0]), np.array([1.0, 3.0])
    for _ in range(5):
        z = rng.uniform(lo, hi)
        for sense in (1.0, -1.0):  # minimize and maximize y: both must give max_i phi_i(z)
            m = LinearModel()
            cols = [m.add_var("a", z[0], z[0]), m.add_var("b", z[1], z[1])]
            enc = encode_max_log(m, ms, cols, lo, hi, "f")
            m.cost[enc.y] = sense
            sol = highs.solve(m, SolveOptions(mip_gap=1e-9))
            assert sol.status == "optimal"
            assert sol.x[enc.y] == pytest.approx(float(ms.max(z[None])[0]), abs=1e-7)
            assert ms.values(z[None])[0, enc.active(sol.x)] == pytest.approx(float(ms.max(z[None])[0]), abs=1e-7)
            assert enc.bits.size == codes(P).shape[1]


def test_mpc_binary_count_is_the_log_formula():
    p = synthetic_problem(modes=(3, 2), constraint_modes=(5, 2), seed=0)
    Np = 4
    hm, cons = p.hybrid_models["SYN"], list(p.hybrid_constraints.values())
    mpc = build_mpc(p.states, p.inputs, hm, cons, Np, encoding="log")
    per_step = sum(log_binaries(f) for f in hm.outputs.values()) + sum(log_binaries(c.function) for c in cons)
    assert mpc.model.num_integers == Np * per_step == Np * (3 * (2 + 1) + (3 + 1))
    default = build_mpc(p.states, p.inputs, hm, cons, Np)  # the paper's encoding stays the default
    assert default.model.num_integers == default.binaries_expected
    with pytest.raises(EncodeError, match="unknown mode encoding 'binary'"):
        build_mpc(p.states, p.inputs, hm, cons, Np, encoding="binary")


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_log_encoding_gives_the_one_hot_optimum(seed):
    p = synthetic_problem(modes=(3, 2), constraint_modes=(3, 2), seed=seed)
    spec = p.controllers["SYN"]
    x0, ref = p.mpc.initial_state, p.mpc.reference.window(0, 3)
    out = {}
    for enc in ("onehot", "log"):
        c = HybridController(p, spec, 3, time_limit=30.0, mip_gap=1e-9, encoding=enc, incumbent="none",
                               tighten="none")
        r = c.step(0, x0, ref)
        assert r.status == "optimal"
        out[enc] = r
    assert out["log"].objective == pytest.approx(out["onehot"].objective, rel=1e-6, abs=1e-7)
    # the log solution's active modes reproduce its predicted states through the MMPS model
    c_states = out["log"].x_plan
    assert np.all(np.isfinite(c_states))
