"""Fisher information (eqs. 23-33) against finite differences, Kalman filtering and closed forms."""

import numpy as np
import pytest

from arhc.sim.dynamics import rollout
from arhc.sim.information import (
    bearing_information,
    eta_a,
    eta_d,
    eta_e,
    fim_update,
    forest_information,
    in_view,
    initial_information,
    predicted_fim,
    predicted_information_trace,
)

SIGMA = 0.01


def _bearing(target, sensor):
    d = target - sensor
    return np.arctan2(d[1], d[0])


@pytest.mark.parametrize("rel", [(30.0, 40.0), (-12.0, 5.0), (0.0, -7.0), (250.0, -1.0)])
def test_bearing_information_is_fisher_information_of_atan2(rel):
    rel = np.array(rel)
    sensor = np.array([3.0, -2.0])
    target = sensor + rel
    h = 1e-6 * np.linalg.norm(rel)
    jac = np.array(
        [(_bearing(target + h * e, sensor) - _bearing(target - h * e, sensor)) / (2 * h) for e in np.eye(2)]
    )[None, :]
    expected = jac.T @ jac / SIGMA**2
    np.testing.assert_allclose(bearing_information(rel, SIGMA), expected, rtol=1e-6, atol=1e-12 * expected.max())


def test_bearing_information_trace_rank_and_null_vector():
    rng = np.random.default_rng(0)
    rel = rng.uniform(-60, 60, size=(5, 7, 2))
    info = bearing_information(rel, SIGMA)
    r2 = np.sum(rel**2, axis=-1)
    assert info.shape == (5, 7, 2, 2)
    np.testing.assert_allclose(np.trace(info, axis1=-2, axis2=-1), 1.0 / (r2 * SIGMA**2), rtol=1e-12)
    # Nothing is learnt along the line of sight ...
    np.testing.assert_allclose(info @ rel[..., None], 0.0, atol=1e-9)
    # ... and the whole trace across it.
    eig = np.linalg.eigvalsh(info)
    np.testing.assert_allclose(eig[..., 0], 0.0, atol=1e-9 * eig[..., 1].max())
    np.testing.assert_allclose(eig[..., 1], 1.0 / (r2 * SIGMA**2), rtol=1e-12)


def test_bearing_information_matches_trigonometric_form_of_eq32():
    rel = np.array([-20.0, 35.0])
    theta, r = np.arctan2(rel[1], rel[0]), np.hypot(*rel)
    s, c = np.sin(theta), np.cos(theta)
    expected = np.array([[s * s, -s * c], [-s * c, c * c]]) / (r**2 * SIGMA**2)
    np.testing.assert_allclose(bearing_information(rel, SIGMA), expected, rtol=1e-12)


def test_bearing_information_rejects_bad_input():
    with pytest.raises(ValueError, match="sigma"):
        bearing_information([1.0, 0.0], 0.0)
    with pytest.raises(ValueError, match="zero vector"):
        bearing_information([[1.0, 0.0], [0.0, 0.0]], SIGMA)
    with pytest.raises(ValueError, match="rel"):
        bearing_information([1.0, 2.0, 3.0], SIGMA)


def test_fim_update_static_target_is_a_sum_even_from_zero_prior():
    rng = np.random.default_rng(1)
    terms = bearing_information(rng.uniform(-50, 50, size=(20, 2)), SIGMA)
    info = np.zeros((2, 2))  # singular prior: no information yet
    for term in terms:
        info = fim_update(info, np.eye(2), np.zeros((2, 2)), term)
    np.testing.assert_allclose(info, terms.sum(axis=0), rtol=1e-12)


def _kalman_step(p, phi, gamma, q, h, r):
    """Covariance recursion of the Kalman filter in gain (Joseph) form."""
    p_pred = phi @ p @ phi.T + gamma @ q @ gamma.T
    gain = p_pred @ h.T @ np.linalg.inv(h @ p_pred @ h.T + r)
    i_kh = np.eye(len(p)) - gain @ h
    return i_kh @ p_pred @ i_kh.T + gain @ r @ gain.T


