"""Backend ``"scp"``: sequential convex programming with cvxpy + Clarabel.

Around the iterate, a convex quadratic model of ``J_u + J_nav`` (the exact Hessian, with the
barrier multipliers' curvature of the Lagrangian, negative eigenvalues clipped), ``J_info``
linearised, the barrier as linearised constraints with a heavily penalised nonnegative slack
(l1), box bounds and a trust region accepted or rejected on the true ``J``, with a second-order
correction back onto the curved barriers (see :mod:`arhc.sim.planner`).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ..costs import (
    CostModel,
    constraint_curvature,
    control_navigation_hessian,
    evaluate,
    linearise,
    safety_constraints,
)
from .constrained import BARRIER_MARGIN, Solve, without_safety

#: SCP stops when the predicted decrease falls below this times ``1 + |J|``.
SCP_TOLERANCE = 1e-8
#: l1 penalty on the slack of a linearised barrier row in the SCP subproblem (row scaled by
#: ``1 / r_barrier^2``, so the slack is dimensionless).
SCP_SLACK_PENALTY = 1e6


class _ConvexSubproblem:
    """The SCP subproblem in the step ``du``, built once with Parameters (DPP).

    minimise ``||L du||^2 + c^T du + rho * sum(s)`` subject to ``G du + s >= h``, ``s >= 0``,
    ``lo <= du <= hi``: ``L^T L`` is half the convexified Hessian of the Lagrangian, ``c``
    the gradient of ``J_u + J_nav + J_info``, each row of ``G, h`` a linearised barrier
    (inactive rows: ``G = 0``, ``h = -1``), ``lo, hi`` the turn-rate box and trust region.
    """

    def __init__(self, n_stages: int, n_rows: int) -> None:
        import cvxpy as cp  # here, not at module level: only this backend needs it (~0.6 s of imports per process)

        self.n_rows = n_rows
        self.step = cp.Variable(n_stages)
        self.slack = cp.Variable(n_rows, nonneg=True)
        self.l = cp.Parameter((n_stages, n_stages))
        self.c = cp.Parameter(n_stages)
        self.g = cp.Parameter((n_rows, n_stages))
        self.h = cp.Parameter(n_rows)
        self.lo = cp.Parameter(n_stages)
        self.hi = cp.Parameter(n_stages)
        objective = cp.sum_squares(self.l @ self.step) + self.c @ self.step + SCP_SLACK_PENALTY * cp.sum(self.slack)
        self.barrier_rows = self.g @ self.step + self.slack >= self.h
        constraints = [self.barrier_rows, self.step >= self.lo, self.step <= self.hi]
        self.problem = cp.Problem(cp.Minimize(objective), constraints)

    def solve(self) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
        """The optimal step and the barrier rows' multipliers, or ``None`` on a solver failure."""
        import cvxpy as cp

        try:
            self.problem.solve(solver=cp.CLARABEL)
        except cp.error.SolverError:
            return None
        if self.problem.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) or self.step.value is None:
            return None
        return np.asarray(self.step.value, dtype=float), np.asarray(self.barrier_rows.dual_value, dtype=float)


#: Subproblems by ``(n_stages, n_rows)``; rows are padded to a power of two (at least 16).
_SUBPROBLEMS: dict[tuple[int, int], _ConvexSubproblem] = {}


def _subproblem(n_stages: int, n_active: int) -> _ConvexSubproblem:
    n_rows = max(16, 1 << int(np.ceil(np.log2(max(n_active, 1)))))
    key = (n_stages, n_rows)
    if key not in _SUBPROBLEMS:
        _SUBPROBLEMS[key] = _ConvexSubproblem(n_stages, n_rows)
    return _SUBPROBLEMS[key]


def _convexified_factor(hessian: NDArray[np.float64]) -> NDArray[np.float64]:
    """``L`` with ``L^T L = H_+ / 2``, ``H_+`` the Hessian with negative eigenvalues clipped."""
    eigval, eigvec = np.linalg.eigh(0.5 * (hessian + hessian.T))
    return np.sqrt(0.5 * np.clip(eigval, 0.0, None))[:, None] * eigvec.T


