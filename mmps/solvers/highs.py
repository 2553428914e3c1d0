"""HiGHS back end (``highspy``) for LP/MILP models.

DESIGN section 5 pitfalls handled here: the banner HiGHS prints to stdout once per process (the first
``Highs()`` is created with fd 1 silenced, then ``output_flag`` is false), ``run()`` not ``solve()``,
a new ``Highs`` object per one-shot solve, ``int32`` index arrays, the run time measured per call
(``getRunTime`` is cumulative per object). For a persistent object in a control loop use
:func:`new_highs`, :func:`pass_model`, :func:`apply_update` and :func:`solve_loaded`.

**Options.** HiGHS's own defaults (presolve on), except the integrality tolerance of
:func:`mmps.solvers.base.integrality_policy` (``mip_feasibility_tolerance``) on big-M models;
``SolveOptions.highs_options`` overrides anything, verbatim, and an unknown option is refused. Why, with
the measurements (247 instances, the wrong "optimum" 0.566120 of ``examples/bemporad_morari.yaml``):
``docs/controller.md``, section "Solver policy".
"""

from __future__ import annotations

import time

import numpy as np

from mmps.encode.model import LinearModel, ModelUpdate
from mmps.errors import SolverError
from mmps.solvers.base import Capabilities, Solution, SolveOptions, check_capabilities, integrality_policy
from mmps.solvers.quiet import silence_stdout

NAME = "highs"
CAPABILITIES = Capabilities(integer=True, quadratic_rows=False, nonlinear=False)
_banner_done = False
_scheduler_threads: int | None = None


def new_highs(options: SolveOptions | None = None):
    """A silent ``highspy.Highs`` object with the options set."""
    global _banner_done, _scheduler_threads
    import highspy

    if not _banner_done:
        with silence_stdout():
            h = highspy.Highs()
        _banner_done = True
    else:
        h = highspy.Highs()
    opts = options or SolveOptions()
    h.setOptionValue("output_flag", bool(opts.verbose))
    if opts.time_limit is not None:
        h.setOptionValue("time_limit", float(opts.time_limit))
    if opts.mip_gap is not None:
        h.setOptionValue("mip_rel_gap", float(opts.mip_gap))
    if opts.threads is not None:
        if opts.threads != _scheduler_threads:
            # the thread pool is global and fixed at the first run: a different count makes run() fail
            highspy.Highs.resetGlobalScheduler(True)
            _scheduler_threads = None
        h.setOptionValue("threads", int(opts.threads))
    for key, value in (opts.highs_options or {}).items():
        set_option(h, key, value)
    return h


def set_option(h, key: str, value) -> None:
    """``h.setOptionValue(key, value)``, refusing an unknown option or a bad value with a clear message."""
    import highspy

    if h.setOptionValue(key, value) == highspy.HighsStatus.kError:
        raise SolverError(f"HiGHS refused option {key}={value!r} (unknown name, wrong type or out of range); "
                          "see https://ergo-code.github.io/HiGHS/stable/options/definitions")


def apply_model_options(h, model: LinearModel, options: SolveOptions | None = None) -> None:
    """The options that depend on ``model``: the integrality tolerance of
    :func:`mmps.solvers.base.integrality_policy` as ``mip_feasibility_tolerance``."""
    tol = integrality_policy(model, options.highs_options if options else None, "mip_feasibility_tolerance")
    if tol is not None:
        set_option(h, "mip_feasibility_tolerance", float(tol))


def lp_of(model: LinearModel, integer: bool = True):
    """A ``highspy.HighsLp`` of the model's current data (its arrays, no copy of the matrix);
    ``integer=False`` drops integrality (the LP relaxation)."""
    import highspy

    check_capabilities(NAME, CAPABILITIES, integer=False, quadratic=model.is_quadratic, nonlinear=False)
    A = model.matrix()
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = model.num_cols, model.num_rows
    arr = [np.asarray(v, float) for v in (model.cost, model.lb, model.ub, model.row_lo, model.row_hi)]
    lp.col_cost_, lp.col_lower_, lp.col_upper_, lp.row_lower_, lp.row_upper_ = arr  # a frozen model's: no copy
    lp.offset_ = float(model.offset)
    lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
    lp.a_matrix_.start_ = A.indptr.astype(np.int32, copy=False)
    lp.a_matrix_.index_ = A.indices.astype(np.int32, copy=False)
    lp.a_matrix_.value_ = A.data
    if integer and model.num_integers:
        lp.integrality_ = _integrality(model)
    return lp


def _per_frozen_model(model: LinearModel, key: str, build):
    """``build()``, kept in ``model.cache[key]`` when the model is frozen (its pattern never changes)."""
    cached = model.cache.get(key)
    if cached is not None:
        return cached
    out = build()
    if model.frozen:
        model.cache[key] = out
    return out


def _integrality(model: LinearModel) -> list:
    """HiGHS's integrality list (built once per frozen model)."""
    import highspy

    kint, kcont = highspy.HighsVarType.kInteger, highspy.HighsVarType.kContinuous
    return _per_frozen_model(model, "highs_integrality", lambda: [kint if i else kcont for i in model.is_int])


