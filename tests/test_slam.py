"""Bearings-only UKF SLAM: process model, unscented steps against references, closed forms, NEES."""

import numpy as np
import pytest
from filterpy.kalman import MerweScaledSigmaPoints, unscented_transform
from scipy.integrate import solve_ivp
from scipy.stats import chi2

from arhc.sim.dynamics import step, wrap_angle
from arhc.sim.sensors import Camera, Imu, ImuSimulator, unicycle_specific_force
from arhc.sim.slam import SIGMA_SPREAD_SQ, BearingSlam, _unscented_weights, bearing_sigmas, propagate_vehicle, vehicle_prior_covariance
from arhc.sim.world import make_forest, seed_streams

SPEED, DT = 10.0, 0.05
QUIET_IMU = Imu(gyro_sigma=1e-7, accel_sigma=1e-7, gyro_bias_walk=0.0, accel_bias_walk=0.0, gyro_bias_sigma0=1e-7, accel_bias_sigma0=1e-7)


def _known_vehicle(pose, heading_sigma=1e-5, imu=QUIET_IMU, camera=Camera(), **kwargs) -> BearingSlam:
    """A filter whose vehicle state is (almost) exactly known, except the heading if asked."""
    x0 = np.array([*pose, SPEED, 0.0, 0.0, 0.0, 0.0])
    return BearingSlam(x0, vehicle_prior_covariance(imu, 1e-5, heading_sigma, 1e-5), imu, camera, heading_stabilising_noise=0.0, **kwargs)


def _turn(t: float) -> float:
    """Fixed turning control of the consistency flights: heading 1.5 sin(0.2 t) stays in the forest."""
    return float(np.clip(0.3 * np.cos(0.2 * t), -1.0, 1.0))


# --------------------------------------------------------------------------- process model
@pytest.mark.parametrize("turn_rate", [0.0, 0.3, -1.0])
def test_process_model_reproduces_the_unicycle_exactly(turn_rate):
    pose = np.array([3.0, -2.0, 0.7])
    state = np.array([*pose, SPEED, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])[:, None]
    out = propagate_vehicle(state, turn_rate, unicycle_specific_force(SPEED, turn_rate), DT)[:, 0]
    assert out[:3] == pytest.approx(step(pose, turn_rate, SPEED, DT), abs=1e-12)
    assert out[3:5] == pytest.approx([SPEED, 0.0], abs=1e-12)


def test_process_model_matches_numerical_integration_of_the_ode():
    rng = np.random.default_rng(4)
    for _ in range(5):
        state = np.concatenate([rng.normal(0, 5, 2), rng.uniform(-3, 3, 1), [9.0 + rng.random(), rng.normal(0, 0.5)], rng.normal(0, 0.1, 3), rng.normal(0, 0.05, 3)])
        gyro, accel = rng.normal(0, 0.5), rng.normal(0, 2.0, 2)
        rate = gyro - state[7] - state[8]
        force = accel - state[5:7] - state[9:11]

        def ode(_, s):
            x, y, psi, u, v = s
            return [u * np.cos(psi) - v * np.sin(psi), u * np.sin(psi) + v * np.cos(psi), rate, force[0] + rate * v, force[1] - rate * u]

        ref = solve_ivp(ode, (0.0, DT), state[:5], rtol=1e-12, atol=1e-12).y[:, -1]
        out = propagate_vehicle(state[:, None], gyro, accel, DT)[:, 0]
        assert out[:5] == pytest.approx(ref, abs=1e-9)
        assert np.array_equal(out[5:], state[5:8])


# --------------------------------------------------------------------------- unscented steps
def _flight_start(seed: int):
    """Forest, sensor stream, sensor models, IMU simulator and start pose of a seeded forest flight."""
    streams = seed_streams("forest", seed)
    forest = make_forest(streams["forest"])
    rng = streams["sensors"]
    imu, camera = Imu(), Camera()
    sim = ImuSimulator(imu, rng)  # draws the true turn-on biases from rng
    return forest, rng, imu, camera, sim, np.array([0.0, -15.0, 0.0])


