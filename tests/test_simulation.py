"""When a leg ends, and the re-plan schedule, on worlds small enough to reason about exactly.

No trees: the vehicle flies a straight line at 10 m/s from (0, 0) towards a goal on the x axis.
"""

from __future__ import annotations

import numpy as np
import pytest

from arhc.sim import horizon
from arhc.report.cost_bounds import straight_line_cost
from arhc.sim.costs import Weights
from arhc.sim.schedule import ReplanSchedule
from arhc.sim.simulation import ClosedLoop, GroundTruth, Leg, LoopConfig
from arhc.sim.world import seed_streams

WEIGHTS = Weights(w_u0=0.5, w_nav0=0.0037, w_goal=0.0037, w_safe=1e10, w_info0=0.0)


def fly(*legs: Leg) -> list[dict]:
    config = LoopConfig(legs=legs, start_pose=(0.0, 0.0, 0.0), setting=horizon.TABLE2["Short"], weights=WEIGHTS)
    loop = ClosedLoop(config, GroundTruth(np.empty((0, 2))), seed_streams("test", 0))
    return [leg.as_dict() for leg in (loop.fly_leg(i) for i in range(len(legs)))]


def test_a_leg_ends_when_the_estimate_enters_the_goal_region() -> None:
    (leg,) = fly(Leg("there", (60.0, 0.0), time_limit_s=30.0, goal_radius=4.0))
    assert leg["reached"]
    # straight at 10 m/s: the 4 m region around x = 60 m is entered after (60 - 4) / 10 = 5.6 s
    assert leg["sim_time_s"] == pytest.approx(5.6, abs=0.05 + 1e-9)
    assert leg["min_clearance_m"] == np.inf and leg["collisions"] == 0


def test_a_straight_flight_costs_just_above_the_straight_line_bound() -> None:
    (leg,) = fly(Leg("there", (60.0, 0.0), time_limit_s=30.0, goal_radius=4.0))
    bound = straight_line_cost(60.0, 4.0, 10.0, 0.05, WEIGHTS.w_nav0)
    # no trees, goal ahead: the flight is straight; it ends at 4 m, the bound stops at 4 + 2 m
    assert bound <= leg["cost"] <= bound + 5 * WEIGHTS.w_nav0 * 6.0**2


def test_a_leg_out_of_time_is_not_reached() -> None:
    (leg,) = fly(Leg("there", (200.0, 0.0), time_limit_s=3.0, goal_radius=4.0))
    assert not leg["reached"] and leg["sim_time_s"] == pytest.approx(3.0)


def test_a_leg_that_does_not_stop_at_its_goal_flies_its_whole_time() -> None:
    (leg,) = fly(Leg("intercept", (30.0, 0.0), time_limit_s=6.0, goal_radius=4.0, stop_at_goal=False))
    assert leg["reached"] and leg["sim_time_s"] == pytest.approx(6.0)


def test_a_leg_without_a_goal_region_completes_after_its_time() -> None:
    (leg,) = fly(Leg("explore", None, time_limit_s=2.0))
    assert leg["reached"] and leg["sim_time_s"] == pytest.approx(2.0) and leg["cost"] == pytest.approx(0.0)


def test_the_next_leg_starts_where_the_last_ended() -> None:
    there, back = fly(Leg("there", (40.0, 0.0), 30.0, 4.0), Leg("back", (0.0, 0.0), 30.0, 4.0))
    assert there["reached"] and back["reached"]
    assert back["sim_time_s"] > there["sim_time_s"]  # turning round costs time


def test_schedule_replans_after_the_control_horizon_or_on_a_trigger() -> None:
    # Adapt1 without information velocity: 5 s (10 stages), T_c = 0.2 x 5 s = 1 s = 20 steps of 50 ms
    schedule = ReplanSchedule(horizon.TABLE2["Adapt1"], r_sense=50.0, ts=0.5, dt=0.05)
    assert schedule.due(triggered=False)  # no plan yet
    stages = schedule.horizon(speed_hat=10.0, uncertainty_rate=0.0, triggered=False)
    assert stages == 10
    schedule.replanned(0.0, stages, False, cpu_s=0.1, fallbacks=0, evaluations=10, optimiser_evaluations=4)
    for step in range(20):
        assert not schedule.due(triggered=False)
        assert schedule.stage(stages) == step // 10  # stage j covers [0.5 j, 0.5 (j + 1)) s
        schedule.advance()
    assert schedule.due(triggered=False)
    assert schedule.warm_start(np.arange(10.0), 10).tolist() == [2, 3, 4, 5, 6, 7, 8, 9, 9, 9]  # 1 s flown
    assert schedule.horizon(10.0, 0.0, triggered=True) == 3  # a new landmark: the short horizon, 1.5 s


