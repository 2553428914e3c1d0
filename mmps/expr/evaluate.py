"""Evaluate parsed expressions with a numeric back end, or lower them to MMPS trees.

A back end is a table ``op name -> callable``; the same IR evaluates with numpy (vectorized over
many points), CasADi (symbolic, with derivatives) or sympy. ``where(c, a, b)`` maps to
``numpy.where`` / ``casadi.if_else`` / ``sympy.Piecewise``.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Mapping
from functools import reduce
from typing import Any

import numpy as np

from mmps.errors import ExprError
from mmps.expr.affine import Affine, Space
from mmps.expr.parse import Expr, Num, Op, Sym, free_names, to_text
from mmps.expr.tree import Leaf, Node, add, maximum, minimum, scale

Backend = Mapping[str, Callable[..., Any]]

_ARITH = {
    "add": operator.add, "sub": operator.sub, "mul": operator.mul, "div": operator.truediv,
    "pow": operator.pow, "neg": operator.neg,
    "lt": operator.lt, "le": operator.le, "gt": operator.gt, "ge": operator.ge,
}

NUMPY: Backend = {
    **_ARITH,
    "max": lambda *a: reduce(np.maximum, a), "min": lambda *a: reduce(np.minimum, a),
    "abs": np.abs, "sqrt": np.sqrt, "exp": np.exp, "log": np.log, "sin": np.sin, "cos": np.cos,
    "tan": np.tan, "atan": np.arctan, "atan2": np.arctan2, "tanh": np.tanh,
    "where": np.where,
}


def casadi_backend() -> Backend:
    """The CasADi table (imported lazily: casadi is only needed for NLP forms)."""
    import casadi as ca

    return {
        **_ARITH,
        "max": lambda *a: reduce(ca.fmax, a), "min": lambda *a: reduce(ca.fmin, a),
        "abs": ca.fabs, "sqrt": ca.sqrt, "exp": ca.exp, "log": ca.log, "sin": ca.sin, "cos": ca.cos,
        "tan": ca.tan, "atan": ca.atan, "atan2": ca.atan2, "tanh": ca.tanh,
        "where": lambda c, a, b: ca.if_else(c, a, b),
    }


def sympy_backend() -> Backend:
    """The sympy table; ``Max``/``Min`` are built with ``evaluate=False`` to keep the tree."""
    import sympy as sp

    return {
        **_ARITH,
        "max": lambda *a: sp.Max(*a, evaluate=False), "min": lambda *a: sp.Min(*a, evaluate=False),
        "abs": sp.Abs, "sqrt": sp.sqrt, "exp": sp.exp, "log": sp.log, "sin": sp.sin, "cos": sp.cos,
        "tan": sp.tan, "atan": sp.atan, "atan2": sp.atan2, "tanh": sp.tanh,
        "where": lambda c, a, b: sp.Piecewise((a, c), (b, True)),
    }


def evaluate(expr: Expr, env: Mapping[str, Any], backend: Backend = NUMPY) -> Any:
    """Value of ``expr`` with names bound by ``env`` (numbers, arrays or symbols)."""
    if isinstance(expr, Num):
        return expr.value
    if isinstance(expr, Sym):
        try:
            return env[expr.name]
        except KeyError:
            raise ExprError(f"no value for {expr.name!r}") from None
    args = [evaluate(a, env, backend) for a in expr.args]
    return backend[expr.name](*args)


def substitute(expr: Expr, definitions: Mapping[str, Expr]) -> Expr:
    """Replace names bound in ``definitions`` by their expressions, recursively."""
    if isinstance(expr, Sym) and expr.name in definitions:
        return substitute(definitions[expr.name], definitions)
    if isinstance(expr, Op):
        return Op(expr.name, tuple(substitute(a, definitions) for a in expr.args))
    return expr


def to_mmps(expr: Expr, space: Space, constants: Mapping[str, float] | None = None) -> Node:
    """Lower an expression to an MMPS tree over ``space``.

    Names in ``space`` are variables; names in ``constants`` are numbers. Allowed: ``+``, ``-``,
    ``max``, ``min``, ``abs`` (``abs(f) = max(f, -f)``), products and quotients where one side is
    constant, and anything constant. Any other use of a variable is refused as not MMPS.
    """
    constants = constants or {}
    return _Lower(space, constants, expr).lower(expr)


class _Lower:
    def __init__(self, space: Space, constants: Mapping[str, float], root: Expr):
        self.space, self.constants, self.root = space, constants, root

    def constant(self, expr: Expr) -> float | None:
        if free_names(expr) & set(self.space.names):
            return None
        try:
            with np.errstate(all="raise"):
                return float(evaluate(expr, self.constants))
        except (OverflowError, ZeroDivisionError, FloatingPointError, ValueError) as exc:
            raise self.fail(expr, f"cannot be evaluated as a constant ({exc})") from None

    def fail(self, expr: Expr, why: str) -> ExprError:
        return ExprError(f"not an MMPS expression: {to_text(expr)} {why} (in {to_text(self.root)})")

    def lower(self, expr: Expr) -> Node:
        c = self.constant(expr)
        if c is not None:
            if not np.isfinite(c):
                raise self.fail(expr, "evaluates to a non-finite constant")
            return Leaf(Affine.constant(self.space, c))
        if isinstance(expr, Sym):
            return Leaf(Affine.variable(self.space, expr.name))
        name, args = expr.name, expr.args
        if name in ("add", "sub"):
            left, right = self.lower(args[0]), self.lower(args[1])
            return add(left, right if name == "add" else scale(-1.0, right))
        if name == "neg":
            return scale(-1.0, self.lower(args[0]))
        if name == "mul":
            ca, cb = self.constant(args[0]), self.constant(args[1])
            if ca is None and cb is None:
                raise self.fail(expr, "multiplies two expressions of the variables; MMPS only scales by constants")
            return scale(ca, self.lower(args[1])) if ca is not None else scale(cb, self.lower(args[0]))
        if name == "div":
            cb = self.constant(args[1])
            if cb is None or cb == 0:
                raise self.fail(expr, "divides by an expression of the variables (or by zero)")
            return scale(1.0 / cb, self.lower(args[0]))
        if name == "max":
            return maximum(*(self.lower(a) for a in args))
        if name == "min":
            return minimum(*(self.lower(a) for a in args))
        if name == "abs":
            inner = self.lower(args[0])
            return maximum(inner, scale(-1.0, inner))
        raise self.fail(expr, f"uses {name}, which is not max-min-plus-scaling")
