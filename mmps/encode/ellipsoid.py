"""MIQCP encoding of an ellipsoid union (paper eqs. ellipgdef, omegadef, miqp), one binary per ellipsoid::

    (z - c_e)' Q_e (z - c_e) <= 1 + M_e (1 - d_e)      quadratic row <name>.ell[e]
    sum_e d_e >= 1,  d_e in {0, 1}                      row <name>.any

expanded as ``z'Q_e z - 2 (Q_e c_e)' z + M_e d_e <= 1 + M_e - c_e' Q_e c_e``. ``M_e`` is the
maximum of ``omega_e(z) = (z - c_e)' Q_e (z - c_e) - 1`` over the box (exact by vertex enumeration,
since ``omega_e`` is convex; :meth:`EllipsoidUnion.omega_max`), clipped at 0. With ``d_e = 0`` the row
holds on the whole box, so no point of the union is cut off; with ``d_e = 1`` it is the ellipsoid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmps.encode.model import INF, LinearModel, ModelUpdate, QuadRow
from mmps.errors import EncodeError
from mmps.expr import EllipsoidUnion


@dataclass
class EllipsoidEncoding:
    name: str
    union: EllipsoidUnion
    z_cols: np.ndarray
    d: np.ndarray
    quad_rows: np.ndarray
    any_row: int
    M: np.ndarray
    box_lo: np.ndarray
    box_hi: np.ndarray
    z_index: np.ndarray | None = None  # positions of the encoded space within z = (x, u)

    @property
    def binaries(self) -> np.ndarray:
        return self.d

    def update_box(self, model: LinearModel, lo, hi) -> ModelUpdate:
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        M = ellipsoid_m(self.union, lo, hi, self.name)
        upd = ModelUpdate()
        for e, q in enumerate(self.quad_rows):
            c = self.union.centers[e]
            upd.quad.append((int(q), len(self.z_cols), float(M[e]), float(1.0 + M[e] - c @ self.union.Q[e] @ c)))
        self.M, self.box_lo, self.box_hi = M, lo, hi
        return upd

    def active(self, v) -> int:
        return int(np.argmax(np.asarray(v)[self.d]))

    def m_sources(self) -> list[str]:
        return [f"{self.name}.ell[{e}]: M = {m:.6g} = max of (z-c)'Q(z-c) - 1 over the box's vertices "
                f"(clipped at 0)" for e, m in enumerate(self.M)]


def ellipsoid_m(union: EllipsoidUnion, lo, hi, name: str) -> np.ndarray:
    bad = ~(np.isfinite(lo) & np.isfinite(hi))
    if np.any(bad):
        names = [union.space.names[j] for j in np.flatnonzero(bad)]
        raise EncodeError(f"cannot compute big-M for {name}: variable(s) {names} have an infinite bound; "
                          "give every state and input finite bounds in the spec (e.g. `bounds: [lo, hi]`)")
    return np.maximum(union.omega_max(lo, hi), 0.0)


def encode_ellipsoid_union(model: LinearModel, union: EllipsoidUnion, z_cols, lo, hi, name: str,
                           source=None) -> EllipsoidEncoding:
    """Add the union constraint on the columns ``z_cols`` (in ``union.space`` order)."""
    z_cols = np.asarray(z_cols, dtype=np.int64)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    M = ellipsoid_m(union, lo, hi, name)
    n = union.space.n
    d = np.array([model.add_var(f"{name}.ell[{e}].d", 0, 1, integer=True, source=("ellipsoid", name, e, source))
                  for e in range(union.count)])
    rows = []
    ii, jj = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    for e in range(union.count):
        Q, c = union.Q[e], union.centers[e]
        nz = Q[ii, jj] != 0
        lin_idx = np.concatenate([z_cols, [d[e]]])
        lin_val = np.concatenate([-2.0 * Q @ c, [M[e]]])
        rows.append(model.add_quad_row(QuadRow(
            f"{name}.ell[{e}]", z_cols[ii[nz]], z_cols[jj[nz]], Q[ii, jj][nz], lin_idx, lin_val,
            float(1.0 + M[e] - c @ Q @ c), source=("ellipsoid", name, e, source))))
    any_row = model.add_row(f"{name}.any", {int(j): 1.0 for j in d}, 1.0, INF, source=("ellipsoid_union", name, source))
    return EllipsoidEncoding(name, union, z_cols, d, np.array(rows), any_row, M, lo, hi)
