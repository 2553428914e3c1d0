"""MILP encodings of Kripfganz functions ``f(z) = max(phi+) - max(phi-)`` (both maxes by big-M).

- dynamics (paper eqs. hmpcm, hmpcphi): ``x_s(k+1) = y+ - y-``, row ``<name>.dyn``;
- MMPS constraint (paper eq. milp): ``lo <= y+ - y- <= hi``, row ``<name>.range``.

Each adds ``P+ + P-`` binaries (``R+ + R-`` for a constraint), as the paper counts them, with the
default one-binary-per-mode max encoder (:func:`mmps.encode.bigm.encode_max`); ``max_encoder``
swaps it (e.g. :func:`mmps.encode.logenc.encode_max_log`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mmps.encode.bigm import MaxEncoding, encode_max
from mmps.encode.model import LinearModel, ModelUpdate
from mmps.expr import Kripfganz


@dataclass
class DifferenceEncoding:
    """``max(plus) - max(minus)`` as two :class:`MaxEncoding` and the row that uses ``y+ - y-``."""

    name: str
    plus: MaxEncoding
    minus: MaxEncoding
    row: int
    z_index: np.ndarray | None = None  # positions of the encoded space within z = (x, u)

    @property
    def binaries(self) -> np.ndarray:
        return np.concatenate([self.plus.d, self.minus.d])

    @property
    def M(self) -> np.ndarray:  # noqa: N802 (the paper's symbol; MaxEncoding.M is a field)
        return np.concatenate([self.plus.M, self.minus.M])

    def update_box(self, model: LinearModel, lo, hi) -> ModelUpdate:
        return self.plus.update_box(model, lo, hi).extend(self.minus.update_box(model, lo, hi))

    def active(self, v) -> tuple[int, int]:
        return self.plus.active(v), self.minus.active(v)

    def m_sources(self) -> list[str]:
        return self.plus.m_sources() + self.minus.m_sources()


def encode_difference(model: LinearModel, f: Kripfganz, z_cols, lo, hi, name: str, source=None,
                      max_encoder=encode_max):
    """The two maxes of ``f``; returns ``(plus, minus)`` encodings named ``<name>.max+`` / ``<name>.max-``."""
    plus = max_encoder(model, f.plus, z_cols, lo, hi, f"{name}.max+", source)
    minus = max_encoder(model, f.minus, z_cols, lo, hi, f"{name}.max-", source)
    return plus, minus


def encode_dynamics(model: LinearModel, f: Kripfganz, z_cols, lo, hi, x_next: int, name: str,
                    source=None, max_encoder=encode_max) -> DifferenceEncoding:
    """``x_next = max(plus(z)) - max(minus(z))``."""
    plus, minus = encode_difference(model, f, z_cols, lo, hi, name, source, max_encoder)
    row = model.add_row(f"{name}.dyn", {x_next: 1.0, plus.y: -1.0, minus.y: 1.0}, 0.0, 0.0,
                        source=("dynamics", name, source))
    return DifferenceEncoding(name, plus, minus, row)


def encode_mmps_constraint(model: LinearModel, f: Kripfganz, z_cols, lo, hi, g_lo: float, g_hi: float,
                           name: str, source=None, max_encoder=encode_max) -> DifferenceEncoding:
    """``g_lo <= max(plus(z)) - max(minus(z)) <= g_hi``."""
    plus, minus = encode_difference(model, f, z_cols, lo, hi, name, source, max_encoder)
    row = model.add_row(f"{name}.range", {plus.y: 1.0, minus.y: -1.0}, g_lo, g_hi,
                        source=("constraint", name, source))
    return DifferenceEncoding(name, plus, minus, row)
