"""Simulate one block of seeds of one (scenario, setting); one result JSON per seed.

Each seed's line goes to the job's log and, as a short progress line, to Snakemake's console
(the process's original stderr), so a block of 10 seeds is not minutes of silence.
"""

import sys
import time

from arhc.missions import run_scenario
from arhc.outputs import json_writer, write_atomic

console = sys.__stderr__
sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)

scenario, setting = snakemake.wildcards.scenario, snakemake.wildcards.setting
params = dict(snakemake.params.overrides)
seeds, start = snakemake.params.seeds, time.monotonic()
for done, (seed, out) in enumerate(zip(seeds, snakemake.output, strict=True), start=1):
    result = run_scenario(scenario, setting, seed, params).result
    write_atomic(out, json_writer(result))
    print(f"{scenario} {setting} seed {seed}: wall {result['wall_s']:.2f} s -> {out}")
    left = (time.monotonic() - start) / done * (len(seeds) - done)
    print(f"    {scenario} {setting} seed {seed} done ({done}/{len(seeds)} of the block, ~{left:.0f} s left in it)", file=console, flush=True)
