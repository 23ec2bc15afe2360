"""Camera (eq. 4, range and field of view) and IMU (biases, noise) models against closed forms."""

import numpy as np
import pytest
from scipy.stats import chi2

from arhc.sim.sensors import Camera, Imu, ImuSimulator, unicycle_specific_force


def _chi2_bounds(dof: int, p: float = 1e-3) -> tuple[float, float]:
    return float(chi2.ppf(p / 2, dof)), float(chi2.ppf(1 - p / 2, dof))


def test_bearing_wraps_across_pi_behind_the_vehicle():
    camera = Camera(half_fov=None)
    pose = np.array([1.0, 2.0, 0.0])
    behind_left, behind_right = [1.0 - 10.0, 2.0 + 0.1], [1.0 - 10.0, 2.0 - 0.1]
    b = camera.bearings(pose, np.array([behind_left, behind_right]))
    assert b[0] == pytest.approx(np.pi - np.arctan(0.01), abs=1e-12)
    assert b[1] == pytest.approx(-np.pi + np.arctan(0.01), abs=1e-12)
    assert np.all((b >= -np.pi) & (b < np.pi))


def test_bearing_is_relative_to_heading_and_wrapped_for_headings_near_pi():
    camera = Camera()
    pose = np.array([0.0, 0.0, np.pi - 0.05])
    ahead = np.array([[np.cos(np.pi - 0.02), np.sin(np.pi - 0.02)], [np.cos(-np.pi + 0.02), np.sin(-np.pi + 0.02)]]) * 20.0
    assert camera.bearings(pose, ahead) == pytest.approx([0.03, 0.07], abs=1e-12)


def test_visibility_mask_range_and_field_of_view():
    camera = Camera()  # 50 m, +-50 deg
    pose = np.array([0.0, 0.0, 0.0])
    angles = np.radians([0.0, 49.9, 50.1, -49.9, -50.1, 180.0, 0.0, 0.0])
    ranges = np.array([30.0, 30.0, 30.0, 30.0, 30.0, 30.0, 49.999, 50.001])
    points = ranges[:, None] * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    expected = [True, True, False, True, False, False, True, False]
    assert camera.visible(pose, points).tolist() == expected
    everywhere = Camera(half_fov=None).visible(pose, points)
    assert everywhere.tolist() == [True] * 7 + [False]


def test_visibility_follows_the_heading():
    camera = Camera()
    pose = np.array([10.0, -5.0, np.pi / 2])
    points = np.array([[10.0, 20.0], [30.0, -5.0]])  # straight ahead, and 90 deg to the right
    assert camera.visible(pose, points).tolist() == [True, False]


def test_measurement_noise_is_unbiased_with_the_stated_variance():
    camera = Camera()
    rng = np.random.default_rng(7)
    pose = np.array([0.0, 0.0, 0.3])
    points = np.array([[40.0, 10.0], [20.0, -5.0], [-30.0, 0.0]])  # the last is behind
    truth = camera.bearings(pose, points)
    errors = []
    for _ in range(2000):
        ids, z = camera.measure(pose, points, rng)
        assert ids.tolist() == [0, 1]
        errors.append(np.angle(np.exp(1j * (z - truth[ids]))))
    errors = np.concatenate(errors)
    n = len(errors)
    assert abs(errors.mean()) < 4.0 * camera.sigma / np.sqrt(n)
    lo, hi = _chi2_bounds(n)
    assert lo < np.sum(errors**2) / camera.sigma**2 < hi


def test_measurement_wraps_noisy_bearings():
    camera = Camera(half_fov=None, sigma=0.05)
    rng = np.random.default_rng(3)
    _, z = camera.measure(np.zeros(3), np.array([[-10.0, 1e-6]] * 500), rng)
    assert np.all((z >= -np.pi) & (z < np.pi))
    assert (z < 0).any() and (z > 0).any()  # noise crosses the +-pi seam


def test_unicycle_specific_force_is_centripetal():
    assert unicycle_specific_force(10.0, 0.3).tolist() == [0.0, 3.0]


