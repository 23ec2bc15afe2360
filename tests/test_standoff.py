"""Standoff tracking: the closed-form predicted trace against the explicit eq. 23 recursion; the horizon reading."""

from dataclasses import replace

import numpy as np
import pytest

from arhc.sim import dynamics
from arhc.sim.sensors import Camera
from arhc.sim.standoff_tracking import (
    STANDOFF_HORIZON,
    StandoffParams,
    StandoffPlanner,
    _standoff_form,
    bearing_row,
    cv_transition,
    predicted_trace,
    propagated_trace,
    run_standoff,
)

TS, SIGMA = 0.5, 0.01


def explicit_traces(info, sensors_by_stage, targets_by_stage):
    """Eq. 23 with Q = 0 and Phi of eq. 40, one 4x4 matrix per stage."""
    phi_inv = np.linalg.inv(cv_transition(TS))
    out = []
    for sensors, target in zip(sensors_by_stage, targets_by_stage):
        info = phi_inv.T @ info @ phi_inv
        for s in sensors:
            h = bearing_row(s, target)
            info = info + np.outer(h, h) / SIGMA**2
        out.append(np.trace(info))
    return np.array(out)


def test_propagated_trace_matches_recursion():
    rng = np.random.default_rng(0)
    a = rng.normal(size=(4, 4))
    info = a @ a.T + np.eye(4)
    n = 6
    expected = explicit_traces(info, [[]] * n, [np.zeros(2)] * n)
    np.testing.assert_allclose(propagated_trace(info, TS, n), expected, rtol=1e-12)


def test_predicted_trace_matches_recursion_two_aircraft():
    rng = np.random.default_rng(1)
    n = 7
    info = np.diag([0.1, 0.1, 1.0, 1.0])
    targets = np.array([[15.0 * TS * k, 0.0] for k in range(1, n + 1)])
    sensors = rng.uniform(-80, 80, size=(2, n, 2))
    inv_r2 = 1.0 / np.sum((sensors - targets) ** 2, axis=-1)
    got = predicted_trace(propagated_trace(info, TS, n), inv_r2, TS, SIGMA)
    expected = explicit_traces(info, [sensors[:, k] for k in range(n)], targets)
    np.testing.assert_allclose(got, expected, rtol=1e-10)


def test_bearing_row_is_the_bearing_gradient():
    sensor, target = np.array([3.0, -2.0]), np.array([40.0, 25.0])
    bearing = lambda p: np.arctan2(p[1] - sensor[1], p[0] - sensor[0])
    eps = 1e-6
    fd = [(bearing(target + eps * e) - bearing(target - eps * e)) / (2 * eps) for e in np.eye(2)]
    np.testing.assert_allclose(bearing_row(sensor, target)[:2], fd, rtol=1e-6)


def test_bad_uncertainty_rate_reading_named():
    with pytest.raises(ValueError, match="uncertainty_rate"):
        StandoffParams(uncertainty_rate="absolute")


@pytest.mark.slow
def test_horizon_shrinks_while_uncertainty_grows():
    """Out of view the target's position uncertainty grows (velocity uncertainty, Q = 0); with the
    magnitude reading that shortens the horizon, with eq. 35 as printed it gives the long one."""
    params = StandoffParams(duration_s=30.0)
    horizons = {}
    for reading in ("magnitude", "signed"):
        _, trace = run_standoff(replace(params, uncertainty_rate=reading), np.random.default_rng(0), record=True)
        spread = np.sqrt(np.trace(trace["target_cov"], axis1=1, axis2=2))
        growing = np.diff(spread) > 0.05  # m per vision epoch
        # the horizon in force after each epoch of growth (planned at or after it)
        horizons[reading] = trace["horizon_s"][1:][growing]
        assert growing.sum() >= 5
    long_horizon = STANDOFF_HORIZON.w2 * params.camera_range / params.speed
    assert np.all(horizons["signed"] <= long_horizon + 1e-9)
    assert np.mean(horizons["magnitude"]) < np.mean(horizons["signed"]) - 0.5


@pytest.mark.slow
def test_standoff_distance_holds_between_stages():
    metrics, _ = run_standoff(StandoffParams(duration_s=40.0), np.random.default_rng(1))
    assert metrics["min_standoff_m"] >= StandoffParams().standoff_radius  # 20 Hz truth, not just checkpoints


