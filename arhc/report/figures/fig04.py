"""Figure 4: information, information velocity and acceleration of the BOT example (Sec. III).

A 3 x 3 grid: rows are the information ``eta`` (eqs. 29-31), its velocity and its acceleration;
columns the D, A and E criteria.  Each panel shows UAV 1 alone and both UAVs, with open
circles where each UAV is at its closest approach point (CAP).  :func:`render` draws it from the
example's data and CAP times, written by :func:`arhc.sim.bearings_only.write_example` (rule
``bearings_only_example``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from matplotlib.figure import Figure  # noqa: E402

from arhc.sim.bearings_only import CASES, CRITERIA, case_cap_times, read_cap_times  # noqa: E402

CASE_STYLE = {
    "single": {"color": "tab:blue", "linestyle": "--", "label": "UAV 1 only"},
    "cooperative": {"color": "tab:red", "linestyle": "-", "label": "cooperative (UAV 1 + 2)"},
}
CRITERION_TITLE = {
    "D": r"D-optimality, $\eta_D = \det\,\mathbf{I}_F$",
    "A": r"A-optimality, $\eta_A = \mathrm{tr}\,\mathbf{I}_F$",
    "E": r"E-optimality, $\eta_E = \lambda_{\min}(\mathbf{I}_F)$",
}
CRITERION_UNIT = {"D": "m$^{-4}$", "A": "m$^{-2}$", "E": "m$^{-2}$"}
SPIKE_QUANTILES = (0.01, 0.99)  # robust range of a panel; samples far outside it are off scale
SPIKE_PAD = 0.25  # fraction of the robust range added on each side before a sample counts as a spike
ROWS = (
    ("information", r"$\eta_%s$", ""),  # %s: the criterion letter
    ("velocity", r"$\dot\eta_%s$", r" s$^{-1}$"),
    ("acceleration", r"$\ddot\eta_%s$", r" s$^{-2}$"),
)


def _clip_spikes(ax: plt.Axes, t: np.ndarray, y: np.ndarray) -> None:
    """Keep isolated spikes from flattening a panel: clip the y-axis and label the extremes.

    Differences of ``lambda_min`` jump where two eigenvalues cross (a kink of eq. 31), giving
    one-sample spikes in the E-optimality acceleration that are real but would hide the rest.
    """
    lo, hi = np.quantile(y, SPIKE_QUANTILES)
    pad = SPIKE_PAD * (hi - lo)
    bottom, top = max(y.min(), lo - pad), min(y.max(), hi + pad)
    if bottom == y.min() and top == y.max():
        return
    margin = 0.05 * (top - bottom)
    ax.set_ylim(bottom - margin, top + margin)
    for index in (np.argmin(y), np.argmax(y)):
        if bottom <= y[index] <= top:
            continue
        below = y[index] < bottom
        ax.annotate(
            f"off scale: {y[index]:.3g} at t = {t[index]:g} s",
            xy=(t[index], bottom - margin if below else top + margin),
            xytext=(0.33, 0.08 if below else 0.92),
            textcoords="axes fraction",
            ha="center",
            va="center",
            fontsize=8,
            arrowprops={"arrowstyle": "->", "color": "0.3", "linewidth": 0.8},
        )


def render(data: str | Path, cap_times: str | Path) -> Figure:
    """Figure 4 from the example's data (CSV) and CAP times (JSON) of :func:`arhc.sim.bearings_only.write_example`."""
    return figure4(pd.read_csv(data), read_cap_times(cap_times))


def figure4(df: pd.DataFrame, cap_times: Mapping[str, Sequence[float]] | None = None) -> Figure:
    """Draw Figure 4 from the long-form frame of :func:`arhc.sim.bearings_only.bot_example`.

    Parameters
    ----------
    df : columns ``t, criterion, case, information, velocity, acceleration``.
    cap_times : CAP time(s) [s] per case (one per UAV in the case); ``None`` uses the
        example's defaults (:func:`arhc.sim.bearings_only.case_cap_times`).
    """
    missing = {"t", "criterion", "case", "information", "velocity", "acceleration"} - set(df.columns)
    if missing:
        raise ValueError(f"df lacks columns {sorted(missing)}")
    caps = case_cap_times() if cap_times is None else cap_times
    unknown = set(caps) - set(CASES)
    if unknown:
        raise ValueError(f"cap_times has unknown cases {sorted(unknown)}; expected {CASES}")

    fig, axes = plt.subplots(3, 3, figsize=(11.0, 8.0), sharex=True, constrained_layout=True)
    for col, criterion in enumerate(CRITERIA):
        for row, (quantity, symbol, rate_unit) in enumerate(ROWS):
            ax = axes[row, col]
            panel_t, panel_y = [], []
            for case in CASES:
                part = df[(df["criterion"] == criterion) & (df["case"] == case)].sort_values("t")
                t, y = part["t"].to_numpy(), part[quantity].to_numpy()
                defined = np.isfinite(y)
                ax.plot(t[defined], y[defined], linewidth=1.4, **CASE_STYLE[case])
                panel_t.append(t[defined])
                panel_y.append(y[defined])
                for t_cap in caps.get(case, ()):
                    ax.plot(
                        t_cap,
                        np.interp(t_cap, t[defined], y[defined]),
                        marker="o",
                        markersize=7,
                        markerfacecolor="none",
                        markeredgecolor=CASE_STYLE[case]["color"],
                        markeredgewidth=1.4,
                        linestyle="none",
                    )
            if quantity == "information":
                ax.set_yscale("log")  # from the weak prior to thousands of measurements
            else:
                ax.axhline(0.0, color="0.6", linewidth=0.6, zorder=0)
                _clip_spikes(ax, np.concatenate(panel_t), np.concatenate(panel_y))
            unit = CRITERION_UNIT[criterion] + rate_unit
            ax.set_ylabel(f"{symbol % criterion} [{unit}]")
            ax.grid(True, which="major", linewidth=0.4, alpha=0.5)
            if row == 0:
                ax.set_title(CRITERION_TITLE[criterion], fontsize=10)
            if row == 2:
                ax.set_xlabel("time $t$ [s]")
    t_max = df["t"].max()
    axes[0, 0].set_xlim(0.0, t_max)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    every_uav = max(caps.values(), key=len, default=())  # the case with the most UAVs lists them all
    cap_label = "closest approach (CAP): " + ", ".join(f"UAV {i + 1} at {c:g} s" for i, c in enumerate(every_uav))
    cap_marker = plt.Line2D(
        [], [], marker="o", markerfacecolor="none", markeredgecolor="0.2", linestyle="none", label=cap_label
    )
    fig.legend(
        handles + [cap_marker],
        labels + [cap_marker.get_label()],
        loc="outside upper center",
        ncol=3,
        frameon=False,
    )
    return fig