def test_imu_white_noise_statistics():
    imu = Imu()
    sim = ImuSimulator(imu, np.random.default_rng(11))
    dt = 1.0 / imu.rate_hz
    gyro_err, accel_err = [], []
    for k in range(4000):
        rate = 0.3 * np.cos(0.01 * k)
        force = unicycle_specific_force(10.0, rate)
        bias_g, bias_a = sim.gyro_bias, sim.accel_bias
        gyro, accel = sim.measure(rate, force, dt)
        gyro_err.append(gyro - rate - bias_g)
        accel_err.append(accel - force - bias_a)
    gyro_err, accel_err = np.array(gyro_err), np.array(accel_err).ravel()
    for err, sigma in ((gyro_err, imu.gyro_sigma), (accel_err, imu.accel_sigma)):
        assert abs(err.mean()) < 4.0 * sigma / np.sqrt(len(err))
        lo, hi = _chi2_bounds(len(err))
        assert lo < np.sum(err**2) / sigma**2 < hi


def test_imu_bias_random_walk_and_turn_on_statistics():
    imu = Imu()
    dt = 1.0 / imu.rate_hz
    sim = ImuSimulator(imu, np.random.default_rng(5))
    gyro_bias, accel_bias = [sim.gyro_bias], [sim.accel_bias]
    for _ in range(4000):
        sim.measure(0.0, np.zeros(2), dt)
        gyro_bias.append(sim.gyro_bias)
        accel_bias.append(sim.accel_bias)
    steps_g = np.diff(gyro_bias)
    steps_a = np.diff(np.array(accel_bias), axis=0).ravel()
    for steps, walk in ((steps_g, imu.gyro_bias_walk), (steps_a, imu.accel_bias_walk)):
        lo, hi = _chi2_bounds(len(steps))
        assert lo < np.sum(steps**2) / (walk**2 * dt) < hi
    # turn-on biases across many units
    rng = np.random.default_rng(9)
    units = [ImuSimulator(imu, rng) for _ in range(3000)]
    g0 = np.array([u.gyro_bias for u in units])
    a0 = np.array([u.accel_bias for u in units]).ravel()
    for values, sigma in ((g0, imu.gyro_bias_sigma0), (a0, imu.accel_bias_sigma0)):
        lo, hi = _chi2_bounds(len(values))
        assert lo < np.sum(values**2) / sigma**2 < hi


def test_seeded_sensors_are_reproducible():
    camera, imu = Camera(), Imu()
    points = np.array([[30.0, 5.0], [45.0, -10.0]])
    a = camera.measure(np.zeros(3), points, np.random.default_rng(1))
    b = camera.measure(np.zeros(3), points, np.random.default_rng(1))
    assert np.array_equal(a[1], b[1])
    s1, s2 = ImuSimulator(imu, np.random.default_rng(2)), ImuSimulator(imu, np.random.default_rng(2))
    assert s1.measure(0.1, [0.0, 1.0], 0.05)[0] == s2.measure(0.1, [0.0, 1.0], 0.05)[0]


@pytest.mark.parametrize(
    "make",
    [
        lambda: Camera(max_range=0.0),
        lambda: Camera(half_fov=4.0),
        lambda: Camera(sigma=-0.01),
        lambda: Camera(rate_hz=0.0),
        lambda: Imu(gyro_sigma=0.0),
        lambda: Imu(accel_bias_walk=-1.0),
        lambda: Camera().bearings(np.zeros(2), np.zeros((1, 2))),
        lambda: Camera().visible(np.zeros(3), np.zeros(2)),
        lambda: ImuSimulator(Imu(), np.random.default_rng(0)).measure(0.0, np.zeros(3), 0.05),
        lambda: ImuSimulator(Imu(), np.random.default_rng(0)).measure(0.0, np.zeros(2), 0.0),
    ],
)
def test_bad_input_raises_value_error(make):
    with pytest.raises(ValueError):
        make()
