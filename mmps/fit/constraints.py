"""Hybrid approximations of the feasible region ``{z in box : 0 <= G(z) <= 1}``.

Four constructions (ours; the paper's Part I is not available), all fitted in the unit box
``s = (z - c)/h`` and mapped back exactly, then *calibrated* against a false-feasible budget:

- **RMP** (region-based MMPS): least-squares fit of ``g = max(gamma+) - max(gamma-)`` to
  ``min(G, clip)`` on uniform box samples (clipping: far outside, only "infeasible" matters).
- **BMP** (boundary-based MMPS): the same fit on points on the boundary ``G = 1`` (bisection) and near
  it, with misclassified points re-weighted up over a few rounds (emphasizes the sign of ``g - 1``).
- **REL** (region-based ellipsoids): k-means of the feasible samples into ``n_e`` clusters, the
  minimum-volume enclosing ellipsoid of each (``max log det A  s.t. ||A s_i + b|| <= 1``, cvxpy), then
  each ellipsoid is shrunk until its false-feasible share meets the budget.
- **BEL** (boundary-based ellipsoids): k-means of boundary points into ``n_e`` groups; per group a
  convex ellipsoidal classifier ``f(s) = s'Qs + q's + r`` (``Q >= eps I``) with hinge losses
  ``f <= -1`` on the group's nearby feasible points and ``f >= 1`` on all nearby infeasible points
  (weighted up), so ``{f <= 0} = {(s - c)'Q(s - c) <= c'Qc - r}``; then the same shrinking.

Calibration (exact, changes no shape): an MMPS ``g`` is shifted by a constant so that accepting
``g <= 1`` meets the false-feasible budget on fresh calibration samples (random and near-boundary);
an ellipsoid ``(z-c)'Q(z-c) <= 1`` is shrunk by scaling ``Q``. The lower bound ``lo`` of an MMPS
constraint is the interval lower bound of ``g`` over the box (so it never cuts: ``G >= 0`` always).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmps.errors import MmpsError
from mmps.expr import EllipsoidUnion, Kripfganz, ModeSet, Space
from mmps.fit.regress import MmpsRegressor
from mmps.fit.sampling import BoxScaler, Constraint, boundary_points, feasible, kmeans, sample_box
from mmps.spec.problem import EllipsoidConstraint, HybridConstraint, MmpsConstraint


@dataclass(frozen=True)
class RegionData:
    """Labelled samples of the region: box points, boundary points and near-boundary points."""

    box: np.ndarray
    boundary: np.ndarray
    near: np.ndarray

    @staticmethod
    def draw(G: Constraint, lo, hi, n: int, rng: np.random.Generator, noise=(0.01, 0.03, 0.1)) -> RegionData:
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        box = sample_box(lo, hi, n, rng)
        ok = feasible(G, box)
        if ok.sum() < 10 or (~ok).sum() < 10:
            raise MmpsError(f"only {ok.sum()} of {n} box samples are feasible; cannot locate the boundary")
        a = box[ok][rng.integers(ok.sum(), size=n)]
        b = box[~ok][rng.integers((~ok).sum(), size=n)]
        P = boundary_points(G, a, b)
        half = 0.5 * (hi - lo)
        sig = np.asarray(noise)[rng.integers(len(noise), size=n)]
        near = np.clip(P + rng.normal(size=P.shape) * sig[:, None] * half, lo, hi)
        return RegionData(box, P, near)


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
def fit_mmps_constraint(name: str, G: Constraint, space: Space, lo, hi, data: RegionData, calib: RegionData,
                        counts: tuple[int, int], boundary: bool, ff_target: float = 0.04, clip: float = 2.0,
                        rounds: int = 3, seed: int = 0, n_restarts: int = 10) -> MmpsConstraint:
    """RMP (``boundary=False``) or BMP (``boundary=True``), calibrated; see the module docstring."""
    Z = np.vstack([data.boundary, data.near]) if boundary else data.box
    t = np.nan_to_num(G(Z), nan=clip, posinf=clip).clip(0, clip)
    w = np.ones(len(Z))
    reg = MmpsRegressor(*counts, n_restarts=n_restarts, random_state=seed, space=space)
    for _ in range(rounds if boundary else 1):
        reg.fit(Z, t, sample_weight=w)
        wrong = (reg.predict(Z) <= 1) != (t <= 1)
        w = np.where(wrong, 2 * w, w)
    k = reg.kripfganz_
    tau = _calibrated(lambda X: k.evaluate(X), G, calib, ff_target)
    shifted = Kripfganz(ModeSet(space, k.plus.A, k.plus.b + (1.0 - tau)), k.minus)
    lower = min(0.0, float(np.floor(shifted.bounds(lo, hi)[0])))
    return MmpsConstraint(name, shifted, lo=lower, hi=1.0, source="fit")


def _calibrated(score, G: Constraint, calib: RegionData, ff_target: float) -> float:
    """Threshold meeting the budget on both the random and the near-boundary calibration points."""
    taus = []
    for Z in (calib.box, calib.near):
        taus.append(threshold(score(Z), feasible(G, Z), ff_target))
    return min(taus)


# ----------------------------------------------------------------------------- ellipsoids
def fit_ellipsoid_constraint(name: str, G: Constraint, space: Space, lo, hi, data: RegionData, calib: RegionData,
                             n_e: int, boundary: bool, ff_target: float = 0.04, seed: int = 0,
                             neg_weight: float = 3.0) -> EllipsoidConstraint:
    """REL (``boundary=False``) or BEL (``boundary=True``), shrunk to the budget."""
    sc = BoxScaler(np.asarray(lo, float), np.asarray(hi, float))
    rng = np.random.default_rng(seed)
    if boundary:
        C, Q = _bel(G, sc, data, n_e, rng, neg_weight)
    else:
        C, Q = _rel(G, sc, data, n_e, rng)
    # back to original units: (s - c)'Q(s - c) with s = (z - m)/h  ->  (z - z_c)' D Q D (z - z_c)
    D = 1.0 / sc.half
    centres = sc.from_unit(C)
    Qz = Q * D[None, :, None] * D[None, None, :]
    Qz = _shrink(centres, Qz, G, calib, ff_target)
    return EllipsoidConstraint(name, EllipsoidUnion(space, centres, Qz), source="fit")


def _rel(G, sc: BoxScaler, data: RegionData, n_e: int, rng, max_points: int = 400):
    Z = np.vstack([data.box, data.boundary])
    S = sc.to_unit(Z[feasible(G, Z) | _is_boundary(len(data.box), len(Z))])
    labels = kmeans(S, n_e, rng)
    C, Q = [], []
    for e in range(n_e):
        P = S[labels == e]
        if len(P) <= S.shape[1]:
            continue
        if len(P) > max_points:
            P = P[rng.choice(len(P), max_points, replace=False)]
        c, q = _mvee(P)
        C.append(c)
        Q.append(q)
    return np.array(C), np.array(Q)


def _is_boundary(n_box: int, n: int) -> np.ndarray:
    m = np.zeros(n, dtype=bool)
    m[n_box:] = True
    return m


def _mvee(P: np.ndarray):
    """Minimum-volume ellipsoid ``{s : ||A s + b|| <= 1}`` containing the rows of ``P`` (cvxpy log_det)."""
    import cvxpy as cp

    n = P.shape[1]
    A = cp.Variable((n, n), PSD=True)
    b = cp.Variable(n)
    cons = [cp.norm(P @ A + np.ones((len(P), 1)) @ cp.reshape(b, (1, n), order="C"), axis=1) <= 1]
    prob = cp.Problem(cp.Maximize(cp.log_det(A)), cons)
    _solve(prob)
    Av = 0.5 * (A.value + A.value.T)
    return -np.linalg.solve(Av, b.value), Av @ Av


def _bel(G, sc: BoxScaler, data: RegionData, n_e: int, rng, neg_weight: float):
    import cvxpy as cp

    B = sc.to_unit(data.boundary)
    N = sc.to_unit(data.near)
    okN = feasible(G, data.near)
    pos_all, neg = N[okN], N[~okN]
    labels = kmeans(B, n_e, rng)
    C = np.array([B[labels == e].mean(axis=0) for e in range(n_e)])
    pos_lab = ((pos_all[:, None, :] - C[None]) ** 2).sum(axis=2).argmin(axis=1)
    n = B.shape[1]
    C_out, Q_out = [], []
    for e in range(n_e):
        pos = np.vstack([pos_all[pos_lab == e], B[labels == e]])
        if len(pos) <= n:
            continue
        Q = cp.Variable((n, n), symmetric=True)
        q, r = cp.Variable(n), cp.Variable()

        def f(X, Q=Q, q=q, r=r):
            K = np.einsum("ni,nj->nij", X, X).reshape(len(X), -1)
            return K @ cp.vec(Q, order="C") + X @ q + r

        loss = cp.sum(cp.pos(1 + f(pos))) / len(pos) + neg_weight * cp.sum(cp.pos(1 - f(neg))) / len(neg)
        prob = cp.Problem(cp.Minimize(loss + 1e-4 * cp.sum_squares(cp.vec(Q, order="C"))),
                          [Q >> 1e-3 * np.eye(n)])
        _solve(prob)
        Qv, qv, rv = 0.5 * (Q.value + Q.value.T), q.value, float(r.value)
        c = -0.5 * np.linalg.solve(Qv, qv)
        rho = float(c @ Qv @ c - rv)
        if rho > 1e-9:
            C_out.append(c)
            Q_out.append(Qv / rho)
    if not C_out:
        raise MmpsError("BEL: no ellipsoid separates the feasible from the infeasible boundary samples")
    return np.array(C_out), np.array(Q_out)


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


def _shrink(centres, Q, G, calib: RegionData, ff_target: float):
    """Scale each ``Q_e`` (shrink the ellipsoid) to meet the budget inside it, then the union jointly."""
    Z = np.vstack([calib.box, calib.near])
    truth = feasible(G, Z)
    Q = Q.copy()
    for e in range(len(Q)):
        D = Z - centres[e]
        d = np.einsum("ni,ij,nj->n", D, Q[e], D)
        tau = min(1.0, threshold(d, truth, ff_target))
        Q[e] = Q[e] / max(tau, 1e-6)
    for _ in range(50):
        u = EllipsoidUnion(Space.of([f"z{i}" for i in range(Z.shape[1])]), centres, Q)
        worst = 0.0
        for X in (calib.box, calib.near):
            worst = max(worst, rates(u.contains(X), feasible(G, X))["false_feasible"])
        if worst <= ff_target:
            break
        Q = Q * 1.05
    return Q
