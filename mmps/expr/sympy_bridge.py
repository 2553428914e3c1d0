"""Conversion of MMPS trees to and from sympy.

sympy's ``Max``/``Min`` store their arguments as a set and rewrite trees when evaluated, so trees
are built with ``evaluate=False`` and, coming back, arguments are taken in sympy's canonical sort
order (deterministic, though not necessarily the order they were written in).
"""

from __future__ import annotations

import math

import sympy as sp

from mmps.errors import ExprError
from mmps.expr.affine import Space
from mmps.expr.tree import Leaf, Max, Min, Node, Scale, Sum, add, affine, maximum, minimum, scale


def symbols(space: Space) -> list[sp.Symbol]:
    return [sp.Symbol(n, real=True) for n in space.names]


def to_sympy(node: Node) -> sp.Expr:
    """The sympy expression of an MMPS tree, with ``Max``/``Min`` unevaluated."""
    syms = symbols(node.space)

    def go(n: Node) -> sp.Expr:
        if isinstance(n, Leaf):
            a = n.affine
            terms = [sp.Float(c) * s if c != int(c) else sp.Integer(int(c)) * s
                     for c, s in zip(a.coef, syms, strict=False) if c != 0]
            const = sp.Integer(int(a.const)) if float(a.const).is_integer() else sp.Float(a.const)
            return sp.Add(*terms, const, evaluate=False) if terms else const
        if isinstance(n, Max):
            return sp.Max(*(go(c) for c in n.children), evaluate=False)
        if isinstance(n, Min):
            return sp.Min(*(go(c) for c in n.children), evaluate=False)
        if isinstance(n, Sum):
            return sp.Add(*(go(c) for c in n.children), evaluate=False)
        if isinstance(n, Scale):
            return sp.Mul(sp.Float(n.factor), go(n.child), evaluate=False)
        raise ExprError(f"not an MMPS node: {type(n).__name__}")

    return go(node)


def from_sympy(expr: sp.Basic | str, space: Space) -> Node:
    """An MMPS tree from a sympy expression built of symbols of ``space``, Max, Min, +, constants * .

    Only sympy objects are converted here; a string goes through mmps's whitelist parser
    (:func:`mmps.expr.parse`), never through ``sympify`` (which evaluates Python code)."""
    if isinstance(expr, str):
        from mmps.expr.evaluate import to_mmps
        from mmps.expr.parse import parse

        return to_mmps(parse(expr, space.names), space)
    if not isinstance(expr, sp.Basic):
        raise ExprError(f"expected a sympy expression or a string, got {type(expr).__name__}")
    index = {n: i for i, n in enumerate(space.names)}

    def ordered(args):
        return sorted(args, key=sp.default_sort_key)

    def number(e: sp.Expr) -> float:
        v = float(e)
        if not math.isfinite(v):
            raise ExprError(f"not a finite number: {e}")
        return v

    def go(e: sp.Expr) -> Node:
        if e.is_Number:
            return affine(space, [0.0] * space.n, number(e))
        if e.is_Symbol:
            if e.name not in index:
                raise ExprError(f"symbol {e.name!r} is not a variable of {list(space.names)}")
            coef = [0.0] * space.n
            coef[index[e.name]] = 1.0
            return affine(space, coef)
        if isinstance(e, sp.Max):
            return maximum(*(go(a) for a in ordered(e.args)))
        if isinstance(e, sp.Min):
            return minimum(*(go(a) for a in ordered(e.args)))
        if isinstance(e, sp.Add):
            return add(*(go(a) for a in ordered(e.args)))
        if isinstance(e, sp.Mul):
            consts = [a for a in e.args if a.is_Number]
            rest = [a for a in e.args if not a.is_Number]
            if not rest:
                return affine(space, [0.0] * space.n, number(sp.Mul(*consts)))
            if len(rest) != 1:
                raise ExprError(f"not MMPS: {e} is a product of non-constant factors")
            c = number(sp.Mul(*consts)) if consts else 1.0
            return scale(c, go(rest[0]))
        if isinstance(e, sp.Abs):
            inner = go(e.args[0])
            return maximum(inner, scale(-1.0, inner))
        raise ExprError(f"not MMPS: {e} ({type(e).__name__})")

    return go(expr)
