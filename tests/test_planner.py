"""The trajectory optimiser: goal seeking, obstacle clearance, fallback, determinism."""

from __future__ import annotations

import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

from arhc.sim.costs import CostModel, PlanningProblem, Weights, evaluate, evaluate_batch, mahalanobis_shapes
from arhc.sim.dynamics import rollout
from arhc.sim.planner import BACKENDS, candidate_sequences, plan, swerve_then_pursue, turn_rate_lattice


def open_field(goal=(100.0, 80.0), n_stages: int = 10) -> PlanningProblem:
    return PlanningProblem(pose=np.zeros(3), goal=np.array(goal), n_stages=n_stages)


@pytest.mark.parametrize("backend", BACKENDS)
def test_open_field_turns_towards_an_off_axis_goal_within_bounds(backend: str) -> None:
    problem = open_field()
    result = plan(problem, backend, rng=np.random.default_rng(1))
    straight = evaluate(CostModel.from_problem(problem), np.zeros(problem.n_stages))[0]
    assert result.cost < straight
    assert np.all(np.abs(result.turn_rates) <= problem.omega_max)
    assert result.turn_rates[0] > 0.0  # the goal is to the left
    goal_bearing = np.arctan2(80.0, 100.0)
    assert abs(result.poses[-1, 2] - goal_bearing) < abs(goal_bearing)
    assert not result.fallback


def test_backends_agree_on_the_open_field() -> None:
    problem = open_field(goal=(-60.0, 150.0))
    costs = [plan(problem, b, rng=np.random.default_rng(2)).cost for b in BACKENDS]
    assert costs[0] == pytest.approx(costs[1], rel=1e-6)


@pytest.mark.parametrize("backend", BACKENDS)
def test_tree_on_the_straight_line_is_passed_outside_the_barrier(backend: str) -> None:
    tree = np.array([[25.0, 0.5]])
    problem = PlanningProblem(pose=np.zeros(3), goal=np.array([270.0, 0.0]), obstacles=tree)
    straight = rollout(problem.pose, np.zeros(problem.n_stages), problem.speed, problem.ts)[1:, :2]
    assert np.min(np.linalg.norm(straight - tree, axis=1)) < problem.r_barrier  # the straight line is blocked
    result = plan(problem, backend, rng=np.random.default_rng(3))
    clearance = np.linalg.norm(result.poses[1:, :2] - tree, axis=1)
    assert np.all(clearance >= problem.r_barrier)
    assert result.breakdown.safety == 0.0
    assert np.all(np.abs(result.turn_rates) <= problem.omega_max)


def test_mahalanobis_ellipse_is_respected() -> None:
    tree = np.array([[30.0, 2.0]])
    shapes = mahalanobis_shapes(np.diag([1.0, 9.0])[None])  # long across the path: semi-axes 5 and 9.4 m
    problem = PlanningProblem(
        pose=np.zeros(3), goal=np.array([270.0, 0.0]), obstacles=tree, shapes=shapes, r_barrier=1.0
    )
    result = plan(problem, rng=np.random.default_rng(4))
    d = result.poses[1:, :2] - tree
    assert np.all(np.einsum("ni,ij,nj->n", d, shapes[0], d) >= 1.0)
    assert result.breakdown.safety == 0.0


@pytest.mark.parametrize("backend", BACKENDS)
def test_no_optimiser_budget_falls_back_to_the_best_candidate(backend: str) -> None:
    problem = PlanningProblem(pose=np.zeros(3), goal=np.array([270.0, 40.0]), obstacles=[[25.0, 0.5], [40.0, 6.0]])
    result = plan(problem, backend, rng=np.random.default_rng(5), max_iterations=0)
    assert result.fallback
    candidates = candidate_sequences(problem, np.random.default_rng(5), 128)
    costs = evaluate_batch(CostModel.from_problem(problem), candidates).sum(axis=1)
    assert result.cost == pytest.approx(costs.min(), rel=1e-12)
    assert plan(problem, backend, rng=np.random.default_rng(5)).cost < result.cost


@pytest.mark.parametrize("backend", BACKENDS)
def test_same_rng_gives_the_same_plan(backend: str) -> None:
    problem = PlanningProblem(pose=np.zeros(3), goal=np.array([200.0, -30.0]), obstacles=[[20.0, -1.0], [35.0, 5.0]])
    first = plan(problem, backend, rng=np.random.default_rng(6))
    second = plan(problem, backend, rng=np.random.default_rng(6))
    assert np.array_equal(first.turn_rates, second.turn_rates)
    assert np.array_equal(plan(problem, backend).turn_rates, plan(problem, backend).turn_rates)


