"""Kripfganz normal form ``f(z) = max_i(phi+_i(z)) - max_j(phi-_j(z))`` of MMPS functions.

Every MMPS function is a difference of two convex piecewise-affine functions (Kripfganz &
Schulze, 1987). The conversion is exact and structural, bottom-up, each node mapped to a pair
``(P, M)`` of mode sets with value ``max(P) - max(M)``:

- leaf ``a``:            ``({a}, {0})``
- ``f + g``:             ``(P_f (+) P_g, M_f (+) M_g)``  with ``(+)`` the Minkowski sum of modes,
                          since ``max(A) + max(B) = max_{i,j}(a_i + b_j)``
- ``c f``, ``c >= 0``:   ``(c P, c M)``;  ``c < 0``: ``(|c| M, |c| P)``
- ``max_k f_k``:         ``(U_k (P_k (+) sum_{l != k} M_l),  sum_l M_l)``, since
                          ``max_k (p_k - m_k) = max_k (p_k + sum_{l != k} m_l) - sum_l m_l``
- ``min_k f_k``:         ``-max_k(-f_k)``.

Pruning keeps the value exact: duplicate modes are merged, and a mode that is never strictly
larger than all others (over all of R^n for equal slopes, or over a box by an LP) is dropped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmps.errors import ExprError
from mmps.expr.affine import ModeSet, Space, box_range
from mmps.expr.tree import Leaf, Max, Min, Node, Scale, Sum, add, affine, maximum, scale

#: Refuse conversions that would create more modes than this in one max (Minkowski sums grow
#: multiplicatively); such functions are far beyond what a MILP can take anyway.
MAX_MODES = 4096


@dataclass(frozen=True, eq=False)
class Kripfganz:
    """``f(z) = max(plus(z)) - max(minus(z))`` with ``P+ = plus.count``, ``P- = minus.count``."""

    plus: ModeSet
    minus: ModeSet

    def __post_init__(self) -> None:
        if self.plus.space != self.minus.space:
            raise ExprError("the + and - modes of a Kripfganz form must share one variable space")

    @property
    def space(self) -> Space:
        return self.plus.space

    @property
    def counts(self) -> tuple[int, int]:
        """``(P+, P-)``: the number of modes of each max (one binary each in the MILP)."""
        return self.plus.count, self.minus.count

    def evaluate(self, Z: np.ndarray) -> np.ndarray:
        return self.plus.max(Z) - self.minus.max(Z)

    def active(self, Z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Indices of the active ``+`` and ``-`` modes at each point."""
        return self.plus.active(Z), self.minus.active(Z)

    def bounds(self, lo, hi) -> tuple[float, float]:
        pl, pu = self.plus.max_bounds(lo, hi)
        ml, mu = self.minus.max_bounds(lo, hi)
        return pl - mu, pu - ml

    def prune(self, lo=None, hi=None) -> Kripfganz:
        """Drop duplicate and dominated modes (over the box ``[lo, hi]`` when given)."""
        return Kripfganz(prune_modes(self.plus, lo, hi), prune_modes(self.minus, lo, hi))

    def padded(self, plus: int, minus: int, lo, hi) -> Kripfganz:
        """The same function with ``plus`` / ``minus`` modes (at least its own counts; ``lo``, ``hi``: the box of
        its space): each side filled up with copies of its first mode lowered by more than that mode's range over
        the box, so a copy is below the first mode everywhere in it and never the max (its binary then fixed by
        any interval tightening). A family's members share one MILP layout this way (``hybrid.models``)."""
        return Kripfganz(pad_modes(self.plus, plus, lo, hi), pad_modes(self.minus, minus, lo, hi))

    def to_tree(self) -> Node:
        """The equivalent expression tree ``max(plus) - max(minus)``."""
        def side(ms: ModeSet) -> Node:
            return maximum(*(affine(ms.space, ms.A[i], ms.b[i]) for i in range(ms.count)))
        return add(side(self.plus), scale(-1.0, side(self.minus)))

    def __str__(self) -> str:
        return str(self.to_tree())


def to_kripfganz(node: Node, lo=None, hi=None) -> Kripfganz:
    """Exact Kripfganz form of an MMPS tree, pruned (over the box ``[lo, hi]`` when given)."""
    plus, minus = _convert(node)
    return Kripfganz(plus, minus).prune(lo, hi)


