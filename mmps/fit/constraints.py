"""Hybrid approximations of the feasible region ``{z : 0 <= G(z) <= 1}`` (``G >= 0`` by construction).

Four constructions (ours; the paper's Part I is not available), each *calibrated* afterwards
against a false-feasible budget on fresh samples:

- **RMP** (region-based MMPS): least-squares fit of ``h = max(gamma+) - max(gamma-)`` to the clipped
  margin label ``t(z) = clip((G(z) - 1)/delta, -1, 1)`` on samples of the region (domain). Fitting
  ``G`` itself was measured to fail: on the vehicle ``G`` is flat (median 0.96, 99 % below 1.1), so
  the regression error swamps the margin; the label concentrates the modes on the sign of
  ``G - 1``. The constraint written is ``g = 1 + delta (h - tau) <= 1`` (``g ~ G`` near the boundary).
- **BMP** (boundary-based MMPS): the same fit on points on the boundary ``G = 1`` (bisection) and near
  it, with misclassified points re-weighted up over a few rounds (emphasizes the classification), and
  the region samples kept as low-weight anchors of the interior.
- **REL** (region-based ellipsoids): a sequential cover of the feasible region samples by ``n_e``
  convex ellipsoidal classifiers ``f(s) = s'Qs + q's + r`` (``Q >= eps I``, unit-box coordinates
  ``s``), each with hinge losses ``f <= -1`` on the feasible points no earlier ellipsoid contains and
  ``f >= 1`` on all infeasible points, so ``{f <= 0} = {(s - c)'Q(s - c) <= c'Qc - r}``. (Clustering
  the feasible points by k-means first and fitting one classifier per cluster was measured worse:
  each cluster's ellipsoid alone covers little.)
  Minimum-volume enclosing ellipsoids (cvxpy ``log_det``) of the clusters were tried first and fail
  here: the feasible set fills ~75 % of the box, so its enclosing ellipsoid contains the whole box,
  and shrinking it to the budget left 4 % coverage. Ellipsoids may extend beyond the box (only their
  intersection with the box matters).
- **BEL** (boundary-based ellipsoids): the same classifier on the boundary and near-boundary points
  (plus a few region anchors).

Calibration (exact, changes no shape): the MMPS threshold ``tau`` is the largest whose accepted set
meets the false-feasible budget on calibration samples of the region; an ellipsoid is shrunk by
scaling ``Q``. The lower bound ``lo`` of an MMPS constraint is the interval lower bound of ``g`` over
the box (so it never cuts, as ``G >= 0`` everywhere).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from mmps.errors import MmpsError
from mmps.expr import EllipsoidUnion, Kripfganz, ModeSet, Space
from mmps.fit.regress import MmpsRegressor
from mmps.fit.sampling import BoxScaler, Constraint, boundary_points, feasible, sample_box
from mmps.spec.problem import EllipsoidConstraint, HybridConstraint, MmpsConstraint

Sampler = Callable[[int, np.random.Generator], np.ndarray]


@dataclass(frozen=True)
class RegionData:
    """Labelled samples of the region: box points, boundary points and near-boundary points."""

    box: np.ndarray
    boundary: np.ndarray
    near: np.ndarray

    @staticmethod
    def draw(G: Constraint, sampler: Sampler, lo, hi, n: int, rng: np.random.Generator,
             noise=(0.01, 0.03, 0.1)) -> RegionData:
        """``n`` region samples ``sampler(n, rng)``, ``n`` boundary points on segments between feasible and
        infeasible samples, and ``n`` near-boundary points (Gaussian noise of a share ``noise`` of the
        half-range, clipped to the box)."""
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        box = sampler(n, rng)
        ok = feasible(G, box)
        if ok.sum() < 10 or (~ok).sum() < 10:
            raise MmpsError(f"only {ok.sum()} of {n} region samples are feasible; cannot locate the boundary")
        a = box[ok][rng.integers(ok.sum(), size=n)]
        b = box[~ok][rng.integers((~ok).sum(), size=n)]
        P = boundary_points(G, a, b)
        half = 0.5 * (hi - lo)
        sig = np.asarray(noise)[rng.integers(len(noise), size=n)]
        near = np.clip(P + rng.normal(size=P.shape) * sig[:, None] * half, lo, hi)
        return RegionData(box, P, near)


def box_sampler(lo, hi) -> Sampler:
    """Uniform samples of the box."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    return lambda n, rng: sample_box(lo, hi, n, rng)


def accepts(c: HybridConstraint, Z: np.ndarray) -> np.ndarray:
    """Whether each row of ``Z`` (over the full space) satisfies the hybrid constraint."""
    if isinstance(c, MmpsConstraint):
        g = c.function.evaluate(Z)
        return (g >= c.lo) & (g <= c.hi)
    return c.union.contains(Z)


