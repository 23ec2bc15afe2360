"""Results of many runs -> tidy frames -> the paper's Tables 1-6 beside its values (Sec. V).

One result JSON per ``(scenario, setting, seed)`` (the contract of ``arhc.sim.missions.run_scenario``)
becomes one row per run and leg (:func:`legs_frame`).  The tables are long frames of *cells*,
one row per ``(table, row, column)``: the regenerated ``value`` (the mean over seeds, a ratio of
means, or an input parameter), its median, standard deviation and percentile-bootstrap
confidence interval, next to the paper's value.  Tables 2, 4 and 6 are statistics of results;
Tables 1, 3 and 5 are the effective weights the runs used.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from arhc.atomic import write_text
from arhc.report.cost_bounds import there_and_back_bounds
from arhc.report.manifest import TABLES
from arhc.report.statistics import COMPUTE_MEASURES, Bootstrap, format_interval, format_number
from arhc.run_result import is_timing_column
from arhc.report.checked_files import TIMING_FILE, read_csv, timing_sibling


#: Top-level result keys that are not per-run numbers.
RUN_META = ("scenario", "setting", "seed", "params", "legs", "versions")
#: Index columns of a legs frame.
KEYS = ["scenario", "setting", "seed", "leg"]
# one leg of one scenario: what pairs a scenario's legs with another's on the same seeds
LEG_KEYS = KEYS[1:]
#: Result weight keys (``params["weights"]``) -> column names of Tables 1, 3 and 5.
WEIGHT_COLUMNS = {"w_u0": "W_u0", "w_nav0": "W_nav0", "w_goal": "W_goal", "w_safe": "W_safe", "w_info0": "W_info0"}
#: Columns computed from the paper's numbers rather than transcribed (compute relative to Short).
#: Measures of the planner's compute effort (column prefix of Table 2's ratios -> leg metric).
#: The paper's is Matlab CPU seconds of an interpreted cost loop (one pass over the stages per
#: evaluation): ``stage_evaluations`` counts that work; ``comp_s`` is this implementation's CPU.
DERIVED_COLUMNS = {"table2": tuple(f"{m.column}_{leg}_ratio" for m in COMPUTE_MEASURES for leg in ("there", "back"))}
#: Table columns whose cells are CPU seconds or their ratios (a compute measure that is timing):
#: they go to the table's timing file (:func:`write_table`), never beside the simulated cells.
TIMING_CELL_COLUMNS = frozenset(
    f"{m.column}_{leg}{suffix}" for m in COMPUTE_MEASURES if is_timing_column(m.metric) for leg in ("there", "back")
    for suffix in ("", "_ratio")
)
CELL_COLUMNS = [
    "table", "row", "column", "statistic", "value", "paper", "n", "mean", "median", "std", "ci_low", "ci_high",
    "p025", "p975", "lower_bound", "reached",
]  # fmt: skip
#: ``reached`` of a cell: the fraction of the legs behind its value that reached their goal (NaN
#: where the value is not over legs with a goal).  A cell over legs that did not all reach their
#: goal is never within the paper (``tolerance.Tolerance.within``) and is shown with the fraction
#: beside its value: a timed-out leg's cost is the cost of 120 s of flight, not of the mission.


# -- results -> tidy frames ------------------------------------------------------------------
def _number(value: Any) -> float | int | bool:
    return math.nan if value is None else value


def _is_scalar(value: Any) -> bool:
    return value is None or isinstance(value, (bool, int, float))


def legs_frame(results: Iterable[Mapping[str, Any]]) -> pd.DataFrame:
    """One row per (run, leg): the leg's metrics and the run's scalar metrics, in input order.

    A run-level key that is also a leg key (``comp_s``) gets the prefix ``run_``.
    JSON ``null`` (a non-finite number) becomes NaN.
    """
    rows = []
    for result in results:
        run = {k: _number(v) for k, v in result.items() if k not in RUN_META and _is_scalar(v)}
        if not result.get("legs"):
            raise ValueError(f"result {result.get('scenario')}/{result.get('setting')}/seed {result.get('seed')} has no legs")
        for leg in result["legs"]:
            metrics = {k: _number(v) for k, v in leg.items() if k != "name" and _is_scalar(v)}
            row = {"scenario": result["scenario"], "setting": result["setting"], "seed": int(result["seed"]), "leg": leg["name"]}
            row.update(metrics)
            row.update({(f"run_{k}" if k in metrics else k): v for k, v in run.items()})
            rows.append(row)
    frame = pd.DataFrame(rows)
    if frame.empty:
        raise ValueError("no results to aggregate")
    return frame


def rows_differing_from(new: pd.DataFrame, committed: pd.DataFrame) -> tuple[int, list[str]]:
    """Rows of ``new`` (a legs frame) that differ from the same (setting, seed, leg) of ``committed``.

    Runs are deterministic, so every seed a smaller configuration re-simulates must reproduce the
    committed full run's row exactly, timing columns aside.  Returns the number of rows compared
    and a description of each difference; a row of ``new`` missing from ``committed`` differs.
    """
    values = [c for c in new.columns if c not in KEYS and not is_timing_column(c)]
    reference = committed.set_index(LEG_KEYS)
    out = []
    for row in new.to_dict("records"):
        key = tuple(row[k] for k in LEG_KEYS)
        if key not in reference.index:
            out.append(f"{row['scenario']} {key}: not in the committed results")
            continue
        old = reference.loc[key]
        for column in values:
            a, b = row[column], old.get(column, math.nan)
            if not (a == b or (pd.isna(a) and pd.isna(b))):
                out.append(f"{row['scenario']} {key} {column}: committed {b!r}, now {a!r}")
    return len(new), out


def paired_legs(legs: pd.DataFrame, without: pd.DataFrame) -> pd.DataFrame:
    """The legs of one scenario beside the same (setting, seed, leg) of another (``without``).

    The pairing behind every with/without comparison on the same seeds (Table 4's information
    cost): one row per leg both frames hold, ``without``'s columns suffixed ``_without``.
    """
    return legs.merge(without, on=LEG_KEYS, suffixes=("", "_without"))


def effective_params(results: Iterable[Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    """The effective parameters of each setting, checked identical over its seeds."""
    by_setting: dict[str, dict[str, Any]] = {}
    for result in results:
        setting, params = result["setting"], result["params"]
        if by_setting.setdefault(setting, params) != params:
            raise ValueError(f"setting {setting!r}: seed {result['seed']} ran with different parameters than the other seeds")
    return by_setting


def metric_values(frame: pd.DataFrame, setting: str, leg: str, metric: str) -> pd.Series:
    """``metric`` of one (setting, leg) indexed by seed."""
    if metric not in frame.columns:
        raise ValueError(f"metric {metric!r} is not in the results; known: {sorted(frame.columns)}")
    rows = frame[(frame["setting"] == setting) & (frame["leg"] == leg)]
    if rows.empty:
        raise ValueError(f"no results for setting {setting!r}, leg {leg!r}")
    return rows.set_index("seed")[metric].astype(float).sort_index()


# -- cells -----------------------------------------------------------------------------------
def _parameter_cell(table: str, row: str, column: str, statistic: str, paper: float, value: float) -> dict[str, Any]:
    """A cell holding an input of the runs (weight or preset)."""
    return {"table": table, "row": row, "column": column, "statistic": statistic, "paper": paper, "value": float(value)}


def _cell(
    table: str, row: str, column: str, statistic: str, paper: float, values: pd.Series, boot: Bootstrap,
    reached: pd.Series | None = None,
) -> dict[str, Any]:
    """A cell whose value is the mean of ``values`` over seeds; ``reached`` (0/1 per seed) gives its
    fraction of legs reached (:data:`CELL_COLUMNS`)."""
    cell = {"table": table, "row": row, "column": column, "statistic": statistic, "paper": paper,
            "reached": math.nan if reached is None else float(reached.astype(float).mean())}
    v = values.to_numpy(dtype=float)
    mean, low, high = boot.mean(v)
    finite = v[~np.isnan(v)]
    cell.update(
        value=mean,
        n=len(finite),
        mean=mean,
        median=float(np.median(finite)) if len(finite) else math.nan,
        std=float(np.std(finite, ddof=1)) if len(finite) > 1 else math.nan,
        ci_low=low,
        ci_high=high,
        # the spread of single runs, for comparing a paper value that is one run (Table 6)
        p025=float(np.percentile(finite, 2.5)) if len(finite) else math.nan,
        p975=float(np.percentile(finite, 97.5)) if len(finite) else math.nan,
    )
    return cell


def _bounded(cell: dict[str, Any], bound: float) -> dict[str, Any]:
    """``cell`` with the physical lower bound of its value (``arhc.report.cost_bounds``)."""
    return {**cell, "lower_bound": bound}


def _paper_table(paper: str | Path | Mapping[str, Any], table: str) -> Mapping[str, Mapping[str, float]]:
    values = yaml.safe_load(Path(paper).read_text()) if isinstance(paper, (str, Path)) else paper
    if table not in values:
        raise ValueError(f"paper values have no {table!r}")
    return values[table]


def _rows(settings: Iterable[str], paper: Mapping[str, Any], table: str) -> list[str]:
    """Settings that ran, in the paper's row order; a setting the paper does not have is an error."""
    ran = list(dict.fromkeys(settings))
    unknown = [s for s in ran if s not in paper]
    if unknown:
        raise ValueError(f"{table}: settings {unknown} are not rows of the paper's table")
    return [row for row in paper if row in ran]


