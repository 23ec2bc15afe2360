"""The paper's claims (Sec. III-VI) tested on regenerated data.

Each claim is a declarative definition (:data:`CLAIMS`): the sentence of the paper it tests (a
short verbatim quote and its section), what is measured in this reproduction's terms, and the
comparison that measures it (which scenario, metric, settings, legs or traced runs).  Evaluating
it turns the data into one or more *tests*; a test is a statistic of a data matrix whose rows
are seeds (or traced runs), its percentile-bootstrap interval (rows resampled together, so the
same forest stays paired across settings and scenarios), and an interval hypothesis on it.  A test

* **holds** when the whole confidence interval lies inside the hypothesis,
* **does not hold** when the whole interval lies outside it,
* is **inconclusive** when the interval straddles its boundary, or when it rests on fewer than
  ``min_samples`` seeds (a percentile bootstrap of 2 seeds is no evidence either way),
* is **not evaluated** when the data it needs were not produced.

A claim holds when all its tests hold, does not hold when any test does not, and is
inconclusive otherwise (a claim quantified over "some" case, such as "not always better",
holds when any test holds and does not hold when every test does not).

Some statements of the paper are **identities** of the model: true for any data, e.g. the
A-optimality information velocity is a sum of ``1 / (r^2 sigma^2)`` and so peaks at minimum
range whatever the prior.  Such a claim carries the one-line reason (``Claim.identity``); its
verdict is ``identity``, never counted as a reproduced result, and its tests are reported as a
numerical check of the code.  No verdict is written down anywhere but computed here.
"""

from __future__ import annotations

import functools
import math
from collections import Counter
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import pandas as pd
import yaml
from numpy.typing import NDArray

from arhc.report.aggregate import Bootstrap, format_number
from arhc.sim.dynamics import wrap_angle
from arhc.run_result import load_run, load_trace
from arhc.sim.sensors import Camera

HOLDS, FAILS, INCONCLUSIVE, NOT_EVALUATED = "holds", "does not hold", "inconclusive", "not evaluated"
IDENTITY = "identity"  # the verdict of a claim that is an identity of the model (not a result)
RESULT = "result"  # the kind of every other claim
ALL, ANY = "all", "any"  # a claim about every case, or about some case
NAV_LEGS = ("there", "back")
FIXED = ("Short", "Long")
ADAPTIVE = ("Adapt0", "Adapt1", "Adapt2", "Adapt3")
NAVIGATION = ("nav-fixed", "nav-mahalanobis", "nav-info")
FOREST_SETTINGS = (*FIXED, *ADAPTIVE)
INTERCEPT_CASES = ("Case1", "Case2", "Case3", "Case4")
CRITERIA = ("D", "A", "E")
FIG4_CASES = ("single", "cooperative")
COLUMNS = [
    "claim", "level", "kind", "test", "statement", "quote", "source",
    "estimate", "ci_low", "ci_high", "hypothesis", "n", "verdict", "note", "evidence",
]  # fmt: skip

Statistic = Callable[[NDArray[np.float64]], NDArray[np.float64]]


# -- evidence --------------------------------------------------------------------------------
#: Legs that end at a goal region (navigation); a claim over them says how many reached it.
GOAL_LEGS = ("there", "back")


@dataclass(frozen=True)
class TracedRun:
    """One run's trace arrays (contract: Trace NPZ), its identity and effective parameters."""

    scenario: str
    setting: str
    seed: int
    arrays: Mapping[str, NDArray[Any]]
    params: Mapping[str, Any] = field(default_factory=dict)


def load_traced_runs(traces: Iterable[tuple[str | Path, str | Path]]) -> list[TracedRun]:
    """Traced runs from ``(trace.npz, result.json)`` pairs, each file checked (``arhc.run_result``)."""
    runs = []
    for npz, result_json in traces:
        result = load_run(result_json)
        runs.append(TracedRun(result["scenario"], result["setting"], int(result["seed"]), load_trace(npz), result["params"]))
    return runs


