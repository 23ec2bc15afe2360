"""Discrete unicycle kinematics of the planner (paper eq. 2).

The state is the planar pose ``[x, y, psi]``; the controls are the speed ``u1`` (fixed at
10 m/s in the paper's experiments) and the turn rate ``u2``.  Eq. 2 is the *exact*
discretisation of a constant-turn-rate arc over one sample time: the chord of the arc has
length ``u1 * Ts * sinc(phi)`` and points along ``psi + phi`` with ``phi = u2 * Ts / 2``.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

#: The argument :func:`sinc` evaluates in place of 0, as ``np.sinc`` does (so sinc(0) is 1 to rounding).
SINC_ZERO_ARGUMENT = float(np.finfo(np.float64).eps)


def sinc(x: ArrayLike) -> NDArray[np.float64]:
    """Unnormalised sine cardinal ``sin(x)/x`` with ``sinc(0) = 1`` (eq. 3; the paper prints 0, a typo)."""
    # np.sinc(x / pi) written out, operation for operation (it multiplies back by pi and puts eps at 0)
    scaled = np.pi * (np.asarray(x, dtype=float) / np.pi)
    safe = np.where(scaled, scaled, SINC_ZERO_ARGUMENT)
    return np.sin(safe) / safe


def step(pose: ArrayLike, turn_rate: ArrayLike, speed: float, dt: float) -> NDArray[np.float64]:
    """Advance poses ``(..., 3)`` by one sample time with turn rates ``(...)`` (eq. 2)."""
    if isinstance(turn_rate, float) and isinstance(pose, np.ndarray) and pose.shape == (3,) and pose.dtype == np.float64:
        return _step_one(pose, turn_rate, speed, dt)
    pose = np.asarray(pose, dtype=float)
    phi = 0.5 * np.asarray(turn_rate, dtype=float) * dt
    chord = speed * dt * sinc(phi)
    heading = pose[..., 2] + phi
    out = np.empty(np.broadcast_shapes(pose.shape[:-1], phi.shape) + (3,))
    out[..., 0] = pose[..., 0] + chord * np.cos(heading)
    out[..., 1] = pose[..., 1] + chord * np.sin(heading)
    out[..., 2] = pose[..., 2] + 2.0 * phi
    return out


def _step_one(pose: NDArray[np.float64], turn_rate: float, speed: float, dt: float) -> NDArray[np.float64]:
    """:func:`step` of one pose with a scalar turn rate (the 20 Hz truth), ten times faster."""
    return np.array(arc_step(pose[0], pose[1], pose[2], turn_rate, speed, dt))


@numba.njit(cache=True)
def arc_step(x: float, y: float, psi: float, turn_rate: float, speed: float, dt: float) -> tuple[float, float, float]:
    """:func:`step` of one pose on scalars, compiled (the simulation's 20 Hz truth runs on it).

    The same floating-point operations as the array form (:func:`sinc` included), and the same
    ``sin`` and ``cos``: numba calls the C library's, as numpy does for float64 without its
    AVX-512 loops (``arhc.numerics`` turns those off).
    """
    phi = 0.5 * turn_rate * dt
    arg = np.pi * (phi / np.pi)
    if arg == 0.0:
        arg = SINC_ZERO_ARGUMENT
    chord = speed * dt * (np.sin(arg) / arg)
    heading = psi + phi
    return x + chord * np.cos(heading), y + chord * np.sin(heading), psi + 2.0 * phi


def rollout(pose0: ArrayLike, turn_rates: ArrayLike, speed: float, dt: float) -> NDArray[np.float64]:
    """Poses along many candidate turn-rate sequences at once (eq. 2 applied stage by stage).

    Parameters
    ----------
    pose0 : (3,) initial pose ``[x, y, psi]``.
    turn_rates : (..., N) turn-rate sequences; leading axes are candidates.
    speed, dt : speed command ``u1`` [m/s] and sample time ``Ts`` [s].

    Returns
    -------
    (..., N + 1, 3) poses, index 0 being ``pose0``.  Vectorised with cumulative sums: no Python
    loop over candidates or stages.
    """
    pose0 = np.asarray(pose0, dtype=float)
    u2 = np.asarray(turn_rates, dtype=float)
    phi = 0.5 * u2 * dt
    psi_after = pose0[2] + dt * np.cumsum(u2, axis=-1)
    psi_before = psi_after - 2.0 * phi
    chord = speed * dt * sinc(phi)
    dx = np.cumsum(chord * np.cos(psi_before + phi), axis=-1)
    dy = np.cumsum(chord * np.sin(psi_before + phi), axis=-1)
    zeros = np.zeros(u2.shape[:-1] + (1,))
    x = pose0[0] + np.concatenate([zeros, dx], axis=-1)
    y = pose0[1] + np.concatenate([zeros, dy], axis=-1)
    psi = np.concatenate([zeros + pose0[2], psi_after], axis=-1)
    return np.stack([x, y, psi], axis=-1)


def wrap_angle(angle: ArrayLike) -> NDArray[np.float64]:
    """Wrap angles to ``[-pi, pi)``."""
    return (np.asarray(angle, dtype=float) + np.pi) % (2.0 * np.pi) - np.pi
