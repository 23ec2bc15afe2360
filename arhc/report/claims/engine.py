"""The verdict engine of the claims: evidence, tests as interval hypotheses on bootstrap intervals, claims.

Each claim is a declarative definition (:class:`Claim`, the catalogue in :mod:`.catalogue`): the sentence of the paper it tests (a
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

A claim holds when all its *deciding* tests hold, does not hold when any does not, and is
inconclusive otherwise (a claim quantified over "some" case, such as "not always better",
holds when any test holds and does not hold when every test does not).  Every test has a role:

* **decides**: the default;
* **shown**: another measure of the same quantity, reported beside the deciding one (e.g.
  cost-function evaluations beside stage-evaluations, the measure that stands for the paper's
  Matlab seconds);
* **timing**: a test of CPU or wall seconds (``arhc.run_result.is_timing``), which move with the
  machine and its load: computed and reported, never deciding a verdict or the tally.  The role
  follows from the metric a test reads (:func:`role_of`), so no claim is decided by timing by
  mistake.

One claim per sentence of the paper: a sentence tested in several scenarios, criteria or
measures is one claim whose tests are those cases (``comparisons.Joint``).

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

from arhc.report.statistics import Bootstrap, format_number
from arhc.report.checked_files import read_csv
from arhc.run_result import is_timing_column, load_traced_run
from arhc.sim.bearings_only import read_cap_times

HOLDS, FAILS, INCONCLUSIVE, NOT_EVALUATED = "holds", "does not hold", "inconclusive", "not evaluated"
IDENTITY = "identity"  # the verdict of a claim that is an identity of the model (not a result)
RESULT = "result"  # the kind of every other claim
ALL, ANY = "all", "any"  # a claim about every case, or about some case
DECIDES, SHOWN, TIMING = "decides", "shown", "timing"  # roles of a test (module docstring)
COLUMNS = [
    "claim", "level", "kind", "test", "role", "statement", "quote", "source",
    "estimate", "ci_low", "ci_high", "hypothesis", "n", "verdict", "note", "evidence", "headline", "cause",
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
        arrays, result = load_traced_run(npz, result_json)  # each checked, and against each other
        runs.append(TracedRun(result["scenario"], result["setting"], int(result["seed"]), arrays, result["params"]))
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
        fig04_cap: str | Path | None = None,
        traces: Iterable[tuple[str | Path, str | Path]] = (),
    ) -> Evidence:
        """From legs CSVs, the paper values, Figure 4's data (CSV) and CAP times (JSON) as
        :func:`arhc.sim.bearings_only.write_example` writes them, and ``(trace.npz, result.json)`` pairs.
        """
        frames = [read_csv(path) for path in legs]  # checked: complete, the configured grid
        fig04_frame = None if fig04 is None else read_csv(fig04)
        cap_times = None if fig04_cap is None else read_cap_times(fig04_cap)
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
    role: str = DECIDES  # DECIDES, SHOWN or TIMING (module docstring)

    def evaluate(self, boot: Bootstrap, min_samples: int = 1) -> dict[str, Any]:
        """Estimate, interval and verdict; fewer than ``min_samples`` resampled rows are inconclusive."""
        row: dict[str, Any] = {"test": self.name, "role": self.role, "hypothesis": str(self.hypothesis), "note": ""}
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


def role_of(*metrics: str) -> str:
    """TIMING for a test that reads a timing column (CPU or wall seconds, ``run_`` prefixed or
    not), else DECIDES."""
    return TIMING if any(map(is_timing_column, metrics)) else DECIDES


class Comparison(Protocol):
    """What a claim measures: the tests it makes of the evidence, given the configured thresholds."""

    def tests(self, ev: Evidence, th: Mapping[str, float]) -> list[Test]: ...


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
    quantifier : ``ALL`` (every deciding test must hold) or ``ANY`` (a statement about some case).
    headline : one of the claims that answer "does the paper reproduce?" (``arhc.report.answer``).
    cause : why the claim does not hold, in words (a mechanism, never a number: the numbers come
        from the tests); shown beside the verdict when it is not "holds".
    """

    id: str
    statement: str
    quote: str
    source: str
    comparison: Comparison
    identity: str = ""
    quantifier: str = ALL
    headline: bool = False
    cause: str = ""

    @property
    def kind(self) -> str:
        return IDENTITY if self.identity else RESULT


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
    """One line: the tally of the deciding tests' verdicts and the first deciding test with the
    claim's verdict, then how many tests are shown or timing (which never decide).

    ``detail_if_holds=False`` leaves the test out when every test holds (an identity's check).
    """
    deciding = [t for t in tests if t.get("role", DECIDES) == DECIDES]
    others = Counter(t["role"] for t in tests if t.get("role", DECIDES) != DECIDES)
    line = _deciding_line(deciding, verdict, detail_if_holds)
    if others:
        line += "; not deciding: " + ", ".join(
            f"{others[role]} {words}" for role, words in ((SHOWN, "shown (another measure)"), (TIMING, "timing (CPU s)")) if others[role]
        )
    return line


def _deciding_line(tests: list[dict[str, Any]], verdict: str, detail_if_holds: bool) -> str:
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


def evaluate(evidence: Evidence, bootstrap: Bootstrap, claims: Iterable[Claim], **thresholds: float) -> pd.DataFrame:
    """One row per test (``level == "test"``) and per claim (``level == "claim"``) with its verdict.

    A claim's verdict combines its deciding tests only (role ``DECIDES``), and its ``n`` counts
    their rows.  An identity's claim row has the verdict ``identity``; its tests keep theirs (a
    check of the code), summarised in the row's ``note`` and ``evidence``.
    """
    rows = []
    for claim in claims:
        evidence.start_reading()
        tests = [test.evaluate(bootstrap, int(thresholds["min_samples"])) for test in claim.comparison.tests(evidence, thresholds)]
        deciding = [t for t in tests if t["role"] == DECIDES]
        checked = combine((t["verdict"] for t in deciding), claim.quantifier)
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
        n = sum(t["n"] for t in deciding)
        rows.append({**common, "level": "claim", "test": "", "role": "", "n": n, "verdict": verdict, "note": note, "evidence": line,
                     "headline": claim.headline, "cause": claim.cause})
        rows.extend({**common, "level": "test", **test, "evidence": "", "headline": "", "cause": ""} for test in tests)
    return pd.DataFrame(rows, columns=COLUMNS)
