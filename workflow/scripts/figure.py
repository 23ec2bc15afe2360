"""Render one figure with its module in arhc.report.figures and save it as PNG."""

import importlib
import sys

from arhc.report.figures.common import save_figure
from arhc.report import checked_files

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
checked_files.expect_config(snakemake.config)  # legs frames are checked against the configured grid

module = importlib.import_module(f"arhc.report.figures.{snakemake.params.module}")
data = {name: paths for name, paths in snakemake.input.items() if name != "code"}
figure = module.render(**data, **snakemake.params.options)
save_figure(figure, snakemake.output[0], dpi=snakemake.params.dpi)
