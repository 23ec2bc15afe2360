"""The ARHC objective (eqs. 6-11, 32-33, 37-39) against closed forms and finite differences."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from arhc.sim.costs import (
    CostModel,
    PlanningProblem,
    Weights,
    constrained_form,
    constraint_curvature,
    control_navigation_hessian,
    evaluate,
    evaluate_batch,
    evaluate_lattice,
    linearise,
    mahalanobis_shapes,
    safety_constraints,
    scaled,
)
from arhc.sim.dynamics import rollout, wrap_angle
from arhc.sim.information import predicted_information_trace
from arhc.sim.planner import lattice_layout, turn_rate_lattice

TERMS = ("control", "navigation", "information", "safety")


def reference_terms(problem: PlanningProblem, u: np.ndarray) -> np.ndarray:
    """Eqs. 7-11 written out directly (loops, no pruning): an independent implementation."""
    w = scaled(problem.weights, problem.ts, problem.horizon_s)
    poses = rollout(problem.pose, u, problem.speed, problem.ts)[1:]
    j_u = w.w_u * np.sum(u**2)
    j_nav = 0.0
    if problem.goal is not None:
        err = [float(np.sum((p[:2] - problem.goal) ** 2)) for p in poses]
        j_nav = w.w_nav * sum(err) + w.w_goal * err[-1]
    j_info, j_safe = 0.0, 0.0
    for j, obstacle in enumerate(problem.obstacles):
        eta = problem.info_prior[j] if problem.info_prior is not None else 1.0
        for pose in poses:
            rel = obstacle - pose[:2]
            r_sq = float(rel @ rel)
            bearing = wrap_angle(np.arctan2(rel[1], rel[0]) - pose[2])
            in_fov = problem.half_fov is None or abs(bearing) <= problem.half_fov
            if r_sq <= problem.max_range**2 and in_fov:
                eta += 1.0 / (r_sq * problem.sigma**2)
            j_info += w.w_info / len(problem.obstacles) / eta
            x = float(rel @ problem.shapes[j] @ rel)
            j_safe += w.w_safe * max(problem.r_barrier**2 - x, 0.0)
    return np.array([j_u, j_nav, j_info, j_safe])


def forest_problem(rng: np.random.Generator, **overrides) -> PlanningProblem:
    """Obstacles scattered near a gently curving path from the origin, some far away."""
    near = rng.uniform([5.0, -15.0], [50.0, 15.0], (12, 2))
    far = rng.uniform([150.0, -150.0], [250.0, 150.0], (4, 2))
    obstacles = np.vstack([near, far])
    kwargs = dict(
        pose=np.array([0.0, 0.0, 0.1]),
        goal=np.array([200.0, 40.0]),
        obstacles=obstacles,
        info_prior=rng.uniform(0.05, 2.0, len(obstacles)),
        weights=Weights(w_info0=2e-5, w_safe=1.0),
    )
    kwargs.update(overrides)
    return PlanningProblem(**kwargs)


def isolate(problem: PlanningProblem, term: str) -> PlanningProblem:
    """The problem with every weight but ``term``'s set to zero."""
    base = problem.weights
    keep = {
        "control": dict(w_u0=base.w_u0),
        "navigation": dict(w_nav0=base.w_nav0, w_goal=base.w_goal),
        "information": dict(w_info0=1.0),
        "safety": dict(w_safe=base.w_safe),
    }[term]
    zero = dict(w_u0=0.0, w_nav0=0.0, w_goal=0.0, w_safe=0.0, w_info0=0.0)
    return replace(problem, weights=Weights(**{**zero, **keep}))


def away_from_kinks(problem: PlanningProblem, u: np.ndarray, margin: float = 1e-2) -> bool:
    """No barrier boundary, range limit or FOV edge within ``margin`` along the path."""
    poses = rollout(problem.pose, u, problem.speed, problem.ts)[1:]
    rel = problem.obstacles[None] - poses[:, None, :2]
    x = np.einsum("nmi,mij,nmj->nm", rel, problem.shapes, rel)
    r = np.linalg.norm(rel, axis=-1)
    off_axis = np.abs(wrap_angle(np.arctan2(rel[..., 1], rel[..., 0]) - poses[:, None, 2]))
    return bool(
        np.all(np.abs(x - problem.r_barrier**2) > margin)
        and np.all(np.abs(r - problem.max_range) > margin)
        and (problem.half_fov is None or np.all(np.abs(off_axis - problem.half_fov) > margin))
    )


