"""Hybridization of a spec's nonlinear problem: fit the R/S/T models and RMP/BMP/REL/BEL constraints.

:class:`FitContext` binds a :class:`~mmps.spec.Problem` to its compiled system: the one-control-step
map ``F``, the normalized constraint function ``G``, the operating domain of the trajectory grids,
and the maneuver samples used for evaluation. A *mirror* symmetry ``F(M z) = M_x F(z)``,
``G(M z) = G(z)`` (the vehicle is left-right symmetric: negate ``vy, r, delta``), checked numerically,
doubles every training set with the mirror images, so the fits are nearly symmetric (no spurious
lateral drift in straight driving). :func:`fit_hybrid_model` and
:func:`fit_hybrid_constraint` return the spec objects (with their settings and measured errors in
``fit``) ready for :func:`mmps.spec.dump_hybrid_model` / :func:`mmps.spec.dump_hybrid_constraint`.
"""

from __future__ import annotations

import copy
import re
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np

from mmps.errors import MmpsError
from mmps.fit.constraints import (
    RegionData,
    accepts,
    box_sampler,
    fit_ellipsoid_constraint,
    fit_mmps_constraint,
    rates,
)
from mmps.fit.grids import Samples, grid_c, grid_r, grid_s, grid_t
from mmps.fit.model import fit_model, gain_sign_errors, model_errors
from mmps.fit.multistep import Segments, fine_tune, rollout_errors, segments
from mmps.fit.sampling import feasible
from mmps.mpc.metrics import state_scaling
from mmps.spec.problem import HybridConstraint, HybridModel, Problem

GRIDS = ("R", "S", "T")
#: grids that need closed-loop anchors (``FitContext.anchors``), so not part of ``--model all``
ANCHORED_GRIDS = ("C",)
CONSTRAINTS = ("RMP", "BMP", "REL", "BEL")

#: Our chosen mode counts (docs/hybridization.md explains them); states not listed get (2, 2).
DEFAULT_MODES = {"vx": (1, 1), "vy": (1, 1), "r": (2, 2)}
DEFAULT_CONSTRAINT_MODES = {"RMP": (2, 1), "BMP": (2, 1), "REL": 2, "BEL": 2}


@dataclass
class FitSettings:
    """Everything a fit depends on (recorded in the written file's ``fit:`` block)."""

    samples: int = 20000
    constraint_samples: int = 8000
    test_samples: int = 4000
    seed: int = 0
    restarts: int = 20
    constraint_restarts: int = 5
    modes: dict[str, tuple[int, int]] = field(default_factory=dict)
    constraint_modes: dict[str, object] = field(default_factory=lambda: dict(DEFAULT_CONSTRAINT_MODES))
    domain: str | None = "auto"
    mirror: tuple[str, ...] | None = None  # None: ("vy", "r", "delta") when the problem has them
    constraint: str = "G"
    ff_target: float = 0.05
    trajectory_share: float = 0.5
    length: int = 40
    hold: int = 4
    #: grid C: share of closed-loop samples (the rest T grid), trajectory length, state noise and input
    #: spread around the anchors (docs/hybridization.md)
    closed_loop_share: float = 0.5
    closed_loop_length: int = 10
    x_noise: float = 0.03
    u_spread: float = 0.3
    anchor_runs: str | None = None
    #: grid C: a digest of the anchor rows (a refit reproduces a file only on the same anchors, and they
    #: follow the anchor controllers' closed loops)
    anchor_digest: str | None = None
    #: grid C's T-grid share: trajectories kept inside this band of the first state, e.g. ``(14, 48)``
    #: (the speeds the maneuvers drive at), or None for the whole box
    band: tuple[float, float] | None = None
    #: > 0: after the one-step fit, fine-tune the model on the rollout error over this many steps
    #: (mmps.fit.multistep) along ``multistep_segments`` segments around the anchors (or the training grid)
    multistep: int = 0
    multistep_segments: int = 4000
    #: keep the one-step fit's zero coefficients zero while fine-tuning (mmps.fit.multistep.fine_tune)
    multistep_keep_zeros: bool = False

    def record(self) -> dict:
        d = asdict(self)
        d["modes"] = {k: list(v) for k, v in self.modes.items()}
        d["constraint_modes"] = {k: list(v) if isinstance(v, tuple) else v for k, v in self.constraint_modes.items()}
        d["band"] = None if self.band is None else [float(v) for v in self.band]
        return d