def test_straight_line_bound_by_explicit_flight() -> None:
    """The bound equals a step-by-step straight flight that stops at goal radius + slack."""
    distance, cost = 14.0, 0.0
    while distance - 0.5 > 4.0 + 2.0:
        distance -= 0.5  # 10 m/s x 50 ms
        cost += 0.0037 * distance**2
    assert straight_line_cost(14.0, 4.0, 10.0, 0.05, 0.0037) == pytest.approx(cost)
    assert straight_line_cost(5.0, 4.0, 10.0, 0.05, 0.0037) == 0.0  # already at the end test


def _loop_in_a_forest(**config) -> ClosedLoop:
    from arhc.sim.world import make_forest

    forest = make_forest(np.random.default_rng(7))
    config = LoopConfig(legs=(Leg("there", (300.0, 0.0), 120.0, 4.0),), start_pose=(0.0, 0.0, 0.0),
                        setting=horizon.TABLE2["Short"], weights=WEIGHTS, **config)
    return ClosedLoop(config, GroundTruth(forest.positions, forest.trunk_radius), seed_streams("test", 3))


def _fly_step_by_step(loop: ClosedLoop, turn_rates, schedule: ReplanSchedule, goal, goal_radius: float, steps: int):
    """The 20 Hz loop written out with the models' own one-step functions (the reference of _fly_steps)."""
    from arhc.sim.dynamics import step
    from arhc.sim.world import Forest

    cfg, forest = loop.cfg, Forest(loop.truth.landmarks, loop.truth.trunk_radius)
    w_u0, w_nav0 = cfg.cost_weights
    cost, min_clear, violations, collisions, in_collision = 0.0, np.inf, 0, 0, False
    for flown in range(1, steps + 1):
        u2 = float(turn_rates[schedule.stage(len(turn_rates))])
        loop.true_pose = step(loop.true_pose, u2, cfg.speed, cfg.dt)
        loop.slam.predict(*loop.imu.measure(u2, np.array([0.0, cfg.speed * u2]), cfg.dt), cfg.dt)
        loop.t += cfg.dt
        schedule.advance()
        ex, ey = (loop.true_pose[:2] - goal).tolist()
        cost += w_u0 * u2**2 + w_nav0 * (ex * ex + ey * ey)
        clear = float(forest.clearance(loop.true_pose[:2]))
        min_clear = min(min_clear, clear)
        violations += int(clear + forest.trunk_radius < cfg.r_safe)
        collisions += int(clear < 0 and not in_collision)
        in_collision = clear < 0
        if np.linalg.norm(loop.slam.pose[:2] - goal) <= goal_radius:
            break
    return flown, [cost, min_clear, violations, collisions, float(in_collision)]


@pytest.mark.parametrize("case", ["flown", "repaired", "goal"])
def test_the_compiled_20hz_block_is_the_step_by_step_loop_bit_for_bit(case: str) -> None:
    """ClosedLoop._fly (one compiled call per block) against the loop of dynamics.step,
    ImuSimulator.measure and BearingSlam.predict: the same truth, estimate, biases, tally and
    sensor stream after the block; also when the vehicle covariance needs a repair, and when the
    goal ends the block early (the unused IMU noise is given back to the stream)."""
    import copy

    loop = _loop_in_a_forest()
    loop.true_pose = np.array([40.0, -3.0, 0.3])  # among trees
    if case == "repaired":
        loop.slam._P[0, 1] = loop.slam._P[1, 0] = 1.0  # |rho| > 1: P_vv indefinite
    reference = copy.deepcopy(loop)
    turn_rates = np.array([0.4, -0.7, 0.2])
    goal = loop.slam.pose[:2] + (np.array([2.5, 0.0]) if case == "goal" else np.array([200.0, 0.0]))
    radius, steps = 1.0, 9  # nine steps: the block ends before the camera epoch of step 10
    schedules = [ReplanSchedule(horizon.TABLE2["Short"], 50.0, 0.5, 0.05) for _ in range(2)]
    for schedule in schedules:
        schedule.replanned(0.0, 3, False, 0.0, 0, 1, 0)

    tally = np.array([0.0, np.inf, 0.0, 0.0, 0.0, 0.0])
    leg = Leg("there", tuple(goal), 120.0, radius)
    flown, status = loop._fly(steps, turn_rates, schedules[0], goal, leg, tally)
    expected_flown, expected_tally = _fly_step_by_step(reference, turn_rates, schedules[1], goal, radius, steps)

    assert (flown, status) == ((expected_flown, 2) if case == "goal" else (steps, 0))
    assert flown < steps if case == "goal" else True
    assert tally[:5].tolist() == expected_tally
    assert np.array_equal(loop.true_pose, reference.true_pose)
    assert np.array_equal(loop.slam.x, reference.slam.x) and np.array_equal(loop.slam.P, reference.slam.P)
    assert np.array_equal(loop.imu.bias, reference.imu.bias)
    assert (loop.t, schedules[0].plan_age, schedules[0].steps_left) == (reference.t, schedules[1].plan_age, schedules[1].steps_left)
    assert loop.slam.repairs == reference.slam.repairs == (1 if case == "repaired" else 0)
    assert loop.rng_sensors.standard_normal() == reference.rng_sensors.standard_normal()
