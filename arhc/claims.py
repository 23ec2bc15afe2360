"""The paper's claims (Sec. III-VI) tested on regenerated data.

Each claim is a declarative definition (:data:`CLAIMS`): which scenario, metric, settings and
legs it is about and which kind of comparison it states.  Evaluating it turns the data into one
or more *tests*; a test is a statistic of a data matrix whose rows are seeds (or traced runs),
its percentile-bootstrap interval (rows resampled together, so the same forest stays paired
across settings and scenarios), and an interval hypothesis on it.  A test

* **holds** when the whole confidence interval lies inside the hypothesis,
* **does not hold** when the whole interval lies outside it,
* is **inconclusive** when the interval straddles its boundary, or when it rests on fewer than
  ``min_samples`` seeds (a percentile bootstrap of 2 seeds is no evidence either way),
* is **not evaluated** when the data it needs were not produced.

A claim holds when all its tests hold, does not hold when any test does not, and is
inconclusive otherwise.  No verdict is written down anywhere but computed here.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml
from numpy.typing import NDArray

from arhc.aggregate import Bootstrap
from arhc.results import load_run, load_trace

HOLDS, FAILS, INCONCLUSIVE, NOT_EVALUATED = "holds", "does not hold", "inconclusive", "not evaluated"
NAV_LEGS = ("there", "back")
ADAPTIVE = ("Adapt0", "Adapt1", "Adapt2", "Adapt3")
NAVIGATION = ("nav-fixed", "nav-mahalanobis", "nav-info")
FOREST_SETTINGS = ("Short", "Long", *ADAPTIVE)
COLUMNS = ["claim", "level", "test", "statement", "source", "estimate", "ci_low", "ci_high", "hypothesis", "n", "verdict", "note"]

Statistic = Callable[[NDArray[np.float64]], NDArray[np.float64]]


# -- evidence --------------------------------------------------------------------------------
@dataclass(frozen=True)
class TracedRun:
    """One run's trace arrays (contract: Trace NPZ) and its identity."""

    scenario: str
    setting: str
    seed: int
    arrays: Mapping[str, NDArray[Any]]


@dataclass
class Evidence:
    """All regenerated data the claims look at."""

    legs: pd.DataFrame
    paper: Mapping[str, Any]
    fig04: pd.DataFrame | None = None
    cap_times: Mapping[str, NDArray[np.float64]] | None = None
    traces: list[TracedRun] = field(default_factory=list)

    @classmethod
    def load(
        cls,
        legs: Iterable[str | Path],
        paper: str | Path,
        fig04: str | Path | None = None,
        traces: Iterable[tuple[str | Path, str | Path]] = (),
    ) -> Evidence:
        """From legs CSVs, the paper values, Figure 4's CSV and ``(trace.npz, result.json)`` pairs.

        The CAP times of Figure 4 come from the example's geometry (``arhc.bot.case_cap_times``).
        """
        frames = [pd.read_csv(path) for path in legs]
        runs = []
        for npz, result_json in traces:
            result = load_run(result_json)
            runs.append(TracedRun(result["scenario"], result["setting"], int(result["seed"]), load_trace(npz)))
        fig04_frame = cap_times = None
        if fig04 is not None:
            from arhc.bot import case_cap_times

            fig04_frame, cap_times = pd.read_csv(fig04), case_cap_times()
        return cls(
            legs=pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["scenario", "setting", "seed", "leg"]),
            paper=yaml.safe_load(Path(paper).read_text()),
            fig04=fig04_frame,
            cap_times=cap_times,
            traces=runs,
        )

    def paired(self, columns: Iterable[tuple[str, str, str, str]]) -> pd.DataFrame | None:
        """Seeds x ``(scenario, setting, leg, metric)`` columns, seeds present in all (None if any is missing)."""
        series = []
        for scenario, setting, leg, metric in columns:
            rows = self.legs[(self.legs["scenario"] == scenario) & (self.legs["setting"] == setting) & (self.legs["leg"] == leg)]
            if rows.empty or metric not in rows.columns:
                return None
            series.append(rows.set_index("seed")[metric].astype(float).rename(f"{scenario}/{setting}/{leg}/{metric}"))
        return pd.concat(series, axis=1, join="inner").dropna().sort_index()

    def traced(self, scenario: str) -> list[TracedRun]:
        return [run for run in self.traces if run.scenario == scenario]


