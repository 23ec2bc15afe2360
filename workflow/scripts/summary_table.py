"""Summary of every metric of one scenario per setting and leg (CSV + Markdown)."""

import sys

from arhc.report import aggregate
from arhc.report import checked_files

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
checked_files.expect_config(snakemake.config)  # legs frames are checked against the configured grid

summary = aggregate.summary_table(aggregate.read_frame(snakemake.input.legs), aggregate.Bootstrap(**snakemake.params.bootstrap))
aggregate.write_summary(summary, snakemake.output.csv, snakemake.output.md, snakemake.output.timing_csv, snakemake.output.timing_md)
