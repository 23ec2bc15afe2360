"""Figure 5: snapshots of one navigation run (Sec. V.A.1, Adapt1, fixed-radius obstacles).

Outbound, new and uncertain trees keep the adaptive horizon short; on the return leg the trees
are known and the horizon lengthens (the planning horizon is in each panel's title).  The
legend sits below the panels, so it covers no tree.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from matplotlib.figure import Figure

from arhc.report.figures.common import draw_forest_panel, grid, label_panels, load_run, single, snapshot_times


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
        One panel per snapshot, positions in metres, one legend below the panels.
    """
    arrays, result = load_run(single(traces), single(results))
    times = snapshot_times(arrays["t"], snapshots)
    fig, axes = grid(len(times))
    for ax, t in zip(axes, times):
        draw_forest_panel(ax, arrays, result, t)
    label_panels(fig, axes)
    fig.suptitle(f"Navigation, {result['scenario']} {result['setting']}, seed {result['seed']}", fontsize=11)
    return fig
