"""Readings of what the paper leaves unstated: alternatives run beside the default, verdicts compared.

A *quantity* the paper does not state (the first-sight range prior, the optimiser's gradients,
the intercept's target prior, the standoff aircraft...) has the value the main grid uses (its
default reading) and alternatives, each a parameter override of the scenarios it affects
(``readings`` in config/config.yaml).  An alternative runs on fewer seeds than the main grid,
paired seed by seed with it, so its effect is judged on the same forests and noise:

* every claim (:mod:`arhc.report.claims`) is evaluated twice on those seeds, on the main grid's data
  (the default reading) and with the alternative's data in place of its scenarios' data;
* every deviating cell of Tables 2, 4 and 6 (``deviates`` in config/tolerances.yaml) is judged
  by the principle it fails, under the default and under the alternative.

A claim is **robust** when no alternative changes its verdict; otherwise it **depends on** the
quantities whose alternatives do.  Nothing here is tuned: the alternatives are fixed in the
configuration with the reason for their range, and every number comes from runs.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import replace
from typing import Any

import pandas as pd

from arhc.report import agreement, claims
from arhc.report.aggregate import table_cells, with_reached
from arhc.report.statistics import COMPUTE_MEASURES, Bootstrap, format_interval, format_number
from arhc.report.manifest import TABLES
from arhc.report.markup import markdown_text
from arhc.report.readings_config import (  # noqa: F401  (also part of this module's interface)
    DEFAULT,
    JUDGED_TABLES,
    PER_SCENARIO,
    Reading,
    reading_params,
    readings_of,
    seed_span,
)
from arhc.report.tolerance import Tolerance, cell_name

#: The paper's means are over 100 runs (Sec. V.A, V.B): the Monte Carlo error of its mean.
PAPER_RUNS = 100


# -- evidence under a reading ------------------------------------------------------------------
def on_seeds(evidence: claims.Evidence, seeds: Iterable[int]) -> claims.Evidence:
    """The same evidence restricted to ``seeds`` (legs and traced runs)."""
    keep = set(seeds)
    return replace(
        evidence,
        legs=evidence.legs[evidence.legs["seed"].isin(keep)].reset_index(drop=True),
        traces=[run for run in evidence.traces if run.seed in keep],
    )


def substituted(default: claims.Evidence, reading: Reading, legs: pd.DataFrame, traces: list[claims.TracedRun]) -> claims.Evidence:
    """``default`` (already on the reading's seeds) with the reading's data for its scenarios."""
    kept = default.legs[~default.legs["scenario"].isin(reading.scenarios)]
    return replace(
        default,
        legs=pd.concat([kept, legs[legs["seed"].isin(reading.seeds)]], ignore_index=True),
        traces=[run for run in default.traces if run.scenario not in reading.scenarios] + traces,
    )





def compare_claims(
    default: claims.Evidence, reading: claims.Evidence, boot: Bootstrap, thresholds: Mapping[str, float],
    default_claims: pd.DataFrame | None = None,
) -> pd.DataFrame:
    """Claim verdicts on the same seeds under the default and under the reading (one row per claim).

    ``default_claims`` is ``claims.evaluate`` of ``default`` if already computed (it depends only
    on the seeds, so every reading on the same seeds shares it; the bootstrap is seeded per call).
    """
    rows = {}
    for label, evidence in ((DEFAULT, default), ("reading", reading)):
        given = default_claims if label == DEFAULT else None
        frame = given if given is not None else claims.evaluate(evidence, boot, **thresholds)
        rows[label] = frame[frame["level"] == "claim"].set_index("claim")
    out = rows[DEFAULT][["statement", "kind", "verdict", "evidence"]].rename(columns={"verdict": "default", "evidence": "default_evidence"})
    out["reading"] = rows["reading"]["verdict"]
    out["reading_evidence"] = rows["reading"]["evidence"]
    return out.reset_index()


def judge_cells(cells: pd.DataFrame, tolerances: Mapping[str, Tolerance]) -> pd.DataFrame:
    """Each deviating cell judged by the principle it fails (the paper's mean is over 100 runs),
    Table 2's compute ratios to Short (``section`` "compute", unjudged: Long on every measure,
    each adaptive setting in stage-evaluations) and the cells of the agreement score
    (``section`` "scored", ``arhc.report.agreement``)."""
    rows = []
    scored = set(map(tuple, agreement.scored_cells(cells)[["table", "row", "column"]].to_numpy().tolist()))
    for cell in cells.to_dict("records"):
        name = cell_name(cell["table"], cell["row"], cell["column"])
        tol = tolerances.get(name)
        shown = {"cell": name, "value": cell["value"], "ci_low": cell["ci_low"], "ci_high": cell["ci_high"],
                 "n": cell["n"], "paper": cell["paper"], "reached": cell.get("reached", math.nan)}
        if name in COMPUTE_CELLS:
            rows.append({**shown, "section": "compute", "principle": "", "within": None})
        if (cell["table"], cell["row"], cell["column"]) in scored:
            rows.append({**shown, "section": "scored", "principle": "", "within": None})
        if tol is not None and tol.principle is not None:
            within = tol.principle.within({**cell, "n_paper": PAPER_RUNS})
            rows.append({**shown, "section": "deviating", "principle": _principle(tol.principle), "within": within})
    return pd.DataFrame(rows, columns=CELL_JUDGEMENT)


CELL_JUDGEMENT = ["cell", "section", "value", "ci_low", "ci_high", "n", "paper", "principle", "within", "reached"]
#: Table 2's compute ratios to Short: Long in CPU seconds and in each work count, every adaptive
#: setting in stage-evaluations, the measure of the paper's compute (docs/readings.md#compute-counted).
RATIO_SETTINGS = ("Long", *claims.ADAPTIVE)
COMPUTE_CELLS = (
    *(f"table2.Long.{prefix}_{leg}_ratio" for prefix in (m.column for m in COMPUTE_MEASURES) for leg in claims.NAV_LEGS),
    *(f"table2.{row}.stage_evals_{leg}_ratio" for row in claims.ADAPTIVE for leg in claims.NAV_LEGS),
)


def _principle(tol: Tolerance) -> str:
    return {"mc_error": f"mc_error {tol.tol:g}", "factor": f"factor {tol.tol:g}", "single_run": "single_run"}.get(tol.kind, tol.kind)


def evaluate_reading(
    reading: Reading,
    evidence: claims.Evidence,
    params: Mapping[str, Mapping[str, Any]],
    reading_legs: Mapping[str, pd.DataFrame],
    reading_params: Mapping[str, Mapping[str, Any]],
    reading_traces: list[claims.TracedRun],
    tolerances: Mapping[str, Tolerance],
    boot: Bootstrap,
    thresholds: Mapping[str, float],
    default_claims: pd.DataFrame | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Claims and deviating cells of one reading, paired with the default on the reading's seeds.

    ``default_claims``: the default's claims on the reading's seeds, if computed already
    (``compare_claims``).

    ``evidence`` and ``params`` are the main grid's (every scenario); ``reading_*`` the
    reading's for its scenarios.  Returns ``(verdicts, cells)``: one row per claim (``default``
    and ``reading`` verdicts), and one row per (deviating cell, ``default`` | reading name).
    """
    default = on_seeds(evidence, reading.seeds)
    under = substituted(default, reading, pd.concat(reading_legs.values(), ignore_index=True), reading_traces)
    verdicts = compare_claims(default, under, boot, thresholds, default_claims)
    verdicts.insert(1, "reading_name", reading.name)
    frames = []
    for table in JUDGED_TABLES:
        needs = TABLES[table].scenarios
        if not set(needs) & set(reading.scenarios) or not set(needs) <= set(params):
            continue
        for label, evidence_of in ((DEFAULT, default), (reading.name, under)):
            legs = {s: evidence_of.legs[evidence_of.legs["scenario"] == s] for s in needs}
            effective = {s: reading_params.get(s, params[s]) if label != DEFAULT else params[s] for s in needs}
            judged = judge_cells(table_cells(table, legs, effective, evidence.paper, boot), tolerances)
            frames.append(judged.assign(reading=label, paired_with=reading.name))
    cells = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=[*CELL_JUDGEMENT, "reading", "paired_with"])
    return verdicts, cells


