"""A hybrid controller over a family of prediction models by operating region (``ModelFamily``).

One MPC problem per member is compiled once (:meth:`HybridController.compile`); each step picks the
member of the band holding the measured state (``family.member_of(x0)``) and solves that member's MILP,
exactly as :class:`~mmps.mpc.hybrid.HybridController` solves its one model: still one MILP per step, still
exact for the member used. The members have the same mode counts (padded by the loader), so their problems have the same
columns and everything carried from step to step stays valid across a switch: the previous plan and
solution vector (the shifted-plan start, the fixed-mode LP's modes, the fallback), ``u(-1)``, the
offset estimate. The estimate is measured with the member that predicts now,
``e(k) = x(k) - f_i(x(k-1), u(k-1))``, so the offset added to member ``i``'s prediction corrects
member ``i``. ``info["member"]``: the member used at the step (1-based, as the fitted files name them).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from mmps.errors import MmpsError
from mmps.mpc.hybrid import HybridController
from mmps.mpc.result import StepResult
from mmps.spec.problem import ControllerSpec, Problem


class FamilyController(HybridController):
    """:class:`HybridController` with one compiled problem per member of the controller's model family
    (``builds`` = the member count); options, presets, budget and fallback as there."""

    def __init__(self, problem: Problem, spec: ControllerSpec, horizon: int, **options: Any):
        self.family = problem.model_families[spec.model]
        first, *rest = self.family.members
        super().__init__(problem, spec, horizon, model=first, **options)
        self.members = [self.compiled] + [self.compile(problem, spec, m) for m in rest]
        if any(c.model.num_cols != self.model.num_cols or c.model.num_rows != self.model.num_rows
               for c in self.members):  # the loader checks the mode counts; this is what the carry-over needs
            raise MmpsError(f"the members of model family {spec.model!r} compile to different MILP layouts")
        self.member = 0

    def reset(self) -> None:
        """As :meth:`HybridController.reset`, for every member; the first member is active again."""
        self._switch(0)
        super().reset()  # the active (first) member's search and offset
        for c in self.members[1:]:
            if c.search is not None:
                c.search.reset()
            if c.mpc.offset is not None:
                c.mpc.set_offset(np.zeros(c.mpc.nx))

    def _switch(self, i: int) -> None:
        if i != self.member:
            self._release()  # a restriction's fixings belong to the member that made them
            self._use(self.members[i])
            self.member = i

    def solve(self, k: int, x0: np.ndarray, ref_window: np.ndarray, warm) -> StepResult:
        self._switch(self.family.member_of(x0))
        res = super().solve(k, x0, ref_window, warm)
        res.info["member"] = self.member + 1
        return res
