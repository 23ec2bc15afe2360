"""Claims: verdicts follow the data (holds / does not hold / inconclusive), never a fixed answer.

Each comparison is fed synthetic data built here for which the verdict is known: a clear
effect, the reverse effect, and (where it matters) noise straddling zero.  The declarations
are checked too: every claim quotes the paper, identities carry their reason and are never
counted as results.
"""

from __future__ import annotations

import math
import os
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from arhc.report import claims, markdown_report
from arhc.report.claims import trace_metrics
from arhc.report.aggregate import Bootstrap
from arhc.report.claims import ANY, FAILS, HOLDS, IDENTITY, INCONCLUSIVE, NOT_EVALUATED, Evidence, Hypothesis

BOOT = Bootstrap(resamples=1000, confidence=0.95, seed=3)
THRESHOLDS = {
    "intercept_cap_m": 10.0, "peak_tolerance_s": 1.0, "peak_just_past_s": 5.0, "order_of_magnitude": 10.0,
    "in_view_majority": 0.5, "early_late_fraction": 0.25, "monotone_rel_tol": 0.001, "min_samples": 1,
}  # fmt: skip
PAPER = {
    "table2": {
        setting: {"cost_there": there, "cost_back": back}
        for setting, there, back in (("Short", 100.0, 100.0), ("Long", 100.0, 100.0), ("Adapt0", 99.0, 90.0),
                                     ("Adapt1", 99.0, 90.0), ("Adapt2", 99.0, 90.0), ("Adapt3", 99.0, 90.0))
    }
}  # fmt: skip


def frame(rows: list[dict]) -> pd.DataFrame:
    return pd.DataFrame(rows)


def paired_legs(scenario: str, values: dict[str, np.ndarray], metric: str = "cost", leg: str = "there") -> list[dict]:
    return [
        {"scenario": scenario, "setting": setting, "seed": seed, "leg": leg, metric: float(v)}
        for setting, vals in values.items()
        for seed, v in enumerate(vals)
    ]


def claim_of(comparison, quantifier: str = claims.ALL, identity: str = "") -> claims.Claim:
    return claims.Claim("c", "statement", "quote", "Sec. X", comparison, identity=identity, quantifier=quantifier)


def verdict_of(comparison, ev: Evidence, quantifier: str = claims.ALL, **thresholds: float) -> str:
    result = claims.evaluate(ev, BOOT, [claim_of(comparison, quantifier)], **{**THRESHOLDS, **thresholds})
    return result[result.level == "claim"].verdict.iloc[0]


@pytest.mark.parametrize(
    ("low", "high", "hypothesis", "expected"),
    [
        (-3.0, -1.0, Hypothesis(upper=0.0), HOLDS),
        (1.0, 3.0, Hypothesis(upper=0.0), FAILS),
        (-1.0, 1.0, Hypothesis(upper=0.0), INCONCLUSIVE),
        (2.0, 3.0, Hypothesis(1.0, 4.0), HOLDS),
        (5.0, 6.0, Hypothesis(1.0, 4.0), FAILS),
        (3.0, 6.0, Hypothesis(1.0, 4.0), INCONCLUSIVE),
        (math.nan, math.nan, Hypothesis(upper=0.0), NOT_EVALUATED),
    ],
)
def test_hypothesis_verdicts(low, high, hypothesis, expected) -> None:
    assert hypothesis.verdict(low, high) == expected


@pytest.mark.parametrize(
    ("verdicts", "every", "some"),
    [
        ([HOLDS, HOLDS], HOLDS, HOLDS),
        ([HOLDS, FAILS], FAILS, HOLDS),
        ([FAILS, FAILS], FAILS, FAILS),
        ([FAILS, INCONCLUSIVE], FAILS, INCONCLUSIVE),
        ([HOLDS, INCONCLUSIVE], INCONCLUSIVE, HOLDS),
        ([NOT_EVALUATED, NOT_EVALUATED], NOT_EVALUATED, NOT_EVALUATED),
    ],
)
def test_combine_every_and_some(verdicts, every, some) -> None:
    assert claims.combine(verdicts) == every
    assert claims.combine(verdicts, ANY) == some