# -- robustness ------------------------------------------------------------------------------
def robustness(verdicts: pd.DataFrame, readings: Mapping[str, Reading]) -> pd.DataFrame:
    """Per claim: ``robust`` or ``depends on <quantities>`` from the paired verdicts of every reading.

    ``verdicts`` has one row per (claim, reading) with ``default`` and ``reading`` verdicts on
    the reading's seeds.  A reading changes a claim when its verdict differs from the default's
    on the same seeds.  Identities are robust by construction.
    """
    rows = []
    for claim, group in verdicts.groupby("claim", sort=False):
        changed = group[group["default"] != group["reading"]]
        quantities = sorted({readings[name].quantity for name in changed["reading_name"]})
        under = sorted(set(group["reading"]) | set(group["default"]))
        rows.append({"claim": claim, "robust": "robust" if not quantities else "depends on " + ", ".join(quantities),
                     "verdicts": ", ".join(under)})
    return pd.DataFrame(rows, columns=["claim", "robust", "verdicts"])


def judged_once_more(full: pd.DataFrame, verdicts: pd.DataFrame) -> pd.DataFrame:
    """Each result claim: holds under every reading, under some, or under none.

    ``full`` is the main grid's claims (100 seeds); ``verdicts`` the paired (claim, reading)
    rows.  The readings are the default, judged on the full grid, and every alternative that
    changes the verdict on its seeds; an alternative that leaves it as it is on the same seeds
    (e.g. one of another scenario, whose data are the default's) keeps the full grid's verdict,
    so fewer seeds alone never make a claim "hold under some".
    """
    results = full[(full["level"] == "claim") & (full["kind"] == claims.RESULT)].set_index("claim")["verdict"]
    rows = []
    for claim, verdict in results.items():
        mine = verdicts[verdicts["claim"] == claim]
        under = [verdict, *mine.loc[mine["default"] != mine["reading"], "reading"]]
        holds = sum(v == claims.HOLDS for v in under)
        category = "every" if holds == len(under) else "some" if holds else "none"
        rows.append({"claim": claim, "holds_under": category, "holds": holds, "verdicts": len(under)})
    return pd.DataFrame(rows, columns=["claim", "holds_under", "holds", "verdicts"])


