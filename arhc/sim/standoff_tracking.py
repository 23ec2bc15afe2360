"""Cooperative standoff tracking of a moving target by two aircraft (paper Sec. V.D, eqs. 40-42).

As in the paper, no estimator runs: the Fisher information of the *true* target state
``[x, y, x_dot, y_dot]`` is propagated by eq. 23 with the constant-velocity ``Phi`` of eq. 40
and ``Q = 0``, and bearings of aircraft that see the target add ``H^T H / sigma^2`` (eq. 24).
Each aircraft plans its own turn rates (eq. 41); the second plans given the first one's plan
and its information contribution (eq. 42, cascade).  The standoff distance is the safety term
(an inequality constraint, the exact-penalty form of the 1e10 barrier; docs/readings.md#safety-barrier-eqs-10-11-38-39), the
information cost is the only other term (Table 5 weights), and the field of view is ignored in
planning but not in the simulated measurements (Sec. V.D).

With ``Q = 0`` the trace of the predicted information has a closed form: for the CV model
``trace(Phi^-m^T C Phi^-m) = (1 + (m Ts)^2) / (r^2 sigma^2)`` for a bearing term ``C`` taken
``m`` stages earlier at range ``r``, so the planner never builds 4x4 matrices.

The adaptive horizon (eqs. 34-35) uses ``P_rel`` = the target's position covariance (the
aircraft positions are exact here).  Unlike the static forest, this uncertainty grows whenever
neither camera sees the target (velocity uncertainty), so eq. 36 does not hold; the paper says
the horizon then shrinks, which eq. 35 with ``w3 < 0`` contradicts.  By default the rate
enters by its magnitude (``StandoffParams.uncertainty_rate``; ``horizon.effective_speed``).
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field, fields
from typing import Any

import numba
import numpy as np
from numpy.typing import NDArray

from . import dynamics, horizon, sqp
from .costs import step_pose
from .schedule import ReplanSchedule, ScheduleOptions
from arhc.run_result import STANDOFF_TRACE_KEYS, LegResult
from .parameters import FLIGHT_TIME, FRACTION, NON_NEGATIVE, POINT, POSITIVE, Choice, Param, Real, Rule, Vector, check_value
from .sensors import Camera

STANDOFF_HORIZON = horizon.HorizonSetting("Adapt", 0.5333, 2.6667, -10.0)
CONSTRAINT_SUBSTEPS = 2  # standoff distance checked at this many points per planner stage


def _param(default: Any, rule: Rule) -> Any:
    return field(default=default, metadata={"rule": rule})


@dataclass(frozen=True)
class StandoffParams:
    """Scenario constants; the starred ones are not stated in the paper (chosen, documented)."""

    target_start: tuple[float, float] = _param((1100.0, 0.0), POINT)
    target_velocity: tuple[float, float] = _param((15.0, 0.0), POINT)
    sigma_p2: float = _param(10.0, POSITIVE)
    sigma_v2: float = _param(1.0, POSITIVE)
    aircraft1_start: tuple[float, float, float] = _param((1040.0, -60.0, 0.0), Vector(3))  # heading 0 (along the target's motion) *
    aircraft2_start: tuple[float, float, float] = _param((1040.0, 500.0, 0.0), Vector(3))
    speed: float = _param(20.0, POSITIVE)  # * faster than the 15 m/s target so it can keep up and circle
    omega_max: float = _param(1.0, POSITIVE)
    camera_range: float = _param(100.0, POSITIVE)  # * r_sense of eq. 34: T_plan between 2.7 s and 13.3 s at 20 m/s
    # bearing noise sigma of Sec. V ("variance is sigma_v = 0.01 rad": a standard deviation as
    # printed; 0.1 rad if the word variance is meant, arhc.missions.BEARING_SIGMA)
    bearing_sigma_rad: float = _param(0.01, POSITIVE)
    standoff_radius: float = _param(40.0, NON_NEGATIVE)  # * minimum allowed aircraft-target distance
    duration_s: float = _param(100.0, FLIGHT_TIME)
    dt: float = _param(0.05, Real(1e-3, high=0.5, why="at most the 2 Hz camera interval; at least 1 ms: a run is duration_s / dt steps"))
    ts: float = _param(0.5, Real(1e-2, high=60.0, why="the stage length of a plan of horizon / ts stages: 0.01 s gives ~1,300 stages"))
    w_info0: float = _param(2e-5, NON_NEGATIVE)
    control_fraction: float = _param(0.2, FRACTION)
    # * how the uncertainty rate enters eq. 35: "magnitude" (u_hat + |w3| |rate|: the horizon
    # shrinks while the estimate changes fast either way, as Sec. V.D describes) or "signed"
    # (eq. 35 as printed, clamped to u_eff >= u_hat: a growing uncertainty gives the long horizon)
    uncertainty_rate: str = _param("magnitude", Choice(("magnitude", "signed")))

    def __post_init__(self) -> None:
        for spec in fields(self):
            check_value(spec.name, spec.metadata["rule"], getattr(self, spec.name), "StandoffParams")


#: The standoff scenario's parameters (defaults and rules of ``StandoffParams``).
STANDOFF_PARAMS: dict[str, Param] = {spec.name: Param(spec.default, spec.metadata["rule"]) for spec in fields(StandoffParams)}


def cv_transition(ts: float) -> NDArray[np.float64]:
    """Constant-velocity state transition (eq. 40)."""
    phi = np.eye(4)
    phi[0, 2] = phi[1, 3] = ts
    return phi


def bearing_row(sensor: NDArray[np.float64], target: NDArray[np.float64]) -> NDArray[np.float64]:
    """Jacobian of the bearing w.r.t. the target state ``[x, y, x_dot, y_dot]`` (eq. 27)."""
    d = target - sensor
    r2 = float(d @ d)
    return np.array([-d[1] / r2, d[0] / r2, 0.0, 0.0])


def predicted_trace(
    info_trace0: NDArray[np.float64] | float,
    inv_r2: NDArray[np.float64],
    ts: float,
    sigma: float,
) -> NDArray[np.float64]:
    """``trace(I_F)`` at stages ``1..N`` given ``1/r^2`` of every measurement at stages ``1..N``.

    ``inv_r2`` is ``(..., A, N)`` for ``A`` contributing aircraft; ``info_trace0`` (``(..., N)``) is
    the propagated trace of the current information without new measurements.  Closed form of
    eq. 23 with ``Q = 0`` and eq. 40 (module docstring).
    """
    n = inv_r2.shape[-1]
    lag = np.arange(n)[:, None] - np.arange(n)[None, :]  # stage n minus measurement stage s
    kernel = np.where(lag >= 0, 1.0 + (lag * ts) ** 2, 0.0)
    per_stage = inv_r2.sum(axis=-2) / sigma**2  # (..., N)
    return info_trace0 + per_stage @ kernel.T


def propagated_trace(info: NDArray[np.float64], ts: float, n: int) -> NDArray[np.float64]:
    """``trace(Phi^-m^T I Phi^-m)`` for ``m = 1..n`` (no new measurements)."""
    m = np.arange(1, n + 1) * ts
    pos, vel = np.trace(info[:2, :2]), np.trace(info[2:, 2:])
    cross = info[0, 2] + info[1, 3]
    # Phi^-m = [[I, -mT I], [0, I]]: velocity-velocity block picks up m^2 T^2 pos - 2 mT cross
    return pos + vel + (m**2) * pos - 2.0 * m * cross


def inverse_square_ranges(paths: NDArray[np.float64], target_path: NDArray[np.float64]) -> NDArray[np.float64]:
    """``1/r^2`` from each planned pose to the target at stages ``1..N`` (the bearing terms of eq. 24)."""
    d = paths[..., 1:, :2] - target_path[1:]
    return 1.0 / np.maximum(np.sum(d**2, axis=-1), 1e-6)


class StandoffPlanner:
    """Random-search initial guess + the compiled SQP (:mod:`arhc.sim.sqp`, forward differences) on one
    aircraft's turn rates (eqs. 41-42)."""

    def __init__(self, params: StandoffParams, camera: Camera):
        self.p = params
        self.camera = camera

    def objective(self, u: NDArray[np.float64], pose: NDArray[np.float64], base: NDArray[np.float64],
                  other: NDArray[np.float64], target_path: NDArray[np.float64]) -> NDArray[np.float64]:
        """Information cost ``W_info sum_n 1/trace(I_n)`` (eq. 9 with one target) for ``u`` of shape (..., N)."""
        paths = dynamics.rollout(pose, u, self.p.speed, self.p.ts)
        own = inverse_square_ranges(paths, target_path)[..., None, :]
        both = np.concatenate([own, np.broadcast_to(other, own.shape[:-2] + other.shape)], axis=-2)
        w = self.p.w_info0 * self.p.ts / (u.shape[-1] * self.p.ts)  # eq. 37 scaling
        return w * np.sum(1.0 / predicted_trace(base, both, self.p.ts, self.camera.sigma), axis=-1)

    def standoff_gap(self, u: NDArray[np.float64], pose: NDArray[np.float64], target_now: NDArray[np.float64],
                     velocity: NDArray[np.float64]) -> NDArray[np.float64]:
        """Squared distance to the target minus the squared checkpoint radius, ``>= 0`` required.

        The distance is checked every ``ts / CONSTRAINT_SUBSTEPS`` seconds, against a radius
        enlarged so that the path *between* checkpoints keeps the standoff radius ``R`` too.  In
        the target's frame a segment between checkpoints stays within ``s^2 / (8 r_turn)`` of its
        chord (the aircraft's arc bulge, ``s = V h``; the target flies straight), and a chord no
        longer than ``c = (V + |v|) h`` with both ends at ``>= sqrt(R^2 + c^2 / 4)`` from the
        centre stays outside ``R``.
        """
        p = self.p
        h = p.ts / CONSTRAINT_SUBSTEPS
        paths = dynamics.rollout(pose, np.repeat(u, CONSTRAINT_SUBSTEPS, axis=-1), p.speed, h)
        target_path = target_now + np.arange(1, paths.shape[-2])[:, None] * h * velocity
        return np.sum((paths[..., 1:, :2] - target_path) ** 2, axis=-1) - self._checkpoint_radius(velocity) ** 2

    def _checkpoint_radius(self, velocity: NDArray[np.float64]) -> float:
        """The standoff radius enlarged for the path between checkpoints (:meth:`standoff_gap`)."""
        p = self.p
        h = p.ts / CONSTRAINT_SUBSTEPS
        chord = (p.speed + float(np.linalg.norm(velocity))) * h
        bulge = (p.speed * h) ** 2 / (8.0 * p.speed / p.omega_max)
        return float(np.hypot(p.standoff_radius, chord / 2.0) + bulge)

    def plan(self, pose, info, other_inv_r2, target_now, velocity, n, warm, rng) -> tuple[NDArray[np.float64], bool, int, int]:
        """One aircraft's plan, whether it fell back to the random search's best, and the
        cost-function evaluations it took: all (the candidates, the optimiser's, then every
        objective or constraint call) and the optimiser's (each one the objective and the
        constraints at one point, finite differences included)."""
        p = self.p
        target_path = target_now + np.arange(n + 1)[:, None] * p.ts * velocity
        base = propagated_trace(info, p.ts, n)
        other = np.zeros((0, n)) if other_inv_r2 is None else other_inv_r2
        candidates = [np.full(n, c) for c in np.linspace(-p.omega_max, p.omega_max, 9)]
        candidates += list(rng.uniform(-p.omega_max, p.omega_max, size=(16, n)))
        if warm is not None:
            candidates.append(warm)
        cands = np.array(candidates)
        violation = np.maximum(-self.standoff_gap(cands, pose, target_now, velocity), 0.0).sum(axis=1)
        cost = self.objective(cands, pose, base, other, target_path)
        best = cands[np.lexsort((cost, violation))[0]]

        calls = [len(cands)]

        def f(u):
            calls[0] += 1
            return float(self.objective(u, pose, base, other, target_path))

        def g(u):
            calls[0] += 1
            return self.standoff_gap(u, pose, target_now, velocity)

        arguments = (pose, p.speed, p.ts, target_now, velocity, base, other.sum(axis=0) if len(other) else np.zeros(n),
                     p.w_info0 * p.ts / (n * p.ts), self.camera.sigma**2, self._checkpoint_radius(velocity) ** 2)  # fmt: skip
        bound = np.full(n, p.omega_max)
        u, _, _, used = _minimise_standoff(arguments, best.astype(np.float64), -bound, bound, MAX_ITERATIONS, TOLERANCE)
        calls[0] += used
        u = np.clip(u, -p.omega_max, p.omega_max)
        ok = np.all(g(u) >= -1e-6) and np.isfinite(f(u))
        if not ok or (np.all(g(best) >= 0) and f(u) > f(best)):
            return best, True, calls[0], used
        return u, False, calls[0], used


