"""Figure 5: snapshots of one navigation run (Sec. V.A.1, Adapt1, fixed-radius obstacles).

The paper: outbound, new and uncertain trees keep the adaptive horizon short; on the return leg
the trees are known and the horizon lengthens.  Each snapshot's title gives the horizon of the
last re-plan; a strip below the snapshots draws every re-plan's horizon over the whole run, the
re-plans that a newly seen tree forces to the shortest horizon (``w1 r_sense / u``, Sec. IV)
apart from the others, and counts both per leg: the horizon the snapshots show is the one in
force at that moment, and most of the time it is the longest, ``w2 r_sense / u_eff``.  The legend
sits below the panels, so it covers no tree.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from numpy.typing import NDArray

from arhc.report.figures.common import camera_of, draw_forest_panel, label_panels, last_index, leg_name, load_run, single, snapshot_times

LEG_SHADES = ("white", "0.92")  # outbound, return


def horizon_strip(ax: Axes, arrays: dict[str, NDArray[Any]], result: dict[str, Any], times: Sequence[float]) -> None:
    """Every re-plan's horizon vs time, new-tree re-plans apart, legs shaded, snapshots marked, counts in the title."""
    t, leg = arrays["t"], arrays["leg"]
    replan_t, replan_h = arrays["replan_t"], arrays["replan_horizon_s"]
    new_tree = arrays["replan_new_landmark"].astype(bool)
    replan_leg = leg[[last_index(t, r) for r in replan_t]]
    counts = []
    for index in np.unique(leg):
        span = t[leg == index]
        ax.axvspan(span[0], span[-1], color=LEG_SHADES[int(index) % 2], linewidth=0, zorder=0)
        mine = replan_leg == index
        counts.append(
            f"{leg_name(result, int(index))}{' (shaded)' if int(index) % 2 else ''}: {int((mine & new_tree).sum())} of {int(mine.sum())} re-plans at a new tree, "
            f"mean T_h {replan_h[mine].mean():.1f} s"
        )
    ax.step(replan_t, replan_h, where="post", color="0.6", linewidth=0.8, zorder=1)
    ax.plot(replan_t[new_tree], replan_h[new_tree], "v", color="tab:orange", markersize=4, zorder=3)
    ax.plot(replan_t[~new_tree], replan_h[~new_tree], "o", color="tab:green", markersize=3, zorder=3)
    for x in times:
        ax.axvline(x, color="black", linestyle="--", linewidth=0.7, zorder=2)
    weights, speed = result["params"]["horizon"], result["params"]["vehicle"]["speed_mps"]
    max_range, _ = camera_of(result)
    ax.set_ylim(0, max(weights["w2"] * max_range / speed, float(replan_h.max())) * 1.6)
    ax.set_xlim(t[0], t[-1])
    ax.set_xlabel("time [s]", fontsize=8)
    ax.set_ylabel("T_h [s]", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(alpha=0.3)
    ax.set_title("planning horizon of every re-plan: " + "; ".join(counts), fontsize=9)
    ax.legend(
        handles=[
            Line2D([], [], marker="v", color="tab:orange", linestyle="none", label=f"re-plan at a new tree (w1 r/u = {weights['w1'] * max_range / speed:.1f} s)"),
            Line2D([], [], marker="o", color="tab:green", markersize=3, linestyle="none", label="other re-plan (w2 r/u_eff)"),
            Line2D([], [], color="black", linestyle="--", linewidth=0.7, label="snapshot above"),
        ],
        loc="upper center",
        fontsize=7,
        ncol=3,
        framealpha=0.9,
    )


def render(traces: Sequence[str | Path], results: Sequence[str | Path], snapshots: Sequence[float]) -> Figure:
    """Snapshots of the traced run at the given fractions of its duration, and its horizons.

    Parameters
    ----------
    traces, results : sequence of str or Path
        The one trace (``.npz``) and result (``.json``) of the run.
    snapshots : sequence of float
        Snapshot times as fractions of the run's duration, in (0, 1].

    Returns
    -------
    Figure
        One panel per snapshot (positions in metres) on a near-square grid, the horizon strip
        across the bottom, one legend below everything.
    """
    arrays, result = load_run(single(traces), single(results))
    times = snapshot_times(arrays["t"], snapshots)
    cols = int(np.ceil(np.sqrt(len(times))))
    rows = -(-len(times) // cols)
    mosaic = [[f"s{r * cols + c}" if r * cols + c < len(times) else "." for c in range(cols)] for r in range(rows)] + [["strip"] * cols]
    fig = plt.figure(figsize=(4.2 * cols, 3.4 * rows + 2.0), constrained_layout=True)
    panels = fig.subplot_mosaic(mosaic, height_ratios=[1] * rows + [0.55], empty_sentinel=".")
    axes = [panels[f"s{i}"] for i in range(len(times))]
    for ax, t in zip(axes, times):
        draw_forest_panel(ax, arrays, result, t)
    horizon_strip(panels["strip"], arrays, result, times)
    label_panels(fig, axes)
    fig.suptitle(f"Navigation, {result['scenario']} {result['setting']}, seed {result['seed']}", fontsize=11)
    return fig
