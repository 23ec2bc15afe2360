"""Backends ``"sqp"`` and ``"sqp-fd"``: SLSQP's method compiled with the cost kernel (:mod:`arhc.sim.sqp`).

The counterpart of ``fmincon``: one compiled call per solve, on the problem of
:func:`.constrained.barrier_constrained_form`; ``"sqp-fd"`` takes gradients and Jacobians by
forward differences (fmincon's default).
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from .. import sqp
from ..costs import CostModel, constrained_form_kernel
from .constrained import SLSQP_MAX_ITERATIONS, Solve, barrier_constrained_form


def solve(
    model: CostModel, initial: NDArray[np.float64], max_iterations: int | None, tolerance: float, differences: bool
) -> Solve:
    """The compiled SQP of :mod:`arhc.sim.sqp` from ``initial`` on the problem of :func:`.constrained.barrier_constrained_form`."""
    form, _ = barrier_constrained_form(model, initial)
    bound = np.full(len(initial), float(model.omega_max))
    max_iterations = SLSQP_MAX_ITERATIONS if max_iterations is None else max_iterations
    x, status, iterations, evaluations = minimise_constrained_form(
        form.args, np.asarray(initial, dtype=np.float64), -bound, bound, max_iterations, tolerance, differences
    )
    return Solve(x, status == sqp.CONVERGED, iterations, evaluations, sqp.MESSAGES.get(status, f"exit {status}"))


@numba.njit(cache=True)
def minimise_constrained_form(arguments, initial, lo, hi, max_iterations, tolerance, differences):
    """``sqp.minimise`` of ``costs.constrained_form``'s kernel.  The kernel is named here rather
    than passed in from Python: a numba function as an argument of a compiled call is compiled
    anew in every process (20-30 s here), named inside one it is part of this function's cache."""
    return sqp.minimise(constrained_form_kernel, arguments, initial, lo, hi, max_iterations, tolerance, differences)
