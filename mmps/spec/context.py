"""What the loader knows while it reads a spec: the names declared so far, parameter values, the box.

:class:`Scope` parses expressions against the declared names (wrapping :class:`ExprError` into a
:class:`SpecError` at the right key path), evaluates constant expressions of the parameters, and lowers
MMPS expressions (with MMPS definitions substituted) to Kripfganz form over the variable box.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from mmps.errors import ExprError
from mmps.expr import Expr, Kripfganz, Space, evaluate, free_names, parse, substitute, to_kripfganz, to_mmps
from mmps.expr.parse import Op, Sym, to_text
from mmps.spec.check import MAX_MAGNITUDE, Where, found

#: Budget of modes over all MMPS *expressions* of one spec, checked before each function is pruned over
#: the box (one small LP per mode that a sample does not already prove alive: the budget bounds a spec's
#: pruning time; measured in docs/spec.md). Mode matrices are not pruned and do not count.
MAX_SPEC_MODES = 100

#: environment variable listing (os.pathsep-separated) folders outside a spec's own that its references may use
ALLOW_ENV = "MMPS_ALLOW_FILES"

KIND_TEXT = {"state": "a state", "input": "an input", "parameter": "a parameter",
             "definition": "a definition", "output": "an output"}


@dataclass
class Scope:
    """Declared names (``name -> kind``) in declaration order, parameter values and the box."""

    base_dir: Path
    #: folders beyond ``base_dir`` that ``file:`` / ``csv:`` references may point into
    allowed: tuple[Path, ...] = ()
    kinds: dict[str, str] = field(default_factory=dict)
    parameters: dict[str, float] = field(default_factory=dict)
    definitions: dict[str, Expr] = field(default_factory=dict)
    space: Space | None = None
    lo: np.ndarray | None = None
    hi: np.ndarray | None = None
    modes_used: int = 0
    #: ``file -> {key path -> line}`` of the spec and every file it references (for error messages)
    lines: dict[str | None, dict[str, int]] = field(default_factory=dict)

    def declare(self, where: Where, name: str, kind: str) -> None:
        where.identifier(name)
        if name in self.kinds:
            raise where.error(f"{name!r} is already declared as {KIND_TEXT[self.kinds[name]]}; names must be unique")
        self.kinds[name] = kind

    # --- expressions -----------------------------------------------------------------------------
    def expression(self, where: Where, value: Any, allowed: Iterable[str], what: str) -> Expr:
        """Parse ``value`` (text or a number); its names must be in ``allowed``.

        Names that exist but are not allowed here get a message saying why (``what`` describes the
        allowed names, e.g. "states, inputs, parameters and earlier definitions").
        """
        if isinstance(value, bool) or not isinstance(value, (str, int, float)):
            raise where.expected("an expression (text or a number)", value)
        allowed = set(allowed)
        try:
            expr = parse(value, set(self.kinds) | allowed)
        except ExprError as exc:
            raise where.error(str(exc)) from None
        bad = sorted(free_names(expr) - allowed)
        if bad:
            kind = KIND_TEXT.get(self.kinds.get(bad[0], ""), "a name")
            raise where.error(f"{bad[0]!r} ({kind}) cannot be used here: only {what}")
        self._finite_constants(where, expr)
        return expr

    def _finite_constants(self, where: Where, expr: Expr) -> None:
        """Refuse a part of ``expr`` made of numbers and parameters only that is not a finite number
        (``1/0``, ``log(0)``), or a division by such a part equal to 0: no model, bound or solver could
        use it, and it would otherwise surface far from the spec. One pass: each largest constant part
        is evaluated once."""
        env = {k: v for k, v in self.parameters.items() if isinstance(v, (int, float))}

        def constant(node: Expr) -> bool:
            if not isinstance(node, Op):
                return not isinstance(node, Sym) or node.name in env
            flags = [constant(a) for a in node.args]
            if all(flags):
                return True
            for arg, flag in zip(node.args, flags, strict=True):
                if flag and isinstance(arg, Op):
                    self.value(where, arg, env)  # refuses inf, nan and arithmetic errors, naming the key
            if node.name == "div" and flags[1] and self.value(where, node.args[1], env) == 0:
                raise where.error(f"divides by {to_text(node.args[1])}, which is 0")
            return False

        if constant(expr) and isinstance(expr, Op):
            self.value(where, expr, env)

    def constant(self, where: Where, value: Any) -> float:
        """A number, or an expression of the parameters evaluated to a finite number."""
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return where.number(value)
        expr = self.expression(where, value, self.parameters, "numbers and parameters (a constant is expected)")
        v = self.value(where, expr, self.parameters)
        if abs(v) > MAX_MAGNITUDE:
            raise where.error(f"expected a number of magnitude at most {MAX_MAGNITUDE:g}, found {v:g}")
        return v

    @staticmethod
    def value(where: Where, expr: Expr, env: dict[str, float]) -> float:
        try:
            with np.errstate(all="raise"):
                v = float(evaluate(expr, env))
        except (ArithmeticError, FloatingPointError, ValueError, ExprError) as exc:
            raise where.error(f"cannot evaluate to a number: {exc}") from None
        if not np.isfinite(v):
            raise where.error(f"evaluates to {v}, expected a finite number")
        return v

    # --- MMPS ------------------------------------------------------------------------------------
    def kripfganz(self, where: Where, value: Any) -> Kripfganz:
        """An MMPS expression over ``z`` (MMPS definitions allowed) in pruned Kripfganz form."""
        assert self.space is not None
        allowed = set(self.space.names) | set(self.parameters) | set(self.definitions)
        expr = self.expression(where, value, allowed, "states, inputs, parameters and (MMPS) definitions")
        return self.lower(where, expr)

    def lower(self, where: Where, expr: Expr) -> Kripfganz:
        """Lower an expression (definitions substituted) to Kripfganz form, pruned over the box."""
        used = [d for d in self.definitions if d in _all_names(expr, self.definitions)]
        full = substitute(expr, self.definitions)
        try:
            tree = to_mmps(full, self.space, self.parameters)
        except ExprError as exc:
            for d in used:
                try:
                    to_mmps(substitute(self.definitions[d], self.definitions), self.space, self.parameters)
                except ExprError:
                    raise where.error(f"uses the definition {d!r}, which is not MMPS "
                                      f"(only max, min, +, - and scaling by constants): {exc}") from None
            raise where.error(str(exc)) from None
        return self.kripfganz_of(where, tree)

    def kripfganz_of(self, where: Where, tree) -> Kripfganz:
        """Kripfganz form of an MMPS tree, counted against :data:`MAX_SPEC_MODES`, pruned over the box."""
        try:
            k = to_kripfganz(tree)
        except ExprError as exc:
            raise where.error(str(exc)) from None
        big = max(np.abs(m).max() for m in (k.plus.A, k.plus.b, k.minus.A, k.minus.b))
        if big > MAX_MAGNITUDE:
            raise where.error(f"the MMPS function has a coefficient of magnitude {big:.3g} "
                              f"(limit {MAX_MAGNITUDE:g}); rescale the variables")
        self.modes_used += k.plus.count + k.minus.count
        if self.modes_used > MAX_SPEC_MODES:
            raise where.error(f"the MMPS expressions of this spec need more than {MAX_SPEC_MODES} modes in total "
                              "(a limit on the work of pruning them); write large functions as mode matrices")
        return k.prune(self.lo, self.hi)

    def file(self, where: Where, value: Any) -> Path:
        """A ``file:`` / ``csv:`` reference: a regular file inside the spec's folder or an allowed folder."""
        name = where.text(value)
        if not name.strip() or "\0" in name:
            raise where.expected("a file path", value)
        path = Path(name)
        path = path if path.is_absolute() else self.base_dir / path
        try:
            real = path.resolve()
        except (OSError, RuntimeError):
            raise where.error(f"cannot resolve the path {name!r}") from None
        roots = [self.base_dir.resolve(), *(Path(a).resolve() for a in self.allowed)]
        if not any(real.is_relative_to(root) for root in roots):
            raise where.error(f"{name!r} is outside the spec's folder {roots[0]}; move the file there, or allow its "
                              f"folder with `mmps --allow-files DIR` (or {ALLOW_ENV}=DIR)")
        if not path.exists():
            raise where.error(f"file not found: {path}")
        if not path.is_file():
            raise where.error(f"not a regular file: {path}")
        return path


def allowed_folders(allow: Iterable[str | Path] | None = None) -> tuple[Path, ...]:
    """Folders beyond the spec's own that references may point into: ``allow``, else :data:`ALLOW_ENV`."""
    if allow is None:
        allow = [a for a in os.environ.get(ALLOW_ENV, "").split(os.pathsep) if a.strip()]
    return tuple(Path(a) for a in allow)


def _all_names(expr: Expr, definitions: dict[str, Expr]) -> set[str]:
    """Names used by ``expr``, including through definitions (transitively)."""
    seen: set[str] = set()
    todo = list(free_names(expr))
    while todo:
        n = todo.pop()
        if n in seen:
            continue
        seen.add(n)
        if n in definitions:
            todo.extend(free_names(definitions[n]))
    return seen


__all__ = ["ALLOW_ENV", "Scope", "allowed_folders", "found"]
