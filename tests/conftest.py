"""Tests run in the runs' numerical environment (one thread, the same kernels: ``arhc.numerics``),
set here, before any test module imports numpy."""

import sys
from pathlib import Path

import pytest

from arhc import numerics

numerics.apply()


@pytest.fixture(scope="session")
def benchmark_instances():
    """``benchmarks/bench_planner.instances``: the planner benchmark's seeded forest problems."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    from bench_planner import instances

    return instances
