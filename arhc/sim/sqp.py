"""A compiled SQP for small dense problems: ``min f(x)`` s.t. ``g(x) >= 0``, ``lo <= x <= hi``.

The planner's re-plans are small (``n`` = 3-25 turn rates, up to ~100 barrier rows) and many
(~3e5 per full run), so the time of a solve is the time around its arithmetic.  This module
keeps the whole solve, the objective's evaluations included, inside one compiled (numba) call.
The method is SLSQP's (Kraft 1988, "A software package for sequential quadratic programming",
DFVLR-FB 88-28), step for step, except for how the subproblem is solved:

* the quadratic subproblem of eq. 1 below, solved exactly by the dual active-set method of
  Goldfarb and Idnani (1983), :func:`solve_qp` (SLSQP: a least-squares form, LSQ/LSEI);
* a BFGS model ``B = L D L^T`` of the Lagrangian's Hessian, started at the identity, updated
  with Powell's damping by two rank-one changes of its factors (:func:`_rank_one_update`);
* a backtracking line search on the l1 merit function ``f + sum_j rho_j max(0, -g_j)``, with
  SLSQP's penalty update ``rho_j = max(|lambda_j|, (rho_j + |lambda_j|) / 2)``, Armijo test
  (a tenth of the predicted decrease), quadratic interpolation (factor >= 0.1) and at most
  11 trial points, the last of which is taken;
* SLSQP's stopping tests: a first-order test before the line search, and after it a change of
  ``f`` or a step below ``tolerance`` with the constraints met to it.  A direction that does not
  descend restarts ``B`` at the identity; the fifth restart ends the solve.

Subproblem at ``x`` (eq. 1), for the step ``d``::

    min  1/2 d^T B d + grad f(x)^T d   s.t.   g(x) + J_g(x) d >= 0,   lo - x <= d <= hi - x.

When its constraints cannot all be met (the linearised barriers ask for more than the bounds
allow), SLSQP's augmented problem is solved instead (eq. 2): a variable ``delta`` in [0, 1]
relaxes each violated row by ``delta`` times its violation, at the cost ``50 delta^2`` (then 10x,
up to 5 times), and the merit's predicted decrease counts the unrelaxed part ``1 - delta``.

Two tests differ from SLSQP's in the rounding regime only, where SLSQP's outcome depends on the
sign of a rounding error: a predicted merit decrease below the merit's rounding error counts as
no descent (SLSQP: below zero), so a null step is not searched along 300 times; and the relaxed
test after the last restart asks for the constraints too (SLSQP: only for a small slope).

The objective is any numba function ``objective(*arguments, x) -> (f, grad f, g, J_g)``.
"""

from __future__ import annotations

import numba
import numpy as np

#: Exit codes of :func:`minimise` (the first four as SLSQP's modes 0, 4, 8 and 9).
CONVERGED, INCOMPATIBLE, UPHILL, ITERATION_LIMIT = 0, 4, 8, 9
MESSAGES = {
    CONVERGED: "Optimization terminated successfully",
    INCOMPATIBLE: "Inequality constraints incompatible",
    UPHILL: "Positive directional derivative for linesearch",
    ITERATION_LIMIT: "Iteration limit reached",
}
#: A predicted merit decrease below this times the merit is no descent (its rounding error).
ROUNDING = float(np.finfo(np.float64).eps)
#: What a downdate of the BFGS factors that would lose definiteness leaves (SLSQP's ``epmach``).
DOWNDATE_FLOOR = 2.22e-16
#: Line-search evaluations per iteration, the last of which is accepted anyway (SLSQP's ``line > 10``).
MAX_LINE_STEPS = 11
#: Smallest factor by which one line-search step shortens the last (SLSQP's ``alfmin``).
MIN_STEP_FACTOR = 0.1
#: Relative forward-difference step (scipy's and fmincon's default, ``sqrt(eps)``).
DIFFERENCE_STEP = float(np.sqrt(np.finfo(np.float64).eps))
#: Curvature of the relaxation variable of eq. 2 and the attempts at the augmented problem, the
#: curvature 10x larger each time it is inconsistent too (SLSQP's: 100, 6 attempts).
RELAXATION_WEIGHT, MAX_RELAXATIONS = 100.0, 6
#: Starts of the BFGS model at the identity, the first included, after which a non-descent ends the solve (SLSQP's 5).
MAX_RESETS = 5


