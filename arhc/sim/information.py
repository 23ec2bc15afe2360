"""Fisher information of bearings-only estimation (paper Sec. III, eqs. 21-33).

The Fisher information matrix (FIM) ``I_F`` is the inverse of the posterior Cramer-Rao lower
bound (eq. 21).  This module holds

* the recursion of the FIM through a linearised model (eqs. 23-28),
* the scalar optimality criteria D, A and E (eqs. 29-31),
* the rank-one information of one bearing measurement (the summand of eq. 32), and
* the planner's *predicted* FIM of each obstacle along a candidate path (eq. 32) and its
  forest-wide A-optimality sum (eq. 33).

Everything is pure numpy and batched over leading axes; matrices are ``(..., n, n)``.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray


def _square(name: str, a: NDArray[np.float64]) -> None:
    if a.ndim < 2 or a.shape[-1] != a.shape[-2]:
        raise ValueError(f"{name} must be (..., n, n), got shape {a.shape}")


def _positive(name: str, value: float) -> None:
    if not np.isfinite(value) or value <= 0.0:
        raise ValueError(f"{name} must be a positive finite number, got {value}")


def _check_half_fov(half_fov: float | None) -> None:
    if half_fov is not None and not 0.0 < half_fov <= np.pi:
        raise ValueError(f"half_fov must be in (0, pi] rad or None (360 deg), got {half_fov}")


def bearing_information(rel: ArrayLike, sigma: float) -> NDArray[np.float64]:
    """Information of one bearing measurement about a relative position (summand of eq. 32).

    For the bearing ``theta = atan2(rel_y, rel_x)`` with noise standard deviation ``sigma``,
    ``H = [-sin(theta), cos(theta)] / r`` and the information is ``H^T H / sigma^2``
    (eq. 24 with one sensor)::

        [[ sin^2,      -sin cos],
         [-sin cos,     cos^2  ]] / (r^2 sigma^2)

    It is rank one: nothing is learnt along the line of sight (range), ``1/(r^2 sigma^2)``
    across it.  Computed from ``rel`` directly (``sin = rel_y / r``), without trigonometry.

    Parameters
    ----------
    rel : (..., 2) target position minus sensor position [m]; must be non-zero.
    sigma : bearing noise standard deviation [rad].

    Returns
    -------
    (..., 2, 2) information [m^-2].
    """
    _positive("sigma", sigma)
    rel = np.asarray(rel, dtype=float)
    if rel.shape[-1:] != (2,):
        raise ValueError(f"rel must be (..., 2), got shape {rel.shape}")
    r2 = np.sum(rel * rel, axis=-1)
    if np.any(r2 == 0.0):
        raise ValueError("rel contains a zero vector: the bearing of a target at the sensor is undefined")
    cross = np.stack([-rel[..., 1], rel[..., 0]], axis=-1)  # r * [-sin, cos]
    scale = 1.0 / (r2 * r2 * sigma * sigma)
    return cross[..., :, None] * cross[..., None, :] * scale[..., None, None]


def position_information_traces(p_rel: NDArray[np.float64]) -> NDArray[np.float64]:
    """``trace(P_rel,i^-1)`` of each ``(2, 2)`` covariance of ``p_rel (M, 2, 2)``: the A-criterion
    (eq. 30) of each landmark's initial information (eq. 28), ``(a + d) / (a d - b c)``."""
    p_rel = np.ascontiguousarray(p_rel, dtype=float)
    if p_rel.ndim != 3 or p_rel.shape[1:] != (2, 2):
        raise ValueError(f"p_rel must have shape (M, 2, 2), got {p_rel.shape}")
    return _inverse_traces(p_rel)


@numba.njit(cache=True)
def _inverse_traces(p_rel):
    out = np.empty(p_rel.shape[0])
    for i in range(p_rel.shape[0]):
        a, b, c, d = p_rel[i, 0, 0], p_rel[i, 0, 1], p_rel[i, 1, 0], p_rel[i, 1, 1]
        out[i] = (a + d) / (a * d - b * c)
    return out


