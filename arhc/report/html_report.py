"""The workflow description of Snakemake's HTML report (``report/workflow.rst``).

``snakemake --report report/report.html`` shows this reStructuredText on its front page, beside the
figures and tables (each with its caption) that the rules mark for the report.  It is generated
from the results, never written by hand: the claims' verdicts, every table cell beside the paper's
value, the cells that do not reproduce the paper (with their reasons) and the re-run check.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from arhc.report import answer
from arhc.report.statistics import format_interval, format_number
from arhc.report.claims import FAILS, HOLDS, IDENTITY, INCONCLUSIVE, NOT_EVALUATED, RESULT
from arhc.report.manifest import TABLES
from arhc.atomic import write_text
from arhc.report.tolerance import counts_sentence, reason_numbers

VERDICT_TEXT = {HOLDS: "holds", FAILS: "does not hold", INCONCLUSIVE: "inconclusive", NOT_EVALUATED: "not evaluated", IDENTITY: "identity"}
_RST_SPECIAL = re.compile(r"([\\*`_|])")


def text(value: Any) -> str:
    """``value`` as inline reStructuredText: special characters escaped, numbers formatted, NaN empty."""
    if isinstance(value, float):
        return "" if pd.isna(value) else format_number(value)
    if value is None or (not isinstance(value, str) and pd.isna(value)):
        return ""
    return _RST_SPECIAL.sub(r"\\\1", str(value).replace("\n", " "))


def heading(title: str, underline: str) -> str:
    return f"{title}\n{underline * len(title)}\n"


def list_table(header: Sequence[str], rows: Sequence[Sequence[str]], widths: Sequence[int] | None = None) -> str:
    """A ``list-table`` directive; a cell may hold several paragraphs (separated by blank lines)."""
    out = [".. list-table::", "   :header-rows: 1"]
    if widths:
        out.append("   :widths: " + " ".join(map(str, widths)))
    out.append("")
    for row in [list(header), *rows]:
        for i, cell in enumerate(row):
            lines = str(cell).split("\n") or [""]
            out.append(("   * - " if i == 0 else "     - ") + lines[0])
            out += [f"       {line}" if line else "" for line in lines[1:]]
    return "\n".join(out) + "\n"


def claims_section(claims: pd.DataFrame) -> str:
    """Tallies and one row per claim: id, kind, verdict, the paper's sentence and the evidence."""
    summary = claims[claims["level"] == "claim"]
    results = summary[summary["kind"] == RESULT]
    counts = results["verdict"].value_counts()
    tally = ", ".join(f"{VERDICT_TEXT[v]}: {int(counts.get(v, 0))}" for v in (HOLDS, FAILS, INCONCLUSIVE, NOT_EVALUATED))
    rows = [
        [
            f"``{row['claim']}``",
            text(row["kind"]),
            f"**{VERDICT_TEXT.get(row['verdict'], text(row['verdict']))}**",
            f"“{text(row['quote'])}” ({text(row['source'])})\n\n{text(row['evidence'])}",
        ]
        for row in summary.to_dict("records")
    ]
    return "\n".join(
        [
            heading("Claims of the paper", "-"),
            f"**{len(results)} results** ({tally}) and {len(summary) - len(results)} identities of the model "
            "(true for any data; their tests only check the code).  Each claim is tested on the regenerated data "
            "with a 95 % percentile-bootstrap interval over seeds: it *holds* when the whole interval satisfies "
            "the claim, *does not hold* when the whole interval violates it, and is *inconclusive* otherwise.  "
            "Every test: ``claims.csv`` in the Claims category; definitions: ``arhc/report/claims/catalogue.py``.\n",
            list_table(["claim", "kind", "verdict", "the paper says, and the evidence"], rows, widths=[22, 8, 12, 58]),
        ]
    )


