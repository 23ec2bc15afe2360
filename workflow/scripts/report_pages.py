"""Write the Claims and Deviations pages of Snakemake's HTML report."""

import sys

from arhc.report import html_report

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

html_report.write_pages(
    claims=snakemake.input.claims,
    cells=snakemake.input.cells,
    reruns=snakemake.input.reruns,
    claims_out=snakemake.output.claims,
    deviations_out=snakemake.output.deviations,
)
