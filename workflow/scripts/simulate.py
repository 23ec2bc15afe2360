"""Simulate one block of seeds of one scenario, for one setting or several; one result JSON (and trace) per run.

Each seed's line goes to the job's log and, as a short progress line, to Snakemake's console
(the process's original stderr), so a block of seeds is not minutes of silence.  The job's CPU
seconds (the whole process, start-up included) go to the `cpu` log beside its benchmark file:
Snakemake samples a job's CPU every 0.5 s for 15 s, then every 30 s, so the benchmark's cpu_time
misses up to 30 s of a long job (arhc.report.markdown_report.job_times prefers this record).
"""

import resource
import sys
import time
from pathlib import Path

from arhc.sim.missions import run_scenario
from arhc.atomic import OutputSet, json_writer, npz_writer
from arhc.run_result import trace_arrays

console = sys.__stderr__
sys.stderr = sys.stdout = open(snakemake.log.run, "w", buffering=1)

scenario, settings = snakemake.params.scenario, snakemake.params.settings
params = dict(snakemake.params.overrides)
seeds, start = snakemake.params.seeds, time.monotonic()
runs = list(snakemake.output.get("runs", snakemake.output))
traces = list(snakemake.output.get("traces", [None] * len(runs)))
pairs = [(setting, seed) for setting in settings for seed in seeds]  # the order of the rule's outputs
for done, ((setting, seed), out, trace) in enumerate(zip(pairs, runs, traces, strict=True), start=1):
    label = " ".join(filter(None, [snakemake.wildcards.get("reading"), scenario, setting]))
    files = {"result": out} if trace is None else {"trace": trace, "result": out}
    outputs = OutputSet(files)  # checked before the run
    run = run_scenario(scenario, setting, seed, params, record=trace is not None)
    writers = {"result": json_writer(run.result)}
    if trace is not None:
        writers = {"trace": npz_writer(trace_arrays(run.trace, scenario, setting, seed)), **writers}  # names its run
    outputs.commit(writers)
    print(f"{label} seed {seed}: wall {run.result['wall_s']:.2f} s -> {out}")
    left = (time.monotonic() - start) / done * (len(pairs) - done)
    print(f"    {label} seed {seed} done ({done}/{len(pairs)} of the block, ~{left:.0f} s left in it)", file=console, flush=True)
usage = resource.getrusage(resource.RUSAGE_SELF)
Path(snakemake.log.cpu).write_text(f"{usage.ru_utime + usage.ru_stime:.3f}\n")