def test_order_follows_the_data() -> None:
    """Same forest per seed: a small consistent difference under large between-seed spread is detected."""
    rng = np.random.default_rng(0)
    base = rng.normal(50_000, 5_000, size=40)  # forest-to-forest spread
    kind = claims.Order("nav-fixed", "cost", ("there",), (("Long", "Short"),))
    lower = Evidence(frame(paired_legs("nav-fixed", {"Long": base - 100, "Short": base})), PAPER)
    higher = Evidence(frame(paired_legs("nav-fixed", {"Long": base + 100, "Short": base})), PAPER)
    noise = Evidence(frame(paired_legs("nav-fixed", {"Long": base + rng.normal(0, 100, 40), "Short": base + rng.normal(0, 100, 40)})), PAPER)
    assert verdict_of(kind, lower) == HOLDS
    assert verdict_of(kind, higher) == FAILS
    assert verdict_of(kind, noise) == INCONCLUSIVE


def test_not_always_better_needs_one_counterexample() -> None:
    """'Not always better' (quantifier ANY) holds on one fixed-below-adaptive pair, fails when adaptive always wins."""
    base = np.random.default_rng(1).normal(60_000, 3_000, size=30)
    kind = claims.Order("nav-info", "cost", ("there",), (("Short", "Adapt0"), ("Short", "Adapt1")))
    one_worse = Evidence(frame(paired_legs("nav-info", {"Short": base, "Adapt0": base - 200, "Adapt1": base + 200})), PAPER)
    always_better = Evidence(frame(paired_legs("nav-info", {"Short": base, "Adapt0": base - 200, "Adapt1": base - 300})), PAPER)
    assert verdict_of(kind, one_worse, ANY) == HOLDS
    assert verdict_of(kind, one_worse) == FAILS  # as an "every pair" claim the same data fail
    assert verdict_of(kind, always_better, ANY) == FAILS


def test_too_few_seeds_is_inconclusive() -> None:
    """A clear effect over 3 seeds holds with min_samples 3 but is inconclusive with min_samples 5."""
    ev = Evidence(frame(paired_legs("nav-fixed", {"Long": np.array([1.0, 2.0, 3.0]), "Short": np.array([5.0, 6.0, 7.0])})), PAPER)
    claim = claim_of(claims.Order("nav-fixed", "cost", ("there",), (("Long", "Short"),)))
    strict = claims.evaluate(ev, BOOT, [claim], **{**THRESHOLDS, "min_samples": 5})
    assert list(strict.verdict) == [INCONCLUSIVE, INCONCLUSIVE]
    assert "interval alone says: holds" in strict.note.iloc[1]
    assert "interval alone says: holds" in strict.evidence.iloc[0]
    assert list(claims.evaluate(ev, BOOT, [claim], **{**THRESHOLDS, "min_samples": 3}).verdict) == [HOLDS, HOLDS]


def test_missing_data_is_not_evaluated() -> None:
    ev = Evidence(frame(paired_legs("nav-fixed", {"Long": np.ones(5)})), PAPER)
    assert verdict_of(claims.Order("nav-fixed", "cost", ("there",), (("Long", "Short"),)), ev) == NOT_EVALUATED
    assert verdict_of(claims.TraceMonotone("exploration", "info_cost", rises=True), ev) == NOT_EVALUATED
    assert verdict_of(claims.PeakAtCap(claims.CRITERIA, ("velocity", "acceleration")), ev) == NOT_EVALUATED
    assert verdict_of(claims.TraceNegative("standoff", claims.horizon_change_out_of_view), ev) == NOT_EVALUATED


def test_between_needs_every_test() -> None:
    base = np.linspace(10, 20, 30)
    kind = claims.Order("nav-fixed", "stage_evaluations", ("there",), (("Short", "Adapt1"), ("Adapt1", "Long")))
    inside = Evidence(frame(paired_legs("nav-fixed", {"Short": base, "Adapt1": base + 1, "Long": base + 2}, "stage_evaluations")), PAPER)
    above = Evidence(frame(paired_legs("nav-fixed", {"Short": base, "Adapt1": base + 3, "Long": base + 2}, "stage_evaluations")), PAPER)
    assert verdict_of(kind, inside) == HOLDS
    assert verdict_of(kind, above) == FAILS


@pytest.mark.parametrize(("metric", "role"), [("comp_s", claims.TIMING), ("run_comp_s", claims.TIMING), ("wall_s", claims.TIMING),
                                              ("planner_cpu_s", claims.TIMING), ("stage_evaluations", claims.DECIDES),
                                              ("cost", claims.DECIDES), ("mean_horizon_s", claims.DECIDES)])
