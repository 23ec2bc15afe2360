"""Predicted wall time of a run on more cores, from the job benchmark files it wrote.

    .venv/bin/python scripts/scaling.py results/benchmarks          # the full run's (output_dir ".")
    .venv/bin/python scripts/scaling.py output/ci/results/benchmarks --cores 4 16 64

Every computing job writes a Snakemake benchmark file (``s``: its wall seconds) under
``results/benchmarks/<rule>/...`` or ``results/benchmarks/<rule>.tsv``.  The pipeline is a
chain of stages (simulations, then aggregates, then tables, figures and claims, then the
reports): a job of a stage waits for jobs of the stages before it.  The critical path is bounded
above by the sum over stages of the stage's longest job (:data:`STAGES`; the true path through
the job DAG can only be shorter), and the work ``W`` is the sum of all job times.  On ``P`` cores
a greedy scheduler needs at least ``max(W / P, CP)`` and at most ``W / P + CP`` (Graham's bound
for list scheduling); both are printed.  Snakemake's own scheduling and start-up per job are not
in the files (about 0.2 s of its CPU per job), nor are other users of a shared machine.
"""

from __future__ import annotations

import argparse
import csv
from collections import defaultdict
from collections.abc import Iterable, Mapping
from pathlib import Path

#: Stage of each rule that writes a benchmark file (rules not listed count as the last stage).
STAGES: dict[str, int] = {
    "simulate": 0, "trace": 0, "readings": 0, "bearings_only_example": 0, "closest_reading": 0,
    "aggregate": 1,
    "tables": 2, "figures": 2, "claims": 2, "compare": 2, "default_claims": 2,
    "report": 3,
}  # fmt: skip


def job_times(folder: Path) -> dict[str, list[float]]:
    """Wall seconds of every benchmark file under ``folder``, by the rule folder (or file) it is in."""
    times: dict[str, list[float]] = defaultdict(list)
    for path in sorted(folder.rglob("*.tsv")):
        rule = path.relative_to(folder).parts[0].removesuffix(".tsv")
        with path.open() as handle:
            rows = list(csv.DictReader(handle, delimiter="\t"))
        if not rows or "s" not in rows[0]:
            raise ValueError(f"{path}: not a Snakemake benchmark file (no column 's')")
        times[rule].append(float(rows[-1]["s"]))
    if not times:
        raise ValueError(f"{folder}: no benchmark files (*.tsv)")
    return dict(times)


def critical_path(times: Mapping[str, Iterable[float]]) -> float:
    """Sum over stages of the longest job of the stage: an upper bound of the DAG's critical path."""
    last = max(STAGES.values()) + 1
    longest: dict[int, float] = defaultdict(float)
    for rule, values in times.items():
        stage = STAGES.get(rule, last)
        longest[stage] = max(longest[stage], max(values, default=0.0))
    return sum(longest.values())


def predictions(times: Mapping[str, Iterable[float]], cores: Iterable[int]) -> list[tuple[int, float, float]]:
    """``(P, lower, upper)`` wall seconds on ``P`` cores: ``max(W/P, CP)`` and ``W/P + CP``."""
    work = sum(sum(values) for values in times.values())
    path = critical_path(times)
    return [(p, max(work / p, path), work / p + path) for p in cores]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("benchmarks", type=Path, help="a run's results/benchmarks folder")
    parser.add_argument("--cores", type=int, nargs="+", default=[1, 2, 4, 16, 64])
    args = parser.parse_args(argv)
    times = job_times(args.benchmarks)
    work = sum(sum(v) for v in times.values())
    print(f"{sum(len(v) for v in times.values())} jobs, work {work:.0f} s, critical path <= {critical_path(times):.0f} s")
    for rule in sorted(times, key=lambda r: (STAGES.get(r, 99), r)):
        print(f"  {rule:<24} {len(times[rule]):4d} jobs  {sum(times[rule]):8.1f} s  longest {max(times[rule]):6.1f} s")
    for p, low, high in predictions(times, args.cores):
        print(f"{p:3d} cores: {low:7.0f} - {high:7.0f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
