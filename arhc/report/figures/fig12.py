"""Figure 12: snapshots of the cooperative standoff tracking run (Sec. V.D).

Both aircraft's paths, the moving target's path, the cameras' fields of view (not used by the
planner, but by the measurements), the standoff circle and the target's 3-sigma position ellipse.
Every panel has the same size and scale: a square window of one size, centred on where the
aircraft and the target were in the last 10 s before the snapshot, so that the standoff geometry
compares from panel to panel.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from arhc.report.figures.common import camera_of, draw_ellipses, draw_fov, grid, last_index, load_run, single, snapshot_times

AIRCRAFT = (("true_pose", "tab:red", "aircraft 1"), ("aircraft2_pose", "tab:blue", "aircraft 2"))
FOV_ALPHA = 0.12
MARGIN_M = 40.0
RECENT_S = 10.0


def render(traces: Sequence[str | Path], results: Sequence[str | Path], snapshots: Sequence[float]) -> Figure:
    """Snapshots of the traced run at the given fractions of its duration.

    Parameters
    ----------
    traces, results : sequence of str or Path
        The one trace (``.npz``) and result (``.json``) of the run.
    snapshots : sequence of float
        Snapshot times as fractions of the run's duration, in (0, 1].

    Returns
    -------
    Figure
        One panel per snapshot, all of the same size and scale (positions in metres), one legend
        below the panels.
    """
    arrays, result = load_run(single(traces), single(results))
    params = result["params"]
    max_range, half_fov = camera_of(result)
    times = snapshot_times(arrays["t"], snapshots)
    target = arrays["target_true"]
    indices = [last_index(arrays["t"], t) for t in times]
    # one window size for every panel: the largest extent of the last 10 s of the paths (aircraft
    # and target) before any snapshot, so that each panel shows the standoff geometry at one scale
    recent = int(round(RECENT_S / float(arrays["t"][1] - arrays["t"][0])))
    boxes = []
    for k in indices:
        points = np.vstack([arrays[key][max(k - recent, 0) : k + 1, :2] for key, _, _ in AIRCRAFT] + [target[max(k - recent, 0) : k + 1]])
        boxes.append((points.min(axis=0), points.max(axis=0)))
    half = MARGIN_M + max(float((high - low).max()) / 2 for low, high in boxes)
    fig, axes = grid(len(times), width=4.2, height=4.0)
    for ax, t, k, (low, high) in zip(axes, times, indices, boxes):
        for key, color, label in AIRCRAFT:
            pose = arrays[key]
            ax.plot(*pose[: k + 1, :2].T, color=color, linewidth=1.0, label=label)
            ax.plot(*pose[k, :2], ">", color=color, markersize=5)
            draw_fov(ax, pose[k], max_range, half_fov, facecolor=color, alpha=FOV_ALPHA, edgecolor="none")
        ax.plot(*target[: k + 1].T, color="black", linewidth=1.0)
        ax.plot(*target[k], "s", color="black", markersize=4)
        if "standoff_radius" in params:
            ax.add_patch(Circle(target[k], params["standoff_radius"], fill=False, linestyle=":", color="0.4"))
        if "target_cov" in arrays:
            s = last_index(arrays["snap_t"], t)
            draw_ellipses(ax, target[k][None], arrays["target_cov"][s][None], facecolors="none", edgecolors="black", linewidths=0.8)
        centre = (low + high) / 2
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_aspect("equal")
        ax.set_title(f"t = {arrays['t'][k]:.1f} s", fontsize=9)
        ax.set_xlabel("x [m]", fontsize=8)
        ax.set_ylabel("y [m]", fontsize=8)
        ax.tick_params(labelsize=7)
    radius = params.get("standoff_radius")
    fov = "" if half_fov is None else f", ±{np.degrees(half_fov):.0f}°"
    handles = [
        Line2D([], [], color="tab:red", label="aircraft 1 (> now)"),
        Line2D([], [], color="tab:blue", label="aircraft 2 (> now)"),
        Line2D([], [], color="black", marker="s", markersize=4, label="target (square: now)"),
        Patch(facecolor="tab:red", alpha=FOV_ALPHA * 2, label=f"camera of aircraft 1 ({max_range:.0f} m{fov})"),
        Patch(facecolor="tab:blue", alpha=FOV_ALPHA * 2, label="camera of aircraft 2"),
        Line2D([], [], color="0.4", linestyle=":", label=f"standoff circle, {radius:.0f} m" if radius else "standoff circle"),
        Line2D([], [], color="black", linewidth=0.8, label="target position, 3σ ellipse"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=4, fontsize=8, frameon=False)
    fig.suptitle(f"Cooperative standoff tracking, seed {result['seed']}: {2 * half:.0f} m windows around the last {RECENT_S:.0f} s", fontsize=11)
    return fig