# -- report ----------------------------------------------------------------------------------
def quantities_markdown(section: Mapping[str, Any], readings: Mapping[str, Reading]) -> list[str]:
    """One part per unstated quantity: its default, why the alternatives, its scenarios and seeds, and
    each alternative's overrides (config text, escaped: arhc/report/markup.py)."""
    out = []
    for quantity, spec in section["quantities"].items():
        mine = [r for r in readings.values() if r.quantity == quantity]
        out += [f"## {markdown_text(quantity)}", "", f"- default: {markdown_text(spec['default'])}",
                f"- why these alternatives: {markdown_text(' '.join(spec['why'].split()))}",
                f"- scenarios: {', '.join(spec['scenarios'])}; seeds {mine[0].seeds[0]}-{mine[0].seeds[-1]} ({len(mine[0].seeds)})", ""]
        for r in mine:
            by_scenario = r.params.get(PER_SCENARIO, {"": r.params})
            out += [f"  - `{r.name}`{f' in {scenario}' if scenario else ''}: " + (", ".join(f"{markdown_text(k)} = {markdown_text(v)}" for k, v in params.items()) or "the default")
                    for scenario, params in by_scenario.items()]
        out.append("")
    return out


def markdown(
    section: Mapping[str, Any],
    readings: Mapping[str, Reading],
    verdicts: pd.DataFrame,
    cells: pd.DataFrame,
    full_claims: pd.DataFrame,
    closed_loop: Sequence[str] = (),
) -> str:
    """The report's Readings section: the quantities, the closed loop under each reading
    (``closed_loop``: lines of ``arhc.report.closed_loop.closed_loop_markdown``), claims under
    each reading, deviating cells."""
    names = list(readings)
    cells = cells.assign(within=cells["within"].map(lambda v: v is True or str(v) == "True"))  # as read back from CSV
    out = ["# Readings: what the paper leaves unstated", "",
           "Each quantity below is not stated in the paper.  The main grid uses its default; every alternative "
           "ran on the seeds shown, paired seed by seed with the main grid, and each verdict is computed on those "
           "same seeds for both (paired bootstrap CIs, arhc/report/paper_readings.py).  A claim is *robust* when no "
           "alternative changes its verdict.", ""]
    out += quantities_markdown(section, readings)
    out += closed_loop

    robust = robustness(verdicts, readings).set_index("claim")
    out += ["## Claims under every reading", "",
            "Verdicts: **H** holds, **F** does not hold, **?** inconclusive, **-** not evaluated, **id** identity.  "
            "`full` is the main grid (100 seeds); each reading column shows *default → reading* on that reading's seeds "
            "(one symbol when both agree).", ""]
    header = ["claim", "full", *names, "robust?"]
    out += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    full = full_claims[full_claims["level"] == "claim"].set_index("claim")
    for claim in full.index:
        cells_of = []
        for name in names:
            row = verdicts[(verdicts["claim"] == claim) & (verdicts["reading_name"] == name)]
            if row.empty:
                cells_of.append("")
                continue
            d, r = _short(row["default"].iloc[0]), _short(row["reading"].iloc[0])
            cells_of.append(d if d == r else f"{d}→**{r}**")
        out.append(f"| {claim} | {_short(full.loc[claim, 'verdict'])} | " + " | ".join(cells_of) + f" | {robust.loc[claim, 'robust']} |")
    out.append("")

    out += ["## The paper's claims judged once more", "", judged_once_more_markdown(full_claims, verdicts, readings), ""]

    out += agreement_markdown(cells, names)
    out += stage_ratio_markdown(cells, names)
    out += compute_markdown(cells, names)
    out += deviating_markdown(cells, names)
    return "\n".join(out)


