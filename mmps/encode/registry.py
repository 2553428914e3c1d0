"""Encoders by (target, node kind): one small function each, looked up by the MPC builder.

``ENCODERS[(target, kind)](model, obj, z_cols, lo, hi, name)`` adds ``obj`` at one step and returns
its encoding (with ``binaries``, ``M``, ``update_box``, ``active``, ``m_sources``). Kinds: the
string ``"dynamics"`` (a :class:`Kripfganz` state update, extra argument ``x_next``),
:class:`MmpsConstraint`, :class:`EllipsoidConstraint`. A missing pair is refused with the fix.

``encoding`` chooses how the maxes of dynamics and MMPS constraints pick their mode: ``"onehot"``
(the paper's one binary per mode, default) or ``"log"`` (``ceil(log2 P)`` binaries per max,
:mod:`mmps.encode.logenc`).
"""

from __future__ import annotations

import functools
from collections.abc import Callable

from mmps.encode.bigm import encode_max
from mmps.encode.difference import encode_dynamics, encode_mmps_constraint
from mmps.encode.ellipsoid import encode_ellipsoid_union
from mmps.errors import EncodeError
from mmps.spec.problem import EllipsoidConstraint, MmpsConstraint

TARGETS = ("milp", "miqcp", "nlp")
ENCODINGS = ("onehot", "log")


def _mmps(model, c: MmpsConstraint, z_cols, lo, hi, name, max_encoder=encode_max):
    return encode_mmps_constraint(model, c.function, z_cols, lo, hi, c.lo, c.hi, name, source=c.name,
                                  max_encoder=max_encoder)


def _ellipsoids(model, c: EllipsoidConstraint, z_cols, lo, hi, name):
    return encode_ellipsoid_union(model, c.union, z_cols, lo, hi, name, source=c.name)


ENCODERS: dict[tuple[str, object], Callable] = {
    ("milp", "dynamics"): encode_dynamics,
    ("miqcp", "dynamics"): encode_dynamics,
    ("milp", MmpsConstraint): _mmps,
    ("miqcp", MmpsConstraint): _mmps,
    ("miqcp", EllipsoidConstraint): _ellipsoids,
}


def encoder(target: str, obj, encoding: str = "onehot") -> Callable:
    """The encoder for ``obj`` (a hybrid constraint, or ``"dynamics"``), ``target`` and ``encoding``."""
    if target not in TARGETS:
        raise EncodeError(f"unknown target {target!r}; expected one of {list(TARGETS)}")
    if encoding not in ENCODINGS:
        raise EncodeError(f"unknown mode encoding {encoding!r}; expected one of {list(ENCODINGS)}")
    kind = obj if isinstance(obj, str) else type(obj)
    try:
        found = ENCODERS[(target, kind)]
    except KeyError:
        found = None
    if found is not None:
        if encoding == "log" and kind in ("dynamics", MmpsConstraint):
            from mmps.encode.logenc import encode_max_log

            return functools.partial(found, max_encoder=encode_max_log)
        return found
    if isinstance(obj, EllipsoidConstraint):
        raise EncodeError(f"constraint {obj.name!r} is a union of ellipsoids, which needs quadratic rows; "
                          "use --target miqcp (or --target nlp)")
    raise EncodeError(f"no {target} encoding for {getattr(obj, 'name', kind)!r}")
