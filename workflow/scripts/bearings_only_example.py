"""Figure 4's data: the bearings-only example (CSV) and its closest-approach times (JSON)."""

import sys

from arhc.sim.bearings_only import write_example

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

write_example(snakemake.output.data, snakemake.output.cap_times)
