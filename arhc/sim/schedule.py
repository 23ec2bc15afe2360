"""The receding-horizon re-plan schedule (paper Sec. II and IV), written once for every mission.

A plan of ``N`` stages of ``ts`` seconds is made with the planning horizon of eq. 34; its first
``T_c = f T_plan`` seconds are executed at the simulation rate ``dt``, then the planner runs
again.  A trigger (a new landmark, the target coming into view: Sec. IV) re-plans at once with
the short horizon.  The next plan is warm-started with the unexecuted tail of the previous one.
The SLAM missions (``simulation``) and the standoff mission (``standoff_tracking``) both fly by one
:class:`ReplanSchedule`; it also keeps the horizon log and the planner counts of a leg.

Where Sec. IV-V leave the schedule open, :class:`ScheduleOptions` holds the reading
(docs/readings.md#re-plan-schedule): how the control horizon is counted, whether a trigger
restarts its clock, whether the fixed settings react to triggers, what triggers, over which
landmarks the uncertainty rate of eq. 35 is averaged, and eq. 34 as read or as printed.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from . import horizon

#: A trigger re-plan starts a new control horizon ("restart") or leaves the running one as it is ("keep").
TRIGGER_CLOCK = ("restart", "keep")
#: The fixed settings (Short, Long: ``HorizonSetting.fixed``) re-plan on a trigger, or only at the end of ``T_c``.
FIXED_TRIGGERS = ("replan", "ignore")
#: What triggers a re-plan: a landmark never seen before, or any landmark not in view at the previous epoch.
TRIGGERS = ("new-landmark", "enters-view")
#: The landmarks the uncertainty rate of eq. 35 averages: those in view, or every mapped one.
RATE_LANDMARKS = ("in-view", "mapped")
#: Eq. 34 as read (docs/readings.md#adaptive-horizon-eq-34-table-2) or exactly as printed.
EQ34_FORMS = ("as-read", "as-printed")


@dataclass(frozen=True)
class ScheduleOptions:
    """The reading of the re-plan schedule (docs/readings.md#re-plan-schedule); see the tuples above.

    ``control_rounding`` is one of ``horizon.CONTROL_ROUNDING``.  The defaults are the schedule
    the SLAM missions fly by default (``arhc.sim.missions``): re-plans only at the planner's samples.
    """

    control_rounding: str = "stage-nearest"
    trigger_clock: str = "restart"
    fixed_triggers: str = "replan"
    trigger: str = "new-landmark"
    rate_landmarks: str = "in-view"
    eq34: str = "as-read"

    def __post_init__(self) -> None:
        allowed = {"control_rounding": horizon.CONTROL_ROUNDING, "trigger_clock": TRIGGER_CLOCK,
                   "fixed_triggers": FIXED_TRIGGERS, "trigger": TRIGGERS, "rate_landmarks": RATE_LANDMARKS,
                   "eq34": EQ34_FORMS}
        for name, values in allowed.items():
            if getattr(self, name) not in values:
                raise ValueError(f"schedule option {name} must be one of {values}, got {getattr(self, name)!r}")


@dataclass
class ReplanSchedule:
    """When to re-plan, with which horizon, and which stage of the current plan to fly.

    Parameters
    ----------
    setting : the ``w1, w2, w3`` of eqs. 34-35.
    r_sense : sensing range ``r_sense`` of eq. 34 [m].
    ts, dt : planner stage length and simulation step [s].
    control_fraction : ``f`` of ``T_c = f T_plan``.
    magnitude : the uncertainty rate enters eq. 35 by its magnitude (``horizon.effective_speed``).
    control_from_plan : ``T_c`` is ``f`` times the length of the plan made (``N ts``, the SLAM
        missions) rather than ``f`` times the unrounded ``T_plan`` of eq. 34 (the standoff
        mission); the two differ by the rounding of ``T_plan`` to whole stages.
    options : the reading of the schedule (:class:`ScheduleOptions`).
    """

    setting: horizon.HorizonSetting
    r_sense: float
    ts: float
    dt: float
    control_fraction: float = 0.2
    magnitude: bool = False
    control_from_plan: bool = True
    options: ScheduleOptions = field(default_factory=ScheduleOptions)
    # state of the current plan, and the leg's log and planner counts
    plan_age: float = field(default=0.0, init=False)
    steps_left: int = field(default=0, init=False)
    t_plan: float = field(default=0.0, init=False)
    replans: int = field(default=0, init=False)
    fallbacks: int = field(default=0, init=False)
    comp_s: float = field(default=0.0, init=False)
    evaluations: int = field(default=0, init=False)
    optimiser_evaluations: int = field(default=0, init=False)
    stage_evaluations: int = field(default=0, init=False)
    replan_times: list[float] = field(default_factory=list, init=False)
    horizons: list[float] = field(default_factory=list, init=False)
    triggers: list[bool] = field(default_factory=list, init=False)

    def reacts(self, event: bool) -> bool:
        """Whether a trigger event (Sec. IV (a)) triggers this setting: a fixed setting may ignore it."""
        return event and not (self.setting.fixed and self.options.fixed_triggers == "ignore")

    def due(self, triggered: bool) -> bool:
        """A re-plan is due at the end of the control horizon or on a trigger."""
        return self.steps_left <= 0 or triggered

    def horizon(self, speed_hat: float, uncertainty_rate: float, triggered: bool) -> int:
        """Stages ``N`` of the next plan (eqs. 34-35); remembers ``T_plan``."""
        speed_eff = horizon.effective_speed(speed_hat, uncertainty_rate, self.setting.w3, magnitude=self.magnitude)
        self.t_plan = horizon.planning_horizon(self.setting, self.r_sense, speed_hat, speed_eff, triggered,
                                               printed=self.options.eq34 == "as-printed")
        return horizon.n_stages(self.t_plan, self.ts)

    def warm_start(self, previous: NDArray[np.float64] | None, stages: int) -> NDArray[np.float64] | None:
        """The unexecuted tail of the previous plan, ``stages`` long (``None`` without one)."""
        return None if previous is None else horizon.shift_plan(previous, self.plan_age, self.ts, stages)

    def replanned(
        self, t: float, stages: int, triggered: bool, cpu_s: float, fallbacks: int, evaluations: int, optimiser_evaluations: int
    ) -> None:
        """Record a new plan of ``stages`` made at time ``t`` and start its control horizon.

        A trigger re-plan under ``trigger_clock = "keep"`` leaves the running control horizon
        as it is (the plan changes, the next scheduled re-plan does not).

        ``cpu_s`` and ``evaluations`` (cost-function evaluations, each a rollout of ``stages``;
        ``optimiser_evaluations`` of them asked for by the optimiser, the rest by the random
        search) are the planner's work for it: the leg's compute in seconds, in evaluations and
        in stage-evaluations (evaluations x stages, the work of an interpreted cost loop).
        """
        length = stages * self.ts
        if not (triggered and self.options.trigger_clock == "keep" and self.steps_left > 0):
            steps = horizon.control_steps(length if self.control_from_plan else self.t_plan, self.dt,
                                          self.control_fraction, self.options.control_rounding, self.ts)
            if self.options.control_rounding != "step":
                # a plan made between two samples (a leg that began where the last one ended) ends
                # its control horizon on a sample, so that every later re-plan falls on one
                per_stage = int(round(self.ts / self.dt))
                phase = int(round(t / self.dt)) % per_stage
                steps = steps - phase if steps > phase else steps - phase + per_stage
            self.steps_left = steps
        self.plan_age = 0.0
        self.replans += 1
        self.fallbacks += fallbacks
        self.comp_s += cpu_s
        self.evaluations += evaluations
        self.optimiser_evaluations += optimiser_evaluations
        self.stage_evaluations += evaluations * stages
        self.replan_times.append(t)
        self.horizons.append(length)
        self.triggers.append(triggered)

    def stage(self, n_stages: int) -> int:
        """Index of the stage of an ``n_stages`` plan that applies now."""
        return min(int(self.plan_age / self.ts + 1e-9), n_stages - 1)

    def advance(self) -> None:
        """One simulation step of the current plan has been flown."""
        self.plan_age += self.dt
        self.steps_left -= 1

    @property
    def mean_horizon_s(self) -> float:
        return float(np.mean(self.horizons)) if self.horizons else 0.0