def finite_difference(model: CostModel, u: np.ndarray, eps: float = 1e-6) -> np.ndarray:
    return np.array([(evaluate(model, u + eps * e)[0] - evaluate(model, u - eps * e)[0]) / (2 * eps) for e in np.eye(len(u))])


@pytest.mark.parametrize("term", TERMS)
@pytest.mark.parametrize("half_fov", [np.deg2rad(50.0), None])
def test_gradient_of_each_term_matches_finite_differences(term: str, half_fov: float | None) -> None:
    rng = np.random.default_rng(11)
    checked = 0
    for _ in range(500):
        if checked == 4:
            break
        problem = isolate(forest_problem(rng, half_fov=half_fov, max_range=30.0), term)
        u = rng.uniform(-0.6, 0.6, problem.n_stages)
        if not away_from_kinks(problem, u):
            continue
        model = CostModel.from_problem(problem)
        value, grad, breakdown = evaluate(model, u)
        if getattr(breakdown, term) == 0.0:
            continue  # e.g. no active barrier pair on this path: nothing to check
        fd = finite_difference(model, u)
        assert np.allclose(grad, fd, rtol=1e-5, atol=1e-7 * max(1.0, np.abs(fd).max())), (term, grad, fd)
        checked += 1
    assert checked == 4


def test_single_and_batch_evaluators_match_the_equations_written_out() -> None:
    rng = np.random.default_rng(5)
    problem = forest_problem(rng, weights=Weights(w_info0=0.3, w_safe=10.0))
    model = CostModel.from_problem(problem)
    u = rng.uniform(-1.0, 1.0, (20, problem.n_stages))
    batch = evaluate_batch(model, u)
    for row, parts in zip(u, batch):
        expected = reference_terms(problem, row)
        _, _, breakdown = evaluate(model, row)
        assert np.allclose(parts, expected, rtol=1e-12, atol=1e-12)
        assert np.allclose([getattr(breakdown, t) for t in TERMS], expected, rtol=1e-12, atol=1e-12)
        assert breakdown.total == pytest.approx(expected.sum(), rel=1e-12)


@pytest.mark.parametrize("n_stages", [10, 7, 3, 1])
@pytest.mark.parametrize("goal", [np.array([200.0, 40.0]), np.array([12.0, 1.0])])  # far; reached mid-lattice
def test_lattice_evaluator_is_the_batch_evaluator_of_the_lattice_bit_for_bit(n_stages: int, goal: np.ndarray) -> None:
    rng = np.random.default_rng(n_stages)
    a = rng.uniform(0.5, 2.0, (16, 2))
    problem = forest_problem(rng, n_stages=n_stages, goal=goal, goal_radius=4.0, r_barrier=1.0,
                             shapes=np.einsum("mi,ij->mij", 1.0 / a**2, np.eye(2)))
    model = CostModel.from_problem(problem)
    lattice = evaluate_lattice(model, *lattice_layout(n_stages, problem.omega_max))
    batch = evaluate_batch(model, turn_rate_lattice(n_stages, problem.omega_max))
    assert np.all(batch[:, 2] > model.info_constant)  # the information term takes part, and the barrier:
    assert np.any(batch[:, 3] > 0.0) or n_stages == 1
    assert np.array_equal(lattice, batch)


def test_lattice_evaluator_names_a_layout_that_does_not_fit_the_problem() -> None:
    model = CostModel.from_problem(forest_problem(np.random.default_rng(1), n_stages=5))
    with pytest.raises(ValueError, match="sum to the 5 stages"):
        evaluate_lattice(model, [-1.0, 0.0, 1.0], [2, 2])


