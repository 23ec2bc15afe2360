"""Trajectory optimiser of the ARHC planner: random-search initial guess, then SQP (paper Sec. V).

The paper minimises eq. 6 with Matlab's ``fmincon`` (SQP) from an initial condition found by
random search.  :func:`plan` does the same with one of six backends behind one interface; all
minimise the same ``J`` (:mod:`arhc.sim.costs`) and report it at the returned plan.

``W_safe = 1e10`` as a hinge penalty breaks gradient solvers
(docs/readings.md#safety-barrier-eqs-10-11-38-39), so for the SQP backends the barrier region is
posed as inequality constraints ``d^T A d >= r_barrier^2`` at every stage that can reach an
obstacle (the exact-penalty equivalent: a feasible plan has ``J_safe = 0``) with analytic
Jacobians, and the objective handed to the optimiser is ``J_u + J_nav + J_info``.

* ``"sqp"`` (default) -- SLSQP's method compiled with the cost kernel (:mod:`arhc.sim.sqp`), the
  counterpart of ``fmincon``: one compiled call per solve.  Not SLSQP's iterates to the bit (its
  subproblem is solved by another method), but its optimum: the same iterations and evaluations
  to a few percent on the planner's problems (tests/test_sqp.py, docs/readings.md#planner-initial-guess-and-solver).
* ``"sqp-fd"`` -- the same with gradients and Jacobians by forward differences (what fmincon does
  by default, ``N`` more evaluations per accepted point): the counterpart of the paper's compute
  effort, whose cost grows with the number of stages.
* ``"slsqp"`` -- scipy's SLSQP driven by its compiled step without scipy's generic wrapper
  (:func:`_slsqp_core`): the iterates of ``"slsqp-scipy"``, bit for bit, in about 0.8x its time.
* ``"slsqp-scipy"`` -- the same through ``scipy.optimize.minimize(method="SLSQP")``: the reference.
* ``"slsqp-fd"`` -- scipy's SLSQP with forward differences (objective and constraints differenced
  separately, so ``2 N`` evaluations per point).
* ``"scp"`` -- sequential convex programming with cvxpy + Clarabel: around the iterate, a
  convex quadratic model of ``J_u + J_nav`` (the exact Hessian, with the barrier multipliers'
  curvature of the Lagrangian, negative eigenvalues clipped), ``J_info`` linearised, the
  barrier as linearised constraints with a heavily penalised nonnegative slack (l1), box
  bounds and a trust region accepted or rejected on the true ``J``, with a second-order
  correction back onto the curved barriers.  The convex problem is built once per
  ``(n_stages, constraint rows)`` with cvxpy Parameters (DPP) and cached.  The model uses
  the exact Hessian rather than Gauss-Newton because, with the goal ~1e2 m away, the
  curvature of eq. 2's heading rotation times ``p - g`` dominates ``J_nav``'s Hessian, and a
  step along a curved active barrier needs the constraint curvature.

Initial guesses: a random search over a lattice of block-constant manoeuvres, "swerve then
pursue" sequences, the warm start and random sequences; the optimiser runs from the best
``n_starts`` candidates whose paths differ (default 2 cold, 1 warm) and the best result wins.

A plan that leaves the optimiser worse than its initial guess, or an optimiser that fails or
does not converge within its budget, is flagged ``fallback``; the plan returned is then the
better (by ``J``) of the initial guess and the optimiser's last iterate.
"""

from __future__ import annotations

import functools
import importlib.machinery
import importlib.util
import time
from dataclasses import dataclass, replace
from typing import Callable, NamedTuple

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from arhc.sim import sqp
from arhc.sim.costs import (
    CostBreakdown,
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
    safety_constraints,
)
from arhc.sim.costs import _constrained_form_kernel  # compiled into the SQP's entry (_minimise_constrained_form)
from arhc.sim.dynamics import arc_step, rollout

