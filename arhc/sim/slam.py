"""Bearings-only UKF SLAM driven by the IMU (paper Sec. II, eqs. 1 and 4; docs/readings.md#slam-estimator).

State (eq. 1): ``x = [x_v, x_o]`` with the 2D vehicle state

    x_v = [x, y, psi, u, v, b_ax, b_ay, b_g]

(inertial position, heading, body-frame velocity, accelerometer and gyro biases; the paper's
3D-derived estimator had 10 vehicle states) followed by the inertial landmark positions
``x_o = [x_1, y_1, x_2, y_2, ...]``.

Process model (IMU at 20 Hz, zero-order hold over ``dt``), with ``r = gyro - b_g - n_g`` and
``a = accel - b_a - n_a``::

    psi_dot = r,   u_dot = a_x + r v,   v_dot = a_y - r u,   p_dot = R(psi) [u, v],
    biases: random walks,   landmarks: static.

With ``r`` and ``a`` constant over the step it is integrated exactly: the inertial velocity
``V = R(psi) [u, v]`` gains ``R(psi) a``, so ``V1 = V0 + A dt E1(r dt)`` and
``p1 = p0 + V0 dt + A dt^2 E2(r dt)`` with ``E1(t) = (e^{it} - 1)/(it)`` and
``E2(t) = (1 + it - e^{it})/t^2`` in complex notation.  For the unicycle truth this is eq. 2.
The filter uses the IMU's true noise figures, plus a documented heading stabilising noise
(item 4 below).

Scalable unscented filter (docs/performance.md#performance-targets: <= 3 ms CPU per simulated second with 100 landmarks):

* **predict** — sigma points over the vehicle block and the IMU white noise only (landmarks are
  static); the vehicle-landmark cross-covariance goes through the statistical linearisation
  ``F = P_{f x} P_vv^{-1}`` (``P_vo <- F P_vo``), which equals the full-state unscented
  transform exactly.  The 23-point transform runs in one compiled (numba) kernel.
* **update** — sigma points over ``s = [x, y, psi, visible landmarks]`` only; the
  cross-covariance of the whole state with the bearings is the Gaussian regression
  ``P_{x s} P_ss^{-1} P_sz``; then one rank-K update of ``P``.  All but that rank-K update (BLAS,
  ``O(K n^2)``) run in one compiled kernel, as do the linearity gate and ``P_rel``.
* **landmark initialisation** — unscented transform of the inverse bearing model
  ``l = p + rho [cos(psi + z - v), sin(psi + z - v)]`` over ``[pose, v, rho]`` with a Gaussian
  range prior ``rho ~ N(r0, sigma_r^2)``; the cross-covariance with the rest of the state by
  regression on the pose.  The first-sight bearing initialises and is not fused again.

Consistency (measured by the Monte Carlo NEES tests in ``tests/test_slam.py`` and, in the closed
loop, ``tests/test_consistency.py``) needs four
choices beyond the plain UKF, all about the Gaussian linearisation of eq. 4 in Cartesian
landmark coordinates, which breaks down when a landmark's relative-position uncertainty is not
small against its distance (a long range uncertainty at first sight, or a close pass):

1. **Range prior from the detection geometry.**  A tree first seen now was invisible at the
   previous vision epoch, so its range is restricted to where it was then out of range or out
   of the field of view (mostly a 5 m band just inside ``r_sense``, see
   :meth:`BearingSlam._first_sight_ranges`); ``range_prior`` covers the first epoch.
2. **Linearity gate.**  With ``ratio = distance / sigma_max`` (largest standard deviation of the
   body-frame relative position, :meth:`BearingSlam._linearity_ratio`) a bearing is fused into
   the whole state only if ``ratio > FULL_UPDATE_RATIO``; if ``MIN_UPDATE_RATIO < ratio <=
   FULL_UPDATE_RATIO`` it updates its landmark only (Schmidt "consider" update: the vehicle and
   the rest of the map keep their estimates, cross-covariances stay exact); below it is skipped.
3. **Landmarks graduate.**  A landmark initialised with a wide range prior (a Gaussian prior,
   or a tree entering through the edge of the field of view) gets consider updates while its
   ratio is low and full updates once its own parallax has shrunk it past the gate: the gate is
   judged on the current covariance at every epoch.  (An earlier version kept such landmarks
   map-only for life; with a wide first-sight prior every landmark was then map-only, no bearing
   ever corrected the vehicle, and it dead-reckoned out of the forest: docs/readings.md#slam-estimator.)
4. **Heading stabilising noise** ``HEADING_STABILISING_NOISE`` (a heading random walk of
   0.002 rad/sqrt(s), three times the gyro's angle random walk): what linearisation errors
   still leak into the unobservable global heading made heading and position NEES ~20% high
   without it.

Sigma points use the scaled unscented transform (van der Merwe) with ``beta = 2`` and
``alpha = sqrt(3/n)``, a spread of ``sqrt(3)`` standard deviations along each axis whatever
the dimension (the Gaussian kurtosis), so sigma points of an elongated landmark do not jump
behind the camera when many landmarks are in view.  With ``beta >= alpha^2`` the resulting
covariances are positive semi-definite by construction.
"""

from __future__ import annotations

from functools import lru_cache

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from arhc.sim.dynamics import wrap_angle
from arhc.sim.sensors import Camera, Imu

