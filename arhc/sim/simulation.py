"""The closed loop of the SLAM missions (paper Sec. II, Fig. 2; Sec. V intro).

Truth and IMU run at 20 Hz, the camera at 2 Hz; the UKF SLAM estimates vehicle and landmarks;
the receding-horizon planner optimises on the estimate (certainty equivalence) and re-plans at
the end of the control horizon or when a new landmark appears (Sec. IV).  A mission is a list
of legs flown one after the other with one persistent map.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import numba
import numpy as np
from numpy.typing import NDArray

from . import horizon
from .costs import PlanningProblem, Weights, mahalanobis_shapes
from .dynamics import arc_step
from .information import position_information_traces
from .nees import EpochNees, LegNees, epoch_nees
from .planner import PlanResult, plan
from .schedule import ReplanSchedule, ScheduleOptions
from arhc.run_result import SLAM_TRACE_KEYS, LegResult
from .sensors import Camera, Imu, ImuSimulator, imu_sample
from .slam import BearingSlam, predict_in_place, vehicle_prior_covariance
from .world import point_clearance, seed_streams


@dataclass(frozen=True)
class Leg:
    """One phase of a mission.

    ``goal`` is a fixed point, or ``None`` with ``goal_landmark`` set to steer at a landmark's
    current estimate (target intercept), or neither (exploration: no navigation cost).  A leg
    ends when the *estimated* position is within ``goal_radius`` of the goal (the vehicle only
    knows its estimate) or after ``time_limit_s`` (recorded as not reached when a goal radius
    was asked for).  The goal region is also the planner's terminal set.  With
    ``stop_at_goal=False`` the leg always runs for ``time_limit_s`` (target intercept: the
    closest approach over the whole run is measured) and ``reached`` records whether the
    region was ever entered.
    """

    name: str
    goal: tuple[float, float] | None
    time_limit_s: float
    goal_radius: float | None = None
    goal_landmark: int | None = None
    stop_at_goal: bool = True


@dataclass(frozen=True)
class LoopConfig:
    """Everything the closed loop needs besides the truth (built by ``missions``)."""

    legs: tuple[Leg, ...]
    start_pose: tuple[float, float, float]
    setting: horizon.HorizonSetting
    weights: Weights
    safety: str = "fixed"  # "fixed" | "mahalanobis"
    r_safe: float = 4.0
    n_sigma: float = 3.0
    speed: float = 10.0
    omega_max: float = 1.0
    dt: float = 0.05
    ts: float = 0.5
    control_fraction: float = 0.2
    backend: str = "sqp"
    camera: Camera = field(default_factory=Camera)
    imu: Imu = field(default_factory=Imu)
    range_prior: tuple[float, float] | None = None  # None: the SLAM's default (first epoch, edge of view)
    detection_geometry: bool = True  # first-sight range prior from the detection geometry, else range_prior
    range_sigma_floor: float = 0.0  # least sigma [m] of the detection-geometry range prior
    n_candidates: int = 128  # random sequences of the planner's initial-guess search
    structured_search: bool = True  # the planner's lattice and swerve-then-pursue candidates besides the random ones
    min_bearing_range: float = 1.0
    cost_weights: tuple[float, float] = (0.5, 0.0037)  # (W_u0, W_nav0) of the final trajectory cost
    info_weight: float = 2e-5  # W_info0 of the flown information cost
    schedule: ScheduleOptions = field(default_factory=ScheduleOptions)  # the reading of the re-plan schedule


@dataclass
class GroundTruth:
    """Ground truth of one run: landmark positions, trunk radius, and an optional prior map."""

    landmarks: NDArray[np.float64]
    trunk_radius: float = 0.5
    prior_means: NDArray[np.float64] | None = None
    prior_covs: NDArray[np.float64] | None = None


class ClosedLoop:
    """One simulated mission: truth, sensors, SLAM and planner in the loop."""

    def __init__(self, config: LoopConfig, truth: GroundTruth, rngs: dict[str, np.random.Generator], record: bool = False):
        self.cfg = config
        self.truth = truth
        self.rng_sensors = rngs["sensors"]
        self.rng_planner = rngs["planner"]
        self.true_pose = np.array(config.start_pose, dtype=float)
        self.imu = ImuSimulator(config.imu, self.rng_sensors)
        x0 = np.array([*config.start_pose, config.speed, 0.0, 0.0, 0.0, 0.0])
        # start pose known to 0.1 m / 0.01 rad, speed to 0.1 m/s (assumed); biases from the IMU spec
        p0 = vehicle_prior_covariance(config.imu, position_sigma=0.1, heading_sigma=0.01, velocity_sigma=0.1)
        self.slam = BearingSlam(x0, p0, config.imu, config.camera, config.range_prior, config.detection_geometry,
                                range_sigma_floor=config.range_sigma_floor)
        if truth.prior_means is not None:
            self.slam.add_landmark_priors(np.arange(len(truth.prior_means)), truth.prior_means, truth.prior_covs)
        self.rate = horizon.UncertaintyRate()
        self.in_view = np.empty(0, dtype=np.int64)  # landmarks measured at the last camera epoch
        self.nees: EpochNees | None = None  # of the estimate after the last camera epoch
        self.vision_every = max(1, int(round(1.0 / (config.camera.rate_hz * config.dt))))
        self.record = record
        self.log: dict[str, list[Any]] = {k: [] for k in SLAM_TRACE_KEYS if k != "trees"}
        self.t = 0.0
        self.step_index = 0

    # -- planning ---------------------------------------------------------------------------
    def _goal(self, leg: Leg) -> NDArray[np.float64] | None:
        if leg.goal_landmark is not None:
            return self.slam.landmark_positions()[self.slam.index_of(leg.goal_landmark)]
        return None if leg.goal is None else np.asarray(leg.goal, dtype=float)

    def _problem(self, leg: Leg, stages: int) -> PlanningProblem:
        cfg = self.cfg
        means = self.slam.landmark_positions()
        p_rel = self.slam.p_rel()
        if len(means) and cfg.safety == "mahalanobis":
            shapes = mahalanobis_shapes(p_rel, cfg.n_sigma, cfg.r_safe)
            r_barrier = 1.0
        else:
            shapes = np.broadcast_to(np.eye(2), (len(means), 2, 2)).copy()
            r_barrier = cfg.r_safe
        info_prior = position_information_traces(p_rel) if len(means) else np.empty(0)
        return PlanningProblem(
            pose=self.slam.pose.copy(),
            goal=self._goal(leg),
            speed=cfg.speed,
            ts=cfg.ts,
            n_stages=stages,
            weights=cfg.weights,
            obstacles=means,
            shapes=shapes,
            r_barrier=r_barrier,
            info_prior=info_prior,
            sigma=cfg.camera.sigma,
            max_range=cfg.camera.max_range,
            half_fov=cfg.camera.half_fov,
            omega_max=cfg.omega_max,
            goal_radius=leg.goal_radius or 0.0,
        )

    def _replan(self, leg: Leg, schedule: ReplanSchedule, triggered: bool, previous: PlanResult | None) -> PlanResult:
        stages = schedule.horizon(max(self.slam.speed, 1e-3), self.rate.rate, triggered)
        warm = schedule.warm_start(None if previous is None else previous.turn_rates, stages)
        result = plan(self._problem(leg, stages), backend=self.cfg.backend, warm_start=warm, rng=self.rng_planner,
                      n_candidates=self.cfg.n_candidates, structured=self.cfg.structured_search)
        schedule.replanned(self.t, stages, triggered, result.cpu_s, int(result.fallback), result.n_evaluations,
                            result.n_optimiser_evaluations)
        if self.record:
            self.log["replan_plan"].append(result.poses)
        return result

    # -- one leg ------------------------------------------------------------------------------
    def fly_leg(self, leg_index: int) -> LegResult:
        """Fly one leg until its goal region is reached (estimate) or its time is up."""
        cfg, leg = self.cfg, self.cfg.legs[leg_index]
        schedule = ReplanSchedule(cfg.setting, cfg.camera.max_range, cfg.ts, cfg.dt, cfg.control_fraction,
                                  options=cfg.schedule)
        current: PlanResult | None = None
        new_landmark = False  # a trigger event at the last camera epoch (Sec. IV (a))
        info_cost = 0.0
        nees = LegNees()
        start_t = self.t
        tally = np.array([0.0, np.inf, 0.0, 0.0, 0.0, 0.0])  # see _fly_steps
        steps, n_steps = 0, int(round(leg.time_limit_s / cfg.dt))
        while steps < n_steps:
            triggered = schedule.reacts(new_landmark)
            if current is None or schedule.due(triggered):
                current = self._replan(leg, schedule, triggered, current)
                new_landmark = False
            # up to the next event: the camera epoch, the end of the control horizon, the leg's end
            block = min(n_steps - steps, schedule.steps_left, self.vision_every - self.step_index % self.vision_every)
            done, status = self._fly(block, current.turn_rates, schedule, self._goal(leg), leg, tally)
            steps += done
            if status == GOAL_REACHED:
                break
            if status == CAMERA_EPOCH:
                new_landmark = len(self._vision()) > 0
                info_cost += self.information_cost()
                nees.add(self.nees)
                if leg.goal_radius is not None and in_goal_region(self.slam.pose, self._goal(leg), leg.goal_radius):
                    tally[REACHED] = 1.0
                    if leg.stop_at_goal:
                        break
        cost, min_clear, violations, collisions, _, reached = tally.tolist()
        if self.record:  # the schedule's re-plan log, leg after leg
            self.log["replan_t"] += schedule.replan_times
            self.log["replan_horizon_s"] += schedule.horizons
            self.log["replan_new_landmark"] += schedule.triggers
        return LegResult(
            name=leg.name,
            cost=cost,
            comp_s=schedule.comp_s,
            evaluations=schedule.evaluations,
            optimiser_evaluations=schedule.optimiser_evaluations,
            stage_evaluations=schedule.stage_evaluations,
            replans=schedule.replans,
            fallbacks=schedule.fallbacks,
            reached=bool(reached) or leg.goal_radius is None,  # a fixed-duration leg always completes
            collisions=int(collisions),
            min_clearance_m=min_clear,
            sim_time_s=self.t - start_t,
            mean_horizon_s=schedule.mean_horizon_s,
            info_cost=info_cost,
            safety_violation_steps=int(violations),
            **nees.averages(),
        )

    # -- truth, sensors, estimator -----------------------------------------------------------------
    def _fly(
        self, steps: int, turn_rates: NDArray[np.float64], schedule: ReplanSchedule, goal: NDArray[np.float64] | None,
        leg: Leg, tally: NDArray[np.float64],
    ) -> tuple[int, int]:
        """Fly up to ``steps`` 20 Hz steps of the current plan in one compiled call (:func:`_fly_steps`).

        Returns the steps flown and how the block ended.  The IMU noise of the block is drawn at
        once, as the step-by-step draws would give it; a block cut short by the goal gives back
        what it did not use, so the sensor stream goes on as if drawn step by step.
        """
        cfg, rng = self.cfg, self.rng_sensors
        stream = rng.bit_generator.state
        noise = rng.standard_normal((steps, 6))
        record = np.empty((steps, 7))
        goal_xy = np.zeros(2) if goal is None else goal
        radius = -1.0 if leg.goal_radius is None else leg.goal_radius
        flown, repaired_at = 0, -1
        while True:
            done, status, self.t, schedule.plan_age = _fly_steps(
                turn_rates, cfg.ts, cfg.dt, cfg.speed, self.t, schedule.plan_age, self.step_index, self.vision_every,
                self.true_pose, self.imu.bias, *self.imu.constants(cfg.dt), noise[flown:],
                *self.slam.predict_state(cfg.dt), self.truth.landmarks, self.truth.trunk_radius, cfg.r_safe,
                *cfg.cost_weights, goal is not None, goal_xy, radius, leg.stop_at_goal, tally, record[flown:],
            )
            self.step_index += done
            flown += done
            if status != PREDICT_FAILED:
                break
            if flown == repaired_at:  # the repaired covariance failed again
                raise np.linalg.LinAlgError("the vehicle covariance is not positive definite after its repair")
            self.slam.repair()
            repaired_at = flown
        schedule.steps_left -= flown
        if flown < steps:
            rng.bit_generator.state = stream
            rng.standard_normal((flown, 6))
        if self.record:
            self.log["t"] += record[:flown, 0].tolist()
            self.log["true_pose"] += list(record[:flown, 1:4])
            self.log["est_pose"] += list(record[:flown, 4:7])
        return flown, status

    def _vision(self) -> NDArray[np.int64]:
        """Camera epoch: measure, fuse, update the information-velocity estimate; return the ids
        that trigger a re-plan: the new ones, or (``replan_trigger`` "enters-view") every one not
        in view at the previous epoch."""
        cfg = self.cfg
        ids, bearings = cfg.camera.measure(self.true_pose, self.truth.landmarks, self.rng_sensors)
        near = np.linalg.norm(self.truth.landmarks[ids] - self.true_pose[:2], axis=1) >= cfg.min_bearing_range
        ids, bearings = ids[near], bearings[near]
        # every epoch, also an empty one: the first-sight range prior uses the previous epoch's pose
        new_ids = self.slam.update(ids, bearings)
        options = cfg.schedule
        # the uncertainty rate of eq. 35 over the landmarks in view (or every mapped one) but the new
        averaged = ids if options.rate_landmarks == "in-view" else self.slam.landmark_ids
        seen = np.setdiff1d(averaged, new_ids) if len(new_ids) else averaged  # ids: ascending and distinct already
        self.rate.update(self.t, seen, self.slam.p_rel(seen) if len(seen) else np.empty((0, 2, 2)))
        triggers = new_ids if options.trigger == "new-landmark" else np.setdiff1d(ids, self.in_view)
        self.in_view = ids
        self.nees = epoch_nees(self.true_pose, self.truth.landmarks, self.slam)
        if self.record:
            self._snapshot()
        return triggers

    def information_cost(self) -> float:
        """Instantaneous information cost ``W_info0/N sum_j 1/trace(P_rel,j^-1)`` (eq. 9 at one stage)."""
        if len(self.slam.landmark_ids) == 0:
            return 0.0
        info = position_information_traces(self.slam.p_rel())
        return float(self.cfg.info_weight * np.mean(1.0 / info))

    def _snapshot(self) -> None:
        n = len(self.truth.landmarks)
        mean = np.full((n, 2), np.nan)
        cov = np.full((n, 2, 2), np.nan)
        ids = self.slam.landmark_ids
        if len(ids):
            mean[ids] = self.slam.landmark_positions()
            cov[ids] = self.slam.landmark_covariances()
        self.log["snap_t"].append(self.t)
        self.log["lm_mean"].append(mean)
        self.log["lm_cov"].append(cov)
        self.log["info_cost"].append(self.information_cost())
        truth = self.truth.landmarks[ids] if len(ids) else np.empty((0, 2))
        err = np.linalg.norm(self.slam.landmark_positions() - truth, axis=1) if len(ids) else np.empty(0)
        self.log["mean_error"].append(float(np.mean(err)) if len(err) else np.nan)
        self.log["cov_trace"].append(
            float(np.mean(np.trace(self.slam.landmark_covariances(), axis1=1, axis2=2))) if len(ids) else np.nan
        )

    # -- whole mission -------------------------------------------------------------------------
    def run(self) -> list[dict[str, Any]]:
        legs = []
        for i in range(len(self.cfg.legs)):
            first_step = len(self.log["t"])
            legs.append(self.fly_leg(i).as_dict())
            self.log["leg"].extend([i] * (len(self.log["t"]) - first_step))
        return legs

    def trace(self) -> dict[str, NDArray[Any]]:
        """The recorded trace as arrays (plans padded with NaN to the longest horizon)."""
        out: dict[str, NDArray[Any]] = {}
        for key, values in self.log.items():
            if key == "replan_plan":
                longest = max((len(p) for p in values), default=1)
                padded = np.full((len(values), longest, 3), np.nan)
                for i, p in enumerate(values):
                    padded[i, : len(p)] = p
                out[key] = padded
            else:
                out[key] = np.asarray(values)
        out["trees"] = self.truth.landmarks
        return out

    def load_kernels(self, leg: Leg) -> None:
        """Fly two camera epochs of ``leg`` on a fixed plan (no planner) and build one planning
        problem: every compiled kernel of the loop runs once (:func:`warm_up`)."""
        schedule = ReplanSchedule(self.cfg.setting, self.cfg.camera.max_range, self.cfg.ts, self.cfg.dt)
        schedule.replanned(0.0, 3, False, 0.0, 0, 0, 0)
        tally = np.array([0.0, np.inf, 0.0, 0.0, 0.0, 0.0])
        for _ in range(2):
            self._fly(self.vision_every, np.zeros(3), schedule, self._goal(leg), leg, tally)
            self._vision()
        self.information_cost()
        self._problem(leg, 3)



@functools.cache
def warm_up() -> None:
    """Fly two camera epochs of a small loop (no planner) so that the compiled kernels of the
    20 Hz loop, the SLAM (first sight, then a fused update) and the planning problem's shapes
    are loaded, or compiled once into numba's cache.  ``planner.warm_up`` does the planner's,
    independently: scripts/setup.sh runs the two in parallel.  Cached: runs once per process.
    """
    leg = Leg("warm-up", (100.0, 0.0), time_limit_s=10.0, goal_radius=4.0)
    config = LoopConfig(legs=(leg,), start_pose=(0.0, 0.0, 0.0), setting=horizon.TABLE2["Short"], weights=Weights(),
                        safety="mahalanobis")
    ClosedLoop(config, GroundTruth(np.array([[30.0, 3.0], [35.0, -4.0]])), seed_streams("warm-up", 0)).load_kernels(leg)


#: How a block of :func:`_fly_steps` ended: all its steps flown; at a camera epoch (its last step);
#: at the goal with ``stop_at_goal``; before a step whose prediction needs a covariance repair.
BLOCK_FLOWN, CAMERA_EPOCH, GOAL_REACHED, PREDICT_FAILED = range(4)
#: The leg's running tally in :func:`_fly_steps`: flown cost, least clearance, safety-violation
#: steps, collisions, in a collision now, goal region entered (flags and counts as floats).
COST, MIN_CLEARANCE, VIOLATIONS, COLLISIONS, IN_COLLISION, REACHED = range(6)


@numba.njit(cache=True)
def in_goal_region(estimate, goal, radius):
    """The estimated position ``estimate[:2]`` within ``radius`` of ``goal`` (a leg's end, Sec. II)."""
    dx, dy = estimate[0] - goal[0], estimate[1] - goal[1]
    return np.sqrt(dx * dx + dy * dy) <= radius


@numba.njit(cache=True)
def _fly_steps(
    turn_rates, ts, dt, speed, t, plan_age, step_index, vision_every, true_pose, imu_bias, gyro_sigma, accel_sigma,
    gyro_walk, accel_walk, noise, x, P, n, mean, chol, motion, spread, w, gamma, process_var, trees, trunk_radius,
    r_safe, w_u0, w_nav0, has_goal, goal, goal_radius, stop_at_goal, tally, record,
):
    """The 20 Hz loop over the rows of ``noise``, one compiled call per block between events.

    Each step flies the current plan's stage (``ReplanSchedule.stage``) on the true arc of eq. 2
    (``dynamics.arc_step``), samples the IMU (``sensors.imu_sample``), predicts the SLAM
    (``slam.predict_in_place``), adds the flown cost ``W_u0 u2^2 + W_nav0 |p - goal|^2`` and the
    true clearance to ``tally``, and checks the estimate against the goal region (``goal_radius``
    < 0: none).  ``record`` gets ``[t, true pose, estimated pose]`` of each step.  The step that
    ends at a camera epoch (``step_index`` a multiple of ``vision_every``) ends the block before
    its goal check, which follows the camera update.  The operations are those of the
    step-by-step loop, in its order, so the results are the same bits.

    Returns ``(steps flown, how the block ended, t, plan_age)``; ``true_pose``, ``imu_bias``, the
    SLAM arrays and ``tally`` are updated in place.
    """
    n_stages = turn_rates.shape[0]
    for k in range(noise.shape[0]):
        u2 = turn_rates[min(int(plan_age / ts + 1e-9), n_stages - 1)]
        px, py, psi = arc_step(true_pose[0], true_pose[1], true_pose[2], u2, speed, dt)
        bias = imu_bias.copy()
        gyro, accel_x, accel_y = imu_sample(u2, 0.0, speed * u2, bias, gyro_sigma, accel_sigma, gyro_walk, accel_walk, noise[k])
        if not predict_in_place(x, P, n, mean, chol, motion, spread, w, gamma, process_var, gyro, accel_x, accel_y, dt):
            return k, PREDICT_FAILED, t, plan_age  # this step not taken: the caller repairs P and goes on
        true_pose[0], true_pose[1], true_pose[2] = px, py, psi
        imu_bias[:] = bias
        t += dt
        step_index += 1
        record[k, 0] = t
        record[k, 1:4] = true_pose
        record[k, 4:7] = x[:3]
        plan_age += dt

        if has_goal:
            ex, ey = px - goal[0], py - goal[1]
            tally[COST] += w_u0 * u2**2 + w_nav0 * (ex * ex + ey * ey)
        else:
            tally[COST] += w_u0 * u2**2
        clear = point_clearance(px, py, trees, trunk_radius) if trees.shape[0] else np.inf
        tally[MIN_CLEARANCE] = min(tally[MIN_CLEARANCE], clear)
        tally[VIOLATIONS] += clear + trunk_radius < r_safe
        if clear < 0 and not tally[IN_COLLISION]:
            tally[COLLISIONS] += 1
        tally[IN_COLLISION] = clear < 0

        if step_index % vision_every == 0:
            return k + 1, CAMERA_EPOCH, t, plan_age
        if goal_radius >= 0 and in_goal_region(x, goal, goal_radius):
            tally[REACHED] = 1.0
            if stop_at_goal:
                return k + 1, GOAL_REACHED, t, plan_age
    return noise.shape[0], BLOCK_FLOWN, t, plan_age
