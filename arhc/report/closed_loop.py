"""The closed loop under each reading: legs reached, estimate consistency (NEES) and leg costs.

Issue 28, point 3: in the regime the paper stresses (new obstacles highly uncertain) a reading
can only be judged by its costs once its legs reach their goals with a filter that knows its
error.  Every SLAM leg carries the NEES of its estimate averaged over its camera epochs
(``arhc.sim.nees``: vehicle position, 2 dof; mapped landmarks, 2 dof each, pooled).  Here, per
reading and scenario, on the reading's seeds:

* the legs that reached their goal, of all legs flown;
* per setting the mean position and landmark NEES over its legs, and how many settings lie in
  the two-sided 95 % chi-square interval of an average of ``N`` runs at one epoch,
  ``chi2(2 N) / N`` (``N`` seeds).  A leg's time average varies less than one epoch's value, so
  the interval is a wide yardstick: a setting outside it is inconsistent, one inside is not
  shown consistent;
* the mean, median and largest cost of each leg.

The default reading is the main grid on the same seeds.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from arhc.report.aggregate import read_frame
from arhc.report.statistics import format_number
from arhc.sim.nees import chi2_interval

#: Leg columns that carry the NEES (SLAM missions only).
NEES_COLUMNS = ("position_nees", "landmark_nees")
#: The missions shown: the there-and-back navigation, whose legs have a goal to reach.
NAVIGATION = ("nav-fixed", "nav-mahalanobis", "nav-info")
DEFAULT = "default"


def read_legs(default: Iterable[str | Path], readings: Iterable[str | Path]) -> dict[str, pd.DataFrame]:
    """The legs frames by reading: ``default`` the main grid's ``legs.csv`` files, ``readings``
    those under ``report/data/readings/<reading>/<scenario>/``, each checked when read."""
    by_reading: dict[str, list[pd.DataFrame]] = {DEFAULT: [read_frame(path) for path in default]}
    for path in readings:
        by_reading.setdefault(Path(path).parent.parent.name, []).append(read_frame(path))
    return {name: pd.concat(frames, ignore_index=True) for name, frames in by_reading.items() if frames}


def closed_loop_rows(legs: Mapping[str, pd.DataFrame], seeds: Sequence[int]) -> pd.DataFrame:
    """One row per (reading, navigation scenario), on those of ``seeds`` it flew.

    ``legs`` maps a reading's name (``default``: the main grid) to its legs frame (all its
    scenarios).  Columns: ``reading, scenario, seeds, legs, reached, settings``, for each NEES
    column ``<column>_low/_high`` (the range over settings of their means) and
    ``<column>_inside`` (settings inside the interval), ``interval_low/_high`` (of ``seeds``
    runs), and for each leg name ``<leg>_mean/_median/_max`` of the cost.
    """
    rows = []
    for reading, frame in legs.items():
        frame = frame[frame["seed"].isin(list(seeds)) & frame["scenario"].isin(NAVIGATION)]
        missing = [] if frame.empty else [c for c in NEES_COLUMNS if c not in frame.columns]
        if missing:
            raise ValueError(f"the legs of reading {reading!r} have no {', '.join(missing)}: simulated before the "
                             "NEES was recorded; re-simulate them (snakemake --forcerun simulate)")
        for scenario, group in frame.groupby("scenario", sort=True):
            by_setting = group.groupby("setting")[list(NEES_COLUMNS)].mean()
            runs = group["seed"].nunique()
            low, high = chi2_interval(2, runs)
            row = {"reading": reading, "scenario": scenario, "seeds": runs, "legs": len(group),
                   "reached": int(group["reached"].sum()), "settings": len(by_setting), "interval_low": low,
                   "interval_high": high}
            for column in NEES_COLUMNS:
                means = by_setting[column]
                row.update({f"{column}_low": means.min(), f"{column}_high": means.max(),
                            f"{column}_inside": int(means.between(low, high).sum())})
            for leg, costs in group.groupby("leg", sort=False)["cost"]:
                row.update({f"{leg}_mean": costs.mean(), f"{leg}_median": costs.median(), f"{leg}_max": costs.max()})
            rows.append(row)
    out = pd.DataFrame(rows)
    if out.empty:
        return out
    order = {name: i for i, name in enumerate([DEFAULT, *sorted(set(out["reading"]) - {DEFAULT})])}
    return out.sort_values(["scenario", "reading"], key=lambda c: c.map(order) if c.name == "reading" else c,
                           ignore_index=True)


def _range(row: Mapping, column: str) -> str:
    low, high = row[f"{column}_low"], row[f"{column}_high"]
    span = f"{low:.2f}" if round(low, 2) == round(high, 2) else f"{low:.2f}-{high:.2f}"
    return f"{span} ({row[f'{column}_inside']}/{row['settings']} inside)"


def _costs(row: Mapping, leg: str) -> str:
    if f"{leg}_mean" not in row or pd.isna(row[f"{leg}_mean"]):
        return "–"
    mean, median, largest = (format_number(row[f"{leg}_{stat}"]) for stat in ("mean", "median", "max"))
    return f"{mean} ({median}, {largest})"


def closed_loop_markdown(rows: pd.DataFrame) -> list[str]:
    """The section of report/readings.md drawn from :func:`closed_loop_rows`."""
    if rows.empty:
        return []
    intervals = "; ".join(f"[{low:.2f}, {high:.2f}] for {n} run{'s' if n > 1 else ''}" for n, low, high in
                          rows[["seeds", "interval_low", "interval_high"]].drop_duplicates().itertuples(index=False))
    out = ["## The closed loop under each reading: legs reached, consistency, cost", "",
           "The there-and-back navigation on each reading's seeds, every setting and both legs; `default` is "
           "the main grid on the same seeds.  A leg's NEES is the average over its camera epochs of the "
           "vehicle-position NEES (2 dof) and of the mapped landmarks' (2 dof each, pooled); a setting's is the "
           "mean over its legs, and the column gives their range over the settings and how many lie inside "
           "the interval.  A consistent filter averages 2; the 95 % interval of an average of that many runs at "
           f"one epoch is {intervals} (chi-square, arhc/report/closed_loop.py), a wide yardstick for a time "
           "average: below it the filter is underconfident, above it overconfident.  Costs: mean (median, "
           "largest) over the legs, reached or not; a leg that did not reach its goal ran to the leg limit.", "",
           "| reading | scenario | seeds | legs reached | position NEES (settings inside) "
           "| landmark NEES (settings inside) | cost there | cost back |",
           "|---|---|---|---|---|---|---|---|"]
    for row in rows.to_dict("records"):
        reached = f"{row['reached']} of {row['legs']}" + ("" if row["reached"] == row["legs"] else " ⚠")
        out.append(f"| {row['reading']} | {row['scenario']} | {row['seeds']} | {reached} | "
                   f"{_range(row, 'position_nees')} | {_range(row, 'landmark_nees')} | {_costs(row, 'there')} | "
                   f"{_costs(row, 'back')} |")
    out.append("")
    return out


def answer_markdown(rows: pd.DataFrame) -> str:
    """A paragraph for the top of report/index.md: legs reached and NEES under every reading."""
    if rows.empty:
        return ""
    unreached = rows[rows["reached"] < rows["legs"]]
    over = rows[(rows["position_nees_high"] > rows["interval_high"]) | (rows["landmark_nees_high"] > rows["interval_high"])]
    under = rows[rows["position_nees_low"] < rows["interval_low"]]
    readings = sorted(set(rows["reading"]) - {DEFAULT})

    def listed(frame: pd.DataFrame, what: Callable[[Any], str]) -> str:
        return ", ".join(f"`{r.reading}` in {r.scenario} ({what(r)})" for r in frame.itertuples()) or "none"

    intervals = sorted({(n, round(lo, 2), round(hi, 2))
                        for n, lo, hi in rows[["seeds", "interval_low", "interval_high"]].itertuples(index=False)})
    return (
        f"**The closed loop under every reading** (the regime the paper stresses included: wide first-sight priors, "
        f"bearing noise 0.1 rad; [readings.md](readings.md#the-closed-loop-under-each-reading-legs-reached-consistency-cost)): "
        f"under the default and {len(readings)} alternative readings, {int(rows['reached'].sum()):,} of "
        f"{int(rows['legs'].sum()):,} there-and-back legs reach their goal"
        + (f" (not all under {listed(unreached, lambda r: f'{r.reached} of {r.legs}')})" if len(unreached) else "")
        + f".  The settings' mean position NEES lie between "
        f"{rows['position_nees_low'].min():.2f} and {rows['position_nees_high'].max():.2f} (a consistent filter averages 2; "
        + "; ".join(f"{lo:.2f}-{hi:.2f} is the 95 % interval of a {n}-run average" for n, lo, hi in intervals)
        + "); the position or landmark NEES above it (overconfident) in some setting: "
        + listed(over, lambda r: f"up to {r.position_nees_high:.2f} and {r.landmark_nees_high:.2f}") + "; "
        f"the position NEES below it (underconfident) in some setting: {len(under)} of the {len(rows)} (reading, "
        "scenario) pairs.\n"
    )