def test_a_test_of_cpu_or_wall_seconds_is_timing(metric, role) -> None:
    assert claims.role_of(metric) == role
    ev = Evidence(frame(paired_legs("nav-fixed", {"Short": [1.0, 2.0], "Long": [3.0, 4.0]}, metric)), PAPER)
    (test,) = claims.Order("nav-fixed", metric, ("there",), (("Short", "Long"),)).tests(ev, THRESHOLDS)
    assert test.role == role


def test_timing_never_decides_a_claim() -> None:
    """CPU seconds that contradict the work count change no verdict; a claim on timing alone is not evaluated."""
    base = np.linspace(10, 20, 30)
    work = frame(paired_legs("nav-fixed", {"Short": base, "Long": base + 2}, "stage_evaluations"))
    seconds = frame(paired_legs("nav-fixed", {"Short": base + 5, "Long": base}, "comp_s"))  # the reverse order, in seconds
    ev = Evidence(work.assign(comp_s=seconds["comp_s"]), PAPER)
    work, cpu = (claims.Order("nav-fixed", m, ("there",), (("Short", "Long"),)) for m in ("stage_evaluations", "comp_s"))
    both = claims.Joint(((claims.DECIDES, work), (claims.SHOWN, cpu)))
    result = claims.evaluate(ev, BOOT, [claim_of(both)], **THRESHOLDS)
    tests = result[result.level == "test"]
    assert tests.role.tolist() == [claims.DECIDES, claims.TIMING]  # shown, but a timing test stays timing
    assert tests.verdict.tolist() == [HOLDS, FAILS]
    (claim,) = result[result.level == "claim"].to_dict("records")
    assert claim["verdict"] == HOLDS and claim["n"] == 30
    assert claim["evidence"].endswith("not deciding: 1 timing (CPU s)")
    assert verdict_of(cpu, ev) == NOT_EVALUATED
    shown = claims.Joint(((claims.DECIDES, work), (claims.SHOWN, claims.Order("nav-fixed", "stage_evaluations", ("there",), (("Long", "Short"),)))))
    shown_result = claims.evaluate(ev, BOOT, [claim_of(shown)], **THRESHOLDS)
    assert shown_result[shown_result.level == "test"].role.tolist() == [claims.DECIDES, claims.SHOWN]
    assert shown_result[shown_result.level == "claim"].verdict.iloc[0] == HOLDS  # the shown test fails, and does not decide


def effect_legs(there: float, back: float, n: int = 30) -> Evidence:
    """nav-fixed costs where the adaptive settings are ``there`` / ``back`` below the fixed ones."""
    rng = np.random.default_rng(7)
    rows = []
    for leg, effect in (("there", there), ("back", back)):
        base = rng.normal(50_000, 2_000, size=n)
        values = {s: base + rng.normal(0, 5, n) for s in claims.FIXED}
        values |= {s: base - effect + rng.normal(0, 5, n) for s in claims.ADAPTIVE}
        rows += paired_legs("nav-fixed", values, leg=leg)
    return Evidence(frame(rows), PAPER)


def test_leg_effect_ratio() -> None:
    """An order of magnitude: 2000 on the return vs 100 outbound holds; 300 vs 100 does not; no return effect fails."""
    kind = claims.LegEffectRatio("nav-fixed", "cost", claims.FIXED, claims.ADAPTIVE, "there", "back", "order_of_magnitude",
                                 "table2", {"there": "cost_there", "back": "cost_back"})
    assert verdict_of(kind, effect_legs(100.0, 2_000.0)) == HOLDS
    assert verdict_of(kind, effect_legs(100.0, 300.0)) == FAILS
    assert verdict_of(kind, effect_legs(-100.0, -50.0)) == FAILS  # adaptive worse on both legs: no better effect anywhere
    tests = kind.tests(effect_legs(100.0, 2_000.0), THRESHOLDS)
    assert "paper's ratio 10" in tests[1].name  # PAPER: effect 10 back vs 1 there


