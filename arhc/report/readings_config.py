"""The readings of the configuration: which alternatives run, on which scenarios and seeds, with which overrides.

The config's ``readings`` section (config/config.yaml, config/README.md) names, for each
quantity the paper leaves unstated, its alternatives; :func:`readings_of` turns it into
:class:`Reading` s and :func:`reading_params` gives a scenario's overrides under one.  Standard
library only: the workflow builds its reading jobs from these while parsing, without loading the
numerical stack (:mod:`arhc.report.paper_readings` judges the readings' results).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

#: Tables whose deviating cells are judged under each reading.
JUDGED_TABLES = ("table2", "table4", "table6")
DEFAULT = "default"


@dataclass(frozen=True)
class Reading:
    """One alternative of an unstated quantity: its overrides, the scenarios and seeds it runs."""

    name: str
    quantity: str
    scenarios: tuple[str, ...]
    params: Mapping[str, Any]
    seeds: tuple[int, ...]


def readings_of(section: Mapping[str, Any]) -> dict[str, Reading]:
    """The alternatives of the config's ``readings`` section by name (names are unique)."""
    out: dict[str, Reading] = {}
    for quantity, spec in section["quantities"].items():
        seeds = spec.get("seeds", section["seeds"])
        for name, params in spec["alternatives"].items():
            if name in out or name == DEFAULT:
                raise ValueError(f"config readings.quantities.{quantity}.alternatives: the name {name!r} is used twice or reserved")
            span = tuple(range(seeds["first"], seeds["first"] + seeds["count"]))
            out[name] = Reading(name, quantity, tuple(spec["scenarios"]), dict(params), span)
    return out


#: Key of an alternative whose overrides differ by scenario (``{per_scenario: {scenario: overrides}}``,
#: e.g. the closest reading, whose first-sight prior is no parameter of the intercept).
PER_SCENARIO = "per_scenario"


def reading_params(scenario_params: Mapping[str, Any], reading: Reading, scenario: str) -> dict[str, Any]:
    """Overrides of ``scenario`` under ``reading``: the scenario's own, then the reading's (its
    overrides for this scenario when they differ by scenario)."""
    if PER_SCENARIO in reading.params:
        by_scenario = reading.params[PER_SCENARIO]
        if set(by_scenario) != set(reading.scenarios):
            raise ValueError(f"reading {reading.name!r}: {PER_SCENARIO} names {sorted(by_scenario)}, "
                             f"its scenarios are {sorted(reading.scenarios)}")
        return {**scenario_params, **by_scenario[scenario]}
    return {**scenario_params, **reading.params}


def seed_span(seeds: Iterable[int]) -> str:
    """Name of a block of consecutive seeds, ``0000-0009``: the default's claims on them are computed once."""
    seeds = list(seeds)
    if seeds != list(range(seeds[0], seeds[0] + len(seeds))):
        raise ValueError(f"readings: seeds must be consecutive, got {seeds}")
    return f"{seeds[0]:04d}-{seeds[-1]:04d}"
