"""Bearings-only tracking (BOT) example of the paper's Figure 4 (Sec. III).

Two UAVs leave the origin with constant velocities ``[10, 0]`` and ``[0, 10]`` m/s and take
bearing measurements (noise ``sigma = 0.01`` rad, 360 deg field of view) of a static target at
``[500, 500]`` m.  The FIM of the target position follows eq. 23 with ``Phi = I``, ``Q = 0``
(static target), one bearing term (eq. 32's summand) per UAV and measurement, initialised by
``P0^-1`` (eq. 28).  The D, A and E criteria (eqs. 29-31) of it, and their rates, are computed
for UAV 1 alone (``'single'``) and for both UAVs (``'cooperative'``).

The paper leaves these unstated; the values chosen here are the module constants below:

* ``MEASUREMENT_RATE_HZ = 2``: the paper's vision rate.  Measurements at ``t_k = k / rate``,
  ``k >= 1``; ``t = 0`` carries the prior only.
* ``PRIOR_COVARIANCE = 100^2 I`` m^2: a weak prior (100 m standard deviation at 707 m range).
* ``DURATION_S = 150``: three times the closest-approach time, long enough for the information
  to flatten.

Information velocity and acceleration are *backward* differences over one measurement interval
``dt``: ``v_k = (eta_k - eta_{k-1}) / dt`` and ``a_k = (v_k - v_{k-1}) / dt`` (``NaN`` where
undefined, i.e. ``v_0``, ``a_0``, ``a_1``).  With this choice the A-optimality velocity is
exactly the information of the measurements taken at ``t_k`` per unit time,
``sum_uav 1 / (r_k^2 sigma^2 dt)``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray

from arhc.atomic import OutputSet, text_writer
from arhc.sim.information import bearing_information, eta_a, eta_d, eta_e, fim_update, initial_information

UAV_VELOCITIES = np.array([[10.0, 0.0], [0.0, 10.0]])  # m/s, paper
UAV_STARTS = np.zeros((2, 2))  # m, paper: both start at the origin
TARGET = np.array([500.0, 500.0])  # m, paper
BEARING_SIGMA = 0.01  # rad, paper
MEASUREMENT_RATE_HZ = 2.0  # unstated by the paper: its vision rate
PRIOR_COVARIANCE = 100.0**2 * np.eye(2)  # m^2, unstated by the paper
DURATION_S = 150.0  # s, unstated by the paper

CRITERIA = {"D": eta_d, "A": eta_a, "E": eta_e}
CASES = ("single", "cooperative")  # UAV 1 only; all UAVs
COLUMNS = ["t", "criterion", "case", "information", "velocity", "acceleration"]


def _uav_arrays(uav_velocities: ArrayLike, uav_starts: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    velocities = np.asarray(uav_velocities, dtype=float)
    starts = np.asarray(uav_starts, dtype=float)
    if velocities.ndim != 2 or velocities.shape[1] != 2 or len(velocities) == 0:
        raise ValueError(f"uav_velocities must be (n_uav >= 1, 2), got shape {velocities.shape}")
    if starts.shape != velocities.shape:
        raise ValueError(f"uav_starts must have the shape of uav_velocities {velocities.shape}, got {starts.shape}")
    return velocities, starts


def cap_times(
    uav_velocities: ArrayLike = UAV_VELOCITIES,
    uav_starts: ArrayLike = UAV_STARTS,
    target: ArrayLike = TARGET,
) -> NDArray[np.float64]:
    """Time [s] of each UAV's closest approach point (CAP) to the target, ``(n_uav,)``.

    For straight-line motion ``p(t) = p0 + v t`` the distance to ``target`` is smallest at
    ``t* = max(0, (target - p0) . v / |v|^2)`` (50 s for both UAVs of Fig. 4).
    """
    velocities, starts = _uav_arrays(uav_velocities, uav_starts)
    speed2 = np.sum(velocities**2, axis=1)
    if np.any(speed2 == 0.0):
        raise ValueError("uav_velocities contains a zero velocity: the closest approach is undefined")
    toward = np.sum((np.asarray(target, dtype=float) - starts) * velocities, axis=1)
    return np.maximum(0.0, toward / speed2)


def bot_example(
    *,
    uav_velocities: ArrayLike = UAV_VELOCITIES,
    uav_starts: ArrayLike = UAV_STARTS,
    target: ArrayLike = TARGET,
    bearing_sigma: float = BEARING_SIGMA,
    measurement_rate_hz: float = MEASUREMENT_RATE_HZ,
    prior_covariance: ArrayLike = PRIOR_COVARIANCE,
    duration_s: float = DURATION_S,
) -> pd.DataFrame:
    """Information, information velocity and acceleration of the Fig. 4 BOT example.

    Parameters
    ----------
    uav_velocities, uav_starts : (n_uav, 2) constant velocities [m/s] and start positions [m];
        UAV 1 (row 0) is the ``'single'`` case, all rows the ``'cooperative'`` case.
    target : (2,) static target position [m].
    bearing_sigma : bearing noise standard deviation [rad].
    measurement_rate_hz : bearing measurements per second per UAV.
    prior_covariance : (2, 2) symmetric positive-definite ``P0`` [m^2] (eq. 28).
    duration_s : simulated time [s]; at least two measurement intervals.

    Returns
    -------
    Long-form frame with columns ``t`` [s], ``criterion`` (``'D'``, ``'A'``, ``'E'``), ``case``
    (``'single'``, ``'cooperative'``), ``information`` (eqs. 29-31), ``velocity`` [per s] and
    ``acceleration`` [per s^2] (backward differences, see the module docstring).
    """
    velocities, starts = _uav_arrays(uav_velocities, uav_starts)
    target = np.asarray(target, dtype=float)
    if target.shape != (2,):
        raise ValueError(f"target must be (2,), got shape {target.shape}")
    for name, value in (("measurement_rate_hz", measurement_rate_hz), ("duration_s", duration_s)):
        if not np.isfinite(value) or value <= 0.0:
            raise ValueError(f"{name} must be a positive finite number, got {value}")
    p0 = np.asarray(prior_covariance, dtype=float)
    if p0.shape != (2, 2) or not np.allclose(p0, p0.T) or np.any(np.linalg.eigvalsh(p0) <= 0.0):
        raise ValueError(f"prior_covariance must be a symmetric positive-definite (2, 2) matrix, got {p0.tolist()}")
    dt = 1.0 / measurement_rate_hz
    n_steps = int(np.floor(duration_s * measurement_rate_hz + 1e-9))
    if n_steps < 2:
        raise ValueError(f"duration_s = {duration_s} gives {n_steps} measurement(s); at least 2 are needed")

    t = dt * np.arange(n_steps + 1)
    positions = starts[:, None, :] + velocities[:, None, :] * t[:, None]  # (n_uav, K+1, 2)
    per_uav = bearing_information(target - positions, bearing_sigma)  # (n_uav, K+1, 2, 2)
    i_z = np.stack([per_uav[:1].sum(axis=0), per_uav.sum(axis=0)])  # (case, K+1, 2, 2)

    info = np.empty_like(i_z)
    info[:, 0] = initial_information(p0)
    identity, no_noise = np.eye(2), np.zeros((2, 2))  # static target: Phi = I, Q = 0
    for k in range(1, n_steps + 1):
        info[:, k] = fim_update(info[:, k - 1], identity, no_noise, i_z[:, k])

    frames = []
    for criterion, eta in CRITERIA.items():
        values = eta(info)  # (case, K+1)
        velocity = np.full_like(values, np.nan)
        velocity[:, 1:] = np.diff(values, axis=1) / dt
        acceleration = np.full_like(values, np.nan)
        acceleration[:, 2:] = np.diff(velocity[:, 1:], axis=1) / dt
        for c, case in enumerate(CASES):
            frames.append(
                pd.DataFrame(
                    {
                        "t": t,
                        "criterion": criterion,
                        "case": case,
                        "information": values[c],
                        "velocity": velocity[c],
                        "acceleration": acceleration[c],
                    }
                )
            )
    return pd.concat(frames, ignore_index=True)[COLUMNS]


def case_cap_times(**cap_params: ArrayLike) -> dict[str, NDArray[np.float64]]:
    """CAP times per case: UAV 1's for ``'single'``, every UAV's for ``'cooperative'``.

    Keyword arguments are those of :func:`cap_times`.
    """
    caps = cap_times(**cap_params)
    return {"single": caps[:1], "cooperative": caps}


def write_example(data_path: Path | str, cap_times_path: Path | str) -> None:
    """Compute the default example and write its data (CSV, :func:`bot_example`) and the CAP
    times per case (JSON, :func:`case_cap_times`), together or not at all (``arhc.atomic.OutputSet``).
    Figure 4 (:mod:`arhc.report.figures.fig04`) and its claims read these two files."""
    outputs = OutputSet({"data": Path(data_path), "cap_times": Path(cap_times_path)})
    try:
        frame = bot_example()
        caps = {case: [float(t) for t in times] for case, times in case_cap_times().items()}
        outputs.commit({"data": text_writer(frame.to_csv(index=False)), "cap_times": text_writer(json.dumps(caps, indent=1) + "\n")})
    except BaseException:
        outputs.discard()
        raise


def read_cap_times(path: Path | str) -> dict[str, NDArray[np.float64]]:
    """The CAP times per case written by :func:`write_example`."""
    return {case: np.asarray(times, dtype=float) for case, times in json.loads(Path(path).read_text()).items()}