def test_result_reports_the_paper_cost_and_path_of_its_plan() -> None:
    problem = PlanningProblem(
        pose=np.array([5.0, 2.0, 0.3]),
        goal=np.array([150.0, 90.0]),
        obstacles=[[30.0, 12.0], [45.0, 20.0]],
        info_prior=[0.5, 0.2],
        weights=Weights(w_info0=2e-5),
    )
    result = plan(problem, rng=np.random.default_rng(7))
    cost, _, breakdown = evaluate(CostModel.from_problem(problem, prune=False), result.turn_rates)
    assert result.cost == pytest.approx(cost, rel=1e-12)
    assert result.breakdown.total == pytest.approx(cost, rel=1e-12)
    assert breakdown.information > 0.0
    assert np.allclose(result.poses, rollout(problem.pose, result.turn_rates, problem.speed, problem.ts))
    assert result.cpu_s > 0.0


def test_warm_start_is_resized_and_never_worsens_the_plan() -> None:
    problem = PlanningProblem(pose=np.zeros(3), goal=np.array([270.0, 0.0]), obstacles=[[25.0, 0.5]])
    previous = plan(problem, rng=np.random.default_rng(8))
    short = plan(problem, warm_start=previous.turn_rates[:4], n_candidates=0)
    assert len(short.turn_rates) == problem.n_stages
    exact = plan(problem, warm_start=previous.turn_rates, n_candidates=0)
    assert exact.cost <= previous.cost + 1e-9 * abs(previous.cost)
    with pytest.raises(ValueError, match="warm_start"):
        plan(problem, warm_start=[])


def test_candidates_stay_within_bounds_and_cover_the_lattice() -> None:
    problem = PlanningProblem(pose=np.zeros(3), goal=np.array([50.0, 50.0]), omega_max=0.7)
    candidates = candidate_sequences(problem, np.random.default_rng(9), 64, warm_start=np.full(10, 3.0))
    assert np.all(np.abs(candidates) <= 0.7 + 1e-15)
    lattice = turn_rate_lattice(10, 0.7)
    assert lattice.shape == (5**4, 10)
    assert len(np.unique(lattice, axis=0)) == 5**4
    assert turn_rate_lattice(3, 1.0).shape == (5**3, 3)


def test_bad_arguments_are_named() -> None:
    problem = open_field()
    with pytest.raises(ValueError, match="backend"):
        plan(problem, backend="fmincon")
    with pytest.raises(ValueError, match="n_starts"):
        plan(problem, n_starts=0)
    with pytest.raises(ValueError, match="max_iterations"):
        plan(problem, max_iterations=-1)


def test_finite_difference_backend_reaches_the_analytic_optimum(benchmark_instances) -> None:
    """``slsqp-fd`` (fmincon's default gradients) ends where the analytic SLSQP does (benchmark instances)."""
    gaps = []
    for problem in benchmark_instances(8, 10, seed=3):
        analytic = plan(problem, backend="slsqp", rng=np.random.default_rng(1))
        differenced = plan(problem, backend="slsqp-fd", rng=np.random.default_rng(1))
        gaps.append(abs(differenced.cost - analytic.cost) / max(abs(analytic.cost), 1.0))
    assert np.median(gaps) < 1e-9 and max(gaps) < 1e-6  # measured: median 3e-13, max 9e-12


