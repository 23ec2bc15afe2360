"""The compiled SQP (arhc.sim.sqp): the QP against its optimality conditions, the SQP against closed forms."""

from __future__ import annotations

import numba
import numpy as np
import pytest

from arhc.sim import sqp
from arhc.sim.costs import CostModel
from arhc.sim.planner import plan
from arhc.sim.planner.constrained import barrier_constrained_form


def test_qp_meets_the_karush_kuhn_tucker_conditions_on_random_problems() -> None:
    """For a convex QP the KKT conditions are sufficient: feasibility, ``lambda >= 0``,
    stationarity ``H x + c = C^T lambda`` and complementarity certify the minimiser."""
    rng = np.random.default_rng(1)
    for _ in range(300):
        n, m = int(rng.integers(1, 25)), int(rng.integers(0, 80))
        a = rng.normal(size=(n, n))
        hessian = a @ a.T + 0.1 * np.eye(n)
        linear = 10.0 * rng.normal(size=n)
        rows = rng.normal(size=(m, n))
        bounds = rows @ rng.normal(size=n) - rng.uniform(0.0, 1.0, m)  # feasible by construction
        x, multipliers, status = sqp.solve_qp(np.linalg.cholesky(hessian), linear, rows, bounds)
        assert status == 0
        slack = rows @ x - bounds
        assert slack.min(initial=0.0) > -1e-9
        assert multipliers.min(initial=0.0) >= 0.0
        assert np.allclose(hessian @ x + linear, rows.T @ multipliers, atol=1e-8 * (1.0 + np.abs(linear).max()))
        assert np.abs(multipliers * slack).max(initial=0.0) < 1e-8


def test_qp_without_constraints_is_the_newton_step_and_reports_infeasible_rows() -> None:
    rng = np.random.default_rng(2)
    a = rng.normal(size=(5, 5))
    hessian, linear = a @ a.T + np.eye(5), rng.normal(size=5)
    x, _, status = sqp.solve_qp(np.linalg.cholesky(hessian), linear, np.zeros((0, 5)), np.zeros(0))
    assert status == 0 and np.allclose(x, -np.linalg.solve(hessian, linear), rtol=1e-12, atol=1e-12)
    # x_1 >= 1 and -x_1 >= 0 cannot both hold
    _, _, status = sqp.solve_qp(np.eye(2), np.zeros(2), np.array([[1.0, 0.0], [-1.0, 0.0]]), np.array([1.0, 0.0]))
    assert status == 1
    _, _, status = sqp.solve_qp(-np.eye(2), np.zeros(2), np.zeros((0, 2)), np.zeros(0))  # not a Cholesky factor
    assert status == 3


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_rank_one_update_of_the_factors_is_the_rank_one_change_of_the_matrix(sign: float) -> None:
    rng = np.random.default_rng(3)
    for _ in range(50):
        n = int(rng.integers(1, 20))
        unit_lower = np.tril(rng.normal(size=(n, n)), -1) + np.eye(n)
        diagonal = rng.uniform(0.5, 2.0, n)
        matrix = unit_lower @ np.diag(diagonal) @ unit_lower.T
        z = rng.normal(size=n)
        # a downdate that keeps the matrix positive definite: sigma above -1 / (z^T A^-1 z)
        sigma = sign * (1.0 if sign > 0 else 0.5 / (z @ np.linalg.solve(matrix, z)))
        sqp._rank_one_update(unit_lower, diagonal, z, sigma)
        assert np.all(diagonal > 0.0) and np.allclose(np.diag(unit_lower), 1.0)
        expected = matrix + sigma * np.outer(z, z)
        assert np.allclose(unit_lower @ np.diag(diagonal) @ unit_lower.T, expected, rtol=1e-10, atol=1e-10)


@numba.njit
def _outside_the_unit_disc(target, x):
    """``f = |x - target|^2`` with ``g = 1 - |x|^2 >= 0``: the closest point of the unit disc."""
    f = (x[0] - target[0]) ** 2 + (x[1] - target[1]) ** 2
    gradient = np.array([2.0 * (x[0] - target[0]), 2.0 * (x[1] - target[1])])
    values = np.array([1.0 - x[0] ** 2 - x[1] ** 2])
    jacobian = np.array([[-2.0 * x[0], -2.0 * x[1]]])
    return f, gradient, values, jacobian


@pytest.mark.parametrize("differences", [False, True])
def test_sqp_finds_the_closest_point_of_a_disc_and_of_a_box(differences: bool) -> None:
    box = np.full(2, 10.0)
    target = np.array([2.0, 2.0])
    x, status, iterations, _ = sqp.minimise(_outside_the_unit_disc, (target,), np.zeros(2), -box, box, 100, 1e-9,
                                            differences)  # fmt: skip
    assert status == sqp.CONVERGED and 0 < iterations < 100
    assert np.allclose(x, target / np.linalg.norm(target), atol=1e-7)
    # a box corner closer than the disc's edge: the bounds decide
    tight = np.array([0.5, 0.25])
    x, status, _, _ = sqp.minimise(_outside_the_unit_disc, (target,), np.zeros(2), -tight, tight, 100, 1e-9,
                                   differences)  # fmt: skip
    assert status == sqp.CONVERGED and np.allclose(x, tight, atol=1e-10)
    # from outside the disc (infeasible start) back onto its edge
    x, status, _, _ = sqp.minimise(_outside_the_unit_disc, (target,), np.array([3.0, -1.0]), -box, box, 100, 1e-9,
                                   differences)  # fmt: skip
    assert status == sqp.CONVERGED and np.allclose(x, target / np.linalg.norm(target), atol=1e-7)


@numba.njit
def _counted_form(counter, kernel, arguments, x):
    counter[0] += 1
    return kernel(*arguments, x)


@pytest.mark.parametrize("differences", [False, True])
def test_evaluations_are_the_calls_of_the_objective(differences: bool, benchmark_instances) -> None:
    problem = benchmark_instances(1, 10, seed=6)[0]
    model = CostModel.from_problem(problem)
    form, _ = barrier_constrained_form(model, np.zeros(problem.n_stages))  # the planner's problem
    counter = np.zeros(1, dtype=np.int64)
    bound = np.full(problem.n_stages, model.omega_max)
    arguments = (counter, form.func, form.args)
    _, _, iterations, evaluations = sqp.minimise(_counted_form, arguments, np.zeros(problem.n_stages), -bound, bound,
                                                 300, 1e-9, differences)  # fmt: skip
    assert evaluations == counter[0] > iterations > 0
    if differences:  # n more points at the start and at each accepted step
        assert evaluations >= (iterations + 1) * (problem.n_stages + 1)


def test_sqp_backends_reach_the_slsqp_optimum_on_the_benchmark_instances(benchmark_instances) -> None:
    """The planner's acceptance (docs/readings.md#planner-initial-guess-and-solver): within 1 % of
    scipy's SLSQP on at least 98 % of the instances, from the same starts."""
    gaps = []
    for problem in [*benchmark_instances(12, 10, seed=3), *benchmark_instances(6, 3, seed=5)]:
        reference = plan(problem, backend="slsqp", rng=np.random.default_rng(1)).cost
        for backend in ("sqp", "sqp-fd"):
            gaps.append(plan(problem, backend=backend, rng=np.random.default_rng(1)).cost / reference - 1.0)
    gaps = np.array(gaps)
    assert np.mean(gaps <= 0.01) >= 0.98
    assert np.median(np.abs(gaps)) < 1e-6
