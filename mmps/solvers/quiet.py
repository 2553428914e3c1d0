"""Keep solver banners off stdout (``mmps ... --json`` must print one JSON object and nothing else)."""

from __future__ import annotations

import contextlib
import os
import sys


@contextlib.contextmanager
def silence_stdout():
    """Point the process's file descriptor 1 at ``/dev/null`` for the duration (C-level prints included)."""
    sys.stdout.flush()
    saved = os.dup(1)
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)
        os.close(null)
