"""Initial guesses of the planner: the random search the paper starts its optimiser from (Sec. V).

Candidates (:func:`candidate_sequences`): a lattice of block-constant manoeuvres
(:func:`turn_rate_lattice`), "swerve then pursue" sequences (:func:`swerve_then_pursue`), the
warm start and random sequences; the optimiser runs from the best ones whose paths differ
(:func:`distinct_starts`).
"""

from __future__ import annotations

import functools

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..costs import CostModel, PlanningProblem
from ..dynamics import arc_step, rollout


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
