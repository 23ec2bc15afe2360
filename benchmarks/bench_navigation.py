"""CPU seconds of one navigation run (there and back) per horizon setting (docs/performance.md#performance-targets: <= 2 s for Long).

Usage: OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_navigation.py [n_seeds]
Reports process CPU time of the whole closed loop (truth, IMU, SLAM, planner) and, separately,
the planner's share, after one warm-up run that loads the compiled kernels.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from arhc.sim.missions import run_scenario, settings


def main(n_seeds: int = 5) -> None:
    run_scenario("nav-fixed", "Short", 0)  # warm-up: numba cache load, first cvxpy/scipy imports
    print(f"nav-fixed, seeds 0-{n_seeds - 1}: CPU seconds per run (there + back)")
    print(f"{'setting':8s} {'run median':>10s} {'run max':>8s} {'planner':>8s} {'Long/x':>7s}")
    rows = {}
    for setting in settings("nav-fixed"):
        cpu, planner = [], []
        for seed in range(n_seeds):
            t0 = time.process_time()
            result = run_scenario("nav-fixed", setting, seed).result
            cpu.append(time.process_time() - t0)
            planner.append(result["comp_s"])
        rows[setting] = (np.median(cpu), np.max(cpu), np.mean(planner))
    for setting, (median, worst, plan) in rows.items():
        ratio = rows["Long"][2] / plan
        print(f"{setting:8s} {median:10.2f} {worst:8.2f} {plan:8.2f} {ratio:7.2f}")
    print("target: Long run <= 2 s CPU")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
