"""Sampling helpers for constraint approximations: box scaling, boundary points, k-means.

The feasible region is ``{z in box : G(z) <= 1}`` (``G >= 0`` by construction). Boundary points are
found by bisection on segments from a feasible to an infeasible point: ``G(a + t (b - a)) = 1``
(``G`` is continuous, so a crossing exists; with several crossings bisection finds one of them).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

Constraint = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class BoxScaler:
    """``s = (z - c) / h`` maps the box ``[lo, hi]`` onto ``[-1, 1]^n`` (exact affine map)."""

    lo: np.ndarray
    hi: np.ndarray

    @property
    def centre(self) -> np.ndarray:
        return 0.5 * (self.lo + self.hi)

    @property
    def half(self) -> np.ndarray:
        return 0.5 * (self.hi - self.lo)

    def to_unit(self, Z: np.ndarray) -> np.ndarray:
        return (Z - self.centre) / self.half

    def from_unit(self, S: np.ndarray) -> np.ndarray:
        return self.centre + S * self.half


def feasible(G: Constraint, Z: np.ndarray) -> np.ndarray:
    """``G(z) <= 1`` (NaN counts as infeasible)."""
    g = G(Z)
    return np.isfinite(g) & (g <= 1.0)


def boundary_points(G: Constraint, A: np.ndarray, B: np.ndarray, iters: int = 30) -> np.ndarray:
    """Points with ``G = 1`` on the segments from feasible ``A[i]`` to infeasible ``B[i]`` (bisection)."""
    t0, t1 = np.zeros(len(A)), np.ones(len(A))
    for _ in range(iters):
        t = 0.5 * (t0 + t1)
        ok = feasible(G, A + t[:, None] * (B - A))
        t0, t1 = np.where(ok, t, t0), np.where(ok, t1, t)
    return A + t0[:, None] * (B - A)


def sample_box(lo: np.ndarray, hi: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    return rng.uniform(lo, hi, size=(n, len(lo)))


def sample_near_boundary(G: Constraint, lo: np.ndarray, hi: np.ndarray, n: int, rng: np.random.Generator,
                         noise: float = 0.03, pool: int = 20000) -> tuple[np.ndarray, np.ndarray]:
    """``n`` boundary points and ``n`` points near the boundary (boundary + Gaussian noise of
    ``noise`` times the half-range of each variable, clipped to the box)."""
    Z = sample_box(lo, hi, pool, rng)
    ok = feasible(G, Z)
    if ok.sum() == 0 or (~ok).sum() == 0:
        raise ValueError("the box has no feasible or no infeasible points; cannot locate a boundary")
    a = Z[ok][rng.integers(ok.sum(), size=n)]
    b = Z[~ok][rng.integers((~ok).sum(), size=n)]
    P = boundary_points(G, a, b)
    half = 0.5 * (hi - lo)
    near = np.clip(P + rng.normal(size=P.shape) * noise * half, lo, hi)
    return P, near


def kmeans(S: np.ndarray, k: int, rng: np.random.Generator, iters: int = 100) -> np.ndarray:
    """Lloyd's k-means with k-means++ seeding; returns labels in ``0..k-1``."""
    centres = [S[rng.integers(len(S))]]
    d2 = ((S - centres[0]) ** 2).sum(axis=1)
    for _ in range(1, k):
        centres.append(S[rng.choice(len(S), p=d2 / d2.sum())])
        d2 = np.minimum(d2, ((S - centres[-1]) ** 2).sum(axis=1))
    C = np.array(centres)
    labels = np.zeros(len(S), dtype=int)
    for _ in range(iters):
        new = ((S[:, None, :] - C[None]) ** 2).sum(axis=2).argmin(axis=1)
        if np.array_equal(new, labels) and _ > 0:
            break
        labels = new
        for j in range(k):
            if np.any(labels == j):
                C[j] = S[labels == j].mean(axis=0)
    return labels