BACKENDS = ("sqp", "sqp-fd", "slsqp", "slsqp-scipy", "slsqp-fd", "scp")
#: How each SLSQP backend drives the optimiser (``_solve_slsqp``).
SLSQP_DRIVERS = {"slsqp": "core", "slsqp-scipy": "scipy", "slsqp-fd": "scipy-fd"}

#: SLSQP ftol on the objective normalised to unit mean curvature (``_curvature_scale``).  The default
#: (1e-6) stops early (docs/readings.md#planner-initial-guess-and-solver: ~0.98x the start cost); this one converges to the reference.
SLSQP_FTOL = 1e-9
#: Iterations per SLSQP start: the intercept's 22-stage re-plans need up to ~120 (a budget of 100
#: left 13 % of them unconverged); navigation solves stay far below (7.6 on average), while 0.7 %
#: of exploration solves reach the limit (CHANGELOG.md).
SLSQP_MAX_ITERATIONS = 300
#: Constraints ask for ``d^T A d / r_barrier^2 - 1 >= BARRIER_MARGIN``: the optimisers meet
#: constraints to ~1e-10, and a violation that small still costs ``W_safe * 1e-10 * r^2 ~ 10``.
BARRIER_MARGIN = 1e-6
#: SCP stops when the predicted decrease falls below this times ``1 + |J|``.
SCP_TOLERANCE = 1e-8
#: l1 penalty on the slack of a linearised barrier row in the SCP subproblem (row scaled by
#: ``1 / r_barrier^2``, so the slack is dimensionless).
SCP_SLACK_PENALTY = 1e6


@dataclass(frozen=True)
class PlanResult:
    """Outcome of one re-plan.

    Attributes
    ----------
    turn_rates : (N,) planned turn rates ``u2`` [rad/s].
    cost : the paper's ``J`` (eq. 6) at ``turn_rates``.
    breakdown : its four terms.
    fallback : the optimiser failed, did not converge, or ended worse than the initial guess.
    n_iterations : optimiser iterations (SLSQP major iterations, SCP subproblems solved).
    n_evaluations : evaluations of the cost function, i.e. rollouts of one ``N``-stage plan
        with its costs (and constraints): random-search candidates, every point the optimiser
        asks for (finite-difference points included) and the final comparisons.  Unlike
        ``cpu_s`` it does not depend on the machine or the interpreter.
    n_optimiser_evaluations : the part of ``n_evaluations`` the optimiser asked for.
    cpu_s : CPU time of the whole call (``time.process_time``), random search included.
    problem : the problem planned for.
    backend : the backend used.
    message : the optimiser's last word (for logs).
    """

    turn_rates: NDArray[np.float64]
    cost: float
    breakdown: CostBreakdown
    fallback: bool
    n_iterations: int
    n_evaluations: int
    n_optimiser_evaluations: int
    cpu_s: float
    problem: PlanningProblem
    backend: str
    message: str

    @functools.cached_property
    def poses(self) -> NDArray[np.float64]:
        """(N + 1, 3) predicted poses along ``turn_rates`` (index 0: the start pose), on demand:
        only traces and tests look at them."""
        return rollout(self.problem.pose, self.turn_rates, self.problem.speed, self.problem.ts)


