"""The ARHC objective (paper eqs. 6-11, 32-33, 37-39) and its analytic gradient.

The decision variables are the turn rates ``u2`` of the ``N`` planner stages (speed fixed,
docs/readings.md#speed-and-turn-rate-control).  Positions ``p_1..p_N`` follow eq. 2 from the current estimated pose
(certainty equivalence).  With ``w_*`` the weights of eq. 37 (``w_u, w_nav, w_info`` scaled
by ``Ts/T_h``; ``w_goal, w_safe`` not):

* ``J_u    = sum_n w_u u_n^2``                                                 (eq. 7)
* ``J_nav  = sum_{n=1..N} w_nav ||p_n - g||^2 + w_goal ||p_N - g||^2``            (eq. 8)
* ``J_info = (w_info / M) sum_{n=1..N} sum_j 1 / eta_{A,j,n}``                 (eq. 9), with
  ``eta_{A,j,n} = trace(P_rel,j^-1) + sum_{s<=n} mask_{s,j} / (r_{s,j}^2 sigma^2)``, the trace of
  the predicted Fisher information of eq. 32 (the trace of each bearing term is
  ``(sin^2 + cos^2) / (r^2 sigma^2)``), summed per obstacle as in eq. 33.  ``mask`` is 1 when the
  obstacle is within sensor range and field of view of the pose of stage ``s``.
* ``J_safe = w_safe sum_n sum_j b(d_{n,j}^T A_j d_{n,j}, r_barrier^2)``, ``d = p_n - p_o,j``,
  with the linear barrier ``b(x, r) = r - x`` for ``x <= r`` and 0 otherwise (eq. 11, m = 1).

Reading of eq. 10: the barrier argument is the *squared* M-norm, so it is compared with
``r_barrier^2`` (a fixed-radius obstacle, ``A = I`` and ``r_barrier = r_safe = 4 m``, is active
for ``||d|| <= 4 m``; a Mahalanobis one, ``A = M_i^-1`` of eq. 39 and ``r_barrier = 1``, inside
the expanded 3-sigma ellipse).  Sums run over the predicted stages ``n = 1..N``: the current
position ``p_0`` is not a function of the plan.

Gradients are exact for the smooth pieces.  The field-of-view/range mask and the barrier's
active set are held fixed when differentiating: ``J`` is piecewise smooth, with jumps in
``J_info`` where an obstacle crosses the FOV edge or the range limit and kinks in ``J_safe``
on the barrier boundary.

Both evaluators run one compiled (numba) kernel for the terms: :func:`evaluate_batch` for
many candidate sequences at once (no gradient; the random search) and :func:`evaluate` for one
sequence with its gradient (the optimisers), each a few microseconds per sequence for 10
stages x 50 obstacles, against ~100 us for the same in numpy.  :func:`evaluate_lattice` gives
:func:`evaluate_batch`'s values for the random search's lattice of manoeuvres, sharing the
partial sums of common prefixes.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

#: Distance added to every reachability test when pruning obstacles [m] (guards round-off).
PRUNE_MARGIN_M = 1.0


@dataclass(frozen=True)
class Weights:
    """Unscaled objective weights (paper Table 1 defaults; eq. 37 names ``W_u,0`` etc.)."""

    w_u0: float = 0.5
    w_nav0: float = 0.0037
    w_goal: float = 0.0037
    w_safe: float = 1e10
    w_info0: float = 0.0

    def __post_init__(self) -> None:
        for name in ("w_u0", "w_nav0", "w_goal", "w_safe", "w_info0"):
            value = getattr(self, name)
            if not np.isfinite(value) or value < 0.0:
                raise ValueError(f"weights.{name} must be finite and >= 0, got {value}")


@dataclass(frozen=True)
class ScaledWeights:
    """Weights as used inside the planner objective after eq. 37."""

    w_u: float
    w_nav: float
    w_goal: float
    w_safe: float
    w_info: float


def scaled(weights: Weights, ts: float, horizon_s: float) -> ScaledWeights:
    """Scale control, navigation and information weights by ``Ts / T_h`` (eq. 37).

    The goal and safety weights are not scaled (paper Sec. V intro).
    """
    if ts <= 0.0:
        raise ValueError(f"ts must be > 0, got {ts}")
    if horizon_s <= 0.0:
        raise ValueError(f"horizon_s must be > 0, got {horizon_s}")
    factor = ts / horizon_s
    return ScaledWeights(
        w_u=factor * weights.w_u0,
        w_nav=factor * weights.w_nav0,
        w_goal=weights.w_goal,
        w_safe=weights.w_safe,
        w_info=factor * weights.w_info0,
    )


def mahalanobis_shapes(p_rel: ArrayLike, n_sigma: float = 3.0, r_safe: float = 4.0) -> NDArray[np.float64]:
    """Barrier shapes ``M_i^-1`` of the expanded confidence ellipses (eqs. 38-39).

    ``P_rel,i = U diag(lambda) U^T`` (for a symmetric PSD matrix the SVD of eq. 38 is its
    eigendecomposition); ``M_i = U diag(n_sigma^2 lambda_k + r_safe^2) U^T`` (eq. 39).  With
    ``r_barrier = 1`` the barrier region ``d^T M_i^-1 d <= 1`` is the ellipse with semi-axes
    ``sqrt(n_sigma^2 lambda_k + r_safe^2)`` along the eigenvectors of ``P_rel,i``.

    Parameters
    ----------
    p_rel : (M, 2, 2) relative position covariances.
    n_sigma : confidence multiplier (3 in the paper).
    r_safe : safety distance added to each semi-axis in quadrature [m].

    Returns
    -------
    (M, 2, 2) matrices ``M_i^-1``.
    """
    p_rel = np.ascontiguousarray(p_rel, dtype=float)
    if p_rel.ndim != 3 or p_rel.shape[1:] != (2, 2):
        raise ValueError(f"p_rel must have shape (M, 2, 2), got {p_rel.shape}")
    if n_sigma <= 0.0 or r_safe < 0.0:
        raise ValueError(f"n_sigma must be > 0 and r_safe >= 0, got n_sigma={n_sigma}, r_safe={r_safe}")
    shapes, status = _mahalanobis_kernel(p_rel, float(n_sigma), float(r_safe))
    if status == 1:
        raise ValueError("p_rel must be positive semi-definite")
    if status == 2:
        raise ValueError("r_safe = 0 with a singular p_rel gives a degenerate ellipse")
    return shapes


@numba.njit(cache=True)
def _symmetric_eigenvalues(a, b, d):
    """Eigenvalues ``(smallest, largest)`` of the symmetric ``[[a, b], [b, d]]`` in closed form."""
    half_trace, half_gap = 0.5 * (a + d), 0.5 * (a - d)
    radius = np.sqrt(half_gap * half_gap + b * b)
    return half_trace - radius, half_trace + radius


@numba.njit(cache=True)
def _smallest_eigenvalues(shapes):
    """Smallest eigenvalue of each symmetric 2x2 of ``shapes (M, 2, 2)``."""
    out = np.empty(shapes.shape[0])
    for i in range(shapes.shape[0]):
        out[i] = _symmetric_eigenvalues(shapes[i, 0, 0], shapes[i, 0, 1], shapes[i, 1, 1])[0]
    return out


@numba.njit(cache=True)
def _mahalanobis_kernel(p_rel, n_sigma, r_safe):
    """``M_i^-1`` of eq. 39 in closed form: with the eigenvalues clipped at 0,
    ``M_i = n_sigma^2 U diag(max(lambda, 0)) U^T + r_safe^2 I``, the 2x2 adjugate over the
    determinant.  Status 1: not positive semi-definite (beyond rounding), 2: degenerate."""
    m = p_rel.shape[0]
    out = np.empty((m, 2, 2))
    largest = 0.0
    eigenvalues = np.empty((m, 2))
    for i in range(m):
        a, b, d = p_rel[i, 0, 0], 0.5 * (p_rel[i, 0, 1] + p_rel[i, 1, 0]), p_rel[i, 1, 1]
        eigenvalues[i, 0], eigenvalues[i, 1] = _symmetric_eigenvalues(a, b, d)
        largest = max(largest, abs(eigenvalues[i, 0]), abs(eigenvalues[i, 1]))
    for i in range(m):
        if eigenvalues[i, 0] < -1e-12 * max(1.0, largest):
            return out, 1
        a, b, d = p_rel[i, 0, 0], 0.5 * (p_rel[i, 0, 1] + p_rel[i, 1, 0]), p_rel[i, 1, 1]
        low, high = eigenvalues[i, 0], eigenvalues[i, 1]
        if high <= 0.0:  # both eigenvalues clip to 0
            a = b = d = 0.0
        elif low < 0.0:  # clip a rounding-negative eigenvalue: P - low v v^T = P - low (P - high I) / (low - high)
            scale = low / (low - high)
            a, b, d = a - scale * (a - high), b - scale * b, d - scale * (d - high)
        m11 = n_sigma * n_sigma * a + r_safe * r_safe
        m12 = n_sigma * n_sigma * b
        m22 = n_sigma * n_sigma * d + r_safe * r_safe
        det = m11 * m22 - m12 * m12
        if not det > 0.0:
            return out, 2
        out[i, 0, 0], out[i, 0, 1], out[i, 1, 0], out[i, 1, 1] = m22 / det, -m12 / det, -m12 / det, m11 / det
    return out, 0


def _as_array(value: ArrayLike, name: str, shape: tuple[int | None, ...]) -> NDArray[np.float64]:
    array = np.asarray(value, dtype=float)
    if array.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, array.shape)):
        raise ValueError(f"{name} must have shape {tuple('M' if s is None else s for s in shape)}, got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite")
    return array


@dataclass(frozen=True)
class PlanningProblem:
    """One re-plan: the estimated world as the planner sees it (certainty equivalence).

    Parameters
    ----------
    pose : (3,) estimated pose ``[x, y, psi]`` at the start of the plan.
    goal : (2,) goal position, or ``None`` (exploration: no navigation cost).
    speed : fixed speed ``u1`` [m/s].
    ts : planner sample time ``Ts`` [s].
    n_stages : number of stages ``N``; the planning horizon is ``T_h = N * Ts``.
    weights : unscaled weights; eq. 37 is applied inside with ``T_h``.
    obstacles : (M, 2) estimated obstacle positions.
    shapes : (M, 2, 2) symmetric positive-definite ``A_i`` of the barrier argument
        ``d^T A_i d``: identity for fixed-radius obstacles (the default), ``M_i^-1`` from
        :func:`mahalanobis_shapes` for Mahalanobis ones.
    r_barrier : barrier level (``r_safe = 4`` m for fixed radius, 1 for Mahalanobis).
    info_prior : (M,) ``trace(P_rel,i^-1)``; required when ``weights.w_info0 > 0``.
    sigma : bearing noise standard deviation [rad].
    max_range : camera range [m].
    half_fov : half field of view [rad], ``None`` for 360 degrees.
    omega_max : turn-rate bound [rad/s].
    goal_radius : radius of the terminal set around the goal [m] (Sec. II: the goal is a
        terminal set, not a point).  Navigation terms stop at the first stage inside it, as
        the leg ends there; 0 disables it.  Without it a 10 m turn radius vehicle that misses
        a 4 m goal region can orbit it forever (every way in first leads away).
    """

    pose: NDArray[np.float64]
    goal: NDArray[np.float64] | None
    speed: float = 10.0
    ts: float = 0.5
    n_stages: int = 10
    weights: Weights = field(default_factory=Weights)
    obstacles: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 2)))
    shapes: NDArray[np.float64] | None = None
    r_barrier: float = 4.0
    info_prior: NDArray[np.float64] | None = None
    sigma: float = 0.01
    max_range: float = 50.0
    half_fov: float | None = np.deg2rad(50.0)
    omega_max: float = 1.0
    goal_radius: float = 0.0

    def __post_init__(self) -> None:
        def put(name: str, value: object) -> None:
            object.__setattr__(self, name, value)

        put("pose", _as_array(self.pose, "pose", (3,)))
        if self.goal is not None:
            put("goal", _as_array(self.goal, "goal", (2,)))
        for name in ("speed", "ts", "r_barrier", "sigma", "max_range", "omega_max"):
            value = float(getattr(self, name))
            if not np.isfinite(value) or value <= 0.0:
                raise ValueError(f"{name} must be finite and > 0, got {getattr(self, name)}")
            put(name, value)
        if not float(self.goal_radius) >= 0.0:
            raise ValueError(f"goal_radius must be >= 0, got {self.goal_radius}")
        put("goal_radius", float(self.goal_radius))
        if int(self.n_stages) != self.n_stages or self.n_stages < 1:
            raise ValueError(f"n_stages must be an integer >= 1, got {self.n_stages}")
        put("n_stages", int(self.n_stages))
        if not isinstance(self.weights, Weights):
            raise ValueError(f"weights must be a Weights instance, got {type(self.weights).__name__}")
        obstacles = np.asarray(self.obstacles, dtype=float)
        obstacles = _as_array(obstacles.reshape(0, 2) if obstacles.size == 0 else obstacles, "obstacles", (None, 2))
        put("obstacles", obstacles)
        n_obs = len(obstacles)
        if self.shapes is None:
            shapes = np.broadcast_to(np.eye(2), (n_obs, 2, 2)).copy()
        else:
            shapes = _as_array(self.shapes, "shapes", (n_obs, 2, 2))
            # np.allclose(A, A^T) and "smallest eigenvalue > 0" written out for 2 x 2 (5x faster per re-plan)
            upper, lower = shapes[:, 0, 1], shapes[:, 1, 0]
            if not np.all(np.abs(upper - lower) <= 1e-12 + 1e-9 * np.minimum(np.abs(upper), np.abs(lower))):
                raise ValueError("shapes must be symmetric")
            if np.any(shapes[:, 0, 0] <= 0.0) or np.any(shapes[:, 0, 0] * shapes[:, 1, 1] - upper * lower <= 0.0):
                raise ValueError("shapes must be positive definite")
        put("shapes", shapes)
        if self.info_prior is None:
            if self.weights.w_info0 > 0.0:
                raise ValueError("info_prior is required when weights.w_info0 > 0")
        else:
            prior = _as_array(self.info_prior, "info_prior", (n_obs,))
            if np.any(prior <= 0.0):
                raise ValueError("info_prior must be > 0 (trace of an information matrix)")
            put("info_prior", prior)
        if self.half_fov is not None:
            if not 0.0 < self.half_fov <= np.pi:
                raise ValueError(f"half_fov must be in (0, pi] or None, got {self.half_fov}")
            put("half_fov", float(self.half_fov))

    @property
    def horizon_s(self) -> float:
        """Planning horizon ``T_h = N * Ts`` [s]."""
        return self.n_stages * self.ts


@dataclass(frozen=True)
class CostBreakdown:
    """The four terms of eq. 6 at one plan."""

    control: float
    navigation: float
    information: float
    safety: float

    @property
    def total(self) -> float:
        """``J = J_u + J_nav + J_info + J_safe`` (eq. 6)."""
        return self.control + self.navigation + self.information + self.safety


@dataclass(frozen=True)
class CostModel:
    """A :class:`PlanningProblem` reduced to the arrays the evaluators need.

    Obstacles the horizon cannot reach are dropped without changing ``J``: a path of
    ``N`` stages stays within ``speed * T_h`` of the start, so an obstacle farther than that
    plus its barrier extent never activates the barrier, and one farther than that plus the
    camera range contributes the constant ``N / info_prior_j`` to the information sum
    (kept in ``info_constant``; the ``1/M`` normalisation keeps the full count).
    """

    pose: NDArray[np.float64]
    goal: NDArray[np.float64]
    has_goal: bool
    goal_radius_sq: float
    speed: float
    ts: float
    n_stages: int
    omega_max: float
    weights: ScaledWeights
    safe_positions: NDArray[np.float64]
    safe_shapes: NDArray[np.float64]
    safe_extent: NDArray[np.float64]
    r_barrier_sq: float
    info_positions: NDArray[np.float64]
    info_prior: NDArray[np.float64]
    info_scale: float
    info_constant: float
    sigma_sq: float
    max_range: float
    half_fov: float

    @classmethod
    def from_problem(cls, problem: PlanningProblem, prune: bool = True) -> CostModel:
        """Build the model; ``prune`` drops the obstacles the horizon cannot reach."""
        weights = scaled(problem.weights, problem.ts, problem.horizon_s)
        reach = problem.speed * problem.horizon_s + PRUNE_MARGIN_M
        obstacles = problem.obstacles
        distance = np.linalg.norm(obstacles - problem.pose[:2], axis=1)
        # Farthest point of {d : d^T A d <= r^2} from its centre: r / sqrt(lambda_min(A)).
        min_eig = _smallest_eigenvalues(problem.shapes) if len(obstacles) else np.zeros(0)
        extent = np.sqrt(problem.r_barrier**2 / min_eig) if len(obstacles) else np.zeros(0)
        keep_safe = distance <= reach + extent if prune else np.ones(len(obstacles), bool)
        if weights.w_safe == 0.0:
            keep_safe[:] = False

        info_scale, info_constant = 0.0, 0.0
        keep_info = np.zeros(len(obstacles), bool)
        if weights.w_info > 0.0 and len(obstacles):
            info_scale = weights.w_info / len(obstacles)
            keep_info = distance <= reach + problem.max_range if prune else np.ones(len(obstacles), bool)
            info_constant = info_scale * problem.n_stages * float(np.sum(1.0 / problem.info_prior[~keep_info]))
        info_prior = problem.info_prior[keep_info] if problem.info_prior is not None else np.zeros(0)
        return cls(
            pose=problem.pose,
            goal=problem.goal if problem.goal is not None else np.zeros(2),
            has_goal=problem.goal is not None,
            goal_radius_sq=problem.goal_radius**2,
            speed=problem.speed,
            ts=problem.ts,
            n_stages=problem.n_stages,
            omega_max=problem.omega_max,
            weights=weights,
            safe_positions=np.ascontiguousarray(obstacles[keep_safe]),
            safe_shapes=np.ascontiguousarray(problem.shapes[keep_safe]),
            safe_extent=extent[keep_safe],
            r_barrier_sq=problem.r_barrier**2,
            info_positions=np.ascontiguousarray(obstacles[keep_info]),
            info_prior=np.ascontiguousarray(info_prior),
            info_scale=info_scale,
            info_constant=info_constant,
            sigma_sq=problem.sigma**2,
            max_range=problem.max_range,
            half_fov=np.pi if problem.half_fov is None else problem.half_fov,
        )

    def reachable_pairs(self) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """``(stage, obstacle)`` index pairs whose barrier can be active at that stage.

        Stage ``n`` (0-based, position ``p_{n+1}``) lies within ``speed * Ts * (n + 1)`` of the
        start, so pairs farther than that plus the barrier extent are always inactive.
        """
        distance = np.linalg.norm(self.safe_positions - self.pose[:2], axis=1)
        travelled = self.speed * self.ts * np.arange(1, self.n_stages + 1)
        reachable = distance[None, :] <= travelled[:, None] + self.safe_extent[None, :] + PRUNE_MARGIN_M
        stage, obstacle = np.nonzero(reachable)
        return stage.astype(np.int64), obstacle.astype(np.int64)


@numba.njit(cache=True)
def _sinc_with_derivative(x: float) -> tuple[float, float]:
    """``sinc(x)`` (eq. 3, ``sinc(0) = 1``) and its derivative; Taylor series near 0."""
    if abs(x) < 1e-4:
        x_sq = x * x
        return 1.0 - x_sq / 6.0, -x / 3.0 + x * x_sq / 30.0
    s, c = np.sin(x), np.cos(x)
    return s / x, (x * c - s) / (x * x)


@numba.njit(cache=True)
def _rollout_with_jacobian(pose, u, speed, ts):
    """Positions ``(N, 2)``, headings ``(N,)`` and ``dp_n/du_i`` ``(N, 2, N)`` along eq. 2.

    With the chord ``c_k = speed Ts sinc(Ts u_k / 2)`` along ``a_k = psi_{k-1} + Ts u_k / 2``,
    ``dp_n/du_i = c_k' dir_i + c_i Ts/2 perp_i + Ts sum_{i<k<=n} c_k perp_k`` for ``i <= n``.
    """
    n = u.shape[0]
    positions = np.empty((n, 2))
    headings = np.empty(n)
    jacobian = np.zeros((n, 2, n))
    chord = np.empty(n)
    cos_a = np.empty(n)
    sin_a = np.empty(n)
    own = np.empty((n, 2))
    x, y, psi = pose[0], pose[1], pose[2]
    for k in range(n):
        phi = 0.5 * u[k] * ts
        s, ds = _sinc_with_derivative(phi)
        chord[k] = speed * ts * s
        d_chord = speed * ts * 0.5 * ts * ds
        a = psi + phi
        cos_a[k], sin_a[k] = np.cos(a), np.sin(a)
        x += chord[k] * cos_a[k]
        y += chord[k] * sin_a[k]
        psi += 2.0 * phi
        positions[k, 0], positions[k, 1], headings[k] = x, y, psi
        own[k, 0] = d_chord * cos_a[k] - chord[k] * 0.5 * ts * sin_a[k]
        own[k, 1] = d_chord * sin_a[k] + chord[k] * 0.5 * ts * cos_a[k]
    for i in range(n):
        acc_x, acc_y = own[i, 0], own[i, 1]
        jacobian[i, 0, i], jacobian[i, 1, i] = acc_x, acc_y
        for k in range(i + 1, n):
            acc_x -= ts * chord[k] * sin_a[k]
            acc_y += ts * chord[k] * cos_a[k]
            jacobian[k, 0, i], jacobian[k, 1, i] = acc_x, acc_y
    return positions, headings, jacobian


@numba.njit(cache=True)
def step_pose(x, y, psi, u_k, speed, ts):
    """One stage of eq. 2 on scalars (the operations of :func:`_rollout_with_jacobian`), for the
    compiled kernels of both planners (this module's and :mod:`arhc.sim.standoff_tracking`'s)."""
    phi = 0.5 * u_k * ts
    chord = speed * ts * _sinc_with_derivative(phi)[0]
    return x + chord * np.cos(psi + phi), y + chord * np.sin(psi + phi), psi + 2.0 * phi


@numba.njit(cache=True)
def _terms(
    u, positions, headings, goal, has_goal, goal_radius_sq, w_u, w_nav, w_goal, w_safe,
    safe_positions, safe_shapes, r_barrier_sq,
    info_positions, info_prior, info_scale, info_constant, sigma_sq, max_range, half_fov,
    parts, grad_p,
):  # fmt: skip
    """Terms of J into ``parts (4,)`` and ``dJ/dp_n`` into ``grad_p (N, 2)`` (masks, active sets
    fixed), obstacle by obstacle (the random search's kernels sum the same terms stage by stage)."""
    n = u.shape[0]
    parts[:] = 0.0
    grad_p[:, :] = 0.0
    for k in range(n):
        parts[0] += w_u * u[k] * u[k]
    if has_goal:
        for k in range(n):
            w = w_nav + (w_goal if k == n - 1 else 0.0)
            ex, ey = positions[k, 0] - goal[0], positions[k, 1] - goal[1]
            parts[1] += w * (ex * ex + ey * ey)
            grad_p[k, 0] += 2.0 * w * ex
            grad_p[k, 1] += 2.0 * w * ey
            if ex * ex + ey * ey <= goal_radius_sq:
                break  # terminal set reached: the leg ends here, later stages cost nothing
    for j in range(safe_positions.shape[0]):
        a11, a12, a22 = safe_shapes[j, 0, 0], safe_shapes[j, 0, 1], safe_shapes[j, 1, 1]
        for k in range(n):
            dx, dy = positions[k, 0] - safe_positions[j, 0], positions[k, 1] - safe_positions[j, 1]
            x = a11 * dx * dx + 2.0 * a12 * dx * dy + a22 * dy * dy
            if x <= r_barrier_sq:
                parts[3] += w_safe * (r_barrier_sq - x)
                grad_p[k, 0] -= 2.0 * w_safe * (a11 * dx + a12 * dy)
                grad_p[k, 1] -= 2.0 * w_safe * (a12 * dx + a22 * dy)
    parts[2] = info_constant
    max_range_sq = max_range * max_range
    cos_half_fov = np.cos(half_fov)
    cos_heading, sin_heading = np.cos(headings), np.sin(headings)
    gain = np.zeros(n)
    inv_eta_sq = np.empty(n)
    for j in range(info_positions.shape[0]):
        eta = info_prior[j]
        for k in range(n):
            dx, dy = info_positions[j, 0] - positions[k, 0], info_positions[j, 1] - positions[k, 1]
            r_sq = dx * dx + dy * dy
            gain[k] = 0.0
            # In view: 0 < r <= range and off-boresight angle <= half_fov, tested through its
            # cosine (no atan2); a target at zero range has no bearing.  A compiled copy of
            # information._view_mask, for speed (tests/test_costs.py checks they agree).
            if 0.0 < r_sq <= max_range_sq:
                if half_fov >= np.pi or dx * cos_heading[k] + dy * sin_heading[k] >= np.sqrt(r_sq) * cos_half_fov:
                    gain[k] = 1.0 / (r_sq * sigma_sq)
            eta += gain[k]
            parts[2] += info_scale / eta
            inv_eta_sq[k] = 1.0 / (eta * eta)
        # dJ/dgain_s = -info_scale * sum_{n>=s} 1/eta_n^2; dgain/dp = 2 gain (o - p) / r^2.
        tail = 0.0
        for k in range(n - 1, -1, -1):
            tail += inv_eta_sq[k]
            if gain[k] > 0.0:
                dx, dy = info_positions[j, 0] - positions[k, 0], info_positions[j, 1] - positions[k, 1]
                r_sq = dx * dx + dy * dy
                factor = -info_scale * tail * 2.0 * gain[k] / r_sq
                grad_p[k, 0] += factor * dx
                grad_p[k, 1] += factor * dy


@numba.njit(cache=True)
def _stage_terms(
    k, n, u_k, x, y, heading, reached, goal, has_goal, goal_radius_sq, w_u, w_nav, w_goal, w_safe,
    safe_positions, safe_shapes, r_barrier_sq, info_positions, info_scale, sigma_sq, max_range, half_fov,
    eta, parts,
):  # fmt: skip
    """Add stage ``k``'s terms of J (position ``x, y``, heading after the stage) to ``parts (4,)``
    and its bearings to ``eta``; return whether the terminal set is reached.  The terms of
    :func:`_terms`, summed stage by stage (obstacles inner), so that sequences with a common
    prefix share its partial sums (:func:`_lattice_kernel`)."""
    parts[0] += w_u * u_k * u_k
    if has_goal and not reached:
        w = w_nav + (w_goal if k == n - 1 else 0.0)
        ex, ey = x - goal[0], y - goal[1]
        parts[1] += w * (ex * ex + ey * ey)
        reached = ex * ex + ey * ey <= goal_radius_sq  # the leg ends here: later stages cost nothing
    for j in range(safe_positions.shape[0]):
        a11, a12, a22 = safe_shapes[j, 0, 0], safe_shapes[j, 0, 1], safe_shapes[j, 1, 1]
        dx, dy = x - safe_positions[j, 0], y - safe_positions[j, 1]
        value = a11 * dx * dx + 2.0 * a12 * dx * dy + a22 * dy * dy
        if value <= r_barrier_sq:
            parts[3] += w_safe * (r_barrier_sq - value)
    if info_positions.shape[0]:
        cos_heading, sin_heading, cos_half_fov = np.cos(heading), np.sin(heading), np.cos(half_fov)
        for j in range(info_positions.shape[0]):
            dx, dy = info_positions[j, 0] - x, info_positions[j, 1] - y
            r_sq = dx * dx + dy * dy
            if 0.0 < r_sq <= max_range * max_range:  # in view: as in _terms
                if half_fov >= np.pi or dx * cos_heading + dy * sin_heading >= np.sqrt(r_sq) * cos_half_fov:
                    eta[j] += 1.0 / (r_sq * sigma_sq)
            parts[2] += info_scale / eta[j]
    return reached


@numba.njit(cache=True)
def _batch_kernel(
    pose, turn_rates, speed, ts, goal, has_goal, goal_radius_sq, w_u, w_nav, w_goal, w_safe,
    safe_positions, safe_shapes, r_barrier_sq,
    info_positions, info_prior, info_scale, info_constant, sigma_sq, max_range, half_fov,
):  # fmt: skip
    """Terms ``(B, 4)`` of J for each row of ``turn_rates (B, N)``, stage by stage."""
    n_batch, n = turn_rates.shape
    out = np.zeros((n_batch, 4))
    eta = np.empty(info_positions.shape[0])
    for b in range(n_batch):
        x, y, psi, reached = pose[0], pose[1], pose[2], False
        eta[:] = info_prior
        out[b, 2] = info_constant
        for k in range(n):
            x, y, psi = step_pose(x, y, psi, turn_rates[b, k], speed, ts)
            reached = _stage_terms(
                k, n, turn_rates[b, k], x, y, psi, reached, goal, has_goal, goal_radius_sq, w_u, w_nav, w_goal, w_safe,
                safe_positions, safe_shapes, r_barrier_sq, info_positions, info_scale, sigma_sq, max_range, half_fov,
                eta, out[b],
            )  # fmt: skip
    return out


@numba.njit(cache=True)
def _lattice_kernel(
    pose, levels, block_lengths, speed, ts, goal, has_goal, goal_radius_sq, w_u, w_nav, w_goal, w_safe,
    safe_positions, safe_shapes, r_barrier_sq,
    info_positions, info_prior, info_scale, info_constant, sigma_sq, max_range, half_fov,
):  # fmt: skip
    """:func:`_batch_kernel` of every sequence holding one of ``levels`` over each block of
    ``block_lengths`` stages, in lexicographic order (the first block varies slowest), bit for bit.

    Depth first: sequences that share their first ``d`` blocks share the state after them
    (pose, partial sums, ``eta``), so the lattice costs ``sum_d L^d`` block evaluations
    instead of ``D L^D`` (780 against 2,500 for 5 levels and 4 blocks).
    """
    n_levels, depth = levels.shape[0], block_lengths.shape[0]
    first_stage = np.zeros(depth + 1, np.int64)  # of each block; the last entry is N
    for d in range(depth):
        first_stage[d + 1] = first_stage[d] + block_lengths[d]
    n = first_stage[depth]
    n_info = info_positions.shape[0]
    # state[d]: after the first d blocks (x, y, psi, reached, then the 4 partial sums), and eta
    state = np.zeros((depth + 1, 8))
    etas = np.empty((depth + 1, n_info))
    state[0, 0], state[0, 1], state[0, 2], state[0, 6] = pose[0], pose[1], pose[2], info_constant
    etas[0] = info_prior
    digits = np.zeros(depth, np.int64)
    out = np.empty((n_levels**depth, 4))
    parts = np.empty(4)
    changed = 0
    for row in range(out.shape[0]):
        for d in range(changed, depth):
            x, y, psi, reached = state[d, 0], state[d, 1], state[d, 2], state[d, 3] > 0.0
            parts[:] = state[d, 4:]
            etas[d + 1] = etas[d]
            u_k = levels[digits[d]]
            for k in range(first_stage[d], first_stage[d + 1]):
                x, y, psi = step_pose(x, y, psi, u_k, speed, ts)
                reached = _stage_terms(
                    k, n, u_k, x, y, psi, reached, goal, has_goal, goal_radius_sq, w_u, w_nav, w_goal, w_safe,
                    safe_positions, safe_shapes, r_barrier_sq, info_positions, info_scale, sigma_sq, max_range, half_fov,
                    etas[d + 1], parts,
                )  # fmt: skip
            state[d + 1, 0], state[d + 1, 1], state[d + 1, 2] = x, y, psi
            state[d + 1, 3] = 1.0 if reached else 0.0
            state[d + 1, 4:] = parts
        out[row] = state[depth, 4:]
        changed = depth - 1  # odometer: the last block's level moves, carrying into earlier ones
        while changed >= 0 and digits[changed] == n_levels - 1:
            digits[changed] = 0
            changed -= 1
        if changed < 0:
            break
        digits[changed] += 1
    return out


@numba.njit(cache=True)
def _chain_rule(u, w_u, grad_p, jacobian):
    """``dJ/du = 2 w_u u + sum_n (dJ/dp_n) dp_n/du``."""
    n = u.shape[0]
    grad = 2.0 * w_u * u
    for k in range(n):
        for i in range(k + 1):
            grad[i] += grad_p[k, 0] * jacobian[k, 0, i] + grad_p[k, 1] * jacobian[k, 1, i]
    return grad


@numba.njit(cache=True)
def _constraint_kernel(positions, jacobian, stage, obstacle, safe_positions, safe_shapes, r_barrier_sq):
    """``g = d^T A d / r_barrier^2 - 1 >= 0`` for each pair and its Jacobian ``(K, N)``."""
    n_pairs = stage.shape[0]
    n = jacobian.shape[2]
    values = np.empty(n_pairs)
    jac = np.zeros((n_pairs, n))
    for m in range(n_pairs):
        k, j = stage[m], obstacle[m]
        a11, a12, a22 = safe_shapes[j, 0, 0], safe_shapes[j, 0, 1], safe_shapes[j, 1, 1]
        dx, dy = positions[k, 0] - safe_positions[j, 0], positions[k, 1] - safe_positions[j, 1]
        values[m] = (a11 * dx * dx + 2.0 * a12 * dx * dy + a22 * dy * dy) / r_barrier_sq - 1.0
        gx = 2.0 * (a11 * dx + a12 * dy) / r_barrier_sq
        gy = 2.0 * (a12 * dx + a22 * dy) / r_barrier_sq
        for i in range(k + 1):
            jac[m, i] = gx * jacobian[k, 0, i] + gy * jacobian[k, 1, i]
    return values, jac


@numba.njit(cache=True)
def constrained_form_kernel(
    pose, speed, ts, goal, has_goal, goal_radius_sq, w_u, w_nav, w_goal, w_safe,
    safe_positions, safe_shapes, r_barrier_sq,
    info_positions, info_prior, info_scale, info_constant, sigma_sq, max_range, half_fov,
    stage, obstacle, barrier_positions, barrier_shapes, barrier_r_sq, scale, margin, u,
):  # fmt: skip
    """One point of :func:`constrained_form`: the kernels of ``linearise``, ``evaluate`` and
    ``safety_constraints`` in one call, with the same floating-point operations in the same order.
    ``u`` comes last so that the problem's arguments can be bound by ``functools.partial``."""
    n = u.shape[0]
    positions, headings, jacobian = _rollout_with_jacobian(pose, u, speed, ts)
    parts, grad_p = np.empty(4), np.empty((n, 2))
    _terms(
        u, positions, headings, goal, has_goal, goal_radius_sq, w_u, w_nav, w_goal, w_safe,
        safe_positions, safe_shapes, r_barrier_sq,
        info_positions, info_prior, info_scale, info_constant, sigma_sq, max_range, half_fov,
        parts, grad_p,
    )  # fmt: skip
    grad = _chain_rule(u, w_u, grad_p, jacobian)
    cost = (((parts[0] + parts[1]) + parts[2]) + parts[3]) * scale  # CostBreakdown.total, then the scale
    for i in range(n):
        grad[i] = grad[i] * scale
    values, jac = _constraint_kernel(positions, jacobian, stage, obstacle, barrier_positions, barrier_shapes, barrier_r_sq)
    for m in range(values.shape[0]):
        values[m] = values[m] - margin
    return cost, grad, values, jac


def constrained_form(
    smooth: CostModel, model: CostModel, stage: NDArray[np.int64], obstacle: NDArray[np.int64], scale: float, margin: float
) -> Callable[[NDArray[np.float64]], tuple[float, NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]]:
    """Evaluator of the barrier-constrained problem at one sequence ``u`` (float64, ``(N,)``).

    Returns ``scale * J`` of ``smooth`` (the model without the barrier), its gradient, the
    constraints ``safety_constraints(model, ...) - margin`` for the ``(stage, obstacle)`` pairs
    and their Jacobian, bit for bit what ``evaluate(smooth, u)`` times ``scale`` and
    ``safety_constraints(model, linearise(model, u), stage, obstacle)`` give, in one compiled
    call (the optimiser asks for all four at every point it visits).
    """
    if smooth.n_stages != model.n_stages or np.any(smooth.pose != model.pose):
        raise ValueError("smooth and model must describe the same re-plan")
    arguments = (
        smooth.pose, smooth.speed, smooth.ts, *_model_arguments(smooth),
        stage, obstacle, model.safe_positions, model.safe_shapes, model.r_barrier_sq, float(scale), float(margin),
    )  # fmt: skip

    return functools.partial(constrained_form_kernel, *arguments)  # no Python frame per call


@dataclass(frozen=True)
class Linearisation:
    """Predicted positions and their sensitivities at one turn-rate sequence.

    Attributes
    ----------
    positions : (N, 2) ``p_1..p_N``.
    headings : (N,) ``psi_1..psi_N``.
    jacobian : (N, 2, N) ``dp_n / du_i`` (lower triangular in ``n, i``).
    """

    positions: NDArray[np.float64]
    headings: NDArray[np.float64]
    jacobian: NDArray[np.float64]


def _model_arguments(model: CostModel) -> tuple:
    w = model.weights
    return (
        model.goal, model.has_goal, model.goal_radius_sq, w.w_u, w.w_nav, w.w_goal, w.w_safe,
        model.safe_positions, model.safe_shapes, model.r_barrier_sq,
        model.info_positions, model.info_prior, model.info_scale, model.info_constant,
        model.sigma_sq, model.max_range, model.half_fov,
    )  # fmt: skip


def evaluate_batch(model: CostModel, turn_rates: ArrayLike) -> NDArray[np.float64]:
    """The four terms of ``J`` for many candidate sequences at once (no gradient).

    Parameters
    ----------
    model : the reduced problem.
    turn_rates : (B, N) candidate turn-rate sequences.

    Returns
    -------
    (B, 4) columns ``J_u, J_nav, J_info, J_safe``; ``J`` is their row sum.
    """
    u = np.ascontiguousarray(turn_rates, dtype=float)
    if u.ndim != 2 or u.shape[1] != model.n_stages:
        raise ValueError(f"turn_rates must have shape (B, {model.n_stages}), got {u.shape}")
    return _batch_kernel(model.pose, u, model.speed, model.ts, *_model_arguments(model))


def evaluate_lattice(model: CostModel, levels: ArrayLike, block_lengths: ArrayLike) -> NDArray[np.float64]:
    """:func:`evaluate_batch` of the lattice of sequences holding one of ``levels`` over each block of
    ``block_lengths`` stages (``planner.turn_rate_lattice``: the same rows, the same bits), computed
    with the partial sums of shared prefixes.

    Returns
    -------
    (len(levels) ** len(block_lengths), 4) terms, rows in lexicographic order of the levels' indices.
    """
    levels = np.ascontiguousarray(levels, dtype=float)
    block_lengths = np.ascontiguousarray(block_lengths, dtype=np.int64)
    if levels.ndim != 1 or len(levels) == 0 or block_lengths.ndim != 1 or np.any(block_lengths < 1):
        raise ValueError("levels must be a non-empty vector and block_lengths positive integers")
    if int(block_lengths.sum()) != model.n_stages:
        raise ValueError(f"block_lengths must sum to the {model.n_stages} stages, got {block_lengths.tolist()}")
    return _lattice_kernel(model.pose, levels, block_lengths, model.speed, model.ts, *_model_arguments(model))


def linearise(model: CostModel, turn_rates: ArrayLike) -> Linearisation:
    """Positions along eq. 2 and their exact Jacobian w.r.t. the turn rates."""
    u = _checked_sequence(model, turn_rates)
    return Linearisation(*_rollout_with_jacobian(model.pose, u, model.speed, model.ts))


def evaluate(
    model: CostModel, turn_rates: ArrayLike, lin: Linearisation | None = None
) -> tuple[float, NDArray[np.float64], CostBreakdown]:
    """``J`` (eq. 6), its gradient w.r.t. the turn rates and the breakdown, for one sequence.

    ``lin`` (from :func:`linearise` at the same sequence) avoids recomputing the rollout.
    Held fixed when differentiating: the range/FOV mask of ``J_info`` and the active set of
    the barrier ``J_safe`` (piecewise-smooth objective; see the module docstring).
    """
    u = _checked_sequence(model, turn_rates)
    lin = lin if lin is not None else linearise(model, u)
    parts, grad_p = np.empty(4), np.empty((model.n_stages, 2))
    _terms(u, lin.positions, lin.headings, *_model_arguments(model), parts, grad_p)
    grad = _chain_rule(u, model.weights.w_u, grad_p, lin.jacobian)
    breakdown = CostBreakdown(*(float(p) for p in parts))
    return breakdown.total, grad, breakdown


def safety_constraints(
    model: CostModel, lin: Linearisation, stage: NDArray[np.int64], obstacle: NDArray[np.int64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Barrier region as inequality constraints ``d^T A d / r_barrier^2 - 1 >= 0``.

    The exact-penalty counterpart of ``J_safe`` (docs/readings.md#safety-barrier-eqs-10-11-38-39): a plan satisfying every
    constraint has ``J_safe = 0``.  Returns the values ``(K,)`` and Jacobian ``(K, N)`` for the
    ``(stage, obstacle)`` pairs given (stage 0-based, obstacle indexes ``model.safe_positions``).
    """
    return _constraint_kernel(
        lin.positions, lin.jacobian, stage, obstacle, model.safe_positions, model.safe_shapes, model.r_barrier_sq
    )


def _checked_sequence(model: CostModel, turn_rates: ArrayLike) -> NDArray[np.float64]:
    u = np.ascontiguousarray(turn_rates, dtype=float)
    if u.shape != (model.n_stages,):
        raise ValueError(f"turn_rates must have shape ({model.n_stages},), got {u.shape}")
    return u


def position_curvature(model: CostModel, turn_rates: ArrayLike, stage_vectors: ArrayLike, lin: Linearisation | None = None):
    """``sum_n v_n . d^2 p_n / du^2`` ``(N, N)`` for stage vectors ``v`` ``(N, 2)``.

    The curvature of eq. 2 that a Gauss-Newton model of any function of the positions leaves
    out.  With the chord ``c_k(u_k)`` along ``a_k`` (``da_k/du_i = alpha_ki``: ``Ts`` for
    ``i < k``, ``Ts/2`` for ``i = k``), the stage increment ``c_k e(a_k)`` has second
    derivatives ``delta_ik delta_jk c_k'' e + (delta_ik alpha_kj + delta_jk alpha_ki) c_k' e_perp
    - c_k alpha_ki alpha_kj e``; position ``n`` sums the increments ``k <= n``.
    """
    u = _checked_sequence(model, turn_rates)
    lin = lin if lin is not None else linearise(model, u)
    n, ts = model.n_stages, model.ts
    phi = 0.5 * ts * u
    small = np.abs(phi) < 1e-4
    safe_phi = np.where(small, 1.0, phi)
    sinc = np.where(small, 1.0 - phi**2 / 6.0, np.sin(safe_phi) / safe_phi)
    d_sinc = np.where(small, -phi / 3.0, (np.cos(safe_phi) - sinc) / safe_phi)
    d2_sinc = np.where(small, -1.0 / 3.0 + phi**2 / 10.0, -sinc - 2.0 * d_sinc / safe_phi)
    scale = model.speed * ts
    chord, d_chord, d2_chord = scale * sinc, scale * 0.5 * ts * d_sinc, scale * (0.5 * ts) ** 2 * d2_sinc
    angle = np.concatenate([[model.pose[2]], lin.headings[:-1]]) + phi
    direction = np.stack([np.cos(angle), np.sin(angle)], axis=1)
    normal = np.stack([-np.sin(angle), np.cos(angle)], axis=1)
    # Adjoint S_k = sum_{n >= k} v_n collects every position that increment k moves.
    adjoint = np.cumsum(np.asarray(stage_vectors, dtype=float)[::-1], axis=0)[::-1]
    along, across = np.sum(adjoint * direction, axis=1), np.sum(adjoint * normal, axis=1)
    alpha = ts * np.tril(np.ones((n, n)), -1) + 0.5 * ts * np.eye(n)
    mixed = (d_chord * across)[:, None] * alpha
    return np.diag(d2_chord * along) + mixed + mixed.T - alpha.T @ ((chord * along)[:, None] * alpha)


def control_navigation_hessian(model: CostModel, turn_rates: ArrayLike, lin: Linearisation | None = None):
    """Exact Hessian ``(N, N)`` of ``J_u + J_nav`` w.r.t. the turn rates.

    ``J_nav`` is a sum of squares of the positions: its Hessian is the Gauss-Newton part
    ``sum_n 2 w_n J_n^T J_n`` plus :func:`position_curvature` with ``v_n = 2 w_n (p_n - g)``.
    The second part dominates when the goal is far (``|p - g| ~ 1e2`` m), which makes a
    Gauss-Newton model a poor one here.
    """
    u = _checked_sequence(model, turn_rates)
    lin = lin if lin is not None else linearise(model, u)
    w = model.weights
    hessian = 2.0 * w.w_u * np.eye(model.n_stages)
    if not model.has_goal:
        return hessian
    stage_weight = np.full(model.n_stages, w.w_nav)
    stage_weight[-1] += w.w_goal
    hessian += 2.0 * np.einsum("n,nci,ncj->ij", stage_weight, lin.jacobian, lin.jacobian)
    return hessian + position_curvature(model, u, 2.0 * stage_weight[:, None] * (lin.positions - model.goal), lin)


def constraint_curvature(
    model: CostModel,
    turn_rates: ArrayLike,
    stage: NDArray[np.int64],
    obstacle: NDArray[np.int64],
    multipliers: ArrayLike,
    lin: Linearisation | None = None,
) -> NDArray[np.float64]:
    """``sum_r lambda_r d^2 g_r / du^2`` ``(N, N)`` of the constraints of :func:`safety_constraints`.

    ``g_r = d^T A d / r_barrier^2 - 1`` has Hessian ``(2 / r^2) (J_n^T A J_n)`` plus
    :func:`position_curvature` with ``v_n = (2 / r^2) A d``.
    """
    u = _checked_sequence(model, turn_rates)
    lin = lin if lin is not None else linearise(model, u)
    lam = np.asarray(multipliers, dtype=float)
    shapes = model.safe_shapes[obstacle]
    d = lin.positions[stage] - model.safe_positions[obstacle]
    a_d = (2.0 / model.r_barrier_sq) * np.einsum("rij,rj->ri", shapes, d) * lam[:, None]
    stage_vectors = np.zeros((model.n_stages, 2))
    np.add.at(stage_vectors, stage, a_d)
    jac = lin.jacobian[stage]  # (K, 2, N)
    gauss_newton = (2.0 / model.r_barrier_sq) * np.einsum("r,rci,rcd,rdj->ij", lam, jac, shapes, jac)
    return gauss_newton + position_curvature(model, u, stage_vectors, lin)
