"""All result JSON of one scenario -> tidy per-leg frame + effective parameters per setting."""

import sys

from arhc.report import aggregate
from arhc.run_result import load_runs

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

results = load_runs(snakemake.input.runs)  # a damaged file fails here, naming it and the fix
aggregate.write_frame(aggregate.legs_frame(results), snakemake.output.legs)
aggregate.write_json(aggregate.effective_params(results), snakemake.output.params)
print(f"{len(results)} runs -> {snakemake.output.legs}")
