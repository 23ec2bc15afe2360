"""The readings' closed-loop table (arhc.report.closed_loop) on hand-made legs."""

import pandas as pd
import pytest

from arhc.report.closed_loop import answer_markdown, closed_loop_markdown, closed_loop_rows
from arhc.sim.nees import chi2_interval


def _legs(scenario, reached, position, costs, seeds=(0, 1), settings=("Short", "Long")):
    rows = []
    for i, (setting, seed, leg) in enumerate((a, s, l) for a in settings for s in seeds for l in ("there", "back")):
        rows.append({"scenario": scenario, "setting": setting, "seed": seed, "leg": leg, "reached": reached[i],
                     "position_nees": position[i], "landmark_nees": 2.0, "cost": costs[i]})
    return pd.DataFrame(rows)


def test_rows_count_legs_reached_and_range_the_setting_means_over_the_interval():
    default = _legs("nav-info", [True] * 8, [1.0] * 4 + [3.0] * 4, [10.0, 20.0] * 4)
    wide = _legs("nav-info", [True, False] + [True] * 6, [1.0] * 4 + [9.0] * 4, [10.0, 100.0, 10.0, 20.0] * 2)
    other = _legs("standoff", [True] * 8, [1.0] * 8, [1.0] * 8)  # not a navigation mission: left out
    rows = closed_loop_rows({"wide": wide, "default": pd.concat([default, other])}, seeds=[0, 1])
    assert list(rows["reading"]) == ["default", "wide"]  # the default first
    low, high = chi2_interval(2, 2)
    wide_row = rows.iloc[1]
    assert (wide_row["legs"], wide_row["reached"], wide_row["seeds"], wide_row["settings"]) == (8, 7, 2, 2)
    assert (wide_row["position_nees_low"], wide_row["position_nees_high"]) == (1.0, 9.0)
    assert wide_row["position_nees_inside"] == int(low <= 1.0 <= high) + int(low <= 9.0 <= high)
    assert (wide_row["back_mean"], wide_row["back_median"], wide_row["back_max"]) == (60.0, 60.0, 100.0)
    text = "\n".join(closed_loop_markdown(rows))
    assert "| wide | nav-info | 2 | 7 of 8 ⚠ |" in text and "| default | nav-info | 2 | 8 of 8 |" in text
    assert f"[{low:.2f}, {high:.2f}] for 2 runs" in text and "1.00-9.00 (" in text


def test_rows_keep_only_the_seeds_asked_for():
    legs = _legs("nav-fixed", [True] * 8, [2.0] * 8, [1.0] * 8, seeds=(0, 5))
    rows = closed_loop_rows({"default": legs}, seeds=[0])
    assert rows.iloc[0]["legs"] == 4 and rows.iloc[0]["seeds"] == 1


def test_legs_simulated_before_the_nees_are_refused_with_the_reading_named():
    legs = _legs("nav-fixed", [True] * 8, [2.0] * 8, [1.0] * 8).drop(columns="landmark_nees")
    with pytest.raises(ValueError, match="reading 'range-gauss5'.*landmark_nees"):
        closed_loop_rows({"range-gauss5": legs}, seeds=[0, 1])


def test_the_answer_names_the_readings_short_of_their_goals_or_above_the_interval():
    good = _legs("nav-info", [True] * 8, [2.0] * 8, [1.0] * 8)
    lost = _legs("nav-info", [True] * 7 + [False], [2.0] * 4 + [9.0] * 4, [1.0] * 8)
    rows = closed_loop_rows({"default": good, "bearing-variance": lost}, seeds=[0, 1])
    text = answer_markdown(rows)
    assert "under the default and 1 alternative readings, 15 of 16 there-and-back legs reach their goal" in text
    assert "(not all under `bearing-variance` in nav-info (7 of 8))" in text
    assert "overconfident) in some setting: `bearing-variance` in nav-info (up to 9.00 and 2.00)" in text
    assert "not all" not in answer_markdown(closed_loop_rows({"default": good}, seeds=[0, 1]))