def deviations_section(cells: pd.DataFrame, reruns: pd.DataFrame) -> str:
    """The counts (the same sentence as ``index.md`` and the check), the failing cells and the cells
    that do not reproduce the paper, grouped by their reason (numbered as in ``index.md``)."""
    failed = cells[cells["passed"].map(lambda p: str(p) == "False")]
    deviating = cells[cells["kind"] == "deviates"]
    numbers = reason_numbers(cells)
    out = [
        heading("Deviations from the paper", "-"),
        f"{text(counts_sentence(cells, reruns))}  Each cell is compared by the principle ``config/tolerances.yaml`` "
        "states for its column; ``snakemake check`` fails on a failing cell.  Every cell: ``cells.csv`` in the "
        "Comparison category.\n",
    ]
    if len(failed):
        out.append("Failing cells: " + ", ".join(f"``{cell}``" for cell in failed["cell"]) + ".\n")
    for reason, group in deviating.groupby(deviating["reason"].fillna("").astype(str), sort=False):
        rows = [[f"``{row['cell']}``", text(row["ours"]), format_interval(row["ci_low"], row["ci_high"]), text(row["paper"])]
                for row in group.to_dict("records")]
        out.append(f"**[R{numbers[reason]}]** {text(reason)}\n")
        out.append(list_table(["cell", "ours", "95 % CI", "paper"], rows, widths=[40, 18, 28, 14]))
    return "\n".join(out)


def tables_section(tables: Sequence[str | Path]) -> str:
    """Tables 1-6 (their CSVs): one row per cell, ours beside the paper's value."""
    out = [
        heading("Tables beside the paper", "-"),
        "Ours is the mean over seeds with its 95 % bootstrap CI and the median; the paper's value as printed.  "
        "Compute is compared as the ratio to Short (``comp_*_ratio``), never in seconds.\n",
    ]
    for path in map(Path, tables):
        frame = pd.read_csv(path)
        rows = [
            [text(r["row"]), text(r["column"]), text(r["value"]), format_interval(r.get("ci_low"), r.get("ci_high")),
             text(r.get("median")), text(r["paper"])]
            for r in frame.to_dict("records")
        ]
        out.append(heading(TABLES[path.stem].heading, "~"))
        out.append(list_table(["row", "column", "ours (mean)", "95 % CI of the mean", "median", "paper"], rows))
    return "\n".join(out)


def answer_block(claims: pd.DataFrame, cells: pd.DataFrame, readings: pd.DataFrame | None = None) -> str:
    """"Does the paper reproduce?" as reStructuredText, for the top of the front page: the same
    paragraph and headline claims as the top of ``index.md`` (:mod:`arhc.report.answer`), one
    bullet per claim."""
    paragraph = text(answer.answer_paragraph(claims, cells)).replace(r"\*\*", "**")  # its only markup is bold
    lines = [heading(answer.TITLE, "-"), paragraph, ""]
    for row in answer.headline_rows(claims, readings):
        lines.append("- " + answer.line({k: text(v) for k, v in row.items()}, lambda _, c=row["claim"]: f"``{c}``", lambda v: f"**{v}**"))
    return "\n".join(lines) + "\n"


def workflow_rst(
    *,
    claims: pd.DataFrame,
    cells: pd.DataFrame,
    reruns: pd.DataFrame,
    tables: Sequence[str | Path],
    config: Mapping[str, Any],
    readings: pd.DataFrame | None = None,
) -> str:
    """The whole description: title, how to read the report, claims, deviations, tables.

    The body is wrapped in Jinja ``raw`` tags: Snakemake renders the description as a Jinja template
    and the results' text must reach reStructuredText unchanged.
    """
    title = f"Reproduction report: {config['run_label']}"
    intro = (
        "Frew, Langelaan & Joo, *Adaptive Planning Horizon Based on Information Velocity for Vision-Based "
        "Navigation*, Sec. V, regenerated by this workflow.  This page is generated from the results "
        "(``arhc/report/html_report.py``); the figures and tables, each with its caption, are in the categories "
        "in the menu; ``report/index.md`` in the repository has the same content as Markdown, with the "
        "assumptions, effective parameters and job times.\n"
    )
    body = "\n".join([heading(title, "="), answer_block(claims, cells, readings), intro, claims_section(claims),
                      deviations_section(cells, reruns), tables_section(tables)])
    return "{% raw %}\n" + body + "\n{% endraw %}\n"


def write_workflow_rst(
    out: str | Path,
    *,
    claims: str | Path,
    cells: str | Path,
    reruns: str | Path,
    tables: Sequence[str | Path],
    config: Mapping[str, Any],
    readings: str | Path | None = None,
) -> None:
    """Write the workflow description (atomically) from the claims, comparison, table and readings CSVs."""
    write_text(
        out,
        workflow_rst(claims=pd.read_csv(claims), cells=pd.read_csv(cells), reruns=pd.read_csv(reruns), tables=tables, config=config,
                     readings=pd.read_csv(readings) if readings is not None else None),
    )
