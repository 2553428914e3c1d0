"""A generic multiple-shooting NLP of the paper's MPC problem, built once with CasADi (symbols only).

Decision vector ``w = (x(1..Np), u(0..Np-1), e_x(1..Np), e_u(0..Np-1))`` (each block row-major by
step), parameters ``p = (x0, x_ref(1..Np), u_ref(0..Np-1))``::

    min   sum_k Theta_x e_x(k) + Theta_u e_u(k)
    s.t.  x(k+1) = F(x(k), u(k)),                    k = 0..Np-1, x(0) = x0   (multiple shooting)
          g_lo <= G(x(k), u(k)) <= g_hi,             k = 0..Np-1              (if G is given)
          -e_x <= x - x_ref <= e_x,  -e_u <= u - u_ref <= e_u,  bounds on x, u

``F`` and ``G`` are ``casadi.Function`` objects ``(x, u) -> ...``; both are mapped over the horizon
(``Function.map``). The lean form (default) has a slack only for a state or input whose weight is
nonzero and no ``e >= 0`` bounds (implied by ``-e <= v - v_ref <= e``); ``lean=False`` keeps a slack for
every variable with ``e >= 0``, the paper's literal form, for ablation. The solver is built from
:attr:`NlpProblem.nlp` by :mod:`mmps.solvers.ipopt`; this module also gives the start vectors and the
shift of a previous solution (primal and multipliers) by one step. The same builder serves the
nonlinear model (NL-1, NL-5, NL-RTI) and the smoothed hybrid model (:mod:`mmps.encode.smooth`).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field

import numpy as np

from mmps.errors import EncodeError


def shift_blocks(v, blocks: list[np.ndarray]) -> np.ndarray:
    """``v`` with every block (an ``(Np, n)`` index array by step) moved one step earlier, its last step
    repeated; entries outside the blocks are kept."""
    v = np.asarray(v, float).reshape(-1)
    out = v.copy()
    for b in blocks:
        if len(b) > 1:
            out[b[:-1]] = v[b[1:]]
            out[b[-1]] = v[b[-1]]
    return out


@dataclass
class NlpProblem:
    """The built NLP: ``nlp`` (the CasADi dict ``x, p, f, g``), index arrays ``x_idx (Np, nx)`` (for
    ``x(1..Np)``), ``u_idx (Np, nu)``, ``ex_idx`` / ``eu_idx`` (``(Np, len(ex_cols))``: slacks of the
    weighted states ``ex_cols`` / inputs ``eu_cols``) into ``w``; the bounds ``lbw``/``ubw``, ``lbg``/``ubg``
    of every solve; ``w_blocks`` / ``g_blocks`` group ``w`` and ``g`` by step (for shifting)."""

    nlp: dict
    horizon: int
    nx: int
    nu: int
    x_idx: np.ndarray
    u_idx: np.ndarray
    ex_idx: np.ndarray
    eu_idx: np.ndarray
    ex_cols: np.ndarray
    eu_cols: np.ndarray
    lbw: np.ndarray
    ubw: np.ndarray
    lbg: np.ndarray
    ubg: np.ndarray
    w_blocks: list[np.ndarray]
    g_blocks: list[np.ndarray]
    name: str = "mpc_nlp"
    feas_tol: float = 1e-6
    g_fun: object = None
    info: dict = field(default_factory=dict)

    @property
    def num_w(self) -> int:
        return self.lbw.size

    @property
    def num_g(self) -> int:
        return self.lbg.size

    def digest(self) -> str:
        """SHA-256 of the serialized NLP functions ``(w, p) -> (f, g)``: equal NLPs, equal digest."""
        import casadi as ca

        fn = ca.Function("nlp", [self.nlp["x"], self.nlp["p"]], [self.nlp["f"], self.nlp["g"]])
        return hashlib.sha256(fn.serialize().encode()).hexdigest()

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
        X, U = np.asarray(X, float), np.asarray(U, float)
        w = np.zeros(self.num_w)
        w[self.x_idx] = X
        w[self.u_idx] = U
        w[self.ex_idx] = np.abs(X - np.asarray(xref, float))[:, self.ex_cols]
        w[self.eu_idx] = np.abs(U - uref)[:, self.eu_cols]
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

    def shifted_multipliers(self, lam_x, lam_g) -> tuple[np.ndarray, np.ndarray]:
        """The previous solution's bound and constraint multipliers shifted by one step, as the primal."""
        return shift_blocks(lam_x, self.w_blocks), shift_blocks(lam_g, self.g_blocks)

    def violation(self, g) -> float:
        """The largest bound violation of constraint values ``g``."""
        g = np.asarray(g, float).reshape(-1)
        return float(max(np.max(self.lbg - g, initial=0.0), np.max(g - self.ubg, initial=0.0)))