def _flown_filter(seconds: float = 6.0, seed: int = 2) -> BearingSlam:
    """A filter with landmarks and vehicle-landmark cross-covariances, from a short forest flight."""
    forest, rng, imu, camera, sim, pose = _flight_start(seed)
    slam = BearingSlam(np.array([*pose, SPEED, 0, 0, 0, 0]), vehicle_prior_covariance(imu, 0.1, 0.01, 0.1), imu, camera)
    for k in range(round(seconds / DT)):
        if k % 10 == 0:
            slam.update(*camera.measure(pose, forest.positions, rng))
        u2 = _turn(k * DT)
        slam.predict(*sim.measure(u2, unicycle_specific_force(SPEED, u2), DT), DT)
        pose = step(pose, u2, SPEED, DT)
    return slam


def _augmented(slam: BearingSlam):
    """Mean and covariance of ``[x_v, IMU noise, landmarks]`` (noise right after the vehicle)."""
    x, P, imu = slam.x, slam.P, slam.imu
    n = len(x)
    order = np.r_[0:8, n : n + 3, 8:n]
    mean = np.concatenate([x, np.zeros(3)])[order]
    cov = np.zeros((n + 3, n + 3))
    cov[:n, :n] = P
    cov[n:, n:] = np.diag([imu.gyro_sigma, imu.accel_sigma, imu.accel_sigma]) ** 2
    return mean, cov[np.ix_(order, order)]


def _process_noise(slam: BearingSlam) -> np.ndarray:
    imu = slam.imu
    q = np.zeros((8, 8))
    q[[5, 6, 7], [5, 6, 7]] = np.array([imu.accel_bias_walk, imu.accel_bias_walk, imu.gyro_bias_walk]) ** 2 * DT
    q[2, 2] = slam.heading_stabilising_noise**2 * DT
    return q


@pytest.mark.parametrize("n", [1, 2, 3, 5, 11, 13, 47, 208, 399])
def test_unscented_weights_are_filterpys_bit_for_bit(n):
    alpha = min(1.0, np.sqrt(SIGMA_SPREAD_SQ / n))
    points = MerweScaledSigmaPoints(n, alpha=alpha, beta=2.0, kappa=0.0)
    spread, w, gamma = _unscented_weights(n)
    assert spread == float(np.sqrt(alpha**2 * n))
    assert w == float(points.Wm[1])
    assert gamma == float(points.Wc[0] - points.Wm[0] - 1.0)


def test_predict_equals_the_unscented_transform_of_vehicle_and_full_state():
    slam = _flown_filter()
    assert len(slam.landmark_ids) >= 3
    mean, cov = _augmented(slam)
    gyro, accel = 0.2, np.array([0.1, 2.0])

    def f(sig):  # filterpy convention: one sigma point per row
        vehicle = propagate_vehicle(np.ascontiguousarray(sig[:, :11].T), gyro, accel, DT).T
        return np.hstack([vehicle, sig[:, 11:]])

    # vehicle block: the 11-dimensional unscented transform (filterpy sigma points and weights)
    points = MerweScaledSigmaPoints(11, alpha=np.sqrt(3 / 11), beta=2.0, kappa=0.0)
    sig = points.sigma_points(mean[:11], cov[:11, :11])
    ref_mean_v, ref_cov_v = unscented_transform(f(sig)[:, :8], points.Wm, points.Wc)
    # cross-covariances: the full-state transform (same sigma spread sqrt(3)) gives F P_vo exactly
    n = len(mean)
    full = MerweScaledSigmaPoints(n, alpha=np.sqrt(3 / n), beta=2.0, kappa=0.0)
    sig_full = full.sigma_points(mean, cov)
    ref_mean, ref_cov = unscented_transform(f(sig_full), full.Wm, full.Wc)
    slam.predict(gyro, accel, DT)
    P = slam.P
    assert slam.x[:8] == pytest.approx(ref_mean_v, abs=1e-10)
    assert P[:8, :8] == pytest.approx(ref_cov_v + _process_noise(slam), abs=1e-12)
    assert slam.x == pytest.approx(ref_mean, abs=1e-9)
    assert P[:8, 8:] == pytest.approx(ref_cov[:8, 8:], abs=1e-10)
    assert P[8:, 8:] == pytest.approx(ref_cov[8:, 8:], abs=1e-10)


