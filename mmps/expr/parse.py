"""A whitelist parser for the expressions written in specs.

Text is tokenized and parsed by Python's ``ast`` module (which only builds a syntax tree; nothing is
evaluated or compiled), after cheap pre-checks on length and nesting depth. The tree is then
walked and every node is checked against a short whitelist; anything else is refused. The result is
our own small immutable IR (:class:`Num`, :class:`Sym`, :class:`Op`), which the back ends evaluate
(numpy, CasADi, sympy) or lower to an MMPS tree. Never ``eval``, never ``sympify``.

Allowed: numbers, declared names, ``+ - * / **`` (the exponent a numeric literal with
``|p| <= MAX_EXPONENT``), unary ``-``/``+``, the functions of :data:`FUNCTIONS`, and comparisons
``< <= > >=`` only as the condition of ``where(cond, a, b)`` (``a`` where ``cond`` holds, else
``b``).
"""

from __future__ import annotations

import ast
import difflib
import math
from collections.abc import Iterable
from dataclasses import dataclass

from mmps.errors import ExprError

MAX_LENGTH = 20_000
MAX_DEPTH = 60
MAX_EXPONENT = 64
MAX_NODES = 20_000

#: function name -> (min args, max args); ``None`` max means any number
FUNCTIONS: dict[str, tuple[int, int | None]] = {
    "max": (2, None),
    "min": (2, None),
    "abs": (1, 1),
    "sqrt": (1, 1),
    "exp": (1, 1),
    "log": (1, 1),
    "sin": (1, 1),
    "cos": (1, 1),
    "tan": (1, 1),
    "atan": (1, 1),
    "atan2": (2, 2),
    "tanh": (1, 1),
    "where": (3, 3),
}
COMPARISONS = {ast.Lt: "lt", ast.LtE: "le", ast.Gt: "gt", ast.GtE: "ge"}
BINARY = {ast.Add: "add", ast.Sub: "sub", ast.Mult: "mul", ast.Div: "div", ast.Pow: "pow"}
CONSTANTS = {"pi": math.pi}


@dataclass(frozen=True)
class Num:
    value: float


@dataclass(frozen=True)
class Sym:
    name: str


@dataclass(frozen=True)
class Op:
    """An operation: ``add sub mul div pow neg``, a function of :data:`FUNCTIONS`, or ``lt le gt ge``."""

    name: str
    args: tuple


Expr = Num | Sym | Op


def parse(text: str, names: Iterable[str] = ()) -> Expr:
    """Parse ``text`` into the IR; every free name must be in ``names`` (or ``pi``).

    Raises :class:`ExprError` with a precise message for anything outside the whitelist.
    """
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise ExprError(f"expected an expression (text or number), got {type(text).__name__}")
    if isinstance(text, (int, float)):
        return Num(_finite(float(text)))
    if len(text) > MAX_LENGTH:
        raise ExprError(f"expression is {len(text)} characters long (limit {MAX_LENGTH})")
    if not text.strip():
        raise ExprError("expression is empty")
    _check_nesting(text)
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise ExprError(f"cannot parse {text!r}: {exc.msg}") from None
    except (RecursionError, MemoryError, ValueError):
        raise ExprError("expression is too deeply nested or malformed") from None
    walker = _Walker(set(names), text)
    return walker.visit(tree.body, 0)


def _check_nesting(text: str) -> None:
    depth = peak = 0
    for ch in text:
        if ch in "([{":
            depth += 1
            peak = max(peak, depth)
        elif ch in ")]}":
            depth -= 1
    if peak > MAX_DEPTH:
        raise ExprError(f"expression nests {peak} levels deep (limit {MAX_DEPTH})")


def _finite(v: float) -> float:
    if not math.isfinite(v):
        raise ExprError(f"numbers must be finite, got {v}")
    return v


