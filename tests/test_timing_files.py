"""Timing lives in files of its own: a second run of the same seeds changes only those.

The machine-independent form of "a second clean run changes nothing but timing": the same legs
with every timing column (CPU and wall seconds, ``arhc.run_result.is_timing``) multiplied by random
factors must give byte-identical non-timing files, and the timing file must carry the change.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from arhc.report import aggregate
from arhc.report.checked_files import DamagedFile
from arhc.run_result import is_timing, is_timing_column

DATA = Path(__file__).resolve().parent.parent / "report" / "data"


def _legs(rows: int = 12) -> pd.DataFrame:
    rng = np.random.default_rng(3)
    return pd.DataFrame(
        {
            "scenario": "nav-fixed",
            "setting": np.repeat(["Short", "Long"], rows // 2),
            "seed": np.tile(np.arange(rows // 4), 4),
            "leg": np.tile(np.repeat(["there", "back"], rows // 4), 2),
            "cost": rng.uniform(4e4, 6e4, rows),
            "stage_evaluations": rng.integers(10_000, 90_000, rows),
            "comp_s": rng.uniform(0.01, 0.1, rows),
            "run_comp_s": rng.uniform(0.02, 0.2, rows),
            "wall_s": rng.uniform(0.1, 0.5, rows),
            "reached": True,
        }
    )


def _perturbed(frame: pd.DataFrame, seed: int) -> pd.DataFrame:
    """The frame with every timing column times factors in [0.7, 1.3] (another machine's load)."""
    rng = np.random.default_rng(seed)
    out = frame.copy()
    for column in aggregate.timing_columns(frame):
        out[column] = out[column] * rng.uniform(0.7, 1.3, len(out))
    return out


def test_timing_columns_are_exactly_the_timing_keys():
    frame = _legs()
    assert aggregate.timing_columns(frame) == ["comp_s", "run_comp_s", "wall_s"]
    assert all(is_timing(c.removeprefix("run_")) for c in aggregate.timing_columns(frame))


def test_write_legs_puts_timing_beside_and_read_legs_joins_it_back(tmp_path):
    frame = _legs()
    timing_path = aggregate.write_legs(frame, tmp_path / "legs.csv")
    assert timing_path == tmp_path / "timing.csv"
    legs_only = pd.read_csv(tmp_path / "legs.csv")
    assert not aggregate.timing_columns(legs_only)
    assert list(pd.read_csv(timing_path).columns) == [*aggregate.KEYS, "comp_s", "run_comp_s", "wall_s"]
    back = aggregate.read_frame(tmp_path / "legs.csv")
    pd.testing.assert_frame_equal(back[frame.columns], frame, check_dtype=False)


@pytest.mark.parametrize("seed", range(5))
def test_perturbed_timing_changes_only_the_timing_file(tmp_path, seed):
    frame = _legs()
    first, second = tmp_path / "a", tmp_path / "b"
    first.mkdir(), second.mkdir()
    aggregate.write_legs(frame, first / "legs.csv")
    aggregate.write_legs(_perturbed(frame, seed), second / "legs.csv")
    assert (first / "legs.csv").read_bytes() == (second / "legs.csv").read_bytes()
    assert (first / "timing.csv").read_bytes() != (second / "timing.csv").read_bytes()


@pytest.mark.parametrize("seed", range(3))
def test_summaries_of_perturbed_timing_differ_only_in_their_timing_files(tmp_path, seed):
    """The summaries still show the CPU seconds (in their own files) and only those files move."""
    frame = _legs(24)
    bootstrap = aggregate.Bootstrap(resamples=200, seed=0)
    written = {}
    for name, legs in (("a", frame), ("b", _perturbed(frame, seed))):
        names = [tmp_path / f"{name}.{ext}" for ext in ("csv", "md", "timing.csv", "timing.md")]
        aggregate.write_summary(aggregate.summary_table(legs, bootstrap), *names)
        written[name] = [path.read_bytes() for path in names]
    assert written["a"][:2] == written["b"][:2]  # summary CSV and Markdown: byte-identical
    assert written["a"][2] != written["b"][2] and written["a"][3] != written["b"][3]
    main, timing = pd.read_csv(tmp_path / "a.csv"), pd.read_csv(tmp_path / "a.timing.csv")
    assert not main["metric"].map(is_timing_column).any()
    assert set(timing["metric"]) == {"comp_s", "run_comp_s", "wall_s"}
    assert "comp_s [s] mean (median)" in (tmp_path / "a.timing.md").read_text()


def test_a_timing_file_of_other_rows_is_refused(tmp_path):
    frame = _legs()
    aggregate.write_legs(frame, tmp_path / "legs.csv")
    timing = pd.read_csv(tmp_path / "timing.csv")
    timing.iloc[::-1].to_csv(tmp_path / "timing.csv", index=False)
    with pytest.raises(DamagedFile, match="not the rows of legs.csv"):
        aggregate.read_frame(tmp_path / "legs.csv")


@pytest.mark.skipif(not (DATA / "nav-fixed" / "timing.csv").exists(), reason="no committed timing.csv")
def test_committed_legs_hold_no_timing_and_their_timing_files_match():
    paths = sorted([*DATA.glob("*/legs.csv"), *DATA.glob("readings/*/*/legs.csv")])
    assert paths
    for path in paths:
        assert not aggregate.timing_columns(pd.read_csv(path)), path
        assert "comp_s" in aggregate.read_frame(path).columns, path
