"""The direct dependencies are pinned in one place (pyproject.toml); the copies must agree."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def pins(lines: list[str]) -> dict[str, str]:
    """``name==version`` requirement strings -> {normalised name: version}."""
    out = {}
    for line in lines:
        match = re.fullmatch(r"\s*([A-Za-z0-9_.\-]+)==([^\s;#]+).*", line)
        if match:
            out[re.sub(r"[-_.]+", "-", match.group(1)).lower()] = match.group(2)
    return out


def test_lock_and_conda_env_pin_the_direct_dependencies_as_pyproject() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    direct = pins(project["dependencies"])
    lock = pins((ROOT / "requirements.lock").read_text().splitlines())
    env = yaml.safe_load((ROOT / "workflow/envs/arhc.yaml").read_text())
    conda = pins(next(d["pip"] for d in env["dependencies"] if isinstance(d, dict)))
    assert len(direct) == len(project["dependencies"]), "every direct dependency is pinned with =="
    assert {name: lock.get(name) for name in direct} == direct, "requirements.lock disagrees with pyproject.toml"
    assert conda == direct, "workflow/envs/arhc.yaml disagrees with pyproject.toml"
    for extra in project["optional-dependencies"].values():
        extra_pins = pins(extra)
        assert {name: lock.get(name) for name in extra_pins} == extra_pins, "an extra is pinned differently in the lock"