def build_nlp(F, G=None, horizon: int = 10, *, x_bounds, u_bounds, theta_x, theta_u, g_bounds=None,
              lean: bool = True, name: str = "mpc_nlp") -> NlpProblem:
    """Build the multiple-shooting NLP once (see the module docstring).

    ``x_bounds = (lo, hi)`` over the states (applied to ``x(1..Np)``), ``u_bounds = (lo, hi)`` over the
    inputs, ``g_bounds = (lo, hi)`` over ``G``'s outputs, ``theta_x``/``theta_u`` the diagonal weights.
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
    ex_cols = np.flatnonzero(theta_x != 0) if lean else np.arange(nx)
    eu_cols = np.flatnonzero(theta_u != 0) if lean else np.arange(nu)

    X, U = ca.MX.sym("x", nx, Np), ca.MX.sym("u", nu, Np)
    EX, EU = ca.MX.sym("e_x", ex_cols.size, Np), ca.MX.sym("e_u", eu_cols.size, Np)
    x0, XR, UR = ca.MX.sym("x0", nx), ca.MX.sym("xref", nx, Np), ca.MX.sym("uref", nu, Np)
    Xprev = ca.horzcat(x0, X[:, : Np - 1]) if Np > 1 else x0
    rows: list[tuple[object, np.ndarray, np.ndarray]] = [  # (values (n, Np), lo (n,), hi (n,)) per row block
        (X - F.map(Np)(Xprev, U), np.zeros(nx), np.zeros(nx))]
    if G is not None:
        if not isinstance(G, ca.Function) or G.n_in() != 2:
            raise EncodeError("build_nlp: G must be a casadi.Function (x, u) -> constraint values")
        ng = G.size1_out(0)
        if g_bounds is None:
            raise EncodeError("build_nlp: G needs g_bounds=(lo, hi)")
        glo, ghi = (np.broadcast_to(np.asarray(b, float), (ng,)) for b in g_bounds)
        rows.append((G.map(Np)(Xprev, U), glo, ghi))
    inf = np.inf
    for V, E, R, cols in ((X, EX, XR, ex_cols), (U, EU, UR, eu_cols)):
        if cols.size:
            D = V[cols.tolist(), :] - R[cols.tolist(), :]
            rows += [(D - E, np.full(cols.size, -inf), np.zeros(cols.size)),
                     (D + E, np.zeros(cols.size), np.full(cols.size, inf))]
    g_parts, lbg, ubg, g_blocks, off = [], [], [], [], 0
    for values, lo, hi in rows:  # column-major vec of (n, Np): index k*n + s
        n = lo.size
        g_parts.append(ca.vec(values))
        lbg.append(np.tile(lo, Np))
        ubg.append(np.tile(hi, Np))
        g_blocks.append(off + np.arange(Np * n).reshape(Np, n))
        off += Np * n
    w = ca.vertcat(ca.vec(X), ca.vec(U), ca.vec(EX), ca.vec(EU))
    f = ca.dot(ca.DM(np.tile(theta_x[ex_cols], Np)), ca.vec(EX)) + ca.dot(ca.DM(np.tile(theta_u[eu_cols], Np)),
                                                                         ca.vec(EU))
    p = ca.vertcat(x0, ca.vec(XR), ca.vec(UR))
    g = ca.vertcat(*g_parts)

    def idx(offset: int, n: int) -> np.ndarray:
        return offset + np.arange(Np * n).reshape(Np, n)

    x_idx = idx(0, nx)
    u_idx = idx(nx * Np, nu)
    ex_idx = idx((nx + nu) * Np, ex_cols.size)
    eu_idx = idx((nx + nu + ex_cols.size) * Np, eu_cols.size)
    e_lo = -inf if lean else 0.0
    n_e = (ex_cols.size + eu_cols.size) * Np
    lbw = np.concatenate([np.tile(xlo, Np), np.tile(ulo, Np), np.full(n_e, e_lo)])
    ubw = np.concatenate([np.tile(xhi, Np), np.tile(uhi, Np), np.full(n_e, inf)])
    blocks = [b for b in (x_idx, u_idx, ex_idx, eu_idx) if b.size]
    return NlpProblem({"x": w, "p": p, "f": f, "g": g}, Np, nx, nu, x_idx, u_idx, ex_idx, eu_idx, ex_cols, eu_cols,
                      lbw, ubw, np.concatenate(lbg), np.concatenate(ubg), blocks, g_blocks, name=name,
                      g_fun=ca.Function("g", [w, p], [g]), info={"lean": lean})
