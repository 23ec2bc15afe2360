"""One of Tables 1-6: regenerated cells beside the paper's values (CSV + Markdown)."""

import sys

from arhc.report import aggregate
from arhc.report import checked_files

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
checked_files.expect_config(snakemake.config)  # legs frames are checked against the configured grid

cells = aggregate.build_table(
    snakemake.wildcards.table,
    legs=dict(zip(snakemake.params.scenarios, snakemake.input.legs, strict=True)),
    params=dict(zip(snakemake.params.scenarios, snakemake.input.params, strict=True)),
    paper=snakemake.input.paper,
    bootstrap=aggregate.Bootstrap(**snakemake.params.bootstrap),
)
aggregate.write_table(
    cells, snakemake.output.csv, snakemake.output.md, snakemake.output.timing_csv, snakemake.output.timing_md
)
