"""The problem the SQP backends solve: the smooth cost scaled to unit curvature, the barrier as constraints.

``W_safe = 1e10`` as a hinge penalty breaks gradient solvers
(docs/readings.md#safety-barrier-eqs-10-11-38-39), so the barrier region is posed as inequality
constraints ``d^T A d >= r_barrier^2`` at every stage that can reach an obstacle (the
exact-penalty equivalent: a feasible plan has ``J_safe = 0``) with analytic Jacobians, and the
objective handed to the optimiser is ``J_u + J_nav + J_info`` (eq. 6 without eq. 10-11's term).
Shared by every backend (:mod:`.compiled_sqp`, :mod:`.slsqp`, :mod:`.scp`), with what one
optimiser start returns (:class:`Solve`).
"""

from __future__ import annotations

import functools
from dataclasses import replace
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..costs import CostModel, constrained_form, linearise

#: SLSQP ftol on the objective normalised to unit mean curvature (:func:`curvature_scale`).  The default
#: (1e-6) stops early (docs/readings.md#planner-initial-guess-and-solver: ~0.98x the start cost); this one converges to the reference.
SLSQP_FTOL = 1e-9
#: Iterations per SLSQP start: the intercept's 22-stage re-plans need up to ~120 (a budget of 100
#: left 13 % of them unconverged); navigation solves stay far below (7.6 on average), while 0.7 %
#: of exploration solves reach the limit (CHANGELOG.md).
SLSQP_MAX_ITERATIONS = 300
#: Constraints ask for ``d^T A d / r_barrier^2 - 1 >= BARRIER_MARGIN``: the optimisers meet
#: constraints to ~1e-10, and a violation that small still costs ``W_safe * 1e-10 * r^2 ~ 10``.
BARRIER_MARGIN = 1e-6


def without_safety(model: CostModel) -> CostModel:
    """The smooth part ``J_u + J_nav + J_info`` (the barrier goes into constraints)."""
    return replace(model, safe_positions=np.zeros((0, 2)), safe_shapes=np.zeros((0, 2, 2)), safe_extent=np.zeros(0))


def curvature_scale(model: CostModel, u: NDArray[np.float64]) -> float:
    """Factor that gives the objective a unit mean Gauss-Newton curvature.

    SLSQP starts its BFGS Hessian at the identity.  J normalised by its value (~1e2) has a
    curvature of ~1e-2, and learning that took SLSQP twice the iterations in forest instances.
    """
    w = model.weights
    jacobian = linearise(model, u).jacobian
    stage_weight = np.full(model.n_stages, w.w_nav if model.has_goal else 0.0)
    stage_weight[-1] += w.w_goal if model.has_goal else 0.0
    curvature = 2.0 * (w.w_u + np.einsum("n,nci,nci->", stage_weight, jacobian, jacobian) / model.n_stages)
    return 1.0 / max(curvature, 1e-9)


class Solve(NamedTuple):
    """What one optimiser start returns: its last iterate and how much work it took."""

    iterate: NDArray[np.float64]
    converged: bool
    iterations: int
    evaluations: int  # cost-function evaluations (rollouts of the plan), see ``PlanResult``
    message: str


def barrier_constrained_form(model: CostModel, initial: NDArray[np.float64]) -> tuple[functools.partial, bool]:
    """The SQP backends' problem: ``J_u + J_nav + J_info`` scaled to unit curvature at ``initial``,
    and the barrier rows of the reachable (stage, obstacle) pairs (``costs.constrained_form``);
    with whether there is any row."""
    stage, obstacle = model.reachable_pairs()
    scale = curvature_scale(model, initial)
    form = constrained_form(without_safety(model), model, stage, obstacle, scale, BARRIER_MARGIN)
    return form, len(stage) > 0
