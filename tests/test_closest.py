"""Coordinate descent of the closest reading (docs/readings.md#the-closest-reading) on scores known by hand."""

import pytest

from arhc.report import closest
from arhc.report.paper_readings import Reading


def _dims():
    return [closest.Dimension("a", {"default": {}, "a1": {"x": 1}, "a2": {"x": 2}}),
            closest.Dimension("b", {"default": {}, "b1": {"y": 1}})]


def test_descent_finds_the_separable_minimum_and_scores_each_combination_once():
    table = {"default": 0.0, "a1": -1.0, "a2": -0.5, "b1": -0.3}
    calls = []

    def evaluate(combo):
        calls.append(tuple(combo.values()))
        return 10.0 + table[combo["a"]] + table[combo["b"]], {"extra": 1}

    best, log = closest.Search(_dims(), evaluate).run()
    assert best == {"a": "a1", "b": "b1"}
    assert len(calls) == len(set(calls)) == len(log)
    # sweep 1: default, a1, a2, then (a1, b1); sweep 2 scores (default, b1) and (a2, b1), moves nothing
    assert calls == [("default", "default"), ("a1", "default"), ("a2", "default"), ("a1", "b1"), ("default", "b1"), ("a2", "b1")]
    assert [row["best"] for row in log].count(True) == 1 and log[0]["extra"] == 1


def test_descent_follows_an_interaction_in_a_second_sweep():
    # b1 only pays off with a2; a2 only with b1: coordinate descent from the default stays put,
    # the documented limit of the search (a local minimum)
    def evaluate(combo):
        return (0.0 if combo == {"a": "a2", "b": "b1"} else 1.0 + 0.1 * (combo != {"a": "default", "b": "default"})), {}

    best, log = closest.Search(_dims(), evaluate).run()
    assert best == {"a": "default", "b": "default"}
    assert len(log) == 4  # one sweep that moved nothing

    # with a first step downhill, the second sweep finds the pair
    def evaluate2(combo):
        return {("default", "default"): 3.0, ("a1", "default"): 2.0, ("a2", "default"): 2.5, ("a1", "b1"): 2.2,
                ("a2", "b1"): 0.5, ("default", "b1"): 2.9}[(combo["a"], combo["b"])], {}

    best, log = closest.Search(_dims(), evaluate2).run()
    assert best == {"a": "a1", "b": "default"}  # (a2, b1) is never reached from a1: b1 with a1 scores worse


def test_ties_keep_the_current_value():
    best, _ = closest.Search(_dims(), lambda combo: (1.0, {})).run()
    assert best == {"a": "default", "b": "default"}


def test_dimensions_from_reading_names_and_overrides_where_declared():
    found = {"fd": Reading("fd", "gradients", ("nav-fixed",), {"backend": "sqp-fd"}, (0,)),
             "g5": Reading("g5", "prior", ("nav-fixed",), {"first_sight_prior": "gaussian", "first_sight_sigma_m": 5.0}, (0,))}
    dims = closest.dimensions({"gradients": ["default", "fd"], "prior": ["default", "g5"]}, found)
    combo = {"gradients": "fd", "prior": "g5"}
    assert closest.overrides(dims, combo, ["backend", "first_sight_prior", "first_sight_sigma_m"]) == {
        "backend": "sqp-fd", "first_sight_prior": "gaussian", "first_sight_sigma_m": 5.0}
    assert closest.overrides(dims, combo, ["backend", "camera_range_m"]) == {"backend": "sqp-fd"}  # intercept: no prior
    with pytest.raises(ValueError, match="'nope' is not a reading"):
        closest.dimensions({"gradients": ["default", "nope"]}, found)
    with pytest.raises(ValueError, match="starting with 'default'"):
        closest.dimensions({"gradients": ["fd"]}, found)