@dataclass
class Evidence:
    """All regenerated data the claims look at."""

    legs: pd.DataFrame
    paper: Mapping[str, Any]
    fig04: pd.DataFrame | None = None
    cap_times: Mapping[str, NDArray[np.float64]] | None = None
    traces: list[TracedRun] = field(default_factory=list)
    #: (scenario, setting, leg) groups read by :meth:`paired` since :meth:`start_reading`.
    read: set[tuple[str, str, str]] = field(default_factory=set, init=False, repr=False, compare=False)

    def start_reading(self) -> None:
        """Forget the groups read so far (``evaluate`` calls it before each claim)."""
        self.read = set()

    def legs_reached(self) -> tuple[int, int]:
        """Legs with a goal (``GOAL_LEGS``) among the groups read: how many reached it, of how many."""
        reached = total = 0
        for key in self.read:
            rows = self._legs_by_group.get(key)
            if key[2] in GOAL_LEGS and rows is not None and "reached" in rows.columns:
                values = rows["reached"].astype(float).dropna()
                reached, total = reached + int(values.sum()), total + len(values)
        return reached, total

    @classmethod
    def load(
        cls,
        legs: Iterable[str | Path],
        paper: str | Path,
        fig04: str | Path | None = None,
        traces: Iterable[tuple[str | Path, str | Path]] = (),
    ) -> Evidence:
        """From legs CSVs, the paper values, Figure 4's CSV and ``(trace.npz, result.json)`` pairs.

        The CAP times of Figure 4 come from the example's geometry (``arhc.sim.bearings_only.case_cap_times``).
        """
        frames = [pd.read_csv(path) for path in legs]
        fig04_frame = cap_times = None
        if fig04 is not None:
            from arhc.sim.bearings_only import case_cap_times

            fig04_frame, cap_times = pd.read_csv(fig04), case_cap_times()
        return cls(
            legs=pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["scenario", "setting", "seed", "leg"]),
            paper=yaml.safe_load(Path(paper).read_text()),
            fig04=fig04_frame,
            cap_times=cap_times,
            traces=load_traced_runs(traces),
        )

    @functools.cached_property
    def _legs_by_group(self) -> dict[tuple[str, str, str], pd.DataFrame]:
        """Legs by (scenario, setting, leg), each indexed by seed: one grouping instead of three
        comparisons of the whole frame per column (one claims evaluation asks for ~600 columns).
        The readings build new instances (``dataclasses.replace``), each with its own."""
        return {key: rows.set_index("seed") for key, rows in self.legs.groupby(["scenario", "setting", "leg"], sort=False)}

    def paired(self, columns: Iterable[tuple[str, str, str, str]]) -> pd.DataFrame | None:
        """Seeds x ``(scenario, setting, leg, metric)`` columns, seeds present in all (None if any is missing)."""
        series = []
        for scenario, setting, leg, metric in columns:
            self.read.add((scenario, setting, leg))
            rows = self._legs_by_group.get((scenario, setting, leg))
            if rows is None or metric not in rows.columns:
                return None
            series.append(rows[metric].astype(float).rename(f"{scenario}/{setting}/{leg}/{metric}"))
        return pd.concat(series, axis=1, join="inner").dropna().sort_index()

    def traced(self, scenario: str) -> list[TracedRun]:
        return [run for run in self.traces if run.scenario == scenario]

    def fig04_series(self, criterion: str, case: str, column: str) -> tuple[NDArray[np.float64], NDArray[np.float64]] | None:
        """Times and values of one Figure 4 series (rows where it is defined), or None without them."""
        if self.fig04 is None:
            return None
        rows = self.fig04[(self.fig04["criterion"] == criterion) & (self.fig04["case"] == case)].dropna(subset=[column])
        if rows.empty:
            return None
        return rows["t"].to_numpy(dtype=float), rows[column].to_numpy(dtype=float)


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
            row["note"] = f"n < min_samples {min_samples}; interval alone says: {verdict}"
            verdict = INCONCLUSIVE
        return {**row, "estimate": estimate, "ci_low": low, "ci_high": high, "n": len(self.data), "verdict": verdict}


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


