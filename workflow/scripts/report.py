"""Write report/index.md: tables, figures, assumptions, claims, versions, machine, wall time."""

import sys

from arhc.report import markdown_report

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

markdown_report.write_index(
    snakemake.output[0],
    tables=snakemake.input.tables,
    summaries=snakemake.input.summaries,
    figures=snakemake.input.figures,
    params=snakemake.input.params,
    claims=snakemake.input.claims,
    cells=snakemake.input.cells,
    reruns=snakemake.input.reruns,
    config=snakemake.params.config,
    benchmarks=snakemake.params.benchmarks,
    readings=snakemake.input.readings,
    reading_cells=snakemake.input.reading_cells,
    legs=snakemake.input.legs,
    reading_legs=snakemake.input.reading_legs,
    reading_seeds=snakemake.params.reading_seeds,
)
