"""Seeded forests and random streams."""

import numpy as np
import pytest

from arhc.sim.world import Forest, make_forest, seed_streams


def test_same_seed_same_forest_and_streams():
    a, b = seed_streams("forest", 3), seed_streams("forest", 3)
    np.testing.assert_array_equal(make_forest(a["forest"]).positions, make_forest(b["forest"]).positions)
    assert a["sensors"].normal() == b["sensors"].normal()
    c = seed_streams("forest", 4)
    assert not np.array_equal(make_forest(c["forest"]).positions, make_forest(seed_streams("forest", 3)["forest"]).positions)


def test_forest_respects_area_spacing_and_clearance():
    forest = make_forest(np.random.default_rng(0), n_trees=100, min_spacing=8.0, clear_radius=10.0)
    p = forest.positions
    assert p.shape == (100, 2)
    assert p[:, 0].min() >= 0 and p[:, 0].max() <= 300 and abs(p[:, 1]).max() <= 100
    d = np.linalg.norm(p[:, None] - p[None], axis=-1) + np.eye(100) * 1e9
    assert d.min() >= 8.0
    for point in ((0, -15), (270, 0)):
        assert np.linalg.norm(p - point, axis=1).min() >= 10.0


def test_clearance():
    forest = Forest(np.array([[0.0, 0.0], [10.0, 0.0]]), trunk_radius=0.5)
    np.testing.assert_allclose(forest.clearance([[3.0, 4.0], [10.0, 1.0]]), [4.5, 0.5])


def test_bad_input():
    with pytest.raises(ValueError, match="seed"):
        seed_streams("forest", -1)
    with pytest.raises(ValueError, match="could not place"):
        make_forest(np.random.default_rng(0), n_trees=1000, min_spacing=20.0, max_tries=2000)


def test_one_point_clearance_is_the_batch_value_bit_for_bit():
    rng = np.random.default_rng(7)
    forest = Forest(rng.uniform(-100.0, 100.0, (100, 2)), trunk_radius=0.5)
    points = rng.uniform(-120.0, 120.0, (200, 2))
    assert np.array_equal([forest.clearance(p) for p in points], forest.clearance(points))
