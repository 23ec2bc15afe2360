"""All result JSON of one scenario -> tidy per-leg frame + effective parameters per setting.

A damaged or misplaced result stops the job, naming the file and the fix.  The kept copies of
this aggregate (report/data/, keep.smk) are removed with it: built from the runs before the
damage, they would let the next run draw the tables and figures from stale data while the damaged
file stays; without them every product of the scenario needs this aggregate again, and the next
run names the file again until it is fixed (delete it and rerun; a fresh clone has no runs and
never gets here).
"""

import sys
from pathlib import Path

from arhc.report import aggregate
from arhc.run_result import DamagedResult, load_runs

sys.stderr = sys.stdout = open(snakemake.log[0], "w")

try:
    results = load_runs(snakemake.input.runs)
except DamagedResult:
    for output in (snakemake.output.legs, snakemake.output.timing, snakemake.output.params):
        kept = Path(str(output).replace("results/aggregate/", "report/data/", 1))
        if kept.exists():
            print(f"removed the stale kept copy {kept}")
            kept.unlink()
    raise
aggregate.write_legs(aggregate.legs_frame(results), snakemake.output.legs)  # + timing.csv beside it
aggregate.write_json(aggregate.effective_params(results), snakemake.output.params)
print(f"{len(results)} runs -> {snakemake.output.legs}")
