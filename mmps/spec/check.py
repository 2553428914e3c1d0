"""Small typed readers for the raw YAML data: each names the file and key path on error.

A :class:`Where` is a position in a document (``file``, ``model.equations.vx``); its readers
return checked Python values or raise :class:`SpecError` saying what was expected and what was found,
with a close-match suggestion for unknown keys.
"""

from __future__ import annotations

import difflib
import keyword
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from mmps.errors import SpecError

#: names that may not be used for states, inputs, parameters, definitions or outputs
RESERVED = {"pi", "max", "min", "abs", "sqrt", "exp", "log", "sin", "cos", "tan", "atan", "atan2", "tanh",
            "where", "t"}


#: largest magnitude of a number written in a spec's data (bounds, weights, mode matrices, ellipsoids):
#: keeps big-M arithmetic and pruning far from overflow
MAX_MAGNITUDE = 1e12


def found(value: Any, quote: bool = True) -> str:
    """Short description of a raw YAML value for error messages (text shown only when ``quote``)."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"a boolean ({value})"
    if isinstance(value, (int, float)):
        return f"the number {value!r}"
    if isinstance(value, str):
        if not quote:
            return f"a text of {len(value)} characters"
        text = value if len(value) <= 40 else value[:37] + "..."
        return f"the text {text!r}"
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    return f"a {type(value).__name__}"


def suggest(name: str, choices: Iterable[str]) -> str:
    """``"; did you mean 'x'?"`` or ``""``."""
    hint = difflib.get_close_matches(str(name), sorted(choices), n=1, cutoff=0.5)
    return f"; did you mean {hint[0]!r}?" if hint else ""


@dataclass(frozen=True)
class Where:
    """A key path in one file; ``quiet`` for a file the spec refers to, whose text messages never quote."""

    file: str | None
    path: str = ""
    quiet: bool = False

    def __truediv__(self, key: Any) -> Where:
        key = str(key)
        return Where(self.file, f"{self.path}.{key}" if self.path else key, self.quiet)

    def at(self, index: int) -> Where:
        return Where(self.file, f"{self.path}[{index}]", self.quiet)

    def show(self, text: Any) -> str:
        """``repr(text)``, or a placeholder in a quiet file."""
        return "(a name not shown: the file is referenced)" if self.quiet else repr(text)

    def error(self, message: str) -> SpecError:
        return SpecError(message, file=self.file, path=self.path or None)

    def expected(self, what: str, value: Any) -> SpecError:
        return self.error(f"expected {what}, found {found(value, not self.quiet)}")

    # --- containers ------------------------------------------------------------------------------
    def mapping(self, value: Any, *, required: Sequence[str] = (), optional: Sequence[str] = (),
                what: str = "a mapping") -> dict[str, Any]:
        """A mapping with exactly the given keys allowed (``required`` must be present)."""
        if not isinstance(value, Mapping):
            raise self.expected(what, value)
        allowed = list(required) + list(optional)
        for key in value:
            if not isinstance(key, str):
                raise self.error(f"keys must be text, found {found(key, not self.quiet)}")
            if key not in allowed:
                keys = ", ".join(allowed)
                tip = "" if self.quiet else suggest(key, allowed)
                at = self if self.quiet else self / key
                raise at.error(f"unknown key {self.show(key)}{tip} (allowed here: {keys})")
        for key in required:
            if key not in value:
                raise self.error(f"missing required key {key!r}")
        return dict(value)

    def named(self, value: Any, what: str = "a mapping of names") -> dict[str, Any]:
        """A mapping whose keys are user-chosen names (checked by :meth:`identifier`)."""
        if not isinstance(value, Mapping):
            raise self.expected(what, value)
        for key in value:
            if not isinstance(key, str):
                raise self.error(f"names must be text, found {found(key, not self.quiet)}")
            (self if self.quiet else self / key).identifier(key)
        return dict(value)

    def labels(self, value: Any, what: str = "a mapping of labels") -> dict[str, Any]:
        """A mapping keyed by free-form labels (controller and scenario names such as ``T-BMP``)."""
        if not isinstance(value, Mapping):
            raise self.expected(what, value)
        for key in value:
            if not isinstance(key, str) or not key.strip() or len(key) > 200:
                raise self.error(f"labels must be non-empty text, found {found(key)}")
        return dict(value)

    def sequence(self, value: Any, what: str = "a list") -> list[Any]:
        if not isinstance(value, list):
            raise self.expected(what, value)
        return value

    def unique_names(self, value: Any, known: Sequence[str], what: str, unknown) -> list[str]:
        """A list of names from ``known``, none twice; ``unknown(name)`` words the error for a stranger."""
        out: list[str] = []
        for i, item in enumerate(self.sequence(value, what)):
            w = self.at(i)
            name = w.text(item)
            if name not in known:
                raise w.error(unknown(name))
            if name in out:
                raise w.error(f"{w.show(name)} is listed twice")
            out.append(name)
        return out

    # --- scalars ---------------------------------------------------------------------------------
    def text(self, value: Any) -> str:
        if not isinstance(value, str):
            raise self.expected("text", value)
        return value

    def identifier(self, name: str) -> str:
        if not name.isidentifier() or not name.isascii() or keyword.iskeyword(name):
            raise self.error(f"{self.show(name)} is not a valid name "
                             "(letters, digits and _, not starting with a digit)")
        if name in RESERVED:
            raise self.error(f"{self.show(name)} is reserved (a function, a constant or the CSV time column)")
        return name

    def number(self, value: Any, limit: float = MAX_MAGNITUDE) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.expected("a number", value)
        try:
            v = float(value)
        except OverflowError:
            raise self.error(f"expected a number of magnitude at most {limit:g}, found a larger integer") from None
        if not math.isfinite(v):
            raise self.error(f"expected a finite number, found {value!r}")
        if abs(v) > limit:
            raise self.error(f"expected a number of magnitude at most {limit:g}, found {value!r}")
        return v

    def integer(self, value: Any, lo: int, hi: int) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.expected(f"an integer in {lo}..{hi}", value)
        if not lo <= value <= hi:
            raise self.error(f"expected an integer in {lo}..{hi}, found {value}")
        return value

    def choice(self, value: Any, choices: Sequence[str]) -> str:
        if not isinstance(value, str) or value not in choices:
            tip = suggest(value, choices) if isinstance(value, str) and not self.quiet else ""
            raise self.error(f"expected one of {', '.join(choices)}, found {found(value, not self.quiet)}{tip}")
        return value

    # --- arrays ----------------------------------------------------------------------------------
    def vector(self, value: Any, n: int | None = None) -> np.ndarray:
        items = self.sequence(value, "a list of numbers")
        if n is not None and len(items) != n:
            raise self.error(f"expected a list of {n} numbers, found a list of {len(items)}")
        return np.array([self.at(i).number(v) for i, v in enumerate(items)], dtype=float)

    def matrix(self, value: Any, rows: int | None = None, cols: int | None = None) -> np.ndarray:
        items = self.sequence(value, "a matrix (a list of rows)")
        if rows is not None and len(items) != rows:
            raise self.error(f"expected a matrix with {rows} rows, found {len(items)} rows")
        if not items:
            raise self.error("expected a matrix with at least one row, found an empty list")
        out = [self.at(i).vector(r, cols) for i, r in enumerate(items)]
        width = len(out[0])
        for i, r in enumerate(out):
            if len(r) != width:
                raise self.at(i).error(f"rows must have equal length: row 0 has {width}, row {i} has {len(r)}")
        return np.array(out, dtype=float)
