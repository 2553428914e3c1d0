"""Symbolic core: affine maps, MMPS trees, Kripfganz form, ellipsoid unions, the safe parser."""

from mmps.expr.affine import Affine, ModeSet, Space
from mmps.expr.ellipsoid import EllipsoidUnion, check_positive_definite
from mmps.expr.evaluate import NUMPY, casadi_backend, evaluate, substitute, sympy_backend, to_mmps
from mmps.expr.kripfganz import Kripfganz, prune_modes, to_kripfganz
from mmps.expr.parse import FUNCTIONS, Expr, Num, Op, Sym, free_names, parse, to_text
from mmps.expr.tree import Leaf, Max, Min, Node, Scale, Sum, add, affine, maximum, minimum, scale, variables

__all__ = [
    "Affine", "ModeSet", "Space", "EllipsoidUnion", "check_positive_definite", "NUMPY",
    "casadi_backend", "evaluate", "substitute", "sympy_backend", "to_mmps", "Kripfganz",
    "prune_modes", "to_kripfganz", "FUNCTIONS", "Expr", "Num", "Op", "Sym", "free_names", "parse",
    "to_text", "Leaf", "Max", "Min", "Node", "Scale", "Sum", "add", "affine", "maximum", "minimum",
    "scale", "variables",
]