class Comparison(Protocol):
    """What a claim measures: the tests it makes of the evidence, given the configured thresholds."""

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]: ...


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
            Test(f"{self.scenario} {self.large}: {effect_name} (mean)", data, lambda s: effect(s, 1), Hypothesis(lower=0.0)),
            Test(
                f"{self.scenario}: that effect {self.large} - {factor:g} x {self.small} (paper's ratio {paper:.3g})",
                data,
                lambda s: effect(s, 1) - factor * effect(s, 0),
                Hypothesis(lower=0.0),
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


# -- quantities of a traced run ----------------------------------------------------------------
def largest_rise(series: NDArray[np.float64]) -> float:
    """Largest step-to-step increase of a series relative to its range (0 for a non-increasing one)."""
    x = np.asarray(series, dtype=float)
    x = x[~np.isnan(x)]
    if len(x) < 2:
        return math.nan
    span = float(x.max() - x.min())
    return 0.0 if span == 0 else float(max(np.diff(x).max(), 0.0) / span)


def _epochs(run: TracedRun) -> NDArray[np.int64]:
    """Index of the 20 Hz step of each camera epoch (``snap_t``) of a trace."""
    t = np.asarray(run.arrays["t"], dtype=float)
    return np.clip(np.searchsorted(t, np.asarray(run.arrays["snap_t"], dtype=float) - 1e-6), 0, len(t) - 1)


def aircraft_error(run: TracedRun) -> NDArray[np.float64]:
    """Absolute position error of the aircraft estimate [m] at each camera epoch (SLAM trace)."""
    i = _epochs(run)
    return np.linalg.norm(run.arrays["est_pose"][i, :2] - run.arrays["true_pose"][i, :2], axis=1)


def target_error(run: TracedRun) -> NDArray[np.float64]:
    """Absolute position error of the landmark estimates [m], mean over the estimated ones, per epoch."""
    return np.nanmean(np.linalg.norm(run.arrays["lm_mean"] - run.arrays["trees"][None], axis=2), axis=1)


def relative_error(run: TracedRun) -> NDArray[np.float64]:
    """Error of the estimated landmark-minus-aircraft position [m], mean over landmarks, per epoch."""
    i = _epochs(run)
    estimated = run.arrays["lm_mean"] - run.arrays["est_pose"][i, None, :2]
    true = run.arrays["trees"][None] - run.arrays["true_pose"][i, None, :2]
    return np.nanmean(np.linalg.norm(estimated - true, axis=2), axis=1)


def total_turn_rad(run: TracedRun) -> float:
    """Total absolute heading change of the flown path [rad] (path length is fixed: constant speed)."""
    return float(np.abs(wrap_angle(np.diff(run.arrays["true_pose"][:, 2]))).sum())


def _sightings(run: TracedRun) -> NDArray[np.bool_]:
    """Standoff trace: whether each aircraft's camera sees the target, ``(epochs, aircraft)``.

    Recomputed from the recorded poses with the run's camera (``arhc.sim.standoff_tracking`` builds it as
    ``Camera(max_range=camera_range)``), so it is the visibility the simulation used.
    """
    camera, i = Camera(max_range=float(run.params["camera_range"])), _epochs(run)
    target = run.arrays["target_true"][i]
    return np.array([[camera.visible(run.arrays[key][k], target[j][None])[0] for key in ("true_pose", "aircraft2_pose")]
                     for j, k in enumerate(i)]).reshape(len(i), 2)


def target_in_view(run: TracedRun) -> NDArray[np.bool_]:
    """Standoff trace: whether either aircraft sees the target, per camera epoch."""
    return _sightings(run).any(axis=1)


def _trigger_horizon(run: TracedRun) -> NDArray[np.bool_]:
    """Standoff trace: whether the horizon in force at each epoch was forced short by a trigger.

    The target coming into an aircraft's view (and the start) triggers a minimum-horizon re-plan
    at the next step (Sec. IV, trigger (a)); the horizon logged at an epoch is the one of the
    last re-plan strictly before it.
    """
    seen, snap_t = _sightings(run), np.asarray(run.arrays["snap_t"], dtype=float)
    replan_t = np.asarray(run.arrays["replan_t"], dtype=float)
    new = seen & ~np.vstack([np.zeros((1, seen.shape[1]), dtype=bool), seen[:-1]])
    trigger_t = np.concatenate([[0.0], snap_t[new.any(axis=1)]])
    last = np.searchsorted(replan_t, snap_t - 1e-6) - 1
    return (last >= 0) & np.isin(np.round(replan_t[np.maximum(last, 0)], 6), np.round(trigger_t, 6))


def horizon_change_out_of_view(run: TracedRun) -> float:
    """Planning horizon while the target is out of view of both aircraft minus before it left [s].

    Per episode out of view: the mean horizon over its epochs minus the mean over the in-view
    epochs since the previous episode, leaving out horizons forced short by a sighting trigger
    (a different rule of Sec. IV that would otherwise decide the comparison); the mean over the
    run's episodes, NaN if the target never leaves the view.
    """
    seen, horizon = target_in_view(run), np.asarray(run.arrays["horizon_s"], dtype=float)
    usable = ~_trigger_horizon(run)
    changes = []
    for k in np.flatnonzero(seen[:-1] & ~seen[1:]) + 1:  # first out-of-view epoch of each episode
        back, ahead = np.flatnonzero(~seen[:k]), np.flatnonzero(seen[k:])
        before = np.arange(int(back[-1]) + 1 if len(back) else 0, k)
        after = np.arange(k, k + int(ahead[0]) if len(ahead) else len(seen))
        before, after = before[usable[before]], after[usable[after]]
        if len(before) and len(after):
            changes.append(horizon[after].mean() - horizon[before].mean())
    return float(np.mean(changes)) if changes else math.nan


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


# -- claims ----------------------------------------------------------------------------------
@dataclass(frozen=True)
class Claim:
    """One statement of the paper and the comparison that tests it.

    Parameters
    ----------
    id : short stable name.
    statement : what is measured, in this reproduction's terms.
    quote : the paper's words it tests, verbatim (a sentence or the clause that states it).
    source : section (and figure or table) of the quote.
    comparison : the tests (``tests(evidence, thresholds) -> list[Test]``).
    identity : empty for a result; otherwise the one-line reason the statement holds for any
        data in the model (its tests then only check the code).
    quantifier : ``ALL`` (every test must hold) or ``ANY`` (a statement about some case).
    """

    id: str
    statement: str
    quote: str
    source: str
    comparison: Comparison
    identity: str = ""
    quantifier: str = ALL

    @property
    def kind(self) -> str:
        return IDENTITY if self.identity else RESULT


def _between(scenario: str, metric: str = "comp_s") -> Order:
    return Order(scenario, metric, NAV_LEGS, tuple(p for a in ADAPTIVE for p in (("Short", a), (a, "Long"))))


#: Measures of compute the compute claims are judged on (claim id suffix -> leg metric, its words):
#: CPU seconds of this implementation, and its work counted (docs/readings.md#compute-counted);
#: stage-evaluations are the measure that corresponds to the paper's Matlab seconds.
COMPUTE_MEASURES = {
    "": ("comp_s", "planner CPU seconds (they move with the machine and its load; the counts do not)"),
    "/evaluations": ("evaluations", "cost-function evaluations"),
    "/stage-evaluations": ("stage_evaluations", "stage-evaluations (evaluations x stages, the paper's measure)"),
}


_BETWEEN_QUOTES = {  # scenario -> (quote, source)
    "nav-fixed": (
        ("As expected, the short planning horizon uses the least amount of total processing, the long horizon uses the "
         "most, and the adaptive approach falls between the two."),
        "Sec. V.A.1, Fig. 6",
    ),
    "nav-mahalanobis": ("The computational times vary as expected across the different planning horizons", "Sec. V.A.2, Fig. 7"),
    "nav-info": (
        ("Like the previous two cases, the computational effort using the adaptive control horizon falls between the "
         "short and long horizons."),
        "Sec. V.A.3, Fig. 8",
    ),
}  # fmt: skip
_COOPERATIVE_QUOTE = (
    "Likewise, for a given optimality criterion information is gained at a faster rate for cooperative estimation "
    "compared to the single-vehicle case."
)
_NOT_ALWAYS_BETTER = tuple(p for a in ADAPTIVE for p in (("Short", a), ("Long", a)))  # fixed cost < adaptive cost

#: The claims of the paper, in the order of the text.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "information-never-decreases",
        "Fig. 4: the D, A and E information of the single-UAV and cooperative cases never decreases.",
        "As expected, information increases throughout the simulation (i.e. the information velocity is always positive)",
        "Sec. III, Fig. 4",
        Fig4NeverFalls(CRITERIA),
        identity="static target, Q = 0: eq. 23 adds a positive semi-definite bearing term each step, and det, trace and "
        "lambda_min never decrease when one is added",
    ),
    Claim(
        "cooperative-faster/A",
        "Fig. 4: the cooperative A-optimality velocity is at least the single-UAV one at every time.",
        _COOPERATIVE_QUOTE,
        "Sec. III, Fig. 4",
        Fig4Cooperative(("A",)),
        identity="the A-velocity is the sum over UAVs of 1/(r^2 sigma^2): the second UAV only adds to it",
    ),
    Claim(
        "cooperative-faster/D",
        "Fig. 4: the cooperative D-optimality velocity is at least the single-UAV one at every time.",
        _COOPERATIVE_QUOTE,
        "Sec. III, Fig. 4",
        Fig4Cooperative(("D",)),
        identity="in 2-D a bearing term b b' raises det(I) by b' adj(I) b, and adj(I) = trace(I) 1 - I grows with I: "
        "more information (a second UAV) never slows it",
    ),
    Claim(
        "cooperative-faster/E",
        "Fig. 4: the cooperative E-optimality velocity is at least the single-UAV one at every time.",
        _COOPERATIVE_QUOTE,
        "Sec. III, Fig. 4",
        Fig4Cooperative(("E",)),
    ),
    Claim(
        "information-rates-peak-at-cap",
        "Fig. 4: the D, A and E information velocity and acceleration of both cases peak within "
        "[-peak_tolerance_s, +peak_just_past_s] of the closest approach time.",
        "In every case the information velocity and acceleration peak when the vehicles are at or just past the closest approach point",
        "Sec. III, Fig. 4",
        PeakAtCap(CRITERIA, ("velocity", "acceleration"), after="peak_just_past_s"),
    ),
    Claim(
        "information-velocity-falls",
        "Fig. 4: the D, A and E information velocity of both cases ends (150 s) below its peak; "
        "'flattens' has no measure in the paper and is not tested beyond this.",
        "In all cases the information velocity decreases after some point and the information metric flattens.",
        "Sec. III, Fig. 4",
        Fig4VelocityFalls(CRITERIA),
    ),
    Claim(
        "a-optimality-peaks-at-cap",
        "Fig. 4: the A-optimality information velocity peaks within peak_tolerance_s of the closest approach time.",
        "the A-optimality criterion is intuitively the most appealing, since information velocity peaks at CAP",
        "Sec. III, Fig. 4",
        PeakAtCap(("A",)),
        identity="the A-velocity is the sum over UAVs of 1/(r^2 sigma^2): it peaks at minimum range, whatever the prior",
    ),
    *(
        Claim(
            f"compute-between-short-and-long/{scenario}{suffix}",
            f"{scenario}: the compute of each adaptive setting falls between Short and Long, on both legs; compute "
            f"in {words}.",
            quote,
            source,
            _between(scenario, metric),
        )
        for scenario, (quote, source) in _BETWEEN_QUOTES.items()
        for suffix, (metric, words) in COMPUTE_MEASURES.items()
    ),
    Claim(
        "long-cost-below-short",
        "nav-fixed: Long has a lower final cost than Short, on both legs.",
        "Likewise, the long horizon achieves a better (lower) final cost than the short horizon.",
        "Sec. V.A.1, Fig. 6",
        Order("nav-fixed", "cost", NAV_LEGS, (("Long", "Short"),)),
    ),
    Claim(
        "adaptive-cost-below-fixed",
        "nav-fixed: each adaptive setting has a lower final cost than Short and than Long, on both legs.",
        "Surprisingly, the adaptive horizon achieves a better final cost than either fixed horizon.",
        "Sec. V.A.1, Fig. 6, Sec. VI",
        Order("nav-fixed", "cost", NAV_LEGS, tuple(p for a in ADAPTIVE for p in ((a, "Short"), (a, "Long")))),
    ),
    Claim(
        "adaptive-effect-tenfold-on-return",
        "nav-fixed: the cost reduction of the adaptive settings (mean of Adapt0-3) from the fixed ones (mean of Short, "
        "Long) is positive on the return leg and at least order_of_magnitude times the outbound one.",
        "The adaptive horizon also has an order of magnitude better effect on the return leg compared to the outbound case",
        "Sec. V.A.1, Fig. 6",
        LegEffectRatio("nav-fixed", "cost", FIXED, ADAPTIVE, "there", "back", "order_of_magnitude", "table2",
                       {"there": "cost_there", "back": "cost_back"}),
    ),
    Claim(
        "adaptive-horizon-longer-on-return",
        "nav-fixed: the mean planning horizon of Adapt1-3 is longer on the return leg than outbound.",
        "On the return leg the uncertainty is constant (and low) so the planning horizon lengthens.",
        "Sec. V.A.1, Fig. 5",
        PairedLess("nav-fixed", ("Adapt1", "Adapt2", "Adapt3"), ("there", "mean_horizon_s"), ("back", "mean_horizon_s")),
    ),
    Claim(
        "adapt3-return-anomaly",
        "nav-fixed return leg: Adapt3 has a higher final cost than each other setting (Table 2: 69,109 vs 65,953-68,902).",
        "The Adapt3 case on the return leg gives the only anamolous result for this scenario.",
        "Sec. V.A.1, Table 2",
        Order("nav-fixed", "cost", ("back",), tuple((s, "Adapt3") for s in FOREST_SETTINGS if s != "Adapt3")),
    ),
    Claim(
        "mahalanobis-degrades-cost",
        "The final cost with Mahalanobis obstacles is higher than with fixed-radius ones (mean over settings, each leg).",
        "Thus the planner backtracks before moving forward, causing performance to degrade.",
        "Sec. V.A.2, Fig. 7",
        CrossScenario("cost", NAV_LEGS, FOREST_SETTINGS, "nav-mahalanobis", "nav-fixed"),
    ),
    # One claim per compute measure, as for compute-between-short-and-long: judged on CPU seconds
    # alone, this verdict moved between two runs whose results agreed to the bit.
    *(
        Claim(
            f"mahalanobis-outliers-skew{suffix}",
            "Cost and compute are more skewed (mean-median gap) with Mahalanobis obstacles, with and without the "
            f"information cost, than with fixed-radius ones; compute in {words}.",
            "The presence of outliers due to this backtracking behavior skews the resulting distributions of computational "
            "time and final trajectory cost.",
            "Sec. V.A.2-3, Figs. 7-8",
            SkewGap(("cost", metric), NAV_LEGS, FOREST_SETTINGS, ("nav-mahalanobis", "nav-info"), "nav-fixed"),
        )
        for suffix, (metric, words) in COMPUTE_MEASURES.items()
    ),
    Claim(
        "mahalanobis-adaptive-not-always-better",
        "nav-mahalanobis: for some adaptive setting, leg and fixed horizon the fixed horizon has the lower final cost.",
        "the trajectory cost distributions do not always show improved performance for the adaptive cases",
        "Sec. V.A.2, Fig. 7",
        Order("nav-mahalanobis", "cost", NAV_LEGS, _NOT_ALWAYS_BETTER),
        quantifier=ANY,
    ),
    Claim(
        "info-adaptive-not-always-better",
        "nav-info: for some adaptive setting, leg and fixed horizon the fixed horizon has the lower final cost.",
        "the adaptive horizon does not always perform better than the fixed cases",
        "Sec. V.A.3, Fig. 8",
        Order("nav-info", "cost", NAV_LEGS, _NOT_ALWAYS_BETTER),
        quantifier=ANY,
    ),
    Claim(
        "info-cost-degrades-navigation",
        "The navigation + control cost with the information cost (nav-info) is higher than without it "
        "(nav-mahalanobis), mean over settings, each leg.",
        "Table 4 shows that the navigation performance (navigation plus control costs only) degrades when the information "
        "cost is included.",
        "Sec. V.A.3, Table 4",
        CrossScenario("cost", NAV_LEGS, FOREST_SETTINGS, "nav-info", "nav-mahalanobis"),
    ),
    Claim(
        "exploration-error-monotone",
        "Exploration traces: the mean landmark position error never rises by more than monotone_rel_tol of its range.",
        "even though the error in the target locations is decreasing monotonically",
        "Sec. V.B, Fig. 10",
        TraceMonotone("exploration", "mean_error", rises=False),
    ),
    Claim(
        "exploration-error-decreases",
        "Exploration: the final mean landmark error is below the initial one, each setting (weaker than monotone).",
        "even though the error in the target locations is decreasing monotonically",
        "Sec. V.B, Fig. 10",
        PairedLess("exploration", FOREST_SETTINGS, ("explore", "final_mean_error_m"), ("explore", "initial_mean_error_m")),
    ),
    Claim(
        "exploration-info-cost-non-monotone",
        "Exploration traces: the information cost rises somewhere by more than monotone_rel_tol of its range.",
        "Surprisingly, this cost is not monotonically decreasing",
        "Sec. V.B, Fig. 10",
        TraceMonotone("exploration", "info_cost", rises=True),
    ),
    Claim(
        "intercept-case1-intercepts",
        "Intercept Case1: the median closest approach is below intercept_cap_m.",
        "the information cost only (Case1) still results in interception of the target",
        "Sec. V.C, Table 6",
        Threshold("intercept", "Case1", "intercept", "cap_m", "median", "intercept_cap_m", below=True),
    ),
    Claim(
        "intercept-navigation-weight-straightens",
        "Intercept traces: the total |heading change| of the flown path decreases from Case1 to Case2 to Case3 to Case4.",
        "Increasing the navigation cost straightens the trajectory until it heads straight at the target (Case4)",
        "Sec. V.C, Fig. 11",
        TraceOrder("intercept", total_turn_rad, tuple(zip(INTERCEPT_CASES[1:], INTERCEPT_CASES[:-1]))),
    ),
    Claim(
        "intercept-case4-smallest-cap",
        "Intercept: Case4 has a smaller closest approach than Case1, Case2 and Case3 (Table 6: 0.18 m vs 1.1-5.8 m).",
        "until it heads straight at the target (Case4)",
        "Sec. V.C, Table 6",
        Order("intercept", "cap_m", ("intercept",), tuple(("Case4", case) for case in INTERCEPT_CASES[:-1])),
    ),
    Claim(
        "intercept-case1-lower-covariance",
        "Intercept: Case1 (information only) ends with a smaller trace(P_rel) of the target than Case4 (Table 6: 34 vs 159 m^2).",
        "(Case4) with no information gathering maneuvers",
        "Sec. V.C, Table 6",
        Order("intercept", "trace_P_final_m2", ("intercept",), (("Case1", "Case4"),)),
    ),
    Claim(
        "intercept-absolute-errors-diverge",
        "Intercept traces: the absolute position errors of the aircraft and of the target estimate end above where they started.",
        "this configuration causes the absolute position errors of the aircraft and target to diverge relatively quickly",
        "Sec. V.C",
        TraceChange("intercept", (aircraft_error, target_error), increases=True),
    ),
    Claim(
        "intercept-relative-error-reduced",
        "Intercept traces: the error of the estimated target-minus-aircraft position ends below where it started.",
        "the relative position errors are still reduced by the SLAM filter during the run",
        "Sec. V.C",
        TraceChange("intercept", (relative_error,), increases=False),
    ),
    Claim(
        "standoff-target-in-view",
        "Standoff: the mean fraction of camera epochs with the target in view of either aircraft is above in_view_majority.",
        "use of the information cost still keeps the target in view most of the time",
        "Sec. V.D, Fig. 12",
        Threshold("standoff", "Adapt", "standoff", "in_view_fraction", "mean", "in_view_majority", below=False),
    ),
    Claim(
        "standoff-horizon-short-early-long-late",
        "Standoff traces: the planning horizon is longer in the last early_late_fraction of the run than in the first.",
        "The initial uncertainty decreases quickly so the planning horizon is short at the beginning of the run.",
        "Sec. V.D, Fig. 13",
        TraceLateVsEarly("standoff", "horizon_s", "snap_t"),
    ),
    Claim(
        "standoff-info-cost-non-monotone",
        "Standoff traces: the information cost rises somewhere by more than monotone_rel_tol of its range.",
        "so the information cost does not monotonically decrease",
        "Sec. V.D, Fig. 13",
        TraceMonotone("standoff", "info_cost", rises=True),
    ),
    Claim(
        "standoff-horizon-shrinks-out-of-view",
        "Standoff traces: while the target is out of view of both aircraft the planning horizon is shorter than at the "
        "last in-view epoch before (mean over such episodes).",
        "Because the uncertainty grows when the target leaves the field of view, the planning horizon will shrink when this happens.",
        "Sec. V.D, Fig. 13",
        TraceNegative("standoff", horizon_change_out_of_view),
    ),
)


