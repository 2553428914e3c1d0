"""Write a model to ``.mps`` / ``.lp`` for another solver: HiGHS for linear models, SCIP when the
model has quadratic rows (HiGHS cannot hold them). Names stay readable: in an ``.lp`` file, where
``[ ] + -`` are syntax, ``t0.f[x].max+[2].d`` is written ``t0.f(x).maxp(2).d``
(:func:`mmps.solvers.scip.file_name`)."""

from __future__ import annotations

import copy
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

        highs.write(lp_named(model) if path.suffix.lower() == ".lp" else model, str(path))
    return path


def lp_named(model: LinearModel) -> LinearModel:
    """A shallow copy of ``model`` whose column and row names the LP format accepts (unique)."""
    from mmps.solvers.scip import file_name

    out = copy.copy(model)
    out.col_names = _unique([file_name(n) for n in model.col_names])
    out.row_names = _unique([file_name(n) for n in model.row_names])
    return out


def _unique(names: list[str]) -> list[str]:
    seen: dict[str, int] = {}
    out = []
    for n in names:
        k = seen.get(n, 0)
        seen[n] = k + 1
        out.append(n if k == 0 else f"{n}.{k}")
    return out
