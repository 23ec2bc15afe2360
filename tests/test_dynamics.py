"""Unicycle of eq. 2 against closed-form motion."""

import numpy as np
import pytest

from arhc.sim.dynamics import rollout, sinc, step, wrap_angle


def test_sinc_at_zero_is_one():
    assert sinc(0.0) == 1.0  # eq. 3 prints 0: a typo
    assert sinc(np.pi / 2) == pytest.approx(2 / np.pi)


def test_straight_line():
    poses = rollout([1.0, 2.0, 0.3], np.zeros(7), speed=10.0, dt=0.5)
    n = np.arange(8)
    np.testing.assert_allclose(poses[:, 0], 1.0 + 5.0 * n * np.cos(0.3), atol=1e-12)
    np.testing.assert_allclose(poses[:, 1], 2.0 + 5.0 * n * np.sin(0.3), atol=1e-12)
    np.testing.assert_allclose(poses[:, 2], 0.3)


@pytest.mark.parametrize("omega", [0.2, -0.7, 1.0])
def test_constant_rate_arc_is_exact(omega):
    """Eq. 2 is the exact chord of a circular arc: compare with the circle x(t), y(t)."""
    v, dt, psi0 = 10.0, 0.5, 0.4
    poses = rollout([0.0, 0.0, psi0], np.full(20, omega), v, dt)
    t = dt * np.arange(21)
    radius = v / omega
    x = radius * (np.sin(psi0 + omega * t) - np.sin(psi0))
    y = -radius * (np.cos(psi0 + omega * t) - np.cos(psi0))
    np.testing.assert_allclose(poses[:, 0], x, atol=1e-9)
    np.testing.assert_allclose(poses[:, 1], y, atol=1e-9)
    np.testing.assert_allclose(poses[:, 2], psi0 + omega * t, atol=1e-12)


def test_batched_rollout_matches_stepping():
    rng = np.random.default_rng(1)
    u = rng.uniform(-1, 1, size=(5, 9))
    poses = rollout([3.0, -1.0, 2.0], u, 10.0, 0.5)
    for b in range(5):
        p = np.array([3.0, -1.0, 2.0])
        for k in range(9):
            p = step(p, u[b, k], 10.0, 0.5)
            np.testing.assert_allclose(poses[b, k + 1], p, atol=1e-10)


def test_wrap_angle():
    np.testing.assert_allclose(wrap_angle([np.pi + 0.1, -np.pi - 0.1, 0.2]), [-np.pi + 0.1, np.pi - 0.1, 0.2])


def test_one_pose_step_is_the_batched_step_bit_for_bit():
    """step() has a scalar fast path for one pose (the 20 Hz truth): same bits as the array path."""
    rng = np.random.default_rng(3)
    poses = np.column_stack([rng.uniform(-300, 300, 2000), rng.uniform(-300, 300, 2000), rng.uniform(-7, 7, 2000)])
    rates = rng.uniform(-1, 1, 2000)
    rates[::5], rates[1::5], rates[2::5] = 0.0, -0.0, rng.uniform(-1e-9, 1e-9, 400)
    for speed, dt in ((10.0, 0.05), (20.0, 0.5)):
        batched = step(poses, rates, speed, dt)
        one = np.array([step(p, float(u), speed, dt) for p, u in zip(poses, rates)])
        assert np.array_equal(one.view(np.int64), batched.view(np.int64))