def combine(verdicts: Iterable[str], quantifier: str = ALL) -> str:
    """Verdict of a claim from those of its tests (every test must hold, or some test)."""
    verdicts = list(verdicts)
    if not verdicts or all(v == NOT_EVALUATED for v in verdicts):
        return NOT_EVALUATED
    if quantifier == ANY:
        if HOLDS in verdicts:
            return HOLDS
        return FAILS if all(v == FAILS for v in verdicts) else INCONCLUSIVE
    if FAILS in verdicts:
        return FAILS
    if all(v == HOLDS for v in verdicts):
        return HOLDS
    return INCONCLUSIVE


_EVIDENCE_LABEL = {HOLDS: "e.g.", FAILS: "fails", INCONCLUSIVE: "open", NOT_EVALUATED: "missing"}


def evidence_line(tests: list[dict[str, Any]], verdict: str, detail_if_holds: bool = True) -> str:
    """One line: the tally of test verdicts and the first test with the claim's verdict.

    ``detail_if_holds=False`` leaves the test out when every test holds (an identity's check).
    """
    if not tests:
        return "no tests"
    counts = Counter(t["verdict"] for t in tests)
    tally = ", ".join(f"{counts[v]} {v}" for v in (HOLDS, FAILS, INCONCLUSIVE, NOT_EVALUATED) if counts[v])
    if verdict == HOLDS and not detail_if_holds:
        return f"{len(tests)} test(s): {tally}"
    # an open claim is best shown by a test whose interval alone already says "does not hold"
    ranked = sorted(tests, key=lambda t: not (t["verdict"] == INCONCLUSIVE and t["note"].endswith(FAILS)))
    t = next((t for t in ranked if t["verdict"] == verdict), tests[0])
    if t["verdict"] == NOT_EVALUATED:
        detail = f"{t['test']}: no data"
    else:
        interval = "" if t["ci_low"] == t["ci_high"] else f" [{format_number(t['ci_low'])}, {format_number(t['ci_high'])}]"
        detail = f"{t['test']} = {format_number(t['estimate'])}{interval}, want {t['hypothesis']}, n = {t['n']}"
        if t["note"]:
            detail += f" ({t['note']})"
    return f"{len(tests)} test(s): {tally}; {_EVIDENCE_LABEL[t['verdict']]}: {detail}"


