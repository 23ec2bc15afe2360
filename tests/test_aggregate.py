"""Aggregation: tidy frames, bootstrap intervals and Tables 2, 4, 6 from small synthetic results.

The results are built in the tests (known means, known pairing) so each statistic has an
independent expected value; they test the aggregation code, not the simulation.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from arhc.report import aggregate
from arhc.report.aggregate import Bootstrap

SETTINGS = ("Short", "Long", "Adapt0", "Adapt1", "Adapt2", "Adapt3")
WEIGHTS = {"w_u0": 0.5, "w_nav0": 0.0037, "w_goal": 0.0037, "w_safe": 1e10, "w_info0": 0.0}
#: Effective parameters per setting, as ``params.json`` records them (horizon presets only).
W3 = {"Short": 0.0, "Long": 0.0, "Adapt0": 0.0, "Adapt1": -0.1, "Adapt2": -1.0, "Adapt3": -10.0}
PARAMS = {
    s: {"weights": WEIGHTS, "horizon": {"w1": 0.3, "w2": 1.0, "w3": W3[s]}, "start_m": [0.0, -15.0], "goal_m": [270.0, 0.0],
        "goal_radius_m": 4.0, "vehicle": {"speed_mps": 10.0, "dt_s": 0.05}}
    for s in SETTINGS
}


def nav_result(setting: str, seed: int, cost_there: float, cost_back: float, comp_there: float, comp_back: float) -> dict:
    def leg(name: str, cost: float, comp: float) -> dict:
        return {"name": name, "cost": cost, "comp_s": comp, "replans": 10, "reached": True, "collisions": 0,
                "min_clearance_m": 2.0, "sim_time_s": 30.0, "mean_horizon_s": 3.0, "fallbacks": 0}

    return {
        "scenario": "nav-fixed", "setting": setting, "seed": seed, "params": {"weights": dict(WEIGHTS), "n_trees": 100},
        "legs": [leg("there", cost_there, comp_there), leg("back", cost_back, comp_back)],
        "comp_s": comp_there + comp_back, "wall_s": 1.0, "versions": {"arhc": "test"},
    }


@pytest.fixture
def nav_frame() -> pd.DataFrame:
    """Setting i, seed s: cost_there = 1000 (i + 1) + s, comp = (i + 1) (s + 1)."""
    results = [
        nav_result(setting, seed, 1000.0 * (i + 1) + seed, 2000.0 * (i + 1) + seed, (i + 1) * (seed + 1.0), 2 * (i + 1) * (seed + 1.0))
        for i, setting in enumerate(SETTINGS)
        for seed in range(5)
    ]
    return aggregate.legs_frame(results)


def test_legs_frame_is_tidy(nav_frame: pd.DataFrame) -> None:
    assert len(nav_frame) == len(SETTINGS) * 5 * 2
    assert {"scenario", "setting", "seed", "leg", "cost", "comp_s", "run_comp_s", "wall_s"} <= set(nav_frame.columns)
    row = nav_frame[(nav_frame.setting == "Long") & (nav_frame.seed == 3) & (nav_frame.leg == "back")].iloc[0]
    assert row.cost == 4003.0 and row.comp_s == 16.0 and row.run_comp_s == 8.0 + 16.0


def test_null_becomes_nan() -> None:
    result = nav_result("Short", 0, 1.0, 2.0, 1.0, 1.0)
    result["legs"][0]["min_clearance_m"] = None
    frame = aggregate.legs_frame([result])
    assert math.isnan(frame.loc[frame.leg == "there", "min_clearance_m"].iloc[0])


def test_effective_params_must_agree_over_seeds() -> None:
    a, b = nav_result("Short", 0, 1, 1, 1, 1), nav_result("Short", 1, 1, 1, 1, 1)
    assert aggregate.effective_params([a, b]) == {"Short": a["params"]}
    b["params"] = {**b["params"], "n_trees": 50}
    with pytest.raises(ValueError, match="Short.*seed 1"):
        aggregate.effective_params([a, b])


def test_bootstrap_mean_interval_covers_and_is_reproducible() -> None:
    x = np.random.default_rng(1).normal(10.0, 2.0, size=400)
    boot = Bootstrap(resamples=2000, confidence=0.95, seed=7)
    mean, low, high = boot.mean(x)
    assert mean == pytest.approx(x.mean())
    # the percentile interval of a mean is close to mean +- 1.96 s / sqrt(n)
    half = 1.96 * x.std(ddof=1) / math.sqrt(len(x))
    assert low == pytest.approx(mean - half, rel=0.02) and high == pytest.approx(mean + half, rel=0.02)
    assert boot.mean(x) == (mean, low, high)


def test_bootstrap_ratio_is_paired() -> None:
    """A numerator that is exactly twice its denominator row by row has ratio 2 in every resample."""
    d = np.random.default_rng(2).uniform(1, 5, size=50)
    estimate, low, high = Bootstrap(resamples=500).ratio_of_means(2 * d, d)
    assert estimate == pytest.approx(2.0) and low == pytest.approx(2.0) and high == pytest.approx(2.0)


def test_bootstrap_drops_nan_rows() -> None:
    estimate, _, _ = Bootstrap(resamples=100).mean([1.0, np.nan, 3.0])
    assert estimate == 2.0
    assert all(math.isnan(v) for v in Bootstrap(resamples=100).mean([np.nan]))


def test_table2_means_ratios_and_paper_values(nav_frame: pd.DataFrame) -> None:
    paper = {s: {"w1": 0.3, "w2": 1.0, "w3": 0.0, "cost_there": 1.0, "comp_there": 10.0 * (i + 1), "cost_back": 1.0, "comp_back": 5.0}
             for i, s in enumerate(SETTINGS)}
    cells = aggregate.table2(nav_frame, PARAMS, paper, Bootstrap(resamples=300)).set_index(["row", "column"])
    # cost_there of setting i is 1000 (i + 1) + mean(seed) = 1000 (i + 1) + 2
    assert cells.loc[("Adapt1", "cost_there"), "value"] == pytest.approx(4002.0)
    assert cells.loc[("Adapt1", "cost_there"), "median"] == pytest.approx(4002.0)
    assert cells.loc[("Adapt1", "cost_there"), "n"] == 5
    # comp of setting i is (i + 1) (s + 1): the ratio of means to Short is i + 1 exactly
    assert cells.loc[("Long", "comp_there_ratio"), "value"] == pytest.approx(2.0)
    assert cells.loc[("Long", "comp_there_ratio"), "ci_low"] == pytest.approx(2.0)
    assert cells.loc[("Long", "comp_there_ratio"), "paper"] == pytest.approx(2.0)
    assert ("Short", "comp_there_ratio") not in cells.index
    assert cells.loc[("Adapt3", "w3"), "value"] == -10.0  # the Table 2 preset the runs used
    lo, hi = cells.loc[("Adapt1", "cost_there"), ["ci_low", "ci_high"]]
    assert 4000.0 <= lo < 4002.0 < hi <= 4004.0


def test_table2_rejects_a_setting_the_paper_lacks(nav_frame: pd.DataFrame) -> None:
    paper = {s: {} for s in SETTINGS if s != "Adapt3"}
    with pytest.raises(ValueError, match="Adapt3"):
        aggregate.table2(nav_frame, PARAMS, paper, Bootstrap(resamples=100))


def test_table4_pairs_scenarios(nav_frame: pd.DataFrame) -> None:
    with_info = nav_frame.assign(cost=nav_frame.cost + 10.0, scenario="nav-info")
    paper = {s: {"with_info_there": 1, "with_info_back": 2, "without_info_there": 3, "without_info_back": 4} for s in SETTINGS}
    cells = aggregate.table4(with_info, nav_frame, PARAMS, paper, Bootstrap(resamples=100)).set_index(["row", "column"])
    assert cells.loc[("Short", "with_info_there"), "value"] - cells.loc[("Short", "without_info_there"), "value"] == pytest.approx(10.0)
    assert cells.loc[("Long", "without_info_back"), "paper"] == 4


def test_table6_from_run_level_metrics() -> None:
    results = [
        {"scenario": "intercept", "setting": case, "seed": seed, "params": {},
         "legs": [{"name": "intercept", "cost": 0.0, "comp_s": 0.1}], "comp_s": 0.1, "wall_s": 0.2,
         "cap_m": float(k + seed), "trace_P_final_m2": 10.0 * (k + 1)}
        for k, case in enumerate(("Case1", "Case2", "Case3", "Case4"))
        for seed in range(3)
    ]
    paper = {c: {"W_info0": 2e-5, "W_nav0": 0.0, "cap_m": 1.0, "trace_P_final_m2": 1.0} for c in ("Case1", "Case2", "Case3", "Case4")}
    params = {c: {"weights": {"w_info0": 2e-5, "w_nav0": w_nav0}} for c, w_nav0 in zip(paper, (0.0, 3.7e-7, 3.7e-5, 3.7e-3))}
    cells = aggregate.table6(aggregate.legs_frame(results), params, paper, Bootstrap(resamples=100)).set_index(["row", "column"])
    assert cells.loc[("Case3", "cap_m"), "value"] == pytest.approx(3.0)  # 2 + mean(0, 1, 2)
    assert cells.loc[("Case2", "trace_P_final_m2"), "std"] == 0.0
    assert cells.loc[("Case4", "W_nav0"), "value"] == pytest.approx(3.7e-3)


def test_weights_table_requires_identical_weights() -> None:
    paper = {"weights": {"W_u0": 0.5, "W_nav0": 0.0037, "W_goal": 0.0037, "W_safe": 1e10, "W_info0": 0.0}}
    cells = aggregate.weights_table("table1", {"Short": {"weights": WEIGHTS}, "Long": {"weights": WEIGHTS}}, paper)
    assert dict(zip(cells.column, cells.value)) == {"W_u0": 0.5, "W_nav0": 0.0037, "W_goal": 0.0037, "W_safe": 1e10, "W_info0": 0.0}
    with pytest.raises(ValueError, match="different weights"):
        aggregate.weights_table("table1", {"Short": {"weights": WEIGHTS}, "Long": {"weights": {**WEIGHTS, "w_u0": 1.0}}}, paper)


def test_summary_and_markdown(nav_frame: pd.DataFrame) -> None:
    summary = aggregate.summary_table(nav_frame, Bootstrap(resamples=100))
    row = summary[(summary.setting == "Short") & (summary.leg == "there") & (summary.metric == "cost")].iloc[0]
    assert row["n"] == 5 and row["mean"] == 1002.0 and row["min"] == 1000.0 and row["max"] == 1004.0
    text = aggregate.summary_markdown(summary)
    assert text.count("\n") == 2 + len(SETTINGS) * 2
    cells = aggregate.table2(nav_frame, PARAMS, {s: {"w1": 0, "w2": 0, "w3": 0, "cost_there": 1, "comp_there": 1, "cost_back": 1, "comp_back": 1} for s in SETTINGS}, Bootstrap(resamples=100))
    md = aggregate.cells_markdown(cells)
    assert md.splitlines()[0] == "| row | column | ours (mean) | 95 % CI of the mean | median | paper |"
    assert len(md.splitlines()) == 2 + len(cells)  # one line per cell
    (line,) = [line for line in md.splitlines() if line.startswith("| Adapt1 | cost_there |")]
    assert line.split(" | ")[2:] == ["4,002", line.split(" | ")[3], "4,002", "1 |"] and line.split(" | ")[3].startswith("[")


def test_write_table_is_atomic_and_complete(tmp_path, nav_frame: pd.DataFrame) -> None:
    paper = {s: {"w1": 0, "w2": 0, "w3": 0, "cost_there": 1, "comp_there": 1, "cost_back": 1, "comp_back": 1} for s in SETTINGS}
    cells = aggregate.table2(nav_frame, PARAMS, paper, Bootstrap(resamples=100))
    aggregate.write_table(cells, tmp_path / "t.csv", tmp_path / "t.md")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.csv", "t.md"]  # no temporary left behind
    back = pd.read_csv(tmp_path / "t.csv")
    assert len(back) == len(cells) and list(back.columns) == aggregate.CELL_COLUMNS


def test_fallback_rate_is_fallbacks_over_replans_of_all_runs(nav_frame: pd.DataFrame) -> None:
    frame = nav_frame.copy()
    frame["fallbacks"] = frame["seed"]  # seeds 0-4 over 10 re-plans each: 10 / 50 = 0.2
    summary = aggregate.summary_table(frame, Bootstrap(resamples=100))
    row = summary[(summary.setting == "Long") & (summary.leg == "there") & (summary.metric == "fallback_rate")].iloc[0]
    assert row["mean"] == pytest.approx(0.2) and row["ci_low"] <= 0.2 <= row["ci_high"]
    (line,) = [line for line in aggregate.summary_markdown(summary).splitlines() if line.startswith("| Long | there")]
    assert f"| {aggregate.format_number(0.2)} |" in line


def test_rows_differing_from_the_committed_run_ignore_timing_only(nav_frame: pd.DataFrame) -> None:
    subset = nav_frame[nav_frame["seed"] < 2].copy()
    assert aggregate.rows_differing_from(subset, nav_frame) == (len(subset), [])
    subset["comp_s"] += 1.0  # timing: machine-dependent
    subset["wall_s"] += 1.0
    assert aggregate.rows_differing_from(subset, nav_frame)[1] == []
    subset.loc[subset.index[0], "cost"] += 1e-9  # a result: must be the same bits
    (difference,) = aggregate.rows_differing_from(subset, nav_frame)[1]
    assert "cost" in difference
    extra = subset.assign(seed=subset["seed"] + 100)
    assert all("not in the committed" in d for d in aggregate.rows_differing_from(extra, nav_frame)[1])


def test_a_cell_over_legs_not_all_reached_says_so(nav_frame: pd.DataFrame) -> None:
    """Table 4's cost of a setting with one of five return legs at its time limit carries the
    fraction reached (4 / 5) and shows it beside its value; a cell whose legs all reached shows none."""
    timed_out = (nav_frame["setting"] == "Long") & (nav_frame["leg"] == "back") & (nav_frame["seed"] == 3)
    frame = nav_frame.assign(reached=np.where(timed_out, 0.0, 1.0))
    paper = {s: {"with_info_there": 1, "with_info_back": 2, "without_info_there": 3, "without_info_back": 4} for s in SETTINGS}
    cells = aggregate.table4(frame.assign(scenario="nav-info"), frame, PARAMS, paper, Bootstrap(resamples=100))
    by = cells.set_index(["row", "column"])
    assert by.loc[("Long", "without_info_back"), "reached"] == pytest.approx(0.8)
    assert by.loc[("Long", "without_info_there"), "reached"] == 1.0
    text = aggregate.cells_markdown(cells)
    assert "(legs reached 80 %)" in text and text.count("legs reached") == 2  # with and without info, Long back
    assert aggregate.with_reached({"value": 1.0, "reached": 199 / 200}) == "1 (legs reached 99.5 %)"  # floored, never "100 %"