def _zero(space: Space) -> ModeSet:
    return ModeSet(space, np.zeros((1, space.n)), np.zeros(1))


def _is_zero(ms: ModeSet) -> bool:
    return ms.count == 1 and not ms.A.any() and ms.b[0] == 0.0


def _sum_or(a: ModeSet | None, b: ModeSet | None) -> ModeSet | None:
    """Minkowski sum where ``None`` and the zero mode ``{0}`` are the identity."""
    if a is None or _is_zero(a):
        return b if b is not None else a
    if b is None or _is_zero(b):
        return a
    return _checked_sum(a, b)


def _checked_sum(a: ModeSet, b: ModeSet) -> ModeSet:
    if a.count * b.count > MAX_MODES:
        raise ExprError(
            f"the Kripfganz form would need {a.count * b.count} modes in one max (limit {MAX_MODES}); "
            "simplify the expression or write it in Kripfganz form directly"
        )
    return prune_modes(a.minkowski(b))


def _convert(node: Node) -> tuple[ModeSet, ModeSet]:
    space = node.space
    if isinstance(node, Leaf):
        a = node.affine
        return ModeSet(space, a.coef[None, :], np.array([a.const])), _zero(space)
    if isinstance(node, Scale):
        p, m = _convert(node.child)
        c = node.factor
        return (p.scale(c), m.scale(c)) if c >= 0 else (m.scale(-c), p.scale(-c))
    if isinstance(node, Sum):
        parts = [_convert(c) for c in node.children]
        p, m = parts[0]
        for q, n in parts[1:]:
            p, m = _checked_sum(p, q), _checked_sum(m, n)
        return p, m
    if isinstance(node, Max):
        parts = [_convert(c) for c in node.children]
        K = len(parts)
        # sum_{l != k} M_l for every k from prefix and suffix sums: O(K) Minkowski sums, not O(K^2)
        prefix: list[ModeSet | None] = [None]
        for _, n in parts:
            prefix.append(_sum_or(prefix[-1], n))
        suffix: list[ModeSet | None] = [None] * (K + 1)
        for k in range(K - 1, -1, -1):
            suffix[k] = _sum_or(parts[k][1], suffix[k + 1])
        terms = []
        for k, (p, _) in enumerate(parts):
            others = _sum_or(prefix[k], suffix[k + 1])
            terms.append(p if others is None else _checked_sum(p, others))
        if sum(t.count for t in terms) > 16 * MAX_MODES:
            raise ExprError(f"the Kripfganz form would need more than {16 * MAX_MODES} modes in one max "
                            f"(limit {MAX_MODES} after pruning); simplify the expression")
        plus = terms[0]
        for t in terms[1:]:
            plus = plus.stack(t)
        return prune_modes(plus), prefix[K]
    if isinstance(node, Min):
        neg = Max(tuple(scale(-1.0, c) for c in node.children))
        p, m = _convert(neg)
        return m, p
    raise ExprError(f"not an MMPS node: {type(node).__name__}")


def pad_modes(ms: ModeSet, count: int, lo, hi) -> ModeSet:
    """``ms`` with ``count`` modes: copies of mode 0 lowered by ``ub_0 - lb_0 + 1`` (its range over the box plus
    one) appended, which leaves ``max`` unchanged on the box (:meth:`Kripfganz.padded`)."""
    if count < ms.count:
        raise ExprError(f"cannot pad {ms.count} modes down to {count}")
    if count == ms.count:
        return ms
    lb, ub = box_range(ms.A[:1], ms.b[:1], lo, hi)
    drop = float(ub[0] - lb[0]) + 1.0
    if not np.isfinite(drop):
        raise ExprError("padding needs a finite box for the variables of the modes")
    extra = count - ms.count
    return ModeSet(ms.space, np.vstack([ms.A, np.repeat(ms.A[:1], extra, 0)]),
                   np.concatenate([ms.b, np.full(extra, ms.b[0] - drop)]))