class FitContext:
    """A problem with its compiled system, ready for sampling."""

    def __init__(self, problem: Problem, settings: FitSettings, maneuver_dir: Path | None = None,
                 anchors: np.ndarray | None = None):
        from mmps.system import System

        if problem.model is None:
            raise MmpsError(f"{problem.file}: hybridization needs a nonlinear 'model:' to sample")
        self.problem = problem
        self.settings = settings
        self.system = System.from_problem(problem)
        self.lo, self.hi = problem.lo, problem.hi
        self.nx = len(problem.states)
        self.states = problem.state_names
        self.span = self.hi[: self.nx] - self.lo[: self.nx]
        #: the tracking metric's state scaling (the multi-step fit's weights)
        self.scale = state_scaling(self.lo[: self.nx], self.hi[: self.nx])
        names = list(self.system.constraint_names)
        self._gi = names.index(settings.constraint) if settings.constraint in names else None
        if settings.domain == "auto":  # record what "auto" resolved to
            settings.domain = "beta_r<=1.5" if "beta_r" in self.system.output_names else None
        self.domain = self._domain(settings.domain)
        modes = {s: tuple(settings.modes.get(s, DEFAULT_MODES.get(s, (2, 2)))) for s in self.states}
        self.modes = modes
        self.maneuvers = self._maneuvers(maneuver_dir)
        self.mirror = self._mirror(settings.mirror)
        #: rows (x, u) of closed loops around which grid C samples
        self.anchors = None if anchors is None else np.asarray(anchors, float)
        #: ``(state index, lo, hi)``: a family member's band, ``lo <= x_index < hi``, where its maneuver
        #: errors are measured (None: everywhere)
        self.used: tuple[int, float, float] | None = None

    def band(self, index: int, window: tuple[float, float], used: tuple[float, float]) -> FitContext:
        """This context with state ``index`` boxed to ``window`` (grids, segments and held-out samples stay
        inside it; anchors outside it are dropped) and the maneuver errors measured in the band ``used``
        where the model predicts; errors stay in % of the full ranges."""
        c = copy.copy(self)
        c.lo, c.hi = self.lo.copy(), self.hi.copy()
        c.lo[index], c.hi[index] = window
        if self.anchors is not None:
            a = self.anchors[:, index]
            c.anchors = self.anchors[(a >= window[0]) & (a <= window[1])]
            if not len(c.anchors):
                raise MmpsError(f"no anchor of grid C lies in {self.states[index]} {window[0]:g}..{window[1]:g}; "
                                "choose band edges where the anchor loops drive")
        c.used = (index, float(used[0]), float(used[1]))
        return c

    def in_use(self, Z: np.ndarray) -> np.ndarray:
        """Which rows of ``Z`` lie where the model predicts (:attr:`used`)."""
        if self.used is None:
            return np.ones(len(Z), dtype=bool)
        i, lo, hi = self.used
        return (Z[:, i] >= lo) & (Z[:, i] < hi)

    # --- the problem's functions ------------------------------------------------------------------
    def step(self, X: np.ndarray, U: np.ndarray) -> np.ndarray:
        return self.system.step_np(X, U)

    def G(self, Z: np.ndarray) -> np.ndarray:  # noqa: N802 (the paper's G)
        """The normalized constraint function (feasible iff ``G <= 1``)."""
        if self._gi is None:
            raise MmpsError(f"{self.problem.file}: no constraint {self.settings.constraint!r} to approximate; the "
                            f"spec has {list(self.system.constraint_names)} (choose one with --constraint-function)")
        return self.system.constraints_np(Z[:, : self.nx], Z[:, self.nx:])[:, self._gi]

    def _domain(self, text: str | None) -> Callable[[np.ndarray], np.ndarray] | None:
        """``"<state-only output> <= <limit>"``: the operating domain of the trajectory grids (the setting
        ``"auto"`` is ``beta_r<=1.5`` when the spec has the output ``beta_r``, the vehicle, else none)."""
        if not text:
            return None
        m = re.fullmatch(r"\s*([A-Za-z_]\w*)\s*<=\s*([0-9.eE+-]+)\s*", text)
        if not m:
            raise MmpsError(f"--domain must look like 'NAME<=LIMIT' (an output of the states), got {text!r}")
        name, limit = m.group(1), float(m.group(2))
        if name not in self.system.output_names:
            raise MmpsError(f"--domain: {name!r} is not an output of {self.problem.file}; outputs are "
                            f"{list(self.system.output_names)}")
        k = list(self.system.output_names).index(name)
        nu = len(self.problem.inputs)
        rng = np.random.default_rng(0)
        X = rng.uniform(self.lo[: self.nx], self.hi[: self.nx], size=(64, self.nx))
        U1, U2 = (rng.uniform(self.lo[self.nx:], self.hi[self.nx:], size=(64, nu)) for _ in range(2))
        if not np.allclose(self.system.outputs_np(X, U1)[:, k], self.system.outputs_np(X, U2)[:, k], equal_nan=True):
            raise MmpsError(f"--domain: the output {name!r} depends on the inputs; it must be a function of the states")

        def inside(X: np.ndarray) -> np.ndarray:
            y = self.system.outputs_np(X, np.zeros((len(X), nu)))[:, k]
            return np.isfinite(y) & (y <= limit)
        return inside

    def _maneuvers(self, directory: Path | None) -> dict[int, np.ndarray]:
        from mmps.system.maneuvers import MANEUVERS, maneuver_path, read_csv

        if directory is None:
            if self.problem.file is None:
                return {}
            directory = Path(self.problem.file).parent / "maneuvers"
        out = {}
        for n in MANEUVERS:
            path = maneuver_path(directory, n)
            if path.is_file() and self.states == ["vx", "vy", "r"]:
                _, X, U = read_csv(path)
                out[n] = np.hstack([X, U])
        return out

    def _mirror(self, names: tuple[str, ...] | None) -> np.ndarray | None:
        """Sign vector ``M`` of a symmetry ``F(M z) = M_x F(z)``, ``G(M z) = G(z)``, checked numerically."""
        space = self.problem.space
        if names is None:
            names = tuple(n for n in ("vy", "r", "delta") if n in space.names)
            if len(names) < 3:
                return None
        if not names:
            return None
        M = np.ones(space.n)
        for n in names:
            if n not in space.names:
                raise MmpsError(f"--mirror: {n!r} is not a state or input; variables are {list(space.names)}")
            M[space.index(n)] = -1.0
        rng = np.random.default_rng(1)
        Z = rng.uniform(self.lo, self.hi, size=(256, space.n))
        A, B = self.step(Z[:, : self.nx], Z[:, self.nx:]), self.step((Z * M)[:, : self.nx], (Z * M)[:, self.nx:])
        ok = np.allclose(A * M[: self.nx], B, rtol=1e-9, atol=1e-9)
        if self._gi is not None:
            ok = ok and np.allclose(self.G(Z), self.G(Z * M))
        if not ok or np.any((M < 0) & (self.lo != -self.hi)):
            raise MmpsError(f"--mirror {','.join(names)}: the model is not symmetric under negating these variables "
                            "(or their boxes are not symmetric); pass --mirror none")
        return M

    def mirrored(self, Z: np.ndarray, X: np.ndarray | None = None):
        """The samples and their mirror images (exact by the symmetry), or the samples unchanged."""
        if self.mirror is None:
            return (Z, X) if X is not None else Z
        Zm = np.vstack([Z, Z * self.mirror])
        if X is None:
            return Zm
        return Zm, np.vstack([X, X * self.mirror[: self.nx]])

    # --- sampling --------------------------------------------------------------------------------
    def grid(self, name: str, n: int, seed: int) -> Samples:
        s = self.settings
        if name == "R":
            return grid_r(self.step, self.lo, self.hi, self.nx, n, seed)
        if name == "S":
            return grid_s(self.step, self._steady, (self.lo[0], self.hi[0]), self.lo, self.hi, self.nx, n, seed,
                          s.length, s.hold, domain=self.domain)
        if name == "T":
            return grid_t(self.step, self.lo, self.hi, self.nx, n, seed, s.length, s.hold, domain=self.domain)
        if name == "C":
            if self.anchors is None:
                raise MmpsError("grid C samples around closed-loop trajectories; none were given (anchors)")
            k = int(round(s.closed_loop_share * n))
            c = grid_c(self.step, self.anchors, self.lo, self.hi, self.nx, k, seed, s.closed_loop_length, s.hold,
                       s.x_noise, s.u_spread, domain=self.domain)
            if k == n:
                return c
            blo, bhi = self.lo.copy(), self.hi.copy()
            if s.band is not None:
                blo[0], bhi[0] = max(blo[0], s.band[0]), min(bhi[0], s.band[1])
            t = grid_t(self.step, blo, bhi, self.nx, n - k, seed, s.length, s.hold, domain=self.domain)
            return Samples(np.vstack([c.Z, t.Z]), np.vstack([c.Xn, t.Xn]), "C")
        raise MmpsError(f"unknown grid {name!r}; choose one of {', '.join(GRIDS + ANCHORED_GRIDS)}")

    def _steady(self, v: np.ndarray) -> np.ndarray:
        """Steady straight driving: the first state (speed) at ``v``, the others at 0 (or the box point nearest)."""
        X = np.zeros((len(v), self.nx))
        X[:, 0] = v
        return np.clip(X, self.lo[: self.nx], self.hi[: self.nx])

    def region_sampler(self):
        """Uniform samples of the box whose states lie in the operating domain."""
        box = box_sampler(self.lo, self.hi)
        if self.domain is None:
            return box

        def sample(n: int, rng: np.random.Generator) -> np.ndarray:
            parts, k = [], 0
            for _ in range(1000):
                Z = box(4 * n, rng)
                Z = Z[self.domain(Z[:, : self.nx])]
                parts.append(Z)
                k += len(Z)
                if k >= n:
                    return np.vstack(parts)[:n]
            raise MmpsError("the operating domain holds almost none of the box; widen --domain")
        return sample

    def mixed_sampler(self, share: float = 0.5):
        """A share ``share`` of T-grid points (where the model drives), the rest :meth:`region_sampler`."""
        region = self.region_sampler()

        def sample(n: int, rng: np.random.Generator) -> np.ndarray:
            k = int(round(share * n))
            parts = [region(n - k, rng)]
            if k:
                parts.append(self.grid("T", k, int(rng.integers(2**31))).Z)
            return np.vstack(parts)
        return sample

    def segments(self, starts: np.ndarray, n: int, seed: int) -> Segments:
        """``n`` true segments of ``multistep`` steps around ``starts`` (grid C's noise), with their mirror images."""
        s = self.settings
        seg = segments(self.step, starts, self.lo, self.hi, self.nx, n, s.multistep, seed, s.x_noise, s.u_spread,
                       s.hold, domain=self.domain)
        return seg.mirrored(self.mirror)

    def maneuver_segments(self, horizon: int) -> Segments:
        """Every window of ``horizon`` steps of the maneuvers' inputs, from the maneuver's state, with the true
        states of the nonlinear map (the MPC's prediction task along the reference); windows that start
        where the model predicts (:meth:`in_use`)."""
        X, U = [], []
        for Z in self.maneuvers.values():
            for k in np.flatnonzero(self.in_use(Z[: len(Z) - horizon + 1])):
                X.append(Z[k, : self.nx])
                U.append(Z[k: k + horizon, self.nx:])
        nu = len(self.lo) - self.nx
        if not X:
            return Segments(np.zeros((0, horizon + 1, self.nx)), np.zeros((0, horizon, nu)))
        U = np.array(U).reshape(len(U), horizon, nu)
        traj = [np.array(X).reshape(len(X), self.nx)]
        for j in range(horizon):
            traj.append(self.step(traj[-1], U[:, j]))
        return Segments(np.stack(traj, axis=1), U)

    def maneuver_samples(self) -> tuple[np.ndarray, np.ndarray]:
        if not self.maneuvers:
            return np.zeros((0, len(self.lo))), np.zeros((0, self.nx))
        Z = np.vstack(list(self.maneuvers.values()))
        Z = Z[self.in_use(Z)]
        return Z, self.step(Z[:, : self.nx], Z[:, self.nx:])


