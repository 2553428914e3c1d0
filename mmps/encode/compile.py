"""From a :class:`Problem` to a compiled MPC problem: pick the model and constraints, build the target.

Selection: with a controller name, that controller's hybrid model and constraints (of a model family, its
first member: every member compiles to the same size); without, the
first hybrid model of the spec and the hybrid constraints of the target's kind, as the paper pairs
them: MMPS constraints for ``milp``, ellipsoid unions for ``miqcp`` (MMPS ones if there are none),
all of them for ``nlp``. The default target is ``milp`` unless the spec only has ellipsoid unions.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

import numpy as np

from mmps.encode.mpc import MpcModel, build_mpc, expected_binaries, mpc_terms, size_warning
from mmps.encode.scaling import scaling_report
from mmps.errors import EncodeError
from mmps.spec.problem import EllipsoidConstraint, HybridConstraint, HybridModel, MmpsConstraint, Problem

#: default log-sum-exp temperature of the smoothed hybrid NLP
DEFAULT_TEMPERATURE = 1e-2


@dataclass
class Selection:
    """What to compile: a hybrid ``model`` (``None`` for a nonlinear-model controller) and constraints."""

    model: HybridModel | None
    constraints: list[HybridConstraint]
    target: str
    solver: str | None = None
    controller: str | None = None

    @property
    def nonlinear(self) -> bool:
        return self.model is None


def select(problem: Problem, target: str | None = None, controller: str | None = None) -> Selection:
    """The hybrid model, constraints and target to compile (see the module docstring)."""
    if controller is not None:
        if controller not in problem.controllers:
            hint = difflib.get_close_matches(str(controller), list(problem.controllers), n=1, cutoff=0.5)
            more = f"; did you mean {hint[0]!r}?" if hint else ""
            raise EncodeError(f"unknown controller {controller!r}{more} (the spec declares "
                              f"{', '.join(problem.controllers) or 'none'})")
        c = problem.controllers[controller]
        if c.model == "nonlinear":
            if (target or c.target) != "nlp":
                raise EncodeError(f"controller {controller!r} uses the nonlinear model, which compiles only to "
                                  "--target nlp")
            return Selection(None, [], "nlp", c.solver, controller)
        family = problem.model_families.get(c.model)
        model = family.members[0] if family is not None else problem.hybrid_models.get(c.model)
        if model is None:
            raise EncodeError(f"controller {controller!r} names model {c.model!r}, which is not among the hybrid "
                              f"models {sorted(problem.hybrid_models)}")
        missing = [n for n in c.constraints if n not in problem.hybrid_constraints]
        if missing:
            raise EncodeError(f"controller {controller!r} names constraints {missing} that are not hybrid "
                              f"constraints {sorted(problem.hybrid_constraints)}")
        cons = [problem.hybrid_constraints[n] for n in c.constraints]
        return Selection(model, cons, target or c.target, c.solver, controller)
    if not problem.hybrid_models:
        raise EncodeError("the spec declares no hybrid model (hybrid: models:); nothing to compile")
    model = next(iter(problem.hybrid_models.values()))
    every = list(problem.hybrid_constraints.values())
    mmps_c = [c for c in every if isinstance(c, MmpsConstraint)]
    ell_c = [c for c in every if isinstance(c, EllipsoidConstraint)]
    if target is None:
        target = "miqcp" if ell_c and not mmps_c else "milp"
    if target == "milp":
        cons = mmps_c
    elif target == "miqcp":
        cons = ell_c or mmps_c
    else:
        cons = every
    return Selection(model, cons, target)


def _weights(problem: Problem):
    if problem.mpc is None:
        return None, None
    return problem.mpc.theta_x, problem.mpc.theta_u


def _horizon(problem: Problem, horizon: int | None) -> int:
    if horizon is not None:
        return horizon
    if problem.mpc is None:
        raise EncodeError("no horizon: give --horizon N or declare mpc: horizon: in the spec")
    return int(problem.mpc.horizon)


def initial_state(problem: Problem) -> np.ndarray | None:
    return None if problem.mpc is None else np.asarray(problem.mpc.initial_state, float)


def reference_window(problem: Problem, horizon: int, k: int = 0) -> np.ndarray | None:
    if problem.mpc is None:
        return None
    return problem.mpc.reference.window(k, horizon)


def compile_mpc(problem: Problem, target: str | None = None, horizon: int | None = None,
                controller: str | None = None, x0=None, encoding: str = "onehot") -> tuple[MpcModel, Selection]:
    """The MILP / MIQCP MPC problem of the spec at step 0 (``x0`` overrides the spec's initial state;
    ``encoding`` of the mode choices, see :func:`mmps.encode.mpc.build_mpc`)."""
    sel = select(problem, target, controller)
    if sel.nonlinear or sel.target not in ("milp", "miqcp"):
        raise EncodeError(f"compile_mpc builds milp or miqcp, got {sel.target!r}")
    Np = _horizon(problem, horizon)
    x0 = initial_state(problem) if x0 is None else x0
    mpc = build_mpc(problem.states, problem.inputs, sel.model, sel.constraints, Np, **mpc_terms(problem, Np),
                    target=sel.target, x0=x0, xref=reference_window(problem, Np), name=problem.name,
                    encoding=encoding)
    return mpc, sel


def compile_nlp(problem: Problem, horizon: int | None = None, controller: str | None = None,
                temperature: float = DEFAULT_TEMPERATURE):
    """The smoothed hybrid MPC problem as an NLP (:func:`mmps.encode.nlp.build_nlp`); a nonlinear-model
    controller's NLP is built by its controller (:class:`mmps.mpc.nonlinear.NonlinearController`)."""
    from mmps.encode.nlp import build_nlp
    from mmps.encode.smooth import smooth_constraints, smooth_model

    sel = select(problem, "nlp", controller)
    Np = _horizon(problem, horizon)
    if sel.nonlinear:
        raise EncodeError(f"controller {controller!r} uses the spec's nonlinear model; its NLP is built by "
                          "mmps.mpc.nonlinear.NonlinearController")
    full, nx = problem.space, len(problem.states)
    F = smooth_model(sel.model, full, nx, temperature)
    G, glo, ghi = smooth_constraints(sel.constraints, full, nx, temperature)
    tx, tu = _weights(problem)
    tx = np.ones(nx) if tx is None else tx
    tu = np.zeros(len(problem.inputs)) if tu is None else tu
    lo, hi = problem.lo, problem.hi
    terms = mpc_terms(problem, Np)  # the optional terms, as the MILP / MIQCP and the NL controllers get them
    nlp = build_nlp(F, G, Np, x_bounds=(lo[:nx], hi[:nx]), u_bounds=(lo[nx:], hi[nx:]), theta_x=tx, theta_u=tu,
                    g_bounds=(glo, ghi) if G is not None else None, theta_du=terms.get("theta_du"),
                    du_max=terms.get("du_max"), theta_terminal=terms.get("theta_terminal"),
                    soft_states=terms.get("soft_states"), soft_margin=terms.get("soft_margin", 0.1),
                    g_soft=[float(getattr(c, "soft", 0.0) or 0.0) for c in sel.constraints] if G is not None else None,
                    objective=terms.get("objective", "l1"))
    nlp.info["T"] = temperature
    return nlp, sel


