"""Write the front page of Snakemake's HTML report from the claims and the comparison."""

import sys

from arhc.report import html_report

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

html_report.write_workflow_rst(
    snakemake.output[0],
    claims=snakemake.input.claims,
    cells=snakemake.input.cells,
    reruns=snakemake.input.reruns,
    config=snakemake.params.config,
    readings=snakemake.input.readings,
)
