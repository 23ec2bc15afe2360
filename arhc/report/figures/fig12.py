"""Figure 12: snapshots of the cooperative standoff tracking run (Sec. V.D).

Both aircraft's paths, the moving target's path, the cameras' fields of view (not used by
the planner, but by the measurements), the standoff circle and the target's 3-sigma position
ellipse.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from arhc.report.figures.common import camera_of, draw_ellipses, draw_fov, grid, last_index, load_run, single, snapshot_times


def render(traces: Sequence[str | Path], results: Sequence[str | Path], snapshots: Sequence[float]) -> Figure:
    arrays, result = load_run(single(traces), single(results))
    params = result["params"]
    max_range, half_fov = camera_of(result)
    times = snapshot_times(arrays["t"], snapshots)
    fig, axes = grid(len(times), width=4.6, height=3.6)
    for ax, t in zip(axes, times):
        k = last_index(arrays["t"], t)
        target = arrays["target_true"]
        for pose, color, label in ((arrays["true_pose"], "tab:red", "aircraft 1"), (arrays["aircraft2_pose"], "tab:blue", "aircraft 2")):
            ax.plot(*pose[: k + 1, :2].T, color=color, linewidth=1.0, label=label)
            draw_fov(ax, pose[k], max_range, half_fov, facecolor=color, alpha=0.08, edgecolor="none")
        ax.plot(*target[: k + 1].T, color="black", linewidth=1.0, label="target")
        ax.plot(*target[k], "s", color="black", markersize=4)
        if "standoff_radius" in params:
            ax.add_patch(Circle(target[k], params["standoff_radius"], fill=False, linestyle=":", color="0.4"))
        if "target_cov" in arrays:
            s = last_index(arrays["snap_t"], t)
            draw_ellipses(ax, target[k][None], arrays["target_cov"][s][None], facecolors="none", edgecolors="black", linewidths=0.8)
        window = np.vstack([arrays["true_pose"][: k + 1, :2], arrays["aircraft2_pose"][: k + 1, :2], target[: k + 1]])
        lo, hi = window.min(axis=0) - 60, window.max(axis=0) + 60
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_title(f"t = {arrays['t'][k]:.1f} s", fontsize=9)
        ax.tick_params(labelsize=7)
    axes[0].legend(loc="upper left", fontsize=6)
    fig.suptitle(f"Cooperative standoff tracking, seed {result['seed']}", fontsize=11)
    return fig