def _restore_feasibility(
    model: CostModel, u: NDArray[np.float64], stage: NDArray[np.int64], obstacle: NDArray[np.int64]
) -> NDArray[np.float64]:
    """Second-order correction: minimum-norm steps onto the violated barrier constraints.

    A step of the linearised subproblem misses the curved constraints by O(step^2), and
    ``W_safe = 1e10`` turns even 1e-6 of violation into a rejected step; a few Gauss-Newton
    projections (microseconds) remove that miss.
    """
    values, jac = safety_constraints(model, linearise(model, u), stage, obstacle)
    for _ in range(3):
        if values.min(initial=0.0) >= 0.0:
            break
        near = values < BARRIER_MARGIN
        correction = np.linalg.lstsq(jac[near], 2.0 * BARRIER_MARGIN - values[near], rcond=None)[0]
        corrected = np.clip(u + correction, -model.omega_max, model.omega_max)
        corrected_values, corrected_jac = safety_constraints(model, linearise(model, corrected), stage, obstacle)
        if corrected_values.min() <= values.min():
            break
        u, values, jac = corrected, corrected_values, corrected_jac
    return u


def solve(
    model: CostModel, initial: NDArray[np.float64], max_iterations: int | None, tolerance: float
) -> Solve:
    """SCP from ``initial``; an evaluation is one linearisation or one cost of a point
    (the few linearisations of the feasibility correction are not counted)."""
    n = model.n_stages
    max_iterations = 30 if max_iterations is None else max_iterations
    smooth = without_safety(model)
    stage, obstacle = model.reachable_pairs()
    radius, min_radius, max_radius = 0.25 * model.omega_max, 1e-6 * model.omega_max, 2.0 * model.omega_max
    u = initial.copy()
    cost = evaluate(model, u)[0]
    multipliers = np.zeros(len(stage))  # of the barrier constraints, from the last subproblem
    for iteration in range(max_iterations):
        lin = linearise(model, u)
        values, jac = safety_constraints(model, lin, stage, obstacle)
        # Rows the step can violate inside the trust region: |jac du| <= ||jac||_1 radius.
        rows = np.nonzero(values - BARRIER_MARGIN <= np.abs(jac).sum(axis=1) * radius)[0]
        sub = _subproblem(n, len(rows))
        g, h = np.zeros((sub.n_rows, n)), np.full(sub.n_rows, -1.0)
        # Ask each row for the margin, except rows already inside it but feasible (left there by
        # the correction below): those only must not get worse, or the slack term would
        # promise a decrease the true J never shows.
        target = np.where((values[rows] >= 0.0) & (values[rows] < BARRIER_MARGIN), values[rows], BARRIER_MARGIN)
        g[: len(rows)], h[: len(rows)] = jac[rows], target - values[rows]
        # Hessian of the Lagrangian J - sum lambda g: the constraints' curvature steers steps
        # along curved active barriers (without it SCP crawls along them).
        hessian = control_navigation_hessian(model, u, lin)
        active = multipliers > 0.0
        if np.any(active):
            hessian -= constraint_curvature(model, u, stage[active], obstacle[active], multipliers[active], lin)
        factor = _convexified_factor(hessian)
        gradient = evaluate(smooth, u, lin)[1]
        sub.l.value, sub.c.value, sub.g.value, sub.h.value = factor, gradient, g, h
        sub.lo.value = np.maximum(-model.omega_max - u, -radius)
        sub.hi.value = np.minimum(model.omega_max - u, radius)
        solution = sub.solve()
        if solution is None:
            return Solve(u, False, iteration + 1, 2 * iteration + 2, f"subproblem failed: {sub.problem.status}")
        du, duals = solution
        slack_penalty = SCP_SLACK_PENALTY * (np.maximum(h - g @ du, 0.0) - np.maximum(h, 0.0)).sum()
        predicted = -(float(np.sum((factor @ du) ** 2)) + float(gradient @ du) + slack_penalty)
        if predicted <= tolerance * (1.0 + abs(cost)) or np.max(np.abs(du)) < 1e-7:
            return Solve(u, True, iteration + 1, 2 * iteration + 2, "converged: predicted decrease below tolerance")
        candidate = _restore_feasibility(model, np.clip(u + du, -model.omega_max, model.omega_max), stage, obstacle)
        candidate_cost = evaluate(model, candidate)[0]
        ratio = (cost - candidate_cost) / predicted
        if ratio > 0.1:
            u, cost = candidate, candidate_cost
            multipliers = np.zeros(len(stage))
            multipliers[rows] = np.maximum(duals[: len(rows)], 0.0)
        if ratio > 0.75 and np.max(np.abs(du)) > 0.99 * radius:
            radius = min(2.0 * radius, max_radius)
        elif ratio < 0.25:
            radius *= 0.5 if ratio > 0.1 else 0.25
        if radius < min_radius:
            return Solve(u, True, iteration + 1, 2 * iteration + 3, "converged: trust region collapsed")
    return Solve(u, False, max_iterations, 2 * max_iterations + 1, "iteration limit reached")