def test_cross_scenario_and_skew() -> None:
    rng = np.random.default_rng(5)
    base = rng.normal(60_000, 3_000, size=60)
    rows = paired_legs("nav-mahalanobis", {"Short": base, "Long": base})
    rows += paired_legs("nav-info", {"Short": base + 500, "Long": base + 500})
    assert verdict_of(claims.CrossScenario("cost", ("there",), ("Short", "Long"), "nav-info", "nav-mahalanobis"), Evidence(frame(rows), PAPER)) == HOLDS
    # a few large outliers (dead ends) pull the mean above the median in one scenario only
    symmetric = rng.normal(50_000, 1_000, size=60)
    skewed = symmetric.copy()
    skewed[:6] += 40_000
    rows = paired_legs("nav-fixed", {"Short": symmetric}) + paired_legs("nav-mahalanobis", {"Short": skewed})
    kind = claims.SkewGap(("cost",), ("there",), ("Short",), ("nav-mahalanobis",), "nav-fixed")
    assert verdict_of(kind, Evidence(frame(rows), PAPER)) == HOLDS
    rows = paired_legs("nav-fixed", {"Short": skewed}) + paired_legs("nav-mahalanobis", {"Short": symmetric})
    assert verdict_of(kind, Evidence(frame(rows), PAPER)) == FAILS


@pytest.mark.parametrize(("skewed_metrics", "expected"), [(("cost", "comp_s"), FAILS), (("cost", "stage_evaluations"), HOLDS)])
def test_the_skew_claim_is_decided_by_cost_and_stage_evaluations(skewed_metrics, expected) -> None:
    """Mahalanobis obstacles skew the cost and one compute measure: only stage-evaluations decide for compute."""
    rng = np.random.default_rng(6)
    symmetric = {metric: rng.normal(100.0, 2.0, size=60) for metric in ("cost", "comp_s", "evaluations", "stage_evaluations")}
    skewed = {metric: values.copy() for metric, values in symmetric.items()}
    for metric in skewed_metrics:
        skewed[metric][:6] += 80.0
    rows = []
    for scenario, values in (("nav-fixed", symmetric), ("nav-mahalanobis", skewed), ("nav-info", skewed)):
        for setting in claims.FOREST_SETTINGS:
            for leg in claims.NAV_LEGS:
                rows += [{"scenario": scenario, "setting": setting, "seed": seed, "leg": leg, **{m: v[seed] for m, v in values.items()}}
                         for seed in range(60)]  # fmt: skip
    chosen = [claim for claim in claims.CLAIMS if claim.id == "mahalanobis-outliers-skew"]
    result = claims.evaluate(Evidence(frame(rows), PAPER), BOOT, chosen, **THRESHOLDS)
    assert result[result.level == "claim"].verdict.tolist() == [expected]
    roles = result[result.level == "test"].set_index("test").role
    assert set(roles[roles.index.str.contains("comp_s")]) == {claims.TIMING}
    assert set(roles[roles.index.str.contains(" evaluations")]) == {claims.SHOWN}
    assert set(roles[roles.index.str.contains("stage_evaluations|cost")]) == {claims.DECIDES}


def test_threshold_uses_configured_value() -> None:
    ev = Evidence(frame(paired_legs("intercept", {"Case1": np.full(20, 3.0) + np.arange(20) * 0.01}, "cap_m", "intercept")), PAPER)
    kind = claims.Threshold("intercept", "Case1", "intercept", "cap_m", "median", "intercept_cap_m", below=True)
    assert verdict_of(kind, ev) == HOLDS
    assert verdict_of(kind, ev, intercept_cap_m=1.0) == FAILS


def test_largest_rise() -> None:
    assert claims.largest_rise(np.array([5.0, 4.0, 3.0, 1.0])) == 0.0
    assert claims.largest_rise(np.array([5.0, 3.0, 4.0, 1.0])) == pytest.approx(1.0 / 4.0)
    assert math.isnan(claims.largest_rise(np.array([1.0])))


# -- traces ----------------------------------------------------------------------------------
def traced(scenario: str, setting: str = "Adapt1", seed: int = 0, params: dict | None = None, **arrays: np.ndarray) -> claims.TracedRun:
    return claims.TracedRun(scenario, setting, seed, arrays, params or {})


