"""Unions of ellipsoids ``{z : exists e, (z - c_e)' Q_e (z - c_e) <= 1}``.

The boundary function of the paper (eqs. ellipgdef, omegadef) is
``g(z) = min_e omega_e(z)`` with ``omega_e(z) = (z - c_e)' Q_e (z - c_e) - 1``, so the union is
``{g <= 0}``. Each ``Q_e`` must be symmetric positive definite (checked by a Cholesky factorization).
An ellipsoid union may live on a subset of the problem's variables (``space``).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from mmps.errors import ExprError
from mmps.expr.affine import Space

#: Exact box maxima of the convex quadratics enumerate the 2^n vertices up to this dimension.
MAX_VERTEX_DIM = 12


@dataclass(frozen=True, eq=False)
class EllipsoidUnion:
    """``n_e`` ellipsoids with centres ``centers[e]`` and shape matrices ``Q[e]`` over ``space``."""

    space: Space
    centers: np.ndarray
    Q: np.ndarray

    def __post_init__(self) -> None:
        n = self.space.n
        c = np.atleast_2d(np.asarray(self.centers, dtype=float))
        Q = np.asarray(self.Q, dtype=float)
        if Q.ndim == 2:
            Q = Q[None]
        if c.shape[1:] != (n,) or Q.shape[1:] != (n, n) or c.shape[0] != Q.shape[0]:
            raise ExprError(
                f"an ellipsoid union over {n} variables needs centres of shape (n_e, {n}) and Q of "
                f"shape (n_e, {n}, {n}); got {c.shape} and {Q.shape}"
            )
        if c.shape[0] == 0:
            raise ExprError("an ellipsoid union needs at least one ellipsoid")
        for e, q in enumerate(Q):
            check_positive_definite(q, f"Q of ellipsoid {e}")
        Q = 0.5 * (Q + Q.transpose(0, 2, 1))
        c.setflags(write=False)
        Q.setflags(write=False)
        object.__setattr__(self, "centers", c)
        object.__setattr__(self, "Q", Q)

    @property
    def count(self) -> int:
        """``n_e``: the number of ellipsoids (one binary each in the MIQCP)."""
        return self.centers.shape[0]

    def omega(self, Z: np.ndarray) -> np.ndarray:
        """``omega_e(z) = (z - c_e)' Q_e (z - c_e) - 1``, shape ``(N, n_e)``."""
        D = np.atleast_2d(np.asarray(Z, dtype=float))[:, None, :] - self.centers[None]
        return np.einsum("nei,eij,nej->ne", D, self.Q, D) - 1.0

    def evaluate(self, Z: np.ndarray) -> np.ndarray:
        """``g(z) = min_e omega_e(z)``; ``z`` is in the union iff ``g(z) <= 0``."""
        return self.omega(Z).min(axis=1)

    def contains(self, Z: np.ndarray, tol: float = 0.0) -> np.ndarray:
        return self.evaluate(Z) <= tol

    def active(self, Z: np.ndarray) -> np.ndarray:
        """Index of the ellipsoid with the smallest ``omega`` at each point."""
        return self.omega(Z).argmin(axis=1)

    def omega_max(self, lo, hi) -> np.ndarray:
        """Upper bound of each ``omega_e`` over the box (exact by vertex enumeration for small n)."""
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
            raise ExprError("ellipsoid bounds need a finite box")
        n = self.space.n
        if n <= MAX_VERTEX_DIM:
            V = np.array(list(itertools.product(*zip(lo, hi, strict=False))))
            return self.omega(V).max(axis=0)
        # |d_i| <= r_i over the box, so d'Qd <= sum_ij |Q_ij| r_i r_j
        r = np.maximum(np.abs(lo[None] - self.centers), np.abs(hi[None] - self.centers))
        return np.einsum("ei,eij,ej->e", r, np.abs(self.Q), r) - 1.0


def check_positive_definite(Q: np.ndarray, what: str) -> None:
    """Raise :class:`ExprError` unless ``Q`` is symmetric positive definite."""
    Q = np.asarray(Q, dtype=float)
    if Q.ndim != 2 or Q.shape[0] != Q.shape[1]:
        raise ExprError(f"{what} must be a square matrix, got shape {Q.shape}")
    if not np.all(np.isfinite(Q)):
        raise ExprError(f"{what} must be finite")
    if not np.allclose(Q, Q.T, rtol=1e-9, atol=1e-12 * max(1.0, np.abs(Q).max())):
        raise ExprError(f"{what} must be symmetric")
    try:
        np.linalg.cholesky(Q)
    except np.linalg.LinAlgError:
        eig = np.linalg.eigvalsh(0.5 * (Q + Q.T)).min()
        raise ExprError(
            f"{what} must be positive definite (smallest eigenvalue {eig:.3g}); an ellipsoid needs "
            "Q = L L' with L invertible"
        ) from None
