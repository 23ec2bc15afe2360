"""Figures 6-8: final trajectory cost vs total compute of one navigation scenario (Sec. V.A).

One panel per leg (outbound, return), one point per horizon setting: coloured marker at the
mean over seeds, error bars of 3 standard deviations in both directions, dark marker at the
median (as in the paper).  The figures differ by scenario and title only (``arhc.manifest``).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from arhc.figures.common import SETTING_COLORS

LEG_TITLES = {"there": "outbound", "back": "return"}


def render(legs: str | Path, title: str) -> Figure:
    """Cost vs compute per setting and leg of one scenario.

    Parameters
    ----------
    legs : str or Path
        Legs frame of the scenario (``report/data/<scenario>/legs.csv``).
    title : str
        Its title; the figure's title is ``"<title>: mean ± 3σ (coloured), median (black)"``.

    Returns
    -------
    Figure
        One panel per leg present, outbound then return.
    """
    frame = pd.read_csv(legs)
    legs_present = [leg for leg in LEG_TITLES if leg in set(frame["leg"])]
    if not legs_present:
        raise ValueError(f"{legs}: no 'there'/'back' legs to plot")
    fig, axes = plt.subplots(1, len(legs_present), figsize=(5.2 * len(legs_present), 4.2), squeeze=False, constrained_layout=True)
    for ax, leg in zip(axes.flat, legs_present):
        for setting, group in frame[frame["leg"] == leg].groupby("setting", sort=False):
            comp, cost = group["comp_s"].to_numpy(float), group["cost"].to_numpy(float)
            color = SETTING_COLORS.get(setting, "0.4")
            spread = 3 * np.array([np.std(comp, ddof=1), np.std(cost, ddof=1)]) if len(group) > 1 else np.zeros(2)
            ax.errorbar(
                comp.mean(), cost.mean(), xerr=spread[0], yerr=spread[1],
                fmt="o", color=color, markersize=7, capsize=3, linewidth=1, label=f"{setting} (n = {len(group)})",
            )
            ax.plot(np.median(comp), np.median(cost), "s", color="black", markersize=4, zorder=5)
        ax.set_title(LEG_TITLES[leg])
        ax.set_xlabel("total planner compute per leg [CPU s]")
        ax.set_ylabel("final trajectory cost")
        ax.grid(alpha=0.3)
    axes.flat[0].plot([], [], "s", color="black", markersize=4, label="median")
    axes.flat[0].legend(fontsize=7)
    fig.suptitle(f"{title}: mean ± 3σ (coloured), median (black)", fontsize=10)
    return fig
