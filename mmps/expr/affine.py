"""Affine maps over an ordered variable vector.

An :class:`Affine` is ``phi(z) = a . z + b`` over a :class:`Space`, the ordered tuple of variable
names ``z = (z_1, ..., z_n)``. A :class:`ModeSet` stacks ``P`` of them, ``phi(z) = A z + b`` with
``A`` of shape ``(P, n)``: the affine *modes* of one ``max`` of a Kripfganz form.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from mmps.errors import ExprError


@dataclass(frozen=True)
class Space:
    """An ordered set of variable names; ``z[i]`` is the variable ``names[i]``."""

    names: tuple[str, ...]

    def __post_init__(self) -> None:
        if len(set(self.names)) != len(self.names):
            dup = sorted({n for n in self.names if self.names.count(n) > 1})
            raise ExprError(f"variable names must be unique, got duplicates {dup}")

    @classmethod
    def of(cls, names: Sequence[str]) -> Space:
        return cls(tuple(names))

    @property
    def n(self) -> int:
        return len(self.names)

    def index(self, name: str) -> int:
        try:
            return self.names.index(name)
        except ValueError:
            raise ExprError(f"unknown variable {name!r}; the space has {list(self.names)}") from None

    def __len__(self) -> int:
        return len(self.names)

    def __iter__(self):
        return iter(self.names)


@dataclass(frozen=True, eq=False)
class Affine:
    """``phi(z) = coef . z + const`` over ``space``."""

    space: Space
    coef: np.ndarray
    const: float

    def __post_init__(self) -> None:
        coef = np.asarray(self.coef, dtype=float).reshape(-1)
        if coef.shape != (self.space.n,):
            raise ExprError(f"affine coefficients must have length {self.space.n}, got {coef.shape}")
        if not (np.all(np.isfinite(coef)) and np.isfinite(self.const)):
            raise ExprError("affine coefficients must be finite")
        coef.setflags(write=False)
        object.__setattr__(self, "coef", coef)
        object.__setattr__(self, "const", float(self.const))

    @classmethod
    def constant(cls, space: Space, value: float) -> Affine:
        return cls(space, np.zeros(space.n), value)

    @classmethod
    def variable(cls, space: Space, name: str) -> Affine:
        coef = np.zeros(space.n)
        coef[space.index(name)] = 1.0
        return cls(space, coef, 0.0)

    def __add__(self, other: Affine) -> Affine:
        return Affine(self.space, self.coef + other.coef, self.const + other.const)

    def scale(self, c: float) -> Affine:
        return Affine(self.space, c * self.coef, c * self.const)

    def __call__(self, Z: np.ndarray) -> np.ndarray:
        """Values at the rows of ``Z`` (shape ``(N, n)`` or ``(n,)``)."""
        return np.asarray(Z, dtype=float) @ self.coef + self.const

    def bounds(self, lo: np.ndarray, hi: np.ndarray) -> tuple[float, float]:
        """Exact range over the box ``lo <= z <= hi``: ``b + sum_i min/max(a_i lo_i, a_i hi_i)``."""
        lb, ub = box_range(self.coef[None, :], np.array([self.const]), lo, hi)
        return float(lb[0]), float(ub[0])

    def __repr__(self) -> str:
        return f"Affine({format_affine(self.space, self.coef, self.const)})"


def box_range(A: np.ndarray, b: np.ndarray, lo, hi) -> tuple[np.ndarray, np.ndarray]:
    """Exact ranges of the affine rows ``A z + b`` over the box(es) ``[lo, hi]``:
    ``b + sum_j min/max(a_j lo_j, a_j hi_j)``, a zero coefficient contributing 0 even over an
    infinite bound.

    ``A`` has shape ``(..., n)``; ``lo``/``hi`` shape ``(n,)`` or ``(K, n)`` (then the result gets a
    leading axis ``K``)."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    A = np.asarray(A, dtype=float)
    if lo.ndim == 2:
        shape = (lo.shape[0],) + (1,) * (A.ndim - 1) + (lo.shape[1],)
        A, lo, hi = A[None], lo.reshape(shape), hi.reshape(shape)
    with np.errstate(invalid="ignore"):
        p, q = A * lo, A * hi
    p = np.where(A == 0, 0.0, p)
    q = np.where(A == 0, 0.0, q)
    return b + np.minimum(p, q).sum(axis=-1), b + np.maximum(p, q).sum(axis=-1)