def pass_model(h, model: LinearModel, names: bool = False, integer: bool = True) -> None:
    """Load ``model`` into the ``Highs`` object ``h`` (the column and row names only with ``names``,
    as they cost more than the rest for a one-shot solve). Without names the arrays go through
    ``passModel``'s buffer form, which reads them in place (a ``HighsLp``'s fields are filled element
    by element; docs/controller.md has the measurement)."""
    import highspy

    if names:
        lp = lp_of(model, integer)
        lp.col_names_ = list(model.col_names)
        lp.row_names_ = list(model.row_names)
        status = h.passModel(lp)
    else:
        check_capabilities(NAME, CAPABILITIES, integer=False, quadratic=model.is_quadratic, nonlinear=False)
        A = model.matrix()
        n = model.num_cols
        kinds = _integrality_codes(model) if integer and model.num_integers else np.zeros(n, np.int32)
        f = [np.ascontiguousarray(v, float) for v in (model.cost, model.lb, model.ub, model.row_lo, model.row_hi)]
        status = h.passModel(n, model.num_rows, int(A.nnz), int(highspy.MatrixFormat.kRowwise),
                             int(highspy.ObjSense.kMinimize), float(model.offset), *f,
                             A.indptr.astype(np.int32, copy=False), A.indices.astype(np.int32, copy=False),
                             np.ascontiguousarray(A.data, float), kinds)
    if status == highspy.HighsStatus.kError:
        raise RuntimeError(f"internal: HiGHS rejected the model {model.name!r}")


def _integrality_codes(model: LinearModel) -> np.ndarray:
    """:func:`_integrality` as HiGHS's integer codes (``int32``), for ``passModel``'s buffer form."""
    import highspy

    kint, kcont = int(highspy.HighsVarType.kInteger), int(highspy.HighsVarType.kContinuous)
    return _per_frozen_model(model, "highs_integrality_codes",
                             lambda: np.where(np.asarray(model.is_int, bool), kint, kcont).astype(np.int32))


def apply_update(h, update: ModelUpdate) -> None:
    """Apply a :class:`ModelUpdate` (bounds, row bounds, coefficients) to a loaded ``Highs`` object."""
    a = update.arrays()
    if a["col_idx"].size:
        h.changeColsBounds(a["col_idx"].size, a["col_idx"], a["col_lo"], a["col_hi"])
    if a["row_idx"].size:
        h.changeRowsBounds(a["row_idx"].size, a["row_idx"], a["row_lo"], a["row_hi"])
    for i, j, v in zip(a["coef_row"].tolist(), a["coef_col"].tolist(), a["coef_val"].tolist(), strict=True):
        h.changeCoeff(i, j, v)


def set_start(h, index, values) -> None:
    """A (possibly partial) MIP start: ``values`` for the columns ``index``."""
    index = np.asarray(index, np.int32)
    h.setSolution(int(index.size), index, np.asarray(values, float))


def solve_loaded(h, is_mip: bool = True) -> Solution:
    """``run()`` the loaded model and translate the result."""
    import highspy

    global _scheduler_threads
    t0 = time.perf_counter()
    h.run()
    elapsed = time.perf_counter() - t0
    if _scheduler_threads is None:  # the first run since a reset fixes the pool size (0: HiGHS's default)
        _scheduler_threads = int(h.getOptionValue("threads")[1])
    ms = h.getModelStatus()
    info = h.getInfo()
    feasible = info.primal_solution_status == 2  # kSolutionStatusFeasible
    M = highspy.HighsModelStatus
    if ms == M.kOptimal:
        status = "optimal"
    elif ms == M.kInfeasible:
        status = "infeasible"
    elif ms in (M.kTimeLimit, M.kIterationLimit, M.kSolutionLimit, M.kInterrupt):
        status = "time_limit_feasible" if feasible else "time_limit_infeasible"
    else:
        status = "error"
    x = np.array(h.getSolution().col_value, float) if status in ("optimal", "time_limit_feasible") else None
    gap = float(info.mip_gap) if is_mip else 0.0
    obj = float(info.objective_function_value) if x is not None else float("nan")
    bound = float(info.mip_dual_bound) if is_mip else obj
    return Solution(status=status, x=x, objective=obj,
                    gap=gap, time=elapsed, nodes=int(info.mip_node_count) if is_mip else 0, solver=NAME,
                    message=h.modelStatusToString(ms), info={"bound": bound, "reported_objective": obj})


def solve(model: LinearModel, options: SolveOptions | None = None, start: tuple | None = None) -> Solution:
    """Solve on a new ``Highs`` object (DESIGN section 5: a reused object drops partial MIP starts).
    ``start``: ``(index, values)``, a partial or full MIP start."""
    check_capabilities(NAME, CAPABILITIES, integer=model.num_integers > 0, quadratic=model.is_quadratic,
                       nonlinear=False, target=model.name)
    h = new_highs(options)
    apply_model_options(h, model, options)
    pass_model(h, model)
    if start is not None:
        set_start(h, *start)
    return with_true_objective(solve_loaded(h, model.num_integers > 0), model.objective)


