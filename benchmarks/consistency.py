"""Closed-loop consistency and legs reached under readings of the config (issue 28).

For every (reading, scenario, setting) it flies the seeds with ``arhc.sim.consistency`` and
prints the legs reached, the Monte Carlo NEES of vehicle position (2 dof), pose (3 dof) and
landmarks (2 dof each) against the two-sided 95 % chi-square interval of one epoch's average,
and the final cost per leg (mean, median, max).  ``default`` is the scenario's own parameters;
any other name is an alternative of config/config.yaml's ``readings``.

    python benchmarks/consistency.py --readings default range-gauss5 range-gauss10 bearing-variance \\
        --scenarios nav-mahalanobis nav-info --settings Short Long --seeds 0 10 [--jobs 2] [--csv out.csv]
"""

from __future__ import annotations

import argparse
import csv
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import yaml

from arhc import numerics
from arhc.report.paper_readings import readings_of
from arhc.sim.consistency import ConsistencyRun, run_consistency, summarise

ROOT = Path(__file__).resolve().parents[1]


def _overrides(config: dict, reading: str, scenario: str) -> dict:
    params = dict(config["scenarios"][scenario]["params"])
    if reading == "default":
        return params
    alternatives = readings_of(config["readings"])
    if reading not in alternatives:
        raise SystemExit(f"unknown reading {reading!r}; choose default or one of {sorted(alternatives)}")
    return {**params, **alternatives[reading].params}


def _one(job: tuple[str, str, int, dict]) -> ConsistencyRun:
    numerics.apply()
    scenario, setting, seed, params = job
    return run_consistency(scenario, setting, seed, params)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", default=str(ROOT / "config" / "config.yaml"))
    parser.add_argument("--readings", nargs="+", default=["default"])
    parser.add_argument("--scenarios", nargs="+", default=["nav-mahalanobis"])
    parser.add_argument("--settings", nargs="+", default=["Short", "Long"])
    parser.add_argument("--seeds", nargs=2, type=int, default=[0, 10], metavar=("FIRST", "STOP"))
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--csv", help="also write the rows to this CSV file")
    args = parser.parse_args(argv)
    config = yaml.safe_load(Path(args.config).read_text())
    rows = []
    for reading in args.readings:
        for scenario in args.scenarios:
            params = _overrides(config, reading, scenario)
            for setting in args.settings:
                jobs = [(scenario, setting, seed, params) for seed in range(*args.seeds)]
                with ProcessPoolExecutor(args.jobs) as pool:
                    runs = list(pool.map(_one, jobs))
                row = {"reading": reading, "scenario": scenario, "setting": setting, **summarise(runs)}
                for leg in ("there", "back"):
                    costs = np.array([l["cost"] for run in runs for l in run.legs if l["name"] == leg])
                    reached = sum(bool(l["reached"]) for run in runs for l in run.legs if l["name"] == leg)
                    row.update({f"{leg}_reached": reached, f"{leg}_legs": len(costs), f"{leg}_cost_mean": costs.mean(),
                                f"{leg}_cost_median": float(np.median(costs)), f"{leg}_cost_max": costs.max()})
                rows.append(row)
                print(f"{reading:16s} {scenario:15s} {setting:6s} reached {row['legs_reached']}/{row['legs']} | "
                      f"NEES pos {row['position_nees']:.2f} [{row['position_low']:.2f}, {row['position_high']:.2f}] "
                      f"in {row['position_inside']:.0%}, pose {row['pose_nees']:.2f} [{row['pose_low']:.2f}, "
                      f"{row['pose_high']:.2f}] in {row['pose_inside']:.0%}, landmarks {row['landmark_nees']:.2f} in "
                      f"{row['landmark_inside']:.0%} | cost there {row['there_cost_mean']:.0f} (median "
                      f"{row['there_cost_median']:.0f}, max {row['there_cost_max']:.0f}), back {row['back_cost_mean']:.0f} "
                      f"(median {row['back_cost_median']:.0f}, max {row['back_cost_max']:.0f})", flush=True)
    if args.csv:
        with open(args.csv, "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
