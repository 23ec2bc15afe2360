"""The agreement score with the paper (docs/readings.md#the-closest-reading), against hand values."""

import math

import pandas as pd
import pytest

from arhc.report import agreement


def _cells(factor2=1.0, factor4=1.0, factor6=1.0, extra=()):
    rows = [("table2", "Short", "cost_there", 49603.0 * factor2, 49603.0), ("table2", "Long", "stage_evals_back_ratio", 3.9 * factor2, 3.9),
            ("table2", "Short", "w1", 0.3, 0.3), ("table2", "Long", "comp_there", 1.0, 66.5),  # not scored
            ("table4", "Short", "with_info_there", 60165.0 * factor4, 60165.0),
            ("table4", "Long", "without_info_back", 72661.0 * factor4, 72661.0), ("table4", "Adapt0", "with_info_back", 77391.0 * factor4, 77391.0),
            ("table6", "Case1", "cap_m", 1.09 * factor6, 1.09), ("table6", "Case1", "W_nav0", 0.0, 0.0), *extra]
    return pd.DataFrame(rows, columns=["table", "row", "column", "value", "paper"])


def test_score_is_rms_of_log_ratios_tables_weighted_equally():
    cells = _cells(math.exp(0.1), math.exp(-0.2), 1.0)
    terms = agreement.score_terms(cells)
    assert terms == pytest.approx({"table2": 0.01, "table4": 0.04, "table6": 0.0})
    assert agreement.score(cells) == pytest.approx(math.sqrt((0.01 + 0.04 + 0.0) / 3))
    # a table's weight does not grow with its number of cells: three table-4 cells count as one table
    assert agreement.score(_cells(1.0, math.exp(0.3), 1.0)) == pytest.approx(0.3 / math.sqrt(3))


def test_score_zero_when_every_cell_is_the_papers():
    assert agreement.score(_cells()) == 0.0
    assert len(agreement.scored_cells(_cells())) == 6  # inputs and seconds left out


def test_bad_cells_are_errors_naming_them():
    with pytest.raises(ValueError, match=r"table6\.Case2\.cap_m"):
        agreement.score(_cells(extra=[("table6", "Case2", "cap_m", float("nan"), 2.29)]))
    with pytest.raises(ValueError, match="no scored cell of table6"):
        agreement.score(_cells()[lambda c: c["table"] != "table6"])


def test_cells_by_name():
    named = pd.DataFrame({"cell": ["table2.Long.cost_there"], "value": [1.0], "paper": [1.0]})
    split = agreement.from_names(named)
    assert split[["table", "row", "column"]].iloc[0].tolist() == ["table2", "Long", "cost_there"]
