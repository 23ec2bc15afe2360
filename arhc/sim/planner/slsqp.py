"""Backends ``"slsqp"``, ``"slsqp-scipy"`` and ``"slsqp-fd"``: scipy's SLSQP (Kraft 1988).

``"slsqp"`` drives scipy's compiled step without scipy's generic wrapper (:func:`_slsqp_core`):
the iterates of ``"slsqp-scipy"`` (``scipy.optimize.minimize(method="SLSQP")``, the reference),
bit for bit, in about 0.8x its time; ``"slsqp-fd"`` is scipy's SLSQP with forward differences.
"""

from __future__ import annotations

import functools
import importlib.machinery
import importlib.util
from typing import Callable

import numpy as np
from numpy.typing import NDArray

from ..costs import CostModel
from .constrained import SLSQP_MAX_ITERATIONS, Solve, barrier_constrained_form


def solve(
    model: CostModel, initial: NDArray[np.float64], max_iterations: int | None, tolerance: float, driver: str = "core"
) -> Solve:
    """SLSQP from ``initial``, driven by ``driver``:

    * ``"core"``: :func:`_slsqp_core`, the compiled SLSQP step of scipy without its Python
      wrapper (the same iterates, bit for bit: tests/test_planner.py);
    * ``"scipy"``: ``scipy.optimize.minimize(method="SLSQP")`` with the exact gradients (the
      reference);
    * ``"scipy-fd"``: the same with forward-difference gradients and Jacobians (fmincon's default).
    """
    form, constrained = barrier_constrained_form(model, initial)
    last: list = [None, None, 0]  # point, its values, evaluations so far

    def at(u: NDArray[np.float64]) -> tuple:
        # SLSQP asks for f, grad, g and jac at the same point separately: compute them once.
        key = u.tobytes()
        if key != last[0]:
            last[0], last[1] = key, form(u)
            last[2] += 1
        return last[1]

    max_iterations = SLSQP_MAX_ITERATIONS if max_iterations is None else max_iterations
    try:
        if driver == "core":
            x, mode, iterations = _slsqp_core(at, initial, model.omega_max, constrained, max_iterations, tolerance)
            return Solve(x, mode == 0, iterations, last[2], SLSQP_EXIT_MODES.get(mode, f"exit mode {mode}"))
        import scipy.optimize  # here: the default driver needs only the compiled step (~0.7 s of imports per job)

        analytic = driver == "scipy"
        barrier = {"type": "ineq", "fun": lambda u: at(u)[2], **({"jac": lambda u: at(u)[3]} if analytic else {})}
        result = scipy.optimize.minimize(
            lambda u: at(u)[0],
            initial,
            jac=(lambda u: at(u)[1]) if analytic else None,
            method="SLSQP",
            bounds=scipy.optimize.Bounds(-model.omega_max, model.omega_max),
            constraints=[barrier] if constrained else [],
            options={"maxiter": max_iterations, "ftol": tolerance},
        )
    except (ValueError, ArithmeticError) as error:
        return Solve(initial, False, 0, last[2], f"SLSQP raised {error!r}")
    return Solve(np.asarray(result.x, dtype=float), bool(result.success), int(result.nit), last[2], str(result.message))


#: SLSQP's exit modes (as scipy words them).
SLSQP_EXIT_MODES = {
    0: "Optimization terminated successfully",
    2: "More equality constraints than independent variables",
    3: "More than 3*n iterations in LSQ subproblem",
    4: "Inequality constraints incompatible",
    5: "Singular matrix E in LSQ subproblem",
    6: "Singular matrix C in LSQ subproblem",
    7: "Rank-deficient equality constraint subproblem HFTI",
    8: "Positive directional derivative for linesearch",
    9: "Iteration limit reached",
}