@pytest.mark.parametrize("safety", ["fixed", "mahalanobis"])
def test_constrained_form_is_evaluate_and_safety_constraints_bit_for_bit(safety: str) -> None:
    rng = np.random.default_rng(9)
    for _ in range(10):
        problem = forest_problem(rng, weights=Weights(w_info0=0.3))
        if safety == "mahalanobis":
            a = rng.uniform(0.5, 2.0, (len(problem.obstacles), 2))
            shapes = np.einsum("mi,ij->mij", 1.0 / a**2, np.eye(2))
            problem = replace(problem, shapes=shapes, r_barrier=1.0)
        model = CostModel.from_problem(problem)
        smooth = replace(model, safe_positions=np.zeros((0, 2)), safe_shapes=np.zeros((0, 2, 2)), safe_extent=np.zeros(0))
        stage, obstacle = model.reachable_pairs()
        scale, margin = rng.uniform(0.1, 10.0), 1e-6
        form = constrained_form(smooth, model, stage, obstacle, scale, margin)
        for u in rng.uniform(-1.0, 1.0, (5, problem.n_stages)):
            cost, grad, values, jac = form(u)
            expected_cost, expected_grad, _ = evaluate(smooth, u)
            expected_values, expected_jac = safety_constraints(model, linearise(model, u), stage, obstacle)
            assert cost == expected_cost * scale
            assert np.array_equal(grad, expected_grad * scale)
            assert np.array_equal(values, expected_values - margin)
            assert np.array_equal(jac, expected_jac)


def test_pruning_far_obstacles_leaves_the_cost_unchanged() -> None:
    rng = np.random.default_rng(8)
    problem = forest_problem(rng, weights=Weights(w_info0=0.5, w_safe=3.0))
    pruned, full = CostModel.from_problem(problem), CostModel.from_problem(problem, prune=False)
    assert len(pruned.safe_positions) < len(full.safe_positions)
    assert len(pruned.info_positions) < len(full.info_positions)
    u = rng.uniform(-1.0, 1.0, (50, problem.n_stages))
    assert np.allclose(evaluate_batch(pruned, u), evaluate_batch(full, u), rtol=1e-12, atol=1e-12)


def test_information_term_matches_the_reference_predicted_trace() -> None:
    rng = np.random.default_rng(21)
    p_rel = np.array([np.diag(rng.uniform(0.5, 20.0, 2)) for _ in range(16)])
    p_rel_inv = np.linalg.inv(p_rel)
    problem = forest_problem(rng, info_prior=np.trace(p_rel_inv, axis1=1, axis2=2), weights=Weights(w_info0=1.0))
    model = CostModel.from_problem(problem)
    for u in rng.uniform(-1.0, 1.0, (5, problem.n_stages)):
        path = rollout(problem.pose, u, problem.speed, problem.ts)[1:]
        trace = predicted_information_trace(
            p_rel_inv, problem.obstacles, path, problem.sigma, problem.max_range, problem.half_fov
        )
        expected = scaled(problem.weights, problem.ts, problem.horizon_s).w_info / len(problem.obstacles) * np.sum(1.0 / trace)
        assert evaluate(model, u)[2].information == pytest.approx(expected, rel=1e-12)


def test_straight_line_closed_forms() -> None:
    """u2 = 0: p_n = p0 + n v Ts [cos psi, sin psi]; goal on the line at distance D."""
    psi, distance, n = 0.7, 237.0, 10
    heading = np.array([np.cos(psi), np.sin(psi)])
    problem = PlanningProblem(pose=np.array([3.0, -4.0, psi]), goal=np.array([3.0, -4.0]) + distance * heading, n_stages=n)
    w = scaled(problem.weights, problem.ts, problem.horizon_s)
    step_length = problem.speed * problem.ts
    remaining = distance - step_length * np.arange(1, n + 1)
    expected_nav = w.w_nav * np.sum(remaining**2) + w.w_goal * remaining[-1] ** 2
    _, _, breakdown = evaluate(CostModel.from_problem(problem), np.zeros(n))
    assert breakdown.control == 0.0
    assert breakdown.navigation == pytest.approx(expected_nav, rel=1e-12)
    positions = linearise(CostModel.from_problem(problem), np.zeros(n)).positions
    assert np.allclose(positions, problem.pose[:2] + step_length * np.arange(1, n + 1)[:, None] * heading)


