"""scripts/scaling.py: critical path and predicted wall times from benchmark files (synthetic ones)."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[1] / "scripts/scaling.py"
spec = importlib.util.spec_from_file_location("scaling", SCRIPT)
scaling = importlib.util.module_from_spec(spec)
spec.loader.exec_module(scaling)


def benchmark(path: Path, seconds: float) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(f"s\th:m:s\tmax_rss\n{seconds}\t0:00:01\t10\n")


def test_bounds_on_a_known_dag(tmp_path: Path) -> None:
    for k, s in enumerate((40.0, 30.0, 30.0)):
        benchmark(tmp_path / "simulate" / "nav" / f"block{k}.tsv", s)
    benchmark(tmp_path / "aggregate" / "nav.tsv", 5.0)
    benchmark(tmp_path / "claims.tsv", 10.0)
    times = scaling.job_times(tmp_path)
    assert times == {"simulate": [40.0, 30.0, 30.0], "aggregate": [5.0], "claims": [10.0]}
    assert scaling.critical_path(times) == 40.0 + 5.0 + 10.0
    (one, low1, high1), (many, low64, high64) = scaling.predictions(times, [1, 64])
    assert (one, low1) == (1, 115.0) and high1 == 115.0 + 55.0  # all the work on one core
    assert (many, low64) == (64, 55.0) and high64 == pytest.approx(115.0 / 64 + 55.0)  # the critical path dominates


def test_a_folder_without_benchmarks_is_named(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="no benchmark files"):
        scaling.job_times(tmp_path)
