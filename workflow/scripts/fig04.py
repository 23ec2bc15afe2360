"""Figure 4 (bearings-only example): PNG into report/figures, its data as CSV into results/."""

import sys

from arhc.report.figures.fig04 import write_figure4_outputs

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

write_figure4_outputs(snakemake.output.csv, snakemake.output.png)