@pytest.mark.parametrize("gamma_given", [False, True])
def test_fim_update_is_inverse_kalman_covariance(gamma_given):
    dt = 0.5
    phi = np.array([[1.0, dt, 0.0], [0.0, 1.0, dt], [0.0, -0.1, 0.9]])
    if gamma_given:
        gamma = np.array([[0.5 * dt**2], [dt], [1.0]])
        q = np.array([[0.3]])
    else:
        gamma = np.eye(3)
        q = np.diag([0.01, 0.2, 0.05])
    h = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    r = np.diag([0.5, 0.1])
    p = np.diag([4.0, 1.0, 2.0])
    info = initial_information(p)  # eq. 28
    for _ in range(15):
        p = _kalman_step(p, phi, gamma, q, h, r)
        info = fim_update(info, phi, q, h.T @ np.linalg.inv(r) @ h, gamma if gamma_given else None)
        np.testing.assert_allclose(info, np.linalg.inv(p), rtol=1e-9)


def test_fim_update_batched_and_singular_prior_with_process_noise():
    phi = np.array([[1.0, 0.5], [0.0, 1.0]])
    q = np.diag([0.1, 0.2])
    i_z = np.diag([1.0, 0.0])
    # Zero prior information stays zero through the dynamics (A = 0), whatever Q.
    np.testing.assert_allclose(fim_update(np.zeros((2, 2)), phi, q, i_z), i_z, atol=1e-15)
    # Batched over leading axes equals one-by-one.
    rng = np.random.default_rng(2)
    a = rng.normal(size=(4, 2, 2))
    infos = a @ np.swapaxes(a, -1, -2) + np.eye(2)
    batched = fim_update(infos, phi, q, i_z)
    for info, result in zip(infos, batched):
        direct = np.linalg.inv(phi @ np.linalg.inv(info) @ phi.T + q) + i_z
        np.testing.assert_allclose(result, direct, rtol=1e-10)


def test_fim_update_rejects_mismatched_shapes():
    with pytest.raises(ValueError, match="gamma"):
        fim_update(np.eye(2), np.eye(2), np.eye(1), np.eye(2))
    with pytest.raises(ValueError, match="phi"):
        fim_update(np.eye(2), np.eye(3), np.eye(2), np.eye(2))
    with pytest.raises(ValueError, match="info_prev"):
        fim_update(np.ones(2), np.eye(2), np.eye(2), np.eye(2))


def test_criteria_on_diagonal_matrices():
    info = np.array([np.diag([2.0, 3.0, 5.0]), np.diag([7.0, 1.0, 4.0])])
    np.testing.assert_allclose(eta_d(info), [30.0, 28.0])
    np.testing.assert_allclose(eta_a(info), [10.0, 12.0])
    np.testing.assert_allclose(eta_e(info), [2.0, 1.0])
    # Invariant under rotation (a similarity transform).
    c, s = np.cos(0.7), np.sin(0.7)
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    rotated = rot @ info @ rot.T
    np.testing.assert_allclose(eta_d(rotated), [30.0, 28.0])
    np.testing.assert_allclose(eta_e(rotated), [2.0, 1.0])


def test_in_view_range_and_field_of_view():
    pose = np.array([0.0, 0.0, np.pi / 2])  # heading +y
    half_fov = np.deg2rad(50.0)
    targets = np.array(
        [
            [0.0, 49.0],  # ahead, in range
            [0.0, 51.0],  # ahead, out of range
            [49.0 * np.sin(np.deg2rad(49.0)), 49.0 * np.cos(np.deg2rad(49.0))],  # 49 deg off boresight
            [49.0 * np.sin(np.deg2rad(51.0)), 49.0 * np.cos(np.deg2rad(51.0))],  # 51 deg off boresight
            [0.0, -10.0],  # behind
            [0.0, 0.0],  # at the sensor: no bearing
        ]
    )
    np.testing.assert_array_equal(in_view(pose, targets, 50.0, half_fov), [True, False, True, False, False, False])
    np.testing.assert_array_equal(in_view(pose, targets, 50.0, None), [True, False, True, True, True, False])
    with pytest.raises(ValueError, match="half_fov"):
        in_view(pose, targets, 50.0, 4.0)
    with pytest.raises(ValueError, match="max_range"):
        in_view(pose, targets, -1.0, None)


def _eq32_by_loops(p_rel_inv, obstacles, path, max_range, half_fov):
    """Eq. 32 written out stage by stage with the paper's trigonometric form."""
    out = np.empty(path.shape[:-1] + (len(obstacles), 2, 2))
    for idx in np.ndindex(path.shape[:-2]):
        info = p_rel_inv.copy()
        for j, pose in enumerate(path[idx]):
            for i, obstacle in enumerate(obstacles):
                d = obstacle - pose[:2]
                r, theta = np.hypot(*d), np.arctan2(d[1], d[0])
                off = np.angle(np.exp(1j * (theta - pose[2])))
                if 0 < r <= max_range and (half_fov is None or abs(off) <= half_fov):
                    s, c = np.sin(theta), np.cos(theta)
                    info[i] += np.array([[s * s, -s * c], [-s * c, c * c]]) / (r**2 * SIGMA**2)
            out[idx + (j,)] = info
    return out