def test_control_cost_of_a_constant_turn_is_horizon_independent() -> None:
    """Eq. 37 divides W_u by N: J_u = (Ts/T_h) W_u0 N c^2 = W_u0 c^2 for any N."""
    for n in (3, 7, 10):
        problem = PlanningProblem(pose=np.zeros(3), goal=None, n_stages=n)
        assert evaluate(CostModel.from_problem(problem), np.full(n, 0.8))[2].control == pytest.approx(0.5 * 0.64)


def test_weight_scaling_eq37() -> None:
    w = scaled(Weights(w_u0=0.5, w_nav0=0.0037, w_goal=0.0037, w_safe=1e10, w_info0=2e-5), ts=0.5, horizon_s=5.0)
    assert (w.w_u, w.w_nav, w.w_info) == pytest.approx((0.05, 0.00037, 2e-6))
    assert (w.w_goal, w.w_safe) == (0.0037, 1e10)
    with pytest.raises(ValueError, match="horizon_s"):
        scaled(Weights(), ts=0.5, horizon_s=0.0)


def test_fixed_radius_barrier_compares_the_squared_distance_with_r_safe_squared() -> None:
    problem = PlanningProblem(pose=np.zeros(3), goal=None, n_stages=1, weights=Weights(w_safe=2.0), obstacles=[[5.0, 3.9]])
    model = CostModel.from_problem(problem)
    assert evaluate(model, np.zeros(1))[2].safety == pytest.approx(2.0 * (16.0 - 3.9**2))
    far = replace(problem, obstacles=np.array([[5.0, 4.1]]))
    assert evaluate(CostModel.from_problem(far), np.zeros(1))[2].safety == 0.0


@pytest.mark.parametrize("angle", [0.0, np.deg2rad(30.0)])
def test_mahalanobis_shape_semi_axes_eq39(angle: float) -> None:
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    p_rel = rotation @ np.diag([4.0, 1.0]) @ rotation.T
    shape = mahalanobis_shapes(p_rel[None], n_sigma=3.0, r_safe=4.0)[0]
    semi_axes = np.sqrt([9.0 * 4.0 + 16.0, 9.0 * 1.0 + 16.0])  # sqrt(n^2 lambda + r^2)
    for axis, length in zip(rotation.T, semi_axes):
        d = length * axis
        assert d @ shape @ d == pytest.approx(1.0, rel=1e-12)
    assert np.allclose(np.linalg.inv(shape), rotation @ np.diag(semi_axes**2) @ rotation.T)


def test_mahalanobis_shapes_are_the_eigendecomposition_of_eq39_and_check_their_input() -> None:
    rng = np.random.default_rng(12)
    a = rng.normal(size=(200, 2, 2)) * rng.uniform(0.01, 10.0, (200, 1, 1))
    p_rel = a @ np.swapaxes(a, 1, 2)
    p_rel[:20] = np.einsum("mi,mj->mij", a[:20, 0], a[:20, 0])  # rank one: singular
    p_rel[20] = -1e-14 * np.eye(2)  # rounding-negative: clipped to 0
    values, vectors = np.linalg.eigh(p_rel)
    semi_axes_sq = 9.0 * np.clip(values, 0.0, None) + 16.0
    expected = np.einsum("mik,mk,mjk->mij", vectors, 1.0 / semi_axes_sq, vectors)
    assert np.allclose(mahalanobis_shapes(p_rel, 3.0, 4.0), expected, rtol=1e-10, atol=1e-14)
    with pytest.raises(ValueError, match="positive semi-definite"):
        mahalanobis_shapes(-np.eye(2)[None])
    with pytest.raises(ValueError, match="degenerate"):
        mahalanobis_shapes(np.diag([1.0, 0.0])[None], r_safe=0.0)
    with pytest.raises(ValueError, match=r"shape \(M, 2, 2\)"):
        mahalanobis_shapes(np.eye(3)[None])


