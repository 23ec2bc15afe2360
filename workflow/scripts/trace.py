"""Re-run one (scenario, setting, seed) writing its trace (.npz) and result JSON together."""

import sys

from arhc.missions import run_scenario
from arhc.outputs import OutputSet, json_writer, npz_writer

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)

w = snakemake.wildcards
outputs = OutputSet({"trace": snakemake.output.trace, "result": snakemake.output.result})  # checked before the run
run = run_scenario(w.scenario, w.setting, int(w.seed), dict(snakemake.params.overrides), record=True)
outputs.commit({"trace": npz_writer(run.trace), "result": json_writer(run.result)})
print(f"{w.scenario} {w.setting} seed {int(w.seed)}: wall {run.result['wall_s']:.2f} s")