def load_for_fit(path: str | Path) -> Problem:
    """The spec without its ``hybrid:`` section and hybrid controllers (fitting must work before the
    fitted files it will write exist)."""
    import yaml

    from mmps.spec import loads
    from mmps.spec.safeyaml import load_yaml

    raw = load_yaml(Path(path), str(path))
    if isinstance(raw, dict):
        raw = dict(raw)
        raw.pop("hybrid", None)
        ctrl = raw.get("controllers")
        if isinstance(ctrl, dict):
            raw["controllers"] = {k: v for k, v in ctrl.items()
                                  if not (isinstance(v, dict) and v.get("model") not in (None, "nonlinear"))}
    return loads(yaml.safe_dump(raw, sort_keys=False), file=path)


# ------------------------------------------------------------------------------------------ models
def fit_hybrid_model(ctx: FitContext, grid: str, progress: Callable | None = None) -> tuple[HybridModel, dict]:
    """Fit the prediction model on grid ``R``, ``S`` or ``T``; report errors on held-out T and maneuvers."""
    s = ctx.settings
    t0 = time.perf_counter()
    train = ctx.grid(grid, s.samples, s.seed)
    Z, Xn = ctx.mirrored(train.Z, train.Xn)
    outputs = fit_model(Z, Xn, ctx.problem.space, ctx.states, ctx.modes, n_restarts=s.restarts,
                        seed=s.seed, progress=progress)
    tuning = None
    if s.multistep > 0:
        one_step = outputs
        starts = ctx.anchors if ctx.anchors is not None else train.Z
        seg = ctx.segments(starts, s.multistep_segments, s.seed)
        outputs, tuning = fine_tune(outputs, ctx.states, seg, ctx.scale, ctx.span, ctx.problem.space,
                                    keep_zeros=s.multistep_keep_zeros)
        held_out = ctx.segments(starts, s.multistep_segments, s.seed + 1000)
        tuning = {"horizon": s.multistep, "segments": len(seg), "train_loss": tuning,
                  "held_out": {"one_step_fit": _horizon_summary(ctx, one_step, held_out),
                               "tuned": _horizon_summary(ctx, outputs, held_out)}}
    seconds = time.perf_counter() - t0
    report = model_report(ctx, outputs)
    if tuning is not None:
        report["multistep"] = rounded(tuning)
        man = ctx.maneuver_segments(s.multistep)
        if len(man):
            report["multistep"]["maneuvers"] = {"one_step_fit": _horizon_summary(ctx, one_step, man),
                                                "tuned": _horizon_summary(ctx, outputs, man)}
    report.update(grid=grid, seconds=round(seconds, 2), samples=len(train),
                  modes={k: list(v) for k, v in ctx.modes.items()},
                  binaries_per_step=int(sum(p + m for p, m in ctx.modes.values())))
    fit = {"method": "MmpsRegressor on increments (mmps.fit)", "grid": grid, "settings": s.record(),
           "report": report}
    return HybridModel(grid, outputs, source="fit", fit=fit), report


