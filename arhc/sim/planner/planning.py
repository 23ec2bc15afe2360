"""One re-plan (eq. 5): the initial-guess search, then the chosen backend, the better plan kept.

:func:`plan` runs the random search of :mod:`.guesses`, then one of six backends
(:data:`BACKENDS`, :mod:`arhc.sim.planner`) from the best distinct candidates; a plan that
leaves the optimiser worse than its initial guess, or an optimiser that fails or does not
converge within its budget, is flagged ``fallback``.
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..costs import CostBreakdown, CostModel, PlanningProblem, Weights, evaluate, evaluate_batch, evaluate_lattice
from ..dynamics import rollout
from .compiled_sqp import solve as solve_sqp
from .scp import solve as solve_scp
from .slsqp import solve as solve_slsqp
from .constrained import SLSQP_FTOL, SLSQP_MAX_ITERATIONS
from .guesses import candidate_sequences, distinct_starts, lattice_layout
from .scp import SCP_TOLERANCE

BACKENDS = ("sqp", "sqp-fd", "slsqp", "slsqp-scipy", "slsqp-fd", "scp")
#: How each SLSQP backend drives the optimiser (:func:`.slsqp.solve`).
SLSQP_DRIVERS = {"slsqp": "core", "slsqp-scipy": "scipy", "slsqp-fd": "scipy-fd"}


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
            solve = solve_slsqp(model, initial, max_iterations, tolerance or SLSQP_FTOL, SLSQP_DRIVERS[backend])
        elif backend in ("sqp", "sqp-fd"):
            solve = solve_sqp(model, initial, max_iterations, tolerance or SLSQP_FTOL, backend == "sqp-fd")
        else:
            solve = solve_scp(model, initial, max_iterations, tolerance or SCP_TOLERANCE)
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
