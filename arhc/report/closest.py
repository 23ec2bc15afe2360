"""The closest reading: which combination of the readings agrees best with the paper's tables.

docs/readings.md#the-closest-reading defines the score (``arhc.agreement``) and the search:
coordinate descent from the default over a few quantities, each a list of readings of the
config's ``readings`` section (or ``default``), every combination scored on the same small block
of seeds and never twice.  The result is a finding about what the paper probably did, not a
default; the pipeline then runs the best combination as the reading ``closest``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from arhc.report.paper_readings import Reading

DEFAULT = "default"
#: The alternative name of the best combination in the readings (config/closest_reading.yaml).
CLOSEST = "closest"


@dataclass(frozen=True)
class Dimension:
    """One quantity of the search and its values: a reading name (or ``default``) -> its overrides."""

    quantity: str
    values: Mapping[str, Mapping[str, Any]]


def dimensions(quantities: Mapping[str, Iterable[str]], readings: Mapping[str, Reading]) -> list[Dimension]:
    """The search's quantities, in order, from the config's ``closest.quantities`` (names of readings).

    Each list must start with ``default`` (the search starts there); an unknown reading name is an
    error naming it.
    """
    out = []
    for quantity, names in quantities.items():
        names = list(names)
        if not names or names[0] != DEFAULT or len(set(names)) != len(names):
            raise ValueError(f"config closest.quantities.{quantity}: a list of distinct values starting with {DEFAULT!r}, got {names}")
        values = {}
        for name in names:
            if name != DEFAULT and name not in readings:
                raise ValueError(f"config closest.quantities.{quantity}: {name!r} is not a reading; choose from {sorted(readings)}")
            values[name] = {} if name == DEFAULT else dict(readings[name].params)
        out.append(Dimension(quantity, values))
    return out


def overrides(dims: Iterable[Dimension], combination: Mapping[str, str], declared: Iterable[str]) -> dict[str, Any]:
    """The parameter overrides of ``combination`` (quantity -> value) for one scenario.

    A reading's overrides are applied where the scenario declares the parameter (``declared``: its
    ``arhc.missions.PARAMS`` keys), so "finite-difference gradients" applies to every scenario and a
    first-sight prior to the SLAM-mapping ones only (docs/readings.md#the-closest-reading).  Two
    quantities setting the same parameter is an error.
    """
    declared = set(declared)
    out: dict[str, Any] = {}
    for dim in dims:
        for key, value in dim.values[combination[dim.quantity]].items():
            if key in out:
                raise ValueError(f"closest reading: parameter {key!r} is set by two quantities")
            if key in declared:
                out[key] = value
    return out


@dataclass
class Search:
    """Coordinate descent over ``dims`` from the default (every quantity's first value).

    ``evaluate(combination)`` returns the combination's score (lower is closer) and any further
    fields to log.  For each quantity in turn every value is scored with the other quantities at
    the current best, and the lowest score is kept (a tie keeps the current value); sweeps repeat
    until one changes nothing, at most ``max_sweeps``.  A combination is evaluated once.
    """

    dims: list[Dimension]
    evaluate: Callable[[dict[str, str]], tuple[float, Mapping[str, Any]]]
    max_sweeps: int = 3

    def run(self) -> tuple[dict[str, str], list[dict[str, Any]]]:
        """The best combination and the log (one row per evaluated combination, in order)."""
        if self.max_sweeps < 1:
            raise ValueError(f"closest reading: max_sweeps must be >= 1, got {self.max_sweeps}")
        scores: dict[tuple[str, ...], float] = {}
        log: list[dict[str, Any]] = []

        def score(combination: dict[str, str], sweep: int, varied: str) -> float:
            key = tuple(combination[d.quantity] for d in self.dims)
            if key not in scores:
                value, fields = self.evaluate(dict(combination))
                scores[key] = value
                log.append({"order": len(log), "sweep": sweep, "varied": varied, **combination, "score": value, **fields})
            return scores[key]

        current = {d.quantity: next(iter(d.values)) for d in self.dims}
        best = score(current, 0, "")
        for sweep in range(1, self.max_sweeps + 1):
            moved = False
            for dim in self.dims:
                for value in dim.values:
                    candidate = {**current, dim.quantity: value}
                    s = score(candidate, sweep, dim.quantity)
                    if s < best:
                        best, current, moved = s, candidate, True
            if not moved:
                break
        for row in log:
            row["best"] = all(row[d.quantity] == current[d.quantity] for d in self.dims)
        return current, log


def score_results(results: Iterable[Mapping[str, Any]], paper: Mapping[str, Any], boot: Any) -> tuple[float, dict[str, Any]]:
    """The agreement score of run results (JSON contract) of the scenarios of Tables 2, 4 and 6.

    Returns the score and the fields the search logs: each table's term, the number of scored
    cells and the fraction of navigation legs that reached their goal.
    """
    import pandas as pd

    from arhc.report import agreement
    from arhc.report.aggregate import effective_params, legs_frame
    from arhc.report.paper_readings import JUDGED_TABLES, table_cells

    results = list(results)
    by_scenario: dict[str, list[Mapping[str, Any]]] = {}
    for result in results:
        by_scenario.setdefault(result["scenario"], []).append(result)
    legs = {s: legs_frame(runs) for s, runs in by_scenario.items()}
    params = {s: effective_params(runs) for s, runs in by_scenario.items()}
    cells = pd.concat([table_cells(table, legs, params, paper, boot) for table in JUDGED_TABLES], ignore_index=True)
    terms = agreement.score_terms(cells)
    navigation = pd.concat([frame for s, frame in legs.items() if s.startswith("nav-")], ignore_index=True)
    fields = {**{f"{t}_term": v for t, v in terms.items()}, "cells": len(agreement.scored_cells(cells)),
              "nav_reached": float(navigation["reached"].mean()) if len(navigation) else float("nan")}
    return agreement.score(cells), fields
