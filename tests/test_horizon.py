"""Adaptive horizon (eqs. 34-35) with the Table 2 presets, docs/readings.md#adaptive-horizon-eq-34-table-2 reading."""

import numpy as np
import pytest

from arhc.sim import horizon
from arhc.sim.horizon import TABLE2, control_steps, effective_speed, n_stages, planning_horizon, shift_plan

R, U, TS = 50.0, 10.0, 0.5


def stages(name, rate=0.0, new=False):
    s = TABLE2[name]
    return n_stages(planning_horizon(s, R, U, effective_speed(U, rate, s.w3), new), TS)


def test_fixed_horizons():
    for rate in (0.0, -3.0, -30.0):
        for new in (False, True):
            assert stages("Short", rate, new) == 3
    assert stages("Long", -5.0) == 10


def test_adapt0_long_except_new_landmark():
    assert stages("Adapt0", -5.0) == 10
    assert stages("Adapt0", -5.0, new=True) == 3


def test_adaptive_shrinks_with_information_velocity():
    for name in ("Adapt1", "Adapt2", "Adapt3"):
        values = [stages(name, rate) for rate in (0.0, -0.5, -2.0, -10.0, -100.0, -1000.0)]
        assert values[0] == 10 and values[-1] == 3
        assert all(a >= b for a, b in zip(values, values[1:]))
    assert stages("Adapt3", -1.0) < stages("Adapt2", -1.0) <= stages("Adapt1", -1.0)


def test_effective_speed_clamped():
    assert effective_speed(10.0, 2.0, -1.0) == 10.0  # uncertainty growth does not lengthen beyond Long
    assert effective_speed(10.0, -2.0, -1.0) == 12.0


def test_effective_speed_magnitude_reacts_to_growth_and_decay():
    for rate in (-2.0, 2.0):
        assert effective_speed(10.0, rate, -1.0, magnitude=True) == 12.0
    # where eq. 36 holds (rate <= 0) both forms agree
    for rate in (0.0, -0.3, -7.0):
        assert effective_speed(10.0, rate, -10.0, magnitude=True) == effective_speed(10.0, rate, -10.0)


def test_control_horizon_is_a_fifth():
    assert control_steps(5.0, 0.05) == 20
    assert control_steps(1.5, 0.05) == 6
    with pytest.raises(ValueError, match="fraction"):
        control_steps(1.0, 0.05, fraction=0.0)


def test_bad_setting_rejected():
    with pytest.raises(ValueError, match="w3"):
        horizon.HorizonSetting("bad", 0.3, 1.0, 0.5)


def test_uncertainty_rate_uses_landmarks_seen_twice():
    rate = horizon.UncertaintyRate()
    cov = lambda s: np.array([np.eye(2) * s**2 / 2])  # sqrt(trace) = s
    assert rate.update(0.0, [1], cov(10.0)) == 0.0
    assert rate.update(0.5, [1], cov(9.0)) == pytest.approx(-2.0)
    # a new landmark alone (not seen at the previous epoch) gives no difference
    assert rate.update(1.0, [2], cov(30.0)) == 0.0


def test_shift_plan():
    np.testing.assert_allclose(shift_plan([1.0, 2.0, 3.0], 0.5, 0.5, 4), [2.0, 3.0, 3.0, 3.0])
    np.testing.assert_allclose(shift_plan([1.0, 2.0, 3.0], 0.3, 0.5, 2), [1.0, 2.0])
