"""Readings of the re-plan schedule (docs/readings.md#re-plan-schedule): the re-plan times each
produces on synthetic event sequences, worked out by hand from Sec. IV-V, and their wiring."""

from dataclasses import replace

import numpy as np
import pytest

from arhc.sim import horizon
from arhc.sim.costs import Weights
from arhc.sim.horizon import TABLE2, HorizonSetting, control_steps, planning_horizon
from arhc.sim.missions import PARAMS, resolve_params, run_scenario
from arhc.sim.schedule import ReplanSchedule, ScheduleOptions
from arhc.sim.simulation import ClosedLoop, GroundTruth, Leg, LoopConfig
from arhc.sim.world import seed_streams

R, U, TS, DT = 50.0, 10.0, 0.5, 0.05
#: T_plan 3.5 s (7 stages, T_c 0.7 s) normally, 1.5 s (3 stages, T_c 0.3 s) after a trigger.
A35 = HorizonSetting("A35", 0.3, 0.7, 0.0)
#: The control horizon counted in 20 Hz steps (the reading ``tc-steps``).
STEP = ScheduleOptions(control_rounding="step")


def replan_times(setting, options=STEP, trigger_epochs=(), duration=3.0, rate=0.0):
    """Fly ``ReplanSchedule`` as ``ClosedLoop.fly_leg`` does: 20 Hz steps, a camera epoch every
    10th step whose event (in ``trigger_epochs``) is seen at the next step's re-plan check."""
    schedule = ReplanSchedule(setting, R, TS, DT, options=options)
    times, stages, event = [], [], False
    for k in range(int(round(duration / DT))):
        triggered = schedule.reacts(event)
        if k == 0 or schedule.due(triggered):
            n = schedule.horizon(U, rate, triggered)
            schedule.replanned(round(k * DT, 9), n, triggered, 0.0, 0, 1, 1)
            times.append(round(k * DT, 9))
            stages.append(n)
            event = False
        schedule.advance()
        if (k + 1) % 10 == 0:  # a camera epoch at the end of this step
            event = any(abs((k + 1) * DT - t) < 1e-9 for t in trigger_epochs)
    return times, stages


def test_step_schedule_replans_between_camera_epochs():
    times, stages = replan_times(A35, trigger_epochs=(1.0,))
    assert times == pytest.approx([0.0, 0.7, 1.0, 1.3, 2.0, 2.7])
    assert stages == [7, 7, 3, 7, 7, 7]


def test_stage_rounding_replans_only_at_the_planners_samples():
    # T_c = 0.7 s is 1.4 stages: nearest 1 stage, up 2; a triggered 0.3 s is 0.6: one stage either way
    nearest = replan_times(A35, ScheduleOptions(control_rounding="stage-nearest"), trigger_epochs=(1.0,))
    assert nearest == ([0.0, 0.5, 1.0, 1.5, 2.0, 2.5], [7, 7, 3, 7, 7, 7])
    up = replan_times(A35, ScheduleOptions(control_rounding="stage-up"), trigger_epochs=(1.0,))
    assert up == ([0.0, 1.0, 1.5, 2.5], [7, 3, 7, 7])  # at 1.0 s the control horizon ends and the trigger comes
    for times, _ in (nearest, up):
        assert all(abs(t / TS - round(t / TS)) < 1e-9 for t in times)


def test_short_under_stage_rounding_replans_every_sample():
    times, stages = replan_times(TABLE2["Short"], ScheduleOptions(control_rounding="stage-nearest"), duration=2.0)
    assert times == pytest.approx([0.0, 0.5, 1.0, 1.5]) and set(stages) == {3}


def test_trigger_that_keeps_the_control_horizon_clock():
    times, stages = replan_times(A35, replace(STEP, trigger_clock="keep"), trigger_epochs=(1.0,))
    # the trigger at 1.0 s changes the plan, not the end of the control horizon begun at 0.7 s
    assert times == pytest.approx([0.0, 0.7, 1.0, 1.4, 2.1, 2.8])
    assert stages == [7, 7, 3, 7, 7, 7]


