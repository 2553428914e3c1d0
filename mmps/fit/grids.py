"""Sampling grids over ``z = (x, u)`` for fitting the one-control-step map ``x+ = F(x, u)``.

- **R** (domain-based): ``z`` uniform in the box ``[lo, hi]``.
- **S** (trajectory-based, steady-state initiated): trajectories of ``F`` started at steady-state
  driving states (``x0 = steady(v)`` for random speeds ``v``) and driven by random input sequences.
- **T** (trajectory-based, randomly initiated): trajectories from random initial states in the box.
- **C** (closed-loop): short trajectories around the states and inputs of given closed loops (where the
  controllers actually drive), see :func:`grid_c`.

Random input sequences are piecewise constant: every ``hold`` control steps a new input is drawn,
uniform in the input box (or a sub-box ``input_box = (ulo, uhi)``). A
trajectory stops when its state leaves the state box (the model is only needed where the MPC may
go); only the samples ``(x(k), u(k)) -> x(k+1)`` with ``x(k+1)`` still inside the box are kept.
All grids are seeded and reproducible.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from mmps.errors import MmpsError

StepMap = Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Samples:
    """Inputs ``Z = (X, U)`` of shape ``(N, nx + nu)`` and one-step successors ``Xn`` of shape ``(N, nx)``."""

    Z: np.ndarray
    Xn: np.ndarray
    grid: str

    def __len__(self) -> int:
        return len(self.Z)


def grid_r(step: StepMap, lo: np.ndarray, hi: np.ndarray, nx: int, n: int, seed: int = 0) -> Samples:
    """R: ``n`` points uniform in the box; their successors by one call of ``step``."""
    rng = np.random.default_rng([seed, 0])
    Z = rng.uniform(lo, hi, size=(n, len(lo)))
    return Samples(Z, step(Z[:, :nx], Z[:, nx:]), "R")


def trajectories(step: StepMap, X0: np.ndarray, lo: np.ndarray, hi: np.ndarray, length: int,
                 rng: np.random.Generator, hold: int = 4, input_box: tuple[np.ndarray, np.ndarray] | None = None,
                 accept: Callable[[np.ndarray], np.ndarray] | None = None,
                 u_centre: np.ndarray | None = None, u_spread: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Simulate ``len(X0)`` trajectories of ``length`` steps with random piecewise-constant inputs.

    Inputs are uniform in the input box, or, with ``u_centre`` (one row per trajectory), uniform within
    ``u_spread`` half-ranges of that row, clipped to the box. Returns ``(Z, Xn)`` of the samples whose
    state and successor stay inside the state box (and, if given, inside the operating domain ``accept(X)``).
    """
    nx = X0.shape[1]
    ulo, uhi = lo[nx:], hi[nx:]
    if input_box is not None:
        ulo, uhi = np.asarray(input_box[0], float), np.asarray(input_box[1], float)
    mid, half = 0.5 * (ulo + uhi), 0.5 * (uhi - ulo)
    if u_centre is not None:
        mid, half = np.asarray(u_centre, float), u_spread * half

    def draw() -> np.ndarray:
        return np.clip(rng.uniform(mid - half, mid + half, size=(len(X0), len(ulo))), ulo, uhi)
    X = X0.copy()
    alive = np.ones(len(X0), dtype=bool)
    Zs, Ns = [], []
    U = draw()
    for k in range(length):
        if k % hold == 0 and k > 0:
            U = draw()
        Xn = step(X, U)
        ok = alive & np.all(np.isfinite(Xn), axis=1) & np.all((Xn >= lo[:nx]) & (Xn <= hi[:nx]), axis=1)
        if accept is not None:
            ok &= accept(np.where(ok[:, None], Xn, X))
        Zs.append(np.hstack([X[ok], U[ok]]))
        Ns.append(Xn[ok])
        alive = ok
        X = np.where(ok[:, None], Xn, X)
        if not alive.any():
            break
    return np.vstack(Zs), np.vstack(Ns)


