"""Readings of unstated quantities: configuration, pairing by seed, verdict comparison, cell judgement."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import pytest
import yaml

from arhc.report import claims, paper_readings
from arhc.report.aggregate import Bootstrap
from arhc.report.tolerance import Tolerance

SECTION = {
    "seeds": {"first": 0, "count": 4},
    "quantities": {
        "prior": {"default": "d", "why": "w", "scenarios": ["intercept"],
                  "alternatives": {"wide": {"target_prior_sigma2_m2": 100.0}, "none": {"target_prior_offset": "none"}}},
        "speed": {"default": "d", "why": "w", "scenarios": ["standoff"], "seeds": {"first": 0, "count": 2},
                  "alternatives": {"fast": {"speed": 30.0}}},
    },
}


def test_alternatives_are_named_readings_with_their_quantity_and_seeds() -> None:
    found = paper_readings.readings_of(SECTION)
    assert list(found) == ["wide", "none", "fast"]
    assert found["wide"].quantity == "prior" and found["wide"].seeds == (0, 1, 2, 3)
    assert found["fast"].seeds == (0, 1)  # the quantity's own seeds
    assert paper_readings.reading_params({"duration_s": 13.0, "speed": 20.0}, found["fast"], "standoff") == {"duration_s": 13.0, "speed": 30.0}


def test_overrides_per_scenario() -> None:
    section = {"seeds": {"first": 0, "count": 2}, "quantities": {"closest": {
        "default": "d", "why": "w", "scenarios": ["nav-fixed", "intercept"],
        "alternatives": {"closest": {"per_scenario": {"nav-fixed": {"backend": "sqp-fd", "initial_search": "random"},
                                                      "intercept": {"backend": "sqp-fd"}}}}}}}
    closest = paper_readings.readings_of(section)["closest"]
    assert paper_readings.reading_params({"n_trees": 50}, closest, "nav-fixed") == {"n_trees": 50, "backend": "sqp-fd", "initial_search": "random"}
    assert paper_readings.reading_params({}, closest, "intercept") == {"backend": "sqp-fd"}
    wrong = paper_readings.Reading("x", "q", ("nav-fixed", "nav-info"), {"per_scenario": {"nav-fixed": {}}}, (0,))
    with pytest.raises(ValueError, match="per_scenario"):
        paper_readings.reading_params({}, wrong, "nav-info")


def test_a_reading_name_used_twice_is_an_error() -> None:
    twice = {**SECTION, "quantities": {**SECTION["quantities"], "other": {**SECTION["quantities"]["speed"], "alternatives": {"wide": {}}}}}
    with pytest.raises(ValueError, match="'wide' is used twice"):
        paper_readings.readings_of(twice)


def legs(scenario: str, values: dict[int, float], metric: str = "cap_m") -> pd.DataFrame:
    return pd.DataFrame([{"scenario": scenario, "setting": "Case1", "seed": s, "leg": "intercept", metric: v} for s, v in values.items()])


def test_reading_data_replaces_its_scenarios_on_its_seeds_only() -> None:
    default = claims.Evidence(legs=pd.concat([legs("intercept", {0: 1.0, 1: 2.0, 7: 3.0}), legs("standoff", {0: 5.0, 7: 6.0})]), paper={})
    reading = paper_readings.readings_of(SECTION)["wide"]
    paired = paper_readings.on_seeds(default, reading.seeds)
    assert sorted(paired.legs["seed"]) == [0, 0, 1]
    under = paper_readings.substituted(paired, reading, legs("intercept", {0: 10.0, 1: 20.0, 9: 99.0}), [])
    intercept = under.legs[under.legs["scenario"] == "intercept"].set_index("seed")["cap_m"]
    assert intercept.to_dict() == {0: 10.0, 1: 20.0}  # seed 9 is not a seed of the reading
    assert under.legs[under.legs["scenario"] == "standoff"]["cap_m"].tolist() == [5.0]  # untouched, same seeds


def test_a_claim_is_robust_unless_an_alternative_changes_its_verdict() -> None:
    found = paper_readings.readings_of(SECTION)
    verdicts = pd.DataFrame([
        {"claim": "a", "reading_name": "wide", "default": claims.HOLDS, "reading": claims.HOLDS},
        {"claim": "a", "reading_name": "fast", "default": claims.HOLDS, "reading": claims.HOLDS},
        {"claim": "b", "reading_name": "wide", "default": claims.FAILS, "reading": claims.HOLDS},
        {"claim": "b", "reading_name": "none", "default": claims.FAILS, "reading": claims.FAILS},
        {"claim": "b", "reading_name": "fast", "default": claims.FAILS, "reading": claims.INCONCLUSIVE},
    ])
    robust = paper_readings.robustness(verdicts, found).set_index("claim")["robust"]
    assert robust["a"] == "robust"
    assert robust["b"] == "depends on prior, speed"
    full = pd.DataFrame([{"claim": c, "level": "claim", "kind": claims.RESULT, "verdict": v}
                         for c, v in (("a", claims.HOLDS), ("b", claims.FAILS), ("c", claims.HOLDS))])
    # c: fewer seeds make it inconclusive under both, default and reading: no reading changes it
    verdicts = pd.concat([verdicts, pd.DataFrame([{"claim": "c", "reading_name": "wide", "default": claims.INCONCLUSIVE,
                                                    "reading": claims.INCONCLUSIVE}])], ignore_index=True)
    once_more = paper_readings.judged_once_more(full, verdicts).set_index("claim")["holds_under"]
    assert once_more.to_dict() == {"a": "every", "b": "some", "c": "every"}


def test_mc_error_counts_the_papers_hundred_runs() -> None:
    """With n = n_paper the bound is k sqrt(2) s / sqrt(n); a 10-seed reading gets k s sqrt(1/10 + 1/100)."""
    tol = Tolerance("mc_error", 3.0, "r")
    cell = {"value": 100.0, "paper": 100.0 + 3.0 * math.sqrt(2.0) * 10.0 / 10.0 - 1e-9, "std": 10.0, "n": 100}
    assert tol.within(cell) and not tol.within({**cell, "paper": cell["paper"] + 2e-9})
    ten = {"value": 100.0, "std": 10.0, "n": 10, "n_paper": 100}
    bound = 3.0 * 10.0 * math.sqrt(0.1 + 0.01)
    assert tol.within({**ten, "paper": 100.0 + bound - 1e-9}) and not tol.within({**ten, "paper": 100.0 + bound + 1e-9})


def test_deviating_cells_are_judged_by_the_principle_they_fail() -> None:
    tolerances = {
        "table6.Case1.cap_m": Tolerance("deviates", 0.0, "r", principle=Tolerance("single_run", 0.0, "p")),
        "table6.Case2.cap_m": Tolerance("single_run", 0.0, "r"),  # not deviating: not judged here
    }
    cells = pd.DataFrame([
        {"table": "table6", "row": "Case1", "column": "cap_m", "value": 1.0, "paper": 2.0, "p025": 0.5, "p975": 2.5, "n": 4, "ci_low": 0.8, "ci_high": 1.2},
        {"table": "table6", "row": "Case2", "column": "cap_m", "value": 1.0, "paper": 9.0, "p025": 0.5, "p975": 2.5, "n": 4, "ci_low": 0.8, "ci_high": 1.2},
    ])
    judged = paper_readings.judge_cells(cells, tolerances)
    deviating = judged[judged["section"] == "deviating"]
    assert deviating["cell"].tolist() == ["table6.Case1.cap_m"] and deviating["within"].tolist() == [True]
    # both cells enter the agreement score
    assert judged.loc[judged["section"] == "scored", "cell"].tolist() == ["table6.Case1.cap_m", "table6.Case2.cap_m"]


def test_agreement_scores_of_the_full_grid_and_of_a_reading_on_its_seeds() -> None:
    def cells(reading, paired_with, factor):
        rows = [("table2.Short.cost_there", 100.0), ("table4.Long.with_info_back", 50.0), ("table6.Case1.cap_m", 2.0)]
        return pd.DataFrame([{"cell": c, "section": "scored", "value": v * factor, "paper": v, "n": 10, "reading": reading,
                              "paired_with": paired_with} for c, v in rows])
    frame = pd.concat([cells("full", "", 1.0), cells("close", "close", math.exp(0.2)), cells("default", "close", math.exp(0.4)),
                       cells("partial", "partial", 1.0).iloc[:1]], ignore_index=True)
    scores = paper_readings.agreement_scores(frame, ["close", "partial"]).set_index(["reading", "label"])["score"]
    assert scores.to_dict() == pytest.approx({("full", "full"): 0.0, ("close", "close"): 0.2, ("close", "default"): 0.4})


def test_stage_ratios_of_every_adaptive_setting_are_compute_cells() -> None:
    for row in ("Long", "Adapt0", "Adapt1", "Adapt2", "Adapt3"):
        for leg in ("there", "back"):
            assert f"table2.{row}.stage_evals_{leg}_ratio" in paper_readings.COMPUTE_CELLS


def test_verdicts_on_the_same_seeds_come_from_the_claims_code() -> None:
    """compare_claims evaluates every claim on both evidences (no data: every result claim not evaluated)."""
    paper = yaml.safe_load((Path(__file__).resolve().parents[1] / "config/paper_values.yaml").read_text())
    empty = claims.Evidence(legs=pd.DataFrame(columns=["scenario", "setting", "seed", "leg"]), paper=paper)
    thresholds = {"intercept_cap_m": 10.0, "peak_tolerance_s": 1.0, "peak_just_past_s": 5.0, "order_of_magnitude": 10.0,
                  "in_view_majority": 0.5, "early_late_fraction": 0.25, "monotone_rel_tol": 1e-3, "min_samples": 5}
    out = paper_readings.compare_claims(empty, empty, Bootstrap(resamples=200), thresholds)
    assert len(out) == len(claims.CLAIMS)
    assert set(out.loc[out["kind"] == claims.RESULT, "reading"]) == {claims.NOT_EVALUATED}


def test_index_shows_the_closest_readings_score_beside_the_default() -> None:
    from arhc.report import markdown_report

    def cells(reading, paired_with, factor):
        rows = [("table2.Short.cost_there", 100.0), ("table4.Long.with_info_back", 50.0), ("table6.Case1.cap_m", 2.0)]
        return pd.DataFrame([{"cell": c, "section": "scored", "value": v * factor, "paper": v, "n": 10, "reading": reading,
                              "paired_with": paired_with} for c, v in rows])
    frame = pd.concat([cells("full", "", math.exp(0.5)), cells("closest", "closest", math.exp(0.2)),
                       cells("default", "closest", math.exp(0.4))], ignore_index=True)
    closest = paper_readings.Reading("closest", "closest-reading", ("nav-fixed", "intercept"),
                                     {"per_scenario": {"nav-fixed": {"backend": "sqp-fd"}, "intercept": {"backend": "sqp-fd"}}}, (0, 1))
    verdicts = pd.DataFrame([{"claim": "a", "reading_name": "closest", "default": "holds", "reading": "does not hold"}])
    text = markdown_report.closest_markdown(frame, verdicts, {"closest": closest})
    assert "main grid scores 0.500" in text and "scores 0.200 on its 2 seeds against 0.400" in text
    assert "backend = sqp-fd" in text and "changes 1 claim verdicts" in text