@pytest.fixture
def planning_problem():
    rng = np.random.default_rng(3)
    obstacles = rng.uniform([0.0, -40.0], [80.0, 40.0], size=(12, 2))
    a = rng.normal(size=(12, 2, 2))
    p_rel_inv = a @ np.swapaxes(a, -1, -2) * 0.01 + 0.01 * np.eye(2)
    turn_rates = rng.uniform(-1.0, 1.0, size=(3, 4, 10))
    path = rollout(np.array([0.0, 0.0, 0.2]), turn_rates, 10.0, 0.5)[..., 1:, :]
    return p_rel_inv, obstacles, path


@pytest.mark.parametrize("half_fov", [np.deg2rad(50.0), None])
def test_predicted_fim_matches_eq32_loops_and_trace_form(planning_problem, half_fov):
    p_rel_inv, obstacles, path = planning_problem
    full = predicted_fim(p_rel_inv, obstacles, path, SIGMA, 50.0, half_fov)
    assert full.shape == (3, 4, 10, 12, 2, 2)
    np.testing.assert_allclose(full, _eq32_by_loops(p_rel_inv, obstacles, path, 50.0, half_fov), rtol=1e-12)
    trace = predicted_information_trace(p_rel_inv, obstacles, path, SIGMA, 50.0, half_fov)
    np.testing.assert_allclose(trace, np.trace(full, axis1=-2, axis2=-1), rtol=1e-12)
    np.testing.assert_allclose(
        forest_information(p_rel_inv, obstacles, path, SIGMA, 50.0, half_fov), trace.sum(axis=-1), rtol=1e-12
    )
    # The problem must exercise both branches of the mask.
    seen = in_view(path[..., :, None, :], obstacles, 50.0, half_fov)
    assert seen.any() and not seen.all()


def test_predicted_fim_adds_nothing_out_of_range_or_view():
    p_rel_inv = np.array([np.eye(2) * 0.02, np.eye(2) * 0.03, np.eye(2) * 0.04])
    obstacles = np.array([[20.0, 0.0], [200.0, 0.0], [-20.0, 0.0]])  # ahead; too far; behind
    path = np.array([[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]])  # heading +x
    full = predicted_fim(p_rel_inv, obstacles, path, SIGMA, 50.0, np.deg2rad(50.0))
    np.testing.assert_allclose(full[0, :, 1:], np.broadcast_to(p_rel_inv[1:], (2, 2, 2, 2)))
    increment = full[0, 1, 0] - full[0, 0, 0]
    np.testing.assert_allclose(increment, bearing_information(obstacles[0] - path[0, 1, :2], SIGMA))
    # With a 360 deg field of view the obstacle behind is seen, the far one still not.
    trace = predicted_information_trace(p_rel_inv, obstacles, path, SIGMA, 50.0, None)
    np.testing.assert_allclose(trace[0, :, 1], 0.06)
    np.testing.assert_allclose(trace[0, 0, 2], 0.08 + 1.0 / (20.0**2 * SIGMA**2))


def test_predicted_information_rejects_bad_shapes(planning_problem):
    p_rel_inv, obstacles, path = planning_problem
    with pytest.raises(ValueError, match="obstacles"):
        predicted_information_trace(p_rel_inv, obstacles[:-1], path, SIGMA, 50.0, None)
    with pytest.raises(ValueError, match="path"):
        predicted_fim(p_rel_inv, obstacles, path[..., :2], SIGMA, 50.0, None)
    with pytest.raises(ValueError, match="p_rel_inv"):
        forest_information(p_rel_inv[..., 0], obstacles, path, SIGMA, 50.0, None)


def test_position_information_traces_are_the_traces_of_the_inverses():
    from arhc.sim.information import position_information_traces

    a = np.random.default_rng(4).normal(size=(50, 2, 2))
    p_rel = a @ np.swapaxes(a, 1, 2) + 0.1 * np.eye(2)
    expected = np.trace(np.linalg.inv(p_rel), axis1=1, axis2=2)
    assert np.allclose(position_information_traces(p_rel), expected, rtol=1e-10)