@dataclass(frozen=True, eq=False)
class ModeSet:
    """``P`` affine modes ``phi(z) = A z + b``, ``A`` of shape ``(P, n)``, in a fixed order."""

    space: Space
    A: np.ndarray
    b: np.ndarray

    def __post_init__(self) -> None:
        A = np.atleast_2d(np.asarray(self.A, dtype=float))
        b = np.asarray(self.b, dtype=float).reshape(-1)
        if A.shape != (b.size, self.space.n):
            raise ExprError(f"mode matrix must be ({b.size}, {self.space.n}), got {A.shape}")
        if b.size == 0:
            raise ExprError("a max needs at least one mode")
        if not (np.all(np.isfinite(A)) and np.all(np.isfinite(b))):
            raise ExprError("mode coefficients must be finite")
        A.setflags(write=False)
        b.setflags(write=False)
        object.__setattr__(self, "A", A)
        object.__setattr__(self, "b", b)

    @classmethod
    def of(cls, modes: Sequence[Affine]) -> ModeSet:
        space = modes[0].space
        return cls(space, np.array([m.coef for m in modes]), np.array([m.const for m in modes]))

    @property
    def count(self) -> int:
        return self.b.size

    def mode(self, i: int) -> Affine:
        return Affine(self.space, self.A[i], self.b[i])

    def values(self, Z: np.ndarray) -> np.ndarray:
        """All mode values, shape ``(N, P)`` for ``Z`` of shape ``(N, n)``."""
        return np.atleast_2d(np.asarray(Z, dtype=float)) @ self.A.T + self.b

    def max(self, Z: np.ndarray) -> np.ndarray:
        return self.values(Z).max(axis=1)

    def active(self, Z: np.ndarray) -> np.ndarray:
        """Index of the maximizing mode at each point (the first one on ties)."""
        return self.values(Z).argmax(axis=1)

    def mode_bounds(self, lo, hi) -> tuple[np.ndarray, np.ndarray]:
        """Exact per-mode ranges over the box, each of shape ``(P,)``."""
        return box_range(self.A, self.b, lo, hi)

    def max_bounds(self, lo, hi) -> tuple[float, float]:
        """Interval bound of ``max_i phi_i`` over the box: ``[max_i lb_i, max_i ub_i]``."""
        lb, ub = self.mode_bounds(lo, hi)
        return float(lb.max()), float(ub.max())

    def minkowski(self, other: ModeSet) -> ModeSet:
        """All pairwise sums: ``max(A) + max(B) = max_{i,j}(a_i + b_j)``, in row-major order."""
        A = (self.A[:, None, :] + other.A[None, :, :]).reshape(-1, self.space.n)
        b = (self.b[:, None] + other.b[None, :]).reshape(-1)
        return ModeSet(self.space, A, b)

    def scale(self, c: float) -> ModeSet:
        return ModeSet(self.space, c * self.A, c * self.b)

    def stack(self, other: ModeSet) -> ModeSet:
        return ModeSet(self.space, np.vstack([self.A, other.A]), np.concatenate([self.b, other.b]))

    def __repr__(self) -> str:
        rows = ", ".join(format_affine(self.space, a, c) for a, c in zip(self.A, self.b, strict=False))
        return f"ModeSet[{self.count}]({rows})"


def format_affine(space: Space, coef: np.ndarray, const: float) -> str:
    """Deterministic text of an affine map, e.g. ``2*x - u + 1``."""
    terms = []
    for name, a in zip(space.names, coef, strict=False):
        if a == 0:
            continue
        mag = abs(a)
        body = name if mag == 1 else f"{_num(mag)}*{name}"
        terms.append(("-" if a < 0 else "+", body))
    if const != 0 or not terms:
        terms.append(("-" if const < 0 else "+", _num(abs(const))))
    sign, body = terms[0]
    text = ("-" if sign == "-" else "") + body
    for sign, body in terms[1:]:
        text += f" {sign} {body}"
    return text


def _num(v: float) -> str:
    return repr(int(v)) if float(v).is_integer() and abs(v) < 1e15 else repr(float(v))