def summary(problem: Problem, target: str, horizon: int, sel: Selection, compiled, file: str | None = None) -> dict:
    """The ``mmps compile --json`` object."""
    out: dict = {"spec": problem.name, "target": target, "horizon": horizon, "controller": sel.controller,
                 "model": "nonlinear" if sel.nonlinear else sel.model.name,
                 "hybrid_constraints": [c.name for c in sel.constraints]}
    out["modes"] = {} if sel.nonlinear else {s: list(pm) for s, pm in sel.model.modes.items()}
    mmps_c = [c for c in sel.constraints if isinstance(c, MmpsConstraint)]
    ell_c = [c for c in sel.constraints if isinstance(c, EllipsoidConstraint)]
    if target == "milp" or mmps_c:
        out["constraint_modes"] = {c.name: list(c.modes) for c in mmps_c}
    if target == "miqcp" or ell_c:
        out["ellipsoids"] = {c.name: c.union.count for c in ell_c}
    if isinstance(compiled, MpcModel):
        m = compiled.model
        rep = scaling_report(m, compiled.big_m_values())
        out.update(variables=m.num_cols, binaries=m.num_integers, encoding=compiled.encoding,
                   binaries_expected=expected_binaries(sel.model, sel.constraints, horizon, compiled.encoding),
                   constraints=m.num_rows + len(m.quad_rows), quadratic_constraints=len(m.quad_rows),
                   big_m={"min": rep["big_m"]["min"], "max": rep["big_m"]["max"]},
                   coefficients={"min": rep["coefficients"]["min"], "max": rep["coefficients"]["max"]},
                   warnings=rep["warnings"] + [w for w in [size_warning(sel.model, sel.constraints, horizon,
                                                                         compiled.encoding)] if w])
    else:
        out.update(variables=compiled.num_w, binaries=0, binaries_expected=0, temperature=compiled.info.get("T"),
                   constraints=int(compiled.lbg.size), big_m=None, warnings=[])
    out["file"] = file
    return out
