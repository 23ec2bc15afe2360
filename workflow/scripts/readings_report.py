"""report/readings.md and its data: the closed loop, claims and deviating cells under every reading."""

import sys

import pandas as pd

from arhc.report import aggregate, closed_loop, paper_readings, tolerance
from arhc.report.markdown_report import wrap_prose
from arhc.atomic import write_text

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

inp = snakemake.input
section = snakemake.params.section
all_readings = paper_readings.readings_of(section)
verdicts = pd.concat([aggregate.read_frame(p) for p in inp.verdicts], ignore_index=True)
tolerances = tolerance.load_tolerances(inp.tolerances, inp.paper)
# the tables and claims with their timing rows beside them (CPU-second cells, timing tests): as before the split
full = paper_readings.judge_cells(pd.concat([aggregate.read_frame(p, timing=True) for p in inp.tables], ignore_index=True), tolerances)
cells = pd.concat([full.assign(reading="full", paired_with=""), *[aggregate.read_frame(p) for p in inp.cells]], ignore_index=True)
full_claims = aggregate.read_frame(inp.claims, timing=True)
loop_rows = closed_loop.closed_loop_rows(closed_loop.read_legs(inp.legs, inp.reading_legs), snakemake.params.seeds)
aggregate.write_frame(verdicts, snakemake.output.verdicts)
# Table 2's CPU-second cells (they move with the machine) in files of their own
timing = cells["cell"].map(aggregate.is_timing_cell)
aggregate.write_split(cells, timing, snakemake.output.cells, snakemake.output.cells_timing)
write_text(snakemake.output.md, wrap_prose(paper_readings.markdown(section, all_readings, verdicts, cells[~timing], full_claims,
                                                                  closed_loop.closed_loop_markdown(loop_rows))))
write_text(snakemake.output.timing_md, wrap_prose(paper_readings.timing_markdown(cells[timing], all_readings)))