def test_trace_monotone_both_ways() -> None:
    """'Not monotone' (info cost) and 'monotone' (landmark error) on a falling series with and without a bump."""
    t = np.linspace(0, 100, 201)
    bump = np.exp(-t / 30) + 0.05 * (t > 50) * (t < 52)
    rising = Evidence(frame([]), PAPER, traces=[traced("exploration", info_cost=bump, mean_error=bump)])
    falling = Evidence(frame([]), PAPER, traces=[traced("exploration", info_cost=np.exp(-t / 30), mean_error=np.exp(-t / 30))])
    rises = claims.TraceMonotone("exploration", "info_cost", rises=True)
    monotone = claims.TraceMonotone("exploration", "mean_error", rises=False)
    assert verdict_of(rises, rising) == HOLDS
    assert verdict_of(rises, falling) == FAILS
    assert verdict_of(monotone, falling) == HOLDS
    assert verdict_of(monotone, rising) == FAILS


def test_trace_late_vs_early() -> None:
    t = np.linspace(0, 100, 201)
    lengthening = Evidence(frame([]), PAPER, traces=[traced("standoff", snap_t=t, horizon_s=np.where(t < 30, 3.0, 12.0))])
    shortening = Evidence(frame([]), PAPER, traces=[traced("standoff", snap_t=t, horizon_s=np.where(t < 30, 12.0, 3.0))])
    assert verdict_of(claims.TraceLateVsEarly("standoff", "horizon_s", "snap_t"), lengthening) == HOLDS
    assert verdict_of(claims.TraceLateVsEarly("standoff", "horizon_s", "snap_t"), shortening) == FAILS


def intercept_trace(setting: str, seed: int, aircraft_drift: float, target_start: float, target_end: float,
                    turn_rate: float = 0.0) -> claims.TracedRun:
    """A 13 s SLAM trace: aircraft error growing by ``aircraft_drift``, target error from start to end [m]."""
    dt, steps = 0.05, 260
    t = dt * np.arange(1, steps + 1)
    heading = turn_rate * t * np.sin(t)  # weaving: total turn grows with turn_rate
    true = np.column_stack([10.0 * t, np.zeros(steps), heading])
    est = true + np.column_stack([aircraft_drift * t / t[-1], np.zeros(steps), np.zeros(steps)])
    snap = np.arange(9, steps, 10)
    tree = np.array([[100.0, 50.0]])
    error = np.linspace(target_start, target_end, len(snap))
    lm_mean = (tree + np.column_stack([error, np.zeros(len(snap))]))[:, None, :]
    return traced("intercept", setting, seed, t=t, true_pose=true, est_pose=est, snap_t=t[snap], lm_mean=lm_mean, trees=tree)


def test_intercept_errors_diverge_or_shrink() -> None:
    diverging = Evidence(frame([]), PAPER, traces=[intercept_trace(c, s, 1.0 + s, 5.0, 12.0 + s) for c in ("Case1", "Case4") for s in range(3)])
    shrinking = Evidence(frame([]), PAPER, traces=[intercept_trace(c, s, 1.0 + s, 12.0 + s, 3.0) for c in ("Case1", "Case4") for s in range(3)])
    absolute = claims.TraceChange("intercept", (claims.aircraft_error, claims.target_error), increases=True)
    relative = claims.TraceChange("intercept", (claims.relative_error,), increases=False)
    assert verdict_of(absolute, diverging) == HOLDS
    assert verdict_of(absolute, shrinking) == FAILS  # the target error falls
    assert verdict_of(relative, shrinking) == HOLDS
    assert verdict_of(relative, diverging) == FAILS
    run = intercept_trace("Case1", 0, 2.0, 5.0, 12.0)
    assert claims.aircraft_error(run)[-1] == pytest.approx(2.0 * 13.0 / 13.0, rel=0.01)
    assert claims.target_error(run)[[0, -1]] == pytest.approx([5.0, 12.0])


def test_intercept_straightening() -> None:
    """Total |turn| falling from Case1 to Case4 (paired by seed) holds; rising fails."""
    def evidence(rates: dict[str, float]) -> Evidence:
        return Evidence(frame([]), PAPER, traces=[intercept_trace(c, s, 0.0, 1.0, 1.0, rates[c] * (1 + 0.1 * s))
                                                  for c in claims.INTERCEPT_CASES for s in range(4)])

    kind = claims.TraceOrder("intercept", claims.total_turn_rad, tuple(zip(claims.INTERCEPT_CASES[1:], claims.INTERCEPT_CASES[:-1])))
    assert verdict_of(kind, evidence({"Case1": 0.4, "Case2": 0.3, "Case3": 0.2, "Case4": 0.0})) == HOLDS
    assert verdict_of(kind, evidence({"Case1": 0.0, "Case2": 0.1, "Case3": 0.2, "Case4": 0.3})) == FAILS
    assert claims.total_turn_rad(intercept_trace("Case4", 0, 0.0, 1.0, 1.0)) == 0.0