def plan(
    problem: PlanningProblem,
    backend: str = "sqp",
    warm_start: ArrayLike | None = None,
    rng: np.random.Generator | None = None,
    n_candidates: int = 128,
    n_starts: int | None = None,
    max_iterations: int | None = None,
    tolerance: float | None = None,
    structured: bool = True,
) -> PlanResult:
    """Optimise the turn-rate sequence of one re-plan (eq. 5).

    Parameters
    ----------
    problem : the estimated world and weights.
    backend : one of ``BACKENDS`` (module docstring).
    warm_start : previous plan already aligned with the current time (the caller drops the
        executed stages); truncated, or padded by repeating its last value, to ``n_stages``.
    rng : source of the random-search candidates; ``None`` means a fixed seed, so the
        planner is deterministic either way.
    n_candidates : number of random candidate sequences of the initial-guess search.
    n_starts : the optimiser runs from this many of the best candidates whose paths differ
        (``distinct_starts``) and keeps the best; default 2 cold, 1 with a warm start (the
        previous plan already picked a way through the obstacles).
    max_iterations : optimiser budget per start (default ``SLSQP_MAX_ITERATIONS`` SLSQP iterations or 30 SCP
        subproblems); 0 skips the optimiser, which then counts as a fallback.
    tolerance : convergence tolerance (default ``SLSQP_FTOL`` or ``SCP_TOLERANCE``): SLSQP's
        ``ftol`` on the curvature-normalised objective; for SCP the predicted decrease
        relative to ``1 + |J|`` below which it stops.
    structured : include the lattice and swerve-then-pursue candidates (``candidate_sequences``);
        ``False`` leaves a plain random search (and the warm start), as the paper describes it.
    """
    start = time.process_time()
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    if n_candidates < 0:
        raise ValueError(f"n_candidates must be >= 0, got {n_candidates}")
    n_starts = (1 if warm_start is not None else 2) if n_starts is None else n_starts
    if n_starts < 1:
        raise ValueError(f"n_starts must be >= 1, got {n_starts}")
    if max_iterations is not None and max_iterations < 0:
        raise ValueError(f"max_iterations must be >= 0, got {max_iterations}")
    if tolerance is not None and not tolerance > 0.0:
        raise ValueError(f"tolerance must be > 0, got {tolerance}")
    rng = rng if rng is not None else np.random.default_rng(0)
    model = CostModel.from_problem(problem)

    candidates = candidate_sequences(problem, rng, n_candidates, warm_start, structured)
    if len(candidates) == 0:
        raise ValueError("no initial-guess candidate: n_candidates = 0 needs the structured search or a warm start")
    terms = np.zeros((0, 4))
    if structured:  # the lattice's rows come first; they share the partial sums of common prefixes
        terms = evaluate_lattice(model, *lattice_layout(problem.n_stages, problem.omega_max))
    costs = np.vstack([terms, evaluate_batch(model, candidates[len(terms) :])]).sum(axis=1)
    best: tuple[float, NDArray[np.float64], bool, str] | None = None
    n_iterations = 0
    n_optimiser_evaluations = 0
    starts = distinct_starts(model, candidates, costs, n_starts)
    n_starts_used = len(starts)
    for initial in starts:
        if backend in SLSQP_DRIVERS:
            solve = _solve_slsqp(model, initial, max_iterations, tolerance or SLSQP_FTOL, SLSQP_DRIVERS[backend])
        elif backend in ("sqp", "sqp-fd"):
            solve = _solve_sqp(model, initial, max_iterations, tolerance or SLSQP_FTOL, backend == "sqp-fd")
        else:
            solve = _solve_scp(model, initial, max_iterations, tolerance or SCP_TOLERANCE)
        iterate, converged, message = solve.iterate, solve.converged, solve.message
        n_iterations += solve.iterations
        n_optimiser_evaluations += solve.evaluations
        iterate = np.clip(iterate, -model.omega_max, model.omega_max)
        cost, initial_cost = evaluate(model, iterate)[0], evaluate(model, initial)[0]
        improved = bool(np.isfinite(cost) and cost <= initial_cost)
        if not improved:
            iterate, cost = initial, initial_cost
        if best is None or cost < best[0]:
            best = (cost, iterate, converged and improved, message)
    cost, iterate, optimised, message = best
    return PlanResult(
        turn_rates=iterate,
        cost=float(cost),
        breakdown=evaluate(model, iterate)[2],
        fallback=not optimised,
        n_iterations=n_iterations,
        # the random search, the optimiser, iterate vs start (2 per start) and the final breakdown
        n_evaluations=len(candidates) + n_optimiser_evaluations + 2 * n_starts_used + 1,
        n_optimiser_evaluations=n_optimiser_evaluations,
        cpu_s=time.process_time() - start,
        problem=problem,
        backend=backend,
        message=message,
    )


