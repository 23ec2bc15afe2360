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
import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.ticker import EngFormatter, MaxNLocator

from arhc.report.aggregate import paired_legs
from arhc.report.statistics import Bootstrap
from arhc.report.checked_files import read_csv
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


def seeds_per_setting(frame: pd.DataFrame) -> str:
    """``"n = 100 seeds per setting"`` (or ``"n = 98-100 ..."`` when the settings differ)."""
    seeds = frame.groupby("setting")["seed"].nunique()
    n = f"{seeds.min()}" if seeds.min() == seeds.max() else f"{seeds.min()}-{seeds.max()}"
    return f"n = {n} seed{'s' if seeds.max() > 1 else ''} per setting"


def paired_difference(legs: pd.DataFrame, without: pd.DataFrame) -> str:
    """How far the legs of a scenario are from the same seeds' legs without its information cost.

    Returns a sentence with the median and largest relative difference of the final cost and the
    share of legs with the same planner work, over the (setting, seed, leg) both frames hold.
    """
    both = paired_legs(legs, without)
    if both.empty:
        raise ValueError("no (setting, seed, leg) in common with the scenario without the information cost")
    relative = ((both["cost"] - both["cost_without"]).abs() / both["cost_without"].abs()).to_numpy(float)
    same_work = float((both[WORK] == both[f"{WORK}_without"]).mean())
    return (
        f"final cost differs by a fraction {np.median(relative):.0e} (median; largest {relative.max():.0e}) from the same "
        f"{len(both)} legs without information cost, same work in {same_work:.0%}"
    )


def legend_handles(frame: pd.DataFrame) -> list[Line2D]:
    """One entry per setting, then the meaning of filled and open markers (the n is in each panel's title)."""
    settings = frame["setting"].drop_duplicates()
    handles = [Line2D([], [], label=setting, **POINT, **style(setting)) for setting in settings]
    return handles + [
        Line2D([], [], marker="o", color="0.3", label="mean, 95 % CI of the mean", **POINT),
        Line2D([], [], marker="o", color="0.3", markerfacecolor="none", label="median", **POINT),
    ]


def _one(paths: str | Path | list | tuple | None, what: str) -> str | Path | None:
    """The one path of an optional input (Snakemake passes lists; an empty list is none)."""
    if isinstance(paths, (list, tuple)):
        if len(paths) > 1:
            raise ValueError(f"at most one {what}, got {len(paths)}")
        return paths[0] if paths else None
    return paths


def render(
    legs: str | Path,
    title: str,
    reading_legs: str | Path | list | None = None,
    reading: str | None = None,
    without_info_legs: str | Path | list | None = None,
    without_info_reading_legs: str | Path | list | None = None,
) -> Figure:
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
    without_info_legs, without_info_reading_legs : str, Path or a list of at most one, optional
        For a scenario with information cost (Fig. 8): the legs of the same scenario without it
        (nav-mahalanobis), by default and under the reading.  Each row's title then says how far
        the two are apart (:func:`paired_difference`): why the figure looks like Fig. 7.

    Returns
    -------
    Figure
        One panel per leg present, outbound then return, per row (default, then the reading),
        each titled with its row's reading and number of seeds; the legend below the panels.
    """
    reading_legs = _one(reading_legs, "reading's legs")
    rows = [("default reading", read_csv(legs), _one(without_info_legs, "legs without information cost"))]
    if reading_legs is not None:
        rows.append(
            (
                f"reading {reading or Path(reading_legs).parent.parent.name}",
                read_csv(reading_legs),
                _one(without_info_reading_legs, "reading's legs without information cost"),
            )
        )
    frame = rows[0][1]
    legs_present = [leg for leg in LEG_TITLES if leg in set(frame["leg"])]
    if not legs_present:
        raise ValueError(f"{legs}: no 'there'/'back' legs to plot")
    size = (5.2 * len(legs_present), 4.4 * len(rows) + 0.6)
    fig, axes = plt.subplots(len(rows), len(legs_present), figsize=size, squeeze=False, constrained_layout=True)
    for (label, data, without), row_axes in zip(rows, axes):
        for ax, leg in zip(row_axes, legs_present):
            for setting, group in data[data["leg"] == leg].groupby("setting", sort=False):
                draw_setting(ax, setting, group)
            ax.set_title(f"{LEG_TITLES[leg]}, {label}, {seeds_per_setting(data[data['leg'] == leg])}", fontsize=9)
            ax.set_xlabel(WORK_LABEL)
            ax.set_ylabel("final trajectory cost (dimensionless)")
            # few, short tick labels (120k): long counts ran into each other
            ax.xaxis.set_major_locator(MaxNLocator(nbins=4))
            ax.xaxis.set_major_formatter(EngFormatter(sep=""))
            ax.grid(alpha=0.3)
    notes = [f"{label}: {paired_difference(data, read_csv(without))}" for label, data, without in rows if without is not None]
    fig.legend(handles=legend_handles(frame), loc="outside lower center", ncol=8, fontsize=8, frameon=False)
    fig.suptitle("\n".join([f"{title}: mean with 95 % CI (filled), median (open)", *notes]), fontsize=10 if not notes else 9)
    return fig
