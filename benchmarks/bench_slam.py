"""CPU cost of the bearings-only UKF SLAM per simulated second (docs/performance.md#performance-targets target: <= 3 ms).

Two flights of 60 s through the 100-tree forest of seed 0 at 10 m/s with the turning control
``u2(t) = 0.3 cos(0.2 t)``, IMU at 20 Hz and camera at 2 Hz:

* ``100 landmarks in the state``: all 100 trees are given as a prior map (1 m standard
  deviation) before take-off, so every predict and update carries the full 208-state
  covariance;
* ``discovery``: trees are initialised on first sight (the navigation mission).

Only the SLAM calls (``predict``, ``update``) are timed, with ``time.process_time``; run with
``OPENBLAS_NUM_THREADS=1`` (set below if unset) so BLAS does not spread over both cores.

    python benchmarks/bench_slam.py
"""

from __future__ import annotations

import os

from arhc import numerics  # before numpy: one thread, the same kernels as the runs

numerics.apply()

import time  # noqa: E402

import numpy as np  # noqa: E402

from arhc.sim.dynamics import step  # noqa: E402
from arhc.sim.sensors import Camera, Imu, ImuSimulator, unicycle_specific_force  # noqa: E402
from arhc.sim.slam import BearingSlam, vehicle_prior_covariance  # noqa: E402
from arhc.sim.world import make_forest, seed_streams  # noqa: E402

SPEED, DT, DURATION = 10.0, 0.05, 60.0


def fly(prior_map: bool, seed: int = 0) -> dict[str, float]:
    """Fly one benchmark flight; return CPU ms per simulated second and the update statistics."""
    streams = seed_streams("forest", seed)
    forest = make_forest(streams["forest"])
    rng = streams["sensors"]
    imu, camera = Imu(), Camera()
    imu_sim = ImuSimulator(imu, rng)
    pose = np.array([0.0, -15.0, 0.0])
    slam = BearingSlam(np.array([*pose, SPEED, 0.0, 0.0, 0.0, 0.0]), vehicle_prior_covariance(imu, 0.1, 0.01, 0.1), imu, camera)
    if prior_map:
        n = len(forest.positions)
        slam.add_landmark_priors(np.arange(n), forest.positions + rng.standard_normal((n, 2)), np.tile(np.eye(2), (n, 1, 1)))
    steps_per_frame = round(1.0 / (camera.rate_hz * DT))
    cpu, in_view, size = 0.0, [], []
    steps = round(DURATION / DT)
    for k in range(steps):
        if k % steps_per_frame == 0:
            ids, bearings = camera.measure(pose, forest.positions, rng)
            start = time.process_time()
            slam.update(ids, bearings)
            cpu += time.process_time() - start
            in_view.append(len(ids))
            size.append(len(slam.landmark_ids))
        turn_rate = float(np.clip(0.3 * np.cos(0.2 * k * DT), -1.0, 1.0))
        gyro, accel = imu_sim.measure(turn_rate, unicycle_specific_force(SPEED, turn_rate), DT)
        start = time.process_time()
        slam.predict(gyro, accel, DT)
        cpu += time.process_time() - start
        pose = step(pose, turn_rate, SPEED, DT)
    return {
        "ms_per_s": 1e3 * cpu / DURATION,
        "in_view_mean": float(np.mean(in_view)),
        "in_view_max": int(np.max(in_view)),
        "landmarks_final": size[-1],
        "consider": slam.consider_updates,
        "skipped": slam.skipped,
    }


def main() -> None:
    print(f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}, {DURATION:.0f} s flight, IMU 20 Hz, vision 2 Hz")
    fly(prior_map=True)  # warm-up (imports, caches)
    for label, prior_map in (("100 landmarks in the state", True), ("discovery (init on sight)", False)):
        runs = [fly(prior_map) for _ in range(3)]
        best = min(runs, key=lambda r: r["ms_per_s"])
        print(
            f"{label:28s}: {best['ms_per_s']:.2f} ms CPU per simulated second (best of 3; target <= 3 ms); "
            f"landmarks in state {best['landmarks_final']}, in view per update mean {best['in_view_mean']:.1f} "
            f"max {best['in_view_max']}; consider updates {best['consider']}, skipped {best['skipped']}"
        )


if __name__ == "__main__":
    main()
