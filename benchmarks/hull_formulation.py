"""Is the convex-hull (disjunctive) form of ``y = max_i phi_i(z)`` worth it? (issue 8)

For each control step of path ``a``'s closed loop (the tightened per-step MILP, as HiGHS gets it),
the step's MILP is solved twice: as mmps builds it (big-M), and with the convex hull of the graph of
every multi-mode max of the dynamics over the step's box added::

    z_j = sum_i w_ij,   lo_j d_i <= w_ij <= hi_j d_i,   y = sum_i (a_i' w_i + b_i d_i),
    (a_i - a_l)' w_i + (b_i - b_l) d_i >= 0   (l != i: mode i is the maximum on its piece)

(the ideal formulation of one max over a box; with ``d`` integral it selects the same points, so the
optimum is the same). Printed per step: the LP relaxation value of both, and the MILP time, simplex
iterations and objective of both, with the same MIP start and the same HiGHS settings::

    python benchmarks/hull_formulation.py                       # T-BMP, Np = 10, maneuver 2
    python benchmarks/hull_formulation.py --controller T-RMP --horizon 5 --steps 20
    python benchmarks/hull_formulation.py --form difference     # the hull of each f = max(P+) - max(P-)

``--form difference`` (issue 16) takes the hull of the graph of each Kripfganz difference over the
step's box instead: one piece per pair of plus and minus modes (both maximal), which the per-max
hulls relax independently (:func:`hull_rows`).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import scipy.sparse as sp  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))


def capture(problem, spec, horizon, ref, plant, steps):
    """The fast preset's closed loop; per step the tightened model's arrays, the z-boxes and the MIP
    start, recorded through the controller's back-end hook (``ctrl.backend``)."""
    from mmps.mpc import closed_loop
    from mmps.mpc.factory import make_controller

    ctrl = make_controller(problem, spec.name, horizon, time_limit=30.0, scale=False)  # hull rows in model units
    shots = []
    backend = ctrl.backend

    class Recording:
        CAPABILITIES = backend.CAPABILITIES

        @staticmethod
        def solve(a, options, start):
            Zlo, Zhi = _z_boxes(ctrl.tightener)  # the boxes of this step's (last) tightening
            shots.append({"cost": a.cost.copy(), "lb": a.lb.copy(), "ub": a.ub.copy(), "row_lo": a.row_lo.copy(),
                          "row_hi": a.row_hi.copy(), "data": a.data.copy(), "Zlo": Zlo, "Zhi": Zhi, "start": start})
            return backend.solve(a, options, start)

    ctrl.backend = Recording
    closed_loop(problem, ctrl, plant, ref, steps, x0=ref.states[0])
    return ctrl, shots


def _z_boxes(t):
    Np = t.mpc.horizon
    return (np.hstack([t.X_lo[:Np], np.tile(t.u_lo, (Np, 1))]), np.hstack([t.X_hi[:Np], np.tile(t.u_hi, (Np, 1))]))


class _Rows:
    """COO triplets of rows over an extended column space (new columns numbered from ``ncol``)."""

    def __init__(self, ncol: int):
        self.R, self.C, self.V, self.lo, self.hi, self.ncol, self.first = [], [], [], [], [], ncol, ncol

    def col(self) -> int:
        self.ncol += 1
        return self.ncol - 1

    def add(self, entries: dict, lo: float, hi: float) -> None:
        for c, v in entries.items():
            self.R.append(len(self.lo))
            self.C.append(c)
            self.V.append(v)
        self.lo.append(lo)
        self.hi.append(hi)

    def disjunction(self, pieces, z_cols, used, lo, hi) -> list[int]:
        """The hull of a union of polytopes over the box: per piece a weight ``l`` and a copy ``w`` of
        ``z``, ``lo l <= w <= hi l``, ``z = sum w``, the piece's rows ``G w + g l >= 0``; the weights."""
        lams, ws = [], []
        for G, g in pieces:
            lam = self.col()
            self.add({lam: 1.0}, 0.0, np.inf)
            w = {j: self.col() for j in used}
            for j in used:
                self.add({w[j]: 1.0, lam: -hi[j]}, -np.inf, 0.0)
                self.add({w[j]: 1.0, lam: -lo[j]}, 0.0, np.inf)
            for grow, gb in zip(G, g, strict=True):
                entries = {w[j]: grow[j] for j in used if grow[j] != 0}
                entries[lam] = gb
                self.add(entries, 0.0, np.inf)
            lams.append(lam)
            ws.append(w)
        for j in used:
            entries = {w[j]: 1.0 for w in ws}
            entries[int(z_cols[j])] = -1.0
            self.add(entries, 0.0, 0.0)
        self.ws = ws
        return lams

    def triplets(self):
        return self.R, self.C, self.V, self.lo, self.hi, self.ncol - self.first


