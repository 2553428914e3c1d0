"""Smooth (log-sum-exp) forms of MMPS functions and hybrid constraints, for the NLP target.

``lse_T(v) = T log sum_i exp(v_i / T)``, evaluated stably as ``m + T log sum_i exp((v_i - m)/T)``
with ``m = max_i v_i`` (an identity, so the value and the gradient, the softmax weights, are those of
``lse_T``). For ``P`` values and ``T > 0``::

    max_i v_i  <=  lse_T(v)  <=  max_i v_i + T log P            (error bound, tested)

since ``exp(max/T) <= sum_i exp(v_i/T) <= P exp(max/T)``. For a Kripfganz function
``f = max(phi+) - max(phi-)`` the smooth form ``f_T = lse_T(phi+) - lse_T(phi-)`` therefore satisfies
``-T log P- <= f_T - f <= T log P+``. A single-mode max is exact (``log 1 = 0``).

Constraints: an MMPS constraint ``lo <= g <= hi`` becomes ``lo + T log R+ <= g_T <= hi - T log R-``
(so every NLP-feasible point satisfies the true constraint); an ellipsoid union ``min_e omega_e <= 0``
becomes ``-lse_T(-omega) + T log n_e <= 0`` (the smooth min is within ``T log n_e`` below the min),
also conservative.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from mmps.errors import EncodeError
from mmps.expr import Kripfganz, ModeSet, Space
from mmps.spec.problem import EllipsoidConstraint, HybridConstraint, HybridModel, MmpsConstraint


def lse(v, T: float):
    """``T log sum exp(v / T)`` of a CasADi column (or a numpy vector), computed stably."""
    import casadi as ca

    if isinstance(v, np.ndarray):
        m = v.max(axis=-1, keepdims=True)
        return (m + T * np.log(np.exp((v - m) / T).sum(axis=-1, keepdims=True)))[..., 0]
    m = ca.mmax(v)
    return m + T * ca.log(ca.sum1(ca.exp((v - m) / T)))


def lse_bound(count: int, T: float) -> float:
    """``T log P``: the largest amount ``lse_T`` exceeds the max of ``P`` values by."""
    return T * float(np.log(count))


def _modes(ms: ModeSet, z, index: np.ndarray):
    import casadi as ca

    return ca.mtimes(ca.DM(ms.A), z[index.tolist()]) + ca.DM(ms.b)


def smooth_kripfganz(f: Kripfganz, z, index: np.ndarray, T: float):
    """``lse_T(A+ z + b+) - lse_T(A- z + b-)`` on the entries ``z[index]`` (``f.space`` order)."""
    return lse(_modes(f.plus, z, index), T) - lse(_modes(f.minus, z, index), T)


def _index(space: Space, full: Space, what: str) -> np.ndarray:
    missing = [s for s in space.names if s not in full.names]
    if missing:
        raise EncodeError(f"{what} uses variables {missing} that are not states or inputs {list(full.names)}")
    return np.array([full.names.index(s) for s in space.names])


def smooth_model(hybrid: HybridModel, full: Space, nx: int, T: float):
    """``F(x, u)``: the smoothed prediction model as a ``casadi.Function``."""
    import casadi as ca

    x, u = ca.SX.sym("x", nx), ca.SX.sym("u", full.n - nx)
    z = ca.vertcat(x, u)
    states = full.names[:nx]
    if set(hybrid.outputs) != set(states):
        raise EncodeError(f"hybrid model {hybrid.name!r} must give one function per state {list(states)}")
    out = [smooth_kripfganz(hybrid.outputs[s], z, _index(hybrid.outputs[s].space, full, s), T) for s in states]
    return ca.Function("F", [x, u], [ca.vertcat(*out)])


def smooth_constraints(constraints: Sequence[HybridConstraint], full: Space, nx: int, T: float):
    """``(G, lo, hi)``: the smoothed, conservative hybrid constraints (see the module docstring)."""
    import casadi as ca

    x, u = ca.SX.sym("x", nx), ca.SX.sym("u", full.n - nx)
    z = ca.vertcat(x, u)
    rows, lo, hi = [], [], []
    for c in constraints:
        if isinstance(c, MmpsConstraint):
            idx = _index(c.function.space, full, f"constraint {c.name!r}")
            rows.append(smooth_kripfganz(c.function, z, idx, T))
            p, m = c.function.counts
            lo.append(c.lo + lse_bound(p, T))  # g >= g_T - T log R+
            hi.append(c.hi - lse_bound(m, T))  # g <= g_T + T log R-
        elif isinstance(c, EllipsoidConstraint):
            un = c.union
            idx = _index(un.space, full, f"constraint {c.name!r}").tolist()
            om = []
            for e in range(un.count):
                dz = z[idx] - ca.DM(un.centers[e])
                om.append(ca.dot(dz, ca.mtimes(ca.DM(un.Q[e]), dz)) - 1.0)
            rows.append(-lse(-ca.vertcat(*om), T) + lse_bound(un.count, T))
            lo.append(-np.inf)
            hi.append(0.0)
        else:
            raise EncodeError(f"no nlp encoding for constraint {getattr(c, 'name', c)!r}")
    if not rows:
        return None, np.zeros(0), np.zeros(0)
    return ca.Function("G", [x, u], [ca.vertcat(*rows)]), np.array(lo), np.array(hi)
