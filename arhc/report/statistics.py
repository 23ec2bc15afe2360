"""Statistics over seeds and the rendering of their numbers: the paired percentile bootstrap, number formats.

Tables (:mod:`.aggregate`), claims (:mod:`.claims`), figures and reports all give a mean with
its percentile-bootstrap interval over seeds (:class:`Bootstrap`, rows resampled together so
paired data stay paired) and print numbers one way (:func:`format_number`).  Also the measures
of planner compute that tables and claims are judged on (:data:`COMPUTE_MEASURES`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray


class ComputeMeasure(NamedTuple):
    """One measure of planner compute: a leg metric of the run results and how it is named."""

    metric: str  # the leg metric (run result key)
    column: str  # prefix of Table 2's ratio columns to Short: ``{column}_{leg}_ratio``
    claim_suffix: str  # suffix of the compute claims' ids
    words: str  # how the claims' statements name it


#: Measures of compute (docs/readings.md#compute-counted): CPU seconds of this implementation,
#: and its work counted; stage-evaluations are the measure that corresponds to the paper's
#: Matlab seconds.  Table 2's ratio columns and the compute claims are made for each.
COMPUTE_MEASURES = (
    ComputeMeasure("comp_s", "comp", "", "planner CPU seconds (they move with the machine and its load; the counts do not)"),
    ComputeMeasure("evaluations", "evals", "/evaluations", "cost-function evaluations"),
    ComputeMeasure(
        "stage_evaluations", "stage_evals", "/stage-evaluations", "stage-evaluations (evaluations x stages, the paper's measure)"
    ),
)


@dataclass(frozen=True)
class Bootstrap:
    """Percentile bootstrap over seeds (rows are resampled together, so paired data stay paired).

    Every call draws from a generator seeded with ``seed``: an interval does not depend on what
    was computed before it, and the same data give the same interval to the digit.
    """

    resamples: int = 4000
    confidence: float = 0.95
    seed: int = 0

    def __post_init__(self) -> None:
        if self.resamples < 1:
            raise ValueError(f"bootstrap resamples must be >= 1, got {self.resamples}")
        if not 0 < self.confidence < 1:
            raise ValueError(f"bootstrap confidence must be in (0, 1), got {self.confidence}")

    def interval(
        self, data: ArrayLike, statistic: Callable[[NDArray[np.float64]], NDArray[np.float64]]
    ) -> tuple[float, float, float]:
        """``(estimate, low, high)`` of ``statistic`` over the rows of ``data`` (``(n,)`` or ``(n, k)``).

        ``statistic`` maps a stack of samples ``(B, n, ...)`` to ``(B,)``.  Rows with a NaN are
        dropped first; no rows give NaNs.
        """
        x = np.asarray(data, dtype=float)
        keep = ~np.isnan(x).reshape(len(x), -1).any(axis=1)
        x = x[keep]
        if len(x) == 0:
            return math.nan, math.nan, math.nan
        estimate = float(statistic(x[None])[0])
        rng = np.random.default_rng(self.seed)
        draws = statistic(x[rng.integers(0, len(x), size=(self.resamples, len(x)))])
        alpha = (1.0 - self.confidence) / 2.0
        low, high = np.quantile(draws, [alpha, 1.0 - alpha])
        return estimate, float(low), float(high)

    def mean(self, values: ArrayLike) -> tuple[float, float, float]:
        """Mean and its interval."""
        return self.interval(values, lambda s: s.mean(axis=1))

    def ratio_of_means(self, numerator: ArrayLike, denominator: ArrayLike) -> tuple[float, float, float]:
        """``mean(numerator) / mean(denominator)`` over paired rows, and its interval."""
        pairs = np.column_stack([numerator, denominator])
        return self.interval(pairs, lambda s: s[..., 0].mean(axis=1) / s[..., 1].mean(axis=1))


def format_number(x: Any) -> str:
    """Compact, unit-free rendering: thousands separators for large values, 4 digits otherwise."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    x = float(x)
    if x == 0:
        return "0"
    if abs(x) >= 1000:
        return f"{x:,.0f}"
    if abs(x) >= 1e-3:
        return f"{x:.4g}"
    return f"{x:.3g}"


def format_interval(low: Any, high: Any) -> str:
    """``[low, high]`` in :func:`format_number`'s style; empty when there is no interval (NaN, None)."""
    return "" if pd.isna(low) else f"[{format_number(low)}, {format_number(high)}]"
