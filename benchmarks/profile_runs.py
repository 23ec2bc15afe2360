"""cProfile of whole runs, with a breakdown of where the CPU goes (docs/performance.md#cost-structure).

    OPENBLAS_NUM_THREADS=1 python benchmarks/profile_runs.py                       # the two default runs
    python benchmarks/profile_runs.py --run exploration Adapt1 1 --run nav-fixed Long 0 --top 15

Runs each (scenario, setting, seed) once untimed (warm-up: imports, numba cache, first calls),
then all of them under one ``cProfile.Profile``, and prints the top functions by ``tottime``
and by ``cumtime`` and a breakdown by component, as fractions of the profiled time:

* planner: the compiled SQP of the default backend (one call per solve, the cost kernel
  inside); for the scipy backends the Python driver of SLSQP (ours, ``planner.slsqp._slsqp_core``, or
  scipy's wrapper for ``slsqp-scipy`` / ``slsqp-fd``), the SLSQP core (compiled), our memoised
  cost form (Python) and the numba cost kernels under it; the random search (candidates,
  batch kernel, distinct starts), the rest of ``plan`` and the problem construction;
* SLAM predict / update (vision epoch: camera, update, information-velocity estimate);
* the per-step loop (truth, IMU, clearance, flown costs);
* other (building the world and the loop).

numba dispatchers report their calls to an active profiler under the Python function's name
and line, so the compiled kernels appear as ``costs.py:...(_terms)`` etc.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import os
import pstats

from arhc import numerics  # before numpy: one thread, the same kernels as the runs

numerics.apply()

from arhc.sim import costs, simulation
from arhc.sim.missions import run_scenario

KERNELS = {
    costs: ("_rollout_with_jacobian", "_terms", "_batch_kernel", "_lattice_kernel", "_chain_rule", "_constraint_kernel", "constrained_form_kernel"),
    simulation: ("_fly_steps",),
}


def _matches(key: tuple[str, int, str], file_part: str, name: str) -> bool:
    return key[0].replace(os.sep, "/").endswith(file_part) and key[2] == name


def breakdown(stats: pstats.Stats) -> list[tuple[str, float]]:
    """Components and their CPU seconds (cumtimes of entry points, with subtractions)."""
    raw = stats.stats  # key -> (cc, nc, tt, ct, callers)

    def cum(file_part: str, name: str) -> float:
        return sum(v[3] for k, v in raw.items() if _matches(k, file_part, name))

    def tot(file_part: str, name: str) -> float:
        return sum(v[2] for k, v in raw.items() if _matches(k, file_part, name))

    def edge(callee: tuple[str, str], caller: tuple[str, str]) -> float:
        """cumtime of ``callee`` when called from ``caller``."""
        total = 0.0
        for k, v in raw.items():
            if _matches(k, *callee):
                total += sum(e[3] for ck, e in v[4].items() if _matches(ck, *caller))
        return total

    total = cum("arhc/sim/missions.py", "run_scenario")
    kernels = {name: cum(module.__name__.replace(".", "/") + ".py", name) for module, names in KERNELS.items() for name in names}
    plan = cum("arhc/sim/planner/planning.py", "plan")
    replan = cum("arhc/sim/simulation.py", "_replan")
    # the optimiser: our driver of SLSQP's compiled step (backend slsqp) or scipy's minimize (slsqp-scipy, -fd)
    driver = cum("arhc/sim/planner/slsqp.py", "_slsqp_core") + cum("scipy/optimize/_minimize.py", "minimize")
    core = sum(v[2] for k, v in raw.items() if k[0] == "~" and "slsqp" in k[2] and "minimize" not in k[2])
    callbacks = cum("arhc/sim/planner/slsqp.py", "at")  # the memoised cost form every driver calls
    # kernel time under the callbacks: through linearise / evaluate / safety_constraints called by at / constraints
    under = 0.0
    for via in ("linearise", "evaluate", "safety_constraints"):
        whole = cum("arhc/sim/costs.py", via)
        from_callbacks = edge(("arhc/sim/costs.py", via), ("arhc/sim/planner/slsqp.py", "at")) + edge(
            ("arhc/sim/costs.py", via), ("arhc/sim/planner/slsqp.py", "constraints")
        )
        if whole > 0:
            inner = sum(edge(("arhc/sim/costs.py", k), ("arhc/sim/costs.py", via)) for k in KERNELS[costs] if k in kernels)
            under += inner * from_callbacks / whole
    under += kernels.get("constrained_form_kernel", 0.0)  # the fused callback kernel (all under the callbacks)
    compiled = cum("arhc/sim/planner/compiled_sqp.py", "minimise_constrained_form")  # backend sqp: the whole solve, kernel included
    search_generation = cum("arhc/sim/planner/guesses.py", "candidate_sequences")
    search_batch = cum("arhc/sim/costs.py", "evaluate_batch") + cum("arhc/sim/costs.py", "evaluate_lattice")
    batch_kernels = kernels["_batch_kernel"] + kernels["_lattice_kernel"]
    search_starts = cum("arhc/sim/planner/guesses.py", "distinct_starts")
    planner_kernels = sum(v for k, v in kernels.items() if k != "_fly_steps")
    other_kernels = planner_kernels - under - batch_kernels
    steps = cum("arhc/sim/simulation.py", "_fly")  # the 20 Hz blocks: truth, IMU, SLAM predict, tally
    vision = cum("arhc/sim/simulation.py", "_vision")
    update = cum("arhc/sim/slam.py", "update")
    fly = cum("arhc/sim/simulation.py", "fly_leg")
    flown_info = edge(("arhc/sim/simulation.py", "information_cost"), ("arhc/sim/simulation.py", "fly_leg"))
    rows = [
        ("planner: compiled SQP (backend sqp), its cost kernel included", compiled),
        ("planner: SLSQP driver, Python (ours, or scipy's wrapper)", driver - callbacks - core),
        ("planner: SLSQP core (compiled)", core),
        ("planner: our callbacks, Python part", callbacks - under),
        ("planner: numba kernels under the callbacks", under),
        ("planner: numba kernels elsewhere in plan (final evaluate, scale)", other_kernels),
        ("planner: random search, candidate generation", search_generation),
        ("planner: random search, batch and lattice kernels", batch_kernels),
        ("planner: random search, distinct starts", search_starts),
        ("planner: rest of plan()",
         plan - compiled - driver - search_generation - search_batch - search_starts - other_kernels),
        ("planner: problem construction (_replan - plan)", replan - plan),
        ("20 Hz blocks: truth, IMU, SLAM predict, tally (kernel %.0f%%)" % (100 * kernels["_fly_steps"] / max(steps, 1e-12)),
         steps),
        ("SLAM update", update),
        ("vision epoch besides the update (camera, rate)", vision - update),
        ("flown information cost (2 Hz)", flown_info),
        ("leg loop between the blocks (events, goal checks)", fly - replan - steps - vision - flown_info),
        ("other (world, loop set-up, standoff)", total - fly),
    ]
    return [("total profiled", total)] + rows


def table(profiler: cProfile.Profile, key: str, top: int) -> str:
    buffer = io.StringIO()
    pstats.Stats(profiler, stream=buffer).strip_dirs().sort_stats(key).print_stats(top)
    lines = buffer.getvalue().splitlines()
    start = next(i for i, line in enumerate(lines) if line.strip().startswith("ncalls"))
    return "\n".join(lines[start : start + top + 1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", nargs=3, action="append", metavar=("SCENARIO", "SETTING", "SEED"))
    parser.add_argument("--top", type=int, default=15)
    parser.add_argument("--dump", help="write the raw profile here (pstats format)")
    args = parser.parse_args()
    runs = [(s, c, int(seed)) for s, c, seed in (args.run or [("exploration", "Adapt1", 1), ("nav-fixed", "Long", 0)])]
    for run in runs:
        run_scenario(*run)  # warm-up
    profiler = cProfile.Profile()
    profiler.enable()
    for run in runs:
        run_scenario(*run)
    profiler.disable()
    stats = pstats.Stats(profiler)
    if args.dump:
        stats.dump_stats(args.dump)
    print(f"runs: {runs}")
    print(f"\ntop {args.top} by tottime\n" + table(profiler, "tottime", args.top))
    print(f"\ntop {args.top} by cumtime\n" + table(profiler, "cumulative", args.top))
    rows = breakdown(stats)
    total = rows[0][1]
    print("\nbreakdown (share of profiled CPU)")
    for name, seconds in rows:
        print(f"  {name:66s} {seconds:7.3f} s {100 * seconds / total:5.1f} %")


if __name__ == "__main__":
    main()
