"""Drawing helpers shared by the figure modules: traces, snapshots, ellipses, fields of view, saving.

Every figure module exposes ``render(**inputs, **options) -> matplotlib.figure.Figure``; its
inputs are file paths (traces, result JSON, aggregate CSV), so a figure is re-drawn from stored
data without simulating anything.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Wedge  # noqa: E402
from numpy.typing import NDArray  # noqa: E402

from arhc.atomic import write_atomic  # noqa: E402
from arhc.run_result import load_traced_run  # noqa: E402
from arhc.sim.sensors import Camera  # noqa: E402

SETTING_COLORS = {
    "Short": "tab:blue",
    "Long": "tab:orange",
    "Adapt0": "tab:green",
    "Adapt1": "tab:red",
    "Adapt2": "tab:purple",
    "Adapt3": "tab:brown",
    "Case1": "tab:blue",
    "Case2": "tab:green",
    "Case3": "tab:orange",
    "Case4": "tab:red",
    "Adapt": "tab:red",
}
N_SIGMA = 3.0  # ellipses are drawn at 3 sigma, as the Mahalanobis obstacles of eq. 39


def load_run(trace: str | Path, result: str | Path) -> tuple[dict[str, NDArray[Any]], dict[str, Any]]:
    """Trace arrays and the result object of one run, checked (``arhc.run_result.load_traced_run``:
    a damaged file, or a trace of another run, is named with its fix)."""
    return load_traced_run(trace, result)


def single(paths: str | Path | Sequence[str | Path]) -> str | Path:
    """The one path of a single-run figure (Snakemake passes lists)."""
    if isinstance(paths, (str, Path)):
        return paths
    if len(paths) != 1:
        raise ValueError(f"this figure draws one run, got {len(paths)} files")
    return paths[0]


def snapshot_times(t: NDArray[np.float64], fractions: Sequence[float]) -> list[float]:
    """Times at the given fractions of a run's duration."""
    if not fractions or any(not 0 < f <= 1 for f in fractions):
        raise ValueError(f"snapshot fractions must be in (0, 1], got {list(fractions)}")
    t0, t1 = float(t[0]), float(t[-1])
    return [t0 + f * (t1 - t0) for f in fractions]


def last_index(times: NDArray[np.float64], t: float) -> int:
    """Index of the last sample at or before ``t`` (0 if none)."""
    return max(int(np.searchsorted(times, t + 1e-9, side="right")) - 1, 0)


def grid(n: int, width: float = 4.2, height: float = 3.4) -> tuple[Figure, NDArray[Any]]:
    """A figure with ``n`` panels on a near-square grid (4 -> 2 x 2, 6 -> 2 x 3)."""
    cols = int(np.ceil(np.sqrt(n)))
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, height * rows), squeeze=False, constrained_layout=True)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, axes.flat[:n]


def ellipse_axes(covs: NDArray[np.float64], n_sigma: float = N_SIGMA) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Full major and minor axis lengths and the major axis angle [deg] of ``n_sigma`` ellipses of ``(L, 2, 2)``."""
    values, vectors = np.linalg.eigh(covs)  # ascending: column 1 is the major axis
    widths = 2 * n_sigma * np.sqrt(np.clip(values[:, 1], 0, None))
    heights = 2 * n_sigma * np.sqrt(np.clip(values[:, 0], 0, None))
    return widths, heights, np.degrees(np.arctan2(vectors[:, 1, 1], vectors[:, 0, 1]))


def draw_ellipses(ax: plt.Axes, means: NDArray[np.float64], covs: NDArray[np.float64], n_sigma: float = N_SIGMA, **style: Any) -> None:
    """``n_sigma`` covariance ellipses ``(L, 2, 2)`` centred on ``means`` ``(L, 2)``; NaN rows skipped."""
    keep = ~np.isnan(means).any(axis=1) & ~np.isnan(covs).reshape(len(covs), -1).any(axis=1)
    if not keep.any():
        return
    widths, heights, angles = ellipse_axes(covs[keep], n_sigma)
    ax.add_collection(
        EllipseCollection(widths, heights, angles, units="xy", offsets=means[keep], offset_transform=ax.transData, **style)
    )


def draw_fov(ax: plt.Axes, pose: NDArray[np.float64], max_range: float, half_fov: float | None, **style: Any) -> None:
    """The camera's field of view as a wedge at ``pose = (x, y, heading)``."""
    heading = np.degrees(pose[2])
    span = 180.0 if half_fov is None else np.degrees(half_fov)
    ax.add_patch(Wedge(pose[:2], max_range, heading - span, heading + span, **style))


