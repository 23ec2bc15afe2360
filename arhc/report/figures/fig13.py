"""Figure 13: information cost and planning horizon vs time in the standoff run (Sec. V.D).

(The paper's caption repeats Figure 10's; its text describes this plot.)  The paper: the horizon is
short while the initial uncertainty falls quickly, long once it settles, and shrinks when the
target leaves both fields of view.  What the run shows is drawn with its causes: the times the
target is in neither camera's view (shaded), every re-plan's horizon (dots: at the shortest
horizon, or longer), the horizon in force (line), and the shortest and longest horizons of the
setting (``w1 r_sense / u`` and ``w2 r_sense / u``, eq. 34).  The top panel's title counts the
re-plans at the shortest horizon and how many of them follow the target's coming into a view
(Sec. IV's re-plan trigger (a)).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from numpy.typing import NDArray

from arhc.report.figures.common import camera_of, load_run, single
from arhc.sim.sensors import Camera

#: A re-plan "follows" the target's coming into view when it is at most this late [s]: one vision
#: epoch (0.1 s) to see it, then the next re-plan check of the 20 Hz loop, with margin.
TRIGGER_LAG_S = 0.5


def in_view(arrays: dict[str, NDArray[Any]], result: dict[str, Any]) -> NDArray[np.bool_]:
    """Whether each aircraft's camera sees the target at each trace sample, ``(T, 2)``."""
    max_range, half_fov = camera_of(result)
    camera = Camera(max_range=max_range, half_fov=half_fov)
    poses = (arrays["true_pose"], arrays["aircraft2_pose"])
    return np.array(
        [[bool(camera.visible(pose[k], arrays["target_true"][k][None])[0]) for pose in poses] for k in range(len(arrays["t"]))]
    )


def spans(t: NDArray[np.float64], mask: NDArray[np.bool_]) -> list[tuple[float, float]]:
    """The (start, end) times of the runs of ``True`` in ``mask`` sampled at ``t``."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask.astype(int), [0]])))
    step = float(t[1] - t[0]) if len(t) > 1 else 0.0
    return [(float(t[a]), float(t[b - 1]) + step) for a, b in zip(edges[::2], edges[1::2])]


def render(traces: Sequence[str | Path], results: Sequence[str | Path]) -> Figure:
    """Information cost (top) and planning horizon (bottom) vs time, with the target's time out of view.

    Returns
    -------
    Figure
        Two panels sharing the time axis; the legend below them.
    """
    arrays, result = load_run(single(traces), single(results))
    params = result["params"]
    weights, speed = params["horizon"], params["speed"]
    max_range, _ = camera_of(result)
    shortest, longest = weights["w1"] * max_range / speed, weights["w2"] * max_range / speed
    seen = in_view(arrays, result)
    t = arrays["t"]
    came_into_view = t[1:][(seen[1:] & ~seen[:-1]).any(axis=1)]
    replan_t, replan_h = arrays["replan_t"], arrays["replan_horizon_s"]
    at_shortest = replan_h <= shortest + 1e-9
    follows = np.array([np.any((came_into_view <= r + 1e-9) & (came_into_view >= r - TRIGGER_LAG_S)) for r in replan_t[at_shortest]])
    others = replan_t[at_shortest][~follows]

    fig, (cost_ax, horizon_ax) = plt.subplots(2, 1, figsize=(7.6, 5.8), sharex=True, constrained_layout=True, height_ratios=[1, 1.2])
    for ax in (cost_ax, horizon_ax):
        for a, b in spans(t, ~seen.any(axis=1)):
            ax.axvspan(a, b, color="0.85", linewidth=0, zorder=0)
        ax.grid(alpha=0.3)
    cost_ax.semilogy(arrays["snap_t"], arrays["info_cost"], color="tab:blue")
    cost_ax.set_ylabel("information cost\n(dimensionless, log)")
    horizon_ax.step(arrays["snap_t"], arrays["horizon_s"], where="post", color="0.35", linewidth=0.9, zorder=2)
    horizon_ax.plot(replan_t[at_shortest], replan_h[at_shortest], "v", color="tab:red", markersize=5, zorder=3)
    horizon_ax.plot(replan_t[~at_shortest], replan_h[~at_shortest], "o", color="black", markersize=3, zorder=3)
    for value, name in ((shortest, "shortest"), (longest, "longest")):
        horizon_ax.axhline(value, color="tab:purple", linestyle=":", linewidth=1.0, zorder=1)
        horizon_ax.annotate(f"{name} {value:.1f} s", (t[-1], value), xytext=(-2, 3), textcoords="offset points", ha="right", fontsize=7, color="tab:purple")
    horizon_ax.set_ylabel("planning horizon T_h [s]")
    horizon_ax.set_xlabel("time [s]")
    horizon_ax.set_ylim(0, longest * 1.12)
    out_of_view = float(1 - seen.any(axis=1).mean())
    when = f" (t = {', '.join(f'{x:.1f}' for x in others)} s)" if 0 < len(others) <= 3 else ""
    cost_ax.set_title(
        f"Cooperative standoff, seed {result['seed']}: target in neither view {out_of_view:.0%} of the time (shaded)\n"
        f"{int(at_shortest.sum())} of {len(replan_t)} re-plans at the shortest horizon: {int(follows.sum())} at most "
        f"{TRIGGER_LAG_S} s after the target came into a view, {len(others)} others{when}",
        fontsize=8,
    )
    handles = [
        Line2D([], [], color="tab:blue", label="information cost"),
        Line2D([], [], color="0.35", linewidth=0.9, label="horizon in force"),
        Line2D([], [], marker="v", color="tab:red", linestyle="none", label="re-plan at the shortest horizon"),
        Line2D([], [], marker="o", color="black", markersize=3, linestyle="none", label="other re-plan"),
        Line2D([], [], color="tab:purple", linestyle=":", label="shortest w1 r/u, longest w2 r/u (eq. 34)"),
        Patch(color="0.85", label="target in neither camera's view"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=7, frameon=False)
    return fig
