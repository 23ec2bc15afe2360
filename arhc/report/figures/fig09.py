"""Figure 9: snapshots of one exploration run (Sec. V.B, Adapt1).

Every tree starts with a prior estimate (3-sigma ellipses of P0 = 40 I m^2); the ellipses
shrink where the aircraft has looked.  The legend sits below the panels, so it covers no tree.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from matplotlib.figure import Figure

from arhc.report.figures.common import draw_forest_panel, grid, label_panels, load_run, single, snapshot_times


def render(traces: Sequence[str | Path], results: Sequence[str | Path], snapshots: Sequence[float]) -> Figure:
    """Snapshots of the traced exploration run at the given fractions of its duration."""
    arrays, result = load_run(single(traces), single(results))
    times = snapshot_times(arrays["t"], snapshots)
    fig, axes = grid(len(times))
    for ax, t in zip(axes, times):
        draw_forest_panel(ax, arrays, result, t, goal=False)
    label_panels(fig, axes)
    fig.suptitle(f"Exploration, {result['setting']}, seed {result['seed']}", fontsize=11)
    return fig
