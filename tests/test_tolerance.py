"""Tolerance check: cells inside pass, cells outside fail by name, nothing passes by omission."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pandas as pd
import pytest
import yaml

from arhc.report import tolerance
from arhc.report.tolerance import Tolerance

ROOT = Path(__file__).resolve().parents[1]
PAPER = {"table2": {"Short": {"cost_there": 100.0, "comp_there": 10.0}, "Long": {"cost_there": 100.0, "comp_there": 40.0}}}
TOLERANCES = {
    "table2": {
        "cost_there": {"kind": "relative", "cells": {"Short": 0.05, "Long": 0.05}, "reason": "physics"},
        "comp_there": {"kind": "not_compared", "cells": ["Short", "Long"], "reason": "Matlab seconds"},
        "comp_there_ratio": {"kind": "factor", "cells": {"Long": 2.0}, "reason": "optimiser"},
    }
}


BANDS = {"table2.Short.comp_there": (0.05, 0.2), "table2.Long.comp_there": (0.1, 0.5)}


def cells(**values: float) -> pd.DataFrame:
    """Table 2 cells named row__column with a regenerated value."""
    rows = []
    for key, value in values.items():
        row, column = key.split("__")
        paper = PAPER["table2"][row][column] if column in PAPER["table2"][row] else 4.0
        rows.append({"table": "table2", "row": row, "column": column, "value": value, "paper": paper})
    return pd.DataFrame(rows)


@pytest.mark.parametrize(
    ("kind", "tol", "ours", "paper", "expected"),
    [
        ("relative", 0.05, 104.9, 100.0, True),
        ("relative", 0.05, 105.1, 100.0, False),
        ("absolute", 5.0, 4.9, 0.0, True),
        ("absolute", 5.0, -5.1, 0.0, False),
        ("factor", 2.0, 1.9, 3.8, True),
        ("factor", 2.0, 1.8, 3.8, False),
        ("factor", 2.0, -1.0, 3.8, False),
        ("exact", 0.0, 0.0037, 0.0037, True),
        ("exact", 0.0, 0.0038, 0.0037, False),
        ("relative", 0.05, math.nan, 100.0, False),
        # std 10 over n = 200 runs: 3 standard errors of a difference of means = 3 * sqrt(2) * 10 / sqrt(200) = 3
        ("mc_error", 3.0, 102.9, 100.0, True),
        ("mc_error", 3.0, 96.9, 100.0, False),
    ],
)
def test_within(kind, tol, ours, paper, expected) -> None:
    assert Tolerance(kind, tol, "reason").within({"value": ours, "paper": paper, "std": 10.0, "n": 200}) is expected


def test_single_run_paper_value_within_our_per_seed_range() -> None:
    single = Tolerance("single_run", 0.0, "one run")
    assert single.within({"value": 1.0, "paper": 4.0, "p025": 0.1, "p975": 4.5})
    assert not single.within({"value": 1.0, "paper": 5.8, "p025": 0.1, "p975": 4.5})


def test_banded_cells_fail_outside_their_band_and_need_one() -> None:
    deviating = Tolerance("deviates", 0.0, "fails mc_error")
    assert deviating.within({"value": 49_000.0, "paper": 60_000.0}, band=(48_900.0, 49_100.0))
    assert not deviating.within({"value": 1e7, "paper": 60_000.0}, band=(48_900.0, 49_100.0))
    with pytest.raises(ValueError, match="regression band"):
        deviating.within({"value": 49_000.0, "paper": 60_000.0})


def test_a_cost_below_its_physical_bound_fails_whatever_the_tolerance() -> None:
    loose = Tolerance("relative", 0.5, "loose")
    assert loose.within({"value": 48_700.0, "paper": 49_600.0, "lower_bound": 48_600.0})
    assert not loose.within({"value": 48_500.0, "paper": 49_600.0, "lower_bound": 48_600.0})


def test_failing_cells_are_named() -> None:
    tolerances = tolerance.load_tolerances(TOLERANCES, PAPER)
    compared = tolerance.compare_cells(
        cells(Short__cost_there=103.0, Long__cost_there=120.0, Short__comp_there=0.1, Long__comp_there_ratio=9.0), tolerances,
        BANDS,
    )
    failing = tolerance.failing_cells(compared)
    # the CPU-second ratio is outside its factor too, but timing never fails the check
    assert not compared.set_index("cell").loc["table2.Long.comp_there_ratio", "passed"]
    assert [f.split(":")[0] for f in failing] == ["table2.Long.cost_there"]
    assert "paper 100" in failing[0] and "relative 0.05" in failing[0]


def test_failing_survives_a_csv_round_trip(tmp_path) -> None:
    compared = tolerance.compare_cells(cells(Short__cost_there=200.0, Short__comp_there=0.1), tolerance.load_tolerances(TOLERANCES, PAPER), BANDS)
    compared.to_csv(tmp_path / "c.csv", index=False)
    assert tolerance.failing_cells(pd.read_csv(tmp_path / "c.csv")) == tolerance.failing_cells(compared)
    assert len(tolerance.failing_cells(compared)) == 1


def test_cell_without_tolerance_is_an_error() -> None:
    paper = {"table2": {**PAPER["table2"], "Adapt1": {"cost_there": 1.0}}}
    with pytest.raises(ValueError, match="table2.Adapt1.cost_there"):
        tolerance.compare_cells(cells(Short__cost_there=1.0).assign(row="Adapt1"), tolerance.load_tolerances(TOLERANCES, paper), BANDS)


def test_tolerance_for_unknown_cell_is_an_error() -> None:
    bad = {"table2": {"cost_thre": {"kind": "relative", "cells": {"Short": 0.1}, "reason": "typo"}}}
    with pytest.raises(ValueError, match="table2.Short.cost_thre"):
        tolerance.load_tolerances(bad, PAPER)
    with pytest.raises(ValueError, match="reason"):
        tolerance.load_tolerances({"table2": {"cost_there": {"kind": "relative", "cells": {"Short": 0.1}}}}, PAPER)
    with pytest.raises(ValueError, match="kind"):
        tolerance.load_tolerances({"table2": {"cost_there": {"kind": "close", "cells": {"Short": 0.1}, "reason": "r"}}}, PAPER)


def test_project_tolerances_cover_every_paper_cell() -> None:
    """config/tolerances.yaml names a tolerance (with a reason) for every cell of Tables 1-6."""
    paper = yaml.safe_load((ROOT / "config/paper_values.yaml").read_text())
    tolerances = tolerance.load_tolerances(ROOT / "config/tolerances.yaml", paper)
    every_cell = {tolerance.cell_name(t, r, c) for t, rows in paper.items() for r, cols in rows.items() for c in cols}
    assert every_cell <= set(tolerances)
    assert all(t.reason for t in tolerances.values())


def test_reruns_ignore_timing_only(tmp_path) -> None:
    leg = {"name": "there", "cost": 5.0, "comp_s": 0.5, "evaluations": 40, "optimiser_evaluations": 9, "stage_evaluations": 400, "replans": 3, "fallbacks": 0, "reached": True,
           "collisions": 0, "min_clearance_m": 2.0, "sim_time_s": 30.0, "mean_horizon_s": 2.0}
    base = {"scenario": "nav-fixed", "setting": "Long", "seed": 1, "params": {}, "versions": {},
            "comp_s": 1.0, "wall_s": 2.0, "legs": [leg]}
    same = {**base, "comp_s": 9.0, "wall_s": 9.0, "legs": [{**leg, "comp_s": 7.0}]}
    other = {**base, "legs": [{**leg, "cost": 5.5}]}
    for name, obj in (("base", base), ("same", same), ("other", other)):
        (tmp_path / f"{name}.json").write_text(json.dumps(obj))
    frame = tolerance.compare_reruns([(tmp_path / "same.json", tmp_path / "base.json"), (tmp_path / "other.json", tmp_path / "base.json")])
    assert list(frame["identical"]) == [True, False]
    (failure,) = tolerance.failing_reruns(frame)
    assert "legs[0].cost" in failure


def test_check_message_gives_the_counts_by_kind_and_each_failing_cell() -> None:
    compared = tolerance.compare_cells(
        cells(Short__cost_there=103.0, Long__cost_there=150.0, Short__comp_there=0.1, Long__comp_there=0.2, Long__comp_there_ratio=3.0),
        tolerance.load_tolerances(TOLERANCES, PAPER), BANDS,
    )
    reruns = pd.DataFrame([{"rerun": "r.json", "batch": "b.json", "identical": True, "difference": ""}])
    message = tolerance.check_message(compared, reruns)
    first, *failing = message.splitlines()
    assert first.startswith("check FAILED: 1 item(s) outside tolerance")
    # the three CPU-second cells are counted apart: shown as timing, never judged
    assert "2 table cells with a paper value: 2 compared with it within their tolerance (relative 2)" in first
    assert "0 do not reproduce it (deviates) and 0 are not comparable (not_compared)" in first and "1 fail;" in first
    assert "3 more are CPU seconds, shown as timing and never judged" in first
    assert "1 of 1 traced re-runs reproduce" in first
    assert failing == ["  table2.Long.cost_there: ours 150, paper 100 (relative 0.05)"]
    passing = tolerance.check_message(compared[compared["passed"]], reruns)
    assert passing.startswith("check passed.") and "0 fail;" in passing and len(passing.splitlines()) == 1


COMMITTED_TABLES = [ROOT / "report" / "tables" / f"table{n}.csv" for n in range(1, 7)]


@pytest.fixture(scope="module")
def committed_cells() -> pd.DataFrame:
    return pd.concat([pd.read_csv(path) for path in COMMITTED_TABLES], ignore_index=True)


def project_compare(cells: pd.DataFrame) -> pd.DataFrame:
    return tolerance.compare_cells(
        cells,
        tolerance.load_tolerances(ROOT / "config/tolerances.yaml", ROOT / "config/paper_values.yaml"),
        tolerance.load_bands(ROOT / "config/regression_bands.yaml"),
    )


def test_every_compared_cell_fails_when_moved_far(committed_cells: pd.DataFrame) -> None:
    """Each cell with a paper value, moved alone to an absurd value, fails the check by name."""
    assert tolerance.failing_cells(project_compare(committed_cells)) == []
    compared = committed_cells[committed_cells["paper"].notna()]
    assert len(compared) > 100
    moved = ["value", "mean", "median", "ci_low", "ci_high", "p025", "p975"]
    for index in compared.index:
        cells = committed_cells.copy()
        cells.loc[index, moved] = cells.loc[index, moved] * 1e3 + 1e6  # the whole distribution moves
        name = tolerance.cell_name(*cells.loc[index, ["table", "row", "column"]])
        failing = tolerance.failing_cells(project_compare(cells))
        assert [f.split(":")[0] for f in failing] == [name]


def test_a_cell_over_legs_not_all_reached_is_never_within() -> None:
    """A timed-out leg's cost is the cost of its time limit: its cell is not within, whatever its value."""
    loose = Tolerance("relative", 0.5, "loose")
    assert loose.within({"value": 49_600.0, "paper": 49_600.0, "reached": 1.0})
    assert not loose.within({"value": 49_600.0, "paper": 49_600.0, "reached": 0.99})
    assert loose.within({"value": 49_600.0, "paper": 49_600.0})  # not over legs with a goal
