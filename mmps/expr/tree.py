"""MMPS expression trees: affine leaves combined by ``max``, ``min``, ``+`` and scaling.

A max-min-plus-scaling (MMPS) function is built from affine functions with the operations
``max``, ``min``, addition and multiplication by a scalar, nested to any depth (De Schutter & van den
Boom, 2004). Every such function is continuous and piecewise affine, and conversely.

Nodes are immutable and keep their children in the order they were given (deterministic text,
names and golden files). Evaluation is vectorized: ``node.evaluate(Z)`` takes ``Z`` of shape
``(N, n)`` and returns ``(N,)``.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from functools import reduce

import numpy as np

from mmps.errors import ExprError
from mmps.expr.affine import Affine, Space, format_affine


class Node:
    """Base of MMPS expression nodes."""

    space: Space
    children: tuple[Node, ...] = ()

    # --- construction by operators -----------------------------------------------------------
    def __add__(self, other: Node | float) -> Node:
        return add(self, _lift(other, self.space))

    def __radd__(self, other: float) -> Node:
        return add(_lift(other, self.space), self)

    def __sub__(self, other: Node | float) -> Node:
        return add(self, scale(-1.0, _lift(other, self.space)))

    def __rsub__(self, other: float) -> Node:
        return add(_lift(other, self.space), scale(-1.0, self))

    def __neg__(self) -> Node:
        return scale(-1.0, self)

    def __mul__(self, c: float) -> Node:
        if isinstance(c, Node):
            raise ExprError("an MMPS expression can only be scaled by a constant")
        return scale(float(c), self)

    __rmul__ = __mul__

    # --- queries ------------------------------------------------------------------------------
    def evaluate(self, Z: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def evaluate_point(self, z: Sequence[float]) -> float:
        """Scalar reference evaluation in plain Python floats (an independent path for tests)."""
        raise NotImplementedError

    def bounds(self, lo, hi) -> tuple[float, float]:
        """An interval ``[l, u]`` containing the node's values over the box ``lo <= z <= hi``."""
        raise NotImplementedError

    def walk(self, path: tuple[int, ...] = ()) -> Iterator[tuple[tuple[int, ...], Node]]:
        """Pre-order traversal yielding ``(path, node)``; ``path`` lists child indices from the root."""
        yield path, self
        for i, child in enumerate(self.children):
            yield from child.walk(path + (i,))

    def depth(self) -> int:
        return 1 + max((c.depth() for c in self.children), default=0)

    def active_modes(self, z: Sequence[float]) -> dict[tuple[int, ...], int]:
        """For every ``max``/``min`` node, the index of the child that attains it at ``z``."""
        z = np.asarray(z, dtype=float)[None, :]
        out = {}
        for path, node in self.walk():
            if isinstance(node, (Max, Min)):
                vals = np.array([c.evaluate(z)[0] for c in node.children])
                out[path] = int(vals.argmax() if isinstance(node, Max) else vals.argmin())
        return out


def _lift(value: Node | float, space: Space) -> Node:
    if isinstance(value, Node):
        if value.space != space:
            raise ExprError("cannot combine expressions over different variable spaces")
        return value
    return Leaf(Affine.constant(space, float(value)))


@dataclass(frozen=True, eq=False)
class Leaf(Node):
    """An affine function ``a . z + b``."""

    affine: Affine

    @property
    def space(self) -> Space:  # type: ignore[override]
        return self.affine.space

    def evaluate(self, Z):
        return self.affine(np.atleast_2d(Z))

    def evaluate_point(self, z):
        return float(sum(float(a) * float(v) for a, v in zip(self.affine.coef, z, strict=False)) + self.affine.const)

    def bounds(self, lo, hi):
        return self.affine.bounds(lo, hi)

    def __str__(self) -> str:
        return format_affine(self.space, self.affine.coef, self.affine.const)


@dataclass(frozen=True, eq=False)
class _Nary(Node):
    children: tuple[Node, ...]

    def __post_init__(self) -> None:
        if not self.children:
            raise ExprError(f"{type(self).__name__.lower()} needs at least one argument")
        space = self.children[0].space
        if any(c.space != space for c in self.children):
            raise ExprError("cannot combine expressions over different variable spaces")

    @property
    def space(self) -> Space:  # type: ignore[override]
        return self.children[0].space


