"""The bearings-only tracking example of Fig. 4 against its geometry."""

import numpy as np
import pytest

from arhc.sim import bearings_only


@pytest.fixture(scope="module")
def frame():
    return bearings_only.bot_example()


def _series(df, criterion, case, column):
    part = df[(df["criterion"] == criterion) & (df["case"] == case)].sort_values("t")
    return part["t"].to_numpy(), part[column].to_numpy()


def test_frame_layout(frame):
    assert list(frame.columns) == ["t", "criterion", "case", "information", "velocity", "acceleration"]
    n_times = int(bearings_only.DURATION_S * bearings_only.MEASUREMENT_RATE_HZ) + 1
    assert len(frame) == 3 * 2 * n_times
    assert set(frame["criterion"]) == {"D", "A", "E"} and set(frame["case"]) == {"single", "cooperative"}


def test_cap_times_are_fifty_seconds():
    np.testing.assert_allclose(bearings_only.cap_times(), [50.0, 50.0])
    # A UAV flying away from the target is closest at its start.
    np.testing.assert_allclose(bearings_only.cap_times([[-10.0, 0.0]], [[0.0, 0.0]], [500.0, 500.0]), [0.0])


def test_prior_information_is_inverse_prior_covariance(frame):
    p0_info = np.linalg.inv(bearings_only.PRIOR_COVARIANCE)
    for criterion, value in (("D", np.linalg.det(p0_info)), ("A", np.trace(p0_info)), ("E", 1e-4)):
        _, info = _series(frame, criterion, "single", "information")
        assert info[0] == pytest.approx(value, rel=1e-12)


@pytest.mark.parametrize("case, uavs", [("single", [0]), ("cooperative", [0, 1])])
def test_a_optimality_gain_per_measurement_is_inverse_squared_range(frame, case, uavs):
    t, info = _series(frame, "A", case, "information")
    positions = bearings_only.UAV_STARTS[uavs][:, None, :] + bearings_only.UAV_VELOCITIES[uavs][:, None, :] * t[1:, None]
    r2 = np.sum((bearings_only.TARGET - positions) ** 2, axis=-1)
    expected = np.sum(1.0 / (r2 * bearings_only.BEARING_SIGMA**2), axis=0)
    np.testing.assert_allclose(np.diff(info), expected, rtol=1e-9)
    _, velocity = _series(frame, "A", case, "velocity")
    np.testing.assert_allclose(velocity[1:], expected * bearings_only.MEASUREMENT_RATE_HZ, rtol=1e-9)


def test_a_optimality_velocity_of_uav1_peaks_at_cap(frame):
    t, velocity = _series(frame, "A", "single", "velocity")
    t_peak = t[np.nanargmax(velocity)]
    assert abs(t_peak - bearings_only.cap_times()[0]) <= 1.0 / bearings_only.MEASUREMENT_RATE_HZ


def test_cooperative_information_at_least_single(frame):
    for criterion in ("D", "A", "E"):
        _, single = _series(frame, criterion, "single", "information")
        _, both = _series(frame, criterion, "cooperative", "information")
        assert np.all(both >= single * (1 - 1e-12))
        assert both[-1] > single[-1]


def test_information_never_decreases_and_rates_are_backward_differences(frame):
    for criterion in ("D", "A", "E"):
        for case in ("single", "cooperative"):
            t, info = _series(frame, criterion, case, "information")
            _, velocity = _series(frame, criterion, case, "velocity")
            _, acceleration = _series(frame, criterion, case, "acceleration")
            dt = t[1] - t[0]
            assert np.all(np.diff(info) >= -1e-12 * np.abs(info[1:]))
            assert np.isnan(velocity[0]) and np.isnan(acceleration[:2]).all()
            np.testing.assert_allclose(velocity[1:] * dt, np.diff(info), rtol=1e-9, atol=1e-18)
            np.testing.assert_allclose(acceleration[2:] * dt, np.diff(velocity[1:]), rtol=1e-9, atol=1e-18)


def test_e_optimality_of_single_uav_matches_closed_form_eigenvalue(frame):
    t, eta = _series(frame, "E", "single", "information")
    k = len(t) // 3
    positions = bearings_only.UAV_VELOCITIES[0] * t[1 : k + 1, None]
    rel = bearings_only.TARGET - positions
    r2 = np.sum(rel**2, axis=-1)
    # Sum of (n n^T) / (r^2 sigma^2) with n the unit normal to the line of sight.
    normals = np.stack([-rel[:, 1], rel[:, 0]], axis=-1) / np.sqrt(r2)[:, None]
    gains = 1.0 / (r2 * bearings_only.BEARING_SIGMA**2)
    info = np.linalg.inv(bearings_only.PRIOR_COVARIANCE) + np.einsum("ki,kj,k->ij", normals, normals, gains)
    a, b, c = info[0, 0], info[0, 1], info[1, 1]
    lam_min = 0.5 * (a + c) - np.sqrt(0.25 * (a - c) ** 2 + b * b)
    assert eta[k] == pytest.approx(lam_min, rel=1e-9)


@pytest.mark.parametrize(
    "kwargs, key",
    [
        ({"measurement_rate_hz": 0.0}, "measurement_rate_hz"),
        ({"duration_s": -1.0}, "duration_s"),
        ({"duration_s": 0.5}, "duration_s"),
        ({"prior_covariance": np.diag([1.0, -1.0])}, "prior_covariance"),
        ({"target": [1.0, 2.0, 3.0]}, "target"),
        ({"uav_velocities": np.zeros((2, 3))}, "uav_velocities"),
        ({"uav_starts": np.zeros((1, 2))}, "uav_starts"),
        ({"bearing_sigma": 0.0}, "sigma"),
    ],
)
def test_bad_parameters_raise(kwargs, key):
    with pytest.raises(ValueError, match=key):
        bearings_only.bot_example(**kwargs)