def weights_table(table: str, params: Mapping[str, Mapping[str, Any]], paper: Mapping[str, Any]) -> pd.DataFrame:
    """Tables 1, 3, 5: the effective weights (identical over settings) beside the paper's."""
    weights = {tuple(sorted(p["weights"].items())) for p in params.values()}
    if len(weights) != 1:
        raise ValueError(f"{table}: the settings ran with different weights: {sorted(weights)}")
    effective = dict(next(iter(weights)))
    cells = [
        _parameter_cell(table, "weights", column, "parameter", paper["weights"][column], effective[key])
        for key, column in WEIGHT_COLUMNS.items()
    ]
    return pd.DataFrame(cells, columns=CELL_COLUMNS)


def table2(frame: pd.DataFrame, params: Mapping[str, Mapping[str, Any]], paper: Mapping[str, Any], boot: Bootstrap) -> pd.DataFrame:
    """Table 2 (nav-fixed): horizon presets (as the runs recorded them), mean final cost and compute per leg, compute / Short."""
    cells = []
    for row in _rows(frame["setting"], paper, "table2"):
        preset = params[row]["horizon"]
        bounds = there_and_back_bounds(params[row])
        for column in ("w1", "w2", "w3"):
            cells.append(_parameter_cell("table2", row, column, "preset", paper[row][column], preset[column]))
        for leg in ("there", "back"):
            reached = metric_values(frame, row, leg, "reached")
            cost = _cell("table2", row, f"cost_{leg}", "mean", paper[row][f"cost_{leg}"], metric_values(frame, row, leg, "cost"), boot,
                         reached)
            cells.append(_bounded(cost, bounds[leg]))
            cells.append(_cell("table2", row, f"comp_{leg}", "mean", paper[row][f"comp_{leg}"], metric_values(frame, row, leg, "comp_s"),
                               boot, reached))
    if "Short" in set(frame["setting"]):
        for row in _rows(frame["setting"], paper, "table2"):
            if row == "Short":
                continue
            for leg in ("there", "back"):
                for prefix, metric in ((m.column, m.metric) for m in COMPUTE_MEASURES):
                    if metric not in frame:  # results of a version without work counts
                        continue
                    comp, short = metric_values(frame, row, leg, metric), metric_values(frame, "Short", leg, metric)
                    paired = pd.concat([comp, short], axis=1, join="inner")
                    ratio, low, high = boot.ratio_of_means(paired.iloc[:, 0], paired.iloc[:, 1])
                    both = pd.concat([metric_values(frame, row, leg, "reached"), metric_values(frame, "Short", leg, "reached")],
                                     axis=1, join="inner")
                    cells.append(
                        {
                            "table": "table2",
                            "row": row,
                            "column": f"{prefix}_{leg}_ratio",
                            "statistic": f"ratio of mean {metric} to Short",
                            "value": ratio,
                            "paper": paper[row][f"comp_{leg}"] / paper["Short"][f"comp_{leg}"],
                            "n": len(paired.dropna()),
                            "ci_low": low,
                            "ci_high": high,
                            "reached": float(both.to_numpy().mean()),
                        }
                    )
    return pd.DataFrame(cells, columns=CELL_COLUMNS)