def camera_of(result: dict[str, Any]) -> tuple[float, float | None]:
    """Camera range and half field of view of a run (the scenario's parameter, else the paper's camera)."""
    camera = Camera()
    params = result.get("params", {})
    max_range = params.get("camera_range_m", params.get("camera_range", camera.max_range))
    return float(max_range), camera.half_fov


def leg_name(result: dict[str, Any], index: int) -> str:
    legs = result.get("legs", [])
    return legs[index]["name"] if 0 <= index < len(legs) else str(index)


def save_figure(fig: Figure, path: str | Path, dpi: int = 150) -> None:
    """Save as PNG atomically (``arhc.atomic.write_atomic``); closes the figure."""
    try:
        write_atomic(path, lambda f: fig.savefig(f, dpi=dpi, format="png"))
    finally:
        plt.close(fig)


def draw_forest_panel(ax: plt.Axes, arrays: dict[str, NDArray[Any]], result: dict[str, Any], t: float, goal: bool = True) -> None:
    """One snapshot of a forest run at time ``t``.

    True trees (grey dots), estimated trees with their 3-sigma ellipses, the flown true path
    (solid) and estimated path (dashed), the plan of the last re-plan, the field of view, the
    start and (``goal``) the goal region.
    """
    params = result["params"]
    k = last_index(arrays["t"], t)
    s = last_index(arrays["snap_t"], t)
    ax.plot(*arrays["trees"].T, "o", color="0.55", markersize=2.5, label="true trees", zorder=1)
    means, covs = arrays["lm_mean"][s], arrays["lm_cov"][s]
    draw_ellipses(ax, means, covs, facecolors="none", edgecolors="tab:blue", linewidths=0.6, zorder=2)
    ax.plot(*means.T, "+", color="tab:blue", markersize=4, label="estimated trees (3σ)", zorder=2)
    ax.plot(*arrays["true_pose"][: k + 1, :2].T, "-", color="black", linewidth=1.0, label="flown path", zorder=3)
    ax.plot(*arrays["est_pose"][: k + 1, :2].T, "--", color="tab:gray", linewidth=0.8, label="estimated path", zorder=3)
    if len(arrays["replan_t"]):
        j = last_index(arrays["replan_t"], t)
        plan = arrays["replan_plan"][j]
        ax.plot(*plan[~np.isnan(plan).any(axis=1), :2].T, "-", color="tab:green", linewidth=1.5, label="current plan", zorder=4)
        horizon = f", T_h = {arrays['replan_horizon_s'][j]:.1f} s"
    else:
        horizon = ""
    max_range, half_fov = camera_of(result)
    draw_fov(ax, arrays["true_pose"][k], max_range, half_fov, facecolor="gold", alpha=0.15, edgecolor="none", zorder=0)
    ax.plot(*params["start_m"], "o", color="tab:green", markersize=6, zorder=5)
    if goal and "goal_m" in params:
        ax.plot(*params["goal_m"], "^", color="red", markersize=8, label="goal", zorder=5)
    ax.set_xlim(*params["x_range_m"])
    ax.set_ylim(*params["y_range_m"])
    ax.set_aspect("equal")
    ax.set_title(f"t = {arrays['t'][k]:.1f} s ({leg_name(result, int(arrays['leg'][k]))}){horizon}", fontsize=9)
    ax.tick_params(labelsize=7)


def label_panels(fig: Figure, axes: Sequence[Axes]) -> None:
    """Axis labels in metres on every map panel and one legend below the panels (covering no data)."""
    for ax in axes:
        ax.set_xlabel("x [m]", fontsize=8)
        ax.set_ylabel("y [m]", fontsize=8)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="outside lower center", ncol=6, fontsize=8, frameon=False)
