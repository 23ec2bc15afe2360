"""Closed-loop navigation (Sec. V.A.1): horizon semantics of Table 2, reproducibility, CLI errors."""

import json
import subprocess
import sys

import numpy as np
import pytest

from arhc.cli import main
from arhc.sim.missions import run_scenario

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def traces():
    out = {}
    for setting in ("Short", "Long", "Adapt0", "Adapt1", "Adapt3"):
        run = run_scenario("nav-fixed", setting, 0, record=True)
        out[setting] = (run.result, run.trace)
    return out


def test_every_leg_reaches_its_goal_without_collision(traces):
    for setting, (result, _) in traces.items():
        for leg in result["legs"]:
            assert leg["reached"], (setting, leg["name"])
            assert leg["collisions"] == 0, (setting, leg["name"])


def test_fixed_horizons(traces):
    assert set(traces["Short"][1]["replan_horizon_s"]) == {1.5}
    assert set(traces["Long"][1]["replan_horizon_s"]) == {5.0}


def test_adapt0_is_long_except_on_new_landmarks(traces):
    trace = traces["Adapt0"][1]
    horizon, new = trace["replan_horizon_s"], trace["replan_new_landmark"].astype(bool)
    assert np.all(horizon[new] == 1.5) and np.all(horizon[~new] == 5.0)
    assert new.any() and (~new).any()


def test_adaptive_horizons_between_and_longer_on_the_way_back(traces):
    for setting in ("Adapt1", "Adapt3"):
        result, trace = traces[setting]
        horizon = trace["replan_horizon_s"]
        assert horizon.min() >= 1.5 and horizon.max() <= 5.0
        there, back = (leg["mean_horizon_s"] for leg in result["legs"])
        assert back > there, setting


def test_same_seed_same_result_apart_from_timing():
    def strip(result):
        legs = [{k: v for k, v in leg.items() if k != "comp_s"} for leg in result["legs"]]
        return {**{k: v for k, v in result.items() if k not in ("wall_s", "comp_s", "legs")}, "legs": legs}

    a, b = run_scenario("nav-fixed", "Adapt2", 1).result, run_scenario("nav-fixed", "Adapt2", 1).result
    assert json.dumps(strip(a), sort_keys=True) == json.dumps(strip(b), sort_keys=True)


@pytest.mark.parametrize(
    "args, message",
    [
        (["--scenario", "nav-forest", "--setting", "Long", "--seed", "0"], "unknown scenario 'nav-forest'"),
        (["--scenario", "nav-fixed", "--setting", "Medium", "--seed", "0"], "unknown setting 'Medium'"),
        (["--scenario", "nav-fixed", "--setting", "Long", "--seed", "-3"], "seed"),
    ],
)
def test_cli_rejects_bad_input_without_output(tmp_path, capsys, args, message):
    out = tmp_path / "run.json"
    assert main(["run", *args, "--out", str(out)]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_cli_rejects_unknown_parameter(tmp_path, capsys):
    params = tmp_path / "p.yaml"
    params.write_text("n_trees: 10\nspeeed: 3\n")
    out = tmp_path / "run.json"
    assert main(["run", "--scenario", "nav-fixed", "--setting", "Long", "--seed", "0", "--out", str(out), "--params", str(params)]) == 2
    assert "unknown parameter 'speeed'" in capsys.readouterr().err
    assert not out.exists()


def test_console_script_runs(tmp_path):
    out = tmp_path / "run.json"
    done = subprocess.run([sys.executable, "-m", "arhc.cli", "run", "--scenario", "intercept", "--setting", "Case4",
                           "--seed", "0", "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    result = json.loads(out.read_text())
    assert {"scenario", "setting", "seed", "legs", "cap_m", "trace_P_final_m2"} <= set(result)
