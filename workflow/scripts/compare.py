"""Compare every table cell with the paper's value and tolerance; re-runs with batch runs."""

import sys

from arhc.report import aggregate, tolerance

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

cells = tolerance.compare_tables(
    snakemake.input.tables, snakemake.input.paper, snakemake.input.tolerances, snakemake.input.bands
)
aggregate.write_split(cells, cells["cell"].map(aggregate.is_timing_cell), snakemake.output.cells, snakemake.output.cells_timing)
reruns = tolerance.compare_reruns(zip(snakemake.input.reruns, snakemake.input.batch_runs, strict=True))
aggregate.write_frame(reruns, snakemake.output.reruns)
for name in tolerance.failing_cells(cells) + tolerance.failing_reruns(reruns):
    print(f"outside tolerance: {name}")
