"""NEES of the SLAM estimate (arhc.sim.nees) against hand-worked values, and the per-leg averages
the closed loop reports against the epoch-by-epoch record of arhc.sim.consistency."""

import math

import numpy as np
import pytest

from arhc.sim.consistency import run_consistency
from arhc.sim.nees import LegNees, epoch_nees
from arhc.sim.sensors import Camera, Imu
from arhc.sim.slam import BearingSlam


def _slam(pose_sigmas, landmark_means=(), landmark_covs=()):
    """A filter at pose (0, 0, 0) whose pose covariance is diagonal with ``pose_sigmas``."""
    x0 = np.array([0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0])
    p0 = np.diag([*np.square(pose_sigmas), 0.01, 0.01, 1e-6, 1e-4, 1e-4])
    slam = BearingSlam(x0, p0, Imu(), Camera())
    if len(landmark_means):
        slam.add_landmark_priors(np.arange(len(landmark_means)), landmark_means, landmark_covs)
    return slam


def test_pose_nees_of_a_diagonal_covariance_is_the_sum_of_squared_standardised_errors():
    slam = _slam((2.0, 0.5, 0.1))
    truth = np.array([1.0, -0.5, 0.05])  # errors of 0.5, 1 and 0.5 sigma
    nees = epoch_nees(truth, np.empty((0, 2)), slam)
    assert nees.position == pytest.approx(0.25 + 1.0, rel=1e-12)
    assert nees.pose == pytest.approx(0.25 + 1.0 + 0.25, rel=1e-12)
    assert nees.position_error_m == pytest.approx(math.hypot(1.0, 0.5))
    assert nees.position_sigma_m == pytest.approx(math.sqrt(4.0 + 0.25))
    assert (nees.landmark_sum, nees.landmarks) == (0.0, 0)


@pytest.mark.parametrize("seed", range(5))
def test_closed_forms_equal_a_linear_solve_for_correlated_covariances(seed):
    """The 2 x 2 adjugate and the Schur complement of the pose against ``e^T P^-1 e`` by LU."""
    rng = np.random.default_rng(seed)
    root = rng.normal(size=(8, 8))
    slam = BearingSlam(np.array([0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0]), root @ root.T + 0.1 * np.eye(8), Imu(), Camera())
    covs = np.array([a @ a.T + 0.1 * np.eye(2) for a in rng.normal(size=(6, 2, 2))])
    slam.add_landmark_priors(np.arange(6), rng.normal(size=(6, 2)) * 30, covs)
    truth_pose, truth_landmarks = rng.normal(size=3), rng.normal(size=(6, 2)) * 30
    nees = epoch_nees(truth_pose, truth_landmarks, slam)
    error = truth_pose - slam.pose
    pose_cov = slam.P[:3, :3]
    assert nees.pose == pytest.approx(error @ np.linalg.solve(pose_cov, error), rel=1e-10)
    assert nees.position == pytest.approx(error[:2] @ np.linalg.solve(pose_cov[:2, :2], error[:2]), rel=1e-10)
    offsets = truth_landmarks - slam.landmark_positions()
    assert nees.landmark_sum == pytest.approx(sum(d @ np.linalg.solve(c, d) for d, c in zip(offsets, covs)), rel=1e-10)


def test_heading_error_is_wrapped_before_it_is_normalised():
    slam = _slam((1.0, 1.0, 0.1))
    nees = epoch_nees(np.array([0.0, 0.0, 2 * math.pi - 0.1]), np.empty((0, 2)), slam)  # -0.1 rad, one sigma
    assert nees.pose == pytest.approx(1.0, rel=1e-9)


def test_landmark_nees_is_summed_over_the_mapped_landmarks_with_their_own_covariances():
    cov = np.array([[4.0, 0.0], [0.0, 1.0]])
    rotated = np.array([[2.5, 1.5], [1.5, 2.5]])  # eigenvalues 4 and 1 along (1, 1) and (1, -1)
    slam = _slam((1.0, 1.0, 0.1), [[10.0, 0.0], [20.0, 5.0]], [cov, rotated])
    truth = np.array([[12.0, 1.0], [21.0, 6.0]])  # offsets (2, 1): 1 + 1; (1, 1): 2 / 4 along the major axis
    nees = epoch_nees(np.zeros(3), truth, slam)
    assert nees.landmark_sum == pytest.approx(2.0 + 0.5, rel=1e-12) and nees.landmarks == 2


def test_leg_averages_pool_landmarks_over_epochs_and_say_none_without_epochs():
    assert LegNees().averages() == {"position_nees": None, "pose_nees": None, "landmark_nees": None}
    leg = LegNees()
    for position, pose, total, count in ((1.0, 2.0, 6.0, 2), (3.0, 4.0, 0.0, 0), (2.0, 3.0, 6.0, 4)):
        leg.add(type("E", (), {"position": position, "pose": pose, "landmark_sum": total, "landmarks": count})())
    assert leg.averages() == {"position_nees": 2.0, "pose_nees": 3.0, "landmark_nees": 12.0 / 6}


def test_a_run_reports_the_average_of_its_epochs_nees_leg_by_leg():
    """The per-leg NEES in a run's result is the mean of the epoch values of the same flight."""
    run = run_consistency("nav-mahalanobis", "Short", 2, {"leg_time_limit_s": 10.0})
    for index, leg in enumerate(run.legs):
        epochs = run.leg == index
        assert leg["position_nees"] == pytest.approx(run.position_nees[epochs].mean(), rel=1e-12)
        assert leg["pose_nees"] == pytest.approx(run.pose_nees[epochs].mean(), rel=1e-12)
        assert leg["landmark_nees"] == pytest.approx(run.landmark_nees_sum[epochs].sum() / run.landmarks[epochs].sum(), rel=1e-12)