def standoff_trace(in_view: str, horizon_in: float, horizon_out: float, seed: int = 0, trigger_at: int | None = None) -> claims.TracedRun:
    """A standoff trace whose target is in view ('1') or not ('0') at each 2 Hz epoch.

    Aircraft 1 sits 50 m west of the target heading east (in view) or west (out of view);
    aircraft 2 is out of range.  The horizon is ``horizon_in`` / ``horizon_out`` in / out of view;
    ``trigger_at`` adds a sighting re-plan with a 2.7 s horizon at the epoch after that one.
    """
    seen = np.array([c == "1" for c in in_view])
    steps = 10 * len(seen)
    t = 0.05 * np.arange(1, steps + 1)
    heading = np.where(np.repeat(seen, 10), 0.0, np.pi)
    aircraft1 = np.column_stack([np.full(steps, -50.0), np.zeros(steps), heading])
    aircraft2 = np.tile([5_000.0, 5_000.0, 0.0], (steps, 1))
    snap = t[9::10]
    horizon = np.where(seen, horizon_in, horizon_out) + 0.01 * seed
    replan = [0.0, 0.25]
    if trigger_at is not None:
        replan += [snap[trigger_at], snap[trigger_at] + 0.75]  # the trigger's plan, then the next one
        horizon[trigger_at + 1] = 2.7
    return traced("standoff", "Adapt", seed, {"camera_range": 100.0}, t=t, true_pose=aircraft1, aircraft2_pose=aircraft2,
                  target_true=np.zeros((steps, 2)), snap_t=snap, horizon_s=horizon, replan_t=np.array(replan))


def test_standoff_visibility_from_the_trace() -> None:
    run = standoff_trace("1100111", 13.0, 13.0)
    assert claims.target_in_view(run).tolist() == [True, True, False, False, True, True, True]


def test_standoff_horizon_out_of_view() -> None:
    pattern = "1" * 20 + "0" * 8 + "1" * 20 + "0" * 8 + "1" * 4
    kind = claims.TraceNegative("standoff", claims.horizon_change_out_of_view)
    shrinks = Evidence(frame([]), PAPER, traces=[standoff_trace(pattern, 13.0, 6.0, seed) for seed in range(3)])
    grows = Evidence(frame([]), PAPER, traces=[standoff_trace(pattern, 6.0, 13.0, seed) for seed in range(3)])
    assert verdict_of(kind, shrinks) == HOLDS
    assert verdict_of(kind, grows) == FAILS
    assert math.isnan(claims.horizon_change_out_of_view(standoff_trace("1" * 30, 13.0, 6.0)))
    # a sighting trigger's short horizon right before the target leaves is not "the horizon before"
    flat = standoff_trace("1" * 10 + "0" * 10 + "1" * 3 + "0" * 10, 13.0, 13.0, trigger_at=20)
    assert trace_metrics._trigger_horizon(flat).tolist().count(True) == 1
    assert claims.horizon_change_out_of_view(flat) == pytest.approx(0.0)


# -- Figure 4 --------------------------------------------------------------------------------
def fig04(velocity_peak: float = 50.0, acceleration_peak: float = 50.0, cooperative_gain: float = 2.0,
          dip: bool = False, final_fraction: float = 0.2) -> pd.DataFrame:
    """Figure 4-like series for every criterion and case, with chosen peak times."""
    t = np.arange(0.0, 150.5, 0.5)
    bump = np.exp(-((t - velocity_peak) ** 2) / 200.0)
    velocity = np.where(t > velocity_peak, np.maximum(bump, final_fraction), bump)  # ends at final_fraction of its peak
    rows = []
    for criterion in claims.CRITERIA:
        for case, gain in (("single", 1.0), ("cooperative", cooperative_gain)):
            v = gain * velocity
            information = np.cumsum(v) * 0.5 - (0.3 * (t > 100) if dip else 0.0)
            rows.append(pd.DataFrame({"t": t, "criterion": criterion, "case": case, "information": information,
                                      "velocity": v, "acceleration": np.exp(-((t - acceleration_peak) ** 2) / 50.0)}))
    return pd.concat(rows, ignore_index=True)