def test_update_agrees_with_a_full_state_unscented_update_when_nearly_linear():
    rng = np.random.default_rng(8)
    slam = _known_vehicle([0.0, 0.0, 0.1], heading_sigma=0.01, imu=Imu())
    landmarks = np.array([[40.0, 10.0], [45.0, -20.0], [30.0, 5.0]])
    covs = np.array([np.diag([0.09, 0.04]), np.diag([0.04, 0.09]), np.eye(2) * 0.05])
    slam.add_landmark_priors([7, 8, 9], landmarks, covs)
    x, P = slam.x, slam.P  # prior map: no vehicle-landmark correlation
    z = bearing_sigmas(np.concatenate([x[:3], landmarks.ravel()])[:, None])[:, 0] + rng.normal(0, 0.01, 3)
    n = len(x)
    points = MerweScaledSigmaPoints(n, alpha=np.sqrt(3 / n), beta=2.0, kappa=0.0)
    sig = points.sigma_points(x, P)
    Z = np.array([bearing_sigmas(np.concatenate([s[:3], s[8:]])[:, None])[:, 0] for s in sig])
    z_mean, S = unscented_transform(Z, points.Wm, points.Wc, noise_cov=np.eye(3) * slam.camera.sigma**2)
    cross = (sig - x).T @ np.diag(points.Wc) @ (Z - z_mean)
    gain = cross @ np.linalg.inv(S)
    ref_x, ref_P = x + gain @ wrap_angle(z - z_mean), P - gain @ S @ gain.T
    slam.update([7, 8, 9], z)
    assert slam.consider_updates == 0 and slam.skipped == 0
    assert slam.x == pytest.approx(ref_x, abs=1e-5)
    change = np.abs(P - ref_P).max()
    assert np.abs(slam.P - ref_P).max() < 1e-3 * change


# --------------------------------------------------------------------------- closed forms
def test_heading_from_a_known_landmark_is_the_linear_kalman_update():
    """Bearing (eq. 4) is linear in psi: with only psi uncertain the update is exact."""
    sigma_psi, sigma = 0.05, Camera().sigma
    slam = _known_vehicle([0.0, 0.0, 0.2], heading_sigma=sigma_psi)
    slam.add_landmark_priors([3], [[30.0, 10.0]], [np.eye(2) * 1e-10])
    predicted = np.arctan2(10.0, 30.0) - 0.2
    var = sigma_psi**2
    psi = 0.2
    for z in predicted + np.array([0.02, -0.01, 0.015]):
        gain = var / (var + sigma**2)
        psi += gain * -(z - (np.arctan2(10.0, 30.0) - psi))  # z = atan2(..) - psi: H = -1
        var = var * sigma**2 / (var + sigma**2)
        slam.update([3], [z])
        assert slam.pose[2] == pytest.approx(psi, abs=1e-7)
        assert slam.P[2, 2] == pytest.approx(var, rel=1e-4)


def test_static_vehicle_maps_only_the_perpendicular_direction():
    """Repeated bearings from one known pose: information N / (d sigma)^2 across the line of sight only."""
    d, sigma0, n_obs, sigma = 40.0, 0.5, 20, Camera().sigma
    slam = _known_vehicle([0.0, 0.0, 0.0])
    beta = 0.3
    truth = d * np.array([np.cos(beta), np.sin(beta)])
    slam.add_landmark_priors([1], [truth], [np.eye(2) * sigma0**2])
    for _ in range(n_obs):
        slam.update([1], [beta])
    cov = slam.landmark_covariances()[0]
    along, across = np.array([np.cos(beta), np.sin(beta)]), np.array([-np.sin(beta), np.cos(beta)])
    assert across @ cov @ across == pytest.approx(1.0 / (1.0 / sigma0**2 + n_obs / (d * sigma) ** 2), rel=2e-2)
    assert along @ cov @ along == pytest.approx(sigma0**2, rel=2e-2)
    assert slam.landmark_positions()[0] == pytest.approx(truth, abs=1e-3)


