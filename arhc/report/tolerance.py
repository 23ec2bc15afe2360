"""Regenerated tables against the paper's values within per-cell tolerances; re-runs against batch runs.

A cell is named ``table.row.column`` (e.g. ``table2.Adapt1.cost_there``).  The tolerance file
(config/tolerances.yaml) gives every compared cell a kind, a tolerance and a reason that states
the principle (never our result):

* ``exact``: ``|ours - paper| <= 1e-9 * max(|paper|, 1)`` (inputs of the reproduction),
* ``mc_error``: ``|ours - paper| <= k * sqrt(2) * s / sqrt(n)``: the two ``n``-run means differ
  by less than ``k`` standard errors of their difference, the per-run spread ``s`` measured on
  our runs (the paper states none) and ``k`` the tolerance,
* ``single_run``: the paper's value (one run) lies within our per-seed 2.5-97.5 % range,
* ``relative``: ``|ours - paper| <= tol * |paper|``,
* ``absolute``: ``|ours - paper| <= tol``,
* ``factor``: ``max(ours / paper, paper / ours) <= tol`` with both positive,
* ``not_compared``: not comparable with the paper (e.g. Matlab seconds); the reason says why,
* ``deviates``: a cell this reproduction does *not* reproduce; reported as a deviation with
  the reason (which names the test it fails).

A ``not_compared`` or ``deviates`` cell is still bounded: it must stay inside its regression
band (``config/regression_bands.yaml``, made by :func:`regression_bands` from the committed
full run), so a change that moves it fails the check until a commit moves the band.  A cell
with a physical lower bound (``lower_bound``, e.g. the straight-line cost of a leg) fails below
it whatever its tolerance.  A cell with a paper value but no tolerance, or a tolerance naming a
cell the paper does not have, is an error; a cell without a regenerated value fails.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from arhc.report.aggregate import DERIVED_COLUMNS, is_timing_cell, read_frame
from arhc.atomic import write_text
from arhc.run_result import differences, load_run

KINDS = ("exact", "mc_error", "single_run", "relative", "absolute", "factor", "not_compared", "deviates")
#: Kinds judged by their regression band instead of the paper, and the kinds whose `cells` is a
#: plain list of rows.
BANDED = ("not_compared", "deviates")
LIST_KINDS = ("exact", "single_run", *BANDED)
EXACT_RTOL = 1e-9
#: Regression band of a timing cell (CPU seconds, their ratios): a factor, since such cells move
#: with the machine and its load as well as with the code.
TIMING_BAND_FACTOR = 1.5


@dataclass(frozen=True)
class Tolerance:
    """How one cell is judged; a ``deviates`` cell keeps the ``principle`` it fails (``kind``,
    ``tol``), so a reading of the paper (``arhc.report.paper_readings``) can be judged by it."""

    kind: str
    tol: float
    reason: str
    principle: Tolerance | None = None

    def within(self, cell: Mapping[str, Any], band: tuple[float, float] | None = None) -> bool:
        """Whether the regenerated ``cell`` (``value``, ``paper``, ``std``, ``n``, ``p025``, ``p975``) passes.

        A banded kind passes inside ``band``; every kind fails below the cell's ``lower_bound``,
        and when not every leg behind it reached its goal (``reached`` below 1): the cost of a leg
        that ended at its time limit is not the cost of the mission the paper's value is of.
        """
        ours, paper = _number(cell.get("value")), _number(cell.get("paper"))
        if math.isnan(ours) or ours < _number(cell.get("lower_bound"), -math.inf):
            return False
        if _number(cell.get("reached"), 1.0) < 1.0:
            return False
        if self.kind in BANDED:
            if band is None:
                raise ValueError(f"{self.kind} cell without a regression band (run `python -m arhc.report.tolerance bands`)")
            return band[0] <= ours <= band[1]
        if self.kind == "exact":
            return abs(ours - paper) <= EXACT_RTOL * max(abs(paper), 1.0)
        if self.kind == "mc_error":
            # the paper's mean is over `n_paper` runs (default: as many as ours, the full grid)
            n = _number(cell.get("n"))
            n_paper = _number(cell.get("n_paper"), n)
            return abs(ours - paper) <= self.tol * _number(cell.get("std")) * math.sqrt(1.0 / n + 1.0 / n_paper)
        if self.kind == "single_run":
            return _number(cell.get("p025")) <= paper <= _number(cell.get("p975"))
        if self.kind == "relative":
            return abs(ours - paper) <= self.tol * abs(paper)
        if self.kind == "absolute":
            return abs(ours - paper) <= self.tol
        if ours <= 0 or paper <= 0:
            return False
        return max(ours / paper, paper / ours) <= self.tol


def _number(value: Any, missing: float = math.nan) -> float:
    return missing if value is None or pd.isna(value) else float(value)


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
        if table.startswith("_"):  # shared text for YAML anchors (e.g. `_principles`)
            continue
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
    principle = None
    if kind == "deviates":
        failed = entry.get("principle")
        if not isinstance(failed, Mapping) or failed.get("kind") not in set(KINDS) - set(BANDED):
            raise ValueError(f"{where}: a deviating cell names the principle it fails, e.g. principle: {{kind: mc_error, tol: 3}}")
        principle = Tolerance(str(failed["kind"]), float(failed.get("tol", 0.0)), "the principle this cell fails")
    out = {}
    for row, tol in rows.items():
        name = cell_name(table, row, column)
        if name not in known:
            raise ValueError(f"{where}: the paper has no cell {name}")
        if tol < 0 or (kind == "factor" and tol < 1):
            raise ValueError(f"{where}: tolerance {tol} of {name} is impossible for kind {kind!r}")
        out[name] = Tolerance(kind, tol, str(entry["reason"]).strip(), principle)
    return out


def _load(source: str | Path | Mapping[str, Any]) -> Mapping[str, Any]:
    return yaml.safe_load(Path(source).read_text()) if isinstance(source, (str, Path)) else source


def compare_cells(
    cells: pd.DataFrame, tolerances: Mapping[str, Tolerance], bands: Mapping[str, tuple[float, float]]
) -> pd.DataFrame:
    """Each cell with its tolerance, its regression band (banded kinds) and ``passed``."""
    rows = []
    for cell in cells.to_dict("records"):
        if cell["paper"] is None or pd.isna(cell["paper"]):
            continue
        name = cell_name(cell["table"], cell["row"], cell["column"])
        if name not in tolerances:
            raise ValueError(f"cell {name} has a paper value but no tolerance in the tolerances file")
        tol = tolerances[name]
        band = bands.get(name)
        try:
            passed = tol.within(cell, band)
        except ValueError as error:
            raise ValueError(f"cell {name}: {error}") from None
        rows.append(
            {
                "cell": name,
                "ours": _number(cell["value"]),
                "paper": float(cell["paper"]),
                "ci_low": cell.get("ci_low"),
                "ci_high": cell.get("ci_high"),
                "kind": tol.kind,
                "tol": tol.tol,
                "band_low": band[0] if band else math.nan,
                "band_high": band[1] if band else math.nan,
                "lower_bound": _number(cell.get("lower_bound")),
                "passed": passed,
                "reason": tol.reason,
            }
        )
    return pd.DataFrame(rows, columns=COMPARED_COLUMNS)


COMPARED_COLUMNS = ["cell", "ours", "paper", "ci_low", "ci_high", "kind", "tol", "band_low", "band_high", "lower_bound", "passed", "reason"]


def load_bands(path: str | Path) -> dict[str, tuple[float, float]]:
    """Regression bands ``{cell: (low, high)}`` of the banded cells (``config/regression_bands.yaml``)."""
    spec = yaml.safe_load(Path(path).read_text()) or {}
    return {cell: (float(low), float(high)) for cell, (low, high) in spec.get("bands", {}).items()}


def regression_bands(tables: Iterable[str | Path], paper: str | Path, tolerances: str | Path) -> dict[str, list[float]]:
    """The band of every banded cell of a full run: the 95 % CI of its mean, or a factor for timing.

    A result cell's band is its bootstrap CI over seeds: a code change that moves the mean out
    of it moves it by more than the run's Monte Carlo error.  Timing cells (``comp_*``) get
    ``value / f .. value * f`` with ``f = TIMING_BAND_FACTOR``.
    """
    tol = load_tolerances(tolerances, paper)
    cells = pd.concat([read_frame(path, timing=True) for path in tables], ignore_index=True)  # CPU seconds too
    bands = {}
    for cell in cells.to_dict("records"):
        name = cell_name(cell["table"], cell["row"], cell["column"])
        if name not in tol or tol[name].kind not in BANDED:
            continue
        value = float(cell["value"])
        if is_timing_cell(cell["column"]):
            bands[name] = sorted([value / TIMING_BAND_FACTOR, value * TIMING_BAND_FACTOR])
        else:
            bands[name] = [float(cell["ci_low"]), float(cell["ci_high"])]
    return bands


def compare_tables(tables: Iterable[str | Path], paper: str | Path, tolerances: str | Path, bands: str | Path) -> pd.DataFrame:
    """:func:`compare_cells` over the cells of several table CSVs."""
    frames = [read_frame(path, timing=True) for path in tables]  # with the CPU-second cells beside them
    cells = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["table", "row", "column", "value", "paper"])
    return compare_cells(cells, load_tolerances(tolerances, paper), load_bands(bands))


def failing_cells(compared: pd.DataFrame) -> list[str]:
    """The cells outside their tolerance, band or bound, each with the numbers that fail.

    ``passed`` may come back from a CSV as text: only an explicit False fails.  A timing cell
    (CPU seconds, :func:`arhc.report.aggregate.is_timing_cell`) never fails: it moves with the
    machine and its load, and the work counts beside it are judged instead.
    """
    return [_failure(r) for r in failing_rows(compared).itertuples()]


def failing_rows(compared: pd.DataFrame) -> pd.DataFrame:
    """The rows of :func:`failing_cells` (timing cells never fail; ``passed`` may be text)."""
    return compared[compared["passed"].map(lambda passed: str(passed) == "False") & ~timing_rows(compared)]


def _failure(r: Any) -> str:
    if r.ours < _number(r.lower_bound, -math.inf):
        return f"{r.cell}: ours {r.ours:.6g} below its physical lower bound {r.lower_bound:.6g}"
    if r.kind in BANDED:
        return f"{r.cell}: ours {r.ours:.6g} left its regression band [{r.band_low:.6g}, {r.band_high:.6g}] ({r.kind})"
    return f"{r.cell}: ours {r.ours:.6g}, paper {r.paper:.6g} ({r.kind} {r.tol:g})"


# -- re-runs ---------------------------------------------------------------------------------
def compare_reruns(pairs: Iterable[tuple[str | Path, str | Path]]) -> pd.DataFrame:
    """Each trace re-run against the batch result of the same seed: identical apart from timings?"""
    rows = []
    for rerun, batch in pairs:
        found = differences(load_run(batch, timing=False), load_run(rerun, timing=False))
        rows.append({"rerun": str(rerun), "batch": str(batch), "identical": not found, "difference": found[0] if found else ""})
    return pd.DataFrame(rows, columns=["rerun", "batch", "identical", "difference"])


def failing_reruns(compared: pd.DataFrame) -> list[str]:
    return [f"re-run {r.rerun} differs from {r.batch}: {r.difference}" for r in compared.itertuples() if str(r.identical) != "True"]


def timing_rows(cells: pd.DataFrame) -> pd.Series:
    """Which rows of compared ``cells`` are timing cells (:func:`arhc.report.aggregate.is_timing_cell`)."""
    return cells["cell"].map(is_timing_cell).astype(bool)


def _passed(value: Any) -> bool:
    """``passed`` as written by :func:`compare_cells`, or read back from a CSV as text: only False fails."""
    return str(value) != "False"


def cell_counts(cells: pd.DataFrame) -> dict[str, Any]:
    """The counts every report and the check state about the compared cells (one definition).

    ``cells``: every table cell with a paper value (:func:`compare_cells`).  Returns the number
    of ``timing`` cells (CPU seconds: shown, never judged, so that no count moves with the
    machine), and of the others: the ``cells``, those ``compared`` with the paper's value by a
    tolerance (the kinds not in :data:`BANDED`) and those ``within`` it, ``by_kind`` (kind ->
    count, in the order of :data:`KINDS`), the ``deviating`` and ``not_compared`` ones (judged by
    their regression band) and the ``failed``.
    """
    timing = timing_rows(cells)
    cells = cells[~timing]
    kinds, compared = cells["kind"].value_counts(), ~cells["kind"].isin(BANDED)
    return {
        "timing": int(timing.sum()),
        "cells": len(cells),
        "compared": int(compared.sum()),
        "within": int((compared & cells["passed"].map(_passed)).sum()),
        "by_kind": {kind: int(kinds[kind]) for kind in KINDS if kind in kinds.index},
        "deviating": int(kinds.get("deviates", 0)),
        "not_compared": int(kinds.get("not_compared", 0)),
        "failed": int((~cells["passed"].map(_passed)).sum()),
    }


def counts_sentence(cells: pd.DataFrame, reruns: pd.DataFrame) -> str:
    """One sentence of the counts, the same words in ``index.md``, the HTML report and the check."""
    c = cell_counts(cells)
    compared_kinds = ", ".join(f"{kind} {n}" for kind, n in c["by_kind"].items() if kind not in BANDED)
    identical = int(reruns["identical"].map(lambda v: str(v) == "True").sum())
    return (
        f"{c['cells']} table cells with a paper value: {c['compared']} compared with it within their tolerance "
        f"({compared_kinds or 'none'}), {c['deviating']} do not reproduce it (deviates) and {c['not_compared']} "
        f"are not comparable (not_compared), both kept inside a regression band; {c['failed']} fail; "
        f"{c['timing']} more are CPU seconds, shown as timing and never judged.  "
        f"{identical} of {len(reruns)} traced re-runs reproduce their batch run exactly (timing keys aside)."
    )


def reason_numbers(cells: pd.DataFrame) -> dict[str, int]:
    """Reason text -> its number ``[R<n>]``, in order of first use over every cell (as listed).

    One numbering for every report: a reason is the same [R<n>] wherever it is cited.
    """
    return {text: i for i, text in enumerate(dict.fromkeys(cells["reason"].fillna("").astype(str)), start=1)}


def check_message(cells: pd.DataFrame, reruns: pd.DataFrame) -> str:
    """The check's verdict: what passed, the counts by kind, and each failing cell or re-run."""
    failures = failing_cells(cells) + failing_reruns(reruns)
    head = "check passed" if not failures else f"check FAILED: {len(failures)} item(s) outside tolerance"
    lines = [f"{head}.  {counts_sentence(cells, reruns)}"]
    lines += [f"  {f}" for f in failures]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """``python -m arhc.report.tolerance bands``: write the regression bands of a committed full run."""
    import argparse

    parser = argparse.ArgumentParser(prog="python -m arhc.report.tolerance", description=main.__doc__)
    parser.add_argument("command", choices=["bands"])
    parser.add_argument("--tables", nargs="+", default=[f"report/tables/table{n}.csv" for n in range(1, 7)])
    parser.add_argument("--paper", default="config/paper_values.yaml")
    parser.add_argument("--tolerances", default="config/tolerances.yaml")
    parser.add_argument("--out", default="config/regression_bands.yaml")
    args = parser.parse_args(argv)
    header = (
        "# Regression bands of the cells that are not compared with the paper or do not reproduce it\n"
        "# (kinds not_compared / deviates in config/tolerances.yaml), from the committed full run:\n"
        "# the 95 % CI of the mean, or value / 1.5 .. value x 1.5 for CPU-time cells.  A change that\n"
        "# moves such a cell fails `snakemake check` and tests/test_report_tables.py; regenerate\n"
        "# this file (`python -m arhc.report.tolerance bands`) only in the commit that regenerates the report.\n"
    )
    bands = regression_bands(args.tables, args.paper, args.tolerances)
    write_text(args.out, header + yaml.safe_dump({"bands": bands}, sort_keys=True))
    print(f"{len(bands)} bands -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
