"""A generic multiple-shooting NLP of the paper's MPC problem, built once with CasADi (symbols only).

Decision vector ``w = (x(1..Np), u(0..Np-1), e_x, e_u, e_du, s_x, s_g)`` (each block row-major by
step), parameters ``p = (x0, x_ref(1..Np), u_ref(0..Np-1))``, with ``offset=True`` the offsets
``d(0..Np-1)`` and, with input-rate terms, ``(u(-1), known)``::

    min   sum_k Theta_x(k) e_x(k) + Theta_u e_u(k) + Theta_du e_du(k) + W_x s_x(k) + W_g s_g(k)
    s.t.  x(k+1) = F(x(k), u(k)) (+ d(k)),           k = 0..Np-1, x(0) = x0   (multiple shooting)
          g_lo <= G(x(k), u(k)) <= g_hi,             k = 0..Np-1              (hard outputs of G)
          G(x(k), u(k)) - s_g <= g_hi,  G + s_g >= g_lo,  s_g >= 0           (soft outputs)
          -e_x <= x - x_ref <= e_x,  -e_u <= u - u_ref <= e_u,  bounds on x, u
          -e_du <= du(k) <= e_du,  |du(k)| <= du_max,  du(k) = u(k) - u(k-1)  (du(0) = 0 if u(-1) unknown)
          x - s_x <= x_hi,  x + s_x >= x_lo,  s_x >= 0                        (soft state box)

The optional terms are the hybrid path's (:func:`mmps.encode.mpc.build_mpc`, declared by the spec's
``mpc:`` section, :func:`mmps.encode.mpc.mpc_terms`), so a spec gives NL and hybrid controllers the
same optimisation problem: the terminal weight replaces ``Theta_x`` at ``k = Np``; a soft state box
widens the hard box by ``soft_margin`` of its width and pays ``W_x`` per unit outside the declared
one; a soft constraint pays ``W_g`` per unit outside its bounds (one slack: at most one side is
violated, so this is the hybrid path's ``s_lo + s_hi``); ``objective="quadratic"`` squares the
tracking and rate terms (``Theta (x - x_ref)^2``, no slacks) and keeps the soft penalties l1.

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
    f_fun: object = None
    info: dict = field(default_factory=dict)
    edu_idx: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), int))
    du_cols: np.ndarray = field(default_factory=lambda: np.arange(0))
    sx_idx: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), int))
    sx_cols: np.ndarray = field(default_factory=lambda: np.arange(0))
    sg_idx: np.ndarray = field(default_factory=lambda: np.zeros((0, 0), int))
    soft_box: tuple[np.ndarray, np.ndarray] | None = None
    soft_g: tuple[np.ndarray, np.ndarray] | None = None
    sg_cols: np.ndarray = field(default_factory=lambda: np.arange(0))
    gpath_fun: object = None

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

    def parameters(self, x0, xref, uref=None, u_prev=None, offset=None) -> np.ndarray:
        """``p`` for ``x0``, ``xref`` ``(Np, nx)``, ``uref`` ``(Np, nu)`` (default 0), when the NLP was
        built with ``offset=True`` the offsets ``d`` ``(Np, nx)`` (default 0; refused otherwise) and,
        when it has rate terms, ``u(-1)`` (None: unknown, the step-0 rate terms vanish)."""
        x0 = np.asarray(x0, float).reshape(-1)
        xref = np.asarray(xref, float)
        if x0.shape != (self.nx,) or xref.shape != (self.horizon, self.nx):
            raise EncodeError(f"NLP parameters: x0 must have {self.nx} entries and x_ref shape "
                              f"({self.horizon}, {self.nx}); got {x0.shape} and {xref.shape}")
        uref = np.zeros((self.horizon, self.nu)) if uref is None else np.asarray(uref, float)
        parts = [x0, xref.ravel(), uref.ravel()]
        if self.info.get("offset"):
            d = np.zeros((self.horizon, self.nx)) if offset is None else np.asarray(offset, float)
            if d.shape != (self.horizon, self.nx):
                raise EncodeError(f"NLP parameters: the offset must have shape ({self.horizon}, {self.nx}), "
                                  f"got {d.shape}")
            parts.append(d.ravel())
        elif offset is not None:
            raise EncodeError("NLP parameters: this NLP was built without an offset (build_nlp(offset=True))")
        if not self.info.get("rates"):
            return np.concatenate(parts)
        up = np.zeros(self.nu) if u_prev is None else np.asarray(u_prev, float).reshape(-1)
        return np.concatenate([*parts, up, [0.0 if u_prev is None else 1.0]])

    def states_of(self, w, x0=None) -> np.ndarray:
        """``x(1..Np)`` (or ``x(0..Np)`` when ``x0`` is given)."""
        X = np.asarray(w, float)[self.x_idx]
        return X if x0 is None else np.vstack([np.asarray(x0, float)[None], X])

    def inputs_of(self, w) -> np.ndarray:
        return np.asarray(w, float)[self.u_idx]

    def guess(self, X, U, xref, uref=None, u_prev=None, x0=None) -> np.ndarray:
        """A full start vector from state and input trajectories, slacks made consistent (the soft
        constraints' slacks need ``x0``; without it they start at 0)."""
        uref = np.zeros((self.horizon, self.nu)) if uref is None else np.asarray(uref, float)
        X, U = np.asarray(X, float), np.asarray(U, float)
        w = np.zeros(self.num_w)
        w[self.x_idx] = X
        w[self.u_idx] = U
        w[self.ex_idx] = np.abs(X - np.asarray(xref, float))[:, self.ex_cols]
        w[self.eu_idx] = np.abs(U - uref)[:, self.eu_cols]
        if self.du_cols.size:
            D = np.diff(U, axis=0, prepend=(U[:1] if u_prev is None else np.asarray(u_prev, float).reshape(1, -1)))
            w[self.edu_idx] = np.abs(D)[:, self.du_cols]
        if self.soft_box is not None:
            lo, hi = self.soft_box
            w[self.sx_idx] = np.maximum(np.maximum(X - hi, lo - X), 0.0)[:, self.sx_cols]
        if self.soft_g is not None and x0 is not None:
            Xp = np.vstack([np.asarray(x0, float).reshape(1, -1), X[:-1]])
            V = np.asarray(self.gpath_fun.map(self.horizon)(Xp.T, U.T), float).T[:, self.sg_cols]
            lo, hi = self.soft_g[0][self.sg_cols], self.soft_g[1][self.sg_cols]
            w[self.sg_idx] = np.maximum(np.maximum(V - hi, lo - V), 0.0)
        return np.clip(w, self.lbw, self.ubw)

    def initial_guess(self, kind: str, xref, rng: np.random.Generator | None = None, **context) -> np.ndarray:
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
        return self.guess(w[self.x_idx], w[self.u_idx], np.asarray(xref, float), **context)

    def rollout_guess(self, kind: str, x0, xref, rng: np.random.Generator | None = None, **context) -> np.ndarray:
        """The input ``lower``, ``upper``, ``center`` of its box, or ``random`` in it, held over the
        horizon, with the states of the model's rollout ``x(k+1) = F(x(k), u)`` from ``x0`` (clipped to
        the state box): a start that meets the dynamics wherever the box does not clip it."""
        if self.f_fun is None:
            raise EncodeError("rollout starts need the NLP's step map (build_nlp stores it as f_fun)")
        ulo, uhi = self.lbw[self.u_idx[0]], self.ubw[self.u_idx[0]]
        lo, hi = np.where(np.isfinite(ulo), ulo, 0.0), np.where(np.isfinite(uhi), uhi, 0.0)
        u = {"lower": lo, "upper": hi, "center": 0.5 * (lo + hi)}.get(kind)
        if u is None:
            if kind != "random":
                raise EncodeError(f"unknown start {kind!r}; expected lower, upper, center or random")
            u = (rng or np.random.default_rng(0)).uniform(lo, hi)
        xlo, xhi = self.lbw[self.x_idx[0]], self.ubw[self.x_idx[0]]
        X = np.empty((self.horizon, self.nx))
        x = np.asarray(x0, float).reshape(-1)
        for k in range(self.horizon):
            x = np.clip(np.asarray(self.f_fun(x, u), float).reshape(-1), xlo, xhi)
            X[k] = x
        return self.guess(X, np.tile(u, (self.horizon, 1)), np.asarray(xref, float), x0=x0, **context)

    def shifted_start(self, prev, xref, uref=None, **context) -> np.ndarray:
        """The previous plan shifted by one step (last step repeated), slacks recomputed for ``xref``
        (``context``: ``u_prev``, ``x0`` of :meth:`guess`)."""
        X, U = self.states_of(prev), self.inputs_of(prev)
        X = np.vstack([X[1:], X[-1:]])
        U = np.vstack([U[1:], U[-1:]])
        return self.guess(X, U, np.asarray(xref, float), uref, **context)

    def shifted_multipliers(self, lam_x, lam_g) -> tuple[np.ndarray, np.ndarray]:
        """The previous solution's bound and constraint multipliers shifted by one step, as the primal."""
        return shift_blocks(lam_x, self.w_blocks), shift_blocks(lam_g, self.g_blocks)

    def violation(self, g) -> float:
        """The largest bound violation of constraint values ``g``."""
        g = np.asarray(g, float).reshape(-1)
        return float(max(np.max(self.lbg - g, initial=0.0), np.max(g - self.ubg, initial=0.0)))


def build_nlp(F, G=None, horizon: int = 10, *, x_bounds, u_bounds, theta_x, theta_u, g_bounds=None,
              lean: bool = True, name: str = "mpc_nlp", theta_du=None, du_max=None, theta_terminal=None,
              soft_states=None, soft_margin: float = 0.1, g_soft=None, objective: str = "l1",
              offset: bool = False) -> NlpProblem:
    """Build the multiple-shooting NLP once (see the module docstring).

    ``x_bounds = (lo, hi)`` over the states (applied to ``x(1..Np)``), ``u_bounds = (lo, hi)`` over the
    inputs, ``g_bounds = (lo, hi)`` over ``G``'s outputs, ``theta_x``/``theta_u`` the diagonal weights.
    The optional terms are those of :func:`mmps.encode.mpc.build_mpc` (None or zeros: not built):
    ``theta_du`` / ``du_max`` (input-rate weights / bounds per input, with ``u(-1)`` a parameter),
    ``theta_terminal`` (the cost of ``e_x(Np)`` in place of ``theta_x``), ``soft_states`` (weights of
    the state box's l1 violation; the hard box widened by ``soft_margin`` of its width), ``g_soft``
    (per output of ``G``: the weight of its l1 violation, 0 = hard) and ``objective="quadratic"``
    (the tracking and rate terms squared; the soft penalties stay l1). ``offset``: the offsets
    ``d(k)`` added to the predicted dynamics are parameters (offset-free MPC; one NLP for every ``d``).
    """
    import casadi as ca

    if not isinstance(F, ca.Function) or F.n_in() != 2 or F.n_out() != 1:
        raise EncodeError("build_nlp: F must be a casadi.Function (x, u) -> x_next")
    nx, nu = F.size1_in(0), F.size1_in(1)
    if F.size1_out(0) != nx:
        raise EncodeError(f"build_nlp: F maps {nx} states to {F.size1_out(0)} values; it must return {nx}")
    if not (isinstance(horizon, (int, np.integer)) and horizon >= 1):
        raise EncodeError(f"the horizon must be a positive integer, got {horizon!r}")
    if objective not in ("l1", "quadratic"):
        raise EncodeError(f"the objective is 'l1' or 'quadratic', got {objective!r}")
    Np = int(horizon)
    xlo, xhi = (np.broadcast_to(np.asarray(b, float), (nx,)).copy() for b in x_bounds)
    ulo, uhi = (np.broadcast_to(np.asarray(b, float), (nu,)) for b in u_bounds)
    theta_x = np.broadcast_to(np.asarray(theta_x, float), (nx,))
    theta_u = np.broadcast_to(np.asarray(theta_u, float), (nu,))
    # per-step state weights (k = 1..Np): the terminal weight replaces theta_x at k = Np
    wx = np.tile(theta_x, (Np, 1))
    if theta_terminal is not None:
        wx[-1] = np.broadcast_to(np.asarray(theta_terminal, float), (nx,))
    wdu = _nonneg(theta_du, nu, "input-rate weights")
    rmax = None if du_max is None else np.broadcast_to(np.asarray(du_max, float), (nu,))
    wsx = _nonneg(soft_states, nx, "soft state-bound weights")
    quad = objective == "quadratic"
    rates = wdu is not None or (rmax is not None and bool(np.isfinite(rmax).any()))
    if wsx is not None:  # the hard box of a soft bound: the declared one widened by soft_margin of its width
        pad = soft_margin * (xhi - xlo)
        soft_lo, soft_hi = xlo.copy(), xhi.copy()
        xlo, xhi = np.where(wsx > 0, xlo - pad, xlo), np.where(wsx > 0, xhi + pad, xhi)
    l1 = not quad  # l1: slacks e with |v - ref| <= e; quadratic: the squares directly, no slacks
    ex_cols = (np.flatnonzero(np.any(wx != 0, axis=0)) if lean else np.arange(nx)) if l1 else np.arange(0)
    eu_cols = (np.flatnonzero(theta_u != 0) if lean else np.arange(nu)) if l1 else np.arange(0)
    du_cols = np.flatnonzero(wdu) if wdu is not None and l1 else np.arange(0)
    sx_cols = np.flatnonzero(wsx) if wsx is not None else np.arange(0)

    X, U = ca.MX.sym("x", nx, Np), ca.MX.sym("u", nu, Np)
    EX, EU = ca.MX.sym("e_x", ex_cols.size, Np), ca.MX.sym("e_u", eu_cols.size, Np)
    EDU, SX = ca.MX.sym("e_du", du_cols.size, Np), ca.MX.sym("s_x", sx_cols.size, Np)
    x0, XR, UR = ca.MX.sym("x0", nx), ca.MX.sym("xref", nx, Np), ca.MX.sym("uref", nu, Np)
    # u(-1) and whether it is known (1) or not (0: the step-0 rate terms vanish), only with rate terms
    UP, KNOWN = ca.MX.sym("u_prev", nu if rates else 0), ca.MX.sym("u_prev_known", 1 if rates else 0)
    DX = ca.MX.sym("d", nx if offset else 0, Np)  # the offsets d(k), a parameter (offset=True only)
    Xprev = ca.horzcat(x0, X[:, : Np - 1]) if Np > 1 else x0
    shoot = X - F.map(Np)(Xprev, U)
    rows: list[tuple[object, np.ndarray, np.ndarray]] = [  # (values (n, Np), lo (n,), hi (n,)) per row block
        (shoot - DX if offset else shoot, np.zeros(nx), np.zeros(nx))]
    n_gs = 0
    if G is not None:
        if not isinstance(G, ca.Function) or G.n_in() != 2:
            raise EncodeError("build_nlp: G must be a casadi.Function (x, u) -> constraint values")
        ng = G.size1_out(0)
        if g_bounds is None:
            raise EncodeError("build_nlp: G needs g_bounds=(lo, hi)")
        glo, ghi = (np.broadcast_to(np.asarray(b, float), (ng,)).copy() for b in g_bounds)
        wg = _nonneg(g_soft, ng, "soft constraint weights")
        gs_cols = np.flatnonzero(wg) if wg is not None else np.arange(0)
        GV = G.map(Np)(Xprev, U)
        hard_lo, hard_hi = glo.copy(), ghi.copy()
        hard_lo[gs_cols], hard_hi[gs_cols] = -np.inf, np.inf  # a soft output's bounds move to its slack rows
        rows.append((GV, hard_lo, hard_hi))
        n_gs = gs_cols.size
    SG = ca.MX.sym("s_g", n_gs, Np)
    inf = np.inf
    if n_gs:
        V = GV[gs_cols.tolist(), :]
        rows += [(V - SG, np.full(n_gs, -inf), ghi[gs_cols]), (V + SG, glo[gs_cols], np.full(n_gs, inf))]
    if sx_cols.size:
        V = X[sx_cols.tolist(), :]
        rows += [(V - SX, np.full(sx_cols.size, -inf), soft_hi[sx_cols]),
                 (V + SX, soft_lo[sx_cols], np.full(sx_cols.size, inf))]
    D = None
    if rates:  # u(k) - u(k-1), k = 0..Np-1; at k = 0 times the known flag
        D = ca.horzcat(KNOWN * (U[:, 0] - UP), U[:, 1:] - U[:, : Np - 1]) if Np > 1 else KNOWN * (U[:, 0] - UP)
        if rmax is not None and np.isfinite(rmax).any():
            r = np.flatnonzero(np.isfinite(rmax))
            rows.append((D[r.tolist(), :], -rmax[r], rmax[r]))
    for V, E, R, cols in ((X, EX, XR, ex_cols), (U, EU, UR, eu_cols)):
        if cols.size:
            Dv = V[cols.tolist(), :] - R[cols.tolist(), :]
            rows += [(Dv - E, np.full(cols.size, -inf), np.zeros(cols.size)),
                     (Dv + E, np.zeros(cols.size), np.full(cols.size, inf))]
    if du_cols.size:
        Dv = D[du_cols.tolist(), :]
        rows += [(Dv - EDU, np.full(du_cols.size, -inf), np.zeros(du_cols.size)),
                 (Dv + EDU, np.zeros(du_cols.size), np.full(du_cols.size, inf))]
    g_parts, lbg, ubg, g_blocks, off = [], [], [], [], 0
    for values, lo, hi in rows:  # column-major vec of (n, Np): index k*n + s
        n = lo.size
        g_parts.append(ca.vec(values))
        lbg.append(np.tile(lo, Np))
        ubg.append(np.tile(hi, Np))
        g_blocks.append(off + np.arange(Np * n).reshape(Np, n))
        off += Np * n
    w = ca.vertcat(ca.vec(X), ca.vec(U), ca.vec(EX), ca.vec(EU), ca.vec(EDU), ca.vec(SX), ca.vec(SG))

    def dot(weights: np.ndarray, V) -> object:  # sum over (n, Np) of weights (Np, n) transposed times V
        return ca.dot(ca.DM(np.asarray(weights, float).T.reshape(-1, order="F")), ca.vec(V))

    if quad:
        f = dot(wx, (X - XR) ** 2) + dot(np.tile(theta_u, (Np, 1)), (U - UR) ** 2)
        if wdu is not None:
            f += dot(np.tile(wdu, (Np, 1)), D ** 2)
    else:
        f = dot(wx[:, ex_cols], EX) + dot(np.tile(theta_u[eu_cols], (Np, 1)), EU)
        if du_cols.size:
            f += dot(np.tile(wdu[du_cols], (Np, 1)), EDU)
    if sx_cols.size:
        f += dot(np.tile(wsx[sx_cols], (Np, 1)), SX)
    if n_gs:
        f += dot(np.tile(wg[gs_cols], (Np, 1)), SG)
    p = ca.vertcat(x0, ca.vec(XR), ca.vec(UR), ca.vec(DX), UP, KNOWN)
    g = ca.vertcat(*g_parts)

    sizes = [nx, nu, ex_cols.size, eu_cols.size, du_cols.size, sx_cols.size, n_gs]
    offsets = np.concatenate([[0], np.cumsum(sizes)]) * Np
    x_idx, u_idx, ex_idx, eu_idx, edu_idx, sx_idx, sg_idx = (
        o + np.arange(Np * n).reshape(Np, n) for o, n in zip(offsets[:-1], sizes, strict=True))
    e_lo = -inf if lean else 0.0
    n_e = (ex_cols.size + eu_cols.size) * Np
    lbw = np.concatenate([np.tile(xlo, Np), np.tile(ulo, Np), np.full(n_e, e_lo), np.full(du_cols.size * Np, e_lo),
                          np.zeros((sx_cols.size + n_gs) * Np)])
    ubw = np.concatenate([np.tile(xhi, Np), np.tile(uhi, Np), np.full(n_e + (du_cols.size + sx_cols.size + n_gs) * Np,
                                                                       inf)])
    blocks = [b for b in (x_idx, u_idx, ex_idx, eu_idx, edu_idx, sx_idx, sg_idx) if b.size]
    info = {"lean": lean, "objective": objective, "rates": rates, "offset": bool(offset)}
    return NlpProblem({"x": w, "p": p, "f": f, "g": g}, Np, nx, nu, x_idx, u_idx, ex_idx, eu_idx, ex_cols, eu_cols,
                      lbw, ubw, np.concatenate(lbg), np.concatenate(ubg), blocks, g_blocks, name=name,
                      g_fun=ca.Function("g", [w, p], [g]), f_fun=F, gpath_fun=G, info=info, edu_idx=edu_idx,
                      du_cols=du_cols, sx_idx=sx_idx, sx_cols=sx_cols, sg_idx=sg_idx,
                      soft_box=(soft_lo, soft_hi) if wsx is not None else None,
                      soft_g=(glo, ghi) if n_gs else None, sg_cols=gs_cols if n_gs else np.arange(0))


def _nonneg(v, n: int, what: str) -> np.ndarray | None:
    """A nonnegative weight vector of ``n`` entries, or None when absent or all zero."""
    if v is None:
        return None
    v = np.broadcast_to(np.asarray(v, float), (n,)).copy()
    if np.any(~np.isfinite(v)) or np.any(v < 0):
        raise EncodeError(f"the {what} must be finite and >= 0, got {v.tolist()}")
    return v if np.any(v > 0) else None