@functools.cache
def warm_up(backend: str = "sqp") -> None:
    """Plan one small problem so the compiled kernels (numba cache) and solver code are loaded.

    Planner CPU time is a measured result (Tables 2, 4): without this, the first re-plan of
    every process would be charged the one-off loading.  Cached: runs once per process.
    """
    problem = PlanningProblem(
        pose=np.zeros(3), goal=np.array([50.0, 0.0]), n_stages=3, obstacles=np.array([[15.0, 1.0]]),
        info_prior=np.ones(1), weights=Weights(w_info0=2e-5),
    )
    plan(problem, backend=backend)


def distinct_starts(
    model: CostModel, candidates: NDArray[np.float64], costs: NDArray[np.float64], n_starts: int
) -> list[NDArray[np.float64]]:
    """The best candidates, in order of ``J``, whose paths pairwise differ.

    Two paths differ when at some stage they are farther apart than twice the median barrier
    extent (roughly: they pass an obstacle on different sides).  Local optimisers started
    from paths that do not differ tend to end in the same local optimum; with no obstacle in
    reach the problem has one basin.
    """
    order = np.argsort(costs, kind="stable")
    if len(model.safe_positions) == 0 or n_starts == 1:
        return [candidates[order[0]]]
    positions = rollout(model.pose, candidates, model.speed, model.ts)[:, 1:, :2]
    separation = 2.0 * float(np.median(model.safe_extent))
    chosen = [order[0]]
    remaining = order[1:]
    while len(chosen) < n_starts and len(remaining):
        # Keep the candidates that differ from the last chosen one; the best of them is next.
        gap = np.max(np.linalg.norm(positions[remaining] - positions[chosen[-1]], axis=-1), axis=1)
        remaining = remaining[gap > separation]
        if len(remaining):
            chosen.append(remaining[0])
            remaining = remaining[1:]
    return [candidates[i] for i in chosen]


def candidate_sequences(
    problem: PlanningProblem,
    rng: np.random.Generator,
    n_random: int,
    warm_start: ArrayLike | None = None,
    structured: bool = True,
) -> NDArray[np.float64]:
    """Candidate turn-rate sequences ``(B, N)`` of the random search, all within the bounds.

    Deterministic ones first: the lattice of :func:`turn_rate_lattice` (which covers the ways
    through the obstacles), "swerve then pursue" (turn at +-omega_max, +-omega_max/2 or
    +-omega_max/4 for the first m = 0..N stages, then head for the goal, or fly straight
    without one), the warm start and 8 perturbations of it.  Then ``n_random`` random ones:
    half piecewise-constant (1-3 segments of uniform turn rates), half smooth (clipped random
    walks).  Without ``structured`` the lattice and "swerve then pursue" are left out.
    """
    n, omega = problem.n_stages, problem.omega_max
    fixed = [turn_rate_lattice(n, omega), swerve_then_pursue(problem)] if structured else [np.zeros((0, n))]
    if warm_start is not None:
        warm = np.asarray(warm_start, dtype=float).ravel()
        if warm.size == 0 or not np.all(np.isfinite(warm)):
            raise ValueError("warm_start must be a non-empty finite sequence")
        warm = np.clip(np.concatenate([warm[:n], np.full(max(n - warm.size, 0), warm[-1])]), -omega, omega)
        fixed += [warm[None], np.clip(warm + rng.normal(0.0, 0.2 * omega, (8, n)), -omega, omega)]

    n_piecewise = n_random // 2
    values = rng.uniform(-omega, omega, (n_piecewise, 3))
    n_segments = rng.integers(1, 4, n_piecewise)
    cuts = rng.integers(1, max(n, 2), (n_piecewise, 2))
    n_smooth = n_random - n_piecewise
    walk_start, walk_steps = rng.uniform(-omega, omega, (n_smooth, 1)), rng.normal(0.0, 0.3 * omega, (n_smooth, n))
    return np.vstack(fixed + [_random_sequences(values, n_segments, cuts, walk_start, walk_steps, n, omega)])