#: The compiled SQP's budget and tolerance per plan (SLSQP's ``maxiter`` and ``ftol`` before).
MAX_ITERATIONS, TOLERANCE = 60, 1e-10


@numba.njit(cache=True)
def _standoff_form(pose, speed, ts, target_now, velocity, base, other, weight, sigma_sq, radius_sq, u):
    """``(f, -, g, -)`` of one aircraft's plan ``u`` for :func:`arhc.sim.sqp.minimise` with finite
    differences: the information cost of :meth:`StandoffPlanner.objective` and the checkpoints
    of :meth:`StandoffPlanner.standoff_gap`, on scalars (``other``: the other aircraft's ``1/r^2``
    per stage, summed)."""
    n = u.shape[0]
    per_stage = np.empty(n)  # sum of the bearing terms' traces at each stage (eq. 24)
    x, y, psi = pose[0], pose[1], pose[2]
    for k in range(n):
        x, y, psi = step_pose(x, y, psi, u[k], speed, ts)
        dx, dy = x - (target_now[0] + (k + 1) * ts * velocity[0]), y - (target_now[1] + (k + 1) * ts * velocity[1])
        per_stage[k] = (1.0 / max(dx * dx + dy * dy, 1e-6) + other[k]) / sigma_sq
    f = 0.0
    for k in range(n):  # predicted_trace's closed form of eq. 23
        trace = base[k]
        for s in range(k + 1):
            lag = (k - s) * ts
            trace += per_stage[s] * (1.0 + lag * lag)
        f += 1.0 / trace
    h = ts / CONSTRAINT_SUBSTEPS
    values = np.empty(CONSTRAINT_SUBSTEPS * n)
    x, y, psi = pose[0], pose[1], pose[2]
    for m in range(values.shape[0]):
        x, y, psi = step_pose(x, y, psi, u[m // CONSTRAINT_SUBSTEPS], speed, h)
        dx, dy = x - (target_now[0] + (m + 1) * h * velocity[0]), y - (target_now[1] + (m + 1) * h * velocity[1])
        values[m] = dx * dx + dy * dy - radius_sq
    return weight * f, np.zeros(n), values, np.zeros((values.shape[0], n))


@numba.njit(cache=True)
def _minimise_standoff(arguments, initial, lo, hi, max_iterations, tolerance):
    """``sqp.minimise`` of :func:`_standoff_form` with forward differences (as scipy's SLSQP took
    them before).  The form is named here, not passed in: so it is part of this function's cache."""
    return sqp.minimise(_standoff_form, arguments, initial, lo, hi, max_iterations, tolerance, True)


@functools.cache
def warm_up() -> None:
    """Load the compiled plan kernels once per process, so that no re-plan's CPU time counts it."""
    params = StandoffParams()
    StandoffPlanner(params, Camera(max_range=params.camera_range, sigma=params.bearing_sigma_rad)).plan(
        np.array(params.aircraft1_start), np.diag([0.1, 0.1, 1.0, 1.0]), None, np.array(params.target_start),
        np.array(params.target_velocity), 4, None, np.random.default_rng(0))


def run_standoff(params: StandoffParams, rng: np.random.Generator, record: bool = False) -> tuple[dict[str, Any], dict[str, Any]]:
    """Simulate the 100 s cooperative standoff mission; return (metrics, trace)."""
    p = params
    camera = Camera(max_range=p.camera_range, sigma=p.bearing_sigma_rad)
    planner = StandoffPlanner(p, camera)
    phi_dt = cv_transition(1.0 / camera.rate_hz)
    phi_inv = np.linalg.inv(phi_dt)
    target = np.array([*p.target_start, *p.target_velocity], dtype=float)
    info = np.diag([1 / p.sigma_p2, 1 / p.sigma_p2, 1 / p.sigma_v2, 1 / p.sigma_v2])
    poses = [np.array(p.aircraft1_start, dtype=float), np.array(p.aircraft2_start, dtype=float)]
    plans: list[NDArray[np.float64] | None] = [None] * len(poses)
    rate = horizon.UncertaintyRate()
    # T_c from the unrounded T_plan, in simulation steps (the SLAM missions count the plan's
    # length in whole planner stages; docs/readings.md#re-plan-schedule)
    schedule = ReplanSchedule(STANDOFF_HORIZON, p.camera_range, p.ts, p.dt, p.control_fraction,
                              magnitude=p.uncertainty_rate == "magnitude", control_from_plan=False,
                              options=ScheduleOptions(control_rounding="step"))
    vision_every = int(round(1.0 / (camera.rate_hz * p.dt)))
    t = 0.0
    in_view_epochs = epochs = 0
    info_costs: list[float] = []
    log: dict[str, list[Any]] = {k: [] for k in STANDOFF_TRACE_KEYS if not k.startswith("replan_")}
    was_seen = [False] * len(poses)
    newly_seen = True  # the target is new to both aircraft at the start
    distances = []
    for step in range(int(round(p.duration_s / p.dt))):
        if schedule.due(newly_seen):
            n = schedule.horizon(p.speed, rate.rate, newly_seen)
            cpu0 = time.process_time()
            other = None
            failed = evaluations = optimiser_evaluations = 0
            for a in range(len(poses)):
                warm = schedule.warm_start(plans[a], n)
                plans[a], fallback, used, by_optimiser = planner.plan(poses[a], info, other, target[:2], target[2:], n, warm, rng)
                failed += int(fallback)
                evaluations += used
                optimiser_evaluations += by_optimiser
                path = dynamics.rollout(poses[a], plans[a], p.speed, p.ts)
                contribution = inverse_square_ranges(path, target[:2] + np.arange(n + 1)[:, None] * p.ts * target[2:])
                other = contribution[None] if other is None else np.vstack([other, contribution])
            schedule.replanned(t, n, newly_seen, time.process_time() - cpu0, failed, evaluations,
                                optimiser_evaluations)
            newly_seen = False
        for a in range(len(poses)):
            u2 = float(plans[a][schedule.stage(len(plans[a]))])
            poses[a] = dynamics.step(poses[a], u2, p.speed, p.dt)
        target[:2] += p.dt * target[2:]
        t += p.dt
        schedule.advance()
        d = [float(np.linalg.norm(pose[:2] - target[:2])) for pose in poses]
        distances.append(d)
        if (step + 1) % vision_every == 0:
            info = phi_inv.T @ info @ phi_inv  # eq. 23, Q = 0
            seen = [bool(camera.visible(pose, target[None, :2])[0]) for pose in poses]
            # re-plan trigger (a) of Sec. IV: the target coming into an aircraft's view
            newly_seen = any(s and not before for s, before in zip(seen, was_seen))
            was_seen = seen
            for pose, s in zip(poses, seen):
                if s:
                    h = bearing_row(pose[:2], target[:2])
                    info = info + np.outer(h, h) / camera.sigma**2
            epochs += 1
            in_view_epochs += int(any(seen))
            cov = np.linalg.inv(info)
            rate.update(t, [0], cov[None, :2, :2])  # P_rel: target position relative to the exactly known aircraft
            info_costs.append(p.w_info0 / np.trace(info))
            if record:
                log["snap_t"].append(t)
                log["info_cost"].append(info_costs[-1])
                log["horizon_s"].append(schedule.t_plan)
                log["target_cov"].append(cov[:2, :2])
        if record:
            log["t"].append(t)
            log["true_pose"].append(poses[0].copy())
            log["aircraft2_pose"].append(poses[1].copy())
            log["target_true"].append(target[:2].copy())
    distances = np.array(distances)
    min_standoff = float(distances.min())
    leg = LegResult(
        name="standoff", cost=float(np.sum(info_costs)), comp_s=schedule.comp_s, evaluations=schedule.evaluations,
        optimiser_evaluations=schedule.optimiser_evaluations, stage_evaluations=schedule.stage_evaluations,
        replans=schedule.replans, fallbacks=schedule.fallbacks, reached=True, collisions=0, min_clearance_m=min_standoff, sim_time_s=t,
        mean_horizon_s=schedule.mean_horizon_s,
    )
    metrics = {
        "legs": [leg.as_dict()],
        "in_view_fraction": in_view_epochs / max(epochs, 1),
        "min_standoff_m": min_standoff,
        "mean_standoff_m": float(distances.mean()),
        "final_info_cost": info_costs[-1],
        "final_position_trace_m2": float(np.trace(np.linalg.inv(info)[:2, :2])),
    }
    trace = {k: np.asarray(v) for k, v in log.items()}
    trace.update(replan_t=np.asarray(schedule.replan_times), replan_horizon_s=np.asarray(schedule.horizons))
    return metrics, trace