def initial_information(p0: ArrayLike) -> NDArray[np.float64]:
    """Initial FIM ``I_F,0 = P0^-1`` (eq. 28) from a prior covariance ``(..., n, n)``."""
    p0 = np.asarray(p0, dtype=float)
    _square("p0", p0)
    return np.linalg.inv(p0)


def fim_update(
    info_prev: ArrayLike,
    phi: ArrayLike,
    q: ArrayLike,
    i_z: ArrayLike,
    gamma: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """One step of the FIM recursion (eq. 23), initialised by ``I_F,0 = P0^-1`` (eq. 28).

    ``I_k = [Phi I_{k-1}^-1 Phi^T + Gamma Q Gamma^T]^-1 + I_z``.  The information matrix itself
    is never inverted, so a singular prior (no information yet in some direction) is fine:
    with ``A = Phi^-T I_{k-1} Phi^-1`` (the information carried through the dynamics),

        [A^-1 + G Q G^T]^-1 = A - A G (I + Q G^T A G)^-1 Q G^T A,

    an exact identity whose inner matrix is always invertible for positive semi-definite
    ``A`` and ``Q``.  When ``Q = 0`` it reduces to ``A``.

    Parameters
    ----------
    info_prev : (..., n, n) previous information ``I_{F,k-1}``.
    phi : (..., n, n) invertible state transition matrix (eq. 25).
    q : (..., m, m) process noise covariance ``Q_{k-1}``.
    i_z : (..., n, n) measurement information ``I_{z,k}`` (eq. 24), e.g. sums of
        :func:`bearing_information`.
    gamma : (..., n, m) noise input matrix (eq. 26); ``None`` means identity (``m = n``).

    Returns
    -------
    (..., n, n) symmetric information ``I_{F,k}``.
    """
    info_prev = np.asarray(info_prev, dtype=float)
    phi = np.asarray(phi, dtype=float)
    q = np.asarray(q, dtype=float)
    i_z = np.asarray(i_z, dtype=float)
    for name, a in (("info_prev", info_prev), ("phi", phi), ("q", q), ("i_z", i_z)):
        _square(name, a)
    n = info_prev.shape[-1]
    if phi.shape[-1] != n or i_z.shape[-1] != n:
        raise ValueError(f"phi {phi.shape} and i_z {i_z.shape} must match info_prev {info_prev.shape}")
    if gamma is None:
        gamma = np.eye(n)
    gamma = np.asarray(gamma, dtype=float)
    if gamma.ndim < 2 or gamma.shape[-2:] != (n, q.shape[-1]):
        raise ValueError(f"gamma must be (..., {n}, {q.shape[-1]}), got shape {gamma.shape}")

    phi_t = np.swapaxes(phi, -1, -2)
    left = np.linalg.solve(phi_t, info_prev)  # Phi^-T I
    carried = np.swapaxes(np.linalg.solve(phi_t, np.swapaxes(left, -1, -2)), -1, -2)  # Phi^-T I Phi^-1
    a_g = carried @ gamma
    q_gt_a = q @ np.swapaxes(a_g, -1, -2)
    inner = np.eye(q.shape[-1]) + q_gt_a @ gamma
    predicted = carried - a_g @ np.linalg.solve(inner, q_gt_a)
    info = predicted + i_z
    return 0.5 * (info + np.swapaxes(info, -1, -2))


def eta_d(info: ArrayLike) -> NDArray[np.float64]:
    """D-optimality criterion ``det(I_F)`` (eq. 29), ``(..., n, n) -> (...)``."""
    info = np.asarray(info, dtype=float)
    _square("info", info)
    return np.linalg.det(info)


def eta_a(info: ArrayLike) -> NDArray[np.float64]:
    """A-optimality criterion ``trace(I_F)`` (eq. 30), ``(..., n, n) -> (...)``."""
    info = np.asarray(info, dtype=float)
    _square("info", info)
    return np.trace(info, axis1=-2, axis2=-1)


def eta_e(info: ArrayLike) -> NDArray[np.float64]:
    """E-optimality criterion ``lambda_min(I_F)`` (eq. 31) of symmetric ``(..., n, n) -> (...)``."""
    info = np.asarray(info, dtype=float)
    _square("info", info)
    return np.linalg.eigvalsh(info)[..., 0]


def _relative(
    path: NDArray[np.float64], targets: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Target minus sensor position for ``(..., N, 3)`` poses and ``(M, 2)`` targets.

    Returned as separate contiguous ``(..., N, M)`` x and y components: about twice as fast
    downstream as one strided ``(..., N, M, 2)`` array.
    """
    return targets[:, 0] - path[..., :, None, 0], targets[:, 1] - path[..., :, None, 1]


def _view_mask(
    dx: NDArray[np.float64],
    dy: NDArray[np.float64],
    heading: NDArray[np.float64],
    r2: NDArray[np.float64],
    max_range: float,
    half_fov: float | None,
) -> NDArray[np.bool_]:
    """Targets with ``0 < r <= max_range`` and ``|bearing - heading| <= half_fov``.

    The field-of-view test compares the cosine of the off-boresight angle with
    ``cos(half_fov)`` via a dot product (no ``atan2``); it is exact for any half angle up to pi.
    A target at zero range has no bearing and counts as not seen.  This is the camera model
    of ``sensors.Camera.visible`` (the simulated truth) on arrays of candidate paths; the
    planner's compiled kernel (``costs``) repeats it for speed.
    """
    mask = (r2 > 0.0) & (r2 <= max_range * max_range)
    if half_fov is not None and half_fov < np.pi:
        along = dx * np.cos(heading) + dy * np.sin(heading)
        mask &= along >= np.sqrt(r2) * np.cos(half_fov)
    return mask


def in_view(
    sensor_pose: ArrayLike, target: ArrayLike, max_range: float, half_fov: float | None
) -> NDArray[np.bool_]:
    """Whether each target is measured by a camera at ``sensor_pose``.

    Parameters
    ----------
    sensor_pose : (..., 3) poses ``[x, y, psi]``; the boresight is the heading ``psi``.
    target : (..., 2) target positions, broadcast against ``sensor_pose[..., :2]``.
    max_range : sensing range [m]; a target exactly at ``max_range`` is in view.
    half_fov : half the field of view [rad] (``50 deg`` in the paper), ``None`` for 360 deg.

    Returns
    -------
    (...) boolean mask.  A target at zero range is not in view (its bearing is undefined).
    """
    _positive("max_range", max_range)
    _check_half_fov(half_fov)
    pose = np.asarray(sensor_pose, dtype=float)
    if pose.shape[-1:] != (3,):
        raise ValueError(f"sensor_pose must be (..., 3), got shape {pose.shape}")
    rel = np.asarray(target, dtype=float) - pose[..., :2]
    dx, dy = rel[..., 0], rel[..., 1]
    return _view_mask(dx, dy, pose[..., 2], dx * dx + dy * dy, max_range, half_fov)


def _stage_geometry(
    p_rel_inv: ArrayLike,
    obstacles: ArrayLike,
    path: ArrayLike,
    sigma: float,
    max_range: float,
    half_fov: float | None,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.bool_]]:
    """Validated ``p_rel_inv`` and, per stage and obstacle, ``dx, dy, r^2`` and the view mask."""
    _positive("sigma", sigma)
    _positive("max_range", max_range)
    _check_half_fov(half_fov)
    p_rel_inv = np.asarray(p_rel_inv, dtype=float)
    obstacles = np.asarray(obstacles, dtype=float)
    path = np.asarray(path, dtype=float)
    if p_rel_inv.ndim != 3 or p_rel_inv.shape[1:] != (2, 2):
        raise ValueError(f"p_rel_inv must be (M, 2, 2), got shape {p_rel_inv.shape}")
    if obstacles.shape != (p_rel_inv.shape[0], 2):
        raise ValueError(f"obstacles must be (M, 2) with M = {p_rel_inv.shape[0]}, got shape {obstacles.shape}")
    if path.ndim < 2 or path.shape[-1] != 3:
        raise ValueError(f"path must be (..., N, 3), got shape {path.shape}")
    dx, dy = _relative(path, obstacles)
    r2 = dx * dx + dy * dy
    return p_rel_inv, dx, dy, r2, _view_mask(dx, dy, path[..., :, None, 2], r2, max_range, half_fov)


def predicted_fim(
    p_rel_inv: ArrayLike,
    obstacles: ArrayLike,
    path: ArrayLike,
    sigma: float,
    max_range: float,
    half_fov: float | None,
) -> NDArray[np.float64]:
    """Predicted FIM of every obstacle at every stage of a candidate path (eq. 32).

    ``I_bar_{k+t,i} = P_rel,i^-1 + sum_{j=1..t} [bearing term of obstacle i seen from stage j]``,
    a term being added only when obstacle ``i`` is within ``max_range`` and the field of view
    at stage ``j`` (static obstacles: ``Phi = I``, ``Q = 0``; vehicle state assumed known).

    Parameters
    ----------
    p_rel_inv : (M, 2, 2) current information of each obstacle's relative position.
    obstacles : (M, 2) estimated obstacle positions [m].
    path : (..., N, 3) predicted poses at stages ``1..N`` (leading axes: candidate paths).
    sigma : bearing noise standard deviation [rad].
    max_range, half_fov : camera range [m] and half field of view [rad] (``None``: 360 deg).

    Returns
    -------
    (..., N, M, 2, 2) predicted information, cumulative over stages.
    """
    p_rel_inv, dx, dy, r2, seen = _stage_geometry(p_rel_inv, obstacles, path, sigma, max_range, half_fov)
    # Unseen (incl. zero-range) pairs get a harmless placeholder, then a zero term.
    safe_rel = np.where(seen[..., None], np.stack([dx, dy], axis=-1), 1.0)
    terms = bearing_information(safe_rel, sigma) * seen[..., None, None]
    return p_rel_inv + np.cumsum(terms, axis=-4)


def predicted_information_trace(
    p_rel_inv: ArrayLike,
    obstacles: ArrayLike,
    path: ArrayLike,
    sigma: float,
    max_range: float,
    half_fov: float | None,
) -> NDArray[np.float64]:
    """A-optimality of the predicted FIM, ``trace`` of eq. 32, without forming matrices.

    The trace of one bearing term is ``(sin^2 + cos^2) / (r^2 sigma^2) = 1 / (r^2 sigma^2)``, so
    ``trace(I_bar_{k+t,i}) = trace(P_rel,i^-1) + sum_{j<=t, seen} 1 / (r_{j,i}^2 sigma^2)``.
    Same inputs as :func:`predicted_fim`; returns ``(..., N, M)``.
    """
    p_rel_inv, dx, dy, r2, seen = _stage_geometry(p_rel_inv, obstacles, path, sigma, max_range, half_fov)
    gain = np.divide(1.0 / (sigma * sigma), r2, out=np.zeros_like(r2), where=seen)
    return np.trace(p_rel_inv, axis1=-2, axis2=-1) + np.cumsum(gain, axis=-2)


def forest_information(
    p_rel_inv: ArrayLike,
    obstacles: ArrayLike,
    path: ArrayLike,
    sigma: float,
    max_range: float,
    half_fov: float | None,
) -> NDArray[np.float64]:
    """Forest-wide predicted A-optimality (eq. 33): the sum over obstacles of eq. 32's trace.

    Same inputs as :func:`predicted_fim`; returns ``(..., N)``.
    """
    return predicted_information_trace(p_rel_inv, obstacles, path, sigma, max_range, half_fov).sum(axis=-1)