def test_position_jacobian_and_constraints_match_finite_differences() -> None:
    rng = np.random.default_rng(3)
    problem = forest_problem(rng)
    model = CostModel.from_problem(problem)
    stage, obstacle = model.reachable_pairs()
    u = rng.uniform(-1.0, 1.0, problem.n_stages)
    lin = linearise(model, u)
    values, jac = safety_constraints(model, lin, stage, obstacle)
    eps = 1e-6
    for i, e in enumerate(np.eye(problem.n_stages)):
        plus, minus = linearise(model, u + eps * e), linearise(model, u - eps * e)
        assert np.allclose(lin.jacobian[:, :, i], (plus.positions - minus.positions) / (2 * eps), atol=1e-6)
        fd = (safety_constraints(model, plus, stage, obstacle)[0] - safety_constraints(model, minus, stage, obstacle)[0]) / (2 * eps)
        assert np.allclose(jac[:, i], fd, rtol=1e-6, atol=1e-8)
    d = lin.positions[stage] - model.safe_positions[obstacle]
    assert np.allclose(values, np.sum(d**2, axis=1) / 16.0 - 1.0)


def test_hessians_match_finite_differences_of_the_gradients() -> None:
    rng = np.random.default_rng(4)
    problem = forest_problem(rng, weights=Weights())
    model = CostModel.from_problem(replace(problem, obstacles=np.zeros((0, 2)), shapes=None, info_prior=None))
    constraints_model = CostModel.from_problem(problem)
    stage, obstacle = constraints_model.reachable_pairs()
    multipliers = rng.uniform(0.0, 1.0, len(stage))
    eps = 1e-6
    for u in (rng.uniform(-1.0, 1.0, problem.n_stages), np.zeros(problem.n_stages)):
        fd = np.array([(evaluate(model, u + eps * e)[1] - evaluate(model, u - eps * e)[1]) / (2 * eps) for e in np.eye(len(u))])
        assert np.allclose(control_navigation_hessian(model, u), fd, rtol=1e-6, atol=1e-6)

        def weighted_jacobian(v: np.ndarray) -> np.ndarray:
            return multipliers @ safety_constraints(constraints_model, linearise(constraints_model, v), stage, obstacle)[1]

        fd_c = np.array([(weighted_jacobian(u + eps * e) - weighted_jacobian(u - eps * e)) / (2 * eps) for e in np.eye(len(u))])
        assert np.allclose(constraint_curvature(constraints_model, u, stage, obstacle, multipliers), fd_c, rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize(
    ("overrides", "key"),
    [
        (dict(pose=np.zeros(2)), "pose"),
        (dict(obstacles=np.zeros((3, 3))), "obstacles"),
        (dict(n_stages=0), "n_stages"),
        (dict(half_fov=4.0), "half_fov"),
        (dict(weights=Weights(w_info0=1.0), info_prior=None), "info_prior"),
        (dict(shapes=-np.eye(2)[None].repeat(16, 0)), "shapes"),
        (dict(sigma=0.0), "sigma"),
    ],
)
def test_bad_input_names_the_key(overrides: dict, key: str) -> None:
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match=key):
        forest_problem(rng, **overrides)


@pytest.mark.parametrize(
    ("shape", "message"),
    [
        ([[1.0, 0.2], [0.2 + 1e-6, 1.0]], "symmetric"),
        ([[1.0, 0.0], [0.0, -1e-3]], "positive definite"),
        ([[-1.0, 0.0], [0.0, -1.0]], "positive definite"),  # det > 0, but negative definite
        ([[1.0, 2.0], [2.0, 1.0]], "positive definite"),  # indefinite: eigenvalues 3 and -1
    ],
)
def test_barrier_shapes_must_be_symmetric_positive_definite(shape: list, message: str) -> None:
    tree = np.array([[20.0, 0.0]])
    with pytest.raises(ValueError, match=message):
        PlanningProblem(pose=np.zeros(3), goal=np.array([50.0, 0.0]), obstacles=tree, shapes=np.array([shape]))
    rounded = np.array([[[2.0, 0.3], [0.3 * (1 + 1e-12), 1.0]]])  # symmetric to rounding: accepted
    assert PlanningProblem(pose=np.zeros(3), goal=np.array([50.0, 0.0]), obstacles=tree, shapes=rounded).shapes is not None
