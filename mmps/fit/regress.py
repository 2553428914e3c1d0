"""Difference-of-max-affine (MMPS, Kripfganz form) least-squares regression.

Model: ``f(z) = max_i (a+_i . z + b+_i) - max_j (a-_j . z + b-_j)`` with ``P+ = n_plus`` and
``P- = n_minus`` modes, fitted to minimize ``sum_n w_n (f(z_n) - y_n)^2``.

Algorithm (ours; Part I of the paper is not available):

1. **Scaling.** Inputs are standardized, ``s = (z - mu) / sigma``, and the target ``t = (y - m) / c``,
   so features in newtons and radians weigh alike. The fitted modes are mapped back exactly:
   ``c (a . s + b) = (c a / sigma) . z + c (b - a . mu / sigma)``, and ``m`` is added to every ``+`` mode.
2. **Alternation** (Magnani & Boyd, 2009, "Convex piecewise-linear fitting", extended to the
   difference form). Given the active mode ``p_n`` of the ``+`` max and ``m_n`` of the ``-`` max at each
   sample, ``f(z_n) = phi+_{p_n}(z_n) - phi-_{m_n}(z_n)`` is linear in all mode coefficients, so one
   joint (weighted, lightly ridge-regularized) least-squares problem gives every mode at once.
   The samples are then reassigned to the modes that are actually active, and the two steps repeat
   until the assignment stops changing or the error stops falling. Since adding one affine map to every
   mode of both maxes leaves ``f`` unchanged, the first ``-`` mode is pinned to zero (this removes the
   null space, not generality). A mode that loses all its samples is reseeded at the worst-fitted ones.
3. **Restarts.** Initial partitions come from k-means++-style seeding (centres drawn with probability
   proportional to the squared distance to the nearest chosen centre; samples go to the nearest
   centre), independently for the two maxes; the best of ``n_restarts`` runs is kept.
4. **Refinement** (optional, per restart): L-BFGS (scipy) on the exact weighted squared error, whose
   gradient is piecewise linear in the coefficients (only the active modes move), started from the
   alternation's result and accepted only if it lowers the error. The restart with the lowest final
   error is kept. Measured in ``docs/hybridization.md``: the alternation alone often stalls in a poor
   partition; the polish lowers the error by up to 5x on the vehicle data.

Deterministic for a given ``random_state``.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize

from mmps.errors import MmpsError
from mmps.expr import Kripfganz, ModeSet, Space

#: Ridge weight (in standardized units) that keeps modes with few samples well posed.
RIDGE = 1e-10
#: Standardized coefficients at most this large (effect below 1e-4 of the target spread per standard
#: deviation of the feature, far below any fit error) are set to zero: they only widen the MILP coefficient range.
CLEAN = 1e-4


class MmpsRegressor:
    """Least-squares fit of ``max(plus) - max(minus)`` with ``n_plus`` and ``n_minus`` modes.

    Parameters
    ----------
    n_plus, n_minus : int
        Mode counts ``P+ >= 1`` and ``P- >= 1`` (``P- = 1`` gives a convex max-affine fit).
    n_restarts : int
        Independent seeded alternations; the best is kept.
    max_iter : int
        Alternation iterations per restart.
    refine : bool
        Polish the best alternation result with L-BFGS on the exact squared error.
    random_state : int
        Seed; equal seeds give identical fits.
    space : Space, optional
        Variable names of the columns of ``Z`` (default ``z0, z1, ...``).

    Fitted attributes: ``kripfganz_`` (a :class:`mmps.expr.Kripfganz` in the original units),
    ``rmse_`` (training RMSE), ``n_iter_`` (alternation iterations of the best restart).
    """

    def __init__(self, n_plus: int = 2, n_minus: int = 1, n_restarts: int = 10, max_iter: int = 50,
                 refine: bool = True, random_state: int = 0, space: Space | None = None):
        self.n_plus = n_plus
        self.n_minus = n_minus
        self.n_restarts = n_restarts
        self.max_iter = max_iter
        self.refine = refine
        self.random_state = random_state
        self.space = space

    # ------------------------------------------------------------------ public API
    def fit(self, Z: np.ndarray, y: np.ndarray, sample_weight: np.ndarray | None = None) -> MmpsRegressor:
        """Fit the modes to the rows of ``Z`` (shape ``(N, n)``) and targets ``y`` (shape ``(N,)``)."""
        Z, y, w = self._check(Z, y, sample_weight)
        mu, sigma = Z.mean(axis=0), Z.std(axis=0)
        sigma = np.where(sigma > 0, sigma, 1.0)
        ym, yc = float(np.average(y, weights=w)), float(y.std()) or 1.0
        S, t = (Z - mu) / sigma, (y - ym) / yc
        X = np.hstack([S, np.ones((len(S), 1))])
        rng = np.random.default_rng(self.random_state)
        best = None
        for _ in range(max(1, self.n_restarts)):
            theta, err, it = self._alternate(X, t, w, rng)
            if self.refine and err > 1e-20:
                theta2 = self._refine(X, t, w, theta)
                err2 = self._loss(X, t, w, theta2)
                if err2 < err:
                    theta, err = theta2, err2
            if best is None or err < best[1] - 1e-15:
                best = (theta, err, it)
        theta, err, it = best
        self.theta_scaled_ = theta
        self.n_iter_ = it
        self.kripfganz_ = self._unscale(theta, mu, sigma, ym, yc, Z.shape[1])
        self.rmse_ = float(np.sqrt(np.average((self.kripfganz_.evaluate(Z) - y) ** 2, weights=w)))
        return self

    def predict(self, Z: np.ndarray) -> np.ndarray:
        """``f(z)`` at the rows of ``Z``."""
        if not hasattr(self, "kripfganz_"):
            raise MmpsError("this MmpsRegressor is not fitted yet; call fit(Z, y) first")
        return self.kripfganz_.evaluate(np.atleast_2d(np.asarray(Z, dtype=float)))

    # ------------------------------------------------------------------ checks
    def _check(self, Z, y, sample_weight):
        for name in ("n_plus", "n_minus", "n_restarts", "max_iter"):
            v = getattr(self, name)
            if not isinstance(v, (int, np.integer)) or v < 1:
                raise MmpsError(f"the {name!r} parameter of MmpsRegressor must be an integer >= 1; got {v!r}")
        Z = np.asarray(Z, dtype=float)
        y = np.asarray(y, dtype=float).reshape(-1)
        if Z.ndim != 2 or Z.shape[0] != y.size:
            raise MmpsError(f"MmpsRegressor.fit needs Z of shape (N, n) and y of shape (N,); got {Z.shape}, {y.shape}")
        if not (np.all(np.isfinite(Z)) and np.all(np.isfinite(y))):
            raise MmpsError("MmpsRegressor.fit needs finite Z and y")
        if self.space is not None and self.space.n != Z.shape[1]:
            raise MmpsError(f"space has {self.space.n} variables but Z has {Z.shape[1]} columns")
        w = np.ones(y.size) if sample_weight is None else np.asarray(sample_weight, dtype=float).reshape(-1)
        if w.shape != y.shape or np.any(w < 0) or not np.any(w > 0):
            raise MmpsError("sample_weight must be non-negative, one per sample, not all zero")
        return Z, y, w

    # ------------------------------------------------------------------ core
    def _split(self, theta: np.ndarray, d: int) -> tuple[np.ndarray, np.ndarray]:
        """Parameter vector -> (plus (P+, d), minus (P-, d)); minus mode 0 is pinned to zero."""
        P = theta[: self.n_plus * d].reshape(self.n_plus, d)
        M = np.vstack([np.zeros((1, d)), theta[self.n_plus * d:].reshape(self.n_minus - 1, d)])
        return P, M

    def _loss(self, X, t, w, theta) -> float:
        P, M = self._split(theta, X.shape[1])
        r = (X @ P.T).max(axis=1) - (X @ M.T).max(axis=1) - t
        return float(np.sum(w * r * r) / np.sum(w))

    def _seed(self, X: np.ndarray, k: int, rng: np.random.Generator) -> np.ndarray:
        """k-means++ seeding on the standardized inputs; returns a partition (labels)."""
        S = X[:, :-1]
        if k == 1:
            return np.zeros(len(S), dtype=int)
        centres = [S[rng.integers(len(S))]]
        d2 = ((S - centres[0]) ** 2).sum(axis=1)
        for _ in range(1, k):
            p = d2 / d2.sum() if d2.sum() > 0 else None
            centres.append(S[rng.choice(len(S), p=p)])
            d2 = np.minimum(d2, ((S - centres[-1]) ** 2).sum(axis=1))
        C = np.array(centres)
        return ((S[:, None, :] - C[None]) ** 2).sum(axis=2).argmin(axis=1)

    def _solve(self, X, t, w, p, m) -> np.ndarray:
        """Joint weighted least squares for all modes given the assignment ``(p, m)``."""
        N, d = X.shape
        nP, nM = self.n_plus, self.n_minus
        D = np.zeros((N, (nP + nM - 1) * d))
        rows = np.arange(N)
        for j in range(d):
            D[rows, p * d + j] = X[:, j]
        sel = m > 0
        for j in range(d):
            D[rows[sel], (nP + m[sel] - 1) * d + j] = -X[sel, j]
        sw = np.sqrt(w / w.mean())
        A = D * sw[:, None]
        G = A.T @ A + RIDGE * N * np.eye(D.shape[1])
        return np.linalg.solve(G, A.T @ (t * sw))

    def _alternate(self, X, t, w, rng) -> tuple[np.ndarray, float, int]:
        N, d = X.shape
        p, m = self._seed(X, self.n_plus, rng), self._seed(X, self.n_minus, rng)
        best_theta, best_err, it = None, np.inf, 0
        for it in range(1, self.max_iter + 1):
            theta = self._solve(X, t, w, p, m)
            P, M = self._split(theta, d)
            vp, vm = X @ P.T, X @ M.T
            r = vp.max(axis=1) - vm.max(axis=1) - t
            err = float(np.sum(w * r * r) / np.sum(w))
            if best_theta is None or err < best_err - 1e-14 * (1 + best_err):
                best_theta, best_err = theta, err
            elif it > 1:
                break
            p_new, m_new = vp.argmax(axis=1), vm.argmax(axis=1)
            p_new = _reseed_empty(p_new, self.n_plus, r, d)
            m_new = _reseed_empty(m_new, self.n_minus, r, d)
            if np.array_equal(p_new, p) and np.array_equal(m_new, m):
                break
            p, m = p_new, m_new
        return best_theta, best_err, it

    def _refine(self, X, t, w, theta0) -> np.ndarray:
        N, d = X.shape
        ws = w / w.sum()

        def fun(theta):
            P, M = self._split(theta, d)
            vp, vm = X @ P.T, X @ M.T
            ip, im = vp.argmax(axis=1), vm.argmax(axis=1)
            r = vp[np.arange(N), ip] - vm[np.arange(N), im] - t
            g = 2 * ws * r
            gP = np.zeros_like(P)
            gM = np.zeros_like(M)
            np.add.at(gP, ip, g[:, None] * X)
            np.add.at(gM, im, -g[:, None] * X)
            return float(np.sum(ws * r * r)), np.concatenate([gP.ravel(), gM[1:].ravel()])

        res = minimize(fun, theta0, jac=True, method="L-BFGS-B", options={"maxiter": 300})
        return res.x

    def _unscale(self, theta, mu, sigma, ym, yc, n) -> Kripfganz:
        P, M = self._split(theta, n + 1)
        space = self.space or Space.of([f"z{i}" for i in range(n)])
        return Kripfganz(unscale_modes(P, mu, sigma, yc, ym, space), unscale_modes(M, mu, sigma, yc, 0.0, space))


def unscale_modes(T: np.ndarray, mu: np.ndarray, sigma: np.ndarray, yc: float, offset: float,
                  space: Space) -> ModeSet:
    """Modes ``T = [a, b]`` of ``(y - offset) / yc`` in the standardized features ``(z - mu) / sigma``, in the
    original units: ``c (a . s + b) = (c a / sigma) . z + c (b - a . mu / sigma)``."""
    a, b = T[:, :-1], T[:, -1]
    # coefficients whose effect over one standard deviation is below CLEAN * yc are round-off
    # (they only ruin the solver's coefficient range): drop them, keeping the value at the mean
    a = np.where(np.abs(a) <= CLEAN, 0.0, a)
    return ModeSet(space, yc * a / sigma, yc * (b - (a * mu / sigma).sum(axis=1)) + offset)


def _reseed_empty(labels: np.ndarray, k: int, resid: np.ndarray, d: int) -> np.ndarray:
    """Give each mode without samples the ``2 d`` worst-fitted samples (so it can take a region)."""
    counts = np.bincount(labels, minlength=k)
    if np.all(counts >= d) or k == 1:
        return labels
    labels = labels.copy()
    order = np.argsort(-np.abs(resid))
    pos = 0
    for j in np.flatnonzero(counts < d):
        take = order[pos: pos + 2 * d]
        labels[take] = j
        pos += 2 * d
    return labels
