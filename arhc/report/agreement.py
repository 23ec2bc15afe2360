"""One score of agreement with the paper's Tables 2, 4 and 6 (docs/readings.md#the-closest-reading).

The score was defined before any search was run::

    S = sqrt( (1/3) sum_t (1/n_t) sum_{c in t} ln(ours_c / paper_c)^2 )

over the compared cells ``c`` of each table ``t`` (each table weighted equally whatever its number
of cells): Table 2's final costs and stage-evaluation ratios to Short, Table 4's costs, Table 6's
closest approach and final covariance trace.  Input cells (weights, ``w1``-``w3``) and CPU or
Matlab seconds are not compared.  A missing or non-positive value is an error naming the cell:
a score is never made up.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
import pandas as pd

#: Table -> the columns of its cells that are scored (every row of the table).
SCORED: Mapping[str, tuple[str, ...]] = {
    "table2": ("cost_there", "cost_back", "stage_evals_there_ratio", "stage_evals_back_ratio"),
    "table4": ("with_info_there", "with_info_back", "without_info_there", "without_info_back"),
    "table6": ("cap_m", "trace_P_final_m2"),
}


def scored_cells(cells: pd.DataFrame) -> pd.DataFrame:
    """The rows of ``cells`` (columns ``table``, ``row``, ``column``, ``value``, ``paper``) that are scored."""
    keep = [column in SCORED.get(table, ()) for table, column in zip(cells["table"], cells["column"])]
    return cells[np.asarray(keep, dtype=bool)]


def score_terms(cells: pd.DataFrame) -> dict[str, float]:
    """Mean squared log ratio ``ours / paper`` of each table's scored cells (table -> term).

    Raises ``ValueError`` naming the table without scored cells, or the cell whose value or
    paper value is missing or not positive.
    """
    cells = scored_cells(cells)
    terms = {}
    for table in SCORED:
        mine = cells[cells["table"] == table]
        if mine.empty:
            raise ValueError(f"agreement score: no scored cell of {table} (needs {', '.join(SCORED[table])})")
        logs = []
        for cell in mine.to_dict("records"):
            value, paper = float(cell["value"]), float(cell["paper"])
            if not (math.isfinite(value) and math.isfinite(paper) and value > 0 and paper > 0):
                raise ValueError(f"agreement score: cell {table}.{cell['row']}.{cell['column']} has value {value} "
                                 f"and paper value {paper}; both must be positive numbers")
            logs.append(math.log(value / paper))
        terms[table] = float(np.mean(np.square(logs)))
    return terms


def score(cells: pd.DataFrame) -> float:
    """The agreement score ``S`` of the module docstring: ``sqrt`` of the mean of the tables' terms."""
    return math.sqrt(float(np.mean(list(score_terms(cells).values()))))


def from_names(cells: pd.DataFrame) -> pd.DataFrame:
    """Cells named ``table.row.column`` (``cell`` column, as in the readings' frames) split into the three."""
    parts = cells["cell"].str.split(".", n=2, expand=True)
    return cells.assign(table=parts[0], row=parts[1], column=parts[2])
