"""The front page and the pages of Snakemake's HTML report (``report/workflow.rst``, ``report/html/``).

``snakemake --report report/report.html`` shows ``workflow.rst`` on its front page, beside the
figures and pages (each with its caption) that the rules mark for the report.  The front page is
short: the answer, the tally and links to the categories.  The claims' verdicts with their
evidence, the cells that do not reproduce the paper (with their reasons) and Tables 1-6 beside the
paper are HTML pages of their own, report items in the categories Claims, Deviations and Tables.
Everything is generated from the results, never written by hand.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from arhc.report import answer
from arhc.report.statistics import format_interval, format_number
from arhc.report.checked_files import read_claims, read_csv
from arhc.report.claims import CLAIM_IDS, FAILS, HOLDS, IDENTITY, INCONCLUSIVE, NOT_EVALUATED, RESULT
from arhc.report.manifest import TABLES
from arhc.atomic import write_text
from arhc.report.markup import rst_literal, rst_text
from arhc.report.tolerance import counts_sentence, failing_rows, reason_numbers, timing_rows

VERDICT_TEXT = {HOLDS: "holds", FAILS: "does not hold", INCONCLUSIVE: "inconclusive", NOT_EVALUATED: "not evaluated", IDENTITY: "identity"}


def text(value: Any) -> str:
    """``value`` as inline reStructuredText: special characters escaped, numbers formatted, NaN empty."""
    if isinstance(value, float):
        return "" if pd.isna(value) else format_number(value)
    if value is None or (not isinstance(value, str) and pd.isna(value)):
        return ""
    return rst_text(value)  # config and results text: no markup, no Jinja (arhc/report/markup.py)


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
    rows = [
        [
            rst_literal(row["claim"]),
            text(row["kind"]),
            f"**{VERDICT_TEXT.get(row['verdict'], text(row['verdict']))}**",
            f"“{text(row['quote'])}” ({text(row['source'])})\n\n{text(row['evidence'])}",
        ]
        for row in summary.to_dict("records")
    ]
    return "\n".join(
        [
            heading("Claims of the paper", "-"),
            f"**{len(results)} results** ({tally(claims)}) and {len(summary) - len(results)} identities of the model "
            "(true for any data; their tests only check the code).  Each claim is tested on the regenerated data "
            "with a 95 % percentile-bootstrap interval over seeds: it *holds* when the whole interval satisfies "
            "the claim, *does not hold* when the whole interval violates it, and is *inconclusive* otherwise.  "
            "Every test: ``claims.csv`` in the Claims category; definitions: ``arhc/report/claims/catalogue.py``.\n",
            list_table(["claim", "kind", "verdict", "the paper says, and the evidence"], rows, widths=[26, 10, 12, 52]),
        ]
    )


def deviations_section(cells: pd.DataFrame, reruns: pd.DataFrame) -> str:
    """The counts (the same sentence as ``index.md`` and the check), the failing cells and the cells
    that do not reproduce the paper, grouped by their reason (numbered as in ``index.md``)."""
    failed = failing_rows(cells)
    numbers = reason_numbers(cells)
    deviating = cells[(cells["kind"] == "deviates") & ~timing_rows(cells)]  # CPU seconds: timing files only
    out = [
        heading("Deviations from the paper", "-"),
        f"{text(counts_sentence(cells, reruns))}  Each cell is compared by the principle ``config/tolerances.yaml`` "
        "states for its column; ``snakemake check`` fails on a failing cell.  Every cell: ``cells.csv`` in the "
        "Comparison category; the cells of CPU seconds (Table 2's ``comp_*``) are counted apart, never judged, and listed only in the "
        "timing file ``report/data/compare/cells-timing.csv`` (they move with the machine).\n",
    ]
    if len(failed):
        out.append("Failing cells: " + ", ".join(rst_literal(cell) for cell in failed["cell"]) + ".\n")
    for reason, group in deviating.groupby(deviating["reason"].fillna("").astype(str), sort=False):
        rows = [[rst_literal(row["cell"]), text(row["ours"]), format_interval(row["ci_low"], row["ci_high"]), text(row["paper"])]
                for row in group.to_dict("records")]
        out.append(f"**[R{numbers[reason]}]** {text(reason)}\n")
        out.append(list_table(["cell", "ours", "95 % CI", "paper"], rows, widths=[40, 18, 28, 14]))
    return "\n".join(out)


def tables_section(tables: Sequence[str | Path]) -> str:
    """Tables 1-6 (their CSVs): one row per cell, ours beside the paper's value."""
    out = [
        heading("Tables beside the paper", "-"),
        "Ours is the mean over seeds with its 95 % bootstrap CI and the median; the paper's value as printed.  "
        "Compute is compared as the ratio to Short, never in seconds; the cells of CPU seconds (``comp_*``) are in "
        "the timing file ``report/tables/table2-timing.md``.\n",
    ]
    for path in map(Path, tables):
        frame = read_csv(path)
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
        lines.append("- " + answer.line({k: text(v) for k, v in row.items()}, lambda _, c=row["claim"]: rst_literal(c), lambda v: f"**{v}**"))
    return "\n".join(lines) + "\n"


