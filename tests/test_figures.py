"""Figure helpers and renderers on synthetic data: geometry against closed forms, confidence bars, legends, Figure 4's files."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from arhc.sim import bearings_only
from arhc.report.figures import common, cost_compute, fig04, fig05, fig12, fig13
from arhc.run_result import LegResult


def test_ellipse_axes_of_a_rotated_covariance() -> None:
    """cov = R diag(9, 1) R^T at 30 deg: 3-sigma axes 2*3*3 = 18 and 2*3*1 = 6, major axis at 30 deg."""
    a = np.radians(30.0)
    r = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    cov = r @ np.diag([9.0, 1.0]) @ r.T
    widths, heights, angles = common.ellipse_axes(cov[None], n_sigma=3.0)
    assert widths[0] == pytest.approx(18.0) and heights[0] == pytest.approx(6.0)
    assert np.mod(angles[0], 180.0) == pytest.approx(30.0)


def test_snapshot_times_and_last_index() -> None:
    t = np.arange(0.0, 10.05, 0.05)
    assert common.snapshot_times(t, [0.5, 1.0]) == pytest.approx([5.0, 10.0])
    assert common.last_index(np.array([0.0, 0.5, 1.0]), 0.7) == 1
    assert common.last_index(np.array([0.0, 0.5, 1.0]), 1.0) == 2
    assert common.last_index(np.array([0.5, 1.0]), 0.1) == 0
    with pytest.raises(ValueError, match="fractions"):
        common.snapshot_times(t, [0.0])


def test_cost_compute_bars_are_the_confidence_intervals_of_the_mean(tmp_path) -> None:
    rng = np.random.default_rng(0)
    rows = [
        {"scenario": "nav-fixed", "setting": s, "seed": seed, "leg": leg, "cost": rng.normal(5e4, 500), "stage_evaluations": int(rng.uniform(1e5, 2e5))}
        for s in ("Short", "Long") for leg in ("there", "back") for seed in range(10)
    ]
    frame = pd.DataFrame(rows)
    frame.to_csv(tmp_path / "legs.csv", index=False)
    fig = cost_compute.render(tmp_path / "legs.csv", title="Synthetic")
    assert fig.get_suptitle() == "Synthetic: mean with 95 % CI (filled), median (open)"
    outbound = fig.axes[0]
    short = frame[(frame.setting == "Short") & (frame.leg == "there")]
    container = outbound.containers[0]  # first setting drawn: Short
    (x_bar, y_bar) = [c.get_segments()[0] for c in container.lines[2]]
    assert x_bar[:, 0] == pytest.approx(cost_compute.BOOTSTRAP.mean(short.stage_evaluations)[1:])
    assert y_bar[:, 1] == pytest.approx(cost_compute.BOOTSTRAP.mean(short.cost)[1:])
    assert container.lines[0].get_color() == common.SETTING_COLORS["Short"]
    medians = [line for line in outbound.lines if line.get_markerfacecolor() == "none"]
    assert [line.get_color() for line in medians] == [common.SETTING_COLORS["Short"], common.SETTING_COLORS["Long"]]
    assert medians[0].get_xdata()[0] == pytest.approx(short.stage_evaluations.median())
    assert outbound.get_xlabel() == "planner work per leg [stage-evaluations]"  # a count, never CPU seconds
    assert medians[0].get_marker() == container.lines[0].get_marker() != medians[1].get_marker()
    legend = [text.get_text() for text in fig.legends[0].get_texts()]
    assert legend == ["Short", "Long", "mean, 95 % CI of the mean", "median"]  # the n is in each panel's title
    assert outbound.get_title() == "outbound, default reading, n = 10 seeds per setting"
    assert all(ax.get_legend() is None for ax in fig.axes)  # the legend covers no data
    common.save_figure(fig, tmp_path / "fig06.png", dpi=50)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig06.png", "legs.csv"]


def test_snapshot_figure_from_a_synthetic_trace(tmp_path) -> None:
    k, s = 200, 20
    t = np.arange(k) * 0.05
    pose = np.column_stack([10.0 * t, np.zeros(k), np.zeros(k)])
    arrays = {
        "t": t, "true_pose": pose, "est_pose": pose + 0.1, "leg": (t > 5).astype(int),
        "replan_t": t[::20], "replan_horizon_s": np.array([1.5, 3.0] * 5), "replan_plan": np.tile(pose[:7][None], (10, 1, 1)),
        "replan_new_landmark": np.array([True, False] * 5),
        "snap_t": t[::10], "lm_mean": np.full((s, 3, 2), 50.0), "lm_cov": np.tile(np.eye(2), (s, 3, 1, 1)),
        "trees": np.array([[50.0, 5.0], [60.0, -5.0], [70.0, 0.0]]),
    }
    np.savez(tmp_path / "run.npz", **arrays)
    params = {"start_m": [0.0, 0.0], "goal_m": [90.0, 0.0], "x_range_m": [0.0, 100.0], "y_range_m": [-50.0, 50.0],
              "horizon": {"name": "Adapt1", "w1": 0.3, "w2": 1.0, "w3": -0.1}, "vehicle": {"speed_mps": 10.0}}
    legs = [LegResult(name, 1.0, 0.0, 0, 0, 0, 0, 0, True, 0, 1.0, flown, 3.0).as_dict() for name, flown in (("there", 5.0), ("back", t[-1] - 5.0))]
    result = {"scenario": "nav-fixed", "setting": "Adapt1", "seed": 0, "params": params, "legs": legs, "comp_s": 0.0, "wall_s": 0.0, "versions": {}}
    (tmp_path / "run.json").write_text(json.dumps(result))
    fig = fig05.render([tmp_path / "run.npz"], [tmp_path / "run.json"], snapshots=[0.5, 1.0])
    *snapshots, strip = [ax for ax in fig.axes if ax.get_visible()]
    # half of 9.95 s is 4.975 s: the last sample before it is t[99] (outbound), the end t[199] (return)
    assert [ax.get_title() for ax in snapshots] == [f"t = {t[99]:.1f} s (there), T_h = 1.5 s", f"t = {t[199]:.1f} s (back), T_h = 3.0 s"]
    assert all((ax.get_xlabel(), ax.get_ylabel()) == ("x [m]", "y [m]") for ax in snapshots)
    assert all(ax.get_legend() is None for ax in snapshots) and len(fig.legends) == 1  # legend outside the panels
    # re-plans at t = 0, 1, ..., 9 s alternate new tree (1.5 s) / other (3.0 s); the return leg starts after 5 s
    assert strip.get_title() == ("planning horizon of every re-plan: there: 3 of 6 re-plans at a new tree, mean T_h 2.2 s; "
                                 "back (shaded): 2 of 4 re-plans at a new tree, mean T_h 2.2 s")


def test_figure4_is_drawn_from_the_example_files(tmp_path) -> None:
    data, cap_times = tmp_path / "out" / "fig04.csv", tmp_path / "out" / "fig04_cap.json"
    bearings_only.write_example(data, cap_times)
    pd.testing.assert_frame_equal(pd.read_csv(data), bearings_only.bot_example(), check_exact=False, rtol=1e-12)
    caps = bearings_only.read_cap_times(cap_times)
    assert set(caps) == {"single", "cooperative"} and caps["single"].tolist() == bearings_only.case_cap_times()["single"].tolist()
    assert sorted(p.name for p in data.parent.iterdir()) == ["fig04.csv", "fig04_cap.json"]  # no temp files left
    fig = fig04.render(data, cap_times)
    assert len([ax for ax in fig.axes if ax.get_visible()]) == 9  # 3 quantities x 3 criteria
    png = tmp_path / "fig04.png"
    common.save_figure(fig, png)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_arhc_fig4_writes_the_data_and_the_figure(tmp_path, capsys) -> None:
    from arhc.cli import main

    assert main(["fig4", "--out", str(tmp_path)]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig04.csv", "fig04.png", "fig04_cap.json"]


def test_cost_compute_draws_a_reading_as_a_second_row(tmp_path) -> None:
    rng = np.random.default_rng(1)
    rows = [
        {"scenario": "nav-info", "setting": s, "seed": seed, "leg": leg, "cost": rng.normal(6e4, 900), "stage_evaluations": int(rng.uniform(1e5, 2e5))}
        for s in ("Short", "Adapt1") for leg in ("there", "back") for seed in range(6)
    ]
    default = pd.DataFrame(rows)
    reading = default[default["seed"] < 3].assign(cost=lambda f: f["cost"] * 2)  # a reading runs the first seeds
    default.to_csv(tmp_path / "legs.csv", index=False)
    (tmp_path / "r" / "nav-info").mkdir(parents=True)
    reading.to_csv(tmp_path / "r" / "nav-info" / "legs.csv", index=False)
    fig = cost_compute.render(tmp_path / "legs.csv", "Synthetic", reading_legs=[tmp_path / "r/nav-info/legs.csv"], reading="range-gauss5")
    assert [ax.get_title() for ax in fig.axes] == [
        "outbound, default reading, n = 6 seeds per setting", "return, default reading, n = 6 seeds per setting",
        "outbound, reading range-gauss5, n = 3 seeds per setting", "return, reading range-gauss5, n = 3 seeds per setting",
    ]
    lower = fig.axes[2].containers[0].lines[0].get_ydata()[0]
    first = default[(default.setting == "Short") & (default.leg == "there") & (default.seed < 3)]
    assert lower == pytest.approx(2 * first.cost.mean())  # the second row draws the reading's legs
    tick = fig.axes[0].xaxis.get_major_formatter()(150000.0)
    assert tick == "150k"  # short tick labels: long counts ran into each other
    with_none = cost_compute.render(tmp_path / "legs.csv", "Synthetic", reading_legs=[])
    assert len(with_none.axes) == 2


def test_paired_difference_against_a_known_perturbation() -> None:
    """Costs 0.1 % higher on every leg, the same work on half: median and largest 1e-3, same work in 50 %."""
    legs = pd.DataFrame({"setting": "Short", "seed": [0, 1, 2, 3], "leg": "there", "cost": [10.0, 20.0, 30.0, 40.0],
                         "stage_evaluations": [5, 6, 7, 8]})
    without = legs.assign(cost=legs["cost"] / 1.001, stage_evaluations=[5, 6, 0, 0])
    assert cost_compute.paired_difference(legs, without) == (
        "final cost differs by a fraction 1e-03 (median; largest 1e-03) from the same 4 legs without information cost, same work in 50%"
    )
    with pytest.raises(ValueError, match="in common"):
        cost_compute.paired_difference(legs, without.assign(seed=9))


def test_cost_compute_titles_the_difference_from_the_scenario_without_information_cost(tmp_path) -> None:
    rows = [{"scenario": "nav-info", "setting": "Short", "seed": seed, "leg": leg, "cost": 100.0 + seed, "stage_evaluations": 10}
            for leg in ("there", "back") for seed in range(4)]
    pd.DataFrame(rows).to_csv(tmp_path / "legs.csv", index=False)
    pd.DataFrame(rows).to_csv(tmp_path / "without.csv", index=False)
    fig = cost_compute.render(tmp_path / "legs.csv", "Synthetic", without_info_legs=[tmp_path / "without.csv"])
    assert fig.get_suptitle().splitlines()[1] == (
        "default reading: final cost differs by a fraction 0e+00 (median; largest 0e+00) from the same 8 legs without "
        "information cost, same work in 100%"
    )


def standoff_run(tmp_path):
    """A synthetic standoff trace: the target at rest at the origin, aircraft 1 circling it at 50 m
    with its camera looking out for t < 2 s and at the target after (heading towards it), aircraft 2 far away."""
    t = np.arange(1, 101) * 0.05
    out_of_view = t < 2.0
    pose1 = np.column_stack([np.full(100, 50.0), np.zeros(100), np.where(out_of_view, 0.0, np.pi)])
    pose2 = np.column_stack([np.full(100, 1000.0), np.zeros(100), np.zeros(100)])
    arrays = {
        "t": t, "true_pose": pose1, "aircraft2_pose": pose2, "target_true": np.zeros((100, 2)),
        "snap_t": t[1::2], "info_cost": np.linspace(1e-6, 1e-8, 50), "horizon_s": np.full(50, 10.0),
        "target_cov": np.tile(np.eye(2), (50, 1, 1)),
        # re-plans: at the start (shortest), one 0.2 s after the target comes into view (shortest), one other
        "replan_t": np.array([0.05, 2.2, 3.0]), "replan_horizon_s": np.array([2.5, 2.5, 12.0]),
    }
    np.savez(tmp_path / "run.npz", **arrays)
    params = {"camera_range": 100.0, "speed": 20.0, "standoff_radius": 40.0, "horizon": {"name": "Adapt", "w1": 0.5333, "w2": 2.6667, "w3": -10.0}}
    legs = [LegResult("standoff", 1.0, 0.0, 0, 0, 0, 3, 0, True, 0, 50.0, float(t[-1]), 5.0).as_dict()]  # a complete result
    (tmp_path / "run.json").write_text(json.dumps({"scenario": "standoff", "setting": "Adapt", "seed": 0, "params": params,
                                                   "legs": legs, "comp_s": 0.0, "wall_s": 0.0, "versions": {}}))
    return [tmp_path / "run.npz"], [tmp_path / "run.json"]


def test_fig13_counts_the_short_replans_after_the_target_comes_into_view(tmp_path) -> None:
    fig = fig13.render(*standoff_run(tmp_path))
    title = fig.axes[0].get_title().splitlines()
    assert title[0] == "Cooperative standoff, seed 0: target in neither view 39% of the time (shaded)"  # 39 of 100 samples
    assert title[1] == "2 of 3 re-plans at the shortest horizon: 1 at most 0.5 s after the target came into a view, 1 others (t = 0.1 s)"
    assert fig.axes[1].get_ylabel() == "planning horizon T_h [s]" and fig.axes[1].get_xlabel() == "time [s]"
    assert len(fig.legends) == 1


def test_fig12_panels_have_one_size_axis_labels_and_a_legend_of_every_mark(tmp_path) -> None:
    fig = fig12.render(*standoff_run(tmp_path), snapshots=[0.3, 1.0])
    spans = {(round(np.ptp(ax.get_xlim()), 6), round(np.ptp(ax.get_ylim()), 6)) for ax in fig.axes if ax.get_visible()}
    assert len(spans) == 1  # every panel the same window
    assert all((ax.get_xlabel(), ax.get_ylabel()) == ("x [m]", "y [m]") for ax in fig.axes if ax.get_visible())
    labels = [text.get_text() for text in fig.legends[0].get_texts()]
    assert "standoff circle, 40 m" in labels and any(label.startswith("camera of aircraft 1 (100 m") for label in labels)
