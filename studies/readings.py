"""Two readings of the paper compared over seeds (the numbers quoted in config assumptions).

    python studies/readings.py intercept [--seeds 20]   # terminal set around the target or not
    python studies/readings.py standoff  [--seeds 20]   # eq. 35 rate by magnitude or signed

Each line is one variant: statistics over seeds ``0 .. seeds-1`` of the regular scenario runs
(``arhc.sim.missions.run_scenario`` with a parameter override), nothing else is changed.
"""

from __future__ import annotations

import argparse

import numpy as np

from arhc.sim.missions import INTERCEPT_CASES, run_scenario


def intercept(seeds: int) -> None:
    for label, radius in (("terminal set 4 m (default)", 4.0), ("no terminal set", 0.0)):
        for case in INTERCEPT_CASES:
            runs = [run_scenario("intercept", case, s, {"goal_radius_m": radius}).result for s in range(seeds)]
            cap = np.array([r["cap_m"] for r in runs])
            trace = np.array([r["trace_P_final_m2"] for r in runs])
            print(f"intercept {label:27s} {case}: CAP mean {cap.mean():5.2f} median {np.median(cap):5.2f} "
                  f"max {cap.max():5.2f} m, trace(P_final) mean {trace.mean():5.1f} m^2")


def standoff(seeds: int, fraction: float = 0.25) -> None:
    for reading in ("magnitude", "signed"):
        gaps, in_view = [], []
        for s in range(seeds):
            run = run_scenario("standoff", "Adapt", s, {"uncertainty_rate": reading}, record=True)
            t, h = run.trace["snap_t"], run.trace["horizon_s"]
            span = t.max() - t.min()
            gaps.append(h[t >= t.max() - fraction * span].mean() - h[t <= t.min() + fraction * span].mean())
            in_view.append(run.result["in_view_fraction"])
        gaps = np.array(gaps)
        print(f"standoff uncertainty_rate={reading:9s}: horizon last minus first {fraction:.0%} mean {gaps.mean():+.2f} s "
              f"(min {gaps.min():+.2f}, max {gaps.max():+.2f}, positive in {np.sum(gaps > 0)}/{seeds}); "
              f"in view {np.mean(in_view):.2f}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", choices=["intercept", "standoff"])
    parser.add_argument("--seeds", type=int, default=20)
    args = parser.parse_args()
    {"intercept": intercept, "standoff": standoff}[args.study](args.seeds)
