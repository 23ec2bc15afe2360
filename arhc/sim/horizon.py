"""Adaptive planning and control horizons and re-plan triggers (paper Sec. IV, eqs. 34-36).

Reading of eq. 34 (docs/readings.md#adaptive-horizon-eq-34-table-2): with Table 2's weights the printed
``max(w1 r/u_eff, w2 r/u_hat)`` would make every adaptive setting identical to Long, so the
weights are swapped onto the terms the text describes::

    T_plan = max(w1 * r_sense / u_hat, w2 * r_sense / u_eff)          (eq. 34, as read)
    T_plan = w1 * r_sense / u_hat              when a new landmark has just been seen

``w1 r/u_hat`` is then the minimum ("short") horizon and ``w2 r/u_eff`` shrinks from the long
horizon as the information velocity grows.  Eq. 34 exactly as printed is kept as a reading
(``printed=True``), to show why it is rejected.  The control horizon is ``T_c = f * T_plan`` with
``f = 0.2`` (Sec. V), counted in simulation steps or in whole planner stages (``control_steps``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True)
class HorizonSetting:
    """Adaptive parameters ``w1, w2, w3`` of one row of Table 2."""

    name: str
    w1: float
    w2: float
    w3: float

    @property
    def fixed(self) -> bool:
        """The horizon is the same whatever the trigger and the uncertainty (Short, Long: ``w1 = w2``, ``w3 = 0``)."""
        return self.w1 == self.w2 and self.w3 == 0

    def __post_init__(self) -> None:
        if self.w1 <= 0 or self.w2 <= 0:
            raise ValueError(f"horizon setting {self.name!r}: w1 and w2 must be > 0")
        if self.w3 > 0:
            raise ValueError(f"horizon setting {self.name!r}: w3 must be <= 0 (eq. 36), got {self.w3}")


#: Table 2 of the paper.
TABLE2 = {
    s.name: s
    for s in (
        HorizonSetting("Short", 0.3, 0.3, 0.0),
        HorizonSetting("Long", 1.0, 1.0, 0.0),
        HorizonSetting("Adapt0", 0.3, 1.0, 0.0),
        HorizonSetting("Adapt1", 0.3, 1.0, -0.1),
        HorizonSetting("Adapt2", 0.3, 1.0, -1.0),
        HorizonSetting("Adapt3", 0.3, 1.0, -10.0),
    )
}


def effective_speed(speed_hat: float, uncertainty_rate: float, w3: float, magnitude: bool = False) -> float:
    """Effective speed ``u_eff = u_hat + w3 d/dt sqrt(trace P_rel)`` (eq. 35), clamped to ``>= u_hat``.

    ``uncertainty_rate`` is the time derivative of the mean ``sqrt(trace P_rel,i)`` over the
    landmarks in view (docs/readings.md#effective-speed-eq-35); it is ``<= 0`` for static landmarks (eq. 36), and the clamp
    keeps an occasional growth (vehicle drift) from lengthening the horizon beyond Long.

    With ``magnitude=True`` the rate enters by its size, ``u_eff = u_hat + |w3| |rate|``: for a
    moving target whose uncertainty also grows (Sec. V.D) the horizon then shrinks both when the
    estimate improves quickly and when it degrades, as the paper describes.  Where eq. 36 holds
    the two forms agree.
    """
    if magnitude:
        return speed_hat + abs(w3) * abs(uncertainty_rate)
    return max(speed_hat, speed_hat + w3 * uncertainty_rate)


def planning_horizon(
    setting: HorizonSetting, r_sense: float, speed_hat: float, speed_eff: float, new_landmark: bool,
    printed: bool = False,
) -> float:
    """Planning horizon ``T_plan`` [s] (eq. 34 as read in the module docstring).

    With ``printed`` eq. 34 exactly as printed, ``max(w1 r/u_eff, w2 r/u_hat)``, and after a new
    landmark "a re-plan of minimum time horizon", which the text defines as ``w2 r/u_hat`` ("w2
    defines the minimum planning horizon"): with Table 2's weights every adaptive setting is Long.
    """
    if printed:
        shortest = setting.w2 * r_sense / speed_hat
        return shortest if new_landmark else max(setting.w1 * r_sense / speed_eff, shortest)
    shortest = setting.w1 * r_sense / speed_hat
    if new_landmark:
        return shortest
    return max(shortest, setting.w2 * r_sense / speed_eff)


def n_stages(horizon_s: float, ts: float) -> int:
    """Number of planner stages of sample time ``ts`` in ``horizon_s`` (at least one)."""
    return max(1, int(round(horizon_s / ts)))


#: How the control horizon ``T_c = f T_plan`` is counted: in simulation steps (a re-plan may fall
#: between the planner's samples), or in whole planner stages of ``ts``, rounded to the nearest or
#: up (re-plans only at the planner's samples, "the sample time used by the ARHC planner is the
#: vision rate of 2 Hz", Sec. V); at least one step or stage either way.
CONTROL_ROUNDING = ("step", "stage-nearest", "stage-up")


def control_steps(horizon_s: float, dt: float, fraction: float = 0.2, rounding: str = "step", ts: float | None = None) -> int:
    """Simulation steps of the control horizon ``T_c = fraction * T_plan`` (at least one).

    ``rounding`` (``CONTROL_ROUNDING``): ``"step"`` rounds ``T_c`` to the nearest step of ``dt``;
    ``"stage-nearest"`` and ``"stage-up"`` round it to the nearest or the next whole number of
    planner stages of ``ts`` (at least one) and return that many stages in steps.
    """
    if not 0 < fraction <= 1:
        raise ValueError(f"control-horizon fraction must be in (0, 1], got {fraction}")
    control_s = fraction * horizon_s
    if rounding == "step":
        return max(1, int(round(control_s / dt)))
    if rounding not in CONTROL_ROUNDING or ts is None:
        raise ValueError(f"control-horizon rounding must be one of {CONTROL_ROUNDING} (stages need ts), got {rounding!r}")
    samples = control_s / ts
    whole = math.ceil(samples - 1e-9) if rounding == "stage-up" else math.floor(samples + 0.5)
    return max(1, whole) * int(round(ts / dt))


def shift_plan(turn_rates: ArrayLike, elapsed_s: float, ts: float, stages: int) -> np.ndarray:
    """Warm start for a re-plan: the unexecuted tail of the previous plan, ``stages`` long.

    Stage ``j`` of the new plan starts ``elapsed_s + j*ts`` after the previous plan was made;
    beyond its end the last turn rate is held.
    """
    turn_rates = np.asarray(turn_rates, dtype=float)
    index = np.minimum(((elapsed_s + ts * np.arange(stages)) / ts + 1e-9).astype(int), len(turn_rates) - 1)
    return turn_rates[index]


class UncertaintyRate:
    """Backward-difference estimate of ``d/dt mean_i sqrt(trace P_rel,i)`` over landmarks in view.

    Only landmarks seen at both of the last two vision epochs enter the difference, so a
    landmark appearing or leaving the view does not fake a jump (docs/readings.md#effective-speed-eq-35).
    """

    def __init__(self) -> None:
        self._last_t: float | None = None
        self._last: dict[int, float] = {}
        self.rate = 0.0

    def update(self, t: float, ids: ArrayLike, p_rel: ArrayLike) -> float:
        """Record ``sqrt(trace P_rel)`` of landmarks ``ids`` in view at time ``t``; return the rate."""
        ids = np.asarray(ids, dtype=int)
        spread = np.sqrt(np.trace(np.asarray(p_rel), axis1=-2, axis2=-1)) if len(ids) else np.empty(0)
        current = dict(zip(ids.tolist(), spread.tolist()))
        common = [i for i in current if i in self._last]
        if self._last_t is not None and common and t > self._last_t:
            self.rate = float(np.mean([current[i] - self._last[i] for i in common])) / (t - self._last_t)
        else:
            self.rate = 0.0
        self._last_t, self._last = t, current
        return self.rate
