"""A generic multiple-shooting NLP of the paper's MPC problem, built once with CasADi + IPOPT.

Decision vector ``w = (x(1..Np), u(0..Np-1), e_x(1..Np), e_u(0..Np-1))`` (each block row-major by
step), parameters ``p = (x0, x_ref(1..Np), u_ref(0..Np-1))``::

    min   sum_k Theta_x e_x(k) + Theta_u e_u(k)
    s.t.  x(k+1) = F(x(k), u(k)),                    k = 0..Np-1, x(0) = x0   (multiple shooting)
          g_lo <= G(x(k), u(k)) <= g_hi,             k = 0..Np-1              (if G is given)
          -e_x <= x - x_ref <= e_x,  -e_u <= u - u_ref <= e_u,  bounds on x, u, e >= 0

``F`` and ``G`` are ``casadi.Function`` objects ``(x, u) -> ...``; both are mapped over the horizon
(``Function.map``) and the solver is created once (``nlpsol('ipopt')``); a solve only passes ``p``,
the start and the bounds. The same builder serves the nonlinear model (NL-1, NL-5) and the smoothed
hybrid model (:mod:`mmps.encode.smooth`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from mmps.errors import EncodeError
from mmps.solvers.base import Solution

#: options that go to ``nlpsol`` itself, not to IPOPT (e.g. ``jit=True, compiler="shell"`` to compile
#: the derivative functions with the system's C compiler)
_NLPSOL_KEYS = ("print_time", "jit", "compiler", "jit_options", "expand")
#: IPOPT return statuses by our vocabulary
_LOCAL = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
_INFEASIBLE = ("Infeasible_Problem_Detected",)
_LIMIT = ("Maximum_Iterations_Exceeded", "Maximum_CpuTime_Exceeded", "Maximum_WallTime_Exceeded")


@dataclass
class NlpModel:
    """The built NLP; index arrays ``x_idx (Np, nx)`` (for ``x(1..Np)``), ``u_idx``, ``ex_idx``, ``eu_idx``
    into ``w``; ``lbw``/``ubw`` and ``lbg``/``ubg`` are the bounds passed to every solve."""

    solver: object
    horizon: int
    nx: int
    nu: int
    x_idx: np.ndarray
    u_idx: np.ndarray
    ex_idx: np.ndarray
    eu_idx: np.ndarray
    lbw: np.ndarray
    ubw: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    feas_tol: float = 1e-6
    g_fun: object = None
    info: dict = field(default_factory=dict)

    @property
    def num_w(self) -> int:
        return self.lbw.size

    def parameters(self, x0, xref, uref=None) -> np.ndarray:
        x0 = np.asarray(x0, float).reshape(-1)
        xref = np.asarray(xref, float)
        if x0.shape != (self.nx,) or xref.shape != (self.horizon, self.nx):
            raise EncodeError(f"NLP parameters: x0 must have {self.nx} entries and x_ref shape "
                              f"({self.horizon}, {self.nx}); got {x0.shape} and {xref.shape}")
        uref = np.zeros((self.horizon, self.nu)) if uref is None else np.asarray(uref, float)
        return np.concatenate([x0, xref.ravel(), uref.ravel()])

    def states_of(self, w, x0=None) -> np.ndarray:
        """``x(1..Np)`` (or ``x(0..Np)`` when ``x0`` is given)."""
        X = np.asarray(w, float)[self.x_idx]
        return X if x0 is None else np.vstack([np.asarray(x0, float)[None], X])

    def inputs_of(self, w) -> np.ndarray:
        return np.asarray(w, float)[self.u_idx]

    def guess(self, X, U, xref, uref=None) -> np.ndarray:
        """A full start vector from state and input trajectories, slacks made consistent."""
        uref = np.zeros((self.horizon, self.nu)) if uref is None else np.asarray(uref, float)
        w = np.zeros(self.num_w)
        w[self.x_idx] = X
        w[self.u_idx] = U
        w[self.ex_idx] = np.abs(np.asarray(X) - xref)
        w[self.eu_idx] = np.abs(np.asarray(U) - uref)
        return np.clip(w, self.lbw, self.ubw)

    def initial_guess(self, kind: str, xref, rng: np.random.Generator | None = None) -> np.ndarray:
        """``lower``, ``upper``, ``center`` of the box, or ``random`` in it (NL-5's starts, DESIGN section 2)."""
        lo = np.where(np.isfinite(self.lbw), self.lbw, 0.0)
        hi = np.where(np.isfinite(self.ubw), self.ubw, 0.0)
        if kind == "lower":
            w = lo
        elif kind == "upper":
            w = hi
        elif kind == "center":
            w = 0.5 * (lo + hi)
        elif kind == "random":
            w = (rng or np.random.default_rng(0)).uniform(lo, hi)
        else:
            raise EncodeError(f"unknown start {kind!r}; expected lower, upper, center or random")
        return self.guess(w[self.x_idx], w[self.u_idx], np.asarray(xref, float))

    def shifted_start(self, prev, xref, uref=None) -> np.ndarray:
        """The previous plan shifted by one step (last step repeated), slacks recomputed for ``xref``."""
        X, U = self.states_of(prev), self.inputs_of(prev)
        X = np.vstack([X[1:], X[-1:]])
        U = np.vstack([U[1:], U[-1:]])
        return self.guess(X, U, np.asarray(xref, float), uref)

    def solve(self, x0, xref, uref=None, start=None, lam_g=None) -> Solution:
        """One IPOPT solve; ``start`` defaults to the box centre. ``info['lam_g']`` holds the duals."""
        p = self.parameters(x0, xref, uref)
        w0 = self.initial_guess("center", xref) if start is None else np.asarray(start, float)
        args = dict(x0=w0, p=p, lbx=self.lbw, ubx=self.ubw, lbg=self.lbg, ubg=self.ubg)
        if lam_g is not None:
            args["lam_g0"] = lam_g
        t0 = time.perf_counter()
        res = self.solver(**args)
        elapsed = time.perf_counter() - t0
        stats = self.solver.stats()
        ret = stats.get("return_status", "")
        w = np.array(res["x"], float).reshape(-1)
        g = np.array(res["g"], float).reshape(-1)
        viol = float(max(np.max(self.lbg - g, initial=0.0), np.max(g - self.ubg, initial=0.0)))
        if ret in _LOCAL:
            status = "locally_optimal"
        elif ret in _INFEASIBLE:
            status = "infeasible"
        elif ret in _LIMIT:
            status = "time_limit_feasible" if viol <= self.feas_tol else "time_limit_infeasible"
        else:
            status = "error"
        ok = status in ("locally_optimal", "time_limit_feasible")
        return Solution(status=status, x=w if ok else None, objective=float(res["f"]) if ok else float("nan"),
                        gap=float("nan"), time=elapsed, nodes=0, solver="ipopt", message=ret,
                        info={"iterations": stats.get("iter_count", 0), "violation": viol,
                              "lam_g": np.array(res["lam_g"], float).reshape(-1), "w": w})


def build_nlp(F, G=None, horizon: int = 10, *, x_bounds, u_bounds, theta_x, theta_u, g_bounds=None,
              ipopt_options: dict | None = None, time_limit: float | None = None, name: str = "mpc_nlp") -> NlpModel:
    """Build the multiple-shooting NLP once (see the module docstring).

    ``x_bounds = (lo, hi)`` over the states (applied to ``x(1..Np)``), ``u_bounds = (lo, hi)`` over the
    inputs, ``g_bounds = (lo, hi)`` over ``G``'s outputs, ``theta_x``/``theta_u`` the diagonal weights.
    ``ipopt_options`` are passed as ``ipopt.<key>``; output is silenced by default.
    """
    import casadi as ca

    if not isinstance(F, ca.Function) or F.n_in() != 2 or F.n_out() != 1:
        raise EncodeError("build_nlp: F must be a casadi.Function (x, u) -> x_next")
    nx, nu = F.size1_in(0), F.size1_in(1)
    if F.size1_out(0) != nx:
        raise EncodeError(f"build_nlp: F maps {nx} states to {F.size1_out(0)} values; it must return {nx}")
    if not (isinstance(horizon, (int, np.integer)) and horizon >= 1):
        raise EncodeError(f"the horizon must be a positive integer, got {horizon!r}")
    Np = int(horizon)
    xlo, xhi = (np.broadcast_to(np.asarray(b, float), (nx,)) for b in x_bounds)
    ulo, uhi = (np.broadcast_to(np.asarray(b, float), (nu,)) for b in u_bounds)
    theta_x = np.broadcast_to(np.asarray(theta_x, float), (nx,))
    theta_u = np.broadcast_to(np.asarray(theta_u, float), (nu,))

    X, U = ca.MX.sym("x", nx, Np), ca.MX.sym("u", nu, Np)
    EX, EU = ca.MX.sym("e_x", nx, Np), ca.MX.sym("e_u", nu, Np)
    x0, XR, UR = ca.MX.sym("x0", nx), ca.MX.sym("xref", nx, Np), ca.MX.sym("uref", nu, Np)
    Xprev = ca.horzcat(x0, X[:, : Np - 1]) if Np > 1 else x0
    g = [ca.vec(X - F.map(Np)(Xprev, U))]
    lbg, ubg = [np.zeros(nx * Np)], [np.zeros(nx * Np)]
    if G is not None:
        if not isinstance(G, ca.Function) or G.n_in() != 2:
            raise EncodeError("build_nlp: G must be a casadi.Function (x, u) -> constraint values")
        ng = G.size1_out(0)
        if g_bounds is None:
            raise EncodeError("build_nlp: G needs g_bounds=(lo, hi)")
        glo, ghi = (np.broadcast_to(np.asarray(b, float), (ng,)) for b in g_bounds)
        g.append(ca.vec(G.map(Np)(Xprev, U)))
        lbg.append(np.tile(glo, Np))
        ubg.append(np.tile(ghi, Np))
    inf = np.inf
    for V, E, R in ((X, EX, XR), (U, EU, UR)):
        n = V.shape[0] * Np
        g += [ca.vec(V - R - E), ca.vec(V - R + E)]
        lbg += [np.full(n, -inf), np.zeros(n)]
        ubg += [np.zeros(n), np.full(n, inf)]
    w = ca.vertcat(ca.vec(X), ca.vec(U), ca.vec(EX), ca.vec(EU))  # column-major vec: index k*n + s
    f = ca.dot(ca.DM(np.tile(theta_x, Np)), ca.vec(EX)) + ca.dot(ca.DM(np.tile(theta_u, Np)), ca.vec(EU))
    p = ca.vertcat(x0, ca.vec(XR), ca.vec(UR))
    opts = {"ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False}
    if time_limit is not None:
        opts["ipopt.max_wall_time"] = float(time_limit)
    for k, v in (ipopt_options or {}).items():
        opts[k if "." in k or k in _NLPSOL_KEYS else f"ipopt.{k}"] = v
    from mmps.solvers.quiet import silence_stdout

    with silence_stdout():
        solver = ca.nlpsol(name, "ipopt", {"x": w, "p": p, "f": f, "g": ca.vertcat(*g)}, opts)

    def idx(offset: int, n: int) -> np.ndarray:
        return offset + np.arange(Np * n).reshape(Np, n)

    x_idx = idx(0, nx)
    u_idx = idx(nx * Np, nu)
    ex_idx = idx((nx + nu) * Np, nx)
    eu_idx = idx((2 * nx + nu) * Np, nu)
    lbw = np.concatenate([np.tile(xlo, Np), np.tile(ulo, Np), np.zeros((nx + nu) * Np)])
    ubw = np.concatenate([np.tile(xhi, Np), np.tile(uhi, Np), np.full((nx + nu) * Np, inf)])
    return NlpModel(solver, Np, nx, nu, x_idx, u_idx, ex_idx, eu_idx, lbw, ubw, np.concatenate(lbg),
                    np.concatenate(ubg), g_fun=ca.Function("g", [w, p], [ca.vertcat(*g)]))