@numba.njit(cache=True)
def _random_sequences(values, n_segments, cuts, walk_start, walk_steps, n_stages, omega):
    """The random candidates ``(P + S, N)`` from their draws: ``P`` piecewise-constant sequences
    (segment ``s`` holds ``values[:, s]``; the sorted ``cuts`` start segments 2 and 3, the unused
    ones moved past the end) and ``S`` random walks from ``walk_start`` with ``walk_steps``, clipped."""
    n_piecewise, n_smooth = values.shape[0], walk_steps.shape[0]
    out = np.empty((n_piecewise + n_smooth, n_stages))
    for row in range(n_piecewise):
        first, second = min(cuts[row, 0], cuts[row, 1]), max(cuts[row, 0], cuts[row, 1])
        if n_segments[row] < 3:
            second = n_stages
        if n_segments[row] < 2:
            first = n_stages
        for k in range(n_stages):
            out[row, k] = values[row, int(k >= first) + int(k >= second)]
    for row in range(n_smooth):
        total = 0.0
        for k in range(n_stages):
            total += walk_steps[row, k]  # the running sum, as np.cumsum adds
            out[n_piecewise + row, k] = min(max(walk_start[row, 0] + total, -omega), omega)
    return out


@functools.lru_cache(maxsize=64)
def turn_rate_lattice(n_stages: int, omega_max: float, n_levels: int = 5, n_blocks: int = 4) -> NDArray[np.float64]:
    """Every sequence holding one of ``n_levels`` turn rates in ``[-omega_max, omega_max]`` over
    each of ``min(n_blocks, N)`` near-equal blocks of stages: ``(n_levels^blocks, N)``, read-only.

    A systematic cover of the manoeuvres (625 for 10 stages): in forest instances it put the
    best start in the basin of the reference optimum far more often than random sequences did.
    """
    levels, block_lengths = lattice_layout(n_stages, omega_max, n_levels, n_blocks)
    grid = np.stack(np.meshgrid(*[levels] * len(block_lengths), indexing="ij"), axis=-1).reshape(-1, len(block_lengths))
    lattice = np.repeat(grid, block_lengths, axis=1)
    lattice.flags.writeable = False
    return lattice