def test_fixed_settings_may_ignore_triggers():
    replan = replan_times(TABLE2["Short"], trigger_epochs=(1.0,), duration=1.5)[0]
    assert replan == pytest.approx([0.0, 0.3, 0.6, 0.9, 1.0, 1.3])
    ignore = replan_times(TABLE2["Short"], replace(STEP, fixed_triggers="ignore"), trigger_epochs=(1.0,), duration=1.5)[0]
    assert ignore == pytest.approx([0.0, 0.3, 0.6, 0.9, 1.2])
    # an adaptive setting still re-plans short on a trigger
    adapt0 = replan_times(TABLE2["Adapt0"], replace(STEP, fixed_triggers="ignore"), trigger_epochs=(0.5,), duration=1.5)
    assert adapt0 == ([0.0, 0.5, 0.8], [10, 3, 10])
    assert TABLE2["Short"].fixed and TABLE2["Long"].fixed and not any(TABLE2[a].fixed for a in ("Adapt0", "Adapt1", "Adapt3"))


def test_eq34_as_printed_makes_every_adaptive_setting_long():
    printed = replace(STEP, eq34="as-printed")
    for name in ("Adapt0", "Adapt1", "Adapt2", "Adapt3"):
        for rate in (0.0, -1.0, -100.0):
            assert set(replan_times(TABLE2[name], printed, trigger_epochs=(0.5, 1.5), rate=rate)[1]) == {10}
    assert set(replan_times(TABLE2["Short"], printed, trigger_epochs=(0.5,))[1]) == {3}
    # printed: max(w1 r/u_eff, w2 r/u_hat); w2 r/u_hat after a new landmark ("w2 defines the minimum")
    s = HorizonSetting("x", 2.0, 0.5, -1.0)
    assert planning_horizon(s, R, U, 20.0, False, printed=True) == pytest.approx(max(2.0 * R / 20.0, 0.5 * R / U))
    assert planning_horizon(s, R, U, 20.0, True, printed=True) == pytest.approx(0.5 * R / U)


def test_plan_made_between_samples_ends_its_control_horizon_on_one():
    schedule = ReplanSchedule(TABLE2["Long"], R, TS, DT, options=ScheduleOptions())
    schedule.replanned(12.15, 10, False, 0.0, 0, 1, 1)  # 3 steps past the sample at 12.0 s
    assert schedule.steps_left == 17  # 2 stages from 12.0 s: the next re-plan at 13.0 s
    short = ReplanSchedule(TABLE2["Short"], R, TS, DT, options=ScheduleOptions())
    short.replanned(12.45, 3, False, 0.0, 0, 1, 1)
    assert short.steps_left == 1  # to the sample at 12.5 s, one step later


def test_control_steps_by_stage():
    assert control_steps(1.5, DT, 0.2, "stage-nearest", TS) == 10  # 0.6 stages -> 1
    assert control_steps(3.0, DT, 0.2, "stage-nearest", TS) == 10  # 1.2 -> 1
    assert control_steps(3.0, DT, 0.2, "stage-up", TS) == 20  # 1.2 -> 2
    assert control_steps(3.75, DT, 0.2, "stage-nearest", TS) == 20  # 1.5 -> 2 (half up, not to even)
    assert control_steps(5.0, DT, 0.2, "stage-up", TS) == 20  # exactly 2 stages stay 2
    with pytest.raises(ValueError, match="rounding"):
        control_steps(5.0, DT, 0.2, "stage", TS)
    with pytest.raises(ValueError, match="trigger_clock"):
        ScheduleOptions(trigger_clock="sometimes")


def test_default_schedule_replans_at_the_planners_samples():
    assert ScheduleOptions() == ScheduleOptions(control_rounding="stage-nearest")
    assert resolve_params("nav-fixed", {})["control_horizon_rounding"] == "stage-nearest"
    times, _ = replan_times(A35, ScheduleOptions(), trigger_epochs=(1.0,))
    assert times == pytest.approx([0.0, 0.5, 1.0, 1.5, 2.0, 2.5])


def test_schedule_parameters_declared_and_checked():
    for scenario in ("nav-fixed", "nav-mahalanobis", "nav-info", "exploration", "intercept"):
        for key in ("control_horizon_rounding", "trigger_clock", "fixed_horizon_triggers", "replan_trigger",
                    "uncertainty_rate_landmarks", "eq34_form"):
            assert key in PARAMS[scenario]
    with pytest.raises(ValueError, match="replan_trigger"):
        resolve_params("nav-fixed", {"replan_trigger": "sometimes"})


