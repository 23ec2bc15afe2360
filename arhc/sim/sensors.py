"""Sensor models: the bearing camera (paper eq. 4, Sec. V) and a small-UAV MEMS IMU.

Models only: what each sensor measures and how it is corrupted.  The estimator that fuses them
lives in ``arhc.sim.slam``; the loop that samples them at 20 Hz / 2 Hz lives in the simulation.

The truth vehicle is the planar unicycle of eq. 2 flying at constant speed ``u`` and turn rate
``r``: its body-frame velocity is ``[u, 0]`` and its body-frame specific force is ``[0, u*r]``
(centripetal acceleration; no gravity in the plane), see :func:`unicycle_specific_force`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from arhc.sim.dynamics import wrap_angle


def _pose_array(pose: ArrayLike) -> NDArray[np.float64]:
    pose = np.asarray(pose, dtype=float)
    if pose.shape != (3,):
        raise ValueError(f"pose must have shape (3,) [x, y, psi], got {pose.shape}")
    return pose


def _points_array(points: ArrayLike) -> NDArray[np.float64]:
    points = np.asarray(points, dtype=float)
    if points.ndim != 2 or points.shape[1] != 2:
        raise ValueError(f"points must have shape (M, 2), got {points.shape}")
    return points


@dataclass(frozen=True)
class Camera:
    """Monocular camera giving bearings to trees (paper Sec. V: 50 m, 100 deg FOV, 0.01 rad, 2 Hz).

    Every mission sets ``sigma`` from its scenario parameter ``bearing_sigma_rad`` (the paper's
    "variance is sigma_v = 0.01 rad" read two ways, ``arhc.missions.BEARING_SIGMA``).

    Attributes
    ----------
    max_range : detection range ``r_sense`` [m].
    half_fov : half field of view about the heading [rad]; ``None`` means 360 deg.
    sigma : standard deviation of the white bearing noise ``v_k`` of eq. 4 [rad].
    rate_hz : vision rate [Hz] (the simulation samples the camera at this rate).
    """

    max_range: float = 50.0
    half_fov: float | None = float(np.radians(50.0))
    sigma: float = 0.01
    rate_hz: float = 2.0

    def __post_init__(self) -> None:
        if not self.max_range > 0.0:
            raise ValueError(f"max_range must be > 0, got {self.max_range}")
        if self.half_fov is not None and not 0.0 < self.half_fov <= np.pi:
            raise ValueError(f"half_fov must be in (0, pi] or None, got {self.half_fov}")
        if not self.sigma > 0.0:
            raise ValueError(f"sigma must be > 0, got {self.sigma}")
        if not self.rate_hz > 0.0:
            raise ValueError(f"rate_hz must be > 0, got {self.rate_hz}")

    def bearings(self, pose: ArrayLike, points: ArrayLike) -> NDArray[np.float64]:
        """Noise-free bearings ``(M,)`` of points ``(M, 2)`` from ``pose`` (eq. 4), in ``[-pi, pi)``.

        ``atan2`` replaces the printed ``arctan`` so that targets behind the camera get the right
        quadrant; the result is relative to the heading ``psi``.
        """
        pose = _pose_array(pose)
        points = _points_array(points)
        return wrap_angle(np.arctan2(points[:, 1] - pose[1], points[:, 0] - pose[0]) - pose[2])

    def visible(self, pose: ArrayLike, points: ArrayLike) -> NDArray[np.bool_]:
        """Which points ``(M, 2)`` are within range and field of view of ``pose`` (bool ``(M,)``)."""
        pose = _pose_array(pose)
        points = _points_array(points)
        distance = np.hypot(points[:, 0] - pose[0], points[:, 1] - pose[1])
        seen = (distance > 0.0) & (distance <= self.max_range)
        if self.half_fov is not None:
            seen &= np.abs(self.bearings(pose, points)) <= self.half_fov
        return seen

    def measure(
        self, pose: ArrayLike, points: ArrayLike, rng: np.random.Generator
    ) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
        """Noisy bearings of the visible points with their indices (known data association).

        Returns
        -------
        ids : (K,) indices into ``points`` of the visible points, ascending.
        bearings : (K,) ``bearing + N(0, sigma^2)`` wrapped to ``[-pi, pi)`` (eq. 4).
        """
        ids = np.flatnonzero(self.visible(pose, points))
        clean = self.bearings(pose, np.asarray(points, dtype=float)[ids].reshape(-1, 2))
        return ids, wrap_angle(clean + self.sigma * rng.standard_normal(len(ids)))


@dataclass(frozen=True)
class Imu:
    """Planar MEMS IMU of a small UAV: one gyro (yaw rate) and two accelerometers (body x, y).

    The paper gives only the 20 Hz rate; the noise figures are those of a typical small-UAV MEMS
    unit (e.g. an ADIS16405-class device), with turn-on biases left after the usual stationary
    pre-flight calibration (in this planar model the horizontal accelerometers see no gravity,
    so they calibrate at rest like the gyro).  They are assumptions of this reproduction.

    Attributes
    ----------
    rate_hz : sample rate [Hz] (paper: 20 Hz).
    gyro_sigma : white noise of one gyro sample at ``rate_hz`` [rad/s]; 0.003 rad/s (0.17 deg/s,
        an angle random walk of ~0.04 deg/s/sqrt(Hz)).
    accel_sigma : white noise of one accelerometer sample at ``rate_hz`` [m/s^2]; 0.02 m/s^2
        (~2 mg, ~0.45 mg/sqrt(Hz)).
    gyro_bias_walk : gyro bias random walk [rad/s/sqrt(s)]; 1e-4 (the bias wanders by
        ~8e-4 rad/s = 0.04 deg/s over a 60 s flight; pessimistic for this class).
    accel_bias_walk : accelerometer bias random walk [m/s^2/sqrt(s)]; 1e-3 (~0.8 mg per minute).
    gyro_bias_sigma0 : standard deviation of the gyro bias at take-off [rad/s]; 0.001
        (0.06 deg/s, after the stationary calibration).
    accel_bias_sigma0 : standard deviation of the accelerometer biases at take-off [m/s^2];
        0.005 (0.5 mg, after the stationary calibration).
    """

    rate_hz: float = 20.0
    gyro_sigma: float = 0.003
    accel_sigma: float = 0.02
    gyro_bias_walk: float = 1e-4
    accel_bias_walk: float = 1e-3
    gyro_bias_sigma0: float = 0.001
    accel_bias_sigma0: float = 0.005

    def __post_init__(self) -> None:
        for name in ("rate_hz", "gyro_sigma", "accel_sigma"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        for name in ("gyro_bias_walk", "accel_bias_walk", "gyro_bias_sigma0", "accel_bias_sigma0"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"{name} must be >= 0, got {getattr(self, name)}")


def unicycle_specific_force(speed: float, turn_rate: float) -> NDArray[np.float64]:
    """True body-frame specific force ``[0, u*r]`` [m/s^2] of the constant-speed unicycle."""
    return np.array([0.0, speed * turn_rate])


class ImuSimulator:
    """Biased, noisy IMU samples of the truth vehicle.

    Holds the true biases ``bias = [b_g, b_ax, b_ay]``: drawn from ``N(0, sigma0^2)`` at
    construction, then random walks.
    """

    def __init__(self, imu: Imu, rng: np.random.Generator) -> None:
        self.imu = imu
        self._rng = rng
        gyro_bias = imu.gyro_bias_sigma0 * rng.standard_normal()
        self.bias = np.array([gyro_bias, *(imu.accel_bias_sigma0 * rng.standard_normal(2))])

    @property
    def gyro_bias(self) -> float:
        """Current true gyro bias [rad/s]."""
        return float(self.bias[0])

    @property
    def accel_bias(self) -> NDArray[np.float64]:
        """Current true accelerometer biases ``(2,)`` [m/s^2] (a copy)."""
        return self.bias[1:].copy()

    def constants(self, dt: float) -> tuple[float, float, float, float]:
        """``(gyro_sigma, accel_sigma, gyro walk, accel walk)`` of :func:`imu_sample` for samples ``dt`` apart."""
        imu, root_dt = self.imu, np.sqrt(dt)
        return imu.gyro_sigma, imu.accel_sigma, imu.gyro_bias_walk * root_dt, imu.accel_bias_walk * root_dt

    def measure(self, turn_rate: float, body_accel: ArrayLike, dt: float) -> tuple[float, NDArray[np.float64]]:
        """One sample: ``gyro = r + b_g + n_g``, ``accel = a + b_a + n_a``; then the biases walk over ``dt``.

        Parameters
        ----------
        turn_rate : true yaw rate ``r`` [rad/s] over the coming sample interval.
        body_accel : true body-frame specific force ``(2,)`` [m/s^2].
        dt : sample interval [s] (``1 / imu.rate_hz`` in the simulation), used for the bias walk.
        """
        if not dt > 0.0:
            raise ValueError(f"dt must be > 0, got {dt}")
        body_accel = np.asarray(body_accel, dtype=float)
        if body_accel.shape != (2,):
            raise ValueError(f"body_accel must have shape (2,), got {body_accel.shape}")
        noise = self._rng.standard_normal(6)
        gyro, accel_x, accel_y = imu_sample(float(turn_rate), body_accel[0], body_accel[1], self.bias, *self.constants(dt), noise)
        return gyro, np.array([accel_x, accel_y])


@numba.njit(cache=True)
def imu_sample(turn_rate, accel_x, accel_y, bias, gyro_sigma, accel_sigma, gyro_walk, accel_walk, noise):
    """One IMU sample ``(gyro, accel_x, accel_y)`` from six standard normals ``noise``; walks ``bias`` in place.

    ``gyro = r + b_g + sigma_g n_0``, ``accel = a + b_a + sigma_a n_{1:3}``, then
    ``b += walk sqrt(dt) n_{3:6}`` (``gyro_walk``, ``accel_walk`` are the walks times ``sqrt(dt)``).
    """
    gyro = turn_rate + bias[0] + gyro_sigma * noise[0]
    accel_x = accel_x + bias[1] + accel_sigma * noise[1]
    accel_y = accel_y + bias[2] + accel_sigma * noise[2]
    bias[0] += gyro_walk * noise[3]
    bias[1] += accel_walk * noise[4]
    bias[2] += accel_walk * noise[5]
    return gyro, accel_x, accel_y