@pytest.mark.parametrize("backend", ("slsqp", "slsqp-fd"))
def test_evaluation_count_is_every_call_of_the_cost_function(backend: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """``n_optimiser_evaluations`` equals the calls of the compiled cost form counted from outside;
    ``n_evaluations`` adds the candidates, 2 comparisons per start and the final breakdown."""
    from arhc.sim.planner import constrained  # the problem every SQP backend solves

    calls = []
    real_form = constrained.constrained_form

    def counted_form(*args, **kwargs):
        form = real_form(*args, **kwargs)

        def wrapper(u):
            calls.append(1)
            return form(u)

        return wrapper

    monkeypatch.setattr(constrained, "constrained_form", counted_form)
    problem = PlanningProblem(pose=np.zeros(3), goal=np.array([270.0, 0.0]), obstacles=np.array([[25.0, 0.5]]))
    result = plan(problem, backend, rng=np.random.default_rng(3), n_starts=1)
    n_candidates = len(candidate_sequences(problem, np.random.default_rng(3), 128))
    assert result.n_optimiser_evaluations == len(calls) > 0
    assert result.n_evaluations == n_candidates + len(calls) + 2 + 1


@pytest.mark.parametrize(
    ("exact", "differenced", "points_per_gradient"), [("slsqp", "slsqp-fd", 2), ("sqp", "sqp-fd", 1)]
)
def test_finite_differences_cost_about_one_evaluation_per_stage_more_per_iteration(
    exact: str, differenced: str, points_per_gradient: int
) -> None:
    """Forward differences need N extra points per gradient: scipy's SLSQP differences the
    objective and the constraints separately (2 N), the compiled SQP both at once (N)."""
    problem = PlanningProblem(pose=np.zeros(3), goal=np.array([270.0, 0.0]), obstacles=np.array([[25.0, 0.5]]))
    analytic = plan(problem, exact, rng=np.random.default_rng(3), n_starts=1)
    result = plan(problem, differenced, rng=np.random.default_rng(3), n_starts=1)
    per_iteration = result.n_optimiser_evaluations / result.n_iterations
    assert analytic.n_optimiser_evaluations / analytic.n_iterations < 3
    n = problem.n_stages
    assert points_per_gradient * n <= per_iteration <= points_per_gradient * n + 3


def test_plain_random_search_leaves_out_the_structured_candidates() -> None:
    problem = open_field()
    plain = candidate_sequences(problem, np.random.default_rng(9), 64, warm_start=np.full(10, 0.1), structured=False)
    assert plain.shape == (64 + 1 + 8, problem.n_stages)  # random, the warm start and its 8 perturbations
    with pytest.raises(ValueError, match="no initial-guess candidate"):
        plan(problem, n_candidates=0, structured=False)
    assert plan(problem, n_candidates=16, structured=False, rng=np.random.default_rng(2)).n_evaluations > 16


def test_the_core_driver_takes_scipys_iterates_bit_for_bit(benchmark_instances) -> None:
    """``slsqp`` (our loop around SLSQP's compiled step) and ``slsqp-scipy`` (scipy.optimize.minimize)
    visit the same points and end at the same plan, to the bit, on the benchmark instances."""
    for problem in [*benchmark_instances(6, 10, seed=4), *benchmark_instances(4, 3, seed=5), open_field()]:
        core = plan(problem, backend="slsqp", rng=np.random.default_rng(2))
        reference = plan(problem, backend="slsqp-scipy", rng=np.random.default_rng(2))
        assert core.turn_rates.tobytes() == reference.turn_rates.tobytes()
        assert (core.n_iterations, core.n_evaluations, core.message, core.fallback) == (
            reference.n_iterations, reference.n_evaluations, reference.message, reference.fallback)


def test_swerves_hold_their_rate_then_pursue_the_goal() -> None:
    problem = PlanningProblem(pose=np.array([3.0, -2.0, 0.4]), goal=np.array([120.0, 35.0]), obstacles=np.zeros((0, 2)),
                              n_stages=8)  # fmt: skip
    omega, n, ts = problem.omega_max, problem.n_stages, problem.ts
    u = swerve_then_pursue(problem)
    assert u.shape == (6 * n + 1, n) and np.all(np.abs(u) <= omega)
    rates = np.repeat([1.0, -1.0, 0.5, -0.5, 0.25, -0.25], n) * omega
    durations = np.tile(np.arange(1, n + 1), 6)
    for row, (rate, m) in enumerate(zip(rates, durations)):
        assert np.all(u[row, :m] == rate)
    # Pursuit (the last row from the start): unless clipped, each stage's mid-stage heading
    # (eq. 2: psi + u Ts / 2) points at the goal from where the stage starts.
    poses = rollout(problem.pose, u[-1], problem.speed, ts)
    free = np.abs(u[-1]) < omega
    aim = np.arctan2(problem.goal[1] - poses[:-1, 1], problem.goal[0] - poses[:-1, 0])
    assert free.sum() >= n - 1
    assert np.allclose(np.angle(np.exp(1j * (poses[:-1, 2] + 0.5 * ts * u[-1] - aim)))[free], 0.0, atol=1e-12)
    # Without a goal the swerves fly straight on after their turn.
    straight = swerve_then_pursue(replace(problem, goal=None))
    assert np.all(straight[-1] == 0.0) and np.all(straight[0, 1:] == 0.0)


def test_a_simulation_job_loads_neither_scipy_optimize_nor_cvxpy() -> None:
    # the default backend needs SLSQP's compiled step only; the other backends import the rest when asked
    code = "import sys, arhc.sim.missions; print('scipy.optimize' in sys.modules, 'cvxpy' in sys.modules)"
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert loaded == ["False", "False"]


def test_the_compiled_solver_is_loaded_from_numbas_cache_in_a_new_process() -> None:
    """A numba function passed as an argument into a compiled call is compiled anew in every
    process (~20 s here); the planner's SQP entry names its objective inside, so it is cached."""
    code = ("from arhc import numerics; numerics.apply()\n"
            "from arhc.sim import planner; from arhc.sim.planner import compiled_sqp; planner.warm_up('sqp')\n"
            "print(sum(compiled_sqp.minimise_constrained_form.stats.cache_hits.values()))")  # fmt: skip
    hits = [int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)
            for _ in range(2)]  # the first process may compile and write the cache
    assert hits[1] >= 1