def _loop(trees, options, setting="Adapt1"):
    leg = Leg("test", (200.0, 0.0), time_limit_s=20.0, goal_radius=4.0)
    config = LoopConfig(legs=(leg,), start_pose=(0.0, 0.0, 0.0), setting=TABLE2[setting], weights=Weights(),
                        schedule=options)
    loop = ClosedLoop(config, GroundTruth(np.asarray(trees, dtype=float)), seed_streams("schedule-test", 0))
    schedule = ReplanSchedule(config.setting, R, TS, DT)
    schedule.replanned(0.0, 3, False, 0.0, 0, 0, 0)
    return loop, leg, schedule


def _epoch(loop, leg, schedule, turn_rate):
    tally = np.array([0.0, np.inf, 0.0, 0.0, 0.0, 0.0])
    schedule.plan_age = 0.0
    loop._fly(loop.vision_every, np.array([turn_rate]), schedule, loop._goal(leg), leg, tally)
    return loop._vision()


def test_trigger_on_a_tree_entering_the_view_again():
    turns = [0.0, 1.0, 1.0, -1.0, -1.0, -1.0]  # left out of the 100 deg view, then back
    got = {}
    for trigger in ("new-landmark", "enters-view"):
        loop, leg, schedule = _loop([[50.0, 0.0]], ScheduleOptions(trigger=trigger))
        got[trigger], visible = [], []
        for u2 in turns:
            got[trigger].append(_epoch(loop, leg, schedule, u2).tolist())
            visible.append(bool(len(loop.in_view)))
        entered = [v and not (i and visible[i - 1]) for i, v in enumerate(visible)]
        assert sum(entered) >= 2  # first sight and a re-entry: the sequence tests something
        expect = [[0] if e else [] for e in entered] if trigger == "enters-view" else [[0]] + [[]] * (len(turns) - 1)
        assert got[trigger] == expect


def test_uncertainty_rate_over_mapped_landmarks():
    # tree 1 is in view at the first two epochs (x = 5, 10 m: bearing 42, 47 deg) and out at the
    # third (53 deg); the rate counts the trees seen at both epochs of the difference, the new ones not
    trees = [[30.0, 0.0], [36.0, 28.0]]
    for landmarks in ("in-view", "mapped"):
        loop, leg, schedule = _loop(trees, ScheduleOptions(rate_landmarks=landmarks))
        _epoch(loop, leg, schedule, 0.0)
        _epoch(loop, leg, schedule, 0.0)
        assert sorted(loop.in_view.tolist()) == [0, 1]
        before = np.sqrt(np.trace(loop.slam.p_rel([0, 1]), axis1=1, axis2=2))
        _epoch(loop, leg, schedule, 0.0)
        assert loop.in_view.tolist() == [0]
        after = np.sqrt(np.trace(loop.slam.p_rel([0, 1]), axis1=1, axis2=2))
        change = (after - before) / TS
        expect = change[0] if landmarks == "in-view" else change.mean()
        assert loop.rate.rate == pytest.approx(expect, rel=1e-9)
    assert change[1] != pytest.approx(change[0])  # the two averages differ here


def test_stage_rounding_in_a_run_replans_at_samples_only():
    def times(rounding):  # both legs: the return leg begins where the outbound one reached its goal
        params = {"control_horizon_rounding": rounding}
        trace = run_scenario("nav-fixed", "Adapt0", 0, params, record=True).trace
        steps, legs = np.asarray(trace["t"]), np.asarray(trace["leg"])
        starts = [steps[legs == leg][0] - DT for leg in np.unique(legs)]  # the first plan of a leg: when it begins
        assert starts[1] / TS % 1 > 1e-3  # the outbound leg ended between samples
        at = np.asarray(trace["replan_t"])
        return at[np.all(np.abs(at[:, None] - np.asarray(starts)[None, :]) > 1e-6, axis=1)]

    for rounding in ("stage-nearest", "stage-up"):
        at = times(rounding)
        assert len(at) > 5
        np.testing.assert_allclose(at / TS, np.round(at / TS), atol=1e-6)
    steps = times("step")
    assert np.any(np.abs(steps / TS - np.round(steps / TS)) > 1e-3)  # 20 Hz steps: re-plans between samples