# -- tests -----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Hypothesis:
    """The statistic lies in the open interval ``(lower, upper)``."""

    lower: float = -math.inf
    upper: float = math.inf

    def verdict(self, low: float, high: float) -> str:
        if math.isnan(low) or math.isnan(high):
            return NOT_EVALUATED
        if low > self.lower and high < self.upper:
            return HOLDS
        if high <= self.lower or low >= self.upper:
            return FAILS
        return INCONCLUSIVE

    def __str__(self) -> str:
        if self.lower == -math.inf:
            return f"< {self.upper:.6g}"
        if self.upper == math.inf:
            return f"> {self.lower:.6g}"
        return f"in ({self.lower:.6g}, {self.upper:.6g})"


@dataclass(frozen=True)
class Test:
    """A statistic of ``data`` (rows = seeds or runs) and the hypothesis it should satisfy."""

    name: str
    data: NDArray[np.float64] | None
    statistic: Statistic
    hypothesis: Hypothesis
    resample: bool = True  # False: a deterministic quantity (no sampling over seeds)

    def evaluate(self, boot: Bootstrap, min_samples: int = 1) -> dict[str, Any]:
        """Estimate, interval and verdict; fewer than ``min_samples`` resampled rows are inconclusive."""
        row: dict[str, Any] = {"test": self.name, "hypothesis": str(self.hypothesis), "note": ""}
        if self.data is None or len(self.data) == 0:
            return {**row, "estimate": math.nan, "ci_low": math.nan, "ci_high": math.nan, "n": 0, "verdict": NOT_EVALUATED, "note": "no data"}
        if self.resample:
            estimate, low, high = boot.interval(self.data, self.statistic)
        else:
            estimate = low = high = float(self.statistic(np.asarray(self.data, dtype=float)[None])[0])
        verdict = self.hypothesis.verdict(low, high)
        if self.resample and len(self.data) < min_samples and verdict != NOT_EVALUATED:
            row["note"] = f"only {len(self.data)} sample(s) < min_samples {min_samples}; interval alone says: {verdict}"
            verdict = INCONCLUSIVE
        return {**row, "estimate": estimate, "ci_low": low, "ci_high": high, "n": len(self.data), "verdict": verdict}


def _difference_of_means(s: NDArray[np.float64]) -> NDArray[np.float64]:
    return s[..., 0].mean(axis=1) - s[..., 1].mean(axis=1)


def _ratio_of_means(s: NDArray[np.float64]) -> NDArray[np.float64]:
    return s[..., 0].mean(axis=1) / s[..., 1].mean(axis=1)


def _mean(s: NDArray[np.float64]) -> NDArray[np.float64]:
    return s[..., 0].mean(axis=1)


def _median(s: NDArray[np.float64]) -> NDArray[np.float64]:
    return np.median(s[..., 0], axis=1)


def _skew_gap(n_columns: int) -> Statistic:
    """Mean relative mean-median gap of the first ``n_columns`` minus that of the remaining ones."""

    def statistic(s: NDArray[np.float64]) -> NDArray[np.float64]:
        gap = (s.mean(axis=1) - np.median(s, axis=1)) / np.abs(np.median(s, axis=1))  # (B, k)
        return gap[:, :n_columns].mean(axis=1) - gap[:, n_columns:].mean(axis=1)

    return statistic


def _matrix(frame: pd.DataFrame | None) -> NDArray[np.float64] | None:
    return None if frame is None else frame.to_numpy(dtype=float)


# -- claim kinds -----------------------------------------------------------------------------
@dataclass(frozen=True)
class Order:
    """``metric(a) < metric(b)`` for each pair ``(a, b)`` of settings and each leg, paired by seed."""

    scenario: str
    metric: str
    legs: tuple[str, ...]
    pairs: tuple[tuple[str, str], ...]

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        return [
            Test(
                f"{self.scenario} {leg}: {self.metric} {a} < {b} (mean difference)",
                _matrix(ev.paired([(self.scenario, a, leg, self.metric), (self.scenario, b, leg, self.metric)])),
                _difference_of_means,
                Hypothesis(upper=0.0),
            )
            for leg in self.legs
            for a, b in self.pairs
        ]


@dataclass(frozen=True)
class PairedLess:
    """``lower < higher`` for each setting, paired by seed; each side is a ``(leg, metric)``.

    Two legs of one metric (the return horizon longer than the outbound one) or two metrics of
    one leg (the final error below the initial one).
    """

    scenario: str
    settings: tuple[str, ...]
    lower: tuple[str, str]
    higher: tuple[str, str]

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        (low_leg, low_metric), (high_leg, high_metric) = self.lower, self.higher
        label = f"{low_metric} {low_leg} < {high_metric} {high_leg}" if low_metric != high_metric else f"{low_metric} {low_leg} < {high_leg}"
        return [
            Test(
                f"{self.scenario} {setting}: {label} (mean difference)",
                _matrix(ev.paired([(self.scenario, setting, low_leg, low_metric), (self.scenario, setting, high_leg, high_metric)])),
                _difference_of_means,
                Hypothesis(upper=0.0),
            )
            for setting in self.settings
        ]