def table4(
    with_info: pd.DataFrame,
    without_info: pd.DataFrame,
    params: Mapping[str, Mapping[str, Any]],
    paper: Mapping[str, Any],
    boot: Bootstrap,
) -> pd.DataFrame:
    """Table 4: mean navigation + control cost with (nav-info) and without (nav-mahalanobis) info cost."""
    settings = [s for s in with_info["setting"].unique() if s in set(without_info["setting"])]
    cells = []
    for row in _rows(settings, paper, "table4"):
        bounds = there_and_back_bounds(params[row])
        for label, frame in (("with_info", with_info), ("without_info", without_info)):
            for leg in ("there", "back"):
                column = f"{label}_{leg}"
                cost = _cell("table4", row, column, "mean", paper[row][column], metric_values(frame, row, leg, "cost"), boot,
                             metric_values(frame, row, leg, "reached"))
                cells.append(_bounded(cost, bounds[leg]))
    return pd.DataFrame(cells, columns=CELL_COLUMNS)


def table6(frame: pd.DataFrame, params: Mapping[str, Mapping[str, Any]], paper: Mapping[str, Any], boot: Bootstrap) -> pd.DataFrame:
    """Table 6: intercept weights (as the runs recorded them), mean closest approach (CAP) and final covariance trace per case."""
    cells = []
    for row in _rows(frame["setting"], paper, "table6"):
        weights = params[row]["weights"]
        for column, key in (("W_info0", "w_info0"), ("W_nav0", "w_nav0")):
            cells.append(_parameter_cell("table6", row, column, "preset", paper[row][column], weights[key]))
        for column in ("cap_m", "trace_P_final_m2"):
            cells.append(_cell("table6", row, column, "mean", paper[row][column], metric_values(frame, row, "intercept", column), boot))
    return pd.DataFrame(cells, columns=CELL_COLUMNS)


