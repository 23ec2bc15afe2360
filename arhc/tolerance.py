"""Regenerated tables against the paper's values within per-cell tolerances; re-runs against batch runs.

A cell is named ``table.row.column`` (e.g. ``table2.Adapt1.cost_there``).  The tolerance file
(config/tolerances.yaml) gives every compared cell a kind, a tolerance and a reason:

* ``exact``: ``|ours - paper| <= 1e-9 * max(|paper|, 1)`` (inputs of the reproduction),
* ``relative``: ``|ours - paper| <= tol * |paper|``,
* ``absolute``: ``|ours - paper| <= tol``,
* ``factor``: ``max(ours / paper, paper / ours) <= tol`` with both positive,
* ``not_compared``: listed with its reason, never fails (e.g. Matlab seconds),
* ``deviates``: a cell this reproduction does *not* reproduce; listed in the report as a
  deviation with ours beside the paper's value and the reason, never fails.  Only results
  examined on a full run go here: the reason states the measured numbers and why.

A cell with a paper value but no tolerance, or a tolerance naming a cell the paper does not
have, is an error: nothing passes by omission.  A cell without a regenerated value fails.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from arhc.aggregate import DERIVED_COLUMNS, read_frame
from arhc.results import differences, load_run

KINDS = ("exact", "relative", "absolute", "factor", "not_compared", "deviates")
#: Kinds that carry no pass/fail verdict, and the kinds whose `cells` is a plain list of rows.
UNCHECKED = ("not_compared", "deviates")
LIST_KINDS = ("exact", *UNCHECKED)
EXACT_RTOL = 1e-9


@dataclass(frozen=True)
class Tolerance:
    kind: str
    tol: float
    reason: str

    def within(self, ours: float, paper: float) -> bool | None:
        """Whether ``ours`` is within tolerance of ``paper`` (None when not compared)."""
        if self.kind in UNCHECKED:
            return None
        if ours is None or math.isnan(ours):
            return False
        if self.kind == "exact":
            return abs(ours - paper) <= EXACT_RTOL * max(abs(paper), 1.0)
        if self.kind == "relative":
            return abs(ours - paper) <= self.tol * abs(paper)
        if self.kind == "absolute":
            return abs(ours - paper) <= self.tol
        if ours <= 0 or paper <= 0:
            return False
        return max(ours / paper, paper / ours) <= self.tol


def cell_name(table: str, row: str, column: str) -> str:
    return f"{table}.{row}.{column}"


def load_tolerances(tolerances: str | Path | Mapping[str, Any], paper: str | Path | Mapping[str, Any]) -> dict[str, Tolerance]:
    """Tolerance per cell name, checked against the cells the paper's tables have."""
    spec = _load(tolerances)
    reference = _load(paper)
    known = {
        cell_name(table, row, column)
        for table, rows in reference.items()
        for row, columns in rows.items()
        for column in [*columns, *DERIVED_COLUMNS.get(table, ())]
    }
    out: dict[str, Tolerance] = {}
    for table, columns in spec.items():
        for column, entries in columns.items():
            # one entry, or a list of entries for different rows of the column
            for entry in entries if isinstance(entries, list) else [entries]:
                out.update(_entry_tolerances(table, column, entry, known))
    return out


def _entry_tolerances(table: str, column: str, entry: Mapping[str, Any], known: set[str]) -> dict[str, Tolerance]:
    """The tolerances of one ``{kind, cells, reason}`` entry of the tolerance file."""
    where = f"tolerances {table}.{column}"
    kind = entry.get("kind")
    if kind not in KINDS:
        raise ValueError(f"{where}: kind {kind!r} is not one of {KINDS}")
    if not str(entry.get("reason", "")).strip():
        raise ValueError(f"{where}: every tolerance needs a reason")
    cells = entry.get("cells")
    if isinstance(cells, Mapping):
        if kind in LIST_KINDS:
            raise ValueError(f"{where}: kind {kind!r} takes a list of rows, not tolerances")
        rows = {str(row): float(tol) for row, tol in cells.items()}
    elif isinstance(cells, list):
        if kind not in LIST_KINDS:
            raise ValueError(f"{where}: kind {kind!r} needs a tolerance per row (row: tol)")
        rows = {str(row): 0.0 for row in cells}
    else:
        raise ValueError(f"{where}: `cells` must list the rows it applies to")
    out = {}
    for row, tol in rows.items():
        name = cell_name(table, row, column)
        if name not in known:
            raise ValueError(f"{where}: the paper has no cell {name}")
        if tol < 0 or (kind == "factor" and tol < 1):
            raise ValueError(f"{where}: tolerance {tol} of {name} is impossible for kind {kind!r}")
        out[name] = Tolerance(kind, tol, str(entry["reason"]).strip())
    return out


