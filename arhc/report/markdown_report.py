"""The generated report ``report/index.md``.

It gathers what the pipeline produced: the claims' verdicts, Tables 1-6 beside the paper's
values with the tolerance comparison, Figures 4-13, a summary of every scenario's runs, the
assumptions (configured list and effective parameters of every scenario), the re-run
reproducibility check, software versions, the machine and the time the jobs took.
"""

from __future__ import annotations

import datetime as dt
import json
import math
import os
import platform
import subprocess
import sys
import textwrap
from collections.abc import Iterable, Mapping, Sequence
from importlib import metadata
from pathlib import Path
from typing import Any

import pandas as pd

from arhc.report import closed_loop
from arhc.report.aggregate import paired_legs
from arhc.report import paper_readings as readings_module
from arhc.report.statistics import format_interval, format_number
from arhc.report.checked_files import read_claims, read_csv
from arhc.report.markup import markdown_text
from arhc.atomic import write_text
from arhc.report.claims import CLAIM_IDS, FAILS, HOLDS, IDENTITY, INCONCLUSIVE, NOT_EVALUATED, RESULT
from arhc.report.manifest import FIGURES, TABLES
from arhc.report.answer import answer_markdown
from arhc.report.tolerance import counts_sentence, failing_rows, reason_numbers, timing_rows

PACKAGES = ("arhc", "numpy", "scipy", "pandas", "matplotlib", "numba", "cvxpy", "clarabel", "filterpy", "pyyaml", "snakemake")
SESSION_GAP_S = 60.0  # idle time [s] that separates two Snakemake invocations in the job records
VERDICT_MARK = {HOLDS: "✅ holds", FAILS: "❌ does not hold", INCONCLUSIVE: "❔ inconclusive", NOT_EVALUATED: "– not evaluated"}
IDENTITY_MARK = "🟰 identity"
WIDTH = 100  # prose is wrapped to this width; tables keep long text in lists below them (no line over 400)


# -- environment -----------------------------------------------------------------------------
def software_versions() -> dict[str, str]:
    """Python, platform, the pinned packages and the git revision of the checkout."""
    versions = {"python": sys.version.split()[0], "platform": platform.platform()}
    for package in PACKAGES:
        try:
            versions[package] = metadata.version(package)
        except metadata.PackageNotFoundError:
            versions[package] = "not installed"
    versions["git"] = code_revision()
    return versions


#: What a report's label leaves out: its own products and the prose about them, so that the commit
#: of a regenerated report (or of the README) does not change the label of the code it ran.
NOT_CODE = (":(top,exclude)report", ":(top,exclude)docs", ":(top,exclude,glob)*.md", ":(top,exclude)CITATION.cff")


def code_revision() -> str:
    """The last commit that changed the code, the configuration or the paper's values (anything
    but :data:`NOT_CODE`), ``-dirty`` when such a tracked file differs from it.

    The full run writes its committed outputs into ``report/`` before the report is written, and
    the report is committed after the run, so neither ``git describe --dirty`` nor ``HEAD`` would
    say which code made it: a second run of the report's commit must print the same label.
    """

    def git(*args: str) -> str:
        return subprocess.run(["git", *args], capture_output=True, text=True, check=True, timeout=10).stdout.strip()

    try:
        changed = git("status", "--porcelain", "--untracked-files=no", "--", ":(top)", *NOT_CODE)
        return git("log", "-1", "--format=%h", "--", ":(top)", *NOT_CODE) + ("-dirty" if changed else "")
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def _proc_field(path: str, key: str) -> str | None:
    try:
        for line in Path(path).read_text().splitlines():
            if line.startswith(key):
                return line.split(":", 1)[1].strip()
    except OSError:
        return None
    return None