def test_checkpoints_outside_imply_whole_path_outside():
    p = StandoffParams()
    planner = StandoffPlanner(p, Camera(max_range=p.camera_range))
    rng = np.random.default_rng(0)
    velocity = np.array(p.target_velocity, dtype=float)
    # grazing starts: 0-2 m outside the circle, any heading, bang-zero-bang turns
    n, dense = 4, 100
    kept = 0
    for _ in range(4000):
        angle, heading = rng.uniform(-np.pi, np.pi, 2)
        r = p.standoff_radius + rng.uniform(0.0, 2.0)
        pose = np.array([r * np.cos(angle), r * np.sin(angle), heading])
        u = rng.choice([-p.omega_max, 0.0, p.omega_max], size=n)
        if np.min(planner.standoff_gap(u, pose, np.zeros(2), velocity)) < 0:
            continue
        kept += 1
        h = p.ts / dense
        path = dynamics.rollout(pose, np.repeat(u, dense), p.speed, h)[:, :2]
        target = np.arange(n * dense + 1)[:, None] * h * velocity
        assert np.min(np.linalg.norm(path - target, axis=1)) >= p.standoff_radius
    assert kept > 100


def test_compiled_plan_form_is_the_objective_and_the_standoff_gap():
    p = StandoffParams()
    planner = StandoffPlanner(p, Camera(max_range=p.camera_range))
    rng = np.random.default_rng(3)
    velocity = np.array(p.target_velocity, dtype=float)
    for n in (1, 6, 20):
        a = rng.normal(size=(4, 4))
        base = propagated_trace(a @ a.T + np.eye(4), p.ts, n)
        other = rng.uniform(1e-5, 1e-3, (1, n))
        pose, target = np.array([rng.uniform(-80, 80), rng.uniform(-80, 80), rng.uniform(-np.pi, np.pi)]), rng.normal(size=2)
        u = rng.uniform(-p.omega_max, p.omega_max, n)
        target_path = target + np.arange(n + 1)[:, None] * p.ts * velocity
        f, _, g, _ = _standoff_form(pose, p.speed, p.ts, target, velocity, base, other.sum(axis=0), p.w_info0 * p.ts / (n * p.ts),
                                    SIGMA**2, planner._checkpoint_radius(velocity) ** 2, u)
        assert f == pytest.approx(planner.objective(u, pose, base, other, target_path), rel=1e-12)
        assert np.allclose(g, planner.standoff_gap(u, pose, target, velocity), rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("weight_scale", [1.0, 1e8])
def test_plans_reach_scipys_slsqp_optimum(monkeypatch, weight_scale: float):
    """The compiled SQP (finite differences) against scipy's SLSQP (finite differences, the
    standoff's optimiser before) from the same starts, on every plan problem of a 30 s mission.
    At the mission's weights (objective ~1e-7) neither moves far from its start; with the weight
    scaled by 1e8 both optimise (docs/readings.md#cooperative-standoff)."""
    from scipy.optimize import minimize

    from arhc.sim import standoff_tracking

    problems = []

    def recorded(arguments, initial, lo, hi, max_iterations, tolerance):
        problems.append((arguments, initial, lo, hi))
        return compiled(arguments, initial, lo, hi, max_iterations, tolerance)

    compiled = standoff_tracking._minimise_standoff
    monkeypatch.setattr(standoff_tracking, "_minimise_standoff", recorded)
    run_standoff(StandoffParams(duration_s=30.0), np.random.default_rng(2))
    close = moved = 0
    for arguments, initial, lo, hi in problems:
        arguments = arguments[:7] + (arguments[7] * weight_scale,) + arguments[8:]
        x = compiled(arguments, initial, lo, hi, standoff_tracking.MAX_ITERATIONS, standoff_tracking.TOLERANCE)[0]
        objective = lambda u: _standoff_form(*arguments, u)[0]  # noqa: E731
        gap = lambda u: _standoff_form(*arguments, u)[2]  # noqa: E731
        reference = minimize(objective, initial, method="SLSQP", bounds=list(zip(lo, hi)),
                             constraints=[{"type": "ineq", "fun": gap}],
                             options={"ftol": standoff_tracking.TOLERANCE, "maxiter": standoff_tracking.MAX_ITERATIONS})  # fmt: skip
        if np.all(gap(reference.x) >= -1e-6):  # infeasible starts (inside the radius) fall back either way
            met = np.all(gap(x) >= -1e-6)
            close += bool(met and objective(x) <= objective(reference.x) + 0.01 * abs(objective(reference.x)))
        else:
            close += 1
        moved += bool(np.max(np.abs(x - initial)) > 1e-3)
    assert len(problems) >= 30 and close >= 0.98 * len(problems)
    assert moved >= (0.5 * len(problems) if weight_scale > 1.0 else 0)
