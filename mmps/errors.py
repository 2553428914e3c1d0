"""The error hierarchy: every error a user can cause is an :class:`MmpsError`.

The CLI prints an ``MmpsError`` as one clear message and exits with code 2; anything else is a bug.
"""

from __future__ import annotations


class MmpsError(Exception):
    """Base of all user-facing errors of mmps."""


class ExprError(MmpsError, ValueError):
    """An expression is malformed, unsafe, or not of the required class (e.g. not MMPS)."""


class SpecError(MmpsError, ValueError):
    """A spec file is wrong: names the file, the key path, what was expected and what was found."""

    def __init__(self, message: str, *, file: str | None = None, path: str | None = None):
        self.file = file
        self.path = path
        self.detail = message
        where = ": ".join(p for p in (file, path) if p)
        super().__init__(f"{where}: {message}" if where else message)


class EncodeError(MmpsError, ValueError):
    """A problem cannot be encoded for the requested target (e.g. an unbounded variable)."""


class SolverError(MmpsError, RuntimeError):
    """A back end cannot take the model (capabilities) or is not installed."""


class SpecWarning(UserWarning):
    """A spec is valid but probably not what was meant (e.g. a default that differs between sections)."""
