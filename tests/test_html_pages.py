"""The HTML report's front page and pages from the committed results (no browser: tests/test_html_report.py opens them)."""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd
import pytest
from docutils.utils import SystemMessage

from arhc.report import html_report

DATA = Path(__file__).resolve().parents[1] / "report"


@pytest.fixture(scope="module")
def committed():
    return {name: pd.read_csv(DATA / path) for name, path in
            {"claims": "data/claims.csv", "cells": "data/compare/cells.csv", "reruns": "data/compare/reruns.csv"}.items()}


def test_the_front_page_is_short_and_links_every_category(committed) -> None:
    text = html_report.workflow_rst(**committed, config={"run_label": "test"})
    assert ".. list-table::" not in text  # claims, deviations and tables are pages of their own
    linked = set(re.findall(r"`([^`]+)`_", text))
    assert linked == set(html_report.CATEGORIES)
    assert "Does the paper reproduce?" in text


def test_pages_are_documents_with_their_tables(committed) -> None:
    claims = html_report.claims_page(committed["claims"])
    assert claims.startswith("<!DOCTYPE html>") and "<h1" in claims
    summary = committed["claims"][committed["claims"]["level"] == "claim"]
    assert all(claim in claims for claim in summary["claim"])  # one row per claim
    table = html_report.table_page(DATA / "tables" / "table2.csv")
    assert table.count("<tr") == len(pd.read_csv(DATA / "tables" / "table2.csv")) + 1  # header + one row per cell


def test_a_broken_page_fails_instead_of_rendering_an_error_message() -> None:
    with pytest.raises(SystemMessage):
        html_report.html_document("Broken", ".. list-table::\n   :header-rows: 1\n\n   * - a\n   * - b\n     - c\n")
