"""HiGHS back end (``highspy``) for LP/MILP models.

DESIGN section 5 pitfalls handled here: the banner HiGHS prints to stdout once per process (the first
``Highs()`` is created with fd 1 silenced, then ``output_flag`` is false), ``run()`` not ``solve()``,
a new ``Highs`` object per one-shot solve, ``int32`` index arrays, the run time measured per call
(``getRunTime`` is cumulative per object). For a persistent object in a control loop use
:func:`new_highs`, :func:`pass_model`, :func:`apply_update` and :func:`solve_loaded`.
"""

from __future__ import annotations

import time

import numpy as np

from mmps.encode.model import LinearModel, ModelUpdate
from mmps.solvers._quiet import silence_stdout
from mmps.solvers.base import Capabilities, Solution, SolveOptions, check_capabilities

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
    return h


def pass_model(h, model: LinearModel, names: bool = False) -> None:
    """Load ``model`` into the ``Highs`` object ``h`` (rowwise sparse matrix, integrality; the column and
    row names only with ``names``, as they cost more than the rest for a one-shot solve)."""
    import highspy

    check_capabilities(NAME, CAPABILITIES, integer=False, quadratic=model.is_quadratic, nonlinear=False)
    a = model.arrays()
    A = model.matrix()
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = model.num_cols, model.num_rows
    lp.col_cost_, lp.col_lower_, lp.col_upper_ = a["cost"], a["lb"], a["ub"]
    lp.row_lower_, lp.row_upper_ = a["row_lo"], a["row_hi"]
    lp.offset_ = float(model.offset)
    lp.a_matrix_.format_ = highspy.MatrixFormat.kRowwise
    lp.a_matrix_.start_ = A.indptr.astype(np.int32)
    lp.a_matrix_.index_ = A.indices.astype(np.int32)
    lp.a_matrix_.value_ = A.data.astype(float)
    if model.num_integers:
        kint, kcont = highspy.HighsVarType.kInteger, highspy.HighsVarType.kContinuous
        lp.integrality_ = [kint if i else kcont for i in model.is_int]
    if names:
        lp.col_names_ = list(model.col_names)
        lp.row_names_ = list(model.row_names)
    status = h.passModel(lp)
    if status == highspy.HighsStatus.kError:
        raise RuntimeError(f"internal: HiGHS rejected the model {model.name!r}")


def apply_update(h, update: ModelUpdate) -> None:
    """Apply a :class:`ModelUpdate` (bounds, row bounds, coefficients) to a loaded ``Highs`` object."""
    a = update.arrays()
    if a["col_idx"].size:
        h.changeColsBounds(a["col_idx"].size, a["col_idx"], a["col_lo"], a["col_hi"])
    if a["row_idx"].size:
        h.changeRowsBounds(a["row_idx"].size, a["row_idx"], a["row_lo"], a["row_hi"])
    for i, j, v in zip(a["coef_row"], a["coef_col"], a["coef_val"], strict=True):
        h.changeCoeff(int(i), int(j), float(v))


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
    return Solution(status=status, x=x, objective=obj,
                    gap=gap, time=elapsed, nodes=int(info.mip_node_count) if is_mip else 0, solver=NAME,
                    message=h.modelStatusToString(ms))


def solve(model: LinearModel, options: SolveOptions | None = None, start: tuple | None = None) -> Solution:
    """One-shot solve on a new ``Highs`` object. ``start``: ``(index, values)`` MIP start."""
    check_capabilities(NAME, CAPABILITIES, integer=model.num_integers > 0, quadratic=model.is_quadratic,
                       nonlinear=False, target=model.name)
    h = new_highs(options)
    pass_model(h, model)
    if start is not None:
        set_start(h, *start)
    return solve_loaded(h, model.num_integers > 0)


def write(model: LinearModel, path: str) -> None:
    """Write ``model`` as ``.mps`` or ``.lp`` (by the extension) through HiGHS."""
    h = new_highs()
    pass_model(h, model, names=True)
    h.writeModel(str(path))