def timing_markdown(cells: pd.DataFrame, names: Iterable[str]) -> str:
    """``readings-timing.md``: the CPU-second cells of Table 2 (``arhc.report.aggregate.is_timing_cell``)
    under every reading, Long / Short and deviating; timing only, they move with the machine."""
    names = list(names)
    cells = cells.assign(within=cells["within"].map(lambda v: v is True or str(v) == "True"))  # as read back from CSV
    out = ["# Readings: the CPU-second cells (timing)", "",
           "Table 2's cells in planner CPU seconds under every reading (report/readings.md has every other cell).  "
           "They move with the machine and its load, so a second run of the same seeds changes this file only; "
           "the work counts beside them in report/readings.md do not move.", ""]
    out += compute_markdown(cells, names)
    out += deviating_markdown(cells, names)
    return "\n".join(out)


def compute_markdown(cells: pd.DataFrame, names: Sequence[str]) -> list[str]:
    """Table 2's compute ratios, Long / Short, by measure, under every reading (``section`` compute)."""
    out: list[str] = []
    compute = cells[(cells["section"] == "compute") & cells["cell"].str.startswith("table2.Long.")]
    if not compute.empty:
        out += ["## Compute, Long / Short, by measure", "",
                "Table 2's ratio of mean compute per leg, Long over Short, with its 95 % paired bootstrap CI: in planner "
                "CPU seconds (`comp`: timing, in report/readings-timing.md only), cost-function evaluations (`evals`) and stage-evaluations (`stage_evals`, "
                "evaluations x stages: the work of the paper's interpreted cost loop, the measure that corresponds to "
                "its Matlab seconds, docs/readings.md#compute-counted).  `full` is the main grid (analytic gradients); "
                "a reading's entry is *reading (default on the same seeds)*.", ""]
        present = [n for n in names if n in set(compute["paired_with"])]
        header = ["measure, leg", "paper", "full", *present]
        out += ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        for cell, group in compute.groupby("cell", sort=False):
            full_row = group[group["reading"] == "full"]
            row = [cell.split(".")[-1].removesuffix("_ratio"), format_number(group["paper"].iloc[0]),
                   _with_ci(full_row.iloc[0]) if len(full_row) else ""]
            for name in present:
                mine, paired = _paired(group, name)
                row.append(f"{_with_ci(mine)} ({_with_ci(paired)})" if mine is not None and paired is not None else "")
            out.append("| " + " | ".join(row) + " |")
        out.append("")
    return out