#: How each table is computed from the frames and effective parameters of its scenarios (in
#: the manifest's order: Table 4 is nav-info, then nav-mahalanobis).
_BUILDERS: dict[str, Callable[..., pd.DataFrame]] = {
    **{t: lambda table, frames, params, paper, boot: weights_table(table, params[0], paper) for t in ("table1", "table3", "table5")},
    "table2": lambda table, frames, params, paper, boot: table2(frames[0], params[0], paper, boot),
    "table4": lambda table, frames, params, paper, boot: table4(frames[0], frames[1], params[0], paper, boot),
    "table6": lambda table, frames, params, paper, boot: table6(frames[0], params[0], paper, boot),
}


def build_table(
    table: str,
    legs: Mapping[str, str | Path],
    params: Mapping[str, str | Path],
    paper: str | Path | Mapping[str, Any],
    bootstrap: Bootstrap,
) -> pd.DataFrame:
    """Cells of one of Tables 1-6 from the aggregates of its scenarios (``arhc.report.manifest``), by name."""
    if table not in _BUILDERS:
        raise ValueError(f"unknown table {table!r}; choose one of {sorted(_BUILDERS)}")
    scenarios = TABLES[table].scenarios
    missing = [s for s in scenarios if s not in legs or s not in params]
    if missing:
        raise ValueError(f"{table} needs the results of scenarios {missing}")
    frames = {s: read_frame(legs[s]) for s in scenarios}
    effective = {s: json.loads(Path(params[s]).read_text()) for s in scenarios}
    return table_cells(table, frames, effective, paper, bootstrap)


def table_cells(
    table: str,
    legs: Mapping[str, pd.DataFrame],
    params: Mapping[str, Mapping[str, Any]],
    paper: str | Path | Mapping[str, Any],
    bootstrap: Bootstrap,
) -> pd.DataFrame:
    """Cells of one of Tables 1-6 from the frames and effective parameters of its scenarios in memory."""
    if table not in _BUILDERS:
        raise ValueError(f"unknown table {table!r}; choose one of {sorted(_BUILDERS)}")
    scenarios = TABLES[table].scenarios
    reference = _paper_table(paper, table)
    return _BUILDERS[table](table, [legs[s] for s in scenarios], [params[s] for s in scenarios], reference, bootstrap)


# -- summaries -------------------------------------------------------------------------------
#: Metrics summarised as counts of runs (a run with any collision counts once).
COUNTED = {"reached": "runs reached", "collisions": "runs with collisions", "fallbacks": "runs with fallbacks"}


