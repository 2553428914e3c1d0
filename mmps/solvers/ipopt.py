"""IPOPT through CasADi, for the NLP target: the solver lives in :class:`mmps.encode.nlp.NlpModel`
(built once with ``nlpsol``); this module declares the capabilities and gives the one-shot call."""

from __future__ import annotations

from mmps.solvers.base import Capabilities, Solution

NAME = "ipopt"
CAPABILITIES = Capabilities(integer=False, quadratic_rows=True, nonlinear=True)


def solve(nlp, x0, xref, uref=None, start=None) -> Solution:
    """Solve the built NLP for the parameters ``x0``, ``xref`` (statuses: ``locally_optimal``, ...)."""
    return nlp.solve(x0, xref, uref, start)