def _dominates(modes, i) -> tuple[np.ndarray, np.ndarray]:
    """Rows ``(a_i - a_l)' z + (b_i - b_l) >= 0`` over ``l != i``: mode ``i`` is the maximum."""
    others = [l_ for l_ in range(modes.count) if l_ != i]
    return modes.A[i] - modes.A[others], modes.b[i] - modes.b[others]


def hull_rows(ctrl, shot, form: str = "max"):
    """The hull rows and columns of the dynamics over the step's box, as COO triplets over the extended
    column space ``(rows, cols, vals, row_lo, row_hi, n_new_cols)``. ``form="max"``: the hull of every
    multi-mode max ``y = max_i phi_i`` on its own (pieces: mode ``i`` maximal, ``d_i = l_i``);
    ``"difference"``: the hull of the graph of ``f = max(P+) - max(P-)`` (pieces: the pairs ``(i, j)``
    with ``p_i`` and ``m_j`` maximal, ``d+_i = sum_j l_ij``, ``d-_j = sum_i l_ij``), which couples the
    two maxes the big-M rows relax independently."""
    mpc, a = ctrl.mpc, ctrl.model
    rows = _Rows(a.num_cols)
    for k in range(mpc.horizon):
        for key, enc in mpc.encodings[k].items():
            if not key.startswith("f["):
                continue
            zi = np.asarray(enc.z_index)
            lo, hi = shot["Zlo"][k][zi], shot["Zhi"][k][zi]
            P, N = enc.plus, enc.minus
            if form == "max":
                for side in (P, N):
                    m = side.modes
                    if m.count < 2:
                        continue
                    used = np.flatnonzero(np.any(m.A != 0, axis=0))
                    lams = rows.disjunction([_dominates(m, i) for i in range(m.count)], side.z_cols, used, lo, hi)
                    entries = {side.y: 1.0}
                    for i, (lam, w) in enumerate(zip(lams, rows.ws, strict=True)):
                        entries.update({w[j]: -m.A[i, j] for j in used})
                        entries[lam] = -m.b[i]
                        rows.add({lam: 1.0, int(side.d[i]): -1.0}, 0.0, 0.0)
                    rows.add(entries, 0.0, 0.0)
                continue
            if P.modes.count * N.modes.count < 2:
                continue
            pairs = [(i, j) for i in range(P.modes.count) for j in range(N.modes.count)]
            used = np.flatnonzero(np.any(P.modes.A != 0, axis=0) | np.any(N.modes.A != 0, axis=0))
            pieces = []
            for i, j in pairs:
                (Gp, gp), (Gm, gm) = _dominates(P.modes, i), _dominates(N.modes, j)
                pieces.append((np.vstack([Gp, Gm]), np.concatenate([gp, gm])))
            lams = rows.disjunction(pieces, P.z_cols, used, lo, hi)
            entries = {int(P.y): 1.0, int(N.y): -1.0}
            for (i, j), lam, w in zip(pairs, lams, rows.ws, strict=True):
                entries.update({w[c]: -(P.modes.A[i, c] - N.modes.A[j, c]) for c in used})
                entries[lam] = -(P.modes.b[i] - N.modes.b[j])
            rows.add(entries, 0.0, 0.0)
            for i in range(P.modes.count):
                rows.add({**{lams[pairs.index((i, j))]: 1.0 for j in range(N.modes.count)}, int(P.d[i]): -1.0}, 0, 0)
            for j in range(N.modes.count):
                rows.add({**{lams[pairs.index((i, j))]: 1.0 for i in range(P.modes.count)}, int(N.d[j]): -1.0}, 0, 0)
    return rows.triplets()