def test_first_sight_initialisation_follows_the_inverse_bearing_model():
    r0, sigma_r, sigma_psi = 30.0, 3.0, 0.01  # sigma_r << r0: the UT misses E[rho^2 sin^2] cross moments otherwise
    slam = _known_vehicle([5.0, -3.0, 0.4], heading_sigma=sigma_psi, range_prior=(r0, sigma_r))
    z = -0.2
    assert slam.update([4], [z]).tolist() == [4]
    direction = 0.4 + z
    along, across = np.array([np.cos(direction), np.sin(direction)]), np.array([-np.sin(direction), np.cos(direction)])
    mean, cov = slam.landmark_positions()[0], slam.landmark_covariances()[0]
    assert (mean - [5.0, -3.0]) @ along == pytest.approx(r0 * (1 - 0.5 * (sigma_psi**2 + slam.camera.sigma**2)), rel=1e-4)
    assert along @ cov @ along == pytest.approx(sigma_r**2, rel=1e-3)
    angular = sigma_psi**2 + slam.camera.sigma**2
    assert across @ cov @ across == pytest.approx((r0**2 + sigma_r**2) * angular, rel=2e-2)
    # cross-covariance with the heading: d l / d psi = r0 * across
    assert slam.P[8:10, 2] == pytest.approx(r0 * sigma_psi**2 * across, rel=2e-2, abs=1e-9)
    np.linalg.cholesky(slam.P)


def test_detection_geometry_prior_for_a_tree_entering_the_range_circle():
    """Straight flight of s = 5 m between epochs: range uniform-in-area on [R - s, R]."""
    slam = _known_vehicle([0.0, 0.0, 0.0])
    slam.update([], [])
    for _ in range(10):
        slam.predict(0.0, [0.0, 0.0], DT)
    slam.update([1], [0.0])
    a, b = 45.0, 50.0
    mean = (b**3 - a**3) / 3 / ((b**2 - a**2) / 2)
    var = (b**4 - a**4) / 4 / ((b**2 - a**2) / 2) - mean**2
    rel = slam.landmark_positions()[0] - slam.pose[:2]
    assert rel[0] == pytest.approx(mean, abs=0.02)
    assert slam.p_rel()[0][0, 0] == pytest.approx(var, rel=2e-2)


def test_detection_geometry_prior_is_wide_for_a_tree_entering_the_field_of_view():
    slam = _known_vehicle([0.0, 0.0, 0.0])
    slam.update([], [])
    for _ in range(10):
        slam.predict(0.3, [0.0, SPEED * 0.3], DT)  # turn left by 0.15 rad
    edge = slam.camera.half_fov - 0.05  # previously at 0.97 rad: outside the field of view
    slam.update([2], [edge])
    along = np.array([np.cos(slam.pose[2] + edge), np.sin(slam.pose[2] + edge)])
    assert along @ slam.p_rel()[0] @ along > 5.0**2


# --------------------------------------------------------------------------- structure and health
def test_p_rel_is_the_relative_position_covariance():
    slam = _flown_filter()
    P = slam.P
    for k, landmark_id in enumerate(slam.landmark_ids):
        assert slam.index_of(landmark_id) == k
        i = 8 + 2 * k
        expected = P[:2, :2] + P[i : i + 2, i : i + 2] - P[:2, i : i + 2] - P[i : i + 2, :2]
        assert np.array_equal(slam.p_rel([landmark_id])[0], expected)
        assert np.array_equal(slam.landmark_covariances([landmark_id])[0], P[i : i + 2, i : i + 2])


