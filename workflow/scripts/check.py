"""Fail, naming each cell, when a table cell is outside its tolerance or a re-run differs.

The verdict (what passed, the counts by kind, each failing cell) goes to the console, the log
and, when the check passes, to its output file.
"""

import sys

from arhc.atomic import write_text
from arhc.report import aggregate, tolerance

# every cell: those of cells.csv and the CPU-second ones of cells-timing.csv beside it
cells, reruns = aggregate.read_frame(snakemake.input.cells, timing=True), aggregate.read_frame(snakemake.input.reruns)
message = tolerance.check_message(cells, reruns)
with open(snakemake.log[0], "w") as log:
    print(message, file=log)
failed = bool(tolerance.failing_cells(cells) or tolerance.failing_reruns(reruns))
print(message, file=sys.stderr if failed else sys.stdout, flush=True)
if failed:
    sys.exit(1)
write_text(snakemake.output[0], message + "\n")
