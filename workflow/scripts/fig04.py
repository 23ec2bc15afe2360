"""Figure 4 (bearings-only example): PNG into report/figures, its data as CSV into results/."""

import os
import sys
import tempfile
from pathlib import Path

from arhc.figures.fig04 import write_figure4_outputs

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

out_png, out_csv = Path(snakemake.output.png), Path(snakemake.output.csv)
out_csv.parent.mkdir(parents=True, exist_ok=True)
# written to a scratch folder beside the CSV (same file system), then renamed into place
with tempfile.TemporaryDirectory(dir=out_csv.parent) as scratch:
    csv, png = write_figure4_outputs(Path(scratch))
    os.replace(png, out_png)
    os.replace(csv, out_csv)
