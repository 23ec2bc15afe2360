"""Figures 6-8: final trajectory cost vs total planner work of one navigation scenario (Sec. V.A).

The x axis is the planner's work counted in stage-evaluations (cost-function evaluations times
the plan's stages, docs/design.md#compute-counted), the measure that stands for the paper's
Matlab seconds: a count, so the figure is the same on every machine and every run.  CPU seconds
are timing (they move with the machine and its load) and stay in the tables.

One panel per leg (outbound, return), one colour and marker shape per horizon setting: a filled
marker at the mean over seeds with the 95 % bootstrap confidence interval of the mean on both
axes, an open marker at the median.  The intervals of the mean, not the spread of the runs, are
what separates the settings.  The figures differ by scenario and title only (``arhc.report.manifest``).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from arhc.report.statistics import Bootstrap
from arhc.report.figures.common import SETTING_COLORS

LEG_TITLES = {"there": "outbound", "back": "return"}
SETTING_MARKERS = {"Short": "o", "Long": "s", "Adapt0": "^", "Adapt1": "v", "Adapt2": "D", "Adapt3": "P"}
#: Seeded: the same legs give the same intervals to the digit.
BOOTSTRAP = Bootstrap(resamples=2000)
#: The leg column on the x axis: work counted, never CPU seconds (which move from run to run).
WORK = "stage_evaluations"
WORK_LABEL = "planner work per leg [stage-evaluations]"
POINT = {"linestyle": "none", "markersize": 7}


def style(setting: str) -> dict[str, str]:
    """Colour and marker shape of a setting (grey circle if it has none)."""
    return {"color": SETTING_COLORS.get(setting, "0.4"), "marker": SETTING_MARKERS.get(setting, "o")}


def mean_and_error(values: pd.Series) -> tuple[float, list[list[float]]]:
    """Bootstrap mean of ``values`` and its 95 % interval as matplotlib error lengths ``[[below], [above]]``."""
    mean, low, high = BOOTSTRAP.mean(values.to_numpy(float))
    return mean, [[mean - low], [high - mean]]


def draw_setting(ax: plt.Axes, setting: str, group: pd.DataFrame) -> None:
    """Mean with its confidence intervals (filled) and median (open) of one setting's legs."""
    comp, comp_err = mean_and_error(group[WORK])
    cost, cost_err = mean_and_error(group["cost"])
    marker = POINT | style(setting)
    ax.errorbar(comp, cost, xerr=comp_err, yerr=cost_err, capsize=3, linewidth=1.2, zorder=3, **marker)
    median = group[WORK].median(), group["cost"].median()
    ax.plot(*median, markerfacecolor="none", markeredgewidth=1.3, zorder=4, **marker)


def legend_handles(frame: pd.DataFrame) -> list[Line2D]:
    """One entry per setting (with its number of seeds), then the meaning of filled and open markers."""
    seeds = frame.groupby("setting", sort=False)["seed"].nunique()
    handles = [Line2D([], [], label=f"{setting} (n = {n})", **POINT, **style(setting)) for setting, n in seeds.items()]
    return handles + [
        Line2D([], [], marker="o", color="0.3", label="mean, 95 % CI of the mean", **POINT),
        Line2D([], [], marker="o", color="0.3", markerfacecolor="none", label="median", **POINT),
    ]


def render(legs: str | Path, title: str, reading_legs: str | Path | list | None = None, reading: str | None = None) -> Figure:
    """Cost vs planner work (stage-evaluations) per setting and leg of one scenario, optionally under a reading.

    Parameters
    ----------
    legs : str or Path
        Legs frame of the scenario (``report/data/<scenario>/legs.csv``).
    title : str
        Its title; the figure's title is ``"<title>: mean with 95 % CI (filled), median (open)"``.
    reading_legs : str, Path or a list of at most one, optional
        Legs frame of the same scenario under a reading of the paper
        (``report/data/readings/<reading>/<scenario>/legs.csv``): drawn as a second row of panels.
    reading : str, optional
        The reading's name (row label).

    Returns
    -------
    Figure
        One panel per leg present, outbound then return, per row (default, then the reading);
        the legend below the panels.
    """
    if isinstance(reading_legs, (list, tuple)):
        if len(reading_legs) > 1:
            raise ValueError(f"at most one reading's legs, got {len(reading_legs)}")
        reading_legs = reading_legs[0] if reading_legs else None
    rows = [("default reading", pd.read_csv(legs))]
    if reading_legs is not None:
        rows.append((f"reading {reading or Path(reading_legs).parent.parent.name}", pd.read_csv(reading_legs)))
    frame = rows[0][1]
    legs_present = [leg for leg in LEG_TITLES if leg in set(frame["leg"])]
    if not legs_present:
        raise ValueError(f"{legs}: no 'there'/'back' legs to plot")
    size = (5.2 * len(legs_present), 4.2 * len(rows) + 0.6)
    fig, axes = plt.subplots(len(rows), len(legs_present), figsize=size, squeeze=False, constrained_layout=True)
    for (label, data), row_axes in zip(rows, axes):
        for ax, leg in zip(row_axes, legs_present):
            for setting, group in data[data["leg"] == leg].groupby("setting", sort=False):
                draw_setting(ax, setting, group)
            ax.set_title(f"{LEG_TITLES[leg]}, {label}" if len(rows) > 1 else LEG_TITLES[leg])
            ax.set_xlabel(WORK_LABEL)
            ax.set_ylabel("final trajectory cost (dimensionless)")
            ax.grid(alpha=0.3)
    handles = legend_handles(frame)
    if len(rows) > 1:
        seeds = rows[1][1]["seed"].nunique()
        handles.append(Line2D([], [], linestyle="none", label=f"lower row: {rows[1][0]}, n = {seeds} paired seeds"))
    fig.legend(handles=handles, loc="outside lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle(f"{title}: mean with 95 % CI (filled), median (open)", fontsize=10)
    return fig
