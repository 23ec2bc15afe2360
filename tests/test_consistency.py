"""Closed-loop estimate consistency (arhc.sim.consistency): chi-square intervals, the Monte Carlo
summary, and NEES over closed-loop runs in the uncertain regime (issue 28)."""

import math

import numpy as np
import pytest

from arhc.sim.consistency import ConsistencyRun, chi2_interval, run_consistency, summarise
from arhc.sim.missions import run_scenario


def test_chi2_interval_of_one_two_dof_nees_is_the_exponential_quantiles():
    """A 2-dof NEES is exponential with mean 2: its quantiles are -2 ln(1 - p)."""
    low, high = chi2_interval(dof=2, runs=1, confidence=0.95)
    assert low == pytest.approx(-2.0 * math.log(0.975), rel=1e-12)
    assert high == pytest.approx(-2.0 * math.log(0.025), rel=1e-12)


def test_chi2_interval_narrows_around_the_dof_with_more_runs():
    """The average of N values concentrates at the dof: by the central limit theorem the interval
    tends to dof +- 1.96 sqrt(2 dof / N)."""
    low, high = chi2_interval(dof=3, runs=10_000)
    half = 1.959964 * math.sqrt(2 * 3 / 10_000)
    assert low == pytest.approx(3 - half, abs=2e-3) and high == pytest.approx(3 + half, abs=2e-3)


@pytest.mark.parametrize("args", [(0, 5), (2, 0), (2, 5, 1.0), (2, 5, 0.0)])
def test_chi2_interval_rejects_bad_input(args):
    with pytest.raises(ValueError):
        chi2_interval(*args)


def _synthetic(rng, scale: float, epochs: int = 200) -> ConsistencyRun:
    """A run whose NEES are scale x chi-square draws of the right dof (scale 1: consistent)."""
    landmarks = np.full(epochs, 5)
    return ConsistencyRun(
        legs=[{"name": "there", "reached": True, "cost": 1.0}], t=np.arange(epochs) * 0.5, leg=np.zeros(epochs, int),
        position_nees=scale * rng.chisquare(2, epochs), pose_nees=scale * rng.chisquare(3, epochs),
        landmark_nees_sum=scale * rng.chisquare(2 * 5, epochs), landmarks=landmarks,
        position_error_m=np.zeros(epochs), position_sigma_m=np.ones(epochs), full_updates=0, consider_updates=0,
    )


def test_summary_of_consistent_runs_is_inside_the_interval_at_about_its_confidence():
    rng = np.random.default_rng(7)
    summary = summarise([_synthetic(rng, 1.0) for _ in range(20)])
    for name in ("position", "pose", "landmark"):
        assert 0.88 <= summary[f"{name}_inside"] <= 1.0, (name, summary)
    assert summary["position_nees"] == pytest.approx(2.0, rel=0.05)
    assert summary["pose_nees"] == pytest.approx(3.0, rel=0.05)


def test_summary_of_overconfident_runs_is_outside_the_interval():
    rng = np.random.default_rng(8)
    summary = summarise([_synthetic(rng, 3.0) for _ in range(20)])
    assert summary["position_inside"] < 0.05 and summary["pose_inside"] < 0.05 and summary["landmark_inside"] < 0.05


def test_run_consistency_flies_the_run_of_run_scenario_bit_for_bit():
    """Observing the camera epochs leaves the loop as it is: the same legs as ``arhc run``."""
    params = {"leg_time_limit_s": 8.0}
    observed = run_consistency("nav-mahalanobis", "Short", 3, params)
    plain = run_scenario("nav-mahalanobis", "Short", 3, params).result["legs"]
    for mine, theirs in zip(observed.legs, plain, strict=True):
        assert {k: v for k, v in mine.items() if k != "comp_s"} == {k: v for k, v in theirs.items() if k != "comp_s"}
    assert len(observed.t) == 2 * 16  # two legs of 8 s at 2 Hz
    assert np.all(observed.position_nees >= 0) and np.all(observed.landmarks >= 0)


def test_run_consistency_rejects_a_mission_without_a_map():
    with pytest.raises(ValueError, match="intercept"):
        run_consistency("intercept", "Case1", 0)


@pytest.mark.slow
def test_closed_loop_under_the_bearing_variance_reading_reaches_its_goals_and_is_not_overconfident():
    """sigma = 0.1 rad (Sec. V's "variance" read as sigma^2), nav-mahalanobis Long, seeds 0-9.

    Before issue 28 the filter's linearity gate left the vehicle without correcting bearings in
    this regime and most return legs ended at the 120 s limit (seed 1: 59 m off, out of the
    forest).  Both legs of seed 1 (the issue's case) and at least 95 % of the 20 legs must reach
    their goal (measured: 19; seed 2's return crosses unmapped forest, where the estimate
    drifts faster than its covariance says), and the Monte Carlo average NEES of vehicle
    position (2 dof), pose (3 dof) and landmarks (2 dof each), over the epochs all runs flew,
    must stay below the upper end of its two-sided 95 % chi-square interval (not overconfident:
    the 3-sigma ellipses the planner keeps out of cover the truth).  The filter is measured
    underconfident in the closed loop (position NEES ~1 of 2; docs/readings.md#slam-estimator),
    so the lower end is reported, not asserted.
    """
    runs = [run_consistency("nav-mahalanobis", "Long", seed, {"bearing_sigma_rad": 0.1}) for seed in range(10)]
    summary = summarise(runs)
    assert all(leg["reached"] for leg in runs[1].legs), runs[1].legs
    assert summary["legs"] == 20 and summary["legs_reached"] >= 19, [(l["name"], l["reached"]) for r in runs for l in r.legs]
    assert summary["position_nees"] <= summary["position_high"], summary
    assert summary["pose_nees"] <= summary["pose_high"], summary
    pooled = sum(int(r.landmarks[: int(summary["epochs"])].mean()) for r in runs)
    assert summary["landmark_nees"] <= chi2_interval(2, pooled)[1], summary
    assert all(r.full_updates > 0 for r in runs)  # the vehicle is corrected by bearings