@dataclass(frozen=True)
class RatioNear:
    """``mean(metric, numerator) / mean(metric, denominator)`` within a factor ``ratio_band`` of the paper's."""

    scenario: str
    metric: str
    legs: tuple[str, ...]
    numerator: str
    denominator: str
    paper_table: str
    paper_columns: Mapping[str, str]  # leg -> column of the paper's table

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        tests = []
        for leg in self.legs:
            column = self.paper_columns[leg]
            reference = ev.paper[self.paper_table][self.numerator][column] / ev.paper[self.paper_table][self.denominator][column]
            band = th["ratio_band"]
            tests.append(
                Test(
                    f"{self.scenario} {leg}: {self.metric} {self.numerator}/{self.denominator} vs paper {reference:.3g}",
                    _matrix(ev.paired([(self.scenario, self.numerator, leg, self.metric), (self.scenario, self.denominator, leg, self.metric)])),
                    _ratio_of_means,
                    Hypothesis(reference / band, reference * band),
                )
            )
        return tests


@dataclass(frozen=True)
class CrossScenario:
    """``metric`` in scenario ``higher`` > in ``lower``, averaged over settings, paired by seed (same forest)."""

    metric: str
    legs: tuple[str, ...]
    settings: tuple[str, ...]
    higher: str
    lower: str

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        k = len(self.settings)

        def statistic(s: NDArray[np.float64]) -> NDArray[np.float64]:
            return s[..., :k].mean(axis=(1, 2)) - s[..., k:].mean(axis=(1, 2))

        tests = []
        for leg in self.legs:
            columns = [(self.higher, s, leg, self.metric) for s in self.settings] + [(self.lower, s, leg, self.metric) for s in self.settings]
            tests.append(
                Test(
                    f"{leg}: {self.metric} {self.higher} - {self.lower}, mean over {', '.join(self.settings)}",
                    _matrix(ev.paired(columns)),
                    statistic,
                    Hypothesis(lower=0.0),
                )
            )
        return tests


@dataclass(frozen=True)
class SkewGap:
    """Relative mean-median gap of ``metric`` larger in each of ``scenarios`` than in ``reference``."""

    metrics: tuple[str, ...]
    legs: tuple[str, ...]
    settings: tuple[str, ...]
    scenarios: tuple[str, ...]
    reference: str

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        k = len(self.settings)
        tests = []
        for scenario in self.scenarios:
            for metric in self.metrics:
                for leg in self.legs:
                    columns = [(scenario, s, leg, metric) for s in self.settings] + [(self.reference, s, leg, metric) for s in self.settings]
                    tests.append(
                        Test(
                            f"{leg}: {metric} (mean - median)/median, {scenario} minus {self.reference}",
                            _matrix(ev.paired(columns)),
                            _skew_gap(k),
                            Hypothesis(lower=0.0),
                        )
                    )
        return tests


@dataclass(frozen=True)
class Threshold:
    """``statistic`` ("mean" or "median") of ``metric`` for one setting above/below a configured threshold."""

    scenario: str
    setting: str
    leg: str
    metric: str
    statistic: str
    threshold: str  # key of the claims thresholds
    below: bool

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        value = th[self.threshold]
        hypothesis = Hypothesis(upper=value) if self.below else Hypothesis(lower=value)
        return [
            Test(
                f"{self.scenario} {self.setting}: {self.statistic} {self.metric} {'<' if self.below else '>'} {value:g}",
                _matrix(ev.paired([(self.scenario, self.setting, self.leg, self.metric)])),
                _median if self.statistic == "median" else _mean,
                hypothesis,
            )
        ]


def largest_rise(series: NDArray[np.float64]) -> float:
    """Largest step-to-step increase of a series relative to its range (0 for a non-increasing one)."""
    x = np.asarray(series, dtype=float)
    x = x[~np.isnan(x)]
    if len(x) < 2:
        return math.nan
    span = float(x.max() - x.min())
    return 0.0 if span == 0 else float(max(np.diff(x).max(), 0.0) / span)