def highs_model(ctrl, shot, hull: str | None, integer: bool):
    import highspy

    a = ctrl.model
    A = sp.csr_matrix((shot["data"], a.indices, a.indptr), shape=(a.num_rows, a.num_cols))
    cost, lb, ub, rlo, rhi = shot["cost"], shot["lb"], shot["ub"], shot["row_lo"], shot["row_hi"]
    is_int = a.is_int
    if hull:
        R, C, V, lo_r, hi_r, extra = hull_rows(ctrl, shot, hull)
        n = a.num_cols + extra
        H = sp.csr_matrix((V, (R, C)), shape=(len(lo_r), n))
        A = sp.vstack([sp.hstack([A, sp.csr_matrix((a.num_rows, extra))]), H]).tocsr()
        cost = np.concatenate([cost, np.zeros(extra)])
        lb = np.concatenate([lb, np.full(extra, -np.inf)])
        ub = np.concatenate([ub, np.full(extra, np.inf)])
        rlo, rhi = np.concatenate([rlo, lo_r]), np.concatenate([rhi, hi_r])
        is_int = np.concatenate([is_int, np.zeros(extra, bool)])
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = A.shape[1], A.shape[0]
    lp.col_cost_, lp.col_lower_, lp.col_upper_ = cost, lb, ub
    lp.row_lower_, lp.row_upper_ = rlo, rhi
    lp.offset_ = a.offset
    lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
    lp.a_matrix_.start_, lp.a_matrix_.index_ = A.indptr.astype(np.int32), A.indices.astype(np.int32)
    lp.a_matrix_.value_ = A.data
    if integer:
        kint, kcont = highspy.HighsVarType.kInteger, highspy.HighsVarType.kContinuous
        lp.integrality_ = [kint if i else kcont for i in is_int]
    return lp


def solve(ctrl, shot, hull: str | None, integer: bool):
    """``(seconds, objective, simplex iterations)``; ``hull``: None (big-M only) or a :func:`hull_rows` form."""
    from mmps.mpc.stages import FAST_HIGHS
    from mmps.solvers.base import SolveOptions
    from mmps.solvers.highs import new_highs

    h = new_highs(SolveOptions(threads=1, time_limit=30.0))
    if integer:
        for key, value in FAST_HIGHS.items():
            h.setOptionValue(key, value)
    h.passModel(highs_model(ctrl, shot, hull, integer))
    if integer and shot["start"] is not None:  # the binaries of the MIP start: the same incumbent for both
        idx = ctrl.mpc.integer_cols.astype(np.int32)
        h.setSolution(int(idx.size), idx, np.asarray(shot["start"][1], float)[idx])
    t0 = time.perf_counter()
    h.run()
    info = h.getInfo()
    return time.perf_counter() - t0, float(info.objective_function_value), int(info.simplex_iteration_count)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", default=str(ROOT / "specs" / "vehicle.yaml"))
    ap.add_argument("--controller", default="T-BMP")
    ap.add_argument("--horizon", type=int, default=10)
    ap.add_argument("--maneuver", type=int, default=2)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--form", choices=("max", "difference"), default="max",
                    help="the hull of each max alone, or of each Kripfganz difference (both maxes jointly)")
    args = ap.parse_args(argv)
    from mmps.bench.runner import maneuver_reference, problem_and_system
    from mmps.mpc import SystemPlant

    spec = str(Path(args.spec).resolve())
    problem, system = problem_and_system(spec)
    ref = maneuver_reference(spec, args.maneuver)
    ctrl, shots = capture(problem, problem.controllers[args.controller], args.horizon, ref, SystemPlant(system),
                          args.steps)
    print(f"# convex hull ({args.form}) vs big-M: {args.controller}, Np = {args.horizon}, maneuver {args.maneuver}, "
          f"{len(shots)} steps, HiGHS on 1 thread with REALTIME_HIGHS and the same MIP start\n")
    print("| step | LP big-M | LP hull | MILP big-M ms | MILP hull ms | iters big-M | iters hull | "
          "J big-M | J hull |")
    print("|---|---|---|---|---|---|---|---|---|")
    rows = []
    for k, shot in enumerate(shots):
        lp_b, lp_h = solve(ctrl, shot, None, False)[1], solve(ctrl, shot, args.form, False)[1]
        tb, jb, ib = solve(ctrl, shot, None, True)
        th, jh, ih = solve(ctrl, shot, args.form, True)
        rows.append((lp_b, lp_h, tb, th, ib, ih, jb, jh))
        print(f"| {k} | {lp_b:.4f} | {lp_h:.4f} | {1e3 * tb:.1f} | {1e3 * th:.1f} | {ib} | {ih} | {jb:.6f} | "
              f"{jh:.6f} |")
    r = np.array(rows)
    gap_b = np.mean(1 - r[:, 0] / np.maximum(r[:, 6], 1e-12))
    gap_h = np.mean(1 - r[:, 1] / np.maximum(r[:, 6], 1e-12))
    print(f"\nmean root gap of the LP relaxation: big-M {gap_b:.1%}, hull {gap_h:.1%}; MILP median "
          f"{1e3 * np.median(r[:, 2]):.1f} ms (big-M) vs {1e3 * np.median(r[:, 3]):.1f} ms (hull), "
          f"{np.median(r[:, 3]) / np.median(r[:, 2]):.2f}x; simplex iterations {r[:, 4].sum():.0f} vs "
          f"{r[:, 5].sum():.0f}; largest optimum difference {np.max(np.abs(r[:, 6] - r[:, 7])):.2e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