def _slsqp_core(
    at: Callable[[NDArray[np.float64]], tuple],
    initial: NDArray[np.float64],
    omega_max: float,
    constrained: bool,
    max_iterations: int,
    tolerance: float,
) -> tuple[NDArray[np.float64], int, int]:
    """SLSQP (Kraft 1988) by its compiled step ``scipy.optimize._slsqplib.slsqp``, without
    scipy's generic wrapper, which costs ~8x the arithmetic per evaluation here.

    ``at(u)`` returns ``(f, grad f, g, jac g)`` at ``u`` (inequalities ``g >= 0``), memoised
    on ``u`` (SLSQP asks for the values and the derivatives at a point in separate steps).  The
    loop, its state and workspace sizes are those of scipy 1.17's ``_minimize_slsqp`` with box
    bounds ``|u| <= omega_max`` and no equality constraint, and its steps are given the same
    values at the same points, so the iterates are scipy's bit for bit (tests/test_planner.py;
    scipy is pinned for this private interface).  Returns the last iterate, the exit mode
    (0 converged) and the iterations.
    """
    slsqp = _compiled_slsqp_step()
    n = len(initial)
    lo, hi = np.full(n, -float(omega_max)), np.full(n, float(omega_max))
    x = np.clip(np.asarray(initial, dtype=np.float64).reshape(-1), lo, hi)
    f, gradient, g, jac = at(x.copy())  # a copy: slsqp updates x in place
    m = len(np.atleast_1d(g)) if constrained else 0
    state = {"acc": tolerance, "alpha": 0.0, "f0": 0.0, "gs": 0.0, "h1": 0.0, "h2": 0.0, "h3": 0.0, "h4": 0.0,
             "t": 0.0, "t0": 0.0, "tol": 10.0 * tolerance, "exact": 0, "inconsistent": 0, "reset": 0, "iter": 0,
             "itermax": int(max_iterations), "line": 0, "m": m, "meq": 0, "mode": 0, "n": n}  # fmt: skip
    indices = np.zeros(max(m + 2 * n + 2, 1), dtype=np.int32)
    size = n * (n + 1) // 2 + 3 * m * n + 9 * m + 8 * n * n + 35 * n + 28 + (0 if m else 2 * n * (n + 1))
    buffer = np.zeros(max(size, 1), dtype=np.float64)
    gradient = np.atleast_1d(gradient)
    multipliers = np.zeros(max(1, m + 2 * n + 2), dtype=np.float64)
    jacobian = np.zeros((max(1, m), n), dtype=np.float64, order="F")
    constraints = np.zeros(max(1, m), dtype=np.float64)
    if m:
        jacobian[:m] = jac
        constraints[:m] = g
    while True:
        slsqp(state, f, gradient, jacobian, constraints, x, multipliers, lo, hi, buffer, indices)
        mode = state["mode"]
        if mode == 1:  # f and g at the new x
            f, _, g, _ = at(x.copy())
            if m:
                constraints[:m] = g
        elif mode == -1:  # their derivatives
            _, gradient, _, jac = at(x.copy())
            gradient = np.atleast_1d(gradient)
            if m:
                jacobian[:m] = jac
        else:
            break
    return np.asarray(x, dtype=float), int(state["mode"]), int(state["iter"])


@functools.cache
def _compiled_slsqp_step() -> Callable[..., None]:
    """``scipy.optimize._slsqplib.slsqp``, loaded from its file: importing it by name would run
    ``scipy.optimize``'s ``__init__``, which imports all of scipy.optimize and scipy.linalg (0.7 s
    of a job's 1.5 s start-up on a 2026 EPYC core) for one compiled function that needs only numpy."""
    name = "scipy.optimize._slsqplib"
    folder = f"{importlib.util.find_spec('scipy').submodule_search_locations[0]}/optimize"
    extensions = (importlib.machinery.ExtensionFileLoader, importlib.machinery.EXTENSION_SUFFIXES)
    spec = importlib.machinery.FileFinder(folder, extensions).find_spec(name)
    if spec is None:
        raise ImportError(f"{name} not found in {folder} (scipy is pinned: requirements.lock)")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.slsqp