@dataclass(frozen=True)
class TraceMonotone:
    """A trace series of each traced run rises somewhere (``rises``) or never rises (monotone decrease).

    Per run the statistic is :func:`largest_rise`; its mean over traced runs is compared with
    the ``monotone_rel_tol`` threshold.
    """

    scenario: str
    series: str
    rises: bool

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        runs = [run for run in ev.traced(self.scenario) if self.series in run.arrays]
        data = np.array([[largest_rise(run.arrays[self.series])] for run in runs]) if runs else None
        tol = th["monotone_rel_tol"]
        return [
            Test(
                f"{self.scenario}: largest rise of {self.series} / its range, mean over {len(runs)} traced run(s)",
                data,
                _mean,
                Hypothesis(lower=tol) if self.rises else Hypothesis(upper=tol),
            )
        ]


@dataclass(frozen=True)
class TraceLateVsEarly:
    """Mean of a trace series over the last fraction of each run minus over the first fraction > 0."""

    scenario: str
    series: str
    time: str

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        fraction = th["early_late_fraction"]
        rows = []
        for run in ev.traced(self.scenario):
            if self.series not in run.arrays or self.time not in run.arrays:
                continue
            t, x = np.asarray(run.arrays[self.time], dtype=float), np.asarray(run.arrays[self.series], dtype=float)
            t0, t1 = t.min(), t.max()
            early = x[t <= t0 + fraction * (t1 - t0)]
            late = x[t >= t1 - fraction * (t1 - t0)]
            rows.append([np.nanmean(late) - np.nanmean(early)])
        return [
            Test(
                f"{self.scenario}: mean {self.series} in the last minus the first {fraction:.0%} of the run",
                np.array(rows) if rows else None,
                _mean,
                Hypothesis(lower=0.0),
            )
        ]


@dataclass(frozen=True)
class PeakAtCap:
    """Figure 4: the time of the largest information velocity of ``criterion`` is within tolerance of a CAP."""

    criterion: str
    quantity: str = "velocity"

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        tol = th["peak_tolerance_s"]
        if ev.fig04 is None or ev.cap_times is None:
            return [Test(f"Fig. 4 {self.criterion}: peak of {self.quantity} - CAP time", None, _mean, Hypothesis(-tol, tol))]
        tests = []
        for case, caps in ev.cap_times.items():
            rows = ev.fig04[(ev.fig04["criterion"] == self.criterion) & (ev.fig04["case"] == case)].dropna(subset=[self.quantity])
            if rows.empty:
                tests.append(Test(f"Fig. 4 {self.criterion} {case}: peak of {self.quantity} - CAP time", None, _mean, Hypothesis(-tol, tol)))
                continue
            t_peak = float(rows["t"].to_numpy()[np.argmax(rows[self.quantity].to_numpy())])
            offset = t_peak - float(np.asarray(caps)[np.argmin(np.abs(np.asarray(caps) - t_peak))])
            tests.append(
                Test(
                    f"Fig. 4 {self.criterion} {case}: peak of {self.quantity} at {t_peak:g} s minus nearest CAP time",
                    np.array([[offset]]),
                    _mean,
                    Hypothesis(-tol, tol),
                    resample=False,
                )
            )
        return tests


@dataclass(frozen=True)
class Claim:
    """One statement of the paper and the comparison that tests it."""

    id: str
    statement: str
    source: str
    kind: Any  # one of the claim kinds above: has ``tests(evidence, thresholds) -> list[Test]``