class Max(_Nary):
    """``max(f_1, ..., f_k)``."""

    def evaluate(self, Z):
        return reduce(np.maximum, (c.evaluate(Z) for c in self.children))

    def evaluate_point(self, z):
        return max(c.evaluate_point(z) for c in self.children)

    def bounds(self, lo, hi):
        bs = [c.bounds(lo, hi) for c in self.children]
        return max(b[0] for b in bs), max(b[1] for b in bs)

    def __str__(self) -> str:
        return "max(" + ", ".join(str(c) for c in self.children) + ")"


class Min(_Nary):
    """``min(f_1, ..., f_k)``."""

    def evaluate(self, Z):
        return reduce(np.minimum, (c.evaluate(Z) for c in self.children))

    def evaluate_point(self, z):
        return min(c.evaluate_point(z) for c in self.children)

    def bounds(self, lo, hi):
        bs = [c.bounds(lo, hi) for c in self.children]
        return min(b[0] for b in bs), min(b[1] for b in bs)

    def __str__(self) -> str:
        return "min(" + ", ".join(str(c) for c in self.children) + ")"


class Sum(_Nary):
    """``f_1 + ... + f_k``."""

    def evaluate(self, Z):
        return reduce(np.add, (c.evaluate(Z) for c in self.children))

    def evaluate_point(self, z):
        return sum(c.evaluate_point(z) for c in self.children)

    def bounds(self, lo, hi):
        bs = [c.bounds(lo, hi) for c in self.children]
        return sum(b[0] for b in bs), sum(b[1] for b in bs)

    def __str__(self) -> str:
        return "(" + " + ".join(str(c) for c in self.children) + ")"


@dataclass(frozen=True, eq=False)
class Scale(Node):
    """``c * f`` for a constant ``c``."""

    factor: float
    child: Node

    @property
    def space(self) -> Space:  # type: ignore[override]
        return self.child.space

    @property
    def children(self) -> tuple[Node, ...]:  # type: ignore[override]
        return (self.child,)

    def evaluate(self, Z):
        return self.factor * self.child.evaluate(Z)

    def evaluate_point(self, z):
        return self.factor * self.child.evaluate_point(z)

    def bounds(self, lo, hi):
        a, b = self.child.bounds(lo, hi)
        return (self.factor * a, self.factor * b) if self.factor >= 0 else (self.factor * b, self.factor * a)

    def __str__(self) -> str:
        child = f"({self.child})" if isinstance(self.child, Leaf) else str(self.child)
        return f"{self.factor!r}*{child}"


# --- smart constructors: fold affine parts so trees stay small ----------------------------------
def add(*terms: Node) -> Node:
    """Sum, merging affine leaves into one leaf (placed last)."""
    flat: list[Node] = []
    for t in terms:
        flat.extend(t.children if isinstance(t, Sum) else (t,))
    leaves = [t for t in flat if isinstance(t, Leaf)]
    rest = [t for t in flat if not isinstance(t, Leaf)]
    if leaves:
        affine = reduce(lambda a, b: a + b, (leaf.affine for leaf in leaves))
        if rest and not affine.coef.any() and affine.const == 0.0:
            return rest[0] if len(rest) == 1 else Sum(tuple(rest))
        rest.append(Leaf(affine))
    return rest[0] if len(rest) == 1 else Sum(tuple(rest))


def scale(c: float, node: Node) -> Node:
    """``c * node``, pushed into leaves and merged with inner scalings."""
    if not np.isfinite(c):
        raise ExprError(f"scaling factor must be finite, got {c}")
    if c == 1.0:
        return node
    if isinstance(node, Leaf):
        return Leaf(node.affine.scale(c))
    if isinstance(node, Scale):
        return scale(c * node.factor, node.child)
    return Scale(c, node)


def maximum(*args: Node) -> Node:
    return args[0] if len(args) == 1 else Max(tuple(args))


def minimum(*args: Node) -> Node:
    return args[0] if len(args) == 1 else Min(tuple(args))


def affine(space: Space, coef: Sequence[float], const: float = 0.0) -> Leaf:
    """Leaf ``coef . z + const``."""
    return Leaf(Affine(space, np.asarray(coef, dtype=float), const))


def variables(space: Space) -> list[Leaf]:
    """One leaf per variable of ``space``, in order: ``x, u = variables(Space.of(["x", "u"]))``."""
    return [Leaf(Affine.variable(space, n)) for n in space.names]
