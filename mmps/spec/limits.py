"""Work limits checked before a model is built: horizon, and modes x horizon of one controller.

A hybrid MPC problem over ``N`` steps has about ``N * (sum of mode counts)`` binaries (every state's
``P+ + P-`` plus every hybrid constraint's modes or ellipsoids), so a small spec with a long horizon can
ask for a model no solver could take; it is refused while it costs nothing (numbers in ``docs/spec.md``).
"""

from __future__ import annotations

from mmps.errors import SpecError
from mmps.spec.problem import EllipsoidConstraint, Problem

#: longest MPC horizon (steps), in a spec and on the command line
MAX_HORIZON = 1000
#: most ``modes x horizon`` of one hybrid controller (about its count of binaries)
MAX_MODE_STEPS = 200_000


def controller_modes(problem: Problem, controller: str) -> int:
    """Modes of one step of ``controller``: its model's ``P+ + P-`` over the states, plus its constraints'."""
    spec = problem.controllers.get(controller)
    if spec is None or spec.target == "nlp":
        return 0
    family = problem.model_families.get(spec.model)
    model = family.members[0] if family is not None else problem.hybrid_models[spec.model]  # members: equal counts
    total = sum(sum(k.counts) for k in model.outputs.values())
    for name in spec.constraints:
        c = problem.hybrid_constraints.get(name)
        if isinstance(c, EllipsoidConstraint):
            total += len(c.union.centers)
        elif c is not None:
            total += sum(c.function.counts)
    return total


def check_horizon(problem: Problem, controller: str | None, horizon: int, option: str = "horizon") -> None:
    """Refuse ``horizon`` outside ``1..MAX_HORIZON`` or above the modes x horizon budget of ``controller``."""
    if not 1 <= horizon <= MAX_HORIZON:
        raise SpecError(f"expected a horizon in 1..{MAX_HORIZON}, found {horizon}", path=option)
    modes = controller_modes(problem, controller) if controller else 0
    if modes * horizon > MAX_MODE_STEPS:
        raise SpecError(f"controller {controller!r} has {modes} modes per step: horizon {horizon} needs about "
                        f"{modes * horizon} binaries (limit {MAX_MODE_STEPS}); shorten the horizon to at most "
                        f"{MAX_MODE_STEPS // modes}", path=option)
