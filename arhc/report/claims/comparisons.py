"""What a claim measures: comparisons of run results, of traced runs and of the Fig. 4 example.

Each comparison turns the evidence into tests (:class:`.engine.Test`): a statistic of a matrix
whose rows are seeds (or traced runs) and an interval hypothesis on it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from .engine import DECIDES, TIMING, Comparison, Evidence, Hypothesis, Statistic, Test, TracedRun, role_of
from .trace_metrics import largest_rise

FIG4_CASES = ("single", "cooperative")


def _difference_of_means(s: NDArray[np.float64]) -> NDArray[np.float64]:
    return s[..., 0].mean(axis=1) - s[..., 1].mean(axis=1)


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


def _fixed(name: str, value: float | None, hypothesis: Hypothesis) -> Test:
    """A deterministic test (one number, no seeds); ``None`` means its data are missing."""
    return Test(name, None if value is None else np.array([[value]]), _mean, hypothesis, resample=False)



# -- comparisons of run results (one row per seed) --------------------------------------------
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
                role=role_of(self.metric),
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
                role=role_of(low_metric, high_metric),
            )
            for setting in self.settings
        ]


@dataclass(frozen=True)
class LegEffectRatio:
    """An effect on leg ``large`` is positive and at least ``factor`` times the effect on leg ``small``.

    The effect on a leg is the mean ``metric`` of the ``reference`` settings minus that of the
    ``treated`` settings (the reduction the treatment brings), paired by seed.  Tested linearly,
    ``effect(large) - factor * effect(small) > 0`` together with ``effect(large) > 0``: a ratio
    of two differences near zero has no usable interval and flips sign with its denominator.
    """

    scenario: str
    metric: str
    reference: tuple[str, ...]
    treated: tuple[str, ...]
    small: str
    large: str
    factor: str  # key of the claims thresholds
    paper_table: str
    paper_columns: Mapping[str, str]  # leg -> column of the paper's table

    def _paper_effect(self, ev: Evidence, leg: str) -> float:
        table, column = ev.paper[self.paper_table], self.paper_columns[leg]
        return float(np.mean([table[s][column] for s in self.reference]) - np.mean([table[s][column] for s in self.treated]))

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        factor, r, width = th[self.factor], len(self.reference), len(self.reference) + len(self.treated)
        columns = [(self.scenario, s, leg, self.metric) for leg in (self.small, self.large) for s in (*self.reference, *self.treated)]
        data = _matrix(ev.paired(columns))

        def effect(s: NDArray[np.float64], block: int) -> NDArray[np.float64]:
            b = s[..., block * width : (block + 1) * width]
            return b[..., :r].mean(axis=(1, 2)) - b[..., r:].mean(axis=(1, 2))

        paper = self._paper_effect(ev, self.large) / self._paper_effect(ev, self.small)
        effect_name = f"{self.metric} of {', '.join(self.reference)} minus {', '.join(self.treated)}"
        return [
            Test(f"{self.scenario} {self.large}: {effect_name} (mean)", data, lambda s: effect(s, 1), Hypothesis(lower=0.0),
                 role=role_of(self.metric)),
            Test(
                f"{self.scenario}: that effect {self.large} - {factor:g} x {self.small} (paper's ratio {paper:.3g})",
                data,
                lambda s: effect(s, 1) - factor * effect(s, 0),
                Hypothesis(lower=0.0),
                role=role_of(self.metric),
            ),
        ]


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
                    role=role_of(self.metric),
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
                            role=role_of(metric),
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
                role=role_of(self.metric),
            )
        ]


# -- comparisons of traced runs ----------------------------------------------------------------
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
                np.array(rows),
                _mean,
                Hypothesis(lower=0.0),
            )
        ]


@dataclass(frozen=True)
class TraceChange:
    """Each epoch ``series`` of the traced runs ends above (``increases``) or below where it started.

    Per run the statistic is the last minus the first defined value; its mean over traced runs
    (all settings of the scenario) is compared with 0.
    """

    scenario: str
    series: tuple[Callable[[TracedRun], NDArray[np.float64]], ...]
    increases: bool

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        tests = []
        for series in self.series:
            rows = []
            for run in ev.traced(self.scenario):
                x = series(run)
                x = x[~np.isnan(x)]
                if len(x) >= 2:
                    rows.append([x[-1] - x[0]])
            tests.append(
                Test(
                    f"{self.scenario}: {series.__name__} last minus first epoch, mean over {len(rows)} traced run(s)",
                    np.array(rows),
                    _mean,
                    Hypothesis(lower=0.0) if self.increases else Hypothesis(upper=0.0),
                )
            )
        return tests


@dataclass(frozen=True)
class TraceOrder:
    """``quantity(a) < quantity(b)`` of traced runs for each pair ``(a, b)`` of settings, paired by seed."""

    scenario: str
    quantity: Callable[[TracedRun], float]
    pairs: tuple[tuple[str, str], ...]

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        values = {(run.setting, run.seed): self.quantity(run) for run in ev.traced(self.scenario)}
        tests = []
        for a, b in self.pairs:
            seeds = sorted({seed for setting, seed in values if setting == a} & {seed for setting, seed in values if setting == b})
            tests.append(
                Test(
                    f"{self.scenario}: {self.quantity.__name__} {a} < {b} (mean difference over {len(seeds)} traced seed(s))",
                    np.array([[values[a, seed], values[b, seed]] for seed in seeds]),
                    _difference_of_means,
                    Hypothesis(upper=0.0),
                )
            )
        return tests


@dataclass(frozen=True)
class TraceNegative:
    """A per-run quantity of the traced runs is below 0 on average (runs where it is NaN left out)."""

    scenario: str
    quantity: Callable[[TracedRun], float]

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        values = [self.quantity(run) for run in ev.traced(self.scenario)]
        rows = [[v] for v in values if not math.isnan(v)]
        return [
            Test(
                f"{self.scenario}: {self.quantity.__name__}, mean over {len(rows)} of {len(values)} traced run(s)",
                np.array(rows),
                _mean,
                Hypothesis(upper=0.0),
            )
        ]


# -- comparisons of the Figure 4 example (deterministic) --------------------------------------
@dataclass(frozen=True)
class PeakAtCap:
    """Figure 4: the peak of ``quantities`` of each criterion and case lies at (or just past) a CAP time.

    The peak may precede the nearest CAP by at most ``peak_tolerance_s`` and follow it by at
    most the threshold named ``after`` (``peak_tolerance_s``: "at"; ``peak_just_past_s``: "at or
    just past").
    """

    criteria: tuple[str, ...]
    quantities: tuple[str, ...] = ("velocity",)
    after: str = "peak_tolerance_s"

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        hypothesis = Hypothesis(-th["peak_tolerance_s"], th[self.after])
        tests = []
        for criterion in self.criteria:
            for case in FIG4_CASES:
                for quantity in self.quantities:
                    series = ev.fig04_series(criterion, case, quantity)
                    if series is None or ev.cap_times is None:
                        tests.append(_fixed(f"Fig. 4 {criterion} {case}: peak of {quantity} - CAP time", None, hypothesis))
                        continue
                    t, x = series
                    t_peak, caps = float(t[np.argmax(x)]), np.asarray(ev.cap_times[case], dtype=float)
                    offset = t_peak - float(caps[np.argmin(np.abs(caps - t_peak))])
                    tests.append(_fixed(f"Fig. 4 {criterion} {case}: peak of {quantity} at {t_peak:g} s minus nearest CAP time", offset, hypothesis))
        return tests


@dataclass(frozen=True)
class Fig4NeverFalls:
    """Figure 4: the information of each criterion and case never decreases.

    Statistic: :func:`largest_rise` of the negated series (its largest fall relative to its
    range), below ``monotone_rel_tol``.
    """

    criteria: tuple[str, ...]

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        tests = []
        for criterion in self.criteria:
            for case in FIG4_CASES:
                series = ev.fig04_series(criterion, case, "information")
                fall = None if series is None else largest_rise(-series[1])
                tests.append(_fixed(f"Fig. 4 {criterion} {case}: largest fall of the information / its range", fall, Hypothesis(upper=th["monotone_rel_tol"])))
        return tests


@dataclass(frozen=True)
class Fig4VelocityFalls:
    """Figure 4: the information velocity of each criterion and case ends below its peak.

    Statistic: ``1 - v_end / v_peak``, above ``monotone_rel_tol``.
    """

    criteria: tuple[str, ...]

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        tests = []
        for criterion in self.criteria:
            for case in FIG4_CASES:
                series = ev.fig04_series(criterion, case, "velocity")
                fall = None if series is None else 1.0 - series[1][-1] / series[1].max()
                tests.append(_fixed(f"Fig. 4 {criterion} {case}: 1 - final velocity / peak velocity", fall, Hypothesis(lower=th["monotone_rel_tol"])))
        return tests


@dataclass(frozen=True)
class Fig4Cooperative:
    """Figure 4: the cooperative information velocity is at least the single-UAV one at every time.

    Statistic: the smallest ``v_cooperative - v_single`` over time relative to the largest
    single-UAV velocity, above ``-monotone_rel_tol``.
    """

    criteria: tuple[str, ...]

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        tests = []
        for criterion in self.criteria:
            single, both = ev.fig04_series(criterion, "single", "velocity"), ev.fig04_series(criterion, "cooperative", "velocity")
            gap = None
            if single is not None and both is not None:
                common, i, j = np.intersect1d(single[0], both[0], return_indices=True)
                gap = float(np.min(both[1][j] - single[1][i]) / single[1].max()) if len(common) else None
            tests.append(_fixed(f"Fig. 4 {criterion}: min over time of (cooperative - single velocity) / peak single velocity", gap,
                                Hypothesis(lower=-th["monotone_rel_tol"])))
        return tests


# -- several comparisons as one claim's ---------------------------------------------------------
@dataclass(frozen=True)
class Joint:
    """The tests of several comparisons as those of one claim: the cases of one sentence of the paper.

    ``parts`` are ``(role, comparison)`` pairs.  ``DECIDES`` keeps each test's own role, ``SHOWN``
    makes the part's tests shown (another measure of the same quantity); a timing test stays
    timing either way.
    """

    parts: tuple[tuple[str, Comparison], ...]

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]:
        return [
            test if role == DECIDES or test.role == TIMING else replace(test, role=role)
            for role, comparison in self.parts
            for test in comparison.tests(ev, th)
        ]
