"""Target intercept (Sec. V.C): the target region is a terminal set, the run lasts its full 13 s."""

import numpy as np
import pytest

from arhc.missions import run_scenario

pytestmark = pytest.mark.slow


def test_known_target_is_hit_not_orbited():
    # with an almost exact prior the estimate is the target: heading straight at it must pass
    # through it (the squared-distance cost alone makes the 10 m-radius vehicle orbit at ~10 m)
    for seed in range(3):
        result = run_scenario("intercept", "Case4", seed, {"target_prior_sigma2_m2": 1e-4}).result
        leg = result["legs"][0]
        assert result["cap_m"] < 0.5
        assert leg["reached"]
        assert leg["sim_time_s"] == pytest.approx(13.0)


def test_uncertain_target_case4_closer_than_turn_radius():
    caps = [run_scenario("intercept", "Case4", seed).result["cap_m"] for seed in range(5)]
    assert np.median(caps) < 2.0
    assert max(caps) < 10.0
