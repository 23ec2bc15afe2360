"""Proposal, measured (not used by arhc): drive SLSQP's compiled core without scipy's Python wrapper.

    OPENBLAS_NUM_THREADS=1 python benchmarks/proposal_direct_slsqp.py [--rounds 3]

``solve_direct`` is ``planner._solve_slsqp`` with ``scipy.optimize.minimize(method="SLSQP")``
replaced by the loop of scipy 1.17's ``_minimize_slsqp`` around ``scipy.optimize._slsqplib.slsqp``
(a private function whose signature changed in scipy 1.16): the same clipped start, state,
workspace sizes and arrays, and ScalarFunction's value-keyed memo of f and g.  The script
(1) hashes every point the optimiser visits, every callback value and every plan over a few
runs with both drivers and says whether they are identical, and (2) times the same runs with
both, interleaved, in one process.  Adopting it means depending on scipy's internals (pin
scipy, keep this test).
"""
import argparse
import hashlib
import time

import numpy as np
from scipy.optimize._slsqplib import slsqp

from arhc import planner
from arhc.costs import constrained_form
from arhc.planner import BARRIER_MARGIN, _curvature_scale, _without_safety

EXIT = {-1: "Gradient evaluation required (g & a)", 0: "Optimization terminated successfully",
        1: "Function evaluation required (f & c)", 2: "More equality constraints than independent variables",
        3: "More than 3*n iterations in LSQ subproblem", 4: "Inequality constraints incompatible",
        5: "Singular matrix E in LSQ subproblem", 6: "Singular matrix C in LSQ subproblem",
        7: "Rank-deficient equality constraint subproblem HFTI", 8: "Positive directional derivative for linesearch",
        9: "Iteration limit reached"}


def solve_direct(model, initial, max_iterations, tolerance):
    stage, obstacle = model.reachable_pairs()
    scale = _curvature_scale(model, initial)
    form = constrained_form(_without_safety(model), model, stage, obstacle, scale, BARRIER_MARGIN)
    last = [None, None]

    def at(u):  # our byte-keyed memo (what the constraint callbacks see)
        key = u.tobytes()
        if key != last[0]:
            last[0], last[1] = key, form(u)
        return last[1]

    sf = [None, None, None]  # ScalarFunction's value-keyed memo of f and g: x, f, g

    def fun(x):
        if sf[0] is None or not np.array_equal(x, sf[0]):
            sf[0], sf[1], sf[2] = x.astype(np.float64), None, None
        if sf[1] is None:
            sf[1] = at(sf[0].copy())[0]
        return sf[1]

    def grad(x):
        if sf[0] is None or not np.array_equal(x, sf[0]):
            sf[0], sf[1], sf[2] = x.astype(np.float64), None, None
        if sf[2] is None:
            sf[2] = np.atleast_1d(at(sf[0].copy())[1])
        return sf[2]

    try:
        omega = float(model.omega_max)
        n = len(initial)
        lo, hi = np.full(n, -omega), np.full(n, omega)
        x = np.clip(np.asarray(initial, dtype=np.float64).reshape(-1), lo, hi)
        m = len(stage) and len(np.atleast_1d(at(x)[2]))
        acc = tolerance
        state = {"acc": acc, "alpha": 0.0, "f0": 0.0, "gs": 0.0, "h1": 0.0, "h2": 0.0, "h3": 0.0, "h4": 0.0,
                 "t": 0.0, "t0": 0.0, "tol": 10.0 * acc, "exact": 0, "inconsistent": 0, "reset": 0, "iter": 0,
                 "itermax": int(100 if max_iterations is None else max_iterations), "line": 0, "m": m, "meq": 0,
                 "mode": 0, "n": n}
        indices = np.zeros([max(m + 2 * n + 2, 1)], dtype=np.int32)
        size = n * (n + 1) // 2 + 3 * m * n - (m + 5 * n + 7) * 0 + 9 * m + 8 * n * n + 35 * n + 0 + 28
        if m == 0:
            size += 2 * n * (n + 1)
        buffer = np.zeros(max(size, 1), dtype=np.float64)
        fun(x); grad(x)  # ScalarFunction's construction
        fx = fun(x)
        g = grad(x)
        mult = np.zeros([max(1, m + 2 * n + 2)], dtype=np.float64)
        C = np.zeros([max(1, m), n], dtype=np.float64, order="F")
        d = np.zeros([max(1, m)], dtype=np.float64)
        if m:
            C[0:m, :] = np.atleast_2d(at(x)[3])
            d[0:m] = np.atleast_1d(at(x)[2]).ravel()
        while True:
            slsqp(state, fx, g, C, d, x, mult, lo, hi, buffer, indices)
            if state["mode"] == 1:
                fx = fun(x)
                if m:
                    d[0:m] = np.atleast_1d(at(x)[2]).ravel()
            if state["mode"] == -1:
                g = grad(x)
                if m:
                    C[0:m, :] = np.atleast_2d(at(x)[3])
            if abs(state["mode"]) != 1:
                break
    except (ValueError, ArithmeticError) as error:
        return initial, False, 0, f"SLSQP raised {error!r}"
    return np.asarray(x, dtype=float), state["mode"] == 0, int(state["iter"]), EXIT[state["mode"]]


