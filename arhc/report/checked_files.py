"""Every CSV the report reads, checked when read: complete, the expected columns and types, no duplicates.

A CSV cut short by a killed job, a full disk or a careless edit still parses: pandas reads the
rows that are left, and a table built from 613 of 1,200 rows looks like any other.  The readers
here refuse such a file with :class:`DamagedFile`, whose one-line message names the file, what is
wrong and the fix:

* the file is text, ends with a line break and every line has the header's number of fields
  (a file cut short in the middle of a line);
* the columns of its kind are there, with the right types (numbers are numbers, flags are
  ``True``/``False``, names are not empty);
* a tidy legs frame (:func:`read_legs`) holds one row per configured (setting, seed) and leg,
  each once: the configuration's grid when the pipeline gave it (:func:`expect_config`), and
  otherwise at least the same seeds and legs for every setting it has;
* ``claims.csv`` holds every claim of :data:`arhc.report.claims.CLAIMS` once.
"""

from __future__ import annotations

import csv
import io
import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from arhc.run_result import LEG_KEYS, DamagedResult, is_timing_column

#: Column kinds: ``text`` (a non-empty name), ``note`` (any text, may be empty), ``number``
#: (empty is NaN), ``count`` (a whole number), ``flag`` (True/False).
TEXT, NOTE, NUMBER, COUNT, FLAG = "text", "note", "number", "count", "flag"

_LEG_KINDS = {int: COUNT, bool: FLAG}
#: Columns of a tidy legs frame (``arhc.report.aggregate.legs_frame``).
LEGS_COLUMNS = {
    "scenario": TEXT, "setting": TEXT, "seed": COUNT, "leg": TEXT,
    **{key: _LEG_KINDS.get(kind, NUMBER) for key, kind in LEG_KEYS.items() if key != "name"},
}  # fmt: skip
#: Columns of ``claims.csv`` (``arhc.report.claims.evaluate``).
CLAIMS_COLUMNS = {
    "claim": TEXT, "level": TEXT, "kind": TEXT, "test": NOTE, "statement": NOTE, "quote": NOTE, "source": NOTE,
    "estimate": NUMBER, "ci_low": NUMBER, "ci_high": NUMBER, "hypothesis": NOTE, "n": COUNT, "verdict": TEXT,
    "note": NOTE, "evidence": NOTE,
}  # fmt: skip
#: Columns of ``compare/cells.csv`` and ``compare/reruns.csv`` (``arhc.report.tolerance``).
CELLS_COLUMNS = {
    "cell": TEXT, "ours": NUMBER, "paper": NUMBER, "ci_low": NUMBER, "ci_high": NUMBER, "kind": TEXT, "tol": NUMBER,
    "band_low": NUMBER, "band_high": NUMBER, "lower_bound": NUMBER, "passed": FLAG, "reason": NOTE,
}  # fmt: skip
RERUNS_COLUMNS = {"rerun": TEXT, "batch": TEXT, "identical": FLAG, "difference": NOTE}
#: Columns of a table's cells (``report/tables/tableN.csv``, ``arhc.report.aggregate.CELL_COLUMNS``).
TABLE_COLUMNS = {"table": TEXT, "row": TEXT, "column": TEXT, "statistic": NOTE, "value": NUMBER, "paper": NUMBER}

#: The file beside a ``legs.csv`` that holds its timing columns (``arhc.report.aggregate.write_legs``):
#: the CPU and wall seconds move with the machine, so a second run of the same seeds rewrites it only.
TIMING_FILE = "timing.csv"



def timing_sibling(path: str | Path) -> Path:
    """The file beside ``path`` that holds its timing rows: ``claims.csv`` -> ``claims-timing.csv``,
    ``table2.md`` -> ``table2-timing.md`` (:func:`arhc.report.aggregate.write_split`)."""
    path = Path(path)
    return path.with_name(f"{path.stem}-timing{path.suffix}")


def with_timing_rows(path: str | Path, frame: pd.DataFrame, columns: Mapping[str, str]) -> pd.DataFrame:
    """``frame`` (read from ``path``) and the rows of its :func:`timing_sibling`, checked for
    ``columns``, appended (the frame as it is where there is no such file)."""
    sibling = timing_sibling(path)
    if not sibling.exists():
        return frame
    timing = read_checked(sibling, columns, may_be_empty=True)
    return pd.concat([frame, timing], ignore_index=True) if len(timing) else frame


