"""Random hybrid MPC problems of a given size (for tests and benchmarks; seeded, deterministic).

The dynamics are ``x_s+ = max_i(A+_i z + b+_i) - max_j(A-_j z + b-_j)`` with small random slopes
around a stable linear part, so trajectories stay inside the box; constraints are an MMPS box-like
region or a union of ellipsoids around the box centre.
"""

from __future__ import annotations

import numpy as np

from mmps.expr import EllipsoidUnion, Kripfganz, ModeSet, Space
from mmps.spec.problem import EllipsoidConstraint, HybridModel, MmpsConstraint, Variable


def variables(nx: int, nu: int, x_bound: float = 5.0, u_bound: float = 1.0) -> tuple[list[Variable], list[Variable]]:
    states = [Variable(f"x{i + 1}", -x_bound, x_bound) for i in range(nx)]
    inputs = [Variable(f"u{i + 1}", -u_bound, u_bound) for i in range(nu)]
    return states, inputs


def random_model(space: Space, nx: int, modes: tuple[int, int] | list[tuple[int, int]], rng: np.random.Generator,
                 spread: float = 0.3, name: str = "random") -> HybridModel:
    """``x_s+ = 0.5 x_s + u-coupling + (max of P+ random modes) - (max of P- random modes)``."""
    n = space.n
    counts = [modes] * nx if isinstance(modes, tuple) else list(modes)
    outputs = {}
    for s in range(nx):
        base = np.zeros(n)
        base[s] = 0.5
        base[nx + (s % (n - nx))] = 1.0 if n > nx else 0.0
        p, m = counts[s]
        Ap = base + spread * rng.standard_normal((p, n))
        Am = spread * rng.standard_normal((m, n))
        outputs[space.names[s]] = Kripfganz(ModeSet(space, Ap, 0.2 * rng.standard_normal(p)),
                                            ModeSet(space, Am, 0.2 * rng.standard_normal(m)))
    return HybridModel(name, outputs)


def random_mmps_constraint(space: Space, modes: tuple[int, int], rng: np.random.Generator,
                           name: str = "region") -> MmpsConstraint:
    """``0 <= max(gamma+) - max(gamma-) <= 1`` with ``gamma+`` containing the constant ``0.5``."""
    n = space.n
    p, m = modes
    Ap = 0.05 * rng.standard_normal((p, n))
    Ap[0] = 0.0
    bp = np.concatenate([[0.5], 0.3 * rng.standard_normal(p - 1)])
    Am = 0.05 * rng.standard_normal((m, n))
    Am[0] = 0.0
    bm = np.concatenate([[0.0], -0.5 + 0.1 * rng.standard_normal(m - 1)])
    return MmpsConstraint(name, Kripfganz(ModeSet(space, Ap, bp), ModeSet(space, Am, bm)))


def random_ellipsoids(space: Space, count: int, rng: np.random.Generator, radius: float = 3.0,
                      name: str = "ellipses") -> EllipsoidConstraint:
    """``count`` axis-aligned-ish ellipsoids near the origin (the first one contains the origin)."""
    n = space.n
    centers = 0.5 * rng.standard_normal((count, n))
    centers[0] = 0.0
    Q = []
    for _ in range(count):
        R = np.linalg.qr(rng.standard_normal((n, n)))[0]
        Q.append(R @ np.diag(1.0 / (radius * rng.uniform(0.5, 1.5, n)) ** 2) @ R.T)
    return EllipsoidConstraint(name, EllipsoidUnion(space, centers, np.array(Q)))
