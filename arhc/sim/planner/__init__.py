"""Trajectory optimiser of the ARHC planner: random-search initial guess, then SQP (paper Sec. V).

The paper minimises eq. 6 with Matlab's ``fmincon`` (SQP) from an initial condition found by
random search.  :func:`plan` does the same with one of six backends behind one interface; all
minimise the same ``J`` (:mod:`arhc.sim.costs`) and report it at the returned plan.

``W_safe = 1e10`` as a hinge penalty breaks gradient solvers
(docs/readings.md#safety-barrier-eqs-10-11-38-39), so for the SQP backends the barrier region is
posed as inequality constraints ``d^T A d >= r_barrier^2`` at every stage that can reach an
obstacle (the exact-penalty equivalent: a feasible plan has ``J_safe = 0``) with analytic
Jacobians, and the objective handed to the optimiser is ``J_u + J_nav + J_info``.

* ``"sqp"`` (default) -- SLSQP's method compiled with the cost kernel (:mod:`arhc.sim.sqp`), the
  counterpart of ``fmincon``: one compiled call per solve.  Not SLSQP's iterates to the bit (its
  subproblem is solved by another method), but its optimum: the same iterations and evaluations
  to a few percent on the planner's problems (tests/test_sqp.py, docs/readings.md#planner-initial-guess-and-solver).
* ``"sqp-fd"`` -- the same with gradients and Jacobians by forward differences (what fmincon does
  by default, ``N`` more evaluations per accepted point): the counterpart of the paper's compute
  effort, whose cost grows with the number of stages.
* ``"slsqp"`` -- scipy's SLSQP driven by its compiled step without scipy's generic wrapper
  (:mod:`.slsqp`): the iterates of ``"slsqp-scipy"``, bit for bit, in about 0.8x its time.
* ``"slsqp-scipy"`` -- the same through ``scipy.optimize.minimize(method="SLSQP")``: the reference.
* ``"slsqp-fd"`` -- scipy's SLSQP with forward differences (objective and constraints differenced
  separately, so ``2 N`` evaluations per point).
* ``"scp"`` -- sequential convex programming with cvxpy + Clarabel: around the iterate, a
  convex quadratic model of ``J_u + J_nav`` (the exact Hessian, with the barrier multipliers'
  curvature of the Lagrangian, negative eigenvalues clipped), ``J_info`` linearised, the
  barrier as linearised constraints with a heavily penalised nonnegative slack (l1), box
  bounds and a trust region accepted or rejected on the true ``J``, with a second-order
  correction back onto the curved barriers.  The convex problem is built once per
  ``(n_stages, constraint rows)`` with cvxpy Parameters (DPP) and cached.  The model uses
  the exact Hessian rather than Gauss-Newton because, with the goal ~1e2 m away, the
  curvature of eq. 2's heading rotation times ``p - g`` dominates ``J_nav``'s Hessian, and a
  step along a curved active barrier needs the constraint curvature.

Initial guesses: a random search over a lattice of block-constant manoeuvres, "swerve then
pursue" sequences, the warm start and random sequences; the optimiser runs from the best
``n_starts`` candidates whose paths differ (default 2 cold, 1 warm) and the best result wins.

A plan that leaves the optimiser worse than its initial guess, or an optimiser that fails or
does not converge within its budget, is flagged ``fallback``; the plan returned is then the
better (by ``J``) of the initial guess and the optimiser's last iterate.
"""


from .constrained import BARRIER_MARGIN, SLSQP_FTOL, SLSQP_MAX_ITERATIONS, Solve
from .guesses import candidate_sequences, distinct_starts, lattice_layout, swerve_then_pursue, turn_rate_lattice
from .planning import BACKENDS, SLSQP_DRIVERS, PlanResult, plan, warm_up
from .scp import SCP_SLACK_PENALTY, SCP_TOLERANCE

__all__ = [
    "BACKENDS", "BARRIER_MARGIN", "SCP_SLACK_PENALTY", "SCP_TOLERANCE", "SLSQP_DRIVERS", "SLSQP_FTOL",
    "SLSQP_MAX_ITERATIONS", "PlanResult", "Solve", "candidate_sequences", "distinct_starts", "lattice_layout",
    "plan", "swerve_then_pursue", "turn_rate_lattice", "warm_up",
]  # fmt: skip