class _Walker:
    def __init__(self, names: set[str], text: str):
        self.names = names
        self.text = text
        self.count = 0

    def fail(self, node: ast.AST, what: str) -> ExprError:
        src = ast.get_source_segment(self.text.strip(), node) or type(node).__name__
        return ExprError(f"{what}: {src!r} in {self.text!r}")

    def visit(self, node: ast.AST, depth: int) -> Expr:
        self.count += 1
        if self.count > MAX_NODES or depth > 2 * MAX_DEPTH:
            raise ExprError(f"expression is too large (limit {MAX_NODES} nodes, depth {2 * MAX_DEPTH})")
        if isinstance(node, ast.Constant):
            v = node.value
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise self.fail(node, "only numbers are allowed as constants")
            if isinstance(v, int) and abs(v) > 10**30:
                raise self.fail(node, "integer literal too large")
            return Num(_finite(float(v)))
        if isinstance(node, ast.Name):
            return self.name(node)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            arg = self.visit(node.operand, depth + 1)
            if isinstance(node.op, ast.UAdd):
                return arg
            return Num(-arg.value) if isinstance(arg, Num) else Op("neg", (arg,))
        if isinstance(node, ast.BinOp) and type(node.op) in BINARY:
            return self.binop(node, depth)
        if isinstance(node, ast.Call):
            return self.call(node, depth)
        if isinstance(node, ast.Compare):
            raise self.fail(node, "comparisons are only allowed as the condition of where(cond, a, b)")
        kinds = {ast.Attribute: "attribute access", ast.Subscript: "subscripts", ast.Lambda: "lambdas"}
        what = kinds.get(type(node), f"{type(node).__name__} syntax")
        raise self.fail(node, f"{what} not allowed")

    def name(self, node: ast.Name) -> Expr:
        if node.id in self.names:
            return Sym(node.id)
        if node.id in CONSTANTS:
            return Num(CONSTANTS[node.id])
        if node.id in FUNCTIONS:
            raise self.fail(node, f"{node.id} is a function; call it as {node.id}(...)")
        hint = difflib.get_close_matches(node.id, sorted(self.names | set(CONSTANTS)), n=1, cutoff=0.5)
        tip = f"; did you mean {hint[0]!r}?" if hint else ""
        raise ExprError(f"unknown name {node.id!r} in {self.text!r}{tip}")

    def binop(self, node: ast.BinOp, depth: int) -> Expr:
        left = self.visit(node.left, depth + 1)
        if isinstance(node.op, ast.Pow):
            exponent = self.visit(node.right, depth + 1)
            if not isinstance(exponent, Num):
                raise self.fail(node, "exponents must be numeric literals")
            if abs(exponent.value) > MAX_EXPONENT:
                raise self.fail(node, f"exponent {exponent.value:g} too large (limit {MAX_EXPONENT})")
            return Op("pow", (left, exponent))
        right = self.visit(node.right, depth + 1)
        return Op(BINARY[type(node.op)], (left, right))

    def call(self, node: ast.Call, depth: int) -> Expr:
        if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
            allowed = ", ".join(sorted(FUNCTIONS))
            hint = difflib.get_close_matches(node.func.id, sorted(FUNCTIONS), n=1) if isinstance(
                node.func, ast.Name) else []
            tip = f" (did you mean {hint[0]!r}?)" if hint else ""
            raise self.fail(node, f"only these functions may be called: {allowed}{tip}")
        if node.keywords:
            raise self.fail(node, "keyword arguments not allowed")
        fn = node.func.id
        lo, hi = FUNCTIONS[fn]
        n = len(node.args)
        if n < lo or (hi is not None and n > hi):
            want = f"{lo}" if lo == hi else f"at least {lo}" if hi is None else f"{lo} to {hi}"
            raise self.fail(node, f"{fn} takes {want} arguments, got {n}")
        if fn == "where":
            cond = self.condition(node.args[0], depth + 1)
            return Op("where", (cond, self.visit(node.args[1], depth + 1), self.visit(node.args[2], depth + 1)))
        return Op(fn, tuple(self.visit(a, depth + 1) for a in node.args))

    def condition(self, node: ast.AST, depth: int) -> Expr:
        if not isinstance(node, ast.Compare) or len(node.ops) != 1 or type(node.ops[0]) not in COMPARISONS:
            raise self.fail(node, "the condition of where must be one comparison a < b, <=, > or >=")
        return Op(COMPARISONS[type(node.ops[0])], (self.visit(node.left, depth + 1),
                                                   self.visit(node.comparators[0], depth + 1)))


def free_names(expr: Expr) -> set[str]:
    """The names an expression refers to."""
    if isinstance(expr, Sym):
        return {expr.name}
    if isinstance(expr, Op):
        return set().union(*(free_names(a) for a in expr.args))
    return set()


_INFIX = {"add": "+", "sub": "-", "mul": "*", "div": "/", "pow": "**",
          "lt": "<", "le": "<=", "gt": ">", "ge": ">="}


def to_text(expr: Expr) -> str:
    """Canonical, fully parenthesized text of an expression (parses back to the same IR)."""
    if isinstance(expr, Num):
        text = repr(expr.value)
        return f"({text})" if text.startswith("-") else text  # -0.0 too: "-0.0 ** 2" is -(0.0 ** 2)
    if isinstance(expr, Sym):
        return expr.name
    if expr.name == "neg":
        return f"(-{to_text(expr.args[0])})"
    if expr.name in _INFIX:
        return f"({to_text(expr.args[0])} {_INFIX[expr.name]} {to_text(expr.args[1])})"
    return f"{expr.name}(" + ", ".join(to_text(a) for a in expr.args) + ")"
