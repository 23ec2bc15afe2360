"""The ``arhc`` command line: version, help with every valid value, the one line of a run."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from arhc import __version__
from arhc.cli import main, summary_line
from arhc.sim.missions import SCENARIOS, settings


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code == 0
    assert capsys.readouterr().out.strip() == f"arhc {__version__}"


def test_run_help_lists_every_option_scenario_and_setting(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit):
        main(["run", "--help"])
    text = capsys.readouterr().out
    for option in ("--scenario", "--setting", "--seed", "--out", "--trace", "--params"):
        assert option in text
    lines = {line.split()[0]: line.split(None, 1)[1] for line in text.splitlines() if line[:2] == "  " and line[2:3] != " " and line.split()[0] in SCENARIOS}
    assert {name: value.split(", ") for name, value in lines.items()} == {name: settings(name) for name in SCENARIOS}
    assert "``" not in text  # no raw reStructuredText


def test_summary_line_names_file_reached_legs_and_costs() -> None:
    legs = [{"name": "there", "reached": True, "cost": 65953.2}, {"name": "back", "reached": False, "cost": None}]
    assert summary_line(Path("out/r.json"), legs) == "out/r.json: legs reached 1/2 (there), cost 6.595e+04 + nan"


def test_a_successful_run_prints_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run.json"
    assert main(["run", "--scenario", "intercept", "--setting", "Case4", "--seed", "0", "--out", str(out)]) == 0
    printed = capsys.readouterr().out.splitlines()
    assert printed == [summary_line(out, json.loads(out.read_text())["legs"])]
