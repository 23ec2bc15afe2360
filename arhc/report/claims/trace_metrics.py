"""Quantities of one traced run that the claims on traces test (errors, turns, views, horizons)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from arhc.sim.dynamics import wrap_angle
from arhc.sim.sensors import Camera

from .engine import TracedRun


def largest_rise(series: NDArray[np.float64]) -> float:
    """Largest step-to-step increase of a series relative to its range (0 for a non-increasing one)."""
    x = np.asarray(series, dtype=float)
    x = x[~np.isnan(x)]
    if len(x) < 2:
        return math.nan
    span = float(x.max() - x.min())
    return 0.0 if span == 0 else float(max(np.diff(x).max(), 0.0) / span)


def _epochs(run: TracedRun) -> NDArray[np.int64]:
    """Index of the 20 Hz step of each camera epoch (``snap_t``) of a trace."""
    t = np.asarray(run.arrays["t"], dtype=float)
    return np.clip(np.searchsorted(t, np.asarray(run.arrays["snap_t"], dtype=float) - 1e-6), 0, len(t) - 1)


def aircraft_error(run: TracedRun) -> NDArray[np.float64]:
    """Absolute position error of the aircraft estimate [m] at each camera epoch (SLAM trace)."""
    i = _epochs(run)
    return np.linalg.norm(run.arrays["est_pose"][i, :2] - run.arrays["true_pose"][i, :2], axis=1)


def target_error(run: TracedRun) -> NDArray[np.float64]:
    """Absolute position error of the landmark estimates [m], mean over the estimated ones, per epoch."""
    return np.nanmean(np.linalg.norm(run.arrays["lm_mean"] - run.arrays["trees"][None], axis=2), axis=1)


def relative_error(run: TracedRun) -> NDArray[np.float64]:
    """Error of the estimated landmark-minus-aircraft position [m], mean over landmarks, per epoch."""
    i = _epochs(run)
    estimated = run.arrays["lm_mean"] - run.arrays["est_pose"][i, None, :2]
    true = run.arrays["trees"][None] - run.arrays["true_pose"][i, None, :2]
    return np.nanmean(np.linalg.norm(estimated - true, axis=2), axis=1)


def total_turn_rad(run: TracedRun) -> float:
    """Total absolute heading change of the flown path [rad] (path length is fixed: constant speed)."""
    return float(np.abs(wrap_angle(np.diff(run.arrays["true_pose"][:, 2]))).sum())


def _sightings(run: TracedRun) -> NDArray[np.bool_]:
    """Standoff trace: whether each aircraft's camera sees the target, ``(epochs, aircraft)``.

    Recomputed from the recorded poses with the run's camera (``arhc.sim.standoff_tracking`` builds it as
    ``Camera(max_range=camera_range)``), so it is the visibility the simulation used.
    """
    camera, i = Camera(max_range=float(run.params["camera_range"])), _epochs(run)
    target = run.arrays["target_true"][i]
    return np.array([[camera.visible(run.arrays[key][k], target[j][None])[0] for key in ("true_pose", "aircraft2_pose")]
                     for j, k in enumerate(i)]).reshape(len(i), 2)


def target_in_view(run: TracedRun) -> NDArray[np.bool_]:
    """Standoff trace: whether either aircraft sees the target, per camera epoch."""
    return _sightings(run).any(axis=1)


def _trigger_horizon(run: TracedRun) -> NDArray[np.bool_]:
    """Standoff trace: whether the horizon in force at each epoch was forced short by a trigger.

    The target coming into an aircraft's view (and the start) triggers a minimum-horizon re-plan
    at the next step (Sec. IV, trigger (a)); the horizon logged at an epoch is the one of the
    last re-plan strictly before it.
    """
    seen, snap_t = _sightings(run), np.asarray(run.arrays["snap_t"], dtype=float)
    replan_t = np.asarray(run.arrays["replan_t"], dtype=float)
    new = seen & ~np.vstack([np.zeros((1, seen.shape[1]), dtype=bool), seen[:-1]])
    trigger_t = np.concatenate([[0.0], snap_t[new.any(axis=1)]])
    last = np.searchsorted(replan_t, snap_t - 1e-6) - 1
    return (last >= 0) & np.isin(np.round(replan_t[np.maximum(last, 0)], 6), np.round(trigger_t, 6))


def horizon_change_out_of_view(run: TracedRun) -> float:
    """Planning horizon while the target is out of view of both aircraft minus before it left [s].

    Per episode out of view: the mean horizon over its epochs minus the mean over the in-view
    epochs since the previous episode, leaving out horizons forced short by a sighting trigger
    (a different rule of Sec. IV that would otherwise decide the comparison); the mean over the
    run's episodes, NaN if the target never leaves the view.
    """
    seen, horizon = target_in_view(run), np.asarray(run.arrays["horizon_s"], dtype=float)
    usable = ~_trigger_horizon(run)
    changes = []
    for k in np.flatnonzero(seen[:-1] & ~seen[1:]) + 1:  # first out-of-view epoch of each episode
        back, ahead = np.flatnonzero(~seen[:k]), np.flatnonzero(seen[k:])
        before = np.arange(int(back[-1]) + 1 if len(back) else 0, k)
        after = np.arange(k, k + int(ahead[0]) if len(ahead) else len(seen))
        before, after = before[usable[before]], after[usable[after]]
        if len(before) and len(after):
            changes.append(horizon[after].mean() - horizon[before].mean())
    return float(np.mean(changes)) if changes else math.nan