#: The claims of the paper, in the order of the text.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "a-optimality-peaks-at-cap",
        "A-optimality information velocity peaks at the closest approach point (BOT example).",
        "Sec. III, Fig. 4",
        PeakAtCap("A"),
    ),
    *(
        Claim(
            f"compute-between-short-and-long/{scenario}",
            f"{scenario}: the compute of each adaptive setting falls between Short and Long, on both legs.",
            "Sec. V.A, VI",
            Order(scenario, "comp_s", NAV_LEGS, tuple(p for a in ADAPTIVE for p in (("Short", a), (a, "Long")))),
        )
        for scenario in NAVIGATION
    ),
    Claim(
        "long-short-compute-ratio",
        "Long uses about 3.9 times the compute of Short (Table 2, both legs).",
        "Sec. V.A.1, Table 2",
        RatioNear("nav-fixed", "comp_s", NAV_LEGS, "Long", "Short", "table2", {"there": "comp_there", "back": "comp_back"}),
    ),
    Claim(
        "long-cost-below-short",
        "The long horizon achieves a lower final cost than the short horizon (fixed-radius obstacles).",
        "Sec. V.A.1",
        Order("nav-fixed", "cost", NAV_LEGS, (("Long", "Short"),)),
    ),
    Claim(
        "adaptive-cost-below-fixed",
        "Each adaptive setting achieves a lower final cost than either fixed horizon (fixed-radius obstacles).",
        "Sec. V.A.1, VI",
        Order("nav-fixed", "cost", NAV_LEGS, tuple(p for a in ADAPTIVE for p in ((a, "Short"), (a, "Long")))),
    ),
    Claim(
        "adaptive-horizon-longer-on-return",
        "The adaptive planning horizon is short outbound (new, uncertain trees) and longer on the return leg.",
        "Sec. V.A.1, Fig. 5",
        PairedLess("nav-fixed", ("Adapt1", "Adapt2", "Adapt3"), ("there", "mean_horizon_s"), ("back", "mean_horizon_s")),
    ),
    Claim(
        "mahalanobis-outliers-skew",
        "Dead-end backtracking with Mahalanobis obstacles skews cost and compute (mean-median gap larger than with fixed-radius obstacles).",
        "Sec. V.A.2-3, Figs. 7-8",
        SkewGap(("cost", "comp_s"), NAV_LEGS, FOREST_SETTINGS, ("nav-mahalanobis", "nav-info"), "nav-fixed"),
    ),
    Claim(
        "info-cost-degrades-navigation",
        "Including the information cost degrades navigation performance (navigation + control cost higher than without it).",
        "Sec. V.A.3, Table 4",
        CrossScenario("cost", NAV_LEGS, FOREST_SETTINGS, "nav-info", "nav-mahalanobis"),
    ),
    Claim(
        "exploration-error-decreases",
        "Exploration reduces the error of the landmark position estimates.",
        "Sec. V.B, Fig. 10",
        PairedLess("exploration", FOREST_SETTINGS, ("explore", "final_mean_error_m"), ("explore", "initial_mean_error_m")),
    ),
    Claim(
        "exploration-info-cost-non-monotone",
        "The exploration information cost is not monotonically decreasing.",
        "Sec. V.B, Fig. 10",
        TraceMonotone("exploration", "info_cost", rises=True),
    ),
    Claim(
        "intercept-case1-intercepts",
        "With the information cost only (Case1) the aircraft still intercepts the target.",
        "Sec. V.C, Table 6",
        Threshold("intercept", "Case1", "intercept", "cap_m", "median", "intercept_cap_m", below=True),
    ),
    Claim(
        "intercept-case4-smallest-cap",
        "Heading straight at the target (Case4) gives the closest approach.",
        "Sec. V.C, Table 6",
        Order("intercept", "cap_m", ("intercept",), (("Case4", "Case1"), ("Case4", "Case2"), ("Case4", "Case3"))),
    ),
    Claim(
        "intercept-case1-lower-covariance",
        "Information gathering (Case1) ends with a smaller target covariance than heading straight at it (Case4).",
        "Sec. V.C, Table 6",
        Order("intercept", "trace_P_final_m2", ("intercept",), (("Case1", "Case4"),)),
    ),
    Claim(
        "standoff-horizon-short-early-long-late",
        "In standoff tracking the planning horizon is short at the beginning and long once the estimate settles.",
        "Sec. V.D, Fig. 13",
        TraceLateVsEarly("standoff", "horizon_s", "snap_t"),
    ),
    Claim(
        "standoff-target-in-view",
        "The information cost keeps the target in view most of the time.",
        "Sec. V.D, Fig. 12",
        Threshold("standoff", "Adapt", "standoff", "in_view_fraction", "mean", "in_view_majority", below=False),
    ),
)


def combine(verdicts: Iterable[str]) -> str:
    """Verdict of a claim from those of its tests."""
    verdicts = list(verdicts)
    if not verdicts or all(v == NOT_EVALUATED for v in verdicts):
        return NOT_EVALUATED
    if FAILS in verdicts:
        return FAILS
    if all(v == HOLDS for v in verdicts):
        return HOLDS
    return INCONCLUSIVE


def evaluate(evidence: Evidence, bootstrap: Bootstrap, claims: Iterable[Claim] = CLAIMS, **thresholds: float) -> pd.DataFrame:
    """One row per test (``level == "test"``) and per claim (``level == "claim"``) with its verdict."""
    rows = []
    for claim in claims:
        tests = [test.evaluate(bootstrap, int(thresholds["min_samples"])) for test in claim.kind.tests(evidence, thresholds)]
        common = {"claim": claim.id, "statement": claim.statement, "source": claim.source}
        rows.append({**common, "level": "claim", "test": "", "n": sum(t["n"] for t in tests), "verdict": combine(t["verdict"] for t in tests), "note": ""})
        rows.extend({**common, "level": "test", **test} for test in tests)
    return pd.DataFrame(rows, columns=COLUMNS)
