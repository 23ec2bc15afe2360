"""Data check: the committed report's tables (a full 100-seed run) stay within config/tolerances.yaml.

This re-reads committed data (``report/tables``) and tests no code; it is marked ``data``.

Regenerate them with `bash scripts/reproduce.sh`; this test then checks the new tables.  It
fails when a cell leaves its tolerance, when the tolerance file misses a cell the paper has,
or when the report's tables are missing.
"""

from pathlib import Path

import pytest

from arhc.report.tolerance import compare_tables, failing_cells

ROOT = Path(__file__).resolve().parents[1]
TABLES = [ROOT / "report" / "tables" / f"table{n}.csv" for n in range(1, 7)]


@pytest.mark.data
def test_report_tables_within_tolerance():
    missing = [str(p) for p in TABLES if not p.exists()]
    assert not missing, f"report tables missing (run the reproduction): {missing}"
    compared = compare_tables(TABLES, ROOT / "config" / "paper_values.yaml", ROOT / "config" / "tolerances.yaml",
                              ROOT / "config" / "regression_bands.yaml")
    assert len(compared) > 50
    assert failing_cells(compared) == []