VEHICLE_STATES = ("x", "y", "psi", "u", "v", "b_ax", "b_ay", "b_g")
N_VEHICLE = len(VEHICLE_STATES)
N_IMU_NOISE = 3  # gyro, accel-x, accel-y white noise, augmented into the predict sigma points
SIGMA_SPREAD_SQ = 3.0  # squared sigma-point spread in standard deviations (Gaussian kurtosis)
# distance / sigma_max(relative position) above which a bearing updates everything: the sigma
# points (+-sqrt(3) sigma_max) then stay within +-25 deg of the central bearing, where atan2 is
# within 7 % of linear.  10 (+-10 deg) starved the vehicle of updates whenever landmarks or the
# vehicle itself were uncertain (sigma 0.1 rad: a new tree at 50 m has sigma 5 m across, ratio 10),
# a state the vehicle never left (P_rel grows with P_pp); closed-loop NEES: tests/test_consistency.py
FULL_UPDATE_RATIO = 4.0
MIN_UPDATE_RATIO = 2.0  # below it a bearing is skipped (sigma points would straddle the camera)
HEADING_STABILISING_NOISE = 0.002  # [rad/sqrt(s)] heading random walk covering linearisation errors
RANGE_GRID = 200  # candidate ranges for the first-sight range prior


@lru_cache(maxsize=None)
def _unscented_weights(n: int) -> tuple[float, float, float]:
    """Scaled-UT constants for dimension ``n``: spread ``c``, weight ``w`` of the non-central points, ``gamma``.

    Covariances are written about the central sigma point, ``P = sum_j w dZ_j dZ_j^T +
    gamma (zbar - Z_0)(zbar - Z_0)^T`` with ``gamma = beta - alpha^2``, which is algebraically
    the scaled UT's ``sum_j Wc_j (Z_j - zbar)(Z_j - zbar)^T``.
    """
    alpha = min(1.0, np.sqrt(SIGMA_SPREAD_SQ / n))
    beta, kappa = 2.0, 0.0
    # filterpy's MerweScaledSigmaPoints weights, operation for operation (tests/test_slam.py
    # compares); not imported, as filterpy imports scipy.stats (~0.3 s per process).
    lambda_ = alpha**2 * (n + kappa) - n
    wm_0 = lambda_ / (n + lambda_)
    wc_0 = lambda_ / (n + lambda_) + (1 - alpha**2 + beta)
    spread = float(np.sqrt(alpha**2 * (n + kappa)))
    return spread, float(0.5 / (n + lambda_)), float(wc_0 - wm_0 - 1.0)


def _sigma_offsets(chol: NDArray[np.float64], spread: float) -> NDArray[np.float64]:
    """Offsets ``(n, 2n + 1)`` of the symmetric sigma set ``[0, +c L, -c L]``."""
    n = chol.shape[0]
    offsets = np.empty((n, 2 * n + 1))
    offsets[:, 0] = 0.0
    np.multiply(chol, spread, out=offsets[:, 1 : n + 1])
    np.negative(offsets[:, 1 : n + 1], out=offsets[:, n + 1 :])
    return offsets


@numba.njit(cache=True)
def _step_vehicle(state: NDArray[np.float64], gyro: float, accel_x: float, accel_y: float, dt: float, out: NDArray[np.float64]) -> None:
    """One exact zero-order-hold step of ``state = [x_v (8), n_g, n_ax, n_ay]`` into ``out`` (8,)."""
    theta = (gyro - state[7] - state[8]) * dt
    half = 0.5 * theta
    if abs(half) < 1e-4:
        half_sinc = 1.0 - half * half / 6.0
    else:
        half_sinc = np.sin(half) / half
    if abs(theta) < 1e-3:
        e2_imag = theta / 6.0 - theta**3 / 120.0  # (theta - sin theta) / theta^2
    else:
        e2_imag = (theta - np.sin(theta)) / (theta * theta)
    e1 = complex(np.cos(half), np.sin(half)) * half_sinc
    e2 = complex(0.5 * half_sinc * half_sinc, e2_imag)
    heading = complex(np.cos(state[2]), np.sin(state[2]))
    velocity = heading * complex(state[3], state[4])
    force = heading * complex(accel_x - state[5] - state[9], accel_y - state[6] - state[10])
    position = complex(state[0], state[1]) + velocity * dt + force * (dt * dt) * e2
    psi_next = state[2] + theta
    body = (velocity + force * dt * e1) * complex(np.cos(psi_next), -np.sin(psi_next))
    out[0], out[1], out[2] = position.real, position.imag, psi_next
    out[3], out[4] = body.real, body.imag
    out[5], out[6], out[7] = state[5], state[6], state[7]


@numba.njit(cache=True)
def propagate_vehicle(sigmas: NDArray[np.float64], gyro: float, accel: NDArray[np.float64], dt: float) -> NDArray[np.float64]:
    """Exact zero-order-hold step of the IMU-driven vehicle model for the columns of ``sigmas``.

    Parameters
    ----------
    sigmas : (8 + 3, S) vehicle states followed by gyro, accel-x, accel-y white noise.
    gyro, accel : IMU sample (rate [rad/s], specific force ``(2,)`` [m/s^2]) held over ``dt``.
    dt : step [s].

    Returns
    -------
    (8, S) vehicle states after ``dt`` (biases unchanged: their random walk is additive).
    """
    out = np.empty((N_VEHICLE, sigmas.shape[1]))
    column = np.empty(N_VEHICLE)
    for j in range(sigmas.shape[1]):
        _step_vehicle(sigmas[:, j].copy(), gyro, accel[0], accel[1], dt, column)
        out[:, j] = column
    return out


