"""A :class:`LinearModel` as flat numpy arrays that a control loop updates in place and hands to HiGHS.

:meth:`LinearModel.matrix` rebuilds the sparse matrix from Python dicts, which costs milliseconds per
control step at the vehicle's size; :class:`ArrayModel` builds it once (CSR: ``indptr``, ``indices``,
``data``) and then changes bounds, row bounds and single coefficients by index (``apply`` for a
:class:`ModelUpdate`; ``position`` gives the ``data`` positions of ``(row, col)`` pairs for
vectorized writes). The sparsity pattern never changes, so every update is an array assignment.
"""

from __future__ import annotations

import numpy as np

from mmps.encode.model import LinearModel, ModelUpdate


class ArrayModel:
    """``min cost'v + offset``, ``row_lo <= A v <= row_hi``, ``lb <= v <= ub``, ``v[integer]`` integer."""

    def __init__(self, model: LinearModel):
        a = model.arrays()
        self.cost, self.lb, self.ub = a["cost"], a["lb"], a["ub"]
        self.row_lo, self.row_hi, self.integer = a["row_lo"], a["row_hi"], a["integer"]
        self.offset = float(model.offset)
        A = model.matrix()
        self.indptr = A.indptr.astype(np.int32)
        self.indices = A.indices.astype(np.int32)
        self.data = A.data.astype(float)
        self.num_cols, self.num_rows = model.num_cols, model.num_rows
        self.is_int = np.zeros(self.num_cols, bool)
        self.is_int[self.integer] = True
        self._integrality = None  # the HiGHS integrality list, built at the first highs_lp()

    def position(self, rows, cols, missing_ok: bool = False) -> np.ndarray:
        """Positions in ``data`` of the entries ``(rows[i], cols[i])`` (shape of ``rows``); with
        ``missing_ok`` an entry that is not stored (a zero coefficient) gets position ``-1``."""
        rows, cols = np.asarray(rows, np.int64), np.asarray(cols, np.int64)
        out = np.empty(rows.shape, np.int64)
        for i, (r, c) in enumerate(zip(rows.ravel(), cols.ravel(), strict=True)):
            s, e = self.indptr[r], self.indptr[r + 1]
            j = s + int(np.searchsorted(self.indices[s:e], c))
            if j >= e or self.indices[j] != c:
                if missing_ok:
                    out.ravel()[i] = -1
                    continue
                raise KeyError(f"internal: no coefficient at row {r}, column {c}")
            out.ravel()[i] = j
        return out

    def apply(self, update: ModelUpdate) -> None:
        """Apply a :class:`ModelUpdate` (the same one the :class:`LinearModel` got)."""
        if update.col_idx:
            idx = np.asarray(update.col_idx, np.int64)
            self.lb[idx] = update.col_lo
            self.ub[idx] = update.col_hi
        if update.row_idx:
            idx = np.asarray(update.row_idx, np.int64)
            self.row_lo[idx] = update.row_lo
            self.row_hi[idx] = update.row_hi
        if update.coef_row:
            self.data[self.position(update.coef_row, update.coef_col)] = update.coef_val

    def violation(self, v) -> float:
        """Largest violation of bounds and rows at ``v`` (integrality not checked)."""
        import scipy.sparse as sp

        v = np.asarray(v, float)
        act = sp.csr_matrix((self.data, self.indices, self.indptr), shape=(self.num_rows, self.num_cols)) @ v
        parts = [self.lb - v, v - self.ub, self.row_lo - act, act - self.row_hi]
        return float(max(np.max(np.maximum(p, 0.0), initial=0.0) for p in parts))

    def objective(self, v) -> float:
        return float(self.cost @ np.asarray(v, float) + self.offset)

    def highs_lp(self, integer: bool = True, fixed: tuple[np.ndarray, np.ndarray] | None = None):
        """A ``highspy.HighsLp`` of the current data; ``integer=False`` drops integrality (the LP),
        ``fixed=(index, values)`` fixes those columns by their bounds."""
        import highspy

        lp = highspy.HighsLp()
        lp.num_col_, lp.num_row_ = self.num_cols, self.num_rows
        lb, ub = self.lb, self.ub
        if fixed is not None:
            lb, ub = lb.copy(), ub.copy()
            lb[fixed[0]] = fixed[1]
            ub[fixed[0]] = fixed[1]
        lp.col_cost_, lp.col_lower_, lp.col_upper_ = self.cost, lb, ub
        lp.row_lower_, lp.row_upper_ = self.row_lo, self.row_hi
        lp.offset_ = self.offset
        lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
        lp.a_matrix_.start_ = self.indptr
        lp.a_matrix_.index_ = self.indices
        lp.a_matrix_.value_ = self.data
        if integer and self.integer.size:
            kint, kcont = highspy.HighsVarType.kInteger, highspy.HighsVarType.kContinuous
            if self._integrality is None:  # the pattern never changes: build it once
                self._integrality = [kint if i else kcont for i in self.is_int]
            lp.integrality_ = self._integrality
        return lp