def _horizon_summary(ctx: FitContext, outputs, seg: Segments) -> dict:
    """The multi-step loss and the RMSE (% of range) per state at ``j = 1`` and ``j = H`` over ``seg``."""
    return horizon_summary(rollout_errors(outputs, ctx.states, seg, ctx.scale, ctx.span), len(seg))


def horizon_summary(r: dict, n: int) -> dict:
    """``{loss, rmse_pct_j1, rmse_pct_jH, n}`` of a :func:`~mmps.fit.multistep.horizon_errors` result."""
    by = r["rmse_pct_by_step"]
    return rounded({"loss": r["loss"], "rmse_pct_j1": {k: v[0] for k, v in by.items()},
                     "rmse_pct_jH": {k: v[-1] for k, v in by.items()}, "n": n})


def model_report(ctx: FitContext, outputs) -> dict:
    """One-step errors on held-out T-grid samples (seed + 1000) and along every maneuver, and on the held-out
    samples the % of wrong-signed one-step responses per state and input (:func:`~mmps.fit.model.gain_sign_errors`;
    None where the input does not move the state)."""
    s = ctx.settings
    test = ctx.grid("T", s.test_samples, s.seed + 1000)
    report = {"held_out_T": model_errors(outputs, test.Z, test.Xn, ctx.states, ctx.span).as_dict()}
    signs = gain_sign_errors(outputs, test.Z, ctx.step, ctx.states, ctx.problem.input_names, ctx.lo[ctx.nx:],
                             ctx.hi[ctx.nx:])
    report["gain_signs_wrong_pct"] = {st: {u: None if np.isnan(v) else v for u, v in d.items()}
                                      for st, d in signs.items()}
    man = {}
    for n, Z in ctx.maneuvers.items():
        Z = Z[ctx.in_use(Z)]
        if not len(Z):
            continue
        Xn = ctx.step(Z[:, : ctx.nx], Z[:, ctx.nx:])
        man[n] = model_errors(outputs, Z, Xn, ctx.states, ctx.span).as_dict()
    if man:
        Z, Xn = ctx.maneuver_samples()
        report["maneuvers_all"] = model_errors(outputs, Z, Xn, ctx.states, ctx.span).as_dict()
        report["maneuvers"] = man
    return rounded(report)