@numba.njit(cache=True)
def _vehicle_transform(
    mean: NDArray[np.float64], chol: NDArray[np.float64], gyro: float, accel: NDArray[np.float64], dt: float,
    spread: float, w: float, gamma: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Unscented transform of the vehicle step: predicted mean, covariance and ``F = P_fx P_vv^-1``.

    ``mean`` (11,) and lower-triangular ``chol`` (11, 11) describe ``[x_v, IMU noise]``; the
    symmetric sigma set is ``mean +- spread * chol[:, j]``.  Covariances are written about
    the central point (see :func:`_unscented_weights`); ``F = c w (f(+) - f(-)) L_v^-1``.
    """
    dim = mean.shape[0]
    sigmas = np.empty((dim, 2 * dim + 1))
    for j in range(2 * dim + 1):
        sigmas[:, j] = mean
    for j in range(dim):
        for i in range(dim):
            sigmas[i, 1 + j] += spread * chol[i, j]
            sigmas[i, 1 + dim + j] -= spread * chol[i, j]
    f = propagate_vehicle(sigmas, gyro, accel, dt)
    nv = f.shape[0]
    dev = np.empty_like(f)
    for j in range(2 * dim + 1):
        dev[:, j] = f[:, j] - f[:, 0]
    shift = w * dev[:, 1:].sum(axis=1)
    cov = w * (dev @ dev.T) + gamma * np.outer(shift, shift)
    difference = (spread * w) * (f[:, 1 : nv + 1] - f[:, dim + 1 : dim + nv + 1])
    # F L_v = difference, L_v lower triangular: back-substitute row by row
    transition = np.empty((nv, nv))
    for r in range(nv):
        for c in range(nv - 1, -1, -1):
            acc = difference[r, c]
            for k in range(c + 1, nv):
                acc -= transition[r, k] * chol[k, c]
            transition[r, c] = acc / chol[c, c]
    return f[:, 0] + shift, cov, transition


@numba.njit(cache=True)
def _wrap(angle):
    """``dynamics.wrap_angle`` on a scalar."""
    return (angle + np.pi) % (2.0 * np.pi) - np.pi


@numba.njit(cache=True)
def _lower_cholesky(block, out):
    """Lower Cholesky factor of ``block`` into ``out``; False if ``block`` is not positive definite."""
    m = block.shape[0]
    out[:, :] = 0.0
    for j in range(m):
        acc = block[j, j]
        for k in range(j):
            acc -= out[j, k] * out[j, k]
        if not acc > 0.0:
            return False
        out[j, j] = np.sqrt(acc)
        for i in range(j + 1, m):
            acc = block[i, j]
            for k in range(j):
                acc -= out[i, k] * out[j, k]
            out[i, j] = acc / out[j, j]
    return True


@numba.njit(cache=True)
def predict_in_place(x, P, n, mean, chol, motion, spread, w, gamma, process_var, gyro, accel_x, accel_y, dt):
    """One :meth:`BearingSlam.predict` on the state arrays, in place: the Cholesky factor of
    ``P_vv`` into ``chol[:8, :8]`` (whose lower-right block holds the IMU noise), the unscented
    transform of the vehicle step, the process noise ``process_var`` (per state, for this step),
    the vehicle block and the cross-covariance ``F P_vo``; ``motion`` accumulates the estimated
    displacement and heading change.  Returns False, with ``x`` and ``P`` unchanged, if ``P_vv`` is
    not positive definite."""
    nv = N_VEHICLE
    if not _lower_cholesky(P[:nv, :nv], chol[:nv, :nv]):
        return False
    mean[:nv] = x[:nv]
    accel = np.array([accel_x, accel_y])
    predicted, cov, transition = _vehicle_transform(mean, chol, gyro, accel, dt, spread, w, gamma)
    motion[0] += predicted[0] - x[0]
    motion[1] += predicted[1] - x[1]
    motion[2] += predicted[2] - x[2]
    x[:nv] = predicted
    x[2] = _wrap(predicted[2])
    for i in range(nv):
        cov[i, i] += process_var[i]
    for i in range(nv):
        for j in range(nv):
            P[i, j] = 0.5 * (cov[i, j] + cov[j, i])
    block = np.empty(nv)
    for c in range(nv, n):  # F P_vo, column by column of the landmarks' cross-covariance
        for k in range(nv):
            block[k] = P[k, c]
        for r in range(nv):
            acc = 0.0
            for k in range(nv):
                acc += transition[r, k] * block[k]
            P[r, c] = acc
            P[c, r] = acc
    return True


@numba.njit(cache=True)
def _right_solve_lower_transpose(rhs, lower):
    """``rhs L^-T`` ``(R, m)`` for lower-triangular ``L`` (``X L^T = rhs``, forward substitution per row)."""
    rows, m = rhs.shape
    out = np.empty((rows, m))
    for r in range(rows):
        for c in range(m):
            acc = rhs[r, c]
            for k in range(c):
                acc -= out[r, k] * lower[c, k]
            out[r, c] = acc / lower[c, c]
    return out


@numba.njit(cache=True)
def _right_solve_lower(rhs, lower):
    """``rhs L^-1`` ``(R, m)`` for lower-triangular ``L`` (``X L = rhs``, back substitution per row)."""
    rows, m = rhs.shape
    out = np.empty((rows, m))
    for r in range(rows):
        for c in range(m - 1, -1, -1):
            acc = rhs[r, c]
            for k in range(c + 1, m):
                acc -= out[r, k] * lower[k, c]
            out[r, c] = acc / lower[c, c]
    return out


@numba.njit(cache=True)
def _linearity_ratios(x, P, rows):
    """:meth:`BearingSlam._linearity_ratio` of each landmark row: ``|l - p| / sigma_max`` of ``Cov(q)``."""
    out = np.empty(rows.shape[0])
    index = np.empty(5, np.int64)
    jac = np.zeros((2, 5))
    for m in range(rows.shape[0]):
        start = N_VEHICLE + 2 * rows[m]
        dx, dy = x[start] - x[0], x[start + 1] - x[1]
        index[0], index[1], index[2], index[3], index[4] = 0, 1, 2, start, start + 1
        jac[0, 0], jac[1, 1], jac[0, 3], jac[1, 4] = -1.0, -1.0, 1.0, 1.0
        jac[0, 2], jac[1, 2] = dy, -dx
        world = np.zeros((2, 2))
        for a in range(2):
            for b in range(2):
                acc = 0.0
                for i in range(5):
                    for j in range(5):
                        acc += jac[a, i] * P[index[i], index[j]] * jac[b, j]
                world[a, b] = acc
        half_trace = 0.5 * (world[0, 0] + world[1, 1])
        det = world[0, 0] * world[1, 1] - world[0, 1] * world[1, 0]
        largest = half_trace + np.sqrt(max(half_trace * half_trace - det, 0.0))
        out[m] = np.hypot(dx, dy) / np.sqrt(largest)
    return out


@numba.njit(cache=True)
def _p_rel_blocks(P, rows):
    """``P_pp + P_oo,i - P_po,i - P_po,i^T`` ``(K, 2, 2)`` of the landmark rows (the operations of the
    numpy form, in its order)."""
    out = np.empty((rows.shape[0], 2, 2))
    for m in range(rows.shape[0]):
        start = N_VEHICLE + 2 * rows[m]
        for a in range(2):
            for b in range(2):
                out[m, a, b] = P[a, b] + P[start + a, start + b] - P[a, start + b] - P[b, start + a]
    return out


@numba.njit(cache=True)
def _fuse_in_place(x, P, n, rows, bearings, sigma_sq, spread, w, gamma, landmarks_only):
    """One joint unscented bearing update (:meth:`BearingSlam._fuse`) on the state arrays.

    Sigma points over ``s = [x, y, psi, landmarks rows]`` (the Cholesky factor of ``P_ss``), the
    bearings' moments and statistical linearisation ``A = P_zs P_ss^-1``, ``C = P_{x s} A^T`` and
    the innovation covariance ``S``.  ``landmarks_only``: the Schmidt update of the landmark rows,
    in place.  Otherwise the state moves by ``G S^-1/2 innovation`` and ``G = C S^-T/2`` is returned
    for the rank-K downdate ``P -= G G^T`` (BLAS, by the caller).  Returns ``(ok, G)``; ``ok`` is
    False, with ``x`` and ``P`` unchanged, if ``P_ss`` is not positive definite.
    """
    k = rows.shape[0]
    dim = 3 + 2 * k
    sub = np.empty(dim, np.int64)
    sub[0], sub[1], sub[2] = 0, 1, 2
    for m in range(k):
        sub[3 + 2 * m], sub[4 + 2 * m] = N_VEHICLE + 2 * rows[m], N_VEHICLE + 2 * rows[m] + 1
    block = np.empty((dim, dim))
    for i in range(dim):
        for j in range(dim):
            block[i, j] = P[sub[i], sub[j]]
    chol = np.empty((dim, dim))
    if not _lower_cholesky(block, chol):
        return False, np.empty((0, k))
    n_sigma = 2 * dim + 1
    deviations = np.empty((k, n_sigma))
    central = np.empty(k)
    point = np.empty(dim)
    for j in range(n_sigma):
        for i in range(dim):
            offset = 0.0 if j == 0 else (spread * chol[i, j - 1] if j <= dim else -spread * chol[i, j - 1 - dim])
            point[i] = x[sub[i]] + offset
        for m in range(k):  # bearing_sigmas, then wrapped about the central point
            bearing = np.arctan2(point[4 + 2 * m] - point[1], point[3 + 2 * m] - point[0]) - point[2]
            if j == 0:
                central[m] = bearing
            deviations[m, j] = _wrap(bearing - central[m])
    shift = np.zeros(k)
    for m in range(k):
        for j in range(1, n_sigma):
            shift[m] += deviations[m, j]
        shift[m] *= w
    odd = np.empty((k, dim))
    for m in range(k):
        for i in range(dim):
            odd[m, i] = (spread * w) * (deviations[m, 1 + i] - deviations[m, 1 + dim + i])
    slope = _right_solve_lower(odd, chol)  # A = c w (dz(+) - dz(-)) L^-1  (K, dim)
    innovation_cov = np.empty((k, k))
    innovation = np.empty(k)
    for a in range(k):
        for b in range(k):
            acc = 0.0
            for j in range(n_sigma):
                acc += deviations[a, j] * deviations[b, j]
            innovation_cov[a, b] = w * acc + gamma * shift[a] * shift[b]
        innovation_cov[a, a] += sigma_sq
        innovation[a] = _wrap(bearings[a] - (central[a] + shift[a]))
    cross = np.zeros((n, k))  # C = P_{x s} A^T
    for r in range(n):
        for i in range(dim):
            p = P[r, sub[i]]
            for m in range(k):
                cross[r, m] += p * slope[m, i]
    chol_s = np.empty((k, k))
    _lower_cholesky(innovation_cov, chol_s)  # S = A P_ss A^T-like + sigma^2 I: positive definite
    whitened = _right_solve_lower_transpose(innovation[None, :], chol_s)[0]  # S^-1/2 innovation
    if landmarks_only:
        lm = sub[3:]
        gain = _right_solve_lower(_right_solve_lower_transpose(cross[lm], chol_s), chol_s)  # K_l = C_l S^-1
        updated = np.empty((2 * k, n))
        for i in range(2 * k):
            step = 0.0
            for b in range(k):
                step += gain[i, b] * innovation[b]
            x[lm[i]] += step
            for c in range(n):
                acc = P[lm[i], c]
                for b in range(k):
                    acc -= gain[i, b] * cross[c, b]
                updated[i, c] = acc
        for i in range(2 * k):
            for c in range(n):
                P[lm[i], c] = updated[i, c]
                P[c, lm[i]] = updated[i, c]
        for i in range(2 * k):
            for j in range(2 * k):
                P[lm[i], lm[j]] = 0.5 * (updated[i, lm[j]] + updated[j, lm[i]])
        return True, np.empty((0, k))
    gain_root = _right_solve_lower_transpose(cross, chol_s)  # G = C S^-T/2, so that P -= G G^T
    for r in range(n):
        step = 0.0
        for b in range(k):
            step += gain_root[r, b] * whitened[b]
        x[r] += step
    x[2] = _wrap(x[2])
    return True, gain_root


def bearing_sigmas(sub: NDArray[np.float64]) -> NDArray[np.float64]:
    """Bearings of eq. 4 (unwrapped) ``(K, S)`` for columns ``[x, y, psi, x_1, y_1, ..., x_K, y_K]``.

    The filter's measurement model, ``sensors.Camera.bearings`` (the simulated truth) vectorised
    over sigma points; :func:`_fuse_in_place` evaluates the same formula point by point.
    """
    return np.arctan2(sub[4::2] - sub[1], sub[3::2] - sub[0]) - sub[2]


def vehicle_prior_covariance(
    imu: Imu, position_sigma: float, heading_sigma: float, velocity_sigma: float
) -> NDArray[np.float64]:
    """Diagonal ``P_vv(0)`` ``(8, 8)``: the given pose/velocity sigmas and the IMU's turn-on bias sigmas."""
    for name, value in (("position_sigma", position_sigma), ("heading_sigma", heading_sigma), ("velocity_sigma", velocity_sigma)):
        if not value > 0.0:
            raise ValueError(f"{name} must be > 0, got {value}")
    sigmas = [position_sigma] * 2 + [heading_sigma] + [velocity_sigma] * 2
    sigmas += [imu.accel_bias_sigma0] * 2 + [imu.gyro_bias_sigma0]
    return np.diag(np.square(sigmas))


class BearingSlam:
    """Bearings-only UKF SLAM with known data association (see the module docstring).

    Call :meth:`predict` with every IMU sample and :meth:`update` at every vision epoch, also
    when nothing is in view (the first-sight range prior is tightest when it knows the previous
    epoch; skipping empty epochs only widens it).  ``P`` is kept exactly symmetric by
    construction and checked positive definite at every Cholesky factorisation.

    Parameters
    ----------
    x0 : (8,) initial vehicle state ``[x, y, psi, u, v, b_ax, b_ay, b_g]``.
    P0 : (8, 8) its covariance (symmetric positive definite).
    imu : IMU model; its white-noise sigmas and bias random walks are the process noise.
    camera : camera model; its ``sigma`` is the bearing noise, its range and field of view
        define the first-sight range prior.
    range_prior : ``(r0, sigma_r)`` [m] of the range at first sight when the detection geometry
        does not narrow it (first epoch, or ``detection_geometry=False``).  Default: the mean
        and standard deviation of the range of a point uniform over the sensed sector,
        ``(2/3, 1/sqrt(18)) * r_sense`` = (33.3, 11.8) m for the 50 m camera.
    detection_geometry : derive the first-sight range prior from the previous epoch's
        invisibility (see :meth:`_first_sight_ranges`).
    range_sigma_floor : least standard deviation [m] of a detection-geometry range prior (0: the
        admissible set's own, ~1.5 m for a tree crossing the range circle).  The geometry trusts
        a detection edge at exactly ``r_sense``; the paper's "the estimates of new obstacles are
        always highly uncertain" does not (docs/readings.md#first-sight-prior-and-bearing-noise).
    heading_stabilising_noise : heading random walk [rad/sqrt(s)] added to the process noise
        (default 0.002, three times the gyro's own angle random walk): stabilising noise for
        the linearisation errors of the bearing updates, which otherwise leave the global
        heading and position ~20% overconfident (tests/test_slam.py Monte Carlo).
    capacity : number of landmarks preallocated (grows by doubling).

    Attributes
    ----------
    repairs : times ``P`` had to be projected back to positive definite (expected 0).
    full_updates, consider_updates, skipped : bearings fused into the whole state / into their
        landmark only / not fused (the linearity gate).
    """

    def __init__(
        self,
        x0: ArrayLike,
        P0: ArrayLike,
        imu: Imu,
        camera: Camera,
        range_prior: tuple[float, float] | None = None,
        detection_geometry: bool = True,
        heading_stabilising_noise: float = HEADING_STABILISING_NOISE,
        range_sigma_floor: float = 0.0,
        capacity: int = 128,
    ) -> None:
        x0 = np.asarray(x0, dtype=float)
        P0 = np.asarray(P0, dtype=float)
        if x0.shape != (N_VEHICLE,) or not np.all(np.isfinite(x0)):
            raise ValueError(f"x0 must be a finite array of shape ({N_VEHICLE},), got shape {x0.shape}")
        if P0.shape != (N_VEHICLE, N_VEHICLE) or not np.allclose(P0, P0.T):
            raise ValueError(f"P0 must be a symmetric ({N_VEHICLE}, {N_VEHICLE}) matrix, got shape {P0.shape}")
        try:
            np.linalg.cholesky(P0)
        except np.linalg.LinAlgError:
            raise ValueError("P0 must be positive definite") from None
        if range_prior is None:
            range_prior = (2.0 / 3.0 * camera.max_range, camera.max_range / np.sqrt(18.0))
        r0, sigma_r = (float(v) for v in range_prior)
        if not (r0 > 0.0 and sigma_r > 0.0):
            raise ValueError(f"range_prior must be (r0 > 0, sigma_r > 0), got {range_prior}")
        if capacity < 1:
            raise ValueError(f"capacity must be >= 1, got {capacity}")
        if not range_sigma_floor >= 0.0:
            raise ValueError(f"range_sigma_floor must be >= 0, got {range_sigma_floor}")
        if not heading_stabilising_noise >= 0.0:
            raise ValueError(f"heading_stabilising_noise must be >= 0, got {heading_stabilising_noise}")
        self.imu = imu
        self.camera = camera
        self.range_prior = (r0, sigma_r)
        self.detection_geometry = bool(detection_geometry)
        self.range_sigma_floor = float(range_sigma_floor)
        self.heading_stabilising_noise = float(heading_stabilising_noise)
        self.repairs = 0
        self.full_updates = 0
        self.consider_updates = 0
        self.skipped = 0
        dim = N_VEHICLE + 2 * capacity
        self._x = np.zeros(dim)
        self._P = np.zeros((dim, dim))
        self._n = N_VEHICLE
        self._x[:N_VEHICLE] = x0
        self._x[2] = wrap_angle(x0[2])
        self._P[:N_VEHICLE, :N_VEHICLE] = 0.5 * (P0 + P0.T)
        self._ids: list[int] = []
        self._row: dict[int, int] = {}
        self._vision_epochs = 0
        self._motion = np.zeros(3)  # estimated displacement [m] and heading change [rad] since the last vision epoch
        # process noise per second on the vehicle states: bias random walks, heading stabilisation
        self._process_var = np.zeros(N_VEHICLE)
        self._process_var[5:8] = np.array([imu.accel_bias_walk, imu.accel_bias_walk, imu.gyro_bias_walk]) ** 2
        self._process_var[2] = self.heading_stabilising_noise**2
        self._predict_mean = np.zeros(N_VEHICLE + N_IMU_NOISE)
        self._predict_chol = np.zeros((N_VEHICLE + N_IMU_NOISE,) * 2)
        self._predict_chol[N_VEHICLE:, N_VEHICLE:] = np.diag([imu.gyro_sigma, imu.accel_sigma, imu.accel_sigma])

    # ------------------------------------------------------------------ state access
    @property
    def x(self) -> NDArray[np.float64]:
        """Full state estimate ``(8 + 2L,)`` (a copy)."""
        return self._x[: self._n].copy()

    @property
    def P(self) -> NDArray[np.float64]:
        """Full covariance ``(8 + 2L, 8 + 2L)`` (a copy)."""
        return self._P[: self._n, : self._n].copy()

    @property
    def pose(self) -> NDArray[np.float64]:
        """Estimated pose ``[x, y, psi]`` with ``psi`` in ``[-pi, pi)``."""
        return self._x[:3].copy()

    def estimate_views(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The state estimate ``(8 + 2L,)`` and its covariance as read-only views: no copy, for
        diagnostics at every epoch (``arhc.sim.nees``)."""
        x, P = self._x[: self._n], self._P[: self._n, : self._n]
        x.flags.writeable = P.flags.writeable = False
        return x, P

    @property
    def speed(self) -> float:
        """Estimated speed ``|[u, v]|`` [m/s] (the ``u_hat`` of eqs. 34-35)."""
        return float(np.hypot(self._x[3], self._x[4]))

    @property
    def landmark_ids(self) -> NDArray[np.int64]:
        """Ids of the landmarks in the state, in state order."""
        return np.array(self._ids, dtype=np.int64)

    def index_of(self, landmark_id: int) -> int:
        """Row of ``landmark_id`` in ``landmark_ids``; its state slice is ``8 + 2k : 10 + 2k``."""
        try:
            return self._row[int(landmark_id)]
        except KeyError:
            raise ValueError(f"landmark id {landmark_id} is not in the state") from None

    def landmark_positions(self) -> NDArray[np.float64]:
        """Estimated landmark positions ``(L, 2)``."""
        return self._x[N_VEHICLE : self._n].reshape(-1, 2).copy()

    def _rows(self, ids: ArrayLike | None) -> NDArray[np.int64]:
        if ids is None:
            return np.arange(len(self._ids))
        return np.array([self.index_of(i) for i in np.atleast_1d(ids)], dtype=np.int64)

    def _blocks(self, rows: NDArray[np.int64], cols: NDArray[np.int64]) -> NDArray[np.float64]:
        """2x2 blocks ``P[r_k : r_k + 2, c_k : c_k + 2]`` stacked ``(K, 2, 2)``."""
        pair = np.arange(2)
        return self._P[rows[:, None, None] + pair[None, :, None], cols[:, None, None] + pair[None, None, :]]

    def landmark_covariances(self, ids: ArrayLike | None = None) -> NDArray[np.float64]:
        """Landmark position covariances ``P_oo,i`` ``(L, 2, 2)`` (all, or for ``ids``)."""
        start = N_VEHICLE + 2 * self._rows(ids)
        return self._blocks(start, start)

    def p_rel(self, ids: ArrayLike | None = None) -> NDArray[np.float64]:
        """Relative-position covariances ``P_pp + P_oo,i - P_po,i - P_po,i^T`` ``(L, 2, 2)`` (Sec. II)."""
        return self._p_rel_rows(self._rows(ids))

    def _p_rel_rows(self, rows: NDArray[np.int64]) -> NDArray[np.float64]:
        return _p_rel_blocks(self._P, np.ascontiguousarray(rows, dtype=np.int64))

    # ------------------------------------------------------------------ numerics
    def _cholesky(self, index: NDArray[np.int64] | slice) -> NDArray[np.float64]:
        """Cholesky factor of a principal block of ``P``; repairs ``P`` once if it is not SPD."""
        for attempt in range(2):
            block = self._P[index, index] if isinstance(index, slice) else self._P[np.ix_(index, index)]
            try:
                return np.linalg.cholesky(block)
            except np.linalg.LinAlgError:
                if attempt:
                    raise
                self.repair()
        raise AssertionError("unreachable")

    def repair(self) -> None:
        """Project ``P`` onto the SPD cone (eigenvalue floor) and count it."""
        n = self._n
        values, vectors = np.linalg.eigh(self._P[:n, :n])
        floor = max(1e-12, 1e-12 * float(values.max()))
        repaired = (vectors * np.maximum(values, floor)) @ vectors.T
        self._P[:n, :n] = 0.5 * (repaired + repaired.T)
        self.repairs += 1

    def _grow(self, n_new: int) -> None:
        """Make room for a state of dimension ``n_new`` (doubling the landmark capacity)."""
        if n_new <= len(self._x):
            return
        dim = max(n_new, N_VEHICLE + 2 * (len(self._x) - N_VEHICLE))
        x, P = np.zeros(dim), np.zeros((dim, dim))
        x[: self._n] = self._x[: self._n]
        P[: self._n, : self._n] = self._P[: self._n, : self._n]
        self._x, self._P = x, P

    def _append(self, ids: NDArray[np.integer]) -> None:
        for landmark_id in ids:
            self._row[int(landmark_id)] = len(self._ids)
            self._ids.append(int(landmark_id))

    # ------------------------------------------------------------------ filter steps
    def predict(self, gyro: float, accel: ArrayLike, dt: float) -> None:
        """Propagate with one IMU sample held over ``dt`` (vehicle block and cross-covariance only)."""
        if not dt > 0.0:
            raise ValueError(f"dt must be > 0, got {dt}")
        accel = np.asarray(accel, dtype=float)
        if accel.shape != (2,):
            raise ValueError(f"accel must have shape (2,), got {accel.shape}")
        for attempt in range(2):
            if predict_in_place(*self.predict_state(dt), float(gyro), float(accel[0]), float(accel[1]), float(dt)):
                return
            if attempt:
                raise np.linalg.LinAlgError("the vehicle covariance is not positive definite after its repair")
            self.repair()

    def predict_state(self, dt: float) -> tuple:
        """The arrays and constants :func:`predict_in_place` takes before the IMU sample, for steps of ``dt``.

        The arrays are the filter's own (updated in place); they are replaced when the map grows,
        so a compiled caller takes them afresh after every :meth:`update`.
        """
        spread, w, gamma = _unscented_weights(N_VEHICLE + N_IMU_NOISE)
        return (self._x, self._P, self._n, self._predict_mean, self._predict_chol, self._motion, spread, w, gamma,
                self._process_var * dt)

    def update(self, ids: ArrayLike, bearings: ArrayLike) -> NDArray[np.int64]:
        """Fuse the bearings of known landmarks, then initialise the unseen ones from theirs.

        Parameters
        ----------
        ids : (K,) distinct landmark ids (known data association).
        bearings : (K,) measured bearings [rad] (eq. 4).

        Returns
        -------
        The ids initialised by this call (newly seen landmarks), in the order given.
        """
        ids = np.asarray(ids)
        bearings = np.asarray(bearings, dtype=float)
        if ids.ndim != 1 or bearings.shape != ids.shape:
            raise ValueError(f"ids and bearings must be 1-D of equal length, got {ids.shape} and {bearings.shape}")
        if len(ids) and not np.issubdtype(ids.dtype, np.integer):
            raise ValueError(f"ids must be integers, got dtype {ids.dtype}")
        if len(np.unique(ids)) != len(ids):
            raise ValueError("ids must be distinct")
        if not np.all(np.isfinite(bearings)):
            raise ValueError("bearings must be finite")
        rows = np.array([self._row.get(int(i), -1) for i in ids], dtype=np.int64)
        known = rows >= 0
        ratio = np.zeros(len(ids))
        if known.any():
            ratio[known] = self._linearity_ratio(rows[known])
        full = known & (ratio > FULL_UPDATE_RATIO)
        consider = known & (ratio > MIN_UPDATE_RATIO) & ~full
        self.full_updates += int(full.sum())
        self.consider_updates += int(consider.sum())
        self.skipped += int(known.sum() - full.sum() - consider.sum())
        if full.any():
            self._fuse(rows[full], bearings[full], landmarks_only=False)
        if consider.any():
            self._fuse(rows[consider], bearings[consider], landmarks_only=True)
        if not known.all():
            self._initialise(ids[~known], bearings[~known])
        self._vision_epochs += 1
        self._motion[:] = 0.0
        return ids[~known].astype(np.int64)

    def _linearity_ratio(self, rows: NDArray[np.int64]) -> NDArray[np.float64]:
        """Distance over the largest standard deviation of the body-frame relative position.

        Eq. 4 is a function of ``q = R(-psi) (l - p)`` only, so the spread of ``q`` (not of the
        world-frame ``l - p``, which also carries the heading uncertainty) decides how well the
        Gaussian linearisation holds.  ``Cov(q)`` is propagated to first order from the
        ``[x, y, psi, l]`` block; rotating back to the world frame keeps its eigenvalues and
        removes ``psi`` from the Jacobian, ``R(psi) q = (l - p) - J (l - p) dpsi``
        (:func:`_linearity_ratios`).
        """
        return _linearity_ratios(self._x, self._P, np.ascontiguousarray(rows, dtype=np.int64))

    def _fuse(self, rows: NDArray[np.int64], bearings: NDArray[np.float64], landmarks_only: bool) -> None:
        """Joint unscented update with the bearings to landmarks ``rows`` (all in the state).

        The bearings are regressed on ``s = [x, y, psi, landmarks rows]``; the whole state
        follows through ``C = P_{x s} A^T`` (Gaussian regression).  Full update: one rank-K
        downdate ``P -= C S^-1 C^T``.  ``landmarks_only``: Schmidt update with gain on the
        landmark rows ``l`` only, ``P_{l,:} -= K_l C^T`` (the optimal gain under that
        constraint; exact cross-covariances, the other states keep estimate and covariance).
        All but the downdate run in one compiled call (:func:`_fuse_in_place`).
        """
        n, k = self._n, len(rows)
        spread, w, gamma = _unscented_weights(3 + 2 * k)
        arguments = (np.ascontiguousarray(rows, dtype=np.int64), np.ascontiguousarray(bearings, dtype=np.float64),
                     self.camera.sigma**2, spread, w, gamma, landmarks_only)  # fmt: skip
        for attempt in range(2):
            ok, gain_root = _fuse_in_place(self._x, self._P, n, *arguments)
            if ok:
                break
            if attempt:
                raise np.linalg.LinAlgError("the landmarks' covariance block is not positive definite after its repair")
            self.repair()
        if not landmarks_only:
            self._P[:n, :n] -= gain_root @ gain_root.T  # G @ G.T is computed by syrk: exactly symmetric

    def _first_sight_ranges(self, bearings: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Range prior ``(r0, sigma_r)`` per newly seen landmark from the detection geometry.

        A tree seen now but not at the previous vision epoch lies, along its bearing, at a range
        ``d`` from which it was invisible from the previous pose (beyond ``r_sense``, or outside
        the field of view with a ``3 sigma`` bearing margin).  With trees uniform over the plane
        the density of ``d`` is proportional to ``d`` on that admissible set; its mean and
        standard deviation are the prior.  A tree that crossed the range circle gets ``d`` in
        ``[r_sense - s, r_sense]`` (``s`` the distance flown, 5 m at 10 m/s and 2 Hz); one that
        entered through the edge of the field of view while turning gets a wide prior over the
        swept wedge.  At the first epoch, with the geometry switched off, or when no candidate
        range is admissible, ``range_prior`` applies.  The relative motion since the previous
        epoch is the filter's own (dead-reckoned) estimate.
        """
        r0, sigma_r = self.range_prior
        m = len(bearings)
        means, sigmas = np.full(m, r0), np.full(m, sigma_r)
        if not self.detection_geometry or self._vision_epochs == 0:
            return means, sigmas
        camera = self.camera
        ranges = camera.max_range * (np.arange(RANGE_GRID) + 0.5) / RANGE_GRID
        direction = self._x[2] + bearings[:, None]
        # candidate tree positions relative to the previous vehicle position
        moved_x, moved_y, turned = self._motion
        tree_x = moved_x + ranges * np.cos(direction)
        tree_y = moved_y + ranges * np.sin(direction)
        hidden = np.hypot(tree_x, tree_y) > camera.max_range
        if camera.half_fov is not None:
            previous_bearing = wrap_angle(np.arctan2(tree_y, tree_x) - (self._x[2] - turned))
            hidden |= np.abs(previous_bearing) > camera.half_fov - 3.0 * camera.sigma
        weight = ranges * hidden
        total = weight.sum(axis=1)
        ok = total > 0.0
        means[ok] = (weight[ok] @ ranges) / total[ok]
        variance = (weight[ok] @ ranges**2) / total[ok] - means[ok] ** 2
        grid_variance = (camera.max_range / RANGE_GRID) ** 2 / 12.0
        sigmas[ok] = np.maximum(np.sqrt(np.maximum(variance, 0.0) + grid_variance), self.range_sigma_floor)
        return means, sigmas

    def _initialise(self, ids: NDArray[np.integer], bearings: NDArray[np.float64]) -> None:
        """Append landmarks through the unscented inverse bearing model with the range prior."""
        n, m = self._n, len(ids)
        r0, sigma_r = self._first_sight_ranges(bearings)
        dim = 3 + 2 * m
        chol = np.zeros((dim, dim))
        chol[:3, :3] = self._cholesky(slice(0, 3))
        chol[range(3, 3 + m), range(3, 3 + m)] = self.camera.sigma
        chol[range(3 + m, dim), range(3 + m, dim)] = sigma_r
        spread, w, gamma = _unscented_weights(dim)
        sigmas = _sigma_offsets(chol, spread)
        sigmas[:3] += self._x[:3, None]
        sigmas[3 + m :] += r0[:, None]
        direction = sigmas[2] + bearings[:, None] - sigmas[3 : 3 + m]
        ranges = sigmas[3 + m :]
        landmarks = np.empty((2 * m, sigmas.shape[1]))
        landmarks[0::2] = sigmas[0] + ranges * np.cos(direction)
        landmarks[1::2] = sigmas[1] + ranges * np.sin(direction)
        deviations = landmarks - landmarks[:, :1]
        shift = w * deviations.sum(axis=1)
        cov = w * (deviations @ deviations.T) + gamma * np.outer(shift, shift)
        pose_offsets = sigmas[:3] - self._x[:3, None]
        cross_pose = w * (deviations @ pose_offsets.T)  # P_l,pose (the central terms vanish)
        regression = np.linalg.solve(self._P[:3, :3], cross_pose.T).T
        cross = regression @ self._P[:3, :n]
        n_new = n + 2 * m
        self._grow(n_new)
        self._x[n:n_new] = landmarks[:, 0] + shift
        self._P[n:n_new, :n] = cross
        self._P[:n, n:n_new] = cross.T
        self._P[n:n_new, n:n_new] = 0.5 * (cov + cov.T)
        self._n = n_new
        self._append(ids)

    def add_landmark_priors(self, ids: ArrayLike, means: ArrayLike, covs: ArrayLike) -> None:
        """Append landmarks with a prior map ``N(means (K, 2), covs (K, 2, 2))``, uncorrelated.

        Used by the exploration mission (uncertain tree positions known in advance).  Their
        bearings pass the same linearity gate as any other landmark's.
        """
        ids = np.atleast_1d(np.asarray(ids))
        means = np.asarray(means, dtype=float).reshape(-1, 2)
        covs = np.asarray(covs, dtype=float).reshape(-1, 2, 2)
        if ids.ndim != 1 or len(means) != len(ids) or len(covs) != len(ids):
            raise ValueError(f"ids, means, covs must have K, (K, 2), (K, 2, 2) entries, got {ids.shape}, {means.shape}, {covs.shape}")
        if len(ids) and not np.issubdtype(ids.dtype, np.integer):
            raise ValueError(f"ids must be integers, got dtype {ids.dtype}")
        if len(np.unique(ids)) != len(ids) or any(int(i) in self._row for i in ids):
            raise ValueError("ids must be distinct and not yet in the state")
        if not np.all(np.isfinite(means)):
            raise ValueError("means must be finite")
        if not np.allclose(covs, np.swapaxes(covs, 1, 2)) or np.any(np.linalg.eigvalsh(covs) <= 0.0):
            raise ValueError("covs must be symmetric positive definite")
        n, m = self._n, len(ids)
        n_new = n + 2 * m
        self._grow(n_new)
        self._x[n:n_new] = means.ravel()
        self._P[n:n_new, :n_new] = 0.0
        self._P[:n, n:n_new] = 0.0
        for k in range(m):
            self._P[n + 2 * k : n + 2 * k + 2, n + 2 * k : n + 2 * k + 2] = 0.5 * (covs[k] + covs[k].T)
        self._n = n_new
        self._append(ids)
