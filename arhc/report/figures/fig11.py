"""Figure 11: paths of the target intercept for Case1-Case4 (Sec. V.C, Table 6).

From information only (Case1) to navigation-dominated (Case4) weights; each path's closest
approach point (CAP) to the true target is marked and given in the legend.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from arhc.report.figures.common import SETTING_COLORS, load_run


def target_track(arrays: dict[str, np.ndarray]) -> np.ndarray:
    """True target position per simulation step ``(K, 2)`` (static target: its landmark truth)."""
    if "target_true" in arrays:
        return arrays["target_true"]
    return np.broadcast_to(arrays["trees"][0], (len(arrays["t"]), 2))


#: Line style and width per case: later cases drawn thinner on top, so coinciding paths stay visible.
CASE_STYLES = {"Case1": ("-", 3.2), "Case2": ("--", 2.4), "Case3": (":", 2.4), "Case4": ("-.", 1.2)}
ZOOM_M = 12.0  # half-width of the inset around the target [m]


def render(traces: Sequence[str | Path], results: Sequence[str | Path]) -> Figure:
    fig, ax = plt.subplots(figsize=(6.4, 5.0), constrained_layout=True)
    # where the paths part: around the target, where the terminal set and the information term act
    inset = ax.inset_axes([0.56, 0.05, 0.42, 0.42])
    for trace, result_path in zip(traces, results, strict=True):
        arrays, result = load_run(trace, result_path)
        path, target = arrays["true_pose"][:, :2], target_track(arrays)
        k = int(np.argmin(np.linalg.norm(path - target, axis=1)))
        color = SETTING_COLORS.get(result["setting"], "0.4")
        style, width = CASE_STYLES.get(result["setting"], ("-", 1.5))
        for axes in (ax, inset):
            axes.plot(*path.T, style, color=color, linewidth=width, label=f"{result['setting']} (CAP {result['cap_m']:.2f} m)")
            axes.plot(*path[k], "o", color=color, markerfacecolor="none", markersize=9)
    for axes in (ax, inset):
        axes.plot(*target[-1], "*", color="black", markersize=12, label="true target")
    centre = target[-1]
    inset.set_xlim(centre[0] - ZOOM_M, centre[0] + ZOOM_M)
    inset.set_ylim(centre[1] - ZOOM_M, centre[1] + ZOOM_M)
    inset.set_aspect("equal")
    inset.tick_params(labelsize=6)
    inset.set_title(f"around the target (±{ZOOM_M:.0f} m)", fontsize=7)
    ax.indicate_inset_zoom(inset, edgecolor="0.5")
    params = result["params"]
    if "target_prior_m" in params:
        ax.plot(*params["target_prior_m"], "x", color="0.3", markersize=8, label="prior target estimate")
    ax.plot(*params["start_m"], "o", color="tab:green", markersize=6, label="start")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(f"Target intercept, seed {result['seed']} (open circles: CAP)", fontsize=10)
    return fig