def _load(source: str | Path | Mapping[str, Any]) -> Mapping[str, Any]:
    return yaml.safe_load(Path(source).read_text()) if isinstance(source, (str, Path)) else source


def compare_cells(cells: pd.DataFrame, tolerances: Mapping[str, Tolerance]) -> pd.DataFrame:
    """Each cell with its tolerance and ``passed`` (True / False, NA when not compared)."""
    rows = []
    for cell in cells.to_dict("records"):
        if cell["paper"] is None or pd.isna(cell["paper"]):
            continue
        name = cell_name(cell["table"], cell["row"], cell["column"])
        if name not in tolerances:
            raise ValueError(f"cell {name} has a paper value but no tolerance in the tolerances file")
        tol = tolerances[name]
        ours = float(cell["value"]) if not pd.isna(cell["value"]) else math.nan
        rows.append(
            {
                "cell": name,
                "ours": ours,
                "paper": float(cell["paper"]),
                "ci_low": cell.get("ci_low"),
                "ci_high": cell.get("ci_high"),
                "kind": tol.kind,
                "tol": tol.tol,
                "passed": tol.within(ours, float(cell["paper"])),
                "reason": tol.reason,
            }
        )
    return pd.DataFrame(rows, columns=["cell", "ours", "paper", "ci_low", "ci_high", "kind", "tol", "passed", "reason"])


def compare_tables(tables: Iterable[str | Path], paper: str | Path, tolerances: str | Path) -> pd.DataFrame:
    """:func:`compare_cells` over the cells of several table CSVs."""
    frames = [read_frame(path) for path in tables]
    cells = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["table", "row", "column", "value", "paper"])
    return compare_cells(cells, load_tolerances(tolerances, paper))


def failing_cells(compared: pd.DataFrame) -> list[str]:
    """Names of the cells outside their tolerance, with ours, paper and the tolerance.

    ``passed`` may come back from a CSV as text: only an explicit False fails (not-compared
    cells carry no verdict).
    """
    failing = compared[compared["passed"].map(lambda passed: str(passed) == "False")]
    return [f"{r.cell}: ours {r.ours:.6g}, paper {r.paper:.6g} ({r.kind} {r.tol:g})" for r in failing.itertuples()]


# -- re-runs ---------------------------------------------------------------------------------
def compare_reruns(pairs: Iterable[tuple[str | Path, str | Path]]) -> pd.DataFrame:
    """Each trace re-run against the batch result of the same seed: identical apart from timings?"""
    rows = []
    for rerun, batch in pairs:
        found = differences(load_run(batch), load_run(rerun))
        rows.append({"rerun": str(rerun), "batch": str(batch), "identical": not found, "difference": found[0] if found else ""})
    return pd.DataFrame(rows, columns=["rerun", "batch", "identical", "difference"])


def failing_reruns(compared: pd.DataFrame) -> list[str]:
    return [f"re-run {r.rerun} differs from {r.batch}: {r.difference}" for r in compared.itertuples() if str(r.identical) != "True"]


def check_message(failures: list[str]) -> str:
    if not failures:
        return "check passed: every compared cell is within its tolerance and every re-run reproduces its batch run"
    return f"check failed: {len(failures)} item(s) outside tolerance\n" + "\n".join(f"  {f}" for f in failures)
