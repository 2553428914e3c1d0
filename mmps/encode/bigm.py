"""Big-M encoding of ``y = max_i phi_i(z)`` with one binary per mode (MILP).

::

    y >= phi_i(z)                       for all i          rows  <name>[i].lo
    y <= phi_i(z) + M_i (1 - d_i)       for all i          rows  <name>[i].hi
    sum_i d_i = 1,  d_i in {0, 1}                          row   <name>.one

with ``M_i = ub(max_k phi_k) - lb(phi_i)`` over the box ``lo <= z <= hi`` (exact interval ranges of
the affine modes, ``ub(max_k phi_k) = max_k ub(phi_k)``; DESIGN section 2). Every ``M_i`` is valid:
for ``z`` in the box, ``phi_i(z) + M_i >= ub(max) >= y``, so no feasible point is cut off; and with
``d_i = 1`` the rows force ``y = phi_i(z) = max_k phi_k(z)``. ``y`` gets the bounds
``[max_k lb(phi_k), max_k ub(phi_k)]``.

M is never guessed: a variable with a nonzero coefficient and an infinite bound is an
:class:`EncodeError` naming it. ``update_box`` recomputes every M for a new (e.g. tightened) box and
returns the coefficient and row-bound changes, so a persistent solver object can be updated in place.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmps.encode.model import INF, LinearModel, ModelUpdate
from mmps.errors import EncodeError
from mmps.expr import ModeSet


@dataclass
class MaxEncoding:
    """What :func:`encode_max` made: ``y`` column, binaries ``d``, rows, and the M values with their box."""

    name: str
    modes: ModeSet
    z_cols: np.ndarray
    y: int
    d: np.ndarray
    lo_rows: np.ndarray
    hi_rows: np.ndarray
    one_row: int
    M: np.ndarray
    box_lo: np.ndarray
    box_hi: np.ndarray
    #: how ``M`` was computed: ``"box"`` (``ub(max_k phi_k) - lb(phi_i)``) or ``"pairwise"``
    #: (``max_k ub(phi_k - phi_i)``, written by :class:`mmps.encode.tighten.MpcTightener`)
    m_rule: str = "box"

    def update_box(self, model: LinearModel, lo, hi) -> ModelUpdate:
        """Recompute ``M`` and the bounds of ``y`` over the box ``[lo, hi]`` (in ``modes.space`` order)."""
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        M, ylo, yhi = big_m(self.modes, lo, hi, self.name)
        upd = ModelUpdate()
        for i, row in enumerate(self.hi_rows):
            upd.coef(row, self.d[i], M[i])
            upd.row(row, -INF, self.modes.b[i] + M[i])
        upd.col(self.y, ylo, yhi)
        self.M, self.box_lo, self.box_hi, self.m_rule = M, lo, hi, "box"
        return upd

    def active(self, v: np.ndarray) -> int:
        """The mode whose binary is set in the solution vector ``v``."""
        return int(np.argmax(np.asarray(v)[self.d]))

    def m_sources(self) -> list[str]:
        """One line per M: its value, how it was computed, over which box."""
        lb, ub = self.modes.mode_bounds(self.box_lo, self.box_hi)
        k = int(np.argmax(ub))
        used = np.flatnonzero(np.any(self.modes.A != 0, axis=0))
        box = ", ".join(f"{self.modes.space.names[j]} in [{self.box_lo[j]:.6g}, {self.box_hi[j]:.6g}]" for j in used)
        if self.m_rule == "pairwise":
            return [f"{self.name}[{i}]: M = {self.M[i]:.6g} = max_k ub(phi_k - phi_{i}), pairwise interval bounds "
                    f"over the step's reachable box {{{box or 'constant modes'}}}" for i in range(self.modes.count)]
        return [
            f"{self.name}[{i}]: M = {self.M[i]:.6g} = ub(max_k phi_k) {ub[k]:.6g} (mode {k}) - lb(phi_{i}) "
            f"{lb[i]:.6g}, interval bounds over the box {{{box or 'constant modes'}}}"
            for i in range(self.modes.count)
        ]


def big_m(modes: ModeSet, lo: np.ndarray, hi: np.ndarray, name: str) -> tuple[np.ndarray, float, float]:
    """``(M, lb(max), ub(max))`` over the box; raises :class:`EncodeError` on an unbounded variable."""
    used = np.any(modes.A != 0, axis=0)
    bad = used & ~(np.isfinite(lo) & np.isfinite(hi))
    if np.any(bad):
        names = [modes.space.names[j] for j in np.flatnonzero(bad)]
        raise EncodeError(
            f"cannot compute big-M for {name}: variable(s) {names} have an infinite bound (got lo="
            f"{[float(lo[j]) for j in np.flatnonzero(bad)]}, hi={[float(hi[j]) for j in np.flatnonzero(bad)]}); "
            "give every state and input finite bounds in the spec (e.g. `bounds: [lo, hi]`)"
        )
    lb, ub = modes.mode_bounds(np.where(used, lo, 0.0), np.where(used, hi, 0.0))
    return ub.max() - lb, float(lb.max()), float(ub.max())


def encode_max(model: LinearModel, modes: ModeSet, z_cols, lo, hi, name: str, source=None) -> MaxEncoding:
    """Add ``y = max_i phi_i(z)`` to ``model``; ``z_cols[j]`` is the column of ``modes.space.names[j]``."""
    z_cols = np.asarray(z_cols, dtype=np.int64)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    M, ylo, yhi = big_m(modes, lo, hi, name)
    y = model.add_var(f"{name}.y", ylo, yhi, source=("max", name, source))
    d = np.array([model.add_var(f"{name}[{i}].d", 0, 1, integer=True, source=("mode", name, i, source))
                  for i in range(modes.count)])
    lo_rows, hi_rows = [], []
    for i in range(modes.count):
        a, b = modes.A[i], modes.b[i]
        lin = {int(c): -float(v) for c, v in zip(z_cols, a, strict=True) if v != 0}
        lo_rows.append(model.add_row(f"{name}[{i}].lo", {y: 1.0, **lin}, b, INF, source=("mode", name, i, source)))
        hi_rows.append(model.add_row(f"{name}[{i}].hi", {y: 1.0, **lin, int(d[i]): M[i]}, -INF, b + M[i],
                                     source=("mode", name, i, source)))
    one = model.add_row(f"{name}.one", {int(j): 1.0 for j in d}, 1.0, 1.0, source=("max", name, source))
    return MaxEncoding(name, modes, z_cols, y, d, np.array(lo_rows), np.array(hi_rows), one, M, lo, hi)