@numba.njit(cache=True)
def solve_qp(factor, linear, rows, bounds):
    """``min 1/2 x^T H x + c^T x`` s.t. ``rows @ x >= bounds``, exactly, for ``H = L L^T`` given by
    its lower-triangular Cholesky factor ``L`` (``factor``).

    The dual active-set method of Goldfarb and Idnani (1983): start at the unconstrained
    minimum ``-H^-1 c``, add the most violated constraint, and step in the primal and dual
    spaces, dropping an active constraint whose multiplier would turn negative, until no
    constraint is violated.  ``J`` (``J J^T = H^-1``) and the triangular ``R`` of the active
    rows are updated by Givens rotations.

    Returns
    -------
    x : (n,) the minimiser.
    multipliers : (m,) ``lambda >= 0`` with ``H x + c = rows^T lambda``, zero off the active set.
    status : 0 solved, 1 infeasible, 2 iteration limit, 3 ``L`` has a diagonal entry <= 0.
    """
    n, m = linear.shape[0], bounds.shape[0]
    x = np.zeros(n)
    multipliers = np.zeros(m)
    for j in range(n):
        if not factor[j, j] > 0.0:
            return x, multipliers, 3
    basis = np.zeros((n, n))  # J = L^-T: row j of J is column j of L^-1, the solution of L y = e_j
    for j in range(n):
        for i in range(j, n):
            acc = 1.0 if i == j else 0.0
            for k in range(j, i):
                acc -= factor[i, k] * basis[j, k]
            basis[j, i] = acc / factor[i, i]
    projected = np.zeros(n)  # J^T c, then x = -J J^T c
    for k in range(n):
        for i in range(n):
            projected[k] += basis[i, k] * linear[i]
    for i in range(n):
        for k in range(n):
            x[i] -= basis[i, k] * projected[k]

    triangle = np.zeros((n, n))  # R
    active = np.empty(n, dtype=np.int64)
    in_active = np.zeros(m, dtype=np.bool_)
    weights = np.zeros(n)  # multipliers of the active rows
    n_active = 0
    d, z, r = np.empty(n), np.empty(n), np.empty(n)
    scale = np.empty(m)
    for i in range(m):
        acc = 0.0
        for k in range(n):
            acc += rows[i, k] * rows[i, k]
        scale[i] = np.sqrt(acc)
    for _ in range(10 * (n + m) + 10):
        # step 1: the most violated row (relative to its norm), or done
        worst, p = 0.0, -1
        for i in range(m):
            if in_active[i] or scale[i] == 0.0:
                continue
            acc = -bounds[i]
            for k in range(n):
                acc += rows[i, k] * x[k]
            slack = acc / scale[i]
            if slack < worst - 1e-12 * (1.0 + abs(bounds[i]) / scale[i]):
                worst, p = slack, i
        if p < 0:
            for k in range(n_active):
                multipliers[active[k]] = weights[k]
            return x, multipliers, 0
        added = 0.0
        while True:  # step 2: move towards meeting row p
            for j in range(n):
                acc = 0.0
                for k in range(n):
                    acc += basis[k, j] * rows[p, k]
                d[j] = acc
            for i in range(n):
                acc = 0.0
                for j in range(n_active, n):
                    acc += basis[i, j] * d[j]
                z[i] = acc
            for j in range(n_active - 1, -1, -1):
                acc = d[j]
                for k in range(j + 1, n_active):
                    acc -= triangle[j, k] * r[k]
                r[j] = acc / triangle[j, j]
            partial, drop = np.inf, -1
            for j in range(n_active):
                if r[j] > 0.0 and weights[j] / r[j] < partial:
                    partial, drop = weights[j] / r[j], j
            curvature = 0.0
            for k in range(n):
                curvature += z[k] * rows[p, k]
            full = np.inf
            if curvature > 1e-14 * scale[p] * scale[p]:
                acc = -bounds[p]
                for k in range(n):
                    acc += rows[p, k] * x[k]
                full = max(-acc / curvature, 0.0)
            step = min(partial, full)
            if step == np.inf:
                return x, multipliers, 1
            for k in range(n):
                x[k] += step * z[k]
            for j in range(n_active):
                weights[j] -= step * r[j]
            added += step
            if full <= partial:  # row p joins the active set: rotate d[n_active + 1:] into d[n_active]
                for j in range(n - 1, n_active, -1):
                    a, b = d[j - 1], d[j]
                    h = np.hypot(a, b)
                    if h == 0.0:
                        continue
                    c, s = a / h, b / h
                    d[j - 1], d[j] = h, 0.0
                    for i in range(n):
                        u, v = basis[i, j - 1], basis[i, j]
                        basis[i, j - 1], basis[i, j] = c * u + s * v, c * v - s * u
                for j in range(n_active + 1):
                    triangle[j, n_active] = d[j]
                active[n_active] = p
                in_active[p] = True
                weights[n_active] = added
                n_active += 1
                break
            # a multiplier reached zero first: row active[drop] leaves, R is re-triangularised
            in_active[active[drop]] = False
            for col in range(drop, n_active - 1):
                active[col] = active[col + 1]
                weights[col] = weights[col + 1]
                for i in range(n_active):
                    triangle[i, col] = triangle[i, col + 1]
            n_active -= 1
            for i in range(n_active + 1):
                triangle[i, n_active] = 0.0
            for col in range(drop, n_active):
                a, b = triangle[col, col], triangle[col + 1, col]
                h = np.hypot(a, b)
                if h == 0.0:
                    continue
                c, s = a / h, b / h
                for cc in range(col, n_active):
                    u, v = triangle[col, cc], triangle[col + 1, cc]
                    triangle[col, cc], triangle[col + 1, cc] = c * u + s * v, c * v - s * u
                for i in range(n):
                    u, v = basis[i, col], basis[i, col + 1]
                    basis[i, col], basis[i, col + 1] = c * u + s * v, c * v - s * u
            for cc in range(n_active):
                triangle[n_active, cc] = 0.0
    return x, multipliers, 2


