"""Physical lower bound of a leg's final trajectory cost (Tables 2 and 4), from the geometry alone.

The final trajectory cost of a leg is ``sum_k W_u0 u2_k^2 + W_nav0 |p_k - g|^2`` over the 20 Hz
steps (docs/readings.md#final-trajectory-cost-and-compute-effort).  At speed ``V`` the distance
to the goal after ``k`` steps is at least ``D - V dt k`` whatever the path, the control term is
``>= 0``, and the leg cannot end while the true distance exceeds the goal radius plus the
estimation error allowed for the (estimate-based) end test.  Summing the navigation term of
that fastest approach bounds the cost from below: a mean below it is a defect, not a result.
"""

from __future__ import annotations

import numpy as np

#: Estimate error allowed at the end test [m]: the leg ends when the *estimated* position is
#: inside the goal region, so the true one may still be this much outside it (the start pose is
#: known to 0.1 m and the SLAM drifts by well under a metre over a 30 s leg).
END_TEST_SLACK_M = 2.0


def straight_line_cost(distance_m: float, goal_radius_m: float, speed_mps: float, dt_s: float, w_nav0: float) -> float:
    """``sum_k W_nav0 (D - V dt k)^2`` over the steps with ``D - V dt k > r + slack`` (a lower bound)."""
    end = goal_radius_m + END_TEST_SLACK_M
    steps = np.arange(1, int(np.ceil(max(distance_m - end, 0.0) / (speed_mps * dt_s))) + 1)
    remaining = distance_m - speed_mps * dt_s * steps
    remaining = remaining[remaining > end]
    return float(w_nav0 * np.sum(remaining**2))


def there_and_back_bounds(params: dict) -> dict[str, float]:
    """Bounds of the ``there`` and ``back`` legs of a navigation run from its recorded ``params``.

    The outbound leg starts at the start point; the return leg starts where the outbound one
    ended, within ``r + slack`` of the goal.
    """
    distance = float(np.hypot(*np.subtract(params["goal_m"], params["start_m"])))
    radius, w_nav0 = params["goal_radius_m"], params["weights"]["w_nav0"]
    vehicle = params["vehicle"]
    return {
        "there": straight_line_cost(distance, radius, vehicle["speed_mps"], vehicle["dt_s"], w_nav0),
        "back": straight_line_cost(distance - radius - END_TEST_SLACK_M, radius, vehicle["speed_mps"], vehicle["dt_s"], w_nav0),
    }
