"""Re-plan time and quality of the planner backends (docs/performance.md#performance-targets targets).

Seeded planning instances: the vehicle at the origin with a random heading, a goal 150-300 m
away within +-60 deg of it, and 50 trees (fixed radius r_safe = 4 m, 8 m apart, none within
8 m of the vehicle) scattered over a 120 m square around it, as a forest seen from inside.
Each instance is planned cold (no warm start) and then warm: the vehicle advances along the
cold plan by the control horizon (20 % of the stages, at least one), its pose estimate is
jittered, and the shifted plan is the warm start (receding horizon).

Quality is ``J / J_ref - 1`` against a tightly converged reference: the best of SLSQP with
``ftol = 1e-12`` from 16 random searches of 2048 candidates each, polished restarts from the
backends' own answers, and those answers.  ``touch`` is the share of plans passing within
0.1 m of a barrier (instances where the obstacles shape the plan).  Times are ``time.process_time`` per re-plan after
one untimed pass (numba kernels and cvxpy subproblems compiled).

Usage: ``OPENBLAS_NUM_THREADS=1 python benchmarks/bench_planner.py [--instances 40]``
"""

from __future__ import annotations

import argparse
import time

from arhc import numerics  # before numpy: one thread, the same kernels as the runs

numerics.apply()

import numpy as np  # noqa: E402

from arhc.sim.costs import PlanningProblem  # noqa: E402
from arhc.sim.planner import BACKENDS, PlanResult, plan  # noqa: E402
from arhc.sim.world import make_forest  # noqa: E402

TARGET_COLD_MS, TARGET_WARM_MS, TARGET_GAP = 10.0, 5.0, 0.01


def instances(n_instances: int, n_stages: int, seed: int) -> list[PlanningProblem]:
    """Seeded forest-from-inside planning problems."""
    problems = []
    for rng in (np.random.default_rng(child) for child in np.random.SeedSequence(seed).spawn(n_instances)):
        heading = rng.uniform(-np.pi, np.pi)
        goal_bearing = heading + rng.uniform(-np.pi / 3, np.pi / 3)
        goal = rng.uniform(150.0, 300.0) * np.array([np.cos(goal_bearing), np.sin(goal_bearing)])
        forest = make_forest(
            rng, n_trees=50, x_range=(-60.0, 60.0), y_range=(-60.0, 60.0), keep_clear=[(0.0, 0.0)], clear_radius=8.0
        )
        problems.append(
            PlanningProblem(pose=np.array([0.0, 0.0, heading]), goal=goal, n_stages=n_stages, obstacles=forest.positions)
        )
    return problems


def advanced(problem: PlanningProblem, cold: PlanResult, rng: np.random.Generator) -> tuple[PlanningProblem, np.ndarray]:
    """The next re-plan of a receding horizon: executed stages dropped, pose estimate jittered."""
    executed = max(1, round(0.2 * problem.n_stages))
    pose = cold.poses[executed] + rng.normal(0.0, [0.2, 0.2, 0.01])
    return PlanningProblem(
        pose=pose, goal=problem.goal, n_stages=problem.n_stages, obstacles=problem.obstacles
    ), cold.turn_rates[executed:]


def reference_cost(problem: PlanningProblem, answers: list[PlanResult]) -> float:
    """Best ``J`` of tight SLSQP from many random searches and from the backends' answers."""
    costs = [a.cost for a in answers]
    for restart in range(16):
        costs.append(plan(problem, "slsqp", rng=np.random.default_rng(restart), n_candidates=2048, tolerance=1e-12).cost)
    for answer in answers:
        costs.append(plan(problem, "slsqp", warm_start=answer.turn_rates, n_candidates=0, tolerance=1e-12).cost)
    return min(costs)


def run(problems: list[PlanningProblem], seed: int) -> dict[tuple[str, str], dict[str, list[float]]]:
    """Per (backend, mode): CPU ms, relative gap to the reference, fallback flags."""
    records: dict[tuple[str, str], dict[str, list[float]]] = {}
    jitter = np.random.SeedSequence(seed + 1)
    for index, problem in enumerate(problems):
        planner_rng = lambda: np.random.default_rng([seed, index])  # noqa: E731  same stream per backend
        cold = {b: plan(problem, b, rng=planner_rng()) for b in BACKENDS}
        # One warm problem per instance, advanced along the SLSQP plan, shared by both backends.
        warm_problem, _ = advanced(problem, cold["slsqp"], np.random.default_rng(jitter.spawn(1)[0]))
        warm = {}
        for b in BACKENDS:
            shift = max(1, round(0.2 * problem.n_stages))
            warm[b] = plan(warm_problem, b, warm_start=cold[b].turn_rates[shift:], rng=planner_rng())
        for mode, prob, results in (("cold", problem, cold), ("warm", warm_problem, warm)):
            ref = reference_cost(prob, list(results.values()))
            for b, r in results.items():
                rec = records.setdefault((b, mode), {"ms": [], "gap": [], "fallback": [], "touching": []})
                rec["ms"].append(1e3 * r.cpu_s)
                rec["gap"].append(r.cost / ref - 1.0)
                rec["fallback"].append(float(r.fallback))
                clearance = np.linalg.norm(r.poses[1:, None, :2] - prob.obstacles[None], axis=-1).min()
                rec["touching"].append(float(clearance < prob.r_barrier + 0.1))
    return records


def table(title: str, records: dict[tuple[str, str], dict[str, list[float]]]) -> str:
    head = f"{'backend':11} {'mode':5} {'n':>3} {'median ms':>9} {'p90 ms':>7} {'target':>6} {'gap med':>8} {'gap p90':>8} {'gap max':>8} {'<=1%':>5} {'fallbk':>6} {'touch':>5}"
    lines = [title, head, "-" * len(head)]
    for (backend, mode), rec in records.items():
        ms, gap = np.array(rec["ms"]), np.array(rec["gap"])
        target = TARGET_COLD_MS if mode == "cold" else TARGET_WARM_MS
        lines.append(
            f"{backend:11} {mode:5} {len(ms):3d} {np.median(ms):9.2f} {np.percentile(ms, 90):7.2f} {target:6.1f} "
            f"{np.median(gap):8.2e} {np.percentile(gap, 90):8.2e} {gap.max():8.2e} "
            f"{np.mean(gap <= TARGET_GAP):5.0%} {int(sum(rec['fallback'])):6d} {np.mean(rec['touching']):5.0%}"
        )
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--instances", type=int, default=40, help="10-stage instances (half as many 3-stage)")
    parser.add_argument("--seed", type=int, default=2024)
    args = parser.parse_args()
    suites = {10: instances(args.instances, 10, args.seed), 3: instances(max(args.instances // 2, 1), 3, args.seed + 7)}
    start = time.process_time()
    for problems in suites.values():  # untimed pass: compile the numba kernels and cvxpy subproblems
        for b in BACKENDS:
            for problem in problems:
                plan(problem, b)
    print(f"warm-up (compilation) pass: {time.process_time() - start:.1f} s CPU")
    for n_stages, problems in suites.items():
        print()
        print(table(f"{n_stages} stages, 50 trees (r_safe 4 m), targets: cold <= 10 ms, warm <= 5 ms, gap <= 1 %",
                    run(problems, args.seed + n_stages)))


if __name__ == "__main__":
    main()