@numba.njit(cache=True)
def _subproblem(unit_lower, diagonal, gradient, values, jacobian, x, lo, hi, relaxation):
    """The step ``d`` of eq. 1, ``B = L D L^T``, and the barrier rows' multipliers; with
    ``relaxation > 0`` the augmented problem of eq. 2, whose last variable ``delta`` is returned too (else 0)."""
    n, m = x.shape[0], values.shape[0]
    extra = 1 if relaxation > 0.0 else 0
    size = n + extra
    factor = np.zeros((size, size))
    for j in range(n):
        root = np.sqrt(diagonal[j])
        for i in range(j, n):
            factor[i, j] = unit_lower[i, j] * root
    linear = np.zeros(size)
    linear[:n] = gradient
    rows = np.zeros((m + 2 * (n + extra), size))
    bounds = np.empty(m + 2 * (n + extra))
    rows[:m, :n] = jacobian
    bounds[:m] = -values
    for i in range(n):
        rows[m + i, i], bounds[m + i] = 1.0, lo[i] - x[i]
        rows[m + n + i, i], bounds[m + n + i] = -1.0, x[i] - hi[i]
    if extra:
        factor[n, n] = np.sqrt(relaxation)
        for j in range(m):
            rows[j, n] = max(-values[j], 0.0)
        rows[m + 2 * n, n], bounds[m + 2 * n] = 1.0, 0.0
        rows[m + 2 * n + 1, n], bounds[m + 2 * n + 1] = -1.0, -1.0
    step, multipliers, status = solve_qp(factor, linear, rows, bounds)
    return step[:n].copy(), multipliers[:m].copy(), step[n] if extra else 0.0, status


