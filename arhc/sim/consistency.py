"""Estimate consistency of the closed loop: NEES of vehicle and landmarks over Monte Carlo runs.

A filter is consistent when its errors are as large as its covariance says (Bar-Shalom, Li &
Kirubarajan, *Estimation with Applications to Tracking and Navigation*, Sec. 5.4).  At every
camera epoch of a run this module records the normalised estimation error squared

    eps = e^T P^-1 e,    e = truth - estimate,

of the vehicle position (2 dof), of the pose ``[x, y, psi]`` (3 dof) and of every mapped
landmark (2 dof each).  Over ``N`` independent runs of a consistent filter the average of a
``d``-dof NEES at one epoch is ``chi2(N d) / N``; :func:`chi2_interval` gives its two-sided
interval and :func:`summarise` the fraction of epochs whose Monte Carlo average lies in it.
Landmark NEES is pooled over the mapped landmarks of all runs (``chi2(2 M) / M`` for ``M``
landmark-runs).  Used by ``benchmarks/consistency.py`` and ``tests/test_consistency.py``
(docs/readings.md#slam-estimator).

The loop flown is the unchanged ``ClosedLoop`` (its results are the run's, bit for bit); only
the NEES it measures at each camera epoch (``arhc.sim.nees``) is kept epoch by epoch, where a
run's legs keep their averages.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np
from numpy.typing import NDArray

from threadpoolctl import threadpool_limits

from arhc.sim import missions
from arhc.sim.nees import chi2_interval
from arhc.sim.simulation import ClosedLoop
from arhc.sim.world import seed_streams

#: Builders of the closed-loop missions whose truth has landmarks to compare with.
_BUILDERS = {
    "nav-fixed": missions.build_navigation,
    "nav-mahalanobis": missions.build_navigation,
    "nav-info": missions.build_navigation,
    "exploration": missions.build_exploration,
}


@dataclass(frozen=True)
class ConsistencyRun:
    """NEES of one run at each camera epoch, and the run's legs (``LegResult.as_dict``).

    Attributes
    ----------
    t : (E,) epoch times [s]; ``leg`` (E,) the index of the leg flown.
    position_nees, pose_nees : (E,) NEES of ``[x, y]`` (2 dof) and ``[x, y, psi]`` (3 dof).
    landmark_nees_sum, landmarks : (E,) sum of the mapped landmarks' 2-dof NEES and their number.
    position_error_m, position_sigma_m : (E,) ``|e_xy|`` and ``sqrt(trace P_xy)``.
    full_updates, consider_updates : bearings fused into the whole state / into their landmark
        only, over the run (``BearingSlam``'s linearity gate).
    """

    legs: list[dict[str, Any]]
    t: NDArray[np.float64]
    leg: NDArray[np.int64]
    position_nees: NDArray[np.float64]
    pose_nees: NDArray[np.float64]
    landmark_nees_sum: NDArray[np.float64]
    landmarks: NDArray[np.int64]
    position_error_m: NDArray[np.float64]
    position_sigma_m: NDArray[np.float64]
    full_updates: int
    consider_updates: int


class _RecordingLoop(ClosedLoop):
    """The closed loop with the NEES of every camera epoch recorded (the loop itself unchanged)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.epochs: list[tuple[float, int, float, float, float, int, float, float]] = []
        self.leg_index = 0

    def fly_leg(self, leg_index: int):  # type: ignore[override]
        self.leg_index = leg_index
        return super().fly_leg(leg_index)

    def _vision(self):  # type: ignore[override]
        new_ids = super()._vision()
        n = self.nees
        self.epochs.append((self.t, self.leg_index, n.position, n.pose, n.landmark_sum, n.landmarks,
                            n.position_error_m, n.position_sigma_m))
        return new_ids


def run_consistency(scenario: str, setting: str, seed: int, params: Mapping[str, Any] | None = None) -> ConsistencyRun:
    """Fly one run of ``scenario`` (as ``missions.run_scenario`` would) and record its NEES.

    Raises ``ValueError`` for a scenario without landmarks to compare (intercept, standoff).
    """
    if scenario not in _BUILDERS:
        raise ValueError(f"scenario {scenario!r} has no mapped landmarks to check; choose one of {sorted(_BUILDERS)}")
    if setting not in missions.settings(scenario):
        raise ValueError(f"unknown setting {setting!r} for scenario {scenario!r}")
    p = missions.resolve_params(scenario, dict(params or {}))
    threadpool_limits(1)  # the bits of missions.run_scenario
    rngs = seed_streams(missions.SCENARIOS[scenario].family, int(seed))
    config, truth = _BUILDERS[scenario](p, setting, rngs)
    loop = _RecordingLoop(config, truth, rngs)
    legs = loop.run()
    columns = np.array(loop.epochs, dtype=float).reshape(-1, 8).T
    slam = loop.slam
    return ConsistencyRun(
        legs=legs, t=columns[0], leg=columns[1].astype(np.int64), position_nees=columns[2], pose_nees=columns[3],
        landmark_nees_sum=columns[4], landmarks=columns[5].astype(np.int64), position_error_m=columns[6],
        position_sigma_m=columns[7], full_updates=slam.full_updates, consider_updates=slam.consider_updates,
    )


def summarise(runs: list[ConsistencyRun], confidence: float = 0.95) -> dict[str, float]:
    """Monte Carlo NEES of ``runs`` of one scenario and setting against the chi-square interval.

    Epochs are aligned by index over the epochs every run reached (legs end at different
    times).  Returns the average NEES over those epochs (``*_nees``), the interval of one
    epoch's average (``*_low``, ``*_high``), the fraction of epochs inside it (``*_inside``) and
    the legs reached.
    """
    if not runs:
        raise ValueError("no runs to summarise")
    epochs = min(len(run.t) for run in runs)
    n = len(runs)
    out: dict[str, float] = {"runs": n, "epochs": epochs}
    for name, dof in (("position", 2), ("pose", 3)):
        average = np.mean([getattr(run, f"{name}_nees")[:epochs] for run in runs], axis=0)
        low, high = chi2_interval(dof, n, confidence)
        out.update({f"{name}_nees": float(average.mean()), f"{name}_low": low, f"{name}_high": high,
                    f"{name}_inside": float(np.mean((average >= low) & (average <= high)))})
    sums = np.sum([run.landmark_nees_sum[:epochs] for run in runs], axis=0)
    counts = np.sum([run.landmarks[:epochs] for run in runs], axis=0)
    mapped = counts > 0
    average = sums[mapped] / counts[mapped]
    lows, highs = (np.array(bound) for bound in zip(*(chi2_interval(2, int(c), confidence) for c in counts[mapped])))
    out.update({"landmark_nees": float(average.mean()) if len(average) else np.nan,
                "landmark_inside": float(np.mean((average >= lows) & (average <= highs))) if len(average) else np.nan})
    legs = [leg for run in runs for leg in run.legs]
    out.update({"legs": len(legs), "legs_reached": sum(bool(leg["reached"]) for leg in legs)})
    return out