RUNS = [("exploration", "Adapt1", 1), ("nav-fixed", "Long", 0), ("nav-info", "Adapt2", 2), ("exploration", "Short", 2)]


def fingerprint(solver) -> tuple[int, str]:
    """Hash of every visited point, callback value and plan over RUNS with ``solver``."""
    import arhc.simulation as sim
    from arhc import costs
    from arhc.missions import run_scenario

    digest, count = hashlib.sha256(), [0]

    def form(*args):
        evaluate = costs.constrained_form(*args)

        def at(u):
            r = evaluate(u)
            digest.update(u.tobytes() + np.float64(r[0]).tobytes() + r[1].tobytes() + r[2].tobytes() + r[3].tobytes())
            count[0] += 1
            return r

        return at

    def plan(*args, **kwargs):
        r = original_plan(*args, **kwargs)
        digest.update(r.turn_rates.tobytes() + r.message.encode() + bytes([r.fallback]) + r.n_iterations.to_bytes(4, "little"))
        return r

    original_plan, original_form, original_solver = sim.plan, planner.constrained_form, planner._solve_slsqp
    sim.plan, planner.constrained_form, planner._solve_slsqp = plan, form, solver
    globals()["constrained_form"] = form
    try:
        for run in RUNS:
            run_scenario(*run)
    finally:
        sim.plan, planner.constrained_form, planner._solve_slsqp = original_plan, original_form, original_solver
        globals()["constrained_form"] = original_form
    return count[0], digest.hexdigest()


def main() -> None:
    from arhc.missions import run_scenario

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    solvers = {"scipy.optimize.minimize": planner._solve_slsqp, "direct core": solve_direct}
    planner.warm_up("slsqp")  # once per process: outside the fingerprints
    prints = {name: fingerprint(solver) for name, solver in solvers.items()}
    for name, (count, digest) in prints.items():
        print(f"{name:24s} {count} callback evaluations, hash {digest[:16]}")
    print("identical:", len(set(prints.values())) == 1)
    totals = {name: [0.0, 0.0] for name in solvers}
    for _ in range(args.rounds):
        for name, solver in solvers.items():
            planner._solve_slsqp = solver
            for run in RUNS:
                start = time.process_time()
                result = run_scenario(*run).result
                totals[name][0] += time.process_time() - start
                totals[name][1] += result["comp_s"]
    planner._solve_slsqp = solvers["scipy.optimize.minimize"]
    for name, (runs, planner_s) in totals.items():
        print(f"{name:24s} runs {runs:6.2f} s CPU, planner {planner_s:6.2f} s")
    (a, b), (c, d) = totals.values()
    print(f"ratio scipy / direct: runs {a / c:.2f}, planner {b / d:.2f}")


if __name__ == "__main__":
    main()