_FIX = "delete it and rerun the workflow to re-create it (a committed copy under report/: git checkout -- <file>)"
_LEGS_PATH = re.compile(r"(?:^|/)report/data/(?:readings/(?P<reading>[a-z][a-z0-9-]*)/)?(?P<scenario>[a-z][a-z-]*)/legs\.csv$")

#: The configuration of the running pipeline job (:func:`expect_config`), for the grid of a legs frame.
_CONFIG: dict[str, Any] = {}


class DamagedFile(DamagedResult):
    """A file the report reads that is incomplete, damaged or not what its name says (message: file and fix)."""


def damaged(path: str | Path, problem: str) -> DamagedFile:
    return DamagedFile(f"{path}: {problem}; {_FIX}")


def expect_config(config: Mapping[str, Any]) -> None:
    """Check every legs frame read from now on against the grid of ``config`` (a pipeline job's
    ``snakemake.config``): the settings and seeds of its scenario, or of its reading."""
    _CONFIG.clear()
    _CONFIG.update(config)


def expected_grid(path: str | Path) -> tuple[str, list[str], list[int]] | None:
    """``(scenario, settings, seeds)`` the configuration expects of a legs frame's path, if known."""
    match = _LEGS_PATH.search(Path(path).as_posix())
    if not _CONFIG or match is None or match["scenario"] not in _CONFIG.get("scenarios", {}):
        return None
    scenario = match["scenario"]
    spec = _CONFIG["scenarios"][scenario]
    if match["reading"] is None:
        seeds = spec.get("seeds", _CONFIG["seeds"])
        return scenario, list(spec["settings"]), list(range(seeds["first"], seeds["first"] + seeds["count"]))
    section = _CONFIG["readings"]  # as arhc.report.paper_readings.readings_of reads it (no import: a leaf module)
    for quantity in section["quantities"].values():
        if match["reading"] in quantity["alternatives"]:
            seeds = quantity.get("seeds", section["seeds"])
            return scenario, list(spec["settings"]), list(range(seeds["first"], seeds["first"] + seeds["count"]))
    return None


def _structure(path: Path, columns: Mapping[str, str], may_be_empty: bool = False) -> str:
    """The text of a CSV whose lines all have the header's fields; the problem otherwise.

    ``may_be_empty``: a header without rows is a complete file (a reading's table cells, when none
    of its scenarios has a table with paper values, e.g. the standoff's)."""
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise damaged(path, "not a text file (UTF-8)") from None
    except OSError as error:
        raise DamagedFile(f"{path}: cannot read it ({error.strerror or error}); rerun the workflow to create it") from None
    if not text.strip():
        raise damaged(path, "empty")
    if not text.endswith("\n"):
        raise damaged(path, "cut short (its last line has no line break)")
    try:
        rows = list(csv.reader(io.StringIO(text, newline="")))
    except csv.Error as error:
        raise damaged(path, f"not a CSV ({error})") from None
    header = rows[0]
    missing = [column for column in columns if column not in header]
    if missing:
        raise damaged(path, f"columns {missing} missing (has {header[:8]}{'...' if len(header) > 8 else ''})")
    for number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise damaged(path, f"line {number} has {len(row)} fields, the header {len(header)} (cut short or edited)")
    if len(rows) < 2 and not may_be_empty:
        raise damaged(path, "no rows")
    return text


def _kinds(path: Path, frame: pd.DataFrame, columns: Mapping[str, str]) -> None:
    for column, kind in columns.items():
        values = frame[column]
        if kind == TEXT:
            bad = values.isna() | (values.astype(str).str.strip() == "")
        elif kind == NOTE:
            continue
        elif kind == FLAG:
            bad = ~values.map(lambda v: isinstance(v, bool) or str(v) in ("True", "False"))
        else:
            numbers = pd.to_numeric(values.map(lambda v: v if not isinstance(v, bool) else float("nan")), errors="coerce")
            bad = numbers.isna() & values.notna()
            if kind == COUNT:
                bad |= values.isna() | (numbers.notna() & (numbers != numbers.round()))
        if bad.any():
            row = int(bad.to_numpy().nonzero()[0][0])
            raise damaged(path, f"column {column!r} of line {row + 2} is {frame[column].iloc[row]!r}, not a {kind}")