# ------------------------------------------------------------------------------------------ constraints
def fit_hybrid_constraint(ctx: FitContext, kind: str) -> tuple[HybridConstraint, dict]:
    """Fit RMP, BMP, REL or BEL; report coverage / false feasible on fresh region, box and near points."""
    if kind not in CONSTRAINTS:
        raise MmpsError(f"unknown constraint approximation {kind!r}; choose one of {', '.join(CONSTRAINTS)}")
    s = ctx.settings
    rng = np.random.default_rng([s.seed, 10 + CONSTRAINTS.index(kind)])
    sampler = ctx.mixed_sampler(s.trajectory_share)
    t0 = time.perf_counter()
    data = RegionData.draw(ctx.G, sampler, ctx.lo, ctx.hi, s.constraint_samples, rng)
    data = RegionData(*(ctx.mirrored(a) for a in (data.box, data.boundary, data.near)))
    calib = RegionData.draw(ctx.G, sampler, ctx.lo, ctx.hi, s.constraint_samples, rng)
    counts = s.constraint_modes.get(kind, DEFAULT_CONSTRAINT_MODES[kind])
    boundary = kind.startswith("B")
    space = ctx.problem.space
    if kind in ("RMP", "BMP"):
        c = fit_mmps_constraint(kind, ctx.G, space, ctx.lo, ctx.hi, data, calib, tuple(counts), boundary,
                                ff_target=s.ff_target, seed=s.seed, n_restarts=s.constraint_restarts)
        size = {"modes": list(c.modes), "binaries_per_step": int(sum(c.modes))}
    else:
        c = fit_ellipsoid_constraint(kind, ctx.G, space, ctx.lo, ctx.hi, data, calib, int(counts), boundary,
                                     ff_target=s.ff_target, seed=s.seed)
        size = {"ellipsoids": int(c.union.count), "binaries_per_step": int(c.union.count)}
    seconds = time.perf_counter() - t0
    report = constraint_report(ctx, c)
    report.update(kind=kind, seconds=round(seconds, 2), samples=s.constraint_samples, **size)
    fit = {"method": f"{kind} (mmps.fit.constraints)", "settings": s.record(), "report": report}
    return replace(c, fit=fit), report


