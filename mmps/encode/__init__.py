"""Encodings of the hybrid MPC problem into one solver-neutral model (MILP, MIQCP) and NLP forms.

- :mod:`~mmps.encode.model`: :class:`LinearModel` (columns, sparse rows, quadratic rows, provenance),
  :class:`ModelUpdate` (parameter changes without a rebuild);
- :mod:`~mmps.encode.bigm`, :mod:`~mmps.encode.difference`, :mod:`~mmps.encode.ellipsoid`: one encoder
  per node kind, looked up in :mod:`~mmps.encode.registry`;
- :mod:`~mmps.encode.mpc`: the horizon problem (:class:`MpcModel`, :func:`build_mpc`);
- :mod:`~mmps.encode.nlp`, :mod:`~mmps.encode.smooth`: multiple-shooting NLP, log-sum-exp forms;
- :mod:`~mmps.encode.compile`: from a spec's :class:`Problem` to any of the targets.
"""

from mmps.encode.bigm import MaxEncoding, encode_max
from mmps.encode.model import LinearModel, ModelUpdate, QuadRow, apply_update
from mmps.encode.mpc import MpcModel, build_mpc, expected_binaries
from mmps.encode.scaling import scaling_report

__all__ = ["MaxEncoding", "encode_max", "LinearModel", "ModelUpdate", "QuadRow", "apply_update", "MpcModel",
           "build_mpc", "expected_binaries", "scaling_report"]