def read_checked(path: str | Path, columns: Mapping[str, str], may_be_empty: bool = False) -> pd.DataFrame:
    """A CSV with at least ``columns`` (name -> kind), each of its kind, complete (module docstring)."""
    path = Path(path)
    text = _structure(path, columns, may_be_empty)
    frame = pd.read_csv(io.StringIO(text))
    _kinds(path, frame, columns)
    return frame


def check_grid(path: str | Path, frame: pd.DataFrame, settings: Sequence[str] | None = None, seeds: Sequence[int] | None = None,
               scenario: str | None = None) -> None:
    """One row per (setting, seed, leg) of the grid, each once, the same legs for every run.

    Without ``settings`` and ``seeds`` the frame's own settings are the grid and every one must
    have the seeds of the others.
    """
    scenarios = sorted(frame["scenario"].astype(str).unique())
    if scenario is not None and scenarios != [scenario]:
        raise damaged(path, f"holds scenarios {scenarios}, its name is that of {scenario!r} (a file moved or copied?)")
    if len(scenarios) != 1:
        raise damaged(path, f"holds several scenarios {scenarios}")
    keys = frame[["setting", "seed", "leg"]].astype({"setting": str, "seed": int, "leg": str})
    repeated = keys[keys.duplicated()]
    if len(repeated):
        first = repeated.iloc[0]
        raise damaged(path, f"holds {first['setting']} seed {first['seed']} leg {first['leg']!r} more than once")
    settings = list(settings) if settings is not None else list(dict.fromkeys(keys["setting"]))
    if seeds is None:
        seeds = sorted(set(keys["seed"]))
    legs = list(dict.fromkeys(keys["leg"]))
    present = set(map(tuple, keys.to_numpy().tolist()))
    extra = sorted({(s, int(n)) for s, n, _ in present} - {(s, n) for s in settings for n in seeds})
    if extra:
        raise damaged(path, f"holds {len(extra)} runs outside the configured grid, e.g. {extra[0][0]} seed {extra[0][1]}")
    missing = [(s, n, leg) for s in settings for n in seeds for leg in legs if (s, n, leg) not in present]
    if missing:
        s, n, leg = missing[0]
        raise damaged(
            path,
            f"incomplete: {len(missing)} of {len(settings) * len(seeds) * len(legs)} rows missing "
            f"(settings {settings} x {len(seeds)} seeds x legs {legs}), e.g. {s} seed {n} leg {leg!r}",
        )


def read_legs(path: str | Path) -> pd.DataFrame:
    """A tidy legs frame (``legs.csv``), checked: structure, its keys and ``cost``, the types of
    every leg metric it has (:data:`LEGS_COLUMNS`) and its grid."""
    frame = read_checked(path, {key: LEGS_COLUMNS[key] for key in ("scenario", "setting", "seed", "leg", "cost")})
    _kinds(Path(path), frame, {key: kind for key, kind in LEGS_COLUMNS.items() if key in frame.columns})
    grid = expected_grid(path)
    if grid is None:
        check_grid(path, frame)
    else:
        scenario, settings, seeds = grid
        check_grid(path, frame, settings, seeds, scenario)
    return _with_timing(Path(path), frame)


def _with_timing(path: Path, frame: pd.DataFrame) -> pd.DataFrame:
    """``frame`` with the timing columns of ``timing.csv`` beside ``path`` joined back, row for row
    (checked on the keys); a frame that holds timing itself, or has no timing file, as it is."""
    timing_path = path.with_name(TIMING_FILE)
    keys = ["scenario", "setting", "seed", "leg"]
    if not timing_path.exists() or any(map(is_timing_column, frame.columns)):
        return frame
    timing = read_checked(timing_path, {key: LEGS_COLUMNS[key] for key in keys})
    if len(timing) != len(frame) or not timing[keys].astype(str).equals(frame[keys].astype(str)):
        raise damaged(timing_path, f"not the rows of {path.name} beside it, in its order (keys {keys})")
    return pd.concat([frame, timing.drop(columns=keys)], axis=1)


