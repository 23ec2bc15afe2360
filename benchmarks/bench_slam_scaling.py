"""How the SLAM update scales with the map: ms per update at 100 / 300 / 1000 landmarks.

A full-covariance update cannot beat O(m n^2): it changes the whole n x n covariance by a rank-m
term (m bearings in view, n the state size).  Beside each update this measures that floor in the
same run: one BLAS rank-m update ``P -= G G^T`` of a matrix of the same size.  The map's
landmarks are given as a prior (1 m); ``IN_VIEW`` of them lie ahead of the vehicle, the rest out
of range, so every update fuses the same number of bearings.  Growth exponents are the log-log
slopes from 100 to 1000 landmarks.

    python benchmarks/bench_slam_scaling.py
"""

from __future__ import annotations

import os

from arhc import numerics  # before numpy: one thread, the same kernels as the runs

numerics.apply()

import time  # noqa: E402

import numpy as np  # noqa: E402

from arhc.sim.sensors import Camera, Imu  # noqa: E402
from arhc.sim.slam import BearingSlam, vehicle_prior_covariance  # noqa: E402

IN_VIEW = 8
SIZES = (100, 300, 1000)
REPEATS = 40


def slam_with_map(n_landmarks: int, rng: np.random.Generator) -> tuple[BearingSlam, np.ndarray]:
    """A SLAM at the origin (heading +x) with ``n_landmarks`` mapped, ``IN_VIEW`` of them in view."""
    imu, camera = Imu(), Camera()
    ahead = np.column_stack([rng.uniform(15.0, 45.0, IN_VIEW), rng.uniform(-10.0, 10.0, IN_VIEW)])
    far = np.column_stack([rng.uniform(200.0, 2000.0, n_landmarks - IN_VIEW), rng.uniform(-2000.0, 2000.0, n_landmarks - IN_VIEW)])
    positions = np.vstack([ahead, far])
    slam = BearingSlam(np.array([0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 0.0]), vehicle_prior_covariance(imu, 0.1, 0.01, 0.1), imu, camera)
    slam.add_landmark_priors(np.arange(n_landmarks), positions + rng.standard_normal(positions.shape),
                             np.tile(np.eye(2), (n_landmarks, 1, 1)))
    return slam, positions


def ms_per_update(n_landmarks: int) -> tuple[float, float, int]:
    """(update ms, rank-m BLAS floor ms, state size), best of ``REPEATS``."""
    rng = np.random.default_rng(n_landmarks)
    slam, positions = slam_with_map(n_landmarks, rng)
    camera = Camera()
    ids, bearings = camera.measure(np.zeros(3), positions, rng)
    update, floor = [], []
    size = 8 + 2 * n_landmarks
    matrix = np.eye(size)
    gain = rng.standard_normal((size, len(ids))) * 1e-3
    for _ in range(REPEATS):
        start = time.process_time()
        slam.update(ids, bearings)
        update.append(time.process_time() - start)
        start = time.process_time()
        matrix -= gain @ gain.T
        floor.append(time.process_time() - start)
    return 1e3 * min(update), 1e3 * min(floor), size


def main() -> None:
    ms_per_update(SIZES[0])  # warm-up: numba cache, BLAS threads
    rows = {n: ms_per_update(n) for n in SIZES}
    print(f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}, {IN_VIEW} bearings per update, best of {REPEATS}")
    print(f"{'landmarks':>9s} {'state':>6s} {'update ms':>10s} {'floor ms':>9s} {'ratio':>6s}")
    for n, (update, floor, size) in rows.items():
        print(f"{n:9d} {size:6d} {update:10.3f} {floor:9.3f} {update / floor:6.2f}")
    (u0, f0, s0), (u1, f1, s1) = rows[SIZES[0]], rows[SIZES[-1]]
    print(f"growth exponent in the state size, {SIZES[0]} -> {SIZES[-1]} landmarks: update "
          f"{np.log(u1 / u0) / np.log(s1 / s0):.2f}, floor {np.log(f1 / f0) / np.log(s1 / s0):.2f} (O(n^2) is 2)")


if __name__ == "__main__":
    main()
