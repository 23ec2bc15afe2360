"""The answer to "does the paper reproduce?", generated from the claims (top of every report).

A short paragraph (how many of the paper's sentences hold, how many table cells reproduce, what
decides a verdict), then one line per *headline* claim (``Claim.headline`` in the catalogue):
its verdict, the paper's words, the number that decides it (the deciding test's estimate and
interval), the cause in words where it does not hold (``Claim.cause``, beside the verdict, not
in a list further down) and the reading of the paper that changes it, where one does
(``report/data/readings/verdicts.csv``).  Nothing here is written down: every verdict, count
and number comes from the claims and the comparison; :func:`answer_markdown` renders it for
``report/index.md``, :func:`arhc.report.html_report.answer_block` for the front page of
Snakemake's HTML report.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pandas as pd

from arhc.report.statistics import format_number
from arhc.report.claims import FAILS, HOLDS, IDENTITY, INCONCLUSIVE, NOT_EVALUATED, RESULT
from arhc.report.tolerance import cell_counts
from arhc.report.markup import markdown_text

TITLE = "Does the paper reproduce?"
MARK = {HOLDS: "✅", FAILS: "❌", INCONCLUSIVE: "❔", NOT_EVALUATED: "–", IDENTITY: "🟰"}
DECIDES = "decides"  # the role of a test that decides its claim (arhc.report.claims)


def _flag(value: Any) -> bool:
    """A boolean column as written, or read back from a CSV (text)."""
    return value is True or str(value) == "True"


def _tests_of(claims: pd.DataFrame, claim: str) -> pd.DataFrame:
    tests = claims[(claims["level"] == "test") & (claims["claim"] == claim)]
    if "role" in tests.columns:
        deciding = tests[tests["role"].fillna(DECIDES) == DECIDES]
        return deciding if len(deciding) else tests
    return tests


def deciding_test(tests: pd.DataFrame, verdict: str) -> dict[str, Any] | None:
    """The test that shows the claim's verdict best: one with that verdict, preferring an open test
    whose interval alone already says "does not hold", else the one furthest from its boundary."""
    same = tests[tests["verdict"] == verdict]
    if same.empty:
        return None
    if verdict == INCONCLUSIVE:
        leaning = same[same["note"].fillna("").astype(str).str.endswith(FAILS)]
        same = leaning if len(leaning) else same
    return same.iloc[0].to_dict()


def number_of(tests: pd.DataFrame, verdict: str) -> str:
    """The deciding test in words: its name, estimate [interval], the hypothesis, the tally."""
    test = deciding_test(tests, verdict)
    if test is None:
        return "no test" if tests.empty else f"{len(tests)} tests"
    interval = "" if test["ci_low"] == test["ci_high"] else f" [{format_number(test['ci_low'])}, {format_number(test['ci_high'])}]"
    same = int((tests["verdict"] == verdict).sum())
    tally = f"{same} of {len(tests)} deciding tests {verdict}" if len(tests) > 1 else f"n = {int(test['n'])}"
    return f"{test['test']} = {format_number(test['estimate'])}{interval}, want {test['hypothesis']} ({tally})"


def readings_that_change(readings: pd.DataFrame | None, claim: str) -> str:
    """The readings of the paper under which the claim's verdict differs from the default's on the
    same seeds, as "<reading>: <verdict> (default <verdict>)"; "none" when no reading changes it."""
    if readings is None or not (readings["claim"] == claim).any():
        return ""  # not judged under the readings
    mine = readings[(readings["claim"] == claim) & (readings["default"] != readings["reading"])]
    if mine.empty:
        return "no reading changes it"
    return "; ".join(f"{r.reading_name}: {r.reading} (default {r.default} on its seeds)" for r in mine.itertuples())


def headline_rows(claims: pd.DataFrame, readings: pd.DataFrame | None = None) -> list[dict[str, str]]:
    """One row per headline claim, in catalogue order: verdict, quote, source, number, cause, reading."""
    summary = claims[claims["level"] == "claim"]
    if "headline" in summary.columns:
        summary = summary[summary["headline"].map(_flag)]
    else:
        summary = summary.iloc[0:0]
    rows = []
    for row in summary.to_dict("records"):
        cause = str(row.get("cause") or "") if not pd.isna(row.get("cause")) else ""
        rows.append({
            "claim": row["claim"],
            "verdict": row["verdict"],
            "quote": row["quote"],
            "source": row["source"],
            "number": number_of(_tests_of(claims, row["claim"]), row["verdict"]),
            "cause": cause if row["verdict"] != HOLDS else "",
            "reading": readings_that_change(readings, row["claim"]),
        })
    return rows


def answer_paragraph(claims: pd.DataFrame, cells: pd.DataFrame) -> str:
    """The short answer: the tally of the paper's sentences, the table cells, what decides."""
    summary = claims[claims["level"] == "claim"]
    results = summary[summary["kind"] == RESULT]
    counts = results["verdict"].value_counts()
    held, failed, open_ = (int(counts.get(v, 0)) for v in (HOLDS, FAILS, INCONCLUSIVE))
    lead = "Yes." if held == len(results) else "No." if held == 0 else "In part."
    c = cell_counts(cells)
    return (
        f"**{lead}** Of the paper's {len(results)} sentences tested on the regenerated data, {held} hold, {failed} do not "
        f"and {open_} are inconclusive ({len(summary) - len(results)} more are identities of the model, true for any "
        f"data, and not counted).  Of {c['cells']} table cells with a paper value, {c['compared']} are compared with it "
        f"and {c['within']} of those lie within their tolerance; "
        f"{c['deviating']} do not reproduce it (each with its reason, in the comparison below) and {c['not_compared']} "
        f"cannot be compared.  Verdicts rest on simulated quantities and work counts (stage-evaluations for compute); "
        f"the {c['timing']} cells of CPU seconds (the paper's are Matlab seconds) are shown as timing and never judged.  "
        "The headline claims:"
    )


def line(row: dict[str, str], code: Callable[[str], str], emphasis: Callable[[str], str]) -> str:
    """One headline row as one line of prose; ``code`` and ``emphasis`` give the markup."""
    parts = [f"{MARK.get(row['verdict'], '')} {emphasis(row['verdict'])}: “{row['quote']}” ({row['source']}, {code(row['claim'])})",
             f"Decided by {row['number']}."]
    if row["cause"]:
        parts.append(f"Why: {row['cause']}.")
    if row["reading"]:
        parts.append(f"Readings: {row['reading']}.")
    return " ".join(parts)


def answer_markdown(claims: pd.DataFrame, cells: pd.DataFrame, readings: pd.DataFrame | None = None) -> str:
    """The answer for ``report/index.md``: heading, paragraph, then a table with one row (one line)
    per headline claim, so that the answer fits the top of the file."""

    def cell(value: str) -> str:
        return value.replace("|", "\\|").replace("\n", " ")

    lines = [f"## {TITLE}", "", answer_paragraph(claims, cells), "",
             "| verdict | the paper says | decided by | why | readings that change it |", "|---|---|---|---|---|"]
    for row in headline_rows(claims, readings):
        text = {k: markdown_text(v) if isinstance(v, str) else v for k, v in row.items()}  # results text: no markup
        lines.append("| " + " | ".join(cell(v) for v in (
            f"{MARK.get(row['verdict'], '')} **{text['verdict']}**",
            f"“{text['quote']}” ({text['source']}; `{row['claim']}`)",
            text["number"], text["cause"] or "–", text["reading"] or "–")) + " |")
    return "\n".join(lines) + "\n"