def rates(accept: np.ndarray, truth: np.ndarray) -> dict[str, float]:
    """``coverage = P(accept | feasible)``, ``false_feasible = P(infeasible | accept)``."""
    cov = float(accept[truth].mean()) if truth.any() else float("nan")
    ff = float((~truth[accept]).mean()) if accept.any() else 0.0
    return {"coverage": cov, "false_feasible": ff, "n": int(len(truth)), "feasible_share": float(truth.mean())}


def threshold(score: np.ndarray, truth: np.ndarray, ff_target: float) -> float:
    """Largest ``tau`` such that accepting ``score <= tau`` has false-feasible share ``<= ff_target``."""
    order = np.argsort(score)
    bad = np.cumsum(~truth[order])
    share = bad / np.arange(1, len(order) + 1)
    ok = np.flatnonzero(share <= ff_target)
    if ok.size == 0:
        return float(score[order[0]]) - 1e-9
    k = ok[-1]
    nxt = score[order[k + 1]] if k + 1 < len(order) else score[order[k]] + 1e-6
    return float(0.5 * (score[order[k]] + nxt))


# ----------------------------------------------------------------------------- MMPS
def margin_label(G: Constraint, Z: np.ndarray, delta: float) -> np.ndarray:
    """``clip((G - 1)/delta, -1, 1)``; NaN counts as infeasible (+1)."""
    return np.nan_to_num((G(Z) - 1.0) / delta, nan=1.0, posinf=1.0, neginf=-1.0).clip(-1.0, 1.0)


def fit_mmps_constraint(name: str, G: Constraint, space: Space, lo, hi, data: RegionData, calib: RegionData,
                        counts: tuple[int, int], boundary: bool, ff_target: float = 0.05, delta: float = 0.1,
                        rounds: int = 3, seed: int = 0, n_restarts: int = 5,
                        anchor_weight: float = 0.25) -> MmpsConstraint:
    """RMP (``boundary=False``) or BMP (``boundary=True``), calibrated; see the module docstring.

    BMP also keeps the region samples as *anchors* with weight ``anchor_weight`` (the boundary points
    alone leave the interior unconstrained: measured, a pure boundary fit rejected a whole maneuver).
    """
    Z, w = _training_set(data, boundary, anchor_weight)
    t = margin_label(G, Z, delta)
    truth = feasible(G, Z)
    reg = MmpsRegressor(*counts, n_restarts=n_restarts, random_state=seed, space=space)
    for _ in range(rounds if boundary else 1):
        reg.fit(Z, t, sample_weight=w)
        wrong = (reg.predict(Z) <= 0) != truth
        w = np.where(wrong, 2 * w, w)
    h = reg.kripfganz_
    tau = threshold(h.evaluate(calib.box), feasible(G, calib.box), ff_target)
    # g = 1 + delta (h - tau): scale both maxes by delta, shift the + modes
    g = Kripfganz(ModeSet(space, delta * h.plus.A, delta * (h.plus.b - tau) + 1.0),
                  ModeSet(space, delta * h.minus.A, delta * h.minus.b))
    lower = min(0.0, float(np.floor(g.bounds(lo, hi)[0])))
    return MmpsConstraint(name, g, lo=lower, hi=1.0, source="fit")


def _training_set(data: RegionData, boundary: bool, anchor_weight: float) -> tuple[np.ndarray, np.ndarray]:
    """Region samples (weight 1), or boundary and near points (weight 1) plus region anchors."""
    if not boundary:
        return data.box, np.ones(len(data.box))
    Z = np.vstack([data.boundary, data.near, data.box])
    w = np.concatenate([np.ones(2 * len(data.boundary)), np.full(len(data.box), anchor_weight)])
    keep = w > 0
    return Z[keep], w[keep]


