"""Claim verdicts rest on machine-independent evidence only (issue #27, point 1).

CPU seconds move with the machine and its load: two clean runs of the same commit gave the same
legs to the bit and different CPU seconds.  A verdict that moved with them would be a verdict
about the machine.  Here the claims are evaluated on the committed full run's legs and traced
runs (``report/data``) twice: as committed, and with every CPU-time column multiplied by seeded
random factors in [0.7, 1.3], one per block of 10 consecutive seeds of a (scenario, setting):
a simulation job runs its seeds one after the other, and the load of a shared machine changes
over its minutes.  Every claim keeps its verdict under each of twelve such perturbations, while
the tests that read CPU seconds do see the new numbers (the columns are read, they never
decide).  On the code before issue #27 the perturbation of seed 9 moved
``mahalanobis-outliers-skew`` from inconclusive to does not hold, as a second clean run did.

The bootstrap has fewer resamples than the report's (1,000, not 4,000): the property tested,
that timing never decides, holds for any bootstrap, and each evaluation takes a quarter of the
time.
"""

from __future__ import annotations

import functools
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from arhc.report import aggregate, claims
from arhc.sim import bearings_only as bot
from arhc.report.aggregate import Bootstrap
from arhc.run_result import is_timing

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "report" / "data"
#: The time-measuring columns of a legs table, written out here (not taken from the package): a
#: new timing column must be added by hand, and the package must agree (checked below).
TIMING_COLUMNS = {"comp_s", "run_comp_s", "wall_s"}


def committed_evidence() -> claims.Evidence:
    """The committed full run's legs and traced runs, and Figure 4's example (computed: it is not kept)."""
    legs = sorted(DATA.glob("*/legs.csv"))
    traces = sorted(DATA.glob("traces/*/*/seed*.npz"))
    if not legs or not traces:
        pytest.skip("no committed full run in report/data")
    evidence = claims.Evidence.load(legs, ROOT / "config" / "paper_values.yaml", traces=[(npz, npz.with_suffix(".json")) for npz in traces])
    from arhc.sim.bearings_only import case_cap_times

    return replace(evidence, fig04=bot.bot_example(), cap_times=case_cap_times())


def perturbed_timing(legs: pd.DataFrame, seed: int, low: float = 0.7, high: float = 1.3, block: int = 10) -> pd.DataFrame:
    """``legs`` with each timing column times a random factor in [low, high] per ``block``
    consecutive seeds of a (scenario, setting)."""
    rng = np.random.default_rng(seed)
    out = legs.copy()
    blocks = legs.groupby(["scenario", "setting", legs["seed"] // block], sort=False).ngroup().to_numpy()
    for column in sorted(TIMING_COLUMNS & set(legs.columns)):  # sorted: a set's order changes per process
        out[column] = legs[column] * rng.uniform(low, high, blocks.max() + 1)[blocks]
    return out


def verdicts(frame: pd.DataFrame) -> pd.Series:
    return frame[frame["level"] == "claim"].set_index("claim")["verdict"]


@pytest.mark.parametrize("seed", range(4))
def test_perturbed_timing_stays_in_range_and_keeps_the_rest(seed) -> None:
    legs = pd.DataFrame({"scenario": "s", "setting": "a", "seed": np.arange(30), "leg": "there",
                         "comp_s": np.ones(30), "wall_s": np.full(30, 2.0), "cost": np.arange(30.0)})
    out = perturbed_timing(legs, seed)
    assert out["comp_s"].between(0.7, 1.3).all() and out["comp_s"].nunique() == 3  # one factor per 10 seeds
    assert (out["wall_s"] / out["comp_s"] == 2.0).all() or out["wall_s"].between(1.4, 2.6).all()
    pd.testing.assert_series_equal(out["cost"], legs["cost"])


@functools.cache
def as_committed() -> tuple[claims.Evidence, Bootstrap, dict, pd.DataFrame]:
    """The committed evidence, the bootstrap, the thresholds and the claims on them (once per worker)."""
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    boot, thresholds = Bootstrap(resamples=1000, seed=config["bootstrap"]["seed"]), config["claims"]
    evidence = committed_evidence()
    return evidence, boot, thresholds, claims.evaluate(evidence, boot, **thresholds)


@pytest.mark.data
@pytest.mark.slow
@pytest.mark.parametrize("seed", range(12))
def test_claim_verdicts_do_not_move_with_cpu_time(seed) -> None:
    evidence, boot, thresholds, committed = as_committed()
    assert {c for c in evidence.legs.columns if is_timing(c.removeprefix("run_"))} == TIMING_COLUMNS
    slowed = claims.evaluate(replace(evidence, legs=perturbed_timing(evidence.legs, seed)), boot, **thresholds)
    before, after = verdicts(committed), verdicts(slowed)
    assert {c: (before[c], after[c]) for c in before.index if before[c] != after[c]} == {}
    # the CPU-second tests saw the perturbation: the columns are read, they just never decide
    tests = committed["level"] == "test"
    moved = committed.loc[tests, "estimate"].to_numpy() != slowed.loc[tests, "estimate"].to_numpy()
    assert moved.any() and committed.loc[tests].loc[moved, "test"].str.contains("comp_s").all()


@pytest.mark.data
@pytest.mark.slow
def test_the_claims_file_of_perturbed_timing_is_byte_identical(tmp_path) -> None:
    """claims.csv as the pipeline writes it (rule claims): the timing tests go to claims-timing.csv,
    and only that file moves with the CPU seconds."""
    evidence, boot, thresholds, committed = as_committed()
    slowed = claims.evaluate(replace(evidence, legs=perturbed_timing(evidence.legs, 0)), boot, **thresholds)
    for name, frame in (("a", committed), ("b", slowed)):
        aggregate.write_split(frame, frame["role"] == claims.TIMING, tmp_path / f"{name}.csv")
    assert (tmp_path / "a.csv").read_bytes() == (tmp_path / "b.csv").read_bytes()
    assert (tmp_path / "a-timing.csv").read_bytes() != (tmp_path / "b-timing.csv").read_bytes()
