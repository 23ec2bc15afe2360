"""Target intercept (Sec. V.C): the target region is a terminal set, the run lasts its full 13 s."""

from dataclasses import replace

import numpy as np
import pytest

from arhc.sim import simulation
from arhc.sim.missions import run_scenario
from arhc.sim.planner import plan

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


def captured_replans(monkeypatch, setting: str, seed: int, params: dict | None = None) -> list[tuple]:
    """Every re-plan of one intercept run: (problem, planner keywords, rng state before it, result)."""
    captured = []
    original = simulation.plan

    def spy(problem, **kw):
        state = kw["rng"].bit_generator.state
        result = original(problem, **kw)
        captured.append((problem, kw, state, result))
        return result

    monkeypatch.setattr(simulation, "plan", spy)
    run_scenario("intercept", setting, seed, params)
    return captured


def shift_without_information(problem, kw, state, result, w_nav0: float | None = None) -> float:
    """Largest change of the planned path [m] when the same problem is re-solved without J_info."""
    weights = problem.weights if w_nav0 is None else replace(problem.weights, w_nav0=w_nav0, w_goal=w_nav0)
    rng = np.random.default_rng()
    rng.bit_generator.state = state
    with_info = plan(replace(problem, weights=weights), backend=kw["backend"], warm_start=kw["warm_start"], rng=rng)
    rng.bit_generator.state = state
    without = plan(replace(problem, weights=replace(weights, w_info0=0.0)), backend=kw["backend"],
                   warm_start=kw["warm_start"], rng=rng)
    return float(np.max(np.linalg.norm(with_info.poses[:, :2] - without.poses[:, :2], axis=1)))


def test_why_cases_2_to_4_coincide_the_information_term_moves_no_plan(monkeypatch):
    """Table 6's Cases 2-4 fly the same path here (the paper's differ); this is the measured reason.

    With the paper's W_info0 = 2e-5, the information cost per stage is at most W_info0 times the
    smallest eigenvalue of P_rel (about 1 m^2 once the target has been seen), while the
    navigation cost of Case2 (W_nav0 = 3.7e-7) is W_nav0 d^2 with d ~ 10-100 m: removing the
    information term moves no plan of the approach.  With W_nav0 a thousand times below Case2's,
    the same test sees the information term steer.
    """
    approach = captured_replans(monkeypatch, "Case2", 0)[:5]
    assert max(shift_without_information(*replan) for replan in approach) < 0.5
    assert max(shift_without_information(*replan, w_nav0=3.7e-10) for replan in approach) > 1.0
