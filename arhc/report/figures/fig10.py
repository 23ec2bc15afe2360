"""Figure 10: exploration information cost vs time (Sec. V.B), beside the landmark error.

The paper notes the information cost (built on the *relative* covariance) is not monotone
although the landmark error decreases; both are drawn so the contrast is visible.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from arhc.report.figures.common import load_run, single


def render(traces: Sequence[str | Path], results: Sequence[str | Path]) -> Figure:
    arrays, result = load_run(single(traces), single(results))
    fig, ax = plt.subplots(figsize=(6.4, 4.0), constrained_layout=True)
    ax.plot(arrays["snap_t"], arrays["info_cost"], color="tab:blue", label="information cost")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("information cost", color="tab:blue")
    ax.grid(alpha=0.3)
    error = ax.twinx()
    error.plot(arrays["snap_t"], arrays["mean_error"], color="tab:red", linestyle="--", label="mean landmark error")
    error.set_ylabel("mean landmark position error [m]", color="tab:red")
    ax.set_title(f"Exploration, {result['setting']}, seed {result['seed']}", fontsize=10)
    return fig
