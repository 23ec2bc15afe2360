"""The paper's claims (Sec. III-VI) tested on regenerated data.

* :mod:`.engine`: the evidence, tests (a statistic of seeds, its bootstrap interval and an
  interval hypothesis), claims and their verdicts (holds, does not hold, inconclusive, not
  evaluated; identities of the model apart);
* :mod:`.comparisons`: what a claim measures (orders of settings, ratios, traces, Fig. 4);
* :mod:`.trace_metrics`: quantities of one traced run;
* :mod:`.catalogue`: the claims of the paper, each with its verbatim quote and section.

:func:`evaluate` judges the catalogue's claims (or any others) on the evidence.
"""

from __future__ import annotations

from collections.abc import Iterable

import pandas as pd

from arhc.report.statistics import Bootstrap

from . import engine
from .catalogue import (
    ADAPTIVE,
    CLAIM_IDS,
    CLAIMS,
    CRITERIA,
    FIXED,
    FOREST_SETTINGS,
    INTERCEPT_CASES,
    NAV_LEGS,
    NAVIGATION,
)
from .comparisons import (
    FIG4_CASES,
    CrossScenario,
    Fig4Cooperative,
    Fig4NeverFalls,
    Fig4VelocityFalls,
    Joint,
    LegEffectRatio,
    Order,
    PairedLess,
    PeakAtCap,
    SkewGap,
    Threshold,
    TraceChange,
    TraceLateVsEarly,
    TraceMonotone,
    TraceNegative,
    TraceOrder,
)
from .engine import (
    ALL,
    ANY,
    COLUMNS,
    DECIDES,
    FAILS,
    GOAL_LEGS,
    HOLDS,
    IDENTITY,
    INCONCLUSIVE,
    NOT_EVALUATED,
    RESULT,
    SHOWN,
    TIMING,
    Claim,
    Comparison,
    Evidence,
    Hypothesis,
    Test,
    TracedRun,
    combine,
    evidence_line,
    load_traced_runs,
    role_of,
)
from .trace_metrics import (
    aircraft_error,
    horizon_change_out_of_view,
    largest_rise,
    relative_error,
    target_error,
    target_in_view,
    total_turn_rad,
)


def evaluate(evidence: Evidence, bootstrap: Bootstrap, claims: Iterable[Claim] = CLAIMS, **thresholds: float) -> pd.DataFrame:
    """:func:`.engine.evaluate` of ``claims``, by default the paper's (:data:`.catalogue.CLAIMS`)."""
    return engine.evaluate(evidence, bootstrap, claims, **thresholds)
