"""Seeded worlds: forests of trees (paper Sec. V.A-B) and the random streams of one run.

Every run is keyed by ``(family, seed)``: the forest, the sensor noise and the planner's random
search each draw from their own child of one ``numpy.random.SeedSequence``.  All horizon
settings of a seed therefore fly the same forest with the same noise streams (paired
comparison, docs/readings.md#forests-and-paired-seeds).
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

STREAMS = ("forest", "sensors", "planner", "prior")


def seed_streams(family: str, seed: int) -> dict[str, np.random.Generator]:
    """Independent generators for one ``(family, seed)``, one per name in ``STREAMS``.

    ``family`` names the scenarios that share forests (e.g. all navigation variants use
    ``"forest"``); ``crc32`` keeps the key stable across Python processes.
    """
    if seed < 0:
        raise ValueError(f"seed must be >= 0, got {seed}")
    root = np.random.SeedSequence([int(seed), zlib.crc32(family.encode())])
    return {name: np.random.default_rng(child) for name, child in zip(STREAMS, root.spawn(len(STREAMS)))}


@dataclass(frozen=True)
class Forest:
    """True tree positions ``(N, 2)`` [m] and the trunk radius [m] (a collision is closer than it)."""

    positions: NDArray[np.float64]
    trunk_radius: float = 0.5

    def clearance(self, points: ArrayLike) -> NDArray[np.float64]:
        """Distance from each point ``(..., 2)`` to the nearest trunk surface [m]."""
        points = np.asarray(points, dtype=float)
        if len(self.positions) == 0:
            return np.full(points.shape[:-1], np.inf)
        if points.shape == (2,):
            # one point (the 20 Hz truth): the batch value below, bit for bit, in one compiled call
            return point_clearance(points[0], points[1], self.positions, self.trunk_radius)
        d = np.linalg.norm(points[..., None, :] - self.positions, axis=-1)
        return d.min(axis=-1) - self.trunk_radius


@numba.njit(cache=True)
def point_clearance(x, y, positions, trunk_radius):
    """``min_i ||(x, y) - positions_i|| - trunk_radius``: the two squares summed as ``norm`` does,
    ``sqrt`` once after the minimum (monotone and correctly rounded, so the same bits)."""
    nearest = np.inf
    for i in range(positions.shape[0]):
        dx, dy = x - positions[i, 0], y - positions[i, 1]
        nearest = min(nearest, dx * dx + dy * dy)
    return np.sqrt(nearest) - trunk_radius


def make_forest(
    rng: np.random.Generator,
    n_trees: int = 100,
    x_range: tuple[float, float] = (0.0, 300.0),
    y_range: tuple[float, float] = (-100.0, 100.0),
    keep_clear: ArrayLike = ((0.0, -15.0), (270.0, 0.0)),
    clear_radius: float = 10.0,
    min_spacing: float = 8.0,
    trunk_radius: float = 0.5,
    max_tries: int = 100_000,
) -> Forest:
    """Uniformly scattered trees by rejection sampling.

    Trees are kept ``clear_radius`` away from the points in ``keep_clear`` (start, goal) and
    ``min_spacing`` apart (default 2·r_safe, so fixed-radius safety discs do not merge into
    walls; the paper does not state a spacing).
    """
    if n_trees < 0:
        raise ValueError(f"n_trees must be >= 0, got {n_trees}")
    clear = np.atleast_2d(np.asarray(keep_clear, dtype=float)).reshape(-1, 2)
    trees: list[NDArray[np.float64]] = []
    for _ in range(max_tries):
        if len(trees) == n_trees:
            break
        p = np.array([rng.uniform(*x_range), rng.uniform(*y_range)])
        if len(clear) and np.min(np.linalg.norm(clear - p, axis=1)) < clear_radius:
            continue
        if trees and np.min(np.linalg.norm(np.array(trees) - p, axis=1)) < min_spacing:
            continue
        trees.append(p)
    else:
        raise ValueError(f"could not place {n_trees} trees {min_spacing} m apart in the given area")
    return Forest(np.array(trees).reshape(-1, 2), trunk_radius)
