"""The nonlinear system a spec declares, compiled once to CasADi and to vectorized numpy.

Variables ``x`` (states), ``u`` (inputs) and a parameter vector ``p`` (every spec parameter, in
declaration order), so a scenario can change e.g. the road friction ``mu0`` without rebuilding.
Definitions are substituted in declaration order: in CasADi each definition becomes one shared SX
node (no expression blow-up); in numpy each needed definition is evaluated once per call on column
arrays.

* ``rhs``: ``dx/dt = f(x, u, p)`` (``continuous``) or ``x+ = f(x, u, p)`` (``discrete``).
* ``step``: the one-control-step map ``F(x, u, p)``. Continuous: ``substeps`` classical RK4 steps of
  ``t_sm = sample_time/substeps`` with the input held; discrete: ``F = f``.
* ``constraints``: the values of the spec's nonlinear constraints (bounds in ``constraint_lo/hi``).
* ``outputs``: the spec's named report expressions.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from mmps.errors import MmpsError, SpecError
from mmps.expr import NUMPY, Expr, Sym, casadi_backend, evaluate, free_names
from mmps.spec.problem import Problem


def rk4(f, x, u, p, h: float):
    """One classical Runge-Kutta step of ``dx/dt = f(x, u, p)`` with ``u`` held: works on numpy
    arrays and CasADi symbols alike."""
    k1 = f(x, u, p)
    k2 = f(x + (h / 2) * k1, u, p)
    k3 = f(x + (h / 2) * k2, u, p)
    k4 = f(x + h * k3, u, p)
    return x + (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4)


def _closure(exprs: Iterable[Expr], definitions: Mapping[str, Expr]) -> list[str]:
    """Definitions the expressions need (directly or through other definitions), in declaration order."""
    need: set[str] = set()
    stack = [n for e in exprs for n in free_names(e) if n in definitions]
    while stack:
        name = stack.pop()
        if name not in need:
            need.add(name)
            stack.extend(n for n in free_names(definitions[name]) if n in definitions)
    return [d for d in definitions if d in need]


@dataclass
class System:
    """A compiled nonlinear system; build it with :meth:`from_problem`."""

    problem: Problem
    state_names: list[str]
    input_names: list[str]
    param_names: list[str]
    p0: np.ndarray
    kind: str
    sample_time: float | None
    substeps: int
    definitions: dict[str, Expr]
    equations: list[Expr]
    constraint_names: list[str]
    constraint_exprs: list[Expr]
    constraint_lo: np.ndarray
    constraint_hi: np.ndarray
    output_names: list[str]
    output_exprs: list[Expr]
    #: rows per block in the numpy functions
    chunk: int = 1 << 15
    _casadi: dict[str, Any] = field(default_factory=dict, repr=False)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_problem(cls, problem: Problem) -> System:
        """Compile the nonlinear model, constraints and outputs of ``problem`` (CasADi lazily, once)."""
        if problem.model is None:
            raise SpecError("the spec has no 'model:' section; the nonlinear system needs one",
                            file=str(problem.file) if problem.file else None, path="model")
        model = problem.model
        states = problem.state_names
        missing = [s for s in states if s not in model.equations]
        if missing:
            raise SpecError(f"no equation for state(s) {missing}; give exactly one per state",
                            file=str(problem.file) if problem.file else None, path="model.equations")
        if model.kind == "continuous" and not model.sample_time:
            raise SpecError("a continuous model needs 'sample_time' (the control step in seconds)",
                            file=str(problem.file) if problem.file else None, path="model.sample_time")
        outputs = dict(getattr(problem, "outputs", None) or {})
        cons = list(problem.constraints.values())
        return cls(
            problem=problem,
            state_names=list(states),
            input_names=list(problem.input_names),
            param_names=list(problem.parameters),
            p0=np.array([float(v) for v in problem.parameters.values()], dtype=float),
            kind=model.kind,
            sample_time=model.sample_time,
            substeps=int(model.substeps or 1),
            definitions=dict(problem.definitions),
            equations=[model.equations[s] for s in states],
            constraint_names=[c.name for c in cons],
            constraint_exprs=[c.expr for c in cons],
            constraint_lo=np.array([c.lo for c in cons], dtype=float),
            constraint_hi=np.array([c.hi for c in cons], dtype=float),
            output_names=list(outputs),
            output_exprs=list(outputs.values()),
        )

    # ------------------------------------------------------------------ sizes and parameters
    @property
    def nx(self) -> int:
        return len(self.state_names)

    @property
    def nu(self) -> int:
        return len(self.input_names)

    @property
    def n_params(self) -> int:
        return len(self.param_names)

    @property
    def t_sm(self) -> float | None:
        """The model step ``sample_time / substeps`` (continuous models)."""
        return None if self.sample_time is None else self.sample_time / self.substeps

    def params(self, **overrides: float) -> np.ndarray:
        """The parameter vector ``p`` with some values replaced, e.g. ``system.params(mu0=0.8)``."""
        p = self.p0.copy()
        for name, value in overrides.items():
            p[self.param_index(name)] = float(value)
        return p

    def param_index(self, name: str) -> int:
        try:
            return self.param_names.index(name)
        except ValueError:
            raise SpecError(f"unknown parameter {name!r}; the spec declares {self.param_names}") from None

    # ------------------------------------------------------------------ numpy (vectorized)
    def _env_np(self, X: np.ndarray, U: np.ndarray, p: np.ndarray | None, exprs: list[Expr]) -> dict[str, Any]:
        X = np.asarray(X, dtype=float)
        U = np.asarray(U, dtype=float)
        p = self.p0 if p is None else np.asarray(p, dtype=float)
        env: dict[str, Any] = {}
        for i, name in enumerate(self.state_names):
            env[name] = X[..., i]
        for i, name in enumerate(self.input_names):
            env[name] = U[..., i]
        for i, name in enumerate(self.param_names):
            env[name] = p[..., i]
        scope = self.scope
        for name in _closure(exprs, scope):
            env[name] = evaluate(scope[name], env, NUMPY)
        return env

    @property
    def scope(self) -> dict[str, Expr]:
        """Named intermediate expressions in evaluation order: the definitions, then the outputs
        (constraints and later outputs may refer to outputs)."""
        return {**self.definitions, **dict(zip(self.output_names, self.output_exprs, strict=True))}

    def _chunked(self, fn, X, U, p) -> np.ndarray:
        """Apply ``fn(X, U, p)`` in blocks of :attr:`chunk` rows (bounded memory, better cache use)."""
        X, U = np.asarray(X, dtype=float), np.asarray(U, dtype=float)
        n = max(len(X) if X.ndim > 1 else 1, len(U) if U.ndim > 1 else 1)
        if X.ndim != 2 or U.ndim != 2 or n <= self.chunk:
            return fn(X, U, p)
        P = None if p is None else np.asarray(p, dtype=float)
        rows = P is not None and P.ndim == 2
        X, U = np.broadcast_to(X, (n, X.shape[1])), np.broadcast_to(U, (n, U.shape[1]))
        parts = [fn(X[i:i + self.chunk], U[i:i + self.chunk], P[i:i + self.chunk] if rows else P)
                 for i in range(0, n, self.chunk)]
        return np.concatenate(parts, axis=0)

    def _eval_np(self, exprs: list[Expr], X, U, p) -> np.ndarray:
        return self._chunked(lambda X, U, p: self._eval_block(exprs, X, U, p), X, U, p)

    def _eval_block(self, exprs: list[Expr], X, U, p) -> np.ndarray:
        env = self._env_np(X, U, p, exprs)
        shape = np.broadcast_shapes(np.shape(X)[:-1], np.shape(U)[:-1])
        cols = [np.broadcast_to(np.asarray(evaluate(e, env, NUMPY), dtype=float), shape) for e in exprs]
        return np.stack(cols, axis=-1) if cols else np.zeros(shape + (0,))

    def rhs_np(self, X: np.ndarray, U: np.ndarray, p: np.ndarray | None = None) -> np.ndarray:
        """``f(x, u, p)`` on arrays ``X (N, nx)``, ``U (N, nu)``; ``p`` is ``(np,)`` or ``(N, np)``."""
        return self._eval_np(self.equations, X, U, p)

    def step_np(self, X: np.ndarray, U: np.ndarray, p: np.ndarray | None = None) -> np.ndarray:
        """The one-control-step map ``F(x, u, p)`` on arrays, ``(N, nx)``."""
        if self.kind == "discrete":
            return self.rhs_np(X, U, p)
        return self._chunked(self._step_block, X, U, p)

    def _step_block(self, X, U, p) -> np.ndarray:
        def f(X, U, p):
            return self._eval_block(self.equations, X, U, p)

        for _ in range(self.substeps):
            X = rk4(f, X, U, p, self.t_sm)
        return X

    def constraints_np(self, X: np.ndarray, U: np.ndarray, p: np.ndarray | None = None) -> np.ndarray:
        """Constraint values ``(N, nc)``, columns in :attr:`constraint_names` order."""
        return self._eval_np(self.constraint_exprs, X, U, p)

    def outputs_np(self, X: np.ndarray, U: np.ndarray, p: np.ndarray | None = None) -> np.ndarray:
        """Output values ``(N, ny)``, columns in :attr:`output_names` order."""
        return self._eval_np(self.output_exprs, X, U, p)

    def eval_np(self, names: list[str], X: np.ndarray, U: np.ndarray, p: np.ndarray | None = None) -> np.ndarray:
        """Any named quantities (definitions, outputs, constraints, states, inputs) on arrays, ``(N, len(names))``."""
        table = dict(zip(self.constraint_names, self.constraint_exprs, strict=True))
        known = set(self.scope) | set(table) | set(self.state_names) | set(self.input_names) | set(self.param_names)
        unknown = [n for n in names if n not in known]
        if unknown:
            raise MmpsError(f"eval_np: unknown name(s) {unknown}; known: definitions, outputs, constraints, "
                            "states, inputs and parameters of the spec")
        exprs = [table.get(n, Sym(n)) for n in names]
        return self._eval_np(exprs, X, U, p)

    # ------------------------------------------------------------------ CasADi (symbolic, with derivatives)
    def _build_casadi(self) -> dict[str, Any]:
        import casadi as ca

        x = ca.SX.sym("x", self.nx)
        u = ca.SX.sym("u", self.nu)
        p = ca.SX.sym("p", self.n_params)
        env: dict[str, Any] = {}
        for i, name in enumerate(self.state_names):
            env[name] = x[i]
        for i, name in enumerate(self.input_names):
            env[name] = u[i]
        for i, name in enumerate(self.param_names):
            env[name] = p[i]
        backend = casadi_backend()
        for name, expr in self.scope.items():
            env[name] = evaluate(expr, env, backend)

        def vec(exprs: list[Expr]):
            return ca.vertcat(*[evaluate(e, env, backend) for e in exprs]) if exprs else ca.SX(0, 1)

        xyz = ["x", "u", "p"]
        out_env = {"env": env, "x": x, "u": u, "p": p}
        rhs = ca.Function("f", [x, u, p], [vec(self.equations)], xyz, ["f"])
        out = {
            "rhs": rhs,
            "constraints": ca.Function("g", [x, u, p], [vec(self.constraint_exprs)], xyz, ["g"]),
            "outputs": ca.Function("y", [x, u, p], [vec(self.output_exprs)], xyz, ["y"]),
            "symbols": out_env,
        }
        if self.kind == "discrete":
            out["step"] = ca.Function("F", [x, u, p], [rhs(x, u, p)], xyz, ["x_next"])
        else:
            h = ca.SX.sym("h")
            out["substep"] = ca.Function("rk4", [x, u, p, h], [rk4(rhs, x, u, p, h)], xyz + ["h"], ["x_next"])
            xn = x
            for _ in range(self.substeps):
                xn = rk4(rhs, xn, u, p, self.t_sm)
            out["step"] = ca.Function("F", [x, u, p], [xn], xyz, ["x_next"])
        return out

    def _ca(self, key: str):
        if not self._casadi:
            self._casadi.update(self._build_casadi())
        return self._casadi[key]

    @property
    def casadi_rhs(self):
        """``casadi.Function f(x, u, p) -> f``: ``dx/dt`` (continuous) or ``x+`` (discrete)."""
        return self._ca("rhs")

    @property
    def casadi_step(self):
        """``casadi.Function F(x, u, p) -> x_next``: one control step (RK4 substeps, input held)."""
        return self._ca("step")

    @property
    def casadi_substep(self):
        """``casadi.Function rk4(x, u, p, h) -> x_next``: one RK4 step of length ``h`` (continuous only)."""
        return self._ca("substep")

    @property
    def casadi_constraints(self):
        """``casadi.Function g(x, u, p) -> g``; bounds :attr:`constraint_lo` <= g <= :attr:`constraint_hi`."""
        return self._ca("constraints")

    @property
    def casadi_outputs(self):
        """``casadi.Function y(x, u, p) -> y`` in :attr:`output_names` order."""
        return self._ca("outputs")

    def casadi_named(self, names: list[str]):
        """``casadi.Function q(x, u, p) -> q``: named definitions, outputs, states or inputs, in order."""
        import casadi as ca

        sym = self._ca("symbols")
        unknown = [n for n in names if n not in sym["env"]]
        if unknown:
            raise MmpsError(f"unknown name(s) {unknown}; expected definitions, outputs, states or inputs of the spec")
        return ca.Function("q", [sym["x"], sym["u"], sym["p"]], [ca.vertcat(*[sym["env"][n] for n in names])],
                           ["x", "u", "p"], ["q"])

    # ------------------------------------------------------------------ single points (convenience)
    def rhs(self, x, u, p=None) -> np.ndarray:
        """``f(x, u, p)`` at one point, via CasADi."""
        return np.asarray(self.casadi_rhs(x, u, self.p0 if p is None else p), dtype=float).ravel()

    def step(self, x, u, p=None) -> np.ndarray:
        """``F(x, u, p)`` at one point, via CasADi."""
        return np.asarray(self.casadi_step(x, u, self.p0 if p is None else p), dtype=float).ravel()

    def constraints(self, x, u, p=None) -> np.ndarray:
        return np.asarray(self.casadi_constraints(x, u, self.p0 if p is None else p), dtype=float).ravel()

    def outputs(self, x, u, p=None) -> np.ndarray:
        return np.asarray(self.casadi_outputs(x, u, self.p0 if p is None else p), dtype=float).ravel()