@numba.njit(cache=True)
def _rank_one_update(unit_lower, diagonal, z, sigma):
    """``L D L^T + sigma z z^T`` in place of ``L`` (unit lower triangular) and ``D`` (Fletcher and
    Powell 1974, as SLSQP updates its BFGS factors): ``D`` stays positive also for ``sigma < 0``."""
    n = diagonal.shape[0]
    z = z.copy()
    t = 1.0 / sigma
    after = np.empty(n)  # t_i of the downdate, from a first pass through L w = z
    if sigma < 0.0:
        w = z.copy()
        for i in range(n):
            t += w[i] * w[i] / diagonal[i]
            for j in range(i + 1, n):
                w[j] -= w[i] * unit_lower[j, i]
        if t >= 0.0:  # the downdate would lose definiteness: keep it just positive
            t = DOWNDATE_FLOOR / sigma
        for i in range(n - 1, -1, -1):
            after[i] = t
            t -= w[i] * w[i] / diagonal[i]
    for i in range(n):
        v = z[i]
        delta = v / diagonal[i]
        t_next = after[i] if sigma < 0.0 else t + delta * v
        alpha = t_next / t
        diagonal[i] *= alpha
        if i == n - 1:
            break
        beta = delta / t_next
        if alpha > 4.0:  # the form that is stable for a large growth of D
            gamma = t / t_next
            for j in range(i + 1, n):
                u = unit_lower[j, i]
                unit_lower[j, i] = gamma * u + beta * z[j]
                z[j] -= v * u
        else:
            for j in range(i + 1, n):
                z[j] -= v * unit_lower[j, i]
                unit_lower[j, i] += beta * z[j]
        t = t_next


@numba.njit(cache=True)
def _violation(values):
    total = 0.0
    for v in values:
        total += max(-v, 0.0)
    return total


@numba.njit(inline="always")
def _finite_differences(objective, arguments, x, f, values, lo, hi):
    """Forward differences of ``f`` and ``g`` at ``x`` from ``n`` more evaluations (step
    ``DIFFERENCE_STEP * max(1, |x_i|)`` towards the inside of the box, as scipy and fmincon take it)."""
    n, m = x.shape[0], values.shape[0]
    gradient, jacobian = np.empty(n), np.empty((m, n))
    for i in range(n):
        h = DIFFERENCE_STEP * (1.0 if x[i] >= 0.0 else -1.0) * max(1.0, abs(x[i]))
        if not lo[i] <= x[i] + h <= hi[i]:
            h = -h
        shifted = x.copy()
        shifted[i] += h
        h = shifted[i] - x[i]  # the step as represented
        f_shifted, _, values_shifted, _ = objective(*arguments, shifted)
        gradient[i] = (f_shifted - f) / h
        for j in range(m):
            jacobian[j, i] = (values_shifted[j] - values[j]) / h
    return gradient, jacobian


