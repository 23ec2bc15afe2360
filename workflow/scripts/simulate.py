"""Simulate one block of seeds of one (scenario, setting); one result JSON (and trace) per seed."""

import sys

from arhc.missions import run_scenario
from arhc.outputs import OutputSet, json_writer, npz_writer

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)

scenario, setting = snakemake.wildcards.scenario, snakemake.wildcards.setting
params = dict(snakemake.params.overrides)
runs = list(snakemake.output.get("runs", snakemake.output))
traces = list(snakemake.output.get("traces", [None] * len(runs)))
for seed, out, trace in zip(snakemake.params.seeds, runs, traces, strict=True):
    files = {"result": out} if trace is None else {"trace": trace, "result": out}
    outputs = OutputSet(files)  # checked before the run
    run = run_scenario(scenario, setting, seed, params, record=trace is not None)
    writers = {"result": json_writer(run.result)}
    if trace is not None:
        writers = {"trace": npz_writer(run.trace), **writers}
    outputs.commit(writers)
    print(f"{scenario} {setting} seed {seed}: wall {run.result['wall_s']:.2f} s -> {out}")