def read_claims(path: str | Path, claim_ids: Iterable[str] | None = None, timing: bool = False) -> pd.DataFrame:
    """``claims.csv``, checked: columns and types, each claim once at level ``claim`` and, with
    ``claim_ids`` (those of :data:`arhc.report.claims.CLAIMS`), exactly these claims.  With
    ``timing``, the timing tests of ``claims-timing.csv`` beside it too (:func:`with_timing_rows`)."""
    frame = read_checked(path, CLAIMS_COLUMNS)
    if timing:
        frame = with_timing_rows(path, frame, CLAIMS_COLUMNS)
    summary = frame.loc[frame["level"] == "claim", "claim"].astype(str)
    expected = list(claim_ids) if claim_ids is not None else list(dict.fromkeys(summary))
    if sorted(summary) != sorted(expected):
        missing = sorted(set(expected) - set(summary))
        extra = sorted(set(summary) - set(expected))
        twice = sorted(summary[summary.duplicated()].unique())
        raise damaged(path, f"not the {len(expected)} claims once each (missing {missing[:3]}, unknown {extra[:3]}, twice {twice[:3]})")
    return frame


def read_cells(path: str | Path, timing: bool = False) -> pd.DataFrame:
    """``compare/cells.csv``, checked: columns, types, each cell once; with ``timing``, the
    CPU-second cells of ``cells-timing.csv`` beside it too (:func:`with_timing_rows`)."""
    frame = read_checked(path, CELLS_COLUMNS)
    if timing:
        frame = with_timing_rows(path, frame, CELLS_COLUMNS)
    twice = frame["cell"][frame["cell"].duplicated()]
    if len(twice):
        raise damaged(path, f"cell {twice.iloc[0]!r} twice")
    return frame


def read_reruns(path: str | Path) -> pd.DataFrame:
    """``compare/reruns.csv``, checked: columns, types, each re-run once."""
    frame = read_checked(path, RERUNS_COLUMNS)
    twice = frame["rerun"][frame["rerun"].duplicated()]
    if len(twice):
        raise damaged(path, f"re-run {twice.iloc[0]!r} twice")
    return frame


def read_table(path: str | Path, timing: bool = False) -> pd.DataFrame:
    """A table's cells (``report/tables/tableN.csv``), checked: columns and types; with ``timing``,
    the CPU-second cells of ``tableN-timing.csv`` beside it too (:func:`with_timing_rows`)."""
    frame = read_checked(path, TABLE_COLUMNS)
    return with_timing_rows(path, frame, TABLE_COLUMNS) if timing else frame


def read_reading_cells(path: str | Path) -> pd.DataFrame:
    """A reading's table cells (``readings/<reading>/cells.csv``): complete, possibly without rows."""
    return read_checked(path, {}, may_be_empty=True)


#: Readers by the end of a file's path (the pipeline's layout); any other CSV is checked for its structure.
_READERS = (
    (re.compile(r"(?:^|/)legs\.csv$"), read_legs),
    (re.compile(r"(?:^|/)report/data/claims\.csv$"), read_claims),
    (re.compile(r"(?:^|/)compare/cells\.csv$"), read_cells),
    (re.compile(r"(?:^|/)compare/reruns\.csv$"), read_reruns),
    (re.compile(r"(?:^|/)tables/table[0-9]+\.csv$"), read_table),
    (re.compile(r"(?:^|/)readings/[a-z0-9-]+/cells\.csv$"), read_reading_cells),
)


def read_csv(path: str | Path, timing: bool = False) -> pd.DataFrame:
    """Any CSV of the pipeline, checked by its kind (the path's name) or, if unknown, its structure;
    ``timing`` adds the timing rows beside claims, cells and tables (:func:`with_timing_rows`)."""
    name = Path(path).as_posix()
    for pattern, reader in _READERS:
        if pattern.search(name):
            return reader(path, timing=True) if timing and reader in (read_claims, read_cells, read_table) else reader(path)
    frame = read_checked(path, {})
    return with_timing_rows(path, frame, {}) if timing else frame
