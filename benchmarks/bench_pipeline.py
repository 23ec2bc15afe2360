"""CPU of a fixed sub-grid of simulate jobs, for the working tree and an earlier commit.

    .venv/bin/python benchmarks/bench_pipeline.py --base 92b1500                 # seed 0 of every scenario and setting
    .venv/bin/python benchmarks/bench_pipeline.py --base HEAD~2 --seeds 0 1 --scenarios nav-fixed --rounds 3

The base revision is checked out in a temporary git worktree (``scripts/same_results.py``'s
helpers); each tree runs every (scenario, setting, seed) of the sub-grid through
``arhc.sim.missions.run_scenario`` in one process, as a simulate job does, with one BLAS thread.
The trees alternate for ``--rounds`` rounds (base, new, base, new, ...) and each figure is the
minimum over the rounds (the least disturbed by other jobs on a shared machine).  Reported:
the CPU of the runs by scenario, the start-up of a job (``import arhc.sim.missions`` and the
planner warm-up) and the whole process CPU (start-up + runs), each with the ratio base / new.
The last line scales them to the simulate jobs of each tree's full configuration
(``config/config.yaml``): the runs' CPU times the seeds per setting over the sub-grid's, plus
one start-up per job (seeds per setting over that tree's batch size for the main grid).  It is
an estimate from measured parts, not a measured run; Snakemake's own benchmark files cannot
give one (its CPU sampling misses up to 30 s of a long job).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from same_results import SCENARIOS, base_worktree, tree_env

RUNNER = r"""
import json, resource, sys, time
t0 = time.process_time()
sys.path.insert(0, sys.argv[1])
import arhc.sim.missions
from arhc.sim.missions import run_scenario, settings
from arhc.sim.planner import warm_up
t1 = time.process_time()
warm_up()  # the tree's default backend
t2 = time.process_time()
runs = []
for scenario in json.loads(sys.argv[2]):
    for setting in settings(scenario):
        for seed in json.loads(sys.argv[3]):
            start = time.process_time()
            run_scenario(scenario, setting, seed)
            runs.append([scenario, setting, seed, time.process_time() - start])
usage = resource.getrusage(resource.RUSAGE_SELF)
print(json.dumps({"file": arhc.sim.missions.__file__, "import_s": t1 - t0, "warm_up_s": t2 - t1, "runs": runs,
                  "process_s": usage.ru_utime + usage.ru_stime}))
"""


def measure(tree: Path, scenarios: list[str], seeds: list[int]) -> dict:
    """One process over the sub-grid: CPU seconds of import, warm-up, each run and the whole process."""
    done = subprocess.run([sys.executable, "-c", RUNNER, str(tree), json.dumps(scenarios), json.dumps(seeds)],
                          check=True, env=tree_env(tree), cwd=tree, capture_output=True, text=True)
    record = json.loads(done.stdout.strip().splitlines()[-1])
    if not Path(record["file"]).resolve().is_relative_to(tree.resolve()):
        raise RuntimeError(f"{tree}: imported arhc from {record['file']}")
    return record


def summary(records: list[dict]) -> dict[str, float]:
    """Minimum over rounds of each run's CPU, summed by scenario; start-up and process CPU likewise."""
    best: dict[tuple, float] = {}
    for record in records:
        for scenario, setting, seed, cpu in record["runs"]:
            key = (scenario, setting, seed)
            best[key] = min(best.get(key, float("inf")), cpu)
    out: dict[str, float] = {}
    for (scenario, _, _), cpu in best.items():
        out[scenario] = out.get(scenario, 0.0) + cpu
    out["all runs"] = sum(best.values())
    out["start-up: import"] = min(r["import_s"] for r in records)
    out["start-up: warm-up"] = min(r["warm_up_s"] for r in records)
    out["process (start-up + runs)"] = min(r["process_s"] for r in records)
    return out


def full_grid_jobs(tree: Path) -> tuple[int, int]:
    """Seeds per setting and simulate jobs of the main grid in ``tree``'s full configuration."""
    config = yaml.safe_load((tree / "config" / "config.yaml").read_text())
    batch = config["batch_size"]
    batch = batch["grid"] if isinstance(batch, dict) else batch  # one size for every job before 268f9cb
    seeds = config["seeds"]["count"]
    jobs = sum(len(spec["settings"]) * spec.get("seeds", config["seeds"])["count"] // batch for spec in config["scenarios"].values())
    return seeds, jobs


def full_grid_estimate(summary_: dict[str, float], n_seeds: int, grid: tuple[int, int]) -> float:
    """Simulate CPU of the full main grid from the sub-grid (see the module docstring)."""
    seeds, jobs = grid
    return summary_["all runs"] * seeds / n_seeds + jobs * (summary_["start-up: import"] + summary_["start-up: warm-up"])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--base", required=True, help="git revision to compare the working tree with")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0])
    parser.add_argument("--scenarios", nargs="+", default=SCENARIOS)
    parser.add_argument("--rounds", type=int, default=2, help="alternating runs of each tree; the minimum counts")
    args = parser.parse_args()
    records: dict[str, list[dict]] = {"base": [], "new": []}
    with tempfile.TemporaryDirectory() as scratch, base_worktree(args.base, Path(scratch)) as base_tree:
        for _ in range(args.rounds):
            records["base"].append(measure(base_tree, args.scenarios, args.seeds))
            records["new"].append(measure(ROOT, args.scenarios, args.seeds))
        grids = {"base": full_grid_jobs(base_tree), "new": full_grid_jobs(ROOT)}
    base, new = summary(records["base"]), summary(records["new"])
    n_runs = len(records["new"][0]["runs"])
    print(f"{n_runs} runs (seeds {args.seeds}, {len(args.scenarios)} scenarios, every setting) per tree, "
          f"min CPU over {args.rounds} rounds; base = {args.base}, new = working tree")
    print(f"{'':28s} {'base s':>8s} {'new s':>8s} {'base/new':>8s}")
    for key in base:
        print(f"{key:28s} {base[key]:8.2f} {new[key]:8.2f} {base[key] / max(new[key], 1e-9):8.2f}")
        if key == "process (start-up + runs)":
            base_full = full_grid_estimate(base, len(args.seeds), grids["base"])
            new_full = full_grid_estimate(new, len(args.seeds), grids["new"])
            jobs = f"{grids['base'][1]} / {grids['new'][1]} jobs"
            print(f"{'full grid as jobs (estimate)':28s} {base_full:8.0f} {new_full:8.0f} {base_full / new_full:8.2f}  ({jobs})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