def machine() -> dict[str, str]:
    """Cores, CPU model and memory of this machine."""
    memory_kb = _proc_field("/proc/meminfo", "MemTotal")
    memory = f"{int(memory_kb.split()[0]) / 2**20:.1f} GiB" if memory_kb else "unknown"
    return {
        "cores": str(os.cpu_count()),
        "cpu": _proc_field("/proc/cpuinfo", "model name") or platform.processor() or "unknown",
        "memory": memory,
        "os": platform.platform(),
    }


def job_times(benchmarks: Iterable[str | Path]) -> tuple[pd.DataFrame, dict[str, float]]:
    """Per-rule job counts and times from Snakemake benchmark files, and the run's overall span.

    A benchmark file is written when its job ends, so a job ran from ``mtime - s`` to ``mtime``;
    the span is first start to last end over the jobs behind this report.  A job's CPU seconds
    come from its own record ``<benchmark>.cpu`` where it wrote one (the simulation jobs: their
    process's user + system time), else from the benchmark's ``cpu_time``, which Snakemake
    samples every 0.5 s for 15 s and then every 30 s, so it misses up to 30 s of a longer job.
    """
    rows = []
    missing = 0
    for path in map(Path, benchmarks):
        if not path.exists():
            missing += 1
            continue
        record = pd.read_csv(path, sep="\t").iloc[-1]
        end = path.stat().st_mtime
        below = path.parts[path.parts.index("benchmarks") + 1 :] if "benchmarks" in path.parts else (path.name,)
        rule = Path(below[0]).stem  # results/benchmarks/<rule>/... or results/benchmarks/<rule>.tsv
        own = path.with_suffix(".cpu")
        cpu = float(own.read_text()) if own.exists() else float(record.get("cpu_time", float("nan")))
        rows.append({"rule": rule, "wall_s": float(record["s"]), "cpu_s": cpu, "start": end - float(record["s"]), "end": end})
    frame = pd.DataFrame(rows, columns=["rule", "wall_s", "cpu_s", "start", "end"])
    per_rule = frame.groupby("rule", sort=False).agg(jobs=("wall_s", "size"), wall_s=("wall_s", "sum"), cpu_s=("cpu_s", "sum")).reset_index()
    stretch = longest_stretch(frame)
    totals = {
        "jobs": float(len(frame)),
        "missing": float(missing),
        "wall_s": float(frame["wall_s"].sum()),
        "cpu_s": float(frame["cpu_s"].sum()),
        "span_s": float(frame["end"].max() - frame["start"].min()) if len(frame) else float("nan"),
        "stretch_jobs": float(len(stretch)),
        "stretch_span_s": float(stretch["end"].max() - stretch["start"].min()) if len(stretch) else float("nan"),
    }
    return per_rule, totals


def longest_stretch(jobs: pd.DataFrame, gap_s: float = SESSION_GAP_S) -> pd.DataFrame:
    """Jobs of the uninterrupted stretch with the most job wall time: the full run, not a later
    re-run of a few downstream jobs (e.g. after a regression band moved).

    A new stretch begins where a job starts more than ``gap_s`` after every earlier job ended.
    """
    if jobs.empty:
        return jobs
    ordered = jobs.sort_values("start").reset_index(drop=True)
    previous_end = ordered["end"].cummax().shift(fill_value=-math.inf)
    stretch = (ordered["start"] > previous_end + gap_s).cumsum()
    return ordered[stretch == ordered.groupby(stretch)["wall_s"].sum().idxmax()]


# -- sections --------------------------------------------------------------------------------
def wrap(text: str, indent: str = "") -> str:
    """A paragraph (or a list item, with ``indent`` on its continuation lines) wrapped to ``WIDTH``."""
    return textwrap.fill(text, WIDTH, subsequent_indent=indent, break_long_words=False, break_on_hyphens=False)


def wrap_prose(markdown: str) -> str:
    """Every line of prose (not a table row) longer than ``WIDTH`` wrapped; list items keep their indent."""
    out = []
    for line in markdown.splitlines():
        if len(line) <= WIDTH or line.lstrip().startswith("|"):
            out.append(line)
            continue
        body = line.lstrip()
        indent = " " * (len(line) - len(body)) + ("  " if body.startswith(("- ", "* ")) else "")
        out.append(" " * (len(line) - len(body)) + wrap(body, indent))
    return "\n".join(out) + ("\n" if markdown.endswith("\n") else "")


