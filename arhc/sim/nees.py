"""Normalised estimation error squared (NEES) of the SLAM estimate at one camera epoch.

A filter is consistent when its errors are as large as its covariance says (Bar-Shalom, Li &
Kirubarajan, *Estimation with Applications to Tracking and Navigation*, Sec. 5.4):

    eps = e^T P^-1 e,    e = truth - estimate,

is chi-square with as many degrees of freedom as ``e`` has entries.  The closed loop measures it
at every camera epoch for the vehicle position (2 dof), the pose ``[x, y, psi]`` (3 dof) and
each mapped landmark (2 dof), and reports per leg their averages over the leg's epochs
(``LegResult.position_nees`` ...).  Only the simulation knows the truth, so it is measured
there; it reads the estimate and changes nothing.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

from .slam import N_VEHICLE, BearingSlam


@dataclass(frozen=True)
class EpochNees:
    """NEES at one epoch: ``position`` (2 dof), ``pose`` (3 dof), the sum of the mapped
    landmarks' 2-dof NEES (``landmark_sum``) over ``landmarks`` of them, the position error
    ``|e_xy|`` and ``sqrt(trace P_xy)`` [m]."""

    position: float
    pose: float
    landmark_sum: float
    landmarks: int
    position_error_m: float
    position_sigma_m: float


def epoch_nees(true_pose: NDArray[np.float64], true_landmarks: NDArray[np.float64], slam: BearingSlam) -> EpochNees:
    """NEES of ``slam``'s pose and mapped landmarks against the truth (landmark ``i`` of the
    state is ``true_landmarks[slam.landmark_ids[i]]``)."""
    x, P = slam.estimate_views()
    return EpochNees(*_nees(x, P, slam.landmark_ids, np.asarray(true_pose, dtype=float),
                            np.asarray(true_landmarks, dtype=float).reshape(-1, 2)))


@numba.njit(cache=True)
def _quadratic_2x2(a, b, c, x, y):
    """``d^T C^-1 d`` for ``C = [[a, b], [b, c]]``, ``d = (x, y)``: ``C^-1 = adj(C) / det(C)``."""
    return (c * x * x - 2.0 * b * x * y + a * y * y) / (a * c - b * b)


@numba.njit(cache=True)
def _nees(x, P, ids, true_pose, true_landmarks):
    """The fields of :class:`EpochNees` from the state ``x``, ``P`` (pose first, landmarks from
    row ``N_VEHICLE`` on) in closed form: ~1 us, where numpy's small-array calls took ~70 us an
    epoch (5-10 % of a run).  The pose NEES adds to the position's the heading's by the Schur
    complement of the position block: ``e^T P^-1 e = e_p^T P_pp^-1 e_p + (e_psi - k^T e_p)^2 /
    (P_psi - k^T P_p,psi)`` with ``k = P_pp^-1 P_p,psi``."""
    ex, ey = true_pose[0] - x[0], true_pose[1] - x[1]
    e_psi = (true_pose[2] - x[2] + np.pi) % (2.0 * np.pi) - np.pi  # dynamics.wrap_angle
    a, b, c = P[0, 0], P[0, 1], P[1, 1]
    position = _quadratic_2x2(a, b, c, ex, ey)
    det = a * c - b * b
    k0, k1 = (c * P[0, 2] - b * P[1, 2]) / det, (a * P[1, 2] - b * P[0, 2]) / det
    residual = e_psi - (k0 * ex + k1 * ey)
    pose = position + residual * residual / (P[2, 2] - (k0 * P[0, 2] + k1 * P[1, 2]))
    total = 0.0
    for k in range(len(ids)):
        i = N_VEHICLE + 2 * k
        total += _quadratic_2x2(P[i, i], P[i, i + 1], P[i + 1, i + 1], true_landmarks[ids[k], 0] - x[i],
                                true_landmarks[ids[k], 1] - x[i + 1])
    return position, pose, total, len(ids), np.sqrt(ex * ex + ey * ey), np.sqrt(a + c)


class LegNees:
    """Running averages of one leg's epoch NEES: position and pose over its epochs, landmarks
    pooled over every (epoch, mapped landmark) pair."""

    def __init__(self) -> None:
        self.epochs = 0
        self._position = self._pose = self._landmark_sum = 0.0
        self._landmarks = 0

    def add(self, nees: EpochNees) -> None:
        self.epochs += 1
        self._position += nees.position
        self._pose += nees.pose
        self._landmark_sum += nees.landmark_sum
        self._landmarks += nees.landmarks

    def averages(self) -> dict[str, float | None]:
        """``position_nees``, ``pose_nees`` and ``landmark_nees`` (``None`` where nothing was measured)."""
        return {
            "position_nees": self._position / self.epochs if self.epochs else None,
            "pose_nees": self._pose / self.epochs if self.epochs else None,
            "landmark_nees": self._landmark_sum / self._landmarks if self._landmarks else None,
        }


def chi2_interval(dof: int, runs: int, confidence: float = 0.95) -> tuple[float, float]:
    """Two-sided interval of the average of ``runs`` independent ``dof``-dof NEES values.

    ``runs * mean ~ chi2(runs * dof)``, so the interval is ``chi2.ppf([a/2, 1 - a/2], runs dof) / runs``.
    """
    from scipy.stats import chi2  # here: its import takes ~0.7 s, which no simulation job needs

    if dof < 1 or runs < 1:
        raise ValueError(f"dof and runs must be >= 1, got {dof} and {runs}")
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    alpha = 1.0 - confidence
    low, high = chi2.ppf([alpha / 2.0, 1.0 - alpha / 2.0], runs * dof) / runs
    return float(low), float(high)