def deviating_markdown(cells: pd.DataFrame, names: Sequence[str]) -> list[str]:
    """Each deviating cell of Tables 2, 4 and 6 under every reading, judged by its principle."""
    out: list[str] = []
    cells = cells[cells["section"] == "deviating"]
    out += ["## Deviating cells of Tables 2, 4 and 6 under each reading", "",
            "Each cell our full run does not reproduce, judged by the principle it fails (config/tolerances.yaml), "
            "with the paper's mean counted as one of 100 runs.  `full` is the main grid; a reading's entry is "
            "*reading value (default value on the same seeds)*; ✓ within the principle, ✗ not.  Only the readings "
            "of a table's scenarios are shown.  A value over legs that did not all reach their goal carries the "
            "fraction reached beside it and is never within (a timed-out leg's cost is not a mission's cost).  "
            "*Brought within by* lists the readings under which the cell is within "
            "its principle while the default on the same seeds is not (with fewer seeds the Monte Carlo band is wider, "
            "so a cell can pass on them without any reading).", ""]
    if cells.empty:
        out.append("No deviating cell in a table these readings affect.\n")
        return out
    shown_readings = [n for n in names if n in set(cells["paired_with"])]
    for table, table_cells_ in cells.groupby(cells["cell"].str.split(".").str[0], sort=False):
        present = [n for n in shown_readings if n in set(table_cells_["paired_with"])]
        header = ["cell", "paper", "principle", "full", *present, "brought within by"]
        out += [f"### {TABLES[table].heading if table in TABLES else table}", "",
                "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        for cell, group in table_cells_.groupby("cell", sort=False):
            full = group[group["reading"] == "full"]
            row = [cell.split(".", 1)[1], format_number(group["paper"].iloc[0]), group["principle"].iloc[0],
                   _judged(full.iloc[0]) if len(full) else ""]
            within = []
            for name in present:
                mine, paired = _paired(group, name)
                if mine is None:
                    row.append("")
                    continue
                row.append(f"{_judged(mine)} ({_judged(paired) if paired is not None else ''})")
                # brought within by the reading: not by its fewer seeds (the paired default fails)
                if mine["within"] and paired is not None and not paired["within"]:
                    within.append(name)
            out.append("| " + " | ".join(row + [", ".join(within) or "none"]) + " |")
        out.append("")
    return out


def agreement_scores(cells: pd.DataFrame, names: Iterable[str]) -> pd.DataFrame:
    """The agreement score with the paper (``arhc.report.agreement``) of the full grid and of every reading
    whose cells cover Tables 2, 4 and 6, beside the default's on the same seeds.

    One row per (``reading``, ``label``): ``label`` is the reading's name, or ``default`` for the
    default on that reading's seeds (``full``: the main grid); columns the three tables' terms,
    the score, the number of scored cells and the fewest seeds behind one.
    """
    scored = agreement.from_names(cells[cells["section"] == "scored"])
    rows = []
    groups = [("full", "full", scored[scored["reading"] == "full"])]
    for name in names:
        mine = scored[scored["paired_with"] == name]
        groups += [(name, label, mine[mine["reading"] == label]) for label in (name, DEFAULT)]
    for reading, label, group in groups:
        if set(group["table"]) != set(agreement.SCORED):
            continue
        terms = agreement.score_terms(group)
        rows.append({"reading": reading, "label": label, **{f"{t}_term": v for t, v in terms.items()},
                     "score": agreement.score(group), "cells": len(group), "n": int(group["n"].min())})
    return pd.DataFrame(rows, columns=["reading", "label", *(f"{t}_term" for t in agreement.SCORED), "score", "cells", "n"])


def agreement_markdown(cells: pd.DataFrame, names: Iterable[str]) -> list[str]:
    """The report's agreement section: the score of the full grid and of each reading that has one."""
    scores = agreement_scores(cells, names)
    if scores.empty:
        return []
    out = ["## Agreement with the paper", "",
           "One score, defined before any search (docs/readings.md#the-closest-reading): the root mean square of "
           "ln(ours / paper) over the compared cells of Tables 2 (costs and stage-evaluation ratios to Short), 4 (costs) "
           "and 6 (CAP, final covariance trace), each table weighted equally; lower is closer, 0.1 is about 10 % off.  "
           "Shown for the main grid and for every reading that runs all the scenarios of those tables; a reading's "
           "row is followed by the default on the same seeds.  Cells over legs that did not reach their goal count "
           "as they are.", "",
           "| reading | seeds | Table 2 | Table 4 | Table 6 | score | cells |", "|---|---|---|---|---|---|---|"]
    for row in scores.to_dict("records"):
        label = row["reading"] if row["label"] != DEFAULT else f"default (seeds of {row['reading']})"
        terms = " | ".join(f"{math.sqrt(row[f'{t}_term']):.3f}" for t in agreement.SCORED)
        out.append(f"| {label} | {row['n']} | {terms} | **{row['score']:.3f}** | {row['cells']} |")
    out += ["", "Table columns: each table's own root mean square log ratio.", ""]
    return out


def stage_ratio_markdown(cells: pd.DataFrame, names: Iterable[str]) -> list[str]:
    """Stage-evaluation ratios to Short of Long and each adaptive setting, both legs, under each reading."""
    compute = cells[(cells["section"] == "compute") & cells["cell"].str.contains("stage_evals_")]
    if compute.empty:
        return []
    out = ["## Stage-evaluations over Short, by reading", "",
           "Table 2's ratio of mean stage-evaluations per leg (evaluations x stages, the measure of the paper's compute, "
           "docs/readings.md#compute-counted) of Long and of each adaptive setting to Short, with 95 % paired bootstrap "
           "CIs.  \"The short planning horizon uses the least amount of total processing, the long horizon uses the most, "
           "and the adaptive approach falls between the two\" (Sec. V.A.1) asks for every adaptive ratio between 1 and "
           "Long's.  A reading's row is followed by the default on the same seeds.", ""]
    for leg in claims.NAV_LEGS:
        header = ["reading", *RATIO_SETTINGS]
        out += [f"**{'Outbound' if leg == 'there' else 'Return'} leg** (`stage_evals_{leg}_ratio`)", "",
                "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        mine = compute[compute["cell"].str.endswith(f"stage_evals_{leg}_ratio")]
        paper = {c.split(".")[1]: v for c, v in zip(mine["cell"], mine["paper"])}
        out.append("| paper | " + " | ".join(format_number(paper[s]) if s in paper else "" for s in RATIO_SETTINGS) + " |")
        rows = [("full", mine[mine["reading"] == "full"])]
        for name in names:
            paired = mine[mine["paired_with"] == name]
            if not paired.empty:
                rows += [(name, paired[paired["reading"] == name]),
                         (f"default (seeds of {name})", paired[paired["reading"] == DEFAULT])]
        for label, group in rows:
            by_setting = {c.split(".")[1]: r for c, r in zip(group["cell"], group.to_dict("records"))}
            out.append(f"| {label} | " + " | ".join(_with_ci(by_setting[s]) if s in by_setting else "" for s in RATIO_SETTINGS) + " |")
        out.append("")
    return out


def judged_once_more_markdown(full_claims: pd.DataFrame, verdicts: pd.DataFrame, readings: Mapping[str, Reading]) -> str:
    """How many result claims hold under every reading, some or none, and how many are robust."""
    once_more = judged_once_more(full_claims, verdicts).set_index("claim")
    robust = robustness(verdicts, readings).set_index("claim")["robust"]
    results = once_more.index
    counts = once_more["holds_under"].value_counts()
    n_robust = int((robust.reindex(results) == "robust").sum())
    out = [f"Of {len(results)} result claims, {counts.get('every', 0)} hold under every reading (the full grid, and each "
           f"alternative that changes the verdict on its paired seeds), {counts.get('some', 0)} under some and "
           f"{counts.get('none', 0)} under none; "
           f"{n_robust} keep their verdict under every alternative (robust), {len(results) - n_robust} do not.", ""]
    for category, title in (("every", "Hold under every reading"), ("some", "Hold under some readings"), ("none", "Hold under no reading")):
        members = [c for c in results if once_more.loc[c, "holds_under"] == category]
        if members:
            out.append(f"- **{title}**: " + ", ".join(f"`{c}`" for c in members))
    return "\n".join(out)


def _paired(group: pd.DataFrame, name: str) -> tuple[dict[str, Any] | None, dict[str, Any] | None]:
    """One cell's row under reading ``name`` and the default's row on the same seeds (``None`` if absent)."""
    rows = group[group["paired_with"] == name].set_index("reading")
    return tuple(rows.loc[label].to_dict() if label in rows.index else None for label in (name, DEFAULT))


def _with_ci(cell: Mapping[str, Any]) -> str:
    return f"{with_reached(cell)} {format_interval(cell['ci_low'], cell['ci_high'])}"


def _judged(cell: Mapping[str, Any]) -> str:
    return f"{with_reached(cell)} {'✓' if cell['within'] else '✗'}"


def _short(verdict: str) -> str:
    return {claims.HOLDS: "H", claims.FAILS: "F", claims.INCONCLUSIVE: "?", claims.NOT_EVALUATED: "-", claims.IDENTITY: "id"}.get(verdict, verdict)