def _markdown_table(frame: pd.DataFrame) -> str:
    def text(v: Any) -> str:
        if isinstance(v, float):
            return format_number(v)
        return markdown_text(v)  # results and config text: no HTML, links or table breaks (arhc/report/markup.py)

    lines = ["| " + " | ".join(map(str, frame.columns)) + " |", "|" + "---|" * len(frame.columns)]
    lines += ["| " + " | ".join(text(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def claims_section(claims: pd.DataFrame) -> str:
    """The claims: tallies of the results, one row per claim (the paper's words, kind, verdict,
    evidence), then what each claim measures and every test."""
    summary = claims[claims["level"] == "claim"]
    results, identities = summary[summary["kind"] == RESULT], summary[summary["kind"] == IDENTITY]
    counts = results["verdict"].value_counts()
    checks = identities["note"].astype(str).str.removeprefix("code check: ").value_counts()
    out = ["## Claims of the paper\n"]
    out.append(
        f"**{len(results)} results:** " + ", ".join(f"{VERDICT_MARK[v]}: {int(counts.get(v, 0))}" for v in VERDICT_MARK)
        + f".  **{len(identities)} identities** of the model, not counted as results (their numerical check of the code: "
        + (", ".join(f"{v}: {int(k)}" for v, k in checks.items()) or "none") + ").\n"
    )
    out.append(
        "Each claim quotes the sentence of the paper it tests and is tested on the regenerated data: a statistic over seeds "
        "(paired: the same forest and noise for every setting of a seed) or traced runs, its 95% percentile-bootstrap "
        "interval and the hypothesis it should satisfy.  *Holds*: the whole interval satisfies it; *does not hold*: the "
        "whole interval violates it; *inconclusive*: the interval straddles the boundary, or the test rests on fewer than "
        "`claims.min_samples` seeds.  A claim holds when all its tests hold and does not hold when any does not (a claim "
        "about *some* case: when any holds, and when none does).  An *identity* is true for any data in the model (the "
        "reason is given); its tests only check the code.  One claim per sentence of the paper: a sentence tested "
        "in several scenarios or measures is one claim with those as its tests.  Only its *deciding* tests decide "
        "a claim (for compute: stage-evaluations); tests marked *shown* (another measure of the same quantity) and "
        "*timing* (CPU seconds, which move with the machine and its load) are reported and never decide.  "
        "Definitions: `arhc/report/claims/catalogue.py`.  The table gives "
        "the verdicts; the paper's sentence and the evidence of each claim follow it.\n"
    )

    table = pd.DataFrame(
        {
            "claim": summary["claim"],
            "kind": summary["kind"],
            "verdict": [IDENTITY_MARK if v == IDENTITY else VERDICT_MARK[v] for v in summary["verdict"]],
            "source": summary["source"],
        }
    )
    out.append(_markdown_table(table))
    out.append("\n".join(
        wrap(f"- **{markdown_text(c)}**: the paper says “{markdown_text(q)}”", "  ") + "\n" + wrap(f"  *Evidence:* {markdown_text(e)}", "  ")
        for c, q, e in zip(summary["claim"], summary["quote"], summary["evidence"])
    ) + "\n")
    out.append("\n<details><summary>What each claim measures</summary>\n")
    out.append("\n" + "\n".join(wrap(f"- **{markdown_text(c)}**: {markdown_text(s)}", "  ") for c, s in zip(summary["claim"], summary["statement"])) + "\n\n</details>\n")
    out.append("\n<details><summary>Every test (of an identity: a check of the code; the timing tests, in CPU seconds, "
               "are in the timing file `data/claims-timing.csv`)</summary>\n")
    tests = claims[claims["level"] == "test"]
    tests = tests.assign(
        note=tests["note"].astype(object).where(tests["note"].notna(), ""),
        verdict=tests["verdict"].where(tests["kind"] != IDENTITY, "code check: " + tests["verdict"].astype(str)),
    )[["claim", "test", *(["role"] if "role" in tests.columns else []), "estimate", "ci_low", "ci_high", "hypothesis", "n", "verdict", "note"]]
    out.append("\n" + _markdown_table(tests) + "\n</details>\n")
    return "\n".join(out)


def tolerance_section(cells: pd.DataFrame, reruns: pd.DataFrame) -> str:
    """Counts (:func:`arhc.report.tolerance.counts_sentence`), failing cells, deviations with their
    reasons beside them, every cell; reasons numbered once for every report (``reason_numbers``)."""
    failed = failing_rows(cells)
    numbers = reason_numbers(cells)
    counts = counts_sentence(cells, reruns)
    timing = timing_rows(cells)
    cells = cells[~timing]  # counted; their CPU seconds are in the timing files only
    deviating = cells[cells["kind"] == "deviates"]
    out = ["## Comparison with the paper's tables\n"]
    out.append(
        f"{counts}  Each cell is compared with config/paper_values.yaml by the principle "
        "config/tolerances.yaml states for its column; a `deviates` cell fails its column's principle, a "
        "`not_compared` one cannot be compared (Matlab seconds); both stay inside a regression band around the "
        "committed full run (config/regression_bands.yaml), and every cost stays above the straight-line bound "
        "of its leg.  `snakemake check` fails on a failing cell.  "
        f"The {int(timing.sum())} cells of CPU seconds (Table 2's `comp_*`) are counted apart and never judged, and listed "
        "with their numbers only in the timing files `data/compare/cells-timing.csv` and `tables/table2-timing.md` (they move "
        "with the machine).\n"
    )
    if len(failed):
        out.append(_markdown_table(failed[["cell", "ours", "paper", "kind", "tol", "band_low", "band_high", "lower_bound"]]))
    if len(deviating):
        out.append("\n**Not reproduced (deviations from the paper)**, grouped by their reason:\n")
        for reason, group in deviating.groupby(deviating["reason"].fillna("").astype(str), sort=False):
            shown = group.assign(ours=[format_interval_with(o, lo, hi) for o, lo, hi in zip(group["ours"], group["ci_low"], group["ci_high"])])
            out.append(wrap(f"- **[R{numbers[reason]}]** {markdown_text(reason)}", "  "))
            out.append("  " + "; ".join(f"`{c}` {o} (paper {format_number(p)})" for c, o, p in zip(shown["cell"], shown["ours"], shown["paper"])) + "\n")
    refs = cells["reason"].fillna("").astype(str).map(lambda text: f"[R{numbers[text]}]")
    out.append("\n<details><summary>Every compared cell and its reason</summary>\n")
    columns = ["cell", "ours", "ci_low", "ci_high", "paper", "kind", "tol", "band_low", "band_high", "lower_bound", "passed", "reason"]
    out.append("\n" + _markdown_table(cells.assign(reason=refs)[columns]) + "\n"
               + "\n".join(wrap(f"- **[R{n}]** {markdown_text(text)}", "  ") for text, n in numbers.items()) + "\n\n</details>\n")
    identical = reruns["identical"].map(lambda v: str(v) == "True")
    if not identical.all():
        out.append("\n**Re-runs that differ from their batch run.**\n")
        out.append(_markdown_table(reruns[~identical][["rerun", "difference"]]))
    return "\n".join(out)


def format_interval_with(value: float, low: float, high: float) -> str:
    """``value [low, high]``, or the value alone without an interval."""
    interval = format_interval(low, high)
    return f"{format_number(value)} {interval}".strip()


def tables_section(tables: Sequence[str | Path]) -> str:
    out = ["## Tables 1-6\n", "One line per cell: ours (the mean over seeds), its 95% bootstrap CI and the median, then the paper's value as printed. "
           "Compute is compared as the ratio to Short, never in seconds; the cells of CPU seconds (`comp_*`) are in "
           "the timing files `tables/<table>-timing.md` (and `.csv`) beside each table.\n"]
    for path in map(Path, tables):
        out.append(f"### {TABLES[path.stem].heading}\n\n{path.read_text()}\nCSV: `report/tables/{path.stem}.csv`\n")
    return "\n".join(out)


def figures_section(figures: Sequence[str | Path], index_dir: Path) -> str:
    out = ["## Figures 4-13\n", "Rebuild one with e.g. `snakemake report/figures/fig06.png`.\n"]
    for path in map(Path, figures):
        relative = os.path.relpath(path, index_dir)
        figure = FIGURES[path.stem]
        out.append(f"### {figure.heading}\n\n![{path.stem}]({relative})\n\n{figure.caption}\n")
    return "\n".join(out)


def summaries_section(summaries: Sequence[str | Path]) -> str:
    out = ["## Runs per scenario\n", "Counts of runs, then every metric per setting and leg as mean (median); full statistics in the CSV beside each file.  "
           "The planner's CPU seconds and the runs' wall seconds are timing (they move with the machine): they are in "
           "`tables/summary-<scenario>-timing.md` (and `.csv`) beside each summary.\n"]
    for path in map(Path, summaries):
        header, _, rest = path.read_text().partition("\n")  # metric columns read "mean (median)": said once above
        out.append(f"### {path.stem.removeprefix('summary-')}\n\n{header.replace(' mean (median)', '')}\n{rest}")
    return "\n".join(out)


def _flatten(params: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    flat: dict[str, Any] = {}
    for key, value in params.items():
        if isinstance(value, Mapping):
            flat.update(_flatten(value, f"{prefix}{key}."))
        else:
            flat[f"{prefix}{key}"] = value
    return flat


def assumptions_section(config: Mapping[str, Any], params: Sequence[str | Path]) -> str:
    out = ["## Assumptions\n", "Choices where the paper is silent or ambiguous (config `assumptions`):\n"]
    out += [f"- {markdown_text(text)}" for text in config.get("assumptions", [])]
    out.append("\nEffective parameters of every scenario (`arhc.sim.missions` defaults, overridden by config `scenarios.<name>.params` where marked):\n")
    for path in map(Path, params):
        scenario = path.parent.name
        by_setting = json.loads(path.read_text())
        overrides = _flatten(config["scenarios"].get(scenario, {}).get("params", {}))
        first = _flatten(next(iter(by_setting.values())))
        rows = [{"parameter": k, "value": json.dumps(v), "source": "config" if k in overrides else "default"} for k, v in first.items()]
        differing = [s for s, p in by_setting.items() if _flatten(p) != first]
        note = f" (settings {differing} differ)" if differing else " (same for every setting)"
        out.append(f"\n<details><summary>{scenario}{note}</summary>\n\n{_markdown_table(pd.DataFrame(rows))}\n</details>\n")
    return "\n".join(out)


def _batch_sizes(batch_size: Mapping[str, int]) -> str:
    """``{"grid": 100, ...}`` as "seeds per simulation job: 100 (grid), ..."."""
    return "seeds per simulation job: " + ", ".join(f"{size} ({kind})" for kind, size in batch_size.items())


#: The file beside ``index.md`` with the run's date, wall time and job times (:func:`timing_section`).
TIMING_PAGE = "timing.md"


def environment_section(config: Mapping[str, Any]) -> str:
    """The run's configuration, machine and software; its date and times are in :data:`TIMING_PAGE`
    (they change on every run, this section does not)."""
    versions, host = software_versions(), machine()
    seeds = config["seeds"]
    out = ["## Run\n"]
    out.append(
        f"Seeds {seeds['first']}-{seeds['first'] + seeds['count'] - 1} per (scenario, setting) unless a scenario sets its own, "
        f"{_batch_sizes(config['batch_size'])}; bootstrap {config['bootstrap']['resamples']} resamples, "
        f"{config['bootstrap']['confidence']:.0%} intervals, seed {config['bootstrap']['seed']}.\n"
    )
    out.append(
        f"**Time.** The run's date, wall time and the time of every rule's jobs are in [{TIMING_PAGE}]({TIMING_PAGE}) "
        "(timing only: it moves with the machine and its load; the CPU-second cells of the tables are marked as timing).\n"
    )
    out.append("**Machine.** " + "; ".join(f"{k}: {v}" for k, v in host.items()) + "\n")
    out.append("**Software.** " + "; ".join(f"{k} {v}" for k, v in versions.items()) + "\n")
    out.append(
        "**Performance.** The per-component figures of the design targets (SLAM step, one re-plan per "
        "backend, one navigation run) are measured by `bash benchmarks/run_all.sh`, which writes "
        "[performance.md](performance.md); they are not part of this DAG so that they run on an idle machine.\n"
    )
    return "\n".join(out)


def timing_section(benchmarks: Iterable[str | Path], generated: str, run_label: str) -> str:
    """:data:`TIMING_PAGE`: when the report was generated and how long its jobs took (timing only)."""
    per_rule, totals = job_times(benchmarks)
    out = [f"# Timing of the run: {markdown_text(run_label)}\n"]
    out.append(
        f"Timing only: these numbers move with the machine and its load, nothing else in the report does.  "
        f"Generated {generated}; the report is [index.md](index.md).\n"
    )
    out.append(
        f"**Time.** {int(totals['jobs'])} jobs behind this report took {totals['wall_s']:.0f} s of job wall time and "
        f"{totals['cpu_s']:.0f} s of CPU; from the first job's start to the last job's end {totals['span_s']:.0f} s "
        f"({totals['span_s'] / 60:.1f} min).  The longest uninterrupted stretch of jobs (no idle gap over "
        f"{SESSION_GAP_S:.0f} s: the full run, without later re-runs of a few jobs) ran {int(totals['stretch_jobs'])} jobs in "
        f"{totals['stretch_span_s']:.0f} s of wall time ({totals['stretch_span_s'] / 60:.1f} min)."
        + (f" {int(totals['missing'])} jobs have no benchmark record." if totals["missing"] else "")
        + "\n"
    )
    out.append(_markdown_table(per_rule.rename(columns={"wall_s": "wall [s]", "cpu_s": "CPU [s]"})))
    return "\n".join(out)


def readings_section(
    verdicts: pd.DataFrame, claims: pd.DataFrame, config: Mapping[str, Any], reading_cells: pd.DataFrame | None = None
) -> str:
    """The verdicts once more, under every reading of what the paper leaves unstated (readings.md),
    and the agreement score of the main grid and of the closest reading (``reading_cells``)."""
    found = readings_module.readings_of(config["readings"])
    return (
        "## Readings of what the paper leaves unstated\n\n"
        f"{len(found)} alternatives of {len(config['readings']['quantities'])} unstated quantities, each on its own seeds "
        "paired with the main grid: every claim's verdict under each, and the deviating cells, in "
        "[readings.md](readings.md).\n\n" + readings_module.judged_once_more_markdown(claims, verdicts, found) + "\n"
        + ("" if reading_cells is None else closest_markdown(reading_cells, verdicts, found))
    )


def closest_markdown(cells: pd.DataFrame, verdicts: pd.DataFrame, found: Mapping[str, Any]) -> str:
    """The agreement score of the main grid and, beside it, of the closest reading and the default on its seeds."""
    scores = readings_module.agreement_scores(cells, list(found))
    if scores.empty:
        return ""
    by = scores.set_index(["reading", "label"])["score"]
    out = ["\n**Agreement with the paper** (one score fixed before any search: the RMS of ln(ours / paper) over the "
           "compared cells of Tables 2, 4 and 6, each table weighted equally; docs/readings.md#the-closest-reading): "
           f"the main grid scores {by[('full', 'full')]:.3f}."]
    name = "closest"
    if (name, name) in by.index:
        changed = verdicts[(verdicts["reading_name"] == name) & (verdicts["default"] != verdicts["reading"])]
        overrides = {k: v for params in found[name].params.get("per_scenario", {}).values() for k, v in params.items()}
        combination = ", ".join(f"{k} = {v}" for k, v in overrides.items()) or "none"
        out.append(f"The closest reading found by the search (`snakemake closest_reading`; overrides {combination}) scores {by[(name, name)]:.3f} on its {len(found[name].seeds)} seeds against "
                   f"{by[(name, 'default')]:.3f} for the default on the same seeds, and changes {len(changed)} claim "
                   "verdicts (its column in readings.md).  It is a finding about what the paper probably did, not a "
                   "default.")
    return " ".join(out) + "\n"


#: Below this relative difference of mean costs a term of the objective is called inert.
INERT_REL = 1e-3


def inert_terms_section(tables: Sequence[str | Path], legs: pd.DataFrame | None = None) -> str:
    """Where a term of the paper's objective changes (almost) nothing under the default, with the numbers.

    The information cost (eq. 9, Table 3's W_info0) is the one term with a paired control: Table 4
    holds nav-info (with it) beside nav-mahalanobis (without it) on the same seeds.  The relative
    differences of its mean costs, beside the paper's, say whether the term moved the flights;
    ``legs`` (the main grid's legs frame) adds the same count leg by leg, naming the largest.
    """
    table4 = [Path(p) for p in tables if Path(p).stem == "table4"]
    if not table4 or not table4[0].with_suffix(".csv").exists():
        return ""
    frame = pd.read_csv(table4[0].with_suffix(".csv")).set_index(["row", "column"])
    pairs = [(row, leg) for row in dict.fromkeys(r for r, _ in frame.index) for leg in ("there", "back")
             if {(row, f"with_info_{leg}"), (row, f"without_info_{leg}")} <= set(frame.index)]
    if not pairs:
        return ""

    def relative(column: str) -> pd.Series:
        return pd.Series({pair: frame.loc[(pair[0], f"with_info_{pair[1]}"), column]
                          / frame.loc[(pair[0], f"without_info_{pair[1]}"), column] - 1.0 for pair in pairs})

    ours = relative("value")
    largest = ours.abs().idxmax()
    inert = int((ours.abs() < INERT_REL).sum())
    mostly_inert = 2 * inert > len(pairs)
    verdict = ("is inert under the default" if inert == len(pairs)
               else "is nearly inert under the default" if mostly_inert
               else "changes the flights under the default")
    text = [f"The information cost (eq. 9, W_info0 = 2e-5 of Table 3) {verdict}: of the {len(pairs)} paired cells of "
            f"Table 4 (nav-info with it, nav-mahalanobis without it, on the same seeds) {inert} differ by less than "
            f"{100 * INERT_REL:g} % (the threshold of inert); the largest, {largest[0]} {largest[1]}, by "
            f"{100 * ours[largest]:+.4f} %."]
    paper = relative("paper").abs().dropna() if "paper" in frame.columns else pd.Series(dtype=float)
    if not paper.empty:
        text.append(f"The paper's pairs differ by {100 * paper.min():.1f} % to {100 * paper.max():.1f} % "
                    f"(median {100 * paper.median():.1f} %).")
    paired = _paired_legs(legs)
    if paired is not None:
        worst = paired.loc[paired["relative"].abs().idxmax()]
        text.append(f"Leg by leg, {int((paired['relative'].abs() < INERT_REL).sum()):,} of {len(paired):,} paired "
                    f"legs differ by less than {100 * INERT_REL:g} %; the largest, {worst['setting']} seed "
                    f"{int(worst['seed'])} {worst['leg']}, by {100 * worst['relative']:+.1f} % (flight time "
                    f"{worst['sim_time_s']:.2f} s against {worst['sim_time_s_without']:.2f} s).")
    if mostly_inert:
        text.append("Why: 1/trace(P_rel^-1) is at most the smallest variance of P_rel, which the bearings keep near "
                    "(sigma r)^2, so W_info0/eta_A is ~1e-7 of the navigation term whatever the first-sight prior; "
                    "a term that small moves a flight only where it tips a choice of route, so Figs. 7 and 8 show "
                    "the same flights but for such legs (docs/readings.md#first-sight-prior-and-bearing-noise).")
    return "## Terms of the objective that change (almost) nothing\n\n" + "  ".join(text) + "\n"


def _paired_legs(legs: pd.DataFrame | None) -> pd.DataFrame | None:
    """nav-info's legs beside nav-mahalanobis's (same setting, seed and leg) with the relative cost
    difference ``relative``; ``None`` without both scenarios."""
    if legs is None or not {"nav-info", "nav-mahalanobis"} <= set(legs["scenario"]):
        return None
    paired = paired_legs(legs[legs["scenario"] == "nav-info"], legs[legs["scenario"] == "nav-mahalanobis"])
    if paired.empty:
        return None
    return paired.assign(relative=paired["cost"] / paired["cost_without"] - 1.0)


def write_index(
    out: str | Path,
    *,
    tables: Sequence[str | Path],
    summaries: Sequence[str | Path],
    figures: Sequence[str | Path],
    params: Sequence[str | Path],
    claims: str | Path,
    cells: str | Path,
    reruns: str | Path,
    config: Mapping[str, Any],
    benchmarks: Iterable[str | Path],
    readings: str | Path | None = None,
    reading_cells: str | Path | None = None,
    legs: Sequence[str | Path] = (),
    reading_legs: Sequence[str | Path] = (),
    reading_seeds: Sequence[int] = (),
    claim_ids: Sequence[str] | None = None,
) -> None:
    """Write the report's ``index.md`` and :data:`TIMING_PAGE` beside it (atomically); ``readings`` is the readings' verdicts CSV,
    ``reading_cells`` their cells (for the agreement scores), ``legs`` and ``reading_legs`` the
    main grid's and the readings' legs (the closed loop on ``reading_seeds``); ``claims`` must hold the claims
    ``claim_ids`` (those of ``arhc.report.claims``), each once.  Every file is checked when read."""
    out = Path(out)
    generated = dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    # the claims without their timing tests (claims-timing.csv); every cell, CPU seconds too, for the counts
    claims_frame, cells_frame = read_claims(claims, CLAIM_IDS if claim_ids is None else claim_ids), read_csv(cells, timing=True)
    readings_frame = read_csv(readings) if readings is not None else None
    legs_by_reading = closed_loop.read_legs(legs, reading_legs)
    parts = [
        f"# Reproduction report: {markdown_text(config['run_label'])}\n",
        answer_markdown(claims_frame, cells_frame, readings_frame),
        closed_loop.answer_markdown(closed_loop.closed_loop_rows(legs_by_reading, reading_seeds)),
        "Frew, Langelaan & Joo, *Adaptive Planning Horizon Based on Information Velocity for "
        f"Vision-Based Navigation*, Sec. V.  Generated by the Snakemake pipeline ([when, and its times]({TIMING_PAGE})) "
        "(`snakemake`); every number below is computed from "
        "the simulation results in `results/`.\n",
        claims_section(claims_frame),
        inert_terms_section(tables, legs_by_reading.get(closed_loop.DEFAULT)),
        *([readings_section(readings_frame, claims_frame, config,
                            read_csv(reading_cells) if reading_cells is not None else None)] if readings_frame is not None else []),
        tolerance_section(cells_frame, read_csv(reruns)),
        tables_section(tables),
        figures_section(figures, out.parent),
        summaries_section(summaries),
        assumptions_section(config, params),
        environment_section(config),
    ]
    write_text(out, wrap_prose("\n".join(parts)))
    write_text(out.with_name(TIMING_PAGE), wrap_prose(timing_section(benchmarks, generated, config["run_label"])))