def test_consider_update_leaves_the_vehicle_untouched():
    slam = _known_vehicle([0.0, 0.0, 0.0], heading_sigma=0.01)
    slam.add_landmark_priors([5], [[25.0, 3.0]], [np.eye(2) * 49.0])  # distance / sigma ~ 3.6: consider
    x_v, P_vv = slam.x[:8], slam.P[:8, :8]
    slam.update([5], [np.arctan2(3.0, 25.0) + 0.01])
    assert slam.consider_updates == 1 and slam.full_updates == 0
    assert np.array_equal(slam.x[:8], x_v) and np.array_equal(slam.P[:8, :8], P_vv)
    assert np.trace(slam.landmark_covariances()[0]) < 98.0
    np.linalg.cholesky(slam.P)


def test_a_wide_landmark_updates_the_vehicle_once_its_parallax_has_shrunk_it():
    """A landmark first seen with a wide range prior gets consider updates only (its ratio is
    below the gate), then full updates, which correct the vehicle, once flying past it has shrunk
    it: the gate is judged on the current covariance, not on the first-sight prior."""
    slam = _known_vehicle([0.0, 0.0, 0.0], range_prior=(35.0, 12.0), detection_geometry=False)
    tree, pose = np.array([40.0, 15.0]), np.array([0.0, 0.0, 0.0])
    kinds = []
    for epoch in range(6):  # straight flight along x: the bearing sweeps from 0.36 to 0.8 rad
        before = (slam.full_updates, slam.consider_updates)
        slam.update([0], [np.arctan2(tree[1] - pose[1], tree[0] - pose[0]) - pose[2]])
        kinds.append("full" if slam.full_updates > before[0] else "consider" if slam.consider_updates > before[1] else "-")
        for _ in range(10):
            slam.predict(0.0, np.zeros(2), DT)
            pose = step(pose, 0.0, SPEED, DT)
    assert kinds[0] == "-" and kinds[1] == "consider" and "full" in kinds, kinds
    assert kinds.index("full") > kinds.index("consider")


def test_covariance_stays_symmetric_positive_definite_over_a_flight():
    streams = seed_streams("forest", 1)
    forest = make_forest(streams["forest"])
    rng = streams["sensors"]
    imu, camera = Imu(), Camera()
    sim = ImuSimulator(imu, rng)
    pose = np.array([0.0, -15.0, 0.0])
    slam = BearingSlam(np.array([*pose, SPEED, 0, 0, 0, 0]), vehicle_prior_covariance(imu, 0.1, 0.01, 0.1), imu, camera, capacity=4)
    for k in range(round(20.0 / DT)):
        if k % 10 == 0:
            slam.update(*camera.measure(pose, forest.positions, rng))
            P = slam.P
            assert np.array_equal(P, P.T)
            np.linalg.cholesky(P)
        u2 = _turn(k * DT)
        slam.predict(*sim.measure(u2, unicycle_specific_force(SPEED, u2), DT), DT)
        pose = step(pose, u2, SPEED, DT)
    assert len(slam.landmark_ids) > 4  # capacity grew
    assert slam.repairs == 0


def test_an_indefinite_covariance_is_repaired_and_counted():
    slam = _flown_filter(seconds=2.0)
    slam._P[7, 7] = -1e-3  # corrupt the gyro-bias variance
    assert np.linalg.eigvalsh(slam.P).min() < 0.0
    slam.predict(0.0, [0.0, 0.0], DT)
    assert slam.repairs == 1
    np.linalg.cholesky(slam.P)


