"""The search for the closest reading (docs/readings.md#the-closest-reading): `snakemake closest_reading`."""

import sys
import time
from concurrent.futures import ProcessPoolExecutor

import pandas as pd
import yaml

from arhc.report import aggregate, closest
from arhc.report import paper_readings as readings
from arhc.sim.missions import SCENARIOS, resolve_params, run_scenario

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

config = snakemake.config
section = config["closest"]
found = readings.readings_of(config["readings"])
dims = closest.dimensions(section["quantities"], found)
scenarios = section["scenarios"]
seeds = range(section["search_seeds"]["first"], section["search_seeds"]["first"] + section["search_seeds"]["count"])
paper = yaml.safe_load(open(snakemake.input.paper))
boot = aggregate.Bootstrap(resamples=200, confidence=0.95, seed=config["bootstrap"]["seed"])  # values only: few resamples


def per_scenario(combination):
    """Each scenario's overrides: its own, then the combination's where it declares the parameter."""
    out = {}
    for scenario in scenarios:
        mine = closest.overrides(dims, combination, SCENARIOS[scenario].params)
        out[scenario] = {**config["scenarios"][scenario]["params"], **mine}
        resolve_params(scenario, out[scenario])  # a bad combination fails here, before any run
    return out


def one_run(task):
    scenario, setting, seed, params = task
    return run_scenario(scenario, setting, seed, params).result


with ProcessPoolExecutor(max_workers=snakemake.threads) as pool:

    def evaluate(combination):
        params = per_scenario(combination)
        tasks = [(s, setting, seed, params[s]) for s in scenarios for setting in config["scenarios"][s]["settings"] for seed in seeds]
        cpu0, wall0 = time.process_time(), time.perf_counter()
        results = list(pool.map(one_run, tasks))
        score, fields = closest.score_results(results, paper, boot)
        cpu = sum(r["comp_s"] for r in results)
        print(f"{combination}: score {score:.4f} ({len(tasks)} runs, {time.perf_counter() - wall0:.0f} s)", flush=True)
        return score, {**fields, "runs": len(tasks), "planner_cpu_s": cpu, "wall_s": time.perf_counter() - wall0}

    best, log = closest.Search(dims, evaluate, max_sweeps=section["max_sweeps"]).run()

frame = pd.DataFrame(log)
aggregate.write_frame(frame, snakemake.output.log)
default_score = float(frame.iloc[0]["score"])
best_row = frame[frame["best"]].iloc[0]
chosen = ", ".join(f"{q} = {v}" for q, v in best.items())
span = f"seeds {seeds[0]}-{seeds[-1]}"
why = (f"The combination of readings that agrees best with the paper's Tables 2, 4 and 6 by the agreement score "
       f"(docs/readings.md#the-closest-reading): {chosen}; found by coordinate descent from the default "
       f"({len(frame)} combinations scored on {span}: score {best_row['score']:.3f} against the default's "
       f"{default_score:.3f}; report/data/closest_reading.csv).  A finding about what the paper probably did, "
       f"not a default; coordinate descent may stop in a local minimum.")
quantity = {
    "default": "the default of every quantity",
    "why": why,
    "scenarios": scenarios,
    "seeds": dict(section["seeds"]),
    "alternatives": {closest.CLOSEST: {readings.PER_SCENARIO: {
        s: closest.overrides(dims, best, SCENARIOS[s].params) for s in scenarios}}},
}
header = ("# Written by `snakemake closest_reading` (workflow/scripts/closest_reading.py); do not edit.\n"
          "# The best combination of the search, run by the default pipeline as the reading `closest`\n"
          "# (the Snakefile merges this file into the config; docs/readings.md#the-closest-reading).\n")
unchanged = all(v == closest.DEFAULT for v in best.values())
body = {} if unchanged else {"readings": {"quantities": {"closest-reading": quantity}}}
with open(snakemake.output.config, "w") as out:
    out.write(header + ("# The default itself scored best: no closest reading to run.\n" if unchanged else ""))
    if body:
        yaml.safe_dump(body, out, sort_keys=False, width=100)
print(f"best: {chosen}; score {best_row['score']:.4f} (default {default_score:.4f})")
