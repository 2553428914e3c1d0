"""Write a model to ``.mps`` / ``.lp`` for another solver: HiGHS for linear models, SCIP when the
model has quadratic rows (HiGHS cannot hold them)."""

from __future__ import annotations

from pathlib import Path

from mmps.encode.model import LinearModel
from mmps.errors import SolverError

FORMATS = (".mps", ".lp")


def export_model(model: LinearModel, path: str | Path) -> Path:
    """Write ``model`` to ``path``; the format follows the extension (``.mps`` or ``.lp``)."""
    path = Path(path)
    if path.suffix.lower() not in FORMATS:
        raise SolverError(f"cannot export to {path.name!r}: the file name must end in .mps or .lp")
    if model.is_quadratic:
        from mmps.solvers import scip

        scip.write(model, str(path))
    else:
        from mmps.solvers import highs

        highs.write(model, str(path))
    return path
