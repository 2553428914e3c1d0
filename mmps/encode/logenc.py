"""Logarithmic encoding of the mode choice of ``y = max_i phi_i(z)``: ``L = ceil(log2 P)`` binaries.

Mode ``i`` has the binary code ``c_i`` (``c_il`` the ``l``-th bit of ``i``); with binaries
``b in {0, 1}^L`` the Hamming distance ``h_i(b) = sum_{l: c_il = 0} b_l + sum_{l: c_il = 1} (1 - b_l)`` is
0 exactly when ``b = c_i`` and at least 1 otherwise, so::

    y >= phi_i(z)                          for all i        rows <name>[i].lo
    y <= phi_i(z) + M_i h_i(b)             for all i        rows <name>[i].hi
    sum_l 2^l b_l <= P - 1                                   row  <name>.codes   (no unused code)

is exact: the code ``b`` picks one mode ``i`` and forces ``y <= phi_i <= max = y``; every other hi row
is slack because ``M_i >= ub(max) - lb(phi_i)`` (the same M as the one-binary-per-mode encoding,
:func:`mmps.encode.bigm.big_m`). ``P = 1`` needs no binary. The LP relaxation is in general weaker than
the one-hot form's; the paper's one-binary-per-mode encoding stays the default, this one is chosen
explicitly (``build_mpc(..., encoding="log")``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mmps.encode.bigm import big_m
from mmps.encode.model import INF, LinearModel, ModelUpdate
from mmps.expr import Kripfganz, ModeSet


def codes(P: int) -> np.ndarray:
    """``(P, L)`` array of the bits of ``0..P-1``, least significant first, ``L = ceil(log2 P)``."""
    L = math.ceil(math.log2(P)) if P > 1 else 0
    return ((np.arange(P)[:, None] >> np.arange(L)[None, :]) & 1).astype(float)


@dataclass
class LogMaxEncoding:
    """What :func:`encode_max_log` made: ``y``, the code binaries ``bits``, rows, M and codes."""

    name: str
    modes: ModeSet
    z_cols: np.ndarray
    y: int
    bits: np.ndarray
    codes: np.ndarray
    lo_rows: np.ndarray
    hi_rows: np.ndarray
    code_row: int | None
    M: np.ndarray
    box_lo: np.ndarray
    box_hi: np.ndarray
    m_rule: str = "box"  # see MaxEncoding.m_rule

    @property
    def d(self) -> np.ndarray:
        """The binaries of this max (``bits``; named as the one-hot encoding's for the MPC builder)."""
        return self.bits

    def update_box(self, model: LinearModel, lo, hi) -> ModelUpdate:
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        M, ylo, yhi = big_m(self.modes, lo, hi, self.name)
        upd = ModelUpdate()
        n1 = self.codes.sum(axis=1)
        for i, row in enumerate(self.hi_rows):
            for l, col in enumerate(self.bits):
                upd.coef(row, col, M[i] if self.codes[i, l] else -M[i])
            upd.row(row, -INF, self.modes.b[i] + n1[i] * M[i])
        upd.col(self.y, ylo, yhi)
        self.M, self.box_lo, self.box_hi, self.m_rule = M, lo, hi, "box"
        return upd

    def active(self, v) -> int:
        """The mode whose code the binaries of ``v`` spell."""
        if not self.bits.size:
            return 0
        b = np.round(np.asarray(v, float)[self.bits]).astype(int)
        return int(np.sum(b << np.arange(b.size)))

    def m_sources(self) -> list[str]:
        rule = "max_k ub(phi_k - phi_{i}) over the step's reachable box" if self.m_rule == "pairwise" else \
            "ub(max_k phi_k) - lb(phi_{i}) over the box"
        return [f"{self.name}[{i}]: M = {self.M[i]:.6g} = {rule.format(i=i)} (log encoding)"
                for i in range(self.modes.count)]


def encode_max_log(model: LinearModel, modes: ModeSet, z_cols, lo, hi, name: str, source=None) -> LogMaxEncoding:
    """Add ``y = max_i phi_i(z)`` with ``ceil(log2 P)`` binaries (module docstring)."""
    z_cols = np.asarray(z_cols, dtype=np.int64)
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    M, ylo, yhi = big_m(modes, lo, hi, name)
    P = modes.count
    C = codes(P)
    y = model.add_var(f"{name}.y", ylo, yhi, source=("max", name, source))
    bits = np.array([model.add_var(f"{name}.b[{l}]", 0, 1, integer=True, source=("code", name, l, source))
                     for l in range(C.shape[1])], dtype=np.int64)
    lo_rows, hi_rows = [], []
    for i in range(P):
        lin = {int(c): -float(v) for c, v in zip(z_cols, modes.A[i], strict=True) if v != 0}
        lo_rows.append(model.add_row(f"{name}[{i}].lo", {y: 1.0, **lin}, modes.b[i], INF,
                                     source=("mode", name, i, source)))
        code = {int(col): (M[i] if C[i, l] else -M[i]) for l, col in enumerate(bits)}
        hi_rows.append(model.add_row(f"{name}[{i}].hi", {y: 1.0, **lin, **code}, -INF,
                                     modes.b[i] + C[i].sum() * M[i], source=("mode", name, i, source)))
    code_row = None
    if bits.size and 2 ** bits.size > P:
        code_row = model.add_row(f"{name}.codes", {int(c): float(2 ** l) for l, c in enumerate(bits)}, -INF,
                                 float(P - 1), source=("max", name, source))
    return LogMaxEncoding(name, modes, z_cols, y, bits, C, np.array(lo_rows), np.array(hi_rows), code_row, M, lo, hi)


def log_binaries(f: Kripfganz) -> int:
    """Binaries of ``f`` under the log encoding: ``ceil(log2 P+) + ceil(log2 P-)``."""
    return sum(codes(ms.count).shape[1] for ms in (f.plus, f.minus))