@pytest.mark.parametrize(
    "call",
    [
        lambda s: s.update([1, 2], [0.1]),
        lambda s: s.update([1, 1], [0.1, 0.2]),
        lambda s: s.update([1.5], [0.1]),
        lambda s: s.update([1], [np.nan]),
        lambda s: s.predict(0.0, [0.0], DT),
        lambda s: s.predict(0.0, [0.0, 0.0], 0.0),
        lambda s: s.index_of(99),
        lambda s: s.add_landmark_priors([0], [[1.0, 2.0]], [np.eye(2)]),
        lambda s: s.add_landmark_priors([7], [[1.0, 2.0]], [-np.eye(2)]),
    ],
)
def test_bad_input_raises_value_error(call):
    slam = _known_vehicle([0.0, 0.0, 0.0])
    slam.add_landmark_priors([0], [[10.0, 0.0]], [np.eye(2)])
    with pytest.raises(ValueError):
        call(slam)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"x0": np.zeros(7)},
        {"P0": -np.eye(8)},
        {"range_prior": (25.0, -1.0)},
        {"capacity": 0},
    ],
)
def test_bad_construction_raises_value_error(kwargs):
    args = {"x0": np.zeros(8), "P0": np.eye(8), "imu": Imu(), "camera": Camera()} | kwargs
    with pytest.raises(ValueError):
        BearingSlam(**args)


# --------------------------------------------------------------------------- Monte Carlo consistency
def _consistency_run(seed: int, duration: float = 60.0):
    """One 60 s forest flight; NEES of vehicle position and mean landmark NEES per vision epoch."""
    forest, rng, imu, camera, sim, pose = _flight_start(seed)
    P0 = vehicle_prior_covariance(imu, 0.1, 0.01, 0.1)
    x0 = np.array([*pose, SPEED, 0.0, 0.0, 0.0, 0.0])  # biases: truth ~ N(0, sigma0^2) in the simulator
    x0[:5] += np.sqrt(np.diag(P0)[:5]) * rng.standard_normal(5)
    slam = BearingSlam(x0, P0, imu, camera)
    position_nees, landmark_nees = [], []
    steps = round(duration / DT)
    for k in range(steps + 1):
        if k % 10 == 0:
            slam.update(*camera.measure(pose, forest.positions, rng))
            if len(slam.landmark_ids):
                e = pose[:2] - slam.pose[:2]
                position_nees.append(e @ np.linalg.solve(slam.P[:2, :2], e))
                el = forest.positions[slam.landmark_ids] - slam.landmark_positions()
                landmark_nees.append(np.mean(np.einsum("ki,kij,kj->k", el, np.linalg.inv(slam.landmark_covariances()), el)))
        if k == steps:
            break
        u2 = _turn(k * DT)
        slam.predict(*sim.measure(u2, unicycle_specific_force(SPEED, u2), DT), DT)
        pose = step(pose, u2, SPEED, DT)
    P = slam.P
    healthy = bool(np.all(np.isfinite(P)) and np.array_equal(P, P.T) and slam.repairs == 0)
    np.linalg.cholesky(P)
    return np.array(position_nees), np.array(landmark_nees), healthy


@pytest.mark.slow
def test_monte_carlo_nees_is_consistent():
    """40 seeded 60 s flights (forest, IMU and camera noise from seed_streams): the average NEES of
    vehicle position and of the landmarks (2 dof each) lies in the two-sided 95% chi-square
    interval for N runs, at the end of the flight and averaged over the vision epochs."""
    n_runs = 40
    runs = [_consistency_run(seed) for seed in range(n_runs)]
    assert all(healthy for _, _, healthy in runs)
    lo, hi = chi2.ppf([0.025, 0.975], 2 * n_runs) / n_runs
    final_position = np.mean([p[-1] for p, _, _ in runs])
    final_landmarks = np.mean([m[-1] for _, m, _ in runs])
    epoch_position = np.mean([p.mean() for p, _, _ in runs])
    epoch_landmarks = np.mean([m.mean() for _, m, _ in runs])
    for value in (final_position, final_landmarks, epoch_position, epoch_landmarks):
        assert lo <= value <= hi, (final_position, final_landmarks, epoch_position, epoch_landmarks, lo, hi)