@numba.njit(inline="always")
def minimise(objective, arguments, initial, lo, hi, max_iterations, tolerance, differences=False):
    """SLSQP's iteration (module docstring) on ``objective(*arguments, x)``.

    Parameters
    ----------
    objective : numba function returning ``(f, grad f (n,), g (m,), J_g (m, n))`` at ``x``.
    arguments : tuple of the objective's leading arguments.
    initial, lo, hi : (n,) start and box bounds.
    max_iterations : major iterations (subproblems solved) at most.
    tolerance : SLSQP's ``acc``: stop when ``f`` changes, or ``x`` moves, by less than this, with the
        constraints met to it.
    differences : take the derivatives by forward differences (:func:`_finite_differences`) at
        every accepted point instead of the objective's own; the line search needs only values.

    Returns
    -------
    x, status (``CONVERGED`` etc.), iterations, evaluations of ``objective``.
    """
    n = initial.shape[0]
    x = np.minimum(np.maximum(initial, lo), hi)
    f, gradient, values, jacobian = objective(*arguments, x.copy())
    evaluations = 1
    m = values.shape[0]
    if not np.isfinite(f):
        return x, UPHILL, 0, evaluations
    if differences:
        gradient, jacobian = _finite_differences(objective, arguments, x, f, values, lo, hi)
        evaluations += n
    unit_lower, diagonal = np.eye(n), np.ones(n)  # B = L D L^T
    penalty = np.zeros(m)
    resets = 1  # SLSQP counts the first identity as a reset
    for iteration in range(1, max_iterations + 1):
        problem = (unit_lower, diagonal, gradient, values, jacobian, x, lo, hi)
        step, multipliers, delta, status = _subproblem(*problem, 0.0)
        relaxation = RELAXATION_WEIGHT
        for _ in range(MAX_RELAXATIONS):
            if status != 1 or m == 0:
                break
            step, multipliers, delta, status = _subproblem(*problem, relaxation)
            relaxation *= 10.0
        if status != 0:
            return x, INCOMPATIBLE, iteration, evaluations
        slope = 0.0
        for i in range(n):
            slope += gradient[i] * step[i]
        optimality = abs(slope)
        for j in range(m):
            optimality += abs(multipliers[j]) * abs(values[j])
            penalty[j] = max(abs(multipliers[j]), 0.5 * (penalty[j] + abs(multipliers[j])))
        if optimality < tolerance and _violation(values) < tolerance:
            return x, CONVERGED, iteration, evaluations
        # directional derivative of the merit function along the step (the relaxed part of eq. 2 excepted)
        penalised = 0.0
        for j in range(m):
            penalised += penalty[j] * max(-values[j], 0.0)
        slope -= penalised * (1.0 - delta)
        merit = f + penalised
        if not slope < -ROUNDING * abs(merit):  # no descent the merit can resolve: restart the BFGS model
            resets += 1
            if resets > MAX_RESETS:
                met = slope < 10.0 * tolerance and _violation(values) < 10.0 * tolerance
                return x, CONVERGED if met else UPHILL, iteration, evaluations
            unit_lower, diagonal = np.eye(n), np.ones(n)
            continue

        length = 1.0
        for line in range(1, MAX_LINE_STEPS + 1):
            trial = np.minimum(np.maximum(x + length * step, lo), hi)
            f_new, gradient_new, values_new, jacobian_new = objective(*arguments, trial.copy())
            evaluations += 1
            change = f_new
            for j in range(m):
                change += penalty[j] * max(-values_new[j], 0.0)
            change -= merit
            expected = length * slope
            if change <= 0.1 * expected or line == MAX_LINE_STEPS:
                break
            factor = expected / (2.0 * (expected - change)) if np.isfinite(change) else 0.0
            length *= max(factor, MIN_STEP_FACTOR)
        if not np.isfinite(f_new):
            return x, UPHILL, iteration, evaluations
        if differences:
            gradient_new, jacobian_new = _finite_differences(objective, arguments, trial, f_new, values_new, lo, hi)
            evaluations += n

        moved = trial - x
        # damped BFGS update (Powell) of the Lagrangian's curvature along the step
        difference = gradient_new - gradient  # of the Lagrangian f - multipliers^T g
        for j in range(m):
            for i in range(n):
                difference[i] -= (jacobian_new[j, i] - jacobian[j, i]) * multipliers[j]
        curved = np.zeros(n)  # B s = L (D (L^T s))
        for k in range(n):
            acc = 0.0
            for i in range(k, n):
                acc += unit_lower[i, k] * moved[i]
            acc *= diagonal[k]
            for i in range(k, n):
                curved[i] += unit_lower[i, k] * acc
        along = quadratic = 0.0
        for i in range(n):
            along += moved[i] * difference[i]
            quadratic += moved[i] * curved[i]
        if quadratic > 0.0:
            if along < 0.2 * quadratic:
                theta = 0.8 * quadratic / (quadratic - along)
                difference = theta * difference + (1.0 - theta) * curved
                along = 0.2 * quadratic
            _rank_one_update(unit_lower, diagonal, difference, 1.0 / along)
            _rank_one_update(unit_lower, diagonal, curved, -1.0 / quadratic)
        f_old = f
        x, f, gradient, values, jacobian = trial, f_new, gradient_new, values_new, jacobian_new
        small_change = abs(f - f_old) < tolerance or np.sqrt(np.sum(moved * moved)) < tolerance
        if small_change and _violation(values) < tolerance:
            return x, CONVERGED, iteration, evaluations
    return x, ITERATION_LIMIT, max_iterations, evaluations
