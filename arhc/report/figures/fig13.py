"""Figure 13: information cost and planning horizon vs time in the standoff run (Sec. V.D).

(The paper's caption repeats Figure 10's; its text describes this plot.)  The horizon is short
while the initial uncertainty falls quickly and long once it settles; it shrinks again when the
target leaves both fields of view.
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
    ax.semilogy(arrays["snap_t"], arrays["info_cost"], color="tab:blue")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("information cost", color="tab:blue")
    ax.grid(alpha=0.3)
    horizon = ax.twinx()
    horizon.step(arrays["snap_t"], arrays["horizon_s"], where="post", color="tab:red", linewidth=1.0)
    if "replan_t" in arrays:
        horizon.plot(arrays["replan_t"], arrays["replan_horizon_s"], ".", color="tab:red", markersize=3)
    horizon.set_ylabel("planning horizon [s]", color="tab:red")
    ax.set_title(f"Cooperative standoff, seed {result['seed']}: information cost and planning horizon", fontsize=10)
    return fig
