"""Fail, naming each cell, when a table cell is outside its tolerance or a re-run differs."""

import sys

from arhc.report import aggregate, tolerance
from arhc.atomic import write_text

log = open(snakemake.log[0], "w")
failures = tolerance.failing_cells(aggregate.read_frame(snakemake.input.cells)) + tolerance.failing_reruns(
    aggregate.read_frame(snakemake.input.reruns)
)
message = tolerance.check_message(failures)
print(message, file=log)
if failures:
    print(message, file=sys.stderr)
    sys.exit(1)
write_text(snakemake.output[0], message + "\n")