def tally(claims: pd.DataFrame) -> str:
    """The verdicts of the results (identities of the model aside), e.g. ``"holds: 11, does not hold: 19, ..."``."""
    summary = claims[claims["level"] == "claim"]
    counts = summary[summary["kind"] == RESULT]["verdict"].value_counts()
    return ", ".join(f"{VERDICT_TEXT[v]}: {int(counts.get(v, 0))}" for v in (HOLDS, FAILS, INCONCLUSIVE, NOT_EVALUATED))


#: The categories of the HTML report, as the front page links them (Snakemake defines a link
#: target for each category name) and what each holds.
CATEGORIES = {
    "Claims": "every claim of the paper with its verdict, the paper's sentence and the evidence",
    "Deviations": "the table cells that do not reproduce the paper, with their reasons, and the re-run check",
    "Tables": "Tables 1-6 beside the paper, and every run per scenario",
    "Figures": "Figures 4-13, each with what it shows, its n and its reading",
    "Comparison": "every table cell against its tolerance (CSV)",
}


def workflow_rst(
    *, claims: pd.DataFrame, cells: pd.DataFrame, reruns: pd.DataFrame, config: Mapping[str, Any], readings: pd.DataFrame | None = None
) -> str:
    """The front page: title, "Does the paper reproduce?" (:func:`answer_block`), the counts and the links.

    Short on purpose: Snakemake's template centres the front page vertically in the window, so a
    page taller than the window overflows upwards and its top cannot be reached.  Claims,
    deviations and tables are report items of their own (:func:`claims_page`,
    :func:`deviations_page`, :func:`table_page`).  The body is wrapped in Jinja ``raw`` tags:
    Snakemake renders the description as a Jinja template and the results' text must reach
    reStructuredText unchanged.
    """
    summary = claims[(claims["level"] == "claim") & (claims["kind"] == RESULT)]
    links = "\n".join(f"- `{name}`_: {what}" for name, what in CATEGORIES.items())
    parts = [
        heading(f"Reproduction report: {text(config['run_label'])}", "="),
        "Frew, Langelaan & Joo, *Adaptive Planning Horizon Based on Information Velocity for Vision-Based "
        "Navigation*, Sec. V, regenerated by this workflow (``report/index.md`` has the same as Markdown).\n",
    ]
    parts += [
        answer_block(claims, cells, readings),
        f"**{len(summary)} claims** of the paper: {tally(claims)}.  {text(counts_sentence(cells, reruns))}\n",
        links + "\n",
    ]
    return "{% raw %}\n" + "\n".join(parts) + "\n{% endraw %}\n"


def html_document(title: str, body_rst: str) -> str:
    """A standalone HTML page (docutils' HTML5 writer, its stylesheet embedded) of reStructuredText.

    Raises
    ------
    docutils.utils.SystemMessage
        If the reStructuredText has an error or a warning (so a broken table fails the job).
    """
    from docutils.core import publish_string  # Snakemake's own dependency; only this writer needs it

    source = heading(title, "=") + "\n" + body_rst
    page = publish_string(
        source,
        writer="html5",
        settings_overrides={"output_encoding": "unicode", "halt_level": 2, "report_level": 2, "embed_stylesheet": True},
    )
    return page.replace("</head>", f"<style>{PAGE_STYLE}</style>\n</head>", 1)


#: Tables as wide as the page, in the column widths the list-tables give, long words wrapped.
PAGE_STYLE = (
    "table { width: 100%; table-layout: fixed; } td, th { overflow-wrap: anywhere; vertical-align: top; } "
    "td .literal, td .pre { white-space: normal; word-break: break-all; }"
)


def claims_page(claims: pd.DataFrame) -> str:
    """The HTML report's Claims page: :func:`claims_section` as a document."""
    return html_document("Claims of the paper", claims_section(claims).split("\n", 2)[2])


def deviations_page(cells: pd.DataFrame, reruns: pd.DataFrame) -> str:
    """The HTML report's Deviations page: :func:`deviations_section` as a document."""
    return html_document("Deviations from the paper", deviations_section(cells, reruns).split("\n", 2)[2])


def table_page(table: str | Path) -> str:
    """One of Tables 1-6 (its CSV) as an HTML page: one row per cell, ours beside the paper's value."""
    path = Path(table)
    body = tables_section([path]).split("\n", 2)[2]
    return html_document(TABLES[path.stem].heading, body.replace(heading(TABLES[path.stem].heading, "~"), "", 1))


def write_workflow_rst(
    out: str | Path,
    *,
    claims: str | Path,
    cells: str | Path,
    reruns: str | Path,
    config: Mapping[str, Any],
    readings: str | Path | None = None,
    claim_ids: Sequence[str] | None = None,
) -> None:
    """Write the front page (atomically) from the claims (holding ``claim_ids``, default the
    catalogue's, each once), the comparison and the readings' verdicts, each checked when read."""
    write_text(
        out,
        workflow_rst(claims=read_claims(claims, CLAIM_IDS if claim_ids is None else claim_ids), cells=read_csv(cells, timing=True),
                     reruns=read_csv(reruns), config=config, readings=read_csv(readings) if readings is not None else None),
    )


def write_pages(
    *, claims: str | Path, cells: str | Path, reruns: str | Path, claims_out: str | Path, deviations_out: str | Path
) -> None:
    """Write the Claims and Deviations pages of the HTML report (atomically), each input checked when read."""
    write_text(claims_out, claims_page(read_claims(claims, CLAIM_IDS)))
    write_text(deviations_out, deviations_page(read_csv(cells, timing=True), read_csv(reruns)))