def prune_modes(ms: ModeSet, lo=None, hi=None, tol: float = 1e-12) -> ModeSet:
    """Remove modes that never attain the max alone; the max's value is unchanged.

    Without a box: exact duplicates and modes with the same slope and a lower offset. With a box:
    also every mode ``i`` with ``max_z (phi_i(z) - max_{j != i} phi_j(z)) <= 0`` over the box,
    decided by the LP ``max t s.t. phi_i(z) >= phi_j(z) + t  (j != i), lo <= z <= hi``.
    """
    A, b = ms.A, ms.b
    keep: list[int] = []
    # same slope: keep the largest offset (first on ties), in first-appearance order
    best: dict[bytes, int] = {}
    with np.errstate(over="ignore", invalid="ignore"):
        R = np.round(A, 12)
    R = np.where(np.isfinite(R), R, A)  # |a| > ~1e296 overflows when rounded: compare those exactly
    for i in range(ms.count):
        key = R[i].tobytes()
        j = best.get(key)
        if j is None:
            best[key] = i
            keep.append(i)
        elif b[i] > b[j] + tol:
            keep[keep.index(j)] = i
            best[key] = i
    kept = ModeSet(ms.space, A[keep], b[keep])
    if lo is None or hi is None or kept.count == 1:
        return kept
    return _prune_over_box(kept, np.asarray(lo, float), np.asarray(hi, float), tol)


def _prune_over_box(ms: ModeSet, lo: np.ndarray, hi: np.ndarray, tol: float) -> ModeSet:
    from scipy.optimize import linprog

    if not (np.all(np.isfinite(lo)) and np.all(np.isfinite(hi))):
        return ms
    # The decision is invariant under scaling all modes by s > 0; scale the data to O(1) so the LP
    # solver's absolute tolerances are relative to the function (tiny or huge coefficients alike).
    with np.errstate(over="ignore"):
        s = max(np.abs(ms.b).max(), np.abs(ms.A).max() * max(np.abs(lo).max(), np.abs(hi).max()))
    if s == 0 or not np.isfinite(s):  # nothing to prune, or too large to scale: keep all (exact)
        return ms
    A, b = ms.A / s, ms.b / s
    winners = _sample_winners(A, b, lo, hi, tol)
    alive = list(range(ms.count))
    for i in range(ms.count):
        if i in winners:  # strictly the max at a sample point: its LP margin is positive, keep it
            continue
        others = [j for j in alive if j != i]
        if not others:
            break
        # variables (z, t): maximize t  s.t.  (A_j - A_i) z + t <= b_i - b_j
        A_ub = np.hstack([A[others] - A[i], np.ones((len(others), 1))])
        b_ub = b[i] - b[others]
        c = np.zeros(ms.space.n + 1)
        c[-1] = -1.0
        bounds = list(zip(lo, hi, strict=False)) + [(None, None)]
        res = linprog(c, A_ub=A_ub, b_ub=b_ub, bounds=bounds, method="highs",
                      options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10})
        if res.status == 0 and -res.fun <= tol:
            alive.remove(i)
    return ModeSet(ms.space, ms.A[alive], ms.b[alive])


def _sample_winners(A: np.ndarray, b: np.ndarray, lo: np.ndarray, hi: np.ndarray, tol: float) -> set[int]:
    """Modes that are the strict maximum (by more than ``tol``) at some point of the box.

    A cheap pre-filter for the pruning LPs (same result, fewer LPs): the box's vertices (up to 2^10)
    and a fixed pseudo-random sample of its interior.
    """
    n, P = A.shape[1], A.shape[0]
    if P < 2:
        return set(range(P))
    rng = np.random.default_rng(0)
    Z = lo + (hi - lo) * rng.random((min(65536, max(1024, 32 * P)), n))
    if n <= 10:
        corners = (np.arange(2**n)[:, None] >> np.arange(n)[None, :]) & 1
        Z = np.vstack([Z, np.where(corners == 1, hi, lo)])
    won: set[int] = set()
    chunk = max(1, 2_000_000 // P)
    for start in range(0, len(Z), chunk):
        V = Z[start:start + chunk] @ A.T + b
        top2 = np.partition(V, -2, axis=1)[:, -2:]
        strict = top2[:, 1] - top2[:, 0] > tol
        won.update(np.argmax(V[strict], axis=1).tolist())
    return won
