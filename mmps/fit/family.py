"""Fit a family of MMPS prediction models by operating region (bands of one state, ``ModelFamily``).

Band ``i`` of edges ``e_1 < .. < e_K`` on state ``x_s`` is ``e_i <= x_s < e_(i+1)`` (the outer bands open to
the box). Member ``i`` is fitted exactly as a single model (:func:`~mmps.fit.pipeline.fit_hybrid_model`:
the grid, the regression, the multi-step tuning) on a context whose box in ``x_s`` is the band widened by
``margin`` on both sides (:meth:`~mmps.fit.pipeline.FitContext.band`), so neighbours overlap where the
controller may switch and a rollout that starts in the band stays in the training window for about
``margin`` of change. Each member's maneuver errors are measured in its own band; the family's errors
are those of the controller's prediction: every maneuver row by the member of its band, every
``H``-step window rolled out by the member of its first state (one member per MILP).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from mmps.errors import MmpsError
from mmps.fit.model import ModelErrors
from mmps.fit.multistep import horizon_errors, rollout
from mmps.fit.pipeline import fit_hybrid_model, horizon_summary, rounded
from mmps.spec.problem import HybridModel

#: default widening of each band for its member's training samples (in the selector's units)
DEFAULT_MARGIN = 2.0


def band_limits(edges: Sequence[float], lo: float, hi: float) -> list[tuple[float, float]]:
    """``[(lo, e_1), (e_1, e_2), .., (e_K, hi)]``; the edges must increase strictly inside ``(lo, hi)``."""
    e = [float(v) for v in edges]
    if any(not lo < v < hi for v in e) or any(b <= a for a, b in zip(e, e[1:], strict=False)):
        raise MmpsError(f"band edges must increase strictly inside the selector's bounds ({lo:g}, {hi:g}), got "
                        f"{', '.join(f'{v:g}' for v in e)}")
    points = [lo, *e, hi]
    return list(zip(points[:-1], points[1:], strict=True))


def member_index(values: np.ndarray, edges: Sequence[float]) -> np.ndarray:
    """The member (0-based) of each value: as :meth:`ModelFamily.member_of`."""
    return np.searchsorted(np.asarray(edges, float), values, side="right")


def fit_family(ctx, grid: str, select: str, edges: Sequence[float], name: str, margin: float = DEFAULT_MARGIN,
               progress: Callable | None = None) -> tuple[list[HybridModel], dict]:
    """Fit one member per band of ``select`` (see the module docstring). Returns the members, named
    ``name1 .. nameK+1`` with ``fit.family`` recording the band, and the report ``{members: [...], family:
    errors}``."""

    if select not in ctx.states:
        raise MmpsError(f"--bands: {select!r} is not a state; states are {ctx.states}")
    if not margin >= 0:
        raise MmpsError(f"--band-margin must be >= 0, got {margin}")
    index = ctx.states.index(select)
    lo, hi = float(ctx.lo[index]), float(ctx.hi[index])
    members, reports = [], []
    for i, (a, b) in enumerate(band_limits(edges, lo, hi)):
        window = (max(lo, a - margin), min(hi, b + margin))
        used = (-np.inf if i == 0 else a, np.inf if i == len(edges) else b)
        model, report = fit_hybrid_model(ctx.band(index, window, used), grid, progress=progress)
        band = {"name": name, "select": select, "bands": [float(v) for v in edges], "member": i + 1,
                "band": [a, b], "window": list(window), "margin": float(margin)}
        report = {"member": i + 1, "band": [a, b], "window": list(window)} | report
        fit = model.fit | {"family": band}
        members.append(HybridModel(f"{name}{i + 1}", model.outputs, source="fit", fit=fit))
        reports.append(report)
    family = family_errors(ctx, [m.outputs for m in members], index, edges)
    for m in members:
        m.fit["family"]["report"] = family
    return members, {"members": reports, "family": family}


def family_errors(ctx, members: list[dict], index: int, edges: Sequence[float]) -> dict:
    """Errors of the family along the maneuvers (% of each state's range): one step, every row by its band's
    member; over ``H = settings.multistep`` steps (when set), every window by its first state's member."""
    out: dict = {}
    Z, Xn = ctx.maneuver_samples()
    if not len(Z):
        return out
    which = member_index(Z[:, index], edges)
    P = np.empty_like(Xn)
    for i, model in enumerate(members):
        rows = which == i
        P[rows] = np.column_stack([model[s].evaluate(Z[rows]) for s in ctx.states]) if rows.any() else 0.0
    E = P - Xn
    one = ModelErrors(list(ctx.states), np.sqrt((E ** 2).mean(axis=0)), np.abs(E).max(axis=0), ctx.span, len(Z))
    out["maneuvers_all"] = rounded(one.as_dict())
    out["rows_per_member"] = [int(np.sum(which == i)) for i in range(len(members))]
    H = ctx.settings.multistep
    if H > 0:
        seg = ctx.maneuver_segments(H)
        out["multistep"] = {"horizon": H} | _by_member(ctx, members, index, edges, seg)
        held = held_out_errors(ctx, members, index, edges)
        if held is not None:
            out["held_out"] = held
    return out


#: seed offset of the family's held-out segments (the members train on ``seed`` and hold out ``seed + 1000``)
HELD_OUT_SEED = 2000


def held_out_errors(ctx, members: list[dict], index: int, edges: Sequence[float]) -> dict | None:
    """The ``H``-step rollout errors of the family on segments around every anchor of grid C over the whole
    box (seed ``+ HELD_OUT_SEED``, none of the members' training or held-out sets), each segment by the member
    of its first state: what a choice of band edges is judged by without a closed loop (``edges = []``: one
    model). ``None`` without anchors or ``multistep``."""
    H = ctx.settings.multistep
    if ctx.anchors is None or H <= 0:
        return None
    seg = ctx.segments(ctx.anchors, ctx.settings.multistep_segments, ctx.settings.seed + HELD_OUT_SEED)
    return {"horizon": H} | _by_member(ctx, members, index, edges, seg)


def _by_member(ctx, members: list[dict], index: int, edges: Sequence[float], seg) -> dict:
    """Loss and RMSE summary of the segments ``seg`` rolled out by the member of each segment's first state."""
    first = member_index(seg.X[:, 0, index], edges)
    err = np.zeros_like(seg.X[:, 1:])
    for i, model in enumerate(members):
        rows = first == i
        if rows.any():
            err[rows] = rollout(model, ctx.states, seg.X[rows, 0], seg.U[rows])[:, 1:] - seg.X[rows, 1:]
    return horizon_summary(horizon_errors(err, ctx.states, ctx.scale, ctx.span), len(seg))

