"""Compiled NLP derivatives, cached on disk: a machine compiles each NLP once.

The code CasADi generates for a solver's functions (objective, constraints, their Jacobian and the
Hessian of the Lagrangian) is compiled with the system C compiler into a shared library named by a
hash of the NLP (:meth:`mmps.encode.nlp.NlpProblem.digest`), the solver plugin, the CasADi version and
the compiler flags, under :func:`cache_dir`. ``nlpsol`` then loads the library instead of the
symbolic functions. Without a C compiler the solvers use plain CasADi, and say so once.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

#: compiler flags (-O1: most of -O2's speed on this code for a fraction of the build time)
FLAGS = ("-O1", "-fPIC", "-shared")
#: the environment variable that overrides the cache directory
CACHE_ENV = "MMPS_CACHE_DIR"
#: ``MMPS_JIT=0`` turns the automatic choice off (explicit ``jit=True`` still compiles)
JIT_ENV = "MMPS_JIT"
_told = False


def cache_dir() -> Path:
    """``$MMPS_CACHE_DIR``, else ``$XDG_CACHE_HOME/mmps``, else ``~/.cache/mmps``."""
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "mmps"


def compiler() -> str | None:
    """The C compiler on the PATH (``gcc``, else ``cc``), or None."""
    return shutil.which("gcc") or shutil.which("cc")


def available(requested: bool | None) -> bool:
    """Whether to compile: ``None`` means when a compiler exists and ``$MMPS_JIT`` is not ``0`` (a missing
    compiler is said once on stderr)."""
    global _told
    if requested is False or (requested is None and os.environ.get(JIT_ENV) == "0"):
        return False
    if compiler() is not None:
        return True
    if requested:
        from mmps.errors import SolverError

        raise SolverError("jit needs a C compiler (gcc or cc) on the PATH; install one or run without jit")
    if not _told:
        print("mmps: no C compiler on the PATH; NLP derivatives run as plain CasADi (slower steps)", file=sys.stderr)
        _told = True
    return False


def library(problem, plugin: str, plain_options: dict) -> Path:
    """The compiled library of ``problem``'s functions for ``plugin`` (``ipopt``, ``sqpmethod``), built
    once per machine; ``plain_options`` are the options of the symbolic solver that generates the code."""
    import casadi as ca

    key = hashlib.sha256("|".join([problem.digest(), plugin, ca.__version__, *FLAGS]).encode()).hexdigest()[:20]
    root = cache_dir() / "jit"
    path = root / f"nlp-{plugin}-{key}.so"  # by content only: NL-1, NL-5 and NL-RTI share their NLP's library
    if path.is_file():
        return path
    root.mkdir(parents=True, exist_ok=True)
    gen = ca.nlpsol(problem.name, plugin, problem.nlp, plain_options)
    with tempfile.TemporaryDirectory(dir=root) as tmp:
        cwd = os.getcwd()
        try:  # generate_dependencies writes into the working directory
            os.chdir(tmp)
            gen.generate_dependencies("nlp.c")
        finally:
            os.chdir(cwd)
        out = Path(tmp) / "nlp.so"
        subprocess.run([compiler() or "cc", *FLAGS, str(Path(tmp) / "nlp.c"), "-o", str(out), "-lm"], check=True,
                       capture_output=True)
        os.replace(out, path)  # atomic: concurrent builders leave one complete file
    return path