def grid_s(step: StepMap, steady: Callable[[np.ndarray], np.ndarray], speed_range: tuple[float, float],
           lo: np.ndarray, hi: np.ndarray, nx: int, n: int, seed: int = 0, length: int = 40, hold: int = 4,
           input_box: tuple[np.ndarray, np.ndarray] | None = None,
           domain: Callable[[np.ndarray], np.ndarray] | None = None) -> Samples:
    """S: trajectories from steady-state driving ``steady(v)`` (shape ``(N, nx)``) at random speeds."""
    def init(rng, m):
        return steady(rng.uniform(*speed_range, size=m))
    return _collect(init, step, lo, hi, n, seed, 1, length, hold, input_box, domain, "S")


def grid_t(step: StepMap, lo: np.ndarray, hi: np.ndarray, nx: int, n: int, seed: int = 0, length: int = 40,
           hold: int = 4, input_box: tuple[np.ndarray, np.ndarray] | None = None,
           domain: Callable[[np.ndarray], np.ndarray] | None = None) -> Samples:
    """T: trajectories from random initial states, uniform in the state box (within ``domain``)."""
    def init(rng, m):
        X0 = rng.uniform(lo[:nx], hi[:nx], size=(8 * m, nx))
        if domain is not None:
            X0 = X0[domain(X0)]
        return X0[:m]
    return _collect(init, step, lo, hi, n, seed, 2, length, hold, input_box, domain, "T")


def grid_c(step: StepMap, anchors: np.ndarray, lo: np.ndarray, hi: np.ndarray, nx: int, n: int, seed: int = 0,
           length: int = 10, hold: int = 4, x_noise: float = 0.03, u_spread: float = 0.3,
           domain: Callable[[np.ndarray], np.ndarray] | None = None) -> Samples:
    """C (closed-loop): short trajectories around the rows ``(x_k, u_k)`` of ``anchors`` (states and applied
    inputs of closed loops): start at ``x_k`` plus Gaussian noise of ``x_noise`` state ranges, inputs
    uniform within ``u_spread`` input half-ranges of ``u_k``; ``length`` is about the MPC horizon."""
    anchors = np.asarray(anchors, float)
    if anchors.ndim != 2 or anchors.shape[1] != len(lo) or len(anchors) == 0:
        raise MmpsError(f"grid C needs anchor rows (x, u) of {len(lo)} values; got shape {anchors.shape}")
    rng = np.random.default_rng([seed, 3])
    span = hi[:nx] - lo[:nx]

    def draw(rng):
        A = anchors[rng.integers(len(anchors), size=max(8, n // length))]
        X0 = np.clip(A[:, :nx] + rng.normal(size=(len(A), nx)) * x_noise * span, lo[:nx], hi[:nx])
        return trajectories(step, X0, lo, hi, length, rng, hold, accept=domain, u_centre=A[:, nx:],
                            u_spread=u_spread)

    return _gather(draw, n, rng, "C")


def _collect(init, step, lo, hi, n, seed, stream, length, hold, input_box, domain, name) -> Samples:
    batch = max(8, n // max(1, length // 4))

    def draw(rng):
        X0 = init(rng, batch)
        return trajectories(step, X0, lo, hi, length, rng, hold, input_box, domain) if len(X0) else ([], [])

    return _gather(draw, n, np.random.default_rng([seed, stream]), name)


def _gather(draw, n: int, rng, name: str) -> Samples:
    """Batches ``draw(rng) -> (Z, X_next)`` of trajectory samples until there are ``n``, then ``n`` of
    them drawn without replacement (in their original order)."""
    Zs, Ns, total = [], [], 0
    for _ in range(1000):
        Z, Xn = draw(rng)
        if len(Z) == 0:
            continue
        Zs.append(Z)
        Ns.append(Xn)
        total += len(Z)
        if total >= n:
            break
    else:
        raise MmpsError(f"grid {name}: trajectories left the box too soon; got {total} of {n} samples")
    Z, Xn = np.vstack(Zs), np.vstack(Ns)
    idx = np.sort(rng.choice(len(Z), size=n, replace=False))
    return Samples(Z[idx], Xn[idx], name)
