"""What every subcommand shares: checked numeric options, safe output names and folders, flags that apply.

- Numeric options are parsed by the argparse types below (finite, in range) so that NaN, inf and
  nonsense are refused before anything is loaded.
- Output names (a spec's ``name``, a controller label) are reduced to ``[A-Za-z0-9._+=-]`` by
  :func:`safe_name`, and every output path is checked to stay inside its folder (:func:`inside`).
- Output folders are created and checked writable before the work starts (:func:`output_dir`); files
  of an earlier run are refused unless ``--force`` (:func:`claim`), which also removes that run's stale
  files (plots not made this time) and replaces symlinks instead of writing through them.
"""

from __future__ import annotations

import argparse
import hashlib
import math
import os
import re
import sys
from collections.abc import Iterable
from pathlib import Path

from mmps.errors import MmpsError

SAFE = re.compile(r"[^A-Za-z0-9._+=-]+")
#: longest output name (characters); file systems allow 255 bytes per name, suffixes need room
MAX_NAME = 100


# --- argparse types ------------------------------------------------------------------------------
def _finite(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, found {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, found {text!r}")
    return value


def seconds(text: str) -> float:
    """A time in seconds: finite, at least 0."""
    value = _finite(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected seconds >= 0, found {text!r}")
    return value


def positive(text: str) -> float:
    """A finite number above 0."""
    value = _finite(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"expected a number above 0, found {text!r}")
    return value


def gap(text: str) -> float:
    """A relative MIP gap: finite, in [0, 1]."""
    value = _finite(text)
    if not 0 <= value <= 1:
        raise argparse.ArgumentTypeError(f"expected a relative gap in [0, 1], found {text!r}")
    return value


def count(text: str, least: int = 1) -> int:
    """A whole number at least ``least`` (1)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, found {text!r}") from None
    if value < least:
        raise argparse.ArgumentTypeError(f"expected a whole number >= {least}, found {text!r}")
    return value


def count_or_zero(text: str) -> int:
    """A whole number at least 0."""
    return count(text, 0)


def horizon(text: str) -> int:
    """A horizon in ``1..MAX_HORIZON`` (the spec's cap)."""
    from mmps.spec.limits import MAX_HORIZON

    value = count(text)
    if value > MAX_HORIZON:
        raise argparse.ArgumentTypeError(f"expected a horizon in 1..{MAX_HORIZON}, found {text!r}")
    return value


#: address schemes of a Dask scheduler (``distributed``'s comm backends)
SCHEDULER_SCHEMES = ("tcp", "tls", "inproc", "ucx", "ws", "wss")


def scheduler(text: str) -> str:
    """``local`` or a Dask scheduler address ``scheme://host:port`` (``host:port`` means tcp)."""
    if text == "local":
        return text
    scheme, sep, rest = text.partition("://")
    if not sep:
        scheme, rest = "tcp", text
    host, colon, port = rest.rpartition(":")
    if scheme not in SCHEDULER_SCHEMES or not colon or not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise argparse.ArgumentTypeError(f"expected 'local' or an address such as tcp://host:8786, found {text!r}")
    return f"{scheme}://{rest}"


# --- flags that apply ------------------------------------------------------------------------------
def add_mpc_term_arguments(p, where: str = "this run") -> None:
    """``--rate-bounds``, ``--rate-weights``, ``--actuator-lags``: the spec's MPC terms for ``where``
    (:func:`mmps.spec.terms.with_mpc_terms`, every controller alike)."""
    p.add_argument("--rate-bounds", metavar="U=R,..", help=f"input-rate bounds |u(k) - u(k-1)| <= R for {where}, "
                   "e.g. delta=0.05 (the spec's mpc.rate_bounds)")
    p.add_argument("--rate-weights", metavar="U=W,..", help=f"l1 input-rate weights for {where}, e.g. delta=0.2 "
                   "(mpc.weights.delta_inputs)")
    p.add_argument("--actuator-lags", metavar="U=TAU,..", help=f"actuator time constants (s) predicted with in "
                   f"{where}, e.g. delta=0.05,Fxf=0.08 (mpc.actuator_lags)")


def refuse_flags(args: argparse.Namespace, kind: str, applies: dict[str, tuple[set[str], str]]) -> None:
    """Refuse a given flag that does not apply to ``kind``: ``applies[flag] = (kinds, reason)``."""
    for flag, (kinds, reason) in applies.items():
        value = getattr(args, flag.lstrip("-").replace("-", "_"), None)
        if value not in (None, False, []) and kind not in kinds:
            raise MmpsError(f"{flag} does not apply to {kind} controllers: {reason}")


# --- output names and folders ----------------------------------------------------------------------
def safe_name(text: str) -> str:
    """``text`` reduced to safe characters; a changed or cut name gets a digest of the original (no clashes)."""
    name = SAFE.sub("_", text).strip("._-") or "unnamed"
    if name != text or len(name) > MAX_NAME:
        digest = hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest()[:8]
        name = f"{name[:MAX_NAME - 9]}-{digest}"
    return name


def output_dir(path: str | Path, option: str = "--out") -> Path:
    """Create ``path`` (and parents) and check it is a writable folder, before any work."""
    text = str(path)
    if not text or "\0" in text:
        raise MmpsError(f"{option}: expected a folder path, found {text!r}")
    folder = Path(path)
    if folder.exists() and not folder.is_dir():
        raise MmpsError(f"{option} {folder}: exists and is not a folder")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise MmpsError(f"{option} {folder}: cannot create the folder ({exc.strerror})") from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise MmpsError(f"{option} {folder}: the folder is not writable")
    return folder


def output_file(path: str | Path, option: str = "-o") -> Path:
    """An output file whose folder exists and is writable (checked before any work)."""
    text = str(path)
    if not text or "\0" in text:
        raise MmpsError(f"{option}: expected a file path, found {text!r}")
    file = Path(path)
    parent = file.parent
    if not parent.is_dir():
        raise MmpsError(f"{option} {file}: the folder {parent} does not exist; create it first")
    if file.is_dir():
        raise MmpsError(f"{option} {file}: is a folder, expected a file")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise MmpsError(f"{option} {file}: the folder {parent} is not writable")
    return file


def inside(folder: Path, name: str) -> Path:
    """``folder / name``, refused unless it stays inside ``folder``."""
    path = folder / name
    if path.parent.resolve() != folder.resolve() or name in ("", ".", ".."):
        raise MmpsError(f"the output name {name!r} would leave the folder {folder}")
    return path


def claim(paths: Iterable[Path], force: bool, stale: Iterable[Path] = ()) -> list[Path]:
    """Make ``paths`` ready to be written: refuse existing ones unless ``force``; with ``force`` remove them
    and the ``stale`` files of the same run (outputs this run does not make). Returns what was removed."""
    paths, stale = list(paths), list(stale)
    existing = [p for p in paths + stale if p.exists() or p.is_symlink()]
    if existing and not force:
        more = f" (and {len(existing) - 1} more)" if len(existing) > 1 else ""
        raise MmpsError(f"{existing[0]} exists{more}, from an earlier run; give --force to replace it, "
                        "or another --out")
    for p in existing:
        try:
            p.unlink()
        except OSError as exc:
            raise MmpsError(f"cannot replace {p} ({exc.strerror})") from None
    return existing


# --- one error line, model checks ------------------------------------------------------------------
def fail(command: str, message: str, code: int = 2) -> int:
    """Print one error line for ``command`` (newlines folded) and return the exit code."""
    print(f"mmps {command}: error: {' '.join(message.split())}", file=sys.stderr)
    return code


def check_model(mpc, what: str, command: str, warn: bool = True, solved=None) -> dict:
    """The scaling report of a built MPC model: refuse a big-M above the limit (:func:`check_big_m`), print each warning
    as one ``warning:`` line on stderr unless ``warn`` is off (``what`` names the model, e.g. the controller).
    ``solved``: the model as the solver sees it (an equilibrated view), whose coefficients are reported."""
    from mmps.encode.scaling import check_big_m, scaling_report

    check_big_m(mpc.big_m_values(), what)
    report = scaling_report(mpc.model if solved is None else solved, mpc.big_m_values())
    for w in report["warnings"] if warn else ():
        print(f"mmps {command}: warning: {what}: {' '.join(w.split())}", file=sys.stderr)
    return report


def check_controller(problem, controller: str, horizon: int, command: str, preset: str = "fast",
                     options: dict | None = None) -> None:
    """Build a hybrid controller's MPC model once and :func:`check_model` it as the ``preset`` with stage
    ``options`` solves it (the equilibrated view where the session scales; NL controllers: nothing)."""
    spec = problem.controllers[controller]
    if spec.target == "nlp":
        return
    from mmps.encode.compile import compile_mpc
    from mmps.encode.scaling import Equilibrated
    from mmps.mpc.stages import preset_stages
    from mmps.solvers.quiet import silence_stdout

    with silence_stdout():
        mpc, _ = compile_mpc(problem, spec.target, horizon, controller)
    scale = preset_stages(preset, spec.target).with_options(**(options or {})).session.scale
    solved = Equilibrated(mpc.model.freeze()).refresh() if scale and not mpc.model.is_quadratic else None
    check_model(mpc, f"controller {controller}", command, solved=solved)