def summary_table(frame: pd.DataFrame, boot: Bootstrap) -> pd.DataFrame:
    """Every numeric metric per (setting, leg): n, mean, median, std, CI of the mean, min, max."""
    metrics = [c for c in frame.columns if c not in KEYS and pd.api.types.is_numeric_dtype(frame[c])]
    rows = []
    for (setting, leg), group in frame.groupby(["setting", "leg"], sort=False):
        for metric in metrics:
            v = group[metric].astype(float).to_numpy()
            finite = v[~np.isnan(v)]
            mean, low, high = boot.mean(v)
            rows.append(
                {
                    "setting": setting,
                    "leg": leg,
                    "metric": metric,
                    "n": len(finite),
                    "mean": mean,
                    "median": float(np.median(finite)) if len(finite) else math.nan,
                    "std": float(np.std(finite, ddof=1)) if len(finite) > 1 else math.nan,
                    "ci_low": low,
                    "ci_high": high,
                    "min": float(finite.min()) if len(finite) else math.nan,
                    "max": float(finite.max()) if len(finite) else math.nan,
                    "count_positive": int(np.sum(finite > 0)),
                }
            )
        for rate, (numerator, denominator) in RATES.items():
            if numerator in group and denominator in group:
                pairs = group[[numerator, denominator]].astype(float)
                value, low, high = boot.ratio_of_means(pairs[numerator], pairs[denominator])
                rows.append({"setting": setting, "leg": leg, "metric": rate, "n": len(pairs), "mean": value,
                             "median": math.nan, "ci_low": low, "ci_high": high})
    return pd.DataFrame(rows)


#: Rates over all re-plans of a (setting, leg): ratio of the sums (= of the means) over runs.
RATES = {"fallback_rate": ("fallbacks", "replans")}


# -- formatting and writing ------------------------------------------------------------------
def with_reached(cell: Mapping[str, Any]) -> str:
    """A cell's value, with the fraction of its legs that reached their goal beside it when not all did."""
    value = format_number(cell["value"])
    reached = cell.get("reached")
    if reached is None or pd.isna(reached) or float(reached) >= 1.0:
        return value
    percent = math.floor(1000.0 * float(reached)) / 10.0  # floored: 199 of 200 is not "100 %"
    return f"{value} (legs reached {percent:g} %)"


def cells_markdown(cells: pd.DataFrame) -> str:
    """Markdown with one line per cell and one quantity per column: ours, its CI, median, the paper's."""
    lines = ["| row | column | ours (mean) | 95 % CI of the mean | median | paper |", "|---|---|---:|---:|---:|---:|"]
    for cell in cells.to_dict("records"):
        ci = format_interval(cell.get("ci_low"), cell.get("ci_high"))
        median = "" if pd.isna(cell.get("median")) else format_number(cell["median"])
        lines.append(f"| {cell['row']} | {cell['column']} | {with_reached(cell)} | {ci} | {median} | "
                     f"{format_number(cell['paper'])} |")
    return "\n".join(lines) + "\n"


SUMMARY_METRICS = (
    "cost", "comp_s", "evaluations", "stage_evaluations", "replans", "fallback_rate", "mean_horizon_s", "min_clearance_m",
    "sim_time_s", "info_cost",
)  # fmt: skip


def summary_markdown(summary: pd.DataFrame) -> str:
    """Markdown of a summary: counts of reached / collided / fallback runs and mean (median) of the rest."""
    present = list(dict.fromkeys(summary["metric"]))
    counted = [m for m in COUNTED if m in present]
    shown = [m for m in SUMMARY_METRICS if m in present]
    extras = [m for m in present if m not in COUNTED and m not in SUMMARY_METRICS and not m.startswith("run_") and m not in ("wall_s",)]
    header = ["setting", "leg", "runs", *[COUNTED[m] for m in counted], *[f"{m} mean (median)" for m in shown + extras]]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for (setting, leg), group in summary.groupby(["setting", "leg"], sort=False):
        by = group.set_index("metric")
        n_runs = int(by["n"].max())
        out = [str(setting), str(leg), str(n_runs)]
        out += [str(int(by.loc[m, "count_positive"])) for m in counted]
        out += [_mean_median(by.loc[m]) for m in shown + extras]
        lines.append("| " + " | ".join(out) + " |")
    return "\n".join(lines) + "\n"


def _mean_median(row: pd.Series) -> str:
    """``mean (median)``, or the mean alone for a rate (no per-run median)."""
    if pd.isna(row["median"]):
        return format_number(row["mean"])
    return f"{format_number(row['mean'])} ({format_number(row['median'])})"


def write_frame(frame: pd.DataFrame, path: str | Path) -> None:
    """CSV of a frame, written atomically."""
    write_text(path, frame.to_csv(index=False))