def with_true_objective(sol: Solution, objective) -> Solution:
    """``sol`` with its objective recomputed from its vector (``objective(x) = c'x + offset``): HiGHS 1.16
    can report a presolved point's objective that the postsolved vector does not have (cf. HiGHS#2439;
    docs/controller.md); the vector is what gets applied, so its own value is what we report."""
    if sol.x is not None:
        sol.objective = float(objective(sol.x))
    return sol


def integrality_violation(model: LinearModel, x) -> float:
    """``max |x_j - round(x_j)|`` over the integer columns (0 without any)."""
    idx = model.arrays()["integer"]
    if not idx.size:
        return 0.0
    v = np.asarray(x, float)[idx]
    return float(np.max(np.abs(v - np.round(v))))


def fixed_integer_lp(model: LinearModel, x, options: SolveOptions | None = None) -> Solution:
    """The LP of ``model`` with every integer column fixed at ``round(x_j)``: the best point with exactly
    those integer values (``status`` ``infeasible`` if the rounded values admit none). Its objective is
    what the integer assignment of ``x`` really costs, free of the integrality tolerance."""
    import highspy

    a = model.arrays()
    idx = a["integer"]
    vals = np.round(np.asarray(x, float)[idx])
    h = new_highs(options)
    pass_model(h, model)
    h.changeColsIntegrality(int(idx.size), idx, np.full(idx.size, highspy.HighsVarType.kContinuous))
    h.changeColsBounds(int(idx.size), idx, vals, vals)
    return solve_loaded(h, is_mip=False)


def write(model: LinearModel, path: str) -> None:
    """Write ``model`` as ``.mps`` or ``.lp`` (by the extension) through HiGHS."""
    h = new_highs()
    pass_model(h, model, names=True)
    h.writeModel(str(path))


#: the fixed-mode LPs of :class:`PersistentLp`: dual simplex from the last basis, no presolve, feasibility
#: to 1e-9 and no cost perturbation (their points are the incumbents and the applied plans; with the
#: defaults a warm solve stopped up to 2.6e-6 relative above its modes' optimum, tests/test_applied_point.py)
LP_OPTIONS = {"presolve": "off", "simplex_strategy": 1, "primal_feasibility_tolerance": 1e-9,
              "dual_feasibility_tolerance": 1e-9, "dual_simplex_cost_perturbation_multiplier": 0.0}


class PersistentLp:
    """One ``Highs`` object holding the LP relaxation of a frozen :class:`LinearModel`, kept in step with it
    (:meth:`sync`: all bounds, changed coefficients) and solved with some columns fixed; HiGHS then
    warm-starts the dual simplex from the previous basis. It has no time limit, which avoids the
    cumulative-clock pitfall of reused objects (DESIGN section 5)."""

    def __init__(self, arrays: LinearModel, threads: int | None = 1):
        self.a = arrays
        self.h = new_highs(SolveOptions(threads=threads))
        for key, value in LP_OPTIONS.items():
            self.h.setOptionValue(key, value)
        pass_model(self.h, arrays, integer=False)
        self.data = arrays.data.copy()
        self.cols = np.arange(arrays.num_cols, dtype=np.int32)
        self.rows = np.arange(arrays.num_rows, dtype=np.int32)
        self.row_of = np.repeat(np.arange(arrays.num_rows), np.diff(arrays.indptr)).astype(np.int32)
        self.basis, self.last_ok = None, True

    def sync(self) -> None:
        a, h = self.a, self.h
        h.changeColsBounds(self.cols.size, self.cols, a.lb, a.ub)
        h.changeRowsBounds(self.rows.size, self.rows, a.row_lo, a.row_hi)
        changed = np.flatnonzero(a.data != self.data)
        for i, j, v in zip(self.row_of[changed].tolist(), a.indices[changed].tolist(), a.data[changed].tolist(),
                           strict=True):  # Python scalars: converting numpy scalars costs more than the call
            h.changeCoeff(i, j, v)
        self.data[:] = a.data

    def solve(self, cols: np.ndarray, values: np.ndarray) -> tuple[np.ndarray | None, float]:
        import highspy

        h = self.h
        cols = np.asarray(cols, np.int32)
        h.changeColsBounds(cols.size, cols, np.asarray(values, float), np.asarray(values, float))
        if self.basis is not None and not self.last_ok:  # restart from the last optimal basis, not from an
            h.setBasis(self.basis)                          # infeasible LP's (HiGHS keeps an optimal one)
        t0 = time.perf_counter()
        h.run()
        t = time.perf_counter() - t0
        self.last_ok = h.getModelStatus() == highspy.HighsModelStatus.kOptimal
        if not self.last_ok:
            return None, t
        self.basis = h.getBasis()
        x = np.array(h.getSolution().col_value, float)
        x[cols] = values
        return x, t