@functools.lru_cache(maxsize=64)
def lattice_layout(
    n_stages: int, omega_max: float, n_levels: int = 5, n_blocks: int = 4
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Turn-rate levels and block lengths of :func:`turn_rate_lattice`, read-only."""
    # Shorter blocks first: the early stages decide which side of the near obstacles to take.
    block_lengths = np.array([len(b) for b in np.array_split(np.arange(n_stages), min(n_blocks, n_stages))[::-1]])
    levels = np.linspace(-omega_max, omega_max, n_levels)
    levels.flags.writeable = block_lengths.flags.writeable = False
    return levels, block_lengths


def swerve_then_pursue(problem: PlanningProblem) -> NDArray[np.float64]:
    """Turn at a fixed rate for the first m stages, then pursue the goal (or fly straight).

    Rates ``{+-1, +-1/2, +-1/4} * omega_max`` and ``m = 1..N``, plus pure pursuit from the
    start (``m = 0``): ``6 N + 1`` sequences ``(6 N + 1, N)``.  Pursuit aims the mid-stage
    heading (eq. 2 moves along ``psi + u Ts / 2``) at the goal within the turn-rate bound.
    """
    n, omega = problem.n_stages, problem.omega_max
    rates, durations = _swerve_family(n, omega)
    goal = np.full(2, np.nan) if problem.goal is None else np.asarray(problem.goal, dtype=float)
    return _swerve_then_pursue_kernel(problem.pose, goal, rates, durations, n, omega, problem.speed, problem.ts)


@functools.lru_cache(maxsize=64)
def _swerve_family(n_stages: int, omega_max: float) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Rates and durations of the ``6 N + 1`` swerves (the last: pursuit from the start), read-only."""
    rates = np.append(np.repeat(np.array([1.0, -1.0, 0.5, -0.5, 0.25, -0.25]) * omega_max, n_stages), 0.0)
    durations = np.append(np.tile(np.arange(1, n_stages + 1), 6), 0)
    rates.flags.writeable = durations.flags.writeable = False
    return rates, durations


@numba.njit(cache=True)
def _swerve_then_pursue_kernel(pose, goal, rates, durations, n_stages, omega, speed, ts):
    """Each sequence flown stage by stage: its rate while ``k < duration``, then pursuit (``goal``
    NaN: straight).  The operations of ``dynamics.step`` (``dynamics.arc_step``) and
    ``dynamics.wrap_angle`` on scalars, in their order: the same bits as the numpy form it replaced (vectorised over the sequences, with
    ~20 array operations per stage it took 10x the time)."""
    u = np.empty((len(rates), n_stages))
    for row in range(len(rates)):
        x, y, psi = pose[0], pose[1], pose[2]
        for k in range(n_stages):
            if k < durations[row]:
                rate = rates[row]
            elif np.isnan(goal[0]):
                rate = 0.0
            else:
                bearing = np.arctan2(goal[1] - y, goal[0] - x)
                wrapped = (bearing - psi + np.pi) % (2.0 * np.pi) - np.pi
                rate = min(max(2.0 * wrapped / ts, -omega), omega)
            u[row, k] = rate
            x, y, psi = arc_step(x, y, psi, rate, speed, ts)
    return u


def _without_safety(model: CostModel) -> CostModel:
    """The smooth part ``J_u + J_nav + J_info`` (the barrier goes into constraints)."""
    return replace(model, safe_positions=np.zeros((0, 2)), safe_shapes=np.zeros((0, 2, 2)), safe_extent=np.zeros(0))


def _curvature_scale(model: CostModel, u: NDArray[np.float64]) -> float:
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


def _barrier_constrained_form(model: CostModel, initial: NDArray[np.float64]) -> tuple[functools.partial, bool]:
    """The SQP backends' problem: ``J_u + J_nav + J_info`` scaled to unit curvature at ``initial``,
    and the barrier rows of the reachable (stage, obstacle) pairs (``costs.constrained_form``);
    with whether there is any row."""
    stage, obstacle = model.reachable_pairs()
    scale = _curvature_scale(model, initial)
    form = constrained_form(_without_safety(model), model, stage, obstacle, scale, BARRIER_MARGIN)
    return form, len(stage) > 0


def _solve_slsqp(
    model: CostModel, initial: NDArray[np.float64], max_iterations: int | None, tolerance: float, driver: str = "core"
) -> Solve:
    """SLSQP from ``initial``, driven by ``driver``:

    * ``"core"``: :func:`_slsqp_core`, the compiled SLSQP step of scipy without its Python
      wrapper (the same iterates, bit for bit: tests/test_planner.py);
    * ``"scipy"``: ``scipy.optimize.minimize(method="SLSQP")`` with the exact gradients (the
      reference);
    * ``"scipy-fd"``: the same with forward-difference gradients and Jacobians (fmincon's default).
    """
    form, constrained = _barrier_constrained_form(model, initial)
    last: list = [None, None, 0]  # point, its values, evaluations so far

    def at(u: NDArray[np.float64]) -> tuple:
        # SLSQP asks for f, grad, g and jac at the same point separately: compute them once.
        key = u.tobytes()
        if key != last[0]:
            last[0], last[1] = key, form(u)
            last[2] += 1
        return last[1]

    max_iterations = SLSQP_MAX_ITERATIONS if max_iterations is None else max_iterations
    try:
        if driver == "core":
            x, mode, iterations = _slsqp_core(at, initial, model.omega_max, constrained, max_iterations, tolerance)
            return Solve(x, mode == 0, iterations, last[2], SLSQP_EXIT_MODES.get(mode, f"exit mode {mode}"))
        import scipy.optimize  # here: the default driver needs only the compiled step (~0.7 s of imports per job)

        analytic = driver == "scipy"
        barrier = {"type": "ineq", "fun": lambda u: at(u)[2], **({"jac": lambda u: at(u)[3]} if analytic else {})}
        result = scipy.optimize.minimize(
            lambda u: at(u)[0],
            initial,
            jac=(lambda u: at(u)[1]) if analytic else None,
            method="SLSQP",
            bounds=scipy.optimize.Bounds(-model.omega_max, model.omega_max),
            constraints=[barrier] if constrained else [],
            options={"maxiter": max_iterations, "ftol": tolerance},
        )
    except (ValueError, ArithmeticError) as error:
        return Solve(initial, False, 0, last[2], f"SLSQP raised {error!r}")
    return Solve(np.asarray(result.x, dtype=float), bool(result.success), int(result.nit), last[2], str(result.message))


def _solve_sqp(
    model: CostModel, initial: NDArray[np.float64], max_iterations: int | None, tolerance: float, differences: bool
) -> Solve:
    """The compiled SQP of :mod:`arhc.sim.sqp` from ``initial`` on the problem ``_solve_slsqp`` poses."""
    form, _ = _barrier_constrained_form(model, initial)
    bound = np.full(len(initial), float(model.omega_max))
    max_iterations = SLSQP_MAX_ITERATIONS if max_iterations is None else max_iterations
    x, status, iterations, evaluations = _minimise_constrained_form(
        form.args, np.asarray(initial, dtype=np.float64), -bound, bound, max_iterations, tolerance, differences
    )
    return Solve(x, status == sqp.CONVERGED, iterations, evaluations, sqp.MESSAGES.get(status, f"exit {status}"))


@numba.njit(cache=True)
def _minimise_constrained_form(arguments, initial, lo, hi, max_iterations, tolerance, differences):
    """``sqp.minimise`` of ``costs.constrained_form``'s kernel.  The kernel is named here rather
    than passed in from Python: a numba function as an argument of a compiled call is compiled
    anew in every process (20-30 s here), named inside one it is part of this function's cache."""
    return sqp.minimise(_constrained_form_kernel, arguments, initial, lo, hi, max_iterations, tolerance, differences)


#: SLSQP's exit modes (as scipy words them).
SLSQP_EXIT_MODES = {
    0: "Optimization terminated successfully",
    2: "More equality constraints than independent variables",
    3: "More than 3*n iterations in LSQ subproblem",
    4: "Inequality constraints incompatible",
    5: "Singular matrix E in LSQ subproblem",
    6: "Singular matrix C in LSQ subproblem",
    7: "Rank-deficient equality constraint subproblem HFTI",
    8: "Positive directional derivative for linesearch",
    9: "Iteration limit reached",
}


def _slsqp_core(
    at: Callable[[NDArray[np.float64]], tuple],
    initial: NDArray[np.float64],
    omega_max: float,
    constrained: bool,
    max_iterations: int,
    tolerance: float,
) -> tuple[NDArray[np.float64], int, int]:
    """SLSQP (Kraft 1988) by its compiled step ``scipy.optimize._slsqplib.slsqp``, without
    scipy's generic wrapper, which costs ~8x the arithmetic per evaluation here.

    ``at(u)`` returns ``(f, grad f, g, jac g)`` at ``u`` (inequalities ``g >= 0``), memoised
    on ``u`` (SLSQP asks for the values and the derivatives at a point in separate steps).  The
    loop, its state and workspace sizes are those of scipy 1.17's ``_minimize_slsqp`` with box
    bounds ``|u| <= omega_max`` and no equality constraint, and its steps are given the same
    values at the same points, so the iterates are scipy's bit for bit (tests/test_planner.py;
    scipy is pinned for this private interface).  Returns the last iterate, the exit mode
    (0 converged) and the iterations.
    """
    slsqp = _compiled_slsqp_step()
    n = len(initial)
    lo, hi = np.full(n, -float(omega_max)), np.full(n, float(omega_max))
    x = np.clip(np.asarray(initial, dtype=np.float64).reshape(-1), lo, hi)
    f, gradient, g, jac = at(x.copy())  # a copy: slsqp updates x in place
    m = len(np.atleast_1d(g)) if constrained else 0
    state = {"acc": tolerance, "alpha": 0.0, "f0": 0.0, "gs": 0.0, "h1": 0.0, "h2": 0.0, "h3": 0.0, "h4": 0.0,
             "t": 0.0, "t0": 0.0, "tol": 10.0 * tolerance, "exact": 0, "inconsistent": 0, "reset": 0, "iter": 0,
             "itermax": int(max_iterations), "line": 0, "m": m, "meq": 0, "mode": 0, "n": n}  # fmt: skip
    indices = np.zeros(max(m + 2 * n + 2, 1), dtype=np.int32)
    size = n * (n + 1) // 2 + 3 * m * n + 9 * m + 8 * n * n + 35 * n + 28 + (0 if m else 2 * n * (n + 1))
    buffer = np.zeros(max(size, 1), dtype=np.float64)
    gradient = np.atleast_1d(gradient)
    multipliers = np.zeros(max(1, m + 2 * n + 2), dtype=np.float64)
    jacobian = np.zeros((max(1, m), n), dtype=np.float64, order="F")
    constraints = np.zeros(max(1, m), dtype=np.float64)
    if m:
        jacobian[:m] = jac
        constraints[:m] = g
    while True:
        slsqp(state, f, gradient, jacobian, constraints, x, multipliers, lo, hi, buffer, indices)
        mode = state["mode"]
        if mode == 1:  # f and g at the new x
            f, _, g, _ = at(x.copy())
            if m:
                constraints[:m] = g
        elif mode == -1:  # their derivatives
            _, gradient, _, jac = at(x.copy())
            gradient = np.atleast_1d(gradient)
            if m:
                jacobian[:m] = jac
        else:
            break
    return np.asarray(x, dtype=float), int(state["mode"]), int(state["iter"])


@functools.cache
def _compiled_slsqp_step() -> Callable[..., None]:
    """``scipy.optimize._slsqplib.slsqp``, loaded from its file: importing it by name would run
    ``scipy.optimize``'s ``__init__``, which imports all of scipy.optimize and scipy.linalg (0.7 s
    of a job's 1.5 s start-up on a 2026 EPYC core) for one compiled function that needs only numpy."""
    name = "scipy.optimize._slsqplib"
    folder = f"{importlib.util.find_spec('scipy').submodule_search_locations[0]}/optimize"
    extensions = (importlib.machinery.ExtensionFileLoader, importlib.machinery.EXTENSION_SUFFIXES)
    spec = importlib.machinery.FileFinder(folder, extensions).find_spec(name)
    if spec is None:
        raise ImportError(f"{name} not found in {folder} (scipy is pinned: requirements.lock)")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.slsqp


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


def _solve_scp(
    model: CostModel, initial: NDArray[np.float64], max_iterations: int | None, tolerance: float
) -> Solve:
    """SCP from ``initial``; an evaluation is one linearisation or one cost of a point
    (the few linearisations of the feasibility correction are not counted)."""
    n = model.n_stages
    max_iterations = 30 if max_iterations is None else max_iterations
    smooth = _without_safety(model)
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