def constraint_report(ctx: FitContext, c: HybridConstraint) -> dict:
    """Coverage and false feasible on fresh samples: uniform in the domain, uniform in the box, held-out
    T-grid points, near the boundary, and the maneuvers."""
    s = ctx.settings
    rng = np.random.default_rng([s.seed, 99])
    test = RegionData.draw(ctx.G, ctx.region_sampler(), ctx.lo, ctx.hi, s.test_samples, rng)
    box = box_sampler(ctx.lo, ctx.hi)(s.test_samples, rng)
    traj = ctx.grid("T", s.test_samples, s.seed + 1000).Z
    out = {}
    for name, Z in (("domain", test.box), ("box", box), ("trajectories", traj), ("near_boundary", test.near)):
        out[name] = rates(accepts(c, Z), feasible(ctx.G, Z))
    if ctx.maneuvers:
        Z, _ = ctx.maneuver_samples()
        out["maneuvers"] = rates(accepts(c, Z), feasible(ctx.G, Z))
    return rounded(out)


def rounded(d):
    """A report with its floats rounded to 6 decimals (and its keys as strings), for the YAML files."""
    if isinstance(d, dict):
        return {str(k): rounded(v) for k, v in d.items()}
    if isinstance(d, float):
        return round(d, 6)
    return d
