"""Fit an MMPS prediction model to the prediction error over the MPC horizon, not one step.

The MPC uses the model ``x_(j+1) = f(x_j, u_j)`` rolled out ``H = Np`` steps from the measured state, so
what matters is the rollout error. Along segments ``(x_0 .. x_H, u_0 .. u_(H-1))`` of the true map
(around closed loops, :func:`segments`), the loss is

    L(theta) = 1/(N H) sum_n sum_(j=1..H) || D (xhat_j - x_j) ||^2,   xhat_0 = x_0,
    xhat_(j+1) = xhat_j + k(xhat_j, u_j; theta)

with ``D`` the tracking metric's state scaling and ``k_s`` the MMPS increments. The gradient is
back-propagated through the rollout (the max terms are piecewise affine: only the active modes move,
and ``d xhat_(j+1) / d xhat_j = I + (A+_active - A-_active)[:, states]``). :func:`fine_tune` starts from
the one-step fit and runs L-BFGS on ``L``; the modes keep their counts. Parameters are the modes in
standardized coordinates (features ``(z - mu) / sigma``, each increment divided by its state's range),
mapped back exactly, with the regression's clean-up of negligible coefficients.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize

from mmps.errors import MmpsError
from mmps.expr import Kripfganz, Space
from mmps.fit.model import add_identity
from mmps.fit.regress import unscale_modes

StepMap = Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Segments:
    """True trajectories: states ``X`` of shape ``(N, H + 1, nx)``, inputs ``U`` of shape ``(N, H, nu)``."""

    X: np.ndarray
    U: np.ndarray

    def __len__(self) -> int:
        return len(self.X)

    @property
    def horizon(self) -> int:
        return self.U.shape[1]

    def mirrored(self, sign: np.ndarray | None) -> Segments:
        """The segments and their mirror images under the sign vector ``sign`` over ``(x, u)`` (exact by the
        model's symmetry), or the segments unchanged."""
        if sign is None:
            return self
        nx = self.X.shape[2]
        return Segments(np.concatenate([self.X, self.X * sign[:nx]]), np.concatenate([self.U, self.U * sign[nx:]]))


def segments(step: StepMap, starts: np.ndarray, lo: np.ndarray, hi: np.ndarray, nx: int, n: int, horizon: int,
             seed: int, x_noise: float, u_spread: float, hold: int = 4,
             domain: Callable[[np.ndarray], np.ndarray] | None = None) -> Segments:
    """``n`` segments of ``horizon`` steps of the true map around the rows ``(x, u)`` of ``starts``: start at
    ``x`` plus Gaussian noise of ``x_noise`` state ranges, inputs piecewise constant (a new one every
    ``hold`` steps) uniform within ``u_spread`` input half-ranges of ``u``, clipped to the box; only
    segments whose states all stay in the box (and the domain) are kept."""
    starts = np.asarray(starts, float)
    if starts.ndim != 2 or starts.shape[1] != len(lo) or len(starts) == 0:
        raise MmpsError(f"segments need start rows (x, u) of {len(lo)} values; got shape {starts.shape}")
    rng = np.random.default_rng([seed, 7])
    span, ulo, uhi = hi[:nx] - lo[:nx], lo[nx:], hi[nx:]
    half = u_spread * 0.5 * (uhi - ulo)
    Xs, Us, total = [], [], 0
    for _ in range(1000):
        A = starts[rng.integers(len(starts), size=n)]
        X = np.clip(A[:, :nx] + rng.normal(size=(n, nx)) * x_noise * span, lo[:nx], hi[:nx])
        traj, inputs, ok = [X], [], np.ones(n, dtype=bool)
        for j in range(horizon):
            if j % hold == 0:
                U = np.clip(rng.uniform(A[:, nx:] - half, A[:, nx:] + half), ulo, uhi)
            X = step(X, U)
            ok &= np.all(np.isfinite(X), axis=1) & np.all((lo[:nx] <= X) & (hi[:nx] >= X), axis=1)
            if domain is not None:
                ok &= domain(np.where(ok[:, None], X, traj[0]))
            traj.append(X)
            inputs.append(U)
        Xs.append(np.stack(traj, axis=1)[ok])
        Us.append(np.stack(inputs, axis=1)[ok])
        total += int(ok.sum())
        if total >= n:
            return Segments(np.concatenate(Xs)[:n], np.concatenate(Us)[:n])
    raise MmpsError(f"segments: trajectories left the box too soon; got {total} of {n}")


def rollout(model: Mapping[str, Kripfganz], states: list[str], X0: np.ndarray, U: np.ndarray) -> np.ndarray:
    """States ``(N, H + 1, nx)`` of the model rolled out from ``X0`` under the inputs ``U`` (``(N, H, nu)``)."""
    X = [np.asarray(X0, float)]
    for j in range(U.shape[1]):
        Z = np.hstack([X[-1], U[:, j]])
        X.append(np.column_stack([model[s].evaluate(Z) for s in states]))
    return np.stack(X, axis=1)


def rollout_errors(model: Mapping[str, Kripfganz], states: list[str], seg: Segments, scale: np.ndarray,
                   span: np.ndarray) -> dict:
    """The multi-step loss ``L`` (tracking-metric scaling ``scale``) by a direct rollout, and per state the
    RMSE in % of the state's range at every horizon step ``j = 1 .. H``."""
    return horizon_errors(rollout(model, states, seg.X[:, 0], seg.U)[:, 1:] - seg.X[:, 1:], states, scale, span)


def horizon_errors(E: np.ndarray, states: list[str], scale: np.ndarray, span: np.ndarray) -> dict:
    """The loss ``L`` and the per-state RMSE (% of range) at every step of rollout errors ``E`` ``(N, H, nx)``."""
    loss = float(np.mean(np.sum((E * scale) ** 2, axis=2)))
    rmse = 100 * np.sqrt(np.mean(E ** 2, axis=0)) / span  # (H, nx)
    return {"loss": loss, "rmse_pct_by_step": {s: [float(v) for v in rmse[:, i]] for i, s in enumerate(states)}}


class RolloutLoss:
    """``L(theta)`` and its gradient for a model with fixed mode counts (see the module docstring).

    ``theta`` packs, per state ``s``, the ``+`` then the ``-`` modes of its increment in standardized
    coordinates: ``k_s(z) = span_s (max_i P_i . [S, 1] - max_j M_j . [S, 1])``, ``S = (z - mu) / sigma``.
    """

    def __init__(self, seg: Segments, states: list[str], counts: Mapping[str, tuple[int, int]], scale: np.ndarray,
                 span: np.ndarray, mu: np.ndarray, sigma: np.ndarray):
        self.seg, self.states, self.scale = seg, list(states), np.asarray(scale, float)
        self.counts = [tuple(counts[s]) for s in self.states]
        self.span, self.mu, self.sigma = np.asarray(span, float), np.asarray(mu, float), np.asarray(sigma, float)
        self.d = len(mu) + 1
        self.sizes = [(p + m) * self.d for p, m in self.counts]

    # --- parameters <-> models ---------------------------------------------------------------------
    def pack(self, model: Mapping[str, Kripfganz]) -> np.ndarray:
        """``theta`` of a model whose ``f_s = z_s + k_s`` (the fitted form, ``x_s`` in the ``+`` modes)."""
        parts = []
        for i, s in enumerate(self.states):
            k = model[s]
            if k.counts != self.counts[i]:
                raise MmpsError(f"state {s!r} has modes {k.counts}, the loss was built for {self.counts[i]}")
            for sign, ms in ((1, k.plus), (0, k.minus)):
                A = np.array(ms.A, float)
                A[:, i] -= sign  # the increment: remove x_s from the + modes
                parts.append(np.hstack([A * self.sigma, (A @ self.mu + ms.b)[:, None]]) / self.span[i])
        return np.concatenate([p.ravel() for p in parts])

    def _blocks(self, theta: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
        out, pos = [], 0
        for (p, m), size in zip(self.counts, self.sizes, strict=True):
            T = theta[pos: pos + size].reshape(p + m, self.d)
            out.append((T[:p], T[p:]))
            pos += size
        return out

    def unpack(self, theta: np.ndarray, space: Space) -> dict[str, Kripfganz]:
        """The model ``f_s = z_s + k_s`` of ``theta``, in the original units."""
        out = {}
        for i, (s, (P, M)) in enumerate(zip(self.states, self._blocks(theta), strict=True)):
            k = Kripfganz(unscale_modes(P, self.mu, self.sigma, self.span[i], 0.0, space),
                          unscale_modes(M, self.mu, self.sigma, self.span[i], 0.0, space))
            out[s] = add_identity(k, i)
        return out

    # --- the loss ------------------------------------------------------------------------------------
    def __call__(self, theta: np.ndarray) -> tuple[float, np.ndarray]:
        """``(L, dL/dtheta)`` by a forward rollout and its adjoint."""
        X, U = self.seg.X, self.seg.U
        N, H, nx = len(X), self.seg.horizon, X.shape[2]
        blocks = self._blocks(theta)
        rows = np.arange(N)
        xh, tape = X[:, 0].copy(), []
        loss, w = 0.0, self.scale ** 2 / (N * H)
        lam_direct = []
        for j in range(H):
            S1 = np.hstack([(np.hstack([xh, U[:, j]]) - self.mu) / self.sigma, np.ones((N, 1))])
            act, xn = [], xh.copy()
            for i, (P, M) in enumerate(blocks):
                vp, vm = S1 @ P.T, S1 @ M.T
                ip, im = vp.argmax(axis=1), vm.argmax(axis=1)
                xn[:, i] += self.span[i] * (vp[rows, ip] - vm[rows, im])
                act.append((ip, im))
            tape.append((S1, act))
            xh = xn
            e = xh - X[:, j + 1]
            loss += float(np.sum(w * e * e))
            lam_direct.append(2 * w * e)
        grads = [(np.zeros_like(P), np.zeros_like(M)) for P, M in blocks]
        lam = np.zeros((N, nx))
        for j in range(H - 1, -1, -1):
            lam = lam + lam_direct[j]  # dL/dxhat_(j+1)
            S1, act = tape[j]
            back = lam.copy()  # the identity part of xhat_(j+1) = xhat_j + k
            for i, ((P, M), (ip, im), (gP, gM)) in enumerate(zip(blocks, act, grads, strict=True)):
                c = lam[:, i] * self.span[i]
                np.add.at(gP, ip, c[:, None] * S1)
                np.add.at(gM, im, -c[:, None] * S1)
                back += c[:, None] * (P[ip, :nx] - M[im, :nx]) / self.sigma[:nx]
            lam = back
        return loss, np.concatenate([np.concatenate([gP.ravel(), gM.ravel()]) for gP, gM in grads])


def fine_tune(model: Mapping[str, Kripfganz], states: list[str], seg: Segments, scale: np.ndarray,
              span: np.ndarray, space: Space, max_iter: int = 300,
              keep_zeros: bool = False) -> tuple[dict[str, Kripfganz], dict]:
    """Minimize the multi-step loss over ``seg`` starting from ``model`` (L-BFGS); the result is kept only
    if its loss (by a direct rollout) is lower. ``keep_zeros``: the coefficients that are exactly zero in the
    increment form ``f_s - x_s`` (a zero piece, a variable a piece leaves out) stay zero, so that the tuned
    model keeps the one-step fit's sparsity (and the MILP its structure). Returns the model and
    ``{loss_before, loss_after, iterations}``."""
    counts = {s: model[s].counts for s in states}
    Z = np.concatenate([seg.X[:, :-1].reshape(-1, seg.X.shape[2]), seg.U.reshape(-1, seg.U.shape[2])], axis=1)
    mu, sigma = Z.mean(axis=0), Z.std(axis=0)
    sigma = np.where(sigma > 0, sigma, 1.0)
    f = RolloutLoss(seg, states, counts, scale, span, mu, sigma)
    before = rollout_errors(model, states, seg, scale, span)["loss"]
    theta = f.pack(model)
    bounds = [(0.0, 0.0) if v == 0.0 else (None, None) for v in theta] if keep_zeros else None
    res = minimize(f, theta, jac=True, method="L-BFGS-B", bounds=bounds, options={"maxiter": max_iter})
    tuned = f.unpack(res.x, space)
    after = rollout_errors(tuned, states, seg, scale, span)["loss"]
    info = {"loss_before": before, "loss_after": min(after, before), "iterations": int(res.nit)}
    return (tuned if after < before else dict(model)), info