CAPS = {"single": np.array([50.0]), "cooperative": np.array([50.0, 50.0])}


def fig4_evidence(**kwargs) -> Evidence:
    return Evidence(frame([]), PAPER, fig04=fig04(**kwargs), cap_times=CAPS)


def test_peak_at_cap() -> None:
    assert verdict_of(claims.PeakAtCap(("A",)), fig4_evidence(velocity_peak=50.5)) == HOLDS
    assert verdict_of(claims.PeakAtCap(("A",)), fig4_evidence(velocity_peak=53.0)) == FAILS
    every = claims.PeakAtCap(claims.CRITERIA, ("velocity", "acceleration"), after="peak_just_past_s")
    assert verdict_of(every, fig4_evidence(velocity_peak=53.0, acceleration_peak=51.0)) == HOLDS  # just past
    assert verdict_of(every, fig4_evidence(velocity_peak=53.0, acceleration_peak=40.0)) == FAILS  # acceleration before CAP
    assert verdict_of(every, fig4_evidence(velocity_peak=75.0)) == FAILS  # long past


def test_fig4_monotone_faster_and_falling() -> None:
    assert verdict_of(claims.Fig4NeverFalls(claims.CRITERIA), fig4_evidence()) == HOLDS
    assert verdict_of(claims.Fig4NeverFalls(claims.CRITERIA), fig4_evidence(dip=True)) == FAILS
    assert verdict_of(claims.Fig4Cooperative(("E",)), fig4_evidence(cooperative_gain=2.0)) == HOLDS
    assert verdict_of(claims.Fig4Cooperative(("E",)), fig4_evidence(cooperative_gain=0.5)) == FAILS
    assert verdict_of(claims.Fig4VelocityFalls(claims.CRITERIA), fig4_evidence(final_fraction=0.2)) == HOLDS
    assert verdict_of(claims.Fig4VelocityFalls(claims.CRITERIA), fig4_evidence(velocity_peak=150.0)) == FAILS  # still rising at the end


# -- declarations and identities ---------------------------------------------------------------
def test_every_claim_quotes_the_paper() -> None:
    ids = [c.id for c in claims.CLAIMS]
    assert len(ids) == len(set(ids)) and len(ids) >= 25
    for claim in claims.CLAIMS:
        assert claim.quote.strip() and len(claim.quote) <= 200, claim.id
        assert claim.source.startswith("Sec. "), claim.id
        assert claim.statement.strip(), claim.id
        assert claim.quantifier in (claims.ALL, ANY), claim.id
    quotes = [" ".join(c.quote.split()) for c in claims.CLAIMS]
    # one claim per sentence: no sentence (nor a clause of it) is quoted by two claims
    assert [(a, b) for a in quotes for b in quotes if a is not b and a in b] == []
    headlines = [c for c in claims.CLAIMS if c.headline]
    assert {c.id for c in headlines} >= {"compute-between-short-and-long", "adaptive-cost-below-fixed", "info-cost-degrades-navigation",
                                         "intercept-navigation-weight-straightens", "standoff-target-in-view"}
    assert all(c.cause and not re.search(r"\d{2,}", c.cause) for c in headlines)  # a cause in words, its numbers come from the tests
    identities = [c for c in claims.CLAIMS if c.identity]
    assert {c.id for c in identities} >= {"a-optimality-peaks-at-cap", "information-never-decreases"}
    assert all(c.kind == IDENTITY for c in identities)


@pytest.mark.skipif(not os.environ.get("ARHC_PAPER"), reason="set ARHC_PAPER to the paper's Markdown text to check the quotes")
def test_quotes_are_verbatim() -> None:
    paper = re.sub(r"\s+", " ", Path(os.environ["ARHC_PAPER"]).read_text())
    assert [c.id for c in claims.CLAIMS if re.sub(r"\s+", " ", c.quote) not in paper] == []


