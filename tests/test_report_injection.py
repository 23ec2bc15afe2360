"""Report injection (issue 26): text from the configuration or the results reaches every report as text.

The payloads of the audit go into the run label, an assumption, a reading's reasons, a claim's
evidence and a cell's reason of the committed run's data; the generated ``workflow.rst`` is
rendered as ``snakemake --report`` renders it (Jinja, then docutils), and ``index.md`` and
``readings.md`` are searched for the raw payloads.  Only the writers' long-standing interfaces
are used, so that the test also runs on the code before the escaping (where it fails).
"""

from __future__ import annotations

import re
from pathlib import Path

import jinja2
import pandas as pd
import pytest
import yaml
from docutils.core import publish_parts

from arhc.report import html_report, markdown_report, paper_readings

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "report" / "data"
DIRECTIVE = ".. raw:: html\n\n   <script>alert('rst')</script>\n"
JINJA = "{% endraw %}{{ 6*7 }}{% raw %}"
LINK = "[x](javascript:alert('md'))"
UNESCAPED_LINK = re.compile(r"(?<!\\)\]\(javascript:")  # "](" whose "]" is not escaped
PAYLOAD = f"label {JINJA} {LINK} <script>alert('html')</script>\n{DIRECTIVE}"


@pytest.fixture(autouse=True)
def committed_claims(monkeypatch) -> None:
    """The writers check that claims.csv holds the catalogue's claims: here, the committed run's
    (the catalogue may have moved on since that run; no attribute on the code before the checks)."""
    ids = tuple(pd.read_csv(DATA / "claims.csv").query("level == 'claim'")["claim"])
    for module in (html_report, markdown_report):
        monkeypatch.setattr(module, "CLAIM_IDS", ids, raising=False)


def injected_inputs(tmp_path: Path) -> dict:
    """The committed run's claims, cells and config, with the payloads in every free text."""
    claims = pd.read_csv(DATA / "claims.csv")
    claims["evidence"] = claims["evidence"].fillna("").astype(str) + " " + PAYLOAD
    claims["quote"] = claims["quote"].astype(str) + " " + LINK
    cells = pd.read_csv(DATA / "compare" / "cells.csv")
    cells["reason"] = cells["reason"].fillna("").astype(str) + " " + PAYLOAD
    paths = {"claims": tmp_path / "claims.csv", "cells": tmp_path / "cells.csv"}
    claims.to_csv(paths["claims"], index=False)
    cells.to_csv(paths["cells"], index=False)
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    config["run_label"] = PAYLOAD
    config["assumptions"] = [*config["assumptions"], PAYLOAD]
    quantity = next(iter(config["readings"]["quantities"].values()))
    quantity["default"], quantity["why"] = PAYLOAD, PAYLOAD
    tables = sorted(p for p in (ROOT / "report" / "tables").glob("table*.csv") if "timing" not in p.name)
    return {**paths, "reruns": DATA / "compare" / "reruns.csv", "tables": tables, "config": config}


def render_like_snakemake(rst: str) -> str:
    """The front page as ``snakemake --report`` makes it: Jinja (as snakemake.report does), then docutils."""
    rendered = jinja2.Environment().from_string(rst).render(snakemake=None, categories={}, files={})
    return publish_parts(rendered, writer="html", settings_overrides={"report_level": 5})["html_body"]


def test_the_payloads_reach_workflow_rst_and_its_html_as_text(tmp_path: Path) -> None:
    inputs = injected_inputs(tmp_path)
    out = tmp_path / "workflow.rst"
    html_report.write_workflow_rst(out, **{k: v for k, v in inputs.items() if k != "tables"})
    pages = [tmp_path / "claims.html", tmp_path / "deviations.html"]
    if hasattr(html_report, "write_pages"):  # the Claims and Deviations pages of the HTML report (docutils' HTML)
        html_report.write_pages(claims=inputs["claims"], cells=inputs["cells"], reruns=inputs["reruns"],
                                claims_out=pages[0], deviations_out=pages[1])
    for page in [path for path in pages if path.exists()]:
        page_html = page.read_text()
        assert "<script" not in page_html and 'href="javascript:' not in page_html
    rst = out.read_text()
    assert "{% endraw %}{{" not in rst and "\n.. raw::" not in rst and ".. raw:: html" not in rst
    html = render_like_snakemake(rst)
    assert "<script" not in html  # neither a raw block nor an HTML tag got through
    assert ">42<" not in html and " 42 " not in html  # Jinja evaluated nothing
    assert 'href="javascript:' not in html  # no link
    assert "&lt;script&gt;alert('html')&lt;/script&gt;" in html or "&lt;script&gt;alert(&#x27;html&#x27;)" in html  # shown as text


def test_the_payloads_reach_index_md_as_text(tmp_path: Path) -> None:
    inputs = injected_inputs(tmp_path)
    out = tmp_path / "report" / "index.md"
    markdown_report.write_index(
        out, tables=sorted(p for p in (ROOT / "report" / "tables").glob("table*.md") if "timing" not in p.name),
        summaries=sorted(p for p in (ROOT / "report" / "tables").glob("summary-*.md") if "timing" not in p.name),
        figures=[], params=sorted(DATA.glob("*/params.json")), claims=inputs["claims"], cells=inputs["cells"],
        reruns=inputs["reruns"], config=inputs["config"], benchmarks=[],
    )
    text = out.read_text()
    assert LINK not in text and not UNESCAPED_LINK.search(text)  # no clickable link
    assert "<script>" not in text  # no raw HTML
    assert "\n.. raw::" not in text and "\n   <script>" not in text
    assert text.splitlines()[0].startswith("# Reproduction report: label")  # the label stays on its line


def test_the_payloads_reach_readings_md_as_text(tmp_path: Path) -> None:
    section = injected_inputs(tmp_path)["config"]["readings"]
    text = "\n".join(paper_readings.quantities_markdown(section, paper_readings.readings_of(section)))
    assert LINK not in text and not UNESCAPED_LINK.search(text) and "<script>" not in text
    assert "\n   <script>" not in text and "\n.. raw::" not in text
