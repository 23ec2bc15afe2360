"""Check the seeds a configuration re-simulated against the committed full run, row by row.

    .venv/bin/python scripts/same_as_committed.py output/ci/report/data report/data

Runs are deterministic (one BLAS thread, seeded streams), so every (scenario, setting, seed,
leg) the quick check simulates must equal the committed full run's row exactly, timing columns
aside: the main grid's (``<dir>/<scenario>/legs.csv``) and every reading's
(``<dir>/readings/<reading>/<scenario>/legs.csv``).  ``scripts/test.sh`` runs this after the quick check; exit status 1 on any difference.
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from arhc.report.aggregate import read_frame, rows_differing_from  # noqa: E402


def main(new_dir: str, committed_dir: str) -> int:
    compared, differing = 0, []
    new = Path(new_dir)
    for legs in sorted([*new.glob("*/legs.csv"), *new.glob("readings/*/*/legs.csv")]):
        committed = Path(committed_dir) / legs.relative_to(new)
        if not committed.exists():
            differing.append(f"{legs}: no committed counterpart {committed}")
            continue
        n, found = rows_differing_from(read_frame(legs), read_frame(committed))
        compared, differing = compared + n, differing + found
    for line in differing[:20]:
        print(line)
    print(f"{compared} re-simulated legs compared with the committed full run: {len(differing)} differences")
    return 1 if differing or not compared else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