def read_frame(path: str | Path, timing: bool = False) -> pd.DataFrame:
    """A CSV the pipeline wrote, checked by its kind (``arhc.report.checked_files.read_csv``); with
    ``timing``, the timing rows beside claims, cells and tables too."""
    return read_csv(path, timing=timing)


def timing_columns(frame: pd.DataFrame) -> list[str]:
    """Columns of a legs frame that measure time on this machine (``arhc.run_result.is_timing_column``)."""
    return [c for c in frame.columns if c not in KEYS and is_timing_column(c)]


def write_legs(frame: pd.DataFrame, path: str | Path) -> Path:
    """A legs frame as ``path`` without its timing columns and ``timing.csv`` beside it (keys + timing).

    A second run of the same seeds rewrites ``timing.csv`` only: the CPU and wall seconds move
    with the machine and its load, everything in ``legs.csv`` is simulated and bit-identical.
    Returns the timing file's path.
    """
    timing = timing_columns(frame)
    timing_path = Path(path).with_name(TIMING_FILE)
    write_frame(frame.drop(columns=timing), path)
    write_frame(frame[[*KEYS, *timing]], timing_path)
    return timing_path


def write_json(obj: Any, path: str | Path) -> None:
    write_text(path, json.dumps(obj, indent=1, sort_keys=True) + "\n")


def is_timing_cell(name: str) -> bool:
    """A table cell (``table.row.column`` or a column) of CPU seconds: :data:`TIMING_CELL_COLUMNS`."""
    return str(name).rsplit(".", 1)[-1] in TIMING_CELL_COLUMNS


def write_split(frame: pd.DataFrame, timing: pd.Series, path: str | Path, timing_path: str | Path | None = None) -> None:
    """``frame``'s rows as CSV at ``path`` without those ``timing`` marks, which go to
    ``timing_path`` (default: ``arhc.report.checked_files.timing_sibling``), so that a second run
    of the same seeds rewrites the timing file only."""
    timing = timing.astype(bool).to_numpy()
    write_frame(frame[~timing], path)
    write_frame(frame[timing], timing_path if timing_path is not None else timing_sibling(path))


def write_table(
    cells: pd.DataFrame,
    csv_path: str | Path,
    md_path: str | Path,
    timing_csv: str | Path | None = None,
    timing_md: str | Path | None = None,
) -> None:
    """A table as CSV (one row per cell) and Markdown (wide); with ``timing_csv`` / ``timing_md``,
    its CPU-second cells (:func:`is_timing_cell`) go there instead, so the main files hold no timing."""
    timing = cells["column"].map(is_timing_cell)
    main = cells[~timing] if timing_csv is not None else cells
    write_frame(main, csv_path)
    write_text(md_path, cells_markdown(main))
    if timing_csv is not None:
        write_frame(cells[timing], timing_csv)
    if timing_md is not None:
        write_text(timing_md, cells_markdown(cells[timing]) if timing.any() else "No cell of this table is timing.\n")


def write_summary(
    summary: pd.DataFrame,
    csv_path: str | Path,
    md_path: str | Path,
    timing_csv: str | Path | None = None,
    timing_md: str | Path | None = None,
) -> None:
    """A summary as CSV + Markdown; with ``timing_csv`` / ``timing_md``, its timing metrics (CPU and
    wall seconds, :func:`arhc.run_result.is_timing_column`) go there instead, so the main files hold no timing."""
    timing = summary["metric"].map(is_timing_column)
    main = summary[~timing] if timing_csv is not None else summary
    write_frame(main, csv_path)
    write_text(md_path, summary_markdown(main))
    if timing_csv is not None:
        write_frame(summary[timing], timing_csv)
    if timing_md is not None:
        write_text(timing_md, summary_timing_markdown(summary[timing]))


def summary_timing_markdown(summary: pd.DataFrame) -> str:
    """Markdown of a summary's timing metrics: mean (median) of each per setting and leg (timing only)."""
    metrics = list(dict.fromkeys(summary["metric"]))
    header = ["setting", "leg", *[f"{m} [s] mean (median)" for m in metrics]]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for (setting, leg), group in summary.groupby(["setting", "leg"], sort=False):
        by = group.set_index("metric")
        lines.append("| " + " | ".join([str(setting), str(leg), *[_mean_median(by.loc[m]) for m in metrics]]) + " |")
    return "\n".join(lines) + "\n"