def test_identities_are_reported_not_counted(tmp_path) -> None:
    """An identity's verdict is 'identity' whatever its code check says, and the report's tallies leave it out."""
    failing_check = claim_of(claims.Fig4NeverFalls(("A",)), identity="holds by construction")
    result = claim_of(claims.Fig4NeverFalls(("D",)))
    frame_ = claims.evaluate(fig4_evidence(dip=True), BOOT, [failing_check, result], **THRESHOLDS)
    rows = frame_[frame_.level == "claim"]
    assert rows.verdict.tolist() == [IDENTITY, FAILS]
    assert rows.kind.tolist() == ["identity", "result"]
    assert rows.note.iloc[0] == "code check: does not hold" and rows.evidence.iloc[0].startswith("identity: holds by construction")
    text = markdown_report.claims_section(frame_)
    assert "**1 results:** ✅ holds: 0, ❌ does not hold: 1" in text
    assert "**1 identities** of the model, not counted as results (their numerical check of the code: does not hold: 1)" in text
    assert "the paper says “quote”" in text and "| Sec. X |" in text and "code check: does not hold" in text


def test_every_paper_claim_is_evaluable_on_a_complete_dataset() -> None:
    """Every definition in CLAIMS finds its data in a frame with all scenarios and traces (no typo in names)."""
    rng = np.random.default_rng(6)
    rows = []
    for scenario in claims.NAVIGATION:
        for setting in claims.FOREST_SETTINGS:
            for leg in claims.NAV_LEGS:
                rows += [{"scenario": scenario, "setting": setting, "seed": s, "leg": leg, "cost": rng.normal(5e4, 1e3),
                          "comp_s": rng.uniform(1, 2), "evaluations": rng.integers(100, 200), "stage_evaluations": rng.integers(500, 900), "mean_horizon_s": rng.uniform(1, 5)} for s in range(8)]
    for setting in claims.FOREST_SETTINGS:
        rows += [{"scenario": "exploration", "setting": setting, "seed": s, "leg": "explore", "initial_mean_error_m": 8.0,
                  "final_mean_error_m": rng.uniform(1, 3)} for s in range(8)]
    for case in claims.INTERCEPT_CASES:
        rows += [{"scenario": "intercept", "setting": case, "seed": s, "leg": "intercept", "cap_m": rng.uniform(0, 5),
                  "trace_P_final_m2": rng.uniform(30, 200)} for s in range(8)]
    rows += [{"scenario": "standoff", "setting": "Adapt", "seed": s, "leg": "standoff", "in_view_fraction": rng.uniform(0.6, 0.9)} for s in range(8)]
    traces = [traced("exploration", info_cost=rng.uniform(size=50), mean_error=rng.uniform(size=50))]
    traces += [intercept_trace(case, 0, 1.0, 5.0, 3.0, 0.1) for case in claims.INTERCEPT_CASES]
    standoff = standoff_trace("1" * 20 + "0" * 8 + "1" * 20, 13.0, 6.0)
    traces.append(claims.TracedRun("standoff", "Adapt", 0, {**standoff.arrays, "info_cost": rng.uniform(size=48)}, standoff.params))
    ev = Evidence(pd.DataFrame(rows), PAPER, fig04=fig04(), cap_times=CAPS, traces=traces)
    result = claims.evaluate(ev, BOOT, **THRESHOLDS)
    assert set(result[result.level == "claim"].claim) == {c.id for c in claims.CLAIMS}
    assert (result[result.level == "test"].verdict != NOT_EVALUATED).all()
    assert (result[result.level == "claim"].evidence != "").all()


def test_a_claim_over_legs_not_all_reached_says_so() -> None:
    """A claim judged on legs of which some ended at the time limit carries how many reached."""
    rng = np.random.default_rng(1)
    base = rng.normal(50_000, 5_000, size=10)
    legs = frame(paired_legs("nav-fixed", {"Long": base - 100, "Short": base}))
    kind = claims.Order("nav-fixed", "cost", ("there",), (("Long", "Short"),))
    for reached, expect in ((1.0, None), (0.0, "19 of 20")):
        flagged = legs.assign(reached=np.where((legs["setting"] == "Long") & (legs["seed"] == 4), reached, 1.0))
        row = claims.evaluate(Evidence(flagged, PAPER), BOOT, [claim_of(kind)], **THRESHOLDS).iloc[0]
        if expect is None:
            assert "reached" not in row["evidence"] and row["note"] == ""
        else:
            assert f"did not all reach their goal: {expect} reached" in row["evidence"] and expect in row["note"]
