"""The solver-neutral model every encoding emits and every back end consumes.

``min c'v + offset`` subject to ``row_lo <= A v <= row_hi``, ``lb <= v <= ub``, ``v_i`` integer for
``i`` in ``integer``, and quadratic rows ``v' Q_q v + a_q' v <= rhs_q`` (convex, ``Q_q`` PSD).

Every column and row has a deterministic name built from the node path (e.g. ``t0.f[vx].max+[2].d``)
and a *source*: a short record of the node it came from (``("mode", "t0.f[vx].max+", 2)``...), so a
solution can be mapped back to active modes.

The model is built once (``add_*``, Python lists and row dicts) and then *frozen* (:meth:`freeze`):
bounds, costs and row bounds become numpy arrays and the matrix one CSR whose sparsity pattern never
changes. A control loop then updates that same object in place (bounds, row bounds, coefficients by
index), and every reader — back ends, the tightener, provenance, the scaling report, export — sees
the model that is solved. There is no second copy to drift.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.sparse as sp

INF = float("inf")


@dataclass
class QuadRow:
    """``sum_k q_val[k] v[q_row[k]] v[q_col[k]] + sum_j lin_val[j] v[lin_idx[j]] <= rhs`` (``Q`` as
    triplets of the full symmetric matrix)."""

    name: str
    q_row: np.ndarray
    q_col: np.ndarray
    q_val: np.ndarray
    lin_idx: np.ndarray
    lin_val: np.ndarray
    rhs: float
    source: Any = None


@dataclass
class LinearModel:
    """A MILP / MIQCP in solver-neutral form; see the module docstring."""

    name: str = "model"
    col_names: list[str] = field(default_factory=list)
    col_source: list[Any] = field(default_factory=list)
    lb: list[float] = field(default_factory=list)
    ub: list[float] = field(default_factory=list)
    is_int: list[bool] = field(default_factory=list)
    cost: list[float] = field(default_factory=list)
    offset: float = 0.0
    row_names: list[str] = field(default_factory=list)
    row_source: list[Any] = field(default_factory=list)
    row_lo: list[float] = field(default_factory=list)
    row_hi: list[float] = field(default_factory=list)
    quad_rows: list[QuadRow] = field(default_factory=list)
    _coef: list[dict[int, float]] | None = field(default_factory=list)
    _csr: sp.csr_matrix | None = field(default=None, repr=False)
    _integer: np.ndarray | None = field(default=None, repr=False)
    #: per-model data a back end keeps between solves of a frozen model (HiGHS's integrality list, a
    #: persistent Gurobi model), never part of the model's meaning
    cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    @property
    def frozen(self) -> bool:
        return self._coef is None

    def freeze(self) -> LinearModel:
        """Fix the structure: arrays for bounds, costs and row bounds, one CSR matrix (see the module
        docstring). Idempotent; returns ``self``."""
        if self.frozen:
            return self
        A = self.matrix()
        self.lb, self.ub = np.array(self.lb, float), np.array(self.ub, float)
        self.cost, self.is_int = np.array(self.cost, float), np.array(self.is_int, bool)
        self.row_lo, self.row_hi = np.array(self.row_lo, float), np.array(self.row_hi, float)
        self._csr, self._coef = A, None
        return self

    def _check_open(self) -> None:
        if self.frozen:
            raise RuntimeError(f"internal: model {self.name!r} is frozen; build it completely before freeze()")

    # --- building --------------------------------------------------------------------------------
    def add_var(self, name: str, lb: float = -INF, ub: float = INF, *, integer: bool = False,
                cost: float = 0.0, source: Any = None) -> int:
        """Add a column and return its index."""
        self._check_open()
        self.col_names.append(name)
        self.col_source.append(source)
        self.lb.append(float(lb))
        self.ub.append(float(ub))
        self.is_int.append(bool(integer))
        self.cost.append(float(cost))
        return len(self.col_names) - 1

    def add_row(self, name: str, coefs: dict[int, float], lo: float = -INF, hi: float = INF,
                source: Any = None) -> int:
        """Add ``lo <= sum coefs[j] v[j] <= hi`` (zero coefficients dropped) and return its index."""
        self._check_open()
        self.row_names.append(name)
        self.row_source.append(source)
        self.row_lo.append(float(lo))
        self.row_hi.append(float(hi))
        self._coef.append({int(j): float(a) for j, a in coefs.items() if a != 0.0})
        self._csr = None
        return len(self.row_names) - 1

    def add_quad_row(self, row: QuadRow) -> int:
        self.quad_rows.append(row)
        return len(self.quad_rows) - 1

    # --- parameter updates (no rebuild) ----------------------------------------------------------
    def set_coef(self, row: int, col: int, value: float) -> None:
        """Change one coefficient (in the CSR data when the entry is stored; a frozen model gains a new
        entry only for a nonzero value, which rebuilds its pattern)."""
        if not self.frozen:
            self._coef[row][col] = float(value)
        A = self._csr
        if A is None:
            return
        pos = self.position([row], [col], missing_ok=True)[0]
        if pos >= 0:
            A.data[pos] = float(value)
        elif not self.frozen:
            self._csr = None
        elif value != 0.0:
            B = A.tolil()
            B[row, col] = float(value)
            self._csr = B.tocsr()
            self._csr.sort_indices()

    def coef(self, row: int, col: int) -> float:
        if not self.frozen:
            return self._coef[row].get(col, 0.0)
        pos = self.position([row], [col], missing_ok=True)[0]
        return float(self._csr.data[pos]) if pos >= 0 else 0.0

    def position(self, rows, cols, missing_ok: bool = False) -> np.ndarray:
        """Positions in the CSR ``data`` of the entries ``(rows[i], cols[i])`` (shape of ``rows``); with
        ``missing_ok`` an entry that is not stored (a zero coefficient) gets ``-1``."""
        A = self.matrix()
        rows, cols = np.asarray(rows, np.int64), np.asarray(cols, np.int64)
        out = np.empty(rows.shape, np.int64)
        flat = out.reshape(-1)
        for i, (r, c) in enumerate(zip(rows.ravel(), cols.ravel(), strict=True)):
            s, e = A.indptr[r], A.indptr[r + 1]
            j = s + int(np.searchsorted(A.indices[s:e], c))
            if j >= e or A.indices[j] != c:
                if not missing_ok:
                    raise KeyError(f"internal: no coefficient at row {r}, column {c}")
                j = -1
            flat[i] = j
        return out

    # --- views -----------------------------------------------------------------------------------
    @property
    def num_cols(self) -> int:
        return len(self.col_names)

    @property
    def num_rows(self) -> int:
        return len(self.row_names)

    @property
    def num_integers(self) -> int:
        return int(self.integer.size)

    @property
    def integer(self) -> np.ndarray:
        """Indices of the integer columns (``int32``; cached once frozen)."""
        if self._integer is not None:
            return self._integer
        idx = np.flatnonzero(np.asarray(self.is_int, bool)).astype(np.int32)
        if self.frozen:
            self._integer = idx
        return idx

    @property
    def data(self) -> np.ndarray:
        """The CSR values of ``A`` (a frozen model's are written in place by the control loop)."""
        return self.matrix().data

    @property
    def indices(self) -> np.ndarray:
        return self.matrix().indices

    @property
    def indptr(self) -> np.ndarray:
        return self.matrix().indptr

    @property
    def is_quadratic(self) -> bool:
        return bool(self.quad_rows)

    def arrays(self) -> dict[str, np.ndarray]:
        """Column and row data as numpy arrays: ``lb, ub, cost, row_lo, row_hi, integer``."""
        return {
            "lb": np.array(self.lb, float), "ub": np.array(self.ub, float), "cost": np.array(self.cost, float),
            "row_lo": np.array(self.row_lo, float), "row_hi": np.array(self.row_hi, float),
            "integer": self.integer.copy(),
        }

    def matrix(self) -> sp.csr_matrix:
        """The constraint matrix ``A`` (rows in order, columns sorted within a row); cached, so treat it as
        read-only (change coefficients with :meth:`set_coef`)."""
        if self._csr is not None and (self.frozen or self._csr.shape == (self.num_rows, self.num_cols)):
            return self._csr
        indptr = [0]
        indices: list[int] = []
        data: list[float] = []
        for coefs in self._coef:
            for j in sorted(coefs):
                indices.append(j)
                data.append(coefs[j])
            indptr.append(len(indices))
        self._csr = sp.csr_matrix((np.array(data, float), np.array(indices, np.int32), np.array(indptr, np.int32)),
                                  shape=(self.num_rows, self.num_cols))
        return self._csr

    def row_activity(self, v: np.ndarray) -> np.ndarray:
        return self.matrix() @ np.asarray(v, float)

    def violation(self, v: np.ndarray) -> float:
        """Largest violation of bounds, rows and quadratic rows at ``v`` (0 if feasible)."""
        v = np.asarray(v, float)
        a = self.arrays()
        act = self.row_activity(v)
        parts = [np.maximum(a["lb"] - v, 0), np.maximum(v - a["ub"], 0),
                 np.maximum(a["row_lo"] - act, 0), np.maximum(act - a["row_hi"], 0)]
        viol = max((float(p.max()) for p in parts if p.size), default=0.0)
        for q in self.quad_rows:
            val = float(np.sum(q.q_val * v[q.q_row] * v[q.q_col]) + q.lin_val @ v[q.lin_idx])
            viol = max(viol, val - q.rhs)
        return viol

    def objective(self, v: np.ndarray) -> float:
        return float(np.asarray(self.cost) @ np.asarray(v, float) + self.offset)

    def to_text(self) -> str:
        """A deterministic, human-readable listing (golden files): columns, objective, rows."""
        lines = [f"model {self.name}: {self.num_cols} columns ({self.num_integers} integer), "
                 f"{self.num_rows} rows, {len(self.quad_rows)} quadratic rows"]
        lines.append("columns:")
        for j, name in enumerate(self.col_names):
            kind = ""
            if self.is_int[j]:
                kind = "bin" if (self.lb[j], self.ub[j]) == (0.0, 1.0) else "int"
            lines.append(f"  {name} in [{_g(self.lb[j])}, {_g(self.ub[j])}] {kind}".rstrip())
        obj = " ".join(f"{_sg(c)}*{self.col_names[j]}" for j, c in enumerate(self.cost) if c != 0)
        lines.append(f"minimize {obj or '0'} {_sg(self.offset) if self.offset else ''}".rstrip())
        lines.append("rows:")
        A = self.matrix()
        for i, name in enumerate(self.row_names):
            lo, hi = A.indptr[i], A.indptr[i + 1]
            terms = " ".join(f"{_sg(a)}*{self.col_names[j]}" for j, a in zip(A.indices[lo:hi], A.data[lo:hi],
                                                                              strict=True))
            lines.append(f"  {name}: {_g(self.row_lo[i])} <= {terms} <= {_g(self.row_hi[i])}")
        for q in self.quad_rows:
            quad = " ".join(f"{_sg(c)}*{self.col_names[r]}*{self.col_names[s]}"
                            for r, s, c in zip(q.q_row, q.q_col, q.q_val, strict=True))
            lin = " ".join(f"{_sg(c)}*{self.col_names[j]}" for j, c in zip(q.lin_idx, q.lin_val, strict=True))
            lines.append(f"  {q.name}: {quad} {lin} <= {_g(q.rhs)}")
        return "\n".join(lines) + "\n"


def _g(v: float) -> str:
    if v == INF:
        return "inf"
    if v == -INF:
        return "-inf"
    return f"{v:.10g}"


def _sg(v: float) -> str:
    return f"{v:+.10g}"


@dataclass
class ModelUpdate:
    """Changes to bounds, row bounds and single coefficients of a built model, to apply to the model
    itself (:meth:`LinearModel.apply`) and to a persistent solver object (e.g.
    :func:`mmps.solvers.highs.apply_update`): ``changeColsBounds``, ``changeRowsBounds``,
    ``changeCoeff``. Index arrays are ``int32`` as highspy wants them."""

    col_idx: list[int] = field(default_factory=list)
    col_lo: list[float] = field(default_factory=list)
    col_hi: list[float] = field(default_factory=list)
    row_idx: list[int] = field(default_factory=list)
    row_lo: list[float] = field(default_factory=list)
    row_hi: list[float] = field(default_factory=list)
    coef_row: list[int] = field(default_factory=list)
    coef_col: list[int] = field(default_factory=list)
    coef_val: list[float] = field(default_factory=list)
    quad: list[tuple[int, int, float, float]] = field(default_factory=list)  # (qrow, lin position, coef, rhs)

    def col(self, j: int, lo: float, hi: float) -> None:
        self.col_idx.append(int(j))
        self.col_lo.append(float(lo))
        self.col_hi.append(float(hi))

    def row(self, i: int, lo: float, hi: float) -> None:
        self.row_idx.append(int(i))
        self.row_lo.append(float(lo))
        self.row_hi.append(float(hi))

    def rows(self, idx: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
        """:meth:`row` for each ``(idx[t], lo[t], hi[t])``."""
        self.row_idx.extend(np.asarray(idx, np.int64).tolist())
        self.row_lo.extend(np.asarray(lo, float).tolist())
        self.row_hi.extend(np.asarray(hi, float).tolist())

    def coef(self, i: int, j: int, value: float) -> None:
        self.coef_row.append(int(i))
        self.coef_col.append(int(j))
        self.coef_val.append(float(value))

    def extend(self, other: ModelUpdate) -> ModelUpdate:
        for name in ("col_idx", "col_lo", "col_hi", "row_idx", "row_lo", "row_hi",
                     "coef_row", "coef_col", "coef_val", "quad"):
            getattr(self, name).extend(getattr(other, name))
        return self

    def arrays(self) -> dict[str, np.ndarray]:
        i32 = np.int32
        return {
            "col_idx": np.array(self.col_idx, i32), "col_lo": np.array(self.col_lo, float),
            "col_hi": np.array(self.col_hi, float), "row_idx": np.array(self.row_idx, i32),
            "row_lo": np.array(self.row_lo, float), "row_hi": np.array(self.row_hi, float),
            "coef_row": np.array(self.coef_row, i32), "coef_col": np.array(self.coef_col, i32),
            "coef_val": np.array(self.coef_val, float),
        }

    def __len__(self) -> int:
        return len(self.col_idx) + len(self.row_idx) + len(self.coef_row) + len(self.quad)


def apply_update(model: LinearModel, update: ModelUpdate) -> None:
    """Apply ``update`` to ``model`` in place."""
    if not model.frozen:  # the bounds are lists until the model is frozen
        for j, lo, hi in zip(update.col_idx, update.col_lo, update.col_hi, strict=True):
            model.lb[j], model.ub[j] = lo, hi
        for i, lo, hi in zip(update.row_idx, update.row_lo, update.row_hi, strict=True):
            model.row_lo[i], model.row_hi[i] = lo, hi
    else:  # one assignment per array; a repeated index takes its last value, as one by one
        if update.col_idx:
            model.lb[update.col_idx], model.ub[update.col_idx] = update.col_lo, update.col_hi
        if update.row_idx:
            model.row_lo[update.row_idx], model.row_hi[update.row_idx] = update.row_lo, update.row_hi
    for i, j, a in zip(update.coef_row, update.coef_col, update.coef_val, strict=True):
        model.set_coef(i, j, a)
    for q, pos, a, rhs in update.quad:
        row = model.quad_rows[q]
        row.lin_val[pos] = a
        row.rhs = rhs