# ----------------------------------------------------------------------------- ellipsoids
def fit_ellipsoid_constraint(name: str, G: Constraint, space: Space, lo, hi, data: RegionData, calib: RegionData,
                             n_e: int, boundary: bool, ff_target: float = 0.05, seed: int = 0,
                             neg_weight: float = 1.0, max_points: int = 3000) -> EllipsoidConstraint:
    """REL (``boundary=False``) or BEL (``boundary=True``), shrunk to the budget."""
    sc = BoxScaler(np.asarray(lo, float), np.asarray(hi, float))
    rng = np.random.default_rng(seed)
    Z = data.box
    if boundary:  # boundary and near points, plus a quarter as many region anchors
        anchors = data.box[rng.choice(len(data.box), len(data.box) // 4, replace=False)]
        Z = np.vstack([data.boundary, data.near, anchors])
    if len(Z) > max_points:
        Z = Z[rng.choice(len(Z), max_points, replace=False)]
    ok = feasible(G, Z) | (_on_boundary(G, Z) if boundary else False)
    S = sc.to_unit(Z)
    C, Q = _classifier_union(S[ok], S[~ok], n_e, rng, neg_weight)
    # back to original units: (s - c)'Q(s - c) with s = (z - m)/h  ->  (z - z_c)' D Q D (z - z_c)
    D = 1.0 / sc.half
    centres = sc.from_unit(C)
    Qz = Q * D[None, :, None] * D[None, None, :]
    centres, Qz = _shrink(space, centres, Qz, G, calib, ff_target)
    return EllipsoidConstraint(name, EllipsoidUnion(space, centres, Qz), source="fit")


def _on_boundary(G, Z, tol: float = 1e-6) -> np.ndarray:
    g = G(Z)
    return np.isfinite(g) & (np.abs(g - 1.0) <= tol)


def _classifier_union(pos, neg, n_e: int, rng, neg_weight: float):
    """Sequential cover by ``n_e`` ellipsoidal classifiers: ellipsoid ``e`` must contain the feasible
    samples no earlier ellipsoid contains (``f <= -1``) and exclude all infeasible ones (``f >= 1``)."""
    if len(pos) <= pos.shape[1] or len(neg) == 0:
        raise MmpsError(f"ellipsoid fit needs feasible and infeasible samples; got {len(pos)} and {len(neg)}")
    n = pos.shape[1]
    C_out, Q_out = [], []
    todo = pos
    for _ in range(n_e):
        if len(todo) <= n:
            break
        fitted = _ellipsoid_classifier(todo, neg, neg_weight)
        if fitted is None:
            break
        c, Q = fitted
        C_out.append(c)
        Q_out.append(Q)
        d = np.einsum("ni,ij,nj->n", todo - c, Q, todo - c)
        todo = todo[d > 1.0]
    if not C_out:
        raise MmpsError("ellipsoid fit: no ellipsoid separates the feasible from the infeasible samples")
    return np.array(C_out), np.array(Q_out)


def _ellipsoid_classifier(P, N, neg_weight: float):
    """Hinge-loss quadric ``f(s) = s'Qs + q's + r`` (``Q >= 1e-4 I``); ``(c, Q/rho)`` of ``{f <= 0}``."""
    import cvxpy as cp

    n = P.shape[1]
    Q = cp.Variable((n, n), symmetric=True)
    q, r = cp.Variable(n), cp.Variable()
    Kp = np.einsum("ni,nj->nij", P, P).reshape(len(P), -1)
    Kn = np.einsum("ni,nj->nij", N, N).reshape(len(N), -1)
    fp = Kp @ cp.vec(Q, order="C") + P @ q + r
    fn = Kn @ cp.vec(Q, order="C") + N @ q + r
    loss = cp.sum(cp.pos(1 + fp)) / len(P) + neg_weight * cp.sum(cp.pos(1 - fn)) / len(N)
    _solve(cp.Problem(cp.Minimize(loss), [Q >> 1e-4 * np.eye(n)]))
    Qv, qv, rv = 0.5 * (Q.value + Q.value.T), q.value, float(r.value)
    Qv = Qv + max(0.0, 1e-4 - np.linalg.eigvalsh(Qv).min()) * np.eye(n)  # solver tolerance
    c = -0.5 * np.linalg.solve(Qv, qv)
    rho = float(c @ Qv @ c - rv)
    return (c, Qv / rho) if rho > 1e-9 else None


def _solve(prob) -> None:
    import warnings

    import cvxpy as cp

    for solver in ("CLARABEL", "SCS"):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", UserWarning)  # "may be inaccurate": checked below
                prob.solve(solver=solver)
        except cp.error.SolverError:
            continue
        if prob.status in ("optimal", "optimal_inaccurate"):
            return
    raise MmpsError(f"ellipsoid fit: the convex program was not solved (status {prob.status})")


def _shrink(space, centres, Q, G, calib: RegionData, ff_target: float):
    """Shrink the union to the budget: accept ``min_e (z - c_e)'Q_e(z - c_e) <= tau`` with the largest
    ``tau`` meeting it (``Q_e <- Q_e / tau``); drop ellipsoids whose removal raises the coverage."""
    Z = calib.box
    truth = feasible(G, Z)
    D = np.stack([np.einsum("ni,ij,nj->n", Z - centres[e], Q[e], Z - centres[e]) for e in range(len(Q))], axis=1)

    def calibrate(keep):
        score = D[:, keep].min(axis=1)
        tau = threshold(score, truth, ff_target)
        return tau, float((score[truth] <= tau).mean())

    keep = list(range(len(Q)))
    tau, cov = calibrate(keep)
    improved = True
    while improved and len(keep) > 1:
        improved = False
        for e in list(keep):
            rest = [k for k in keep if k != e]
            t2, c2 = calibrate(rest)
            if c2 > cov:
                keep, tau, cov, improved = rest, t2, c2, True
                break
    if tau <= 0:
        raise MmpsError("ellipsoid fit: no ellipsoid meets the false-feasible budget")
    return centres[keep], Q[keep] / tau