def _reference_fuse(x, P, rows, bearings, sigma, landmarks_only):
    """The joint unscented bearing update written with numpy's linear algebra (sigma points over
    ``[x, y, psi, landmarks rows]``, statistical linearisation, then the full or Schmidt update)."""
    x, P = x.copy(), P.copy()
    k = len(rows)
    start = 8 + 2 * np.asarray(rows)
    sub = np.concatenate([np.arange(3), np.stack([start, start + 1], axis=1).ravel()])
    dim = len(sub)
    spread, w, gamma = _unscented_weights(dim)
    chol = np.linalg.cholesky(P[np.ix_(sub, sub)])
    sigmas = x[sub][:, None] + np.hstack([np.zeros((dim, 1)), spread * chol, -spread * chol])
    predicted = bearing_sigmas(sigmas)
    deviations = wrap_angle(predicted - predicted[:, :1])
    shift = w * deviations.sum(axis=1)
    slope = np.linalg.solve(chol.T, ((spread * w) * (deviations[:, 1 : dim + 1] - deviations[:, dim + 1 :])).T).T
    innovation_cov = w * deviations @ deviations.T + gamma * np.outer(shift, shift) + sigma**2 * np.eye(k)
    innovation = wrap_angle(bearings - (predicted[:, 0] + shift))
    cross = P[:, sub] @ slope.T
    if landmarks_only:
        lm = sub[3:]
        gain = np.linalg.solve(innovation_cov, cross[lm].T).T
        x[lm] += gain @ innovation
        updated = P[lm] - gain @ cross.T
        P[lm], P[:, lm] = updated, updated.T
        P[np.ix_(lm, lm)] = 0.5 * (updated[:, lm] + updated[:, lm].T)
        return x, P
    gain = cross @ np.linalg.inv(innovation_cov)
    x += gain @ innovation
    x[2] = wrap_angle(x[2])
    return x, P - gain @ cross.T


@pytest.mark.parametrize("landmarks_only", [False, True])
def test_compiled_fuse_is_the_unscented_update_written_with_numpy(landmarks_only: bool):
    slam = _flown_filter()
    rows = np.arange(len(slam.landmark_ids))[:4]
    x, P = slam.x, slam.P
    truth = bearing_sigmas(np.concatenate([x[:3], x[8:]])[:, None])[rows, 0]
    bearings = wrap_angle(truth + np.random.default_rng(3).normal(0.0, 0.01, len(rows)))
    expected_x, expected_P = _reference_fuse(x, P, rows, bearings, slam.camera.sigma, landmarks_only)
    slam._fuse(rows, bearings, landmarks_only)
    assert np.max(np.abs(slam.P - P)) > 1e-6  # the update did something
    assert slam.x == pytest.approx(expected_x, rel=1e-9, abs=1e-9)
    assert slam.P == pytest.approx(expected_P, rel=1e-8, abs=1e-10)
    assert np.array_equal(slam.P, slam.P.T)


def test_compiled_linearity_ratio_and_p_rel_are_their_numpy_forms():
    slam = _flown_filter()
    x, P = slam.x, slam.P
    rows = np.arange(len(slam.landmark_ids))
    start = 8 + 2 * rows
    p_po = P[:2][:, np.stack([start, start + 1], axis=1)].transpose(1, 0, 2)  # (L, 2, 2) P[0:2, l_i]
    p_oo = np.array([P[s : s + 2, s : s + 2] for s in start])
    assert np.array_equal(slam.p_rel(), P[:2, :2] + p_oo - p_po - np.swapaxes(p_po, 1, 2))
    d = x[8:].reshape(-1, 2) - x[:2]
    jac = np.zeros((len(rows), 2, 5))
    jac[:, 0, 0] = jac[:, 1, 1] = -1.0
    jac[:, 0, 3] = jac[:, 1, 4] = 1.0
    jac[:, 0, 2], jac[:, 1, 2] = d[:, 1], -d[:, 0]
    index = np.concatenate([np.tile(np.arange(3), (len(rows), 1)), np.stack([start, start + 1], axis=1)], axis=1)
    world = jac @ P[index[:, :, None], index[:, None, :]] @ np.swapaxes(jac, 1, 2)
    largest = np.linalg.eigvalsh(world)[:, -1]
    assert slam._linearity_ratio(rows) == pytest.approx(np.hypot(d[:, 0], d[:, 1]) / np.sqrt(largest), rel=1e-9)