def evaluate(evidence: Evidence, bootstrap: Bootstrap, claims: Iterable[Claim] = CLAIMS, **thresholds: float) -> pd.DataFrame:
    """One row per test (``level == "test"``) and per claim (``level == "claim"``) with its verdict.

    An identity's claim row has the verdict ``identity``; its tests keep theirs (a check of the
    code), summarised in the row's ``note`` and ``evidence``.
    """
    rows = []
    for claim in claims:
        evidence.start_reading()
        tests = [test.evaluate(bootstrap, int(thresholds["min_samples"])) for test in claim.comparison.tests(evidence, thresholds)]
        checked = combine((t["verdict"] for t in tests), claim.quantifier)
        common = {"claim": claim.id, "kind": claim.kind, "statement": claim.statement, "quote": claim.quote, "source": claim.source}
        if claim.identity:
            verdict, note = IDENTITY, f"code check: {checked}"
            line = f"identity: {claim.identity}. Code check, {evidence_line(tests, checked, detail_if_holds=False)}"
        else:
            verdict, note, line = checked, "", evidence_line(tests, checked)
        reached, legs = evidence.legs_reached()
        if reached < legs:  # a timed-out leg's cost or compute is not that of the mission the claim is about
            note = "; ".join(filter(None, [note, f"over legs not all reached: {reached} of {legs}"]))
            line = f"{line}; over legs that did not all reach their goal: {reached} of {legs} reached"
        n = sum(t["n"] for t in tests)
        rows.append({**common, "level": "claim", "test": "", "n": n, "verdict": verdict, "note": note, "evidence": line})
        rows.extend({**common, "level": "test", **test, "evidence": ""} for test in tests)
    return pd.DataFrame(rows, columns=COLUMNS)
