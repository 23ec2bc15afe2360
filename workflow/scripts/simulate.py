"""Simulate one block of seeds of one (scenario, setting); one result JSON per seed."""

import sys

from arhc.missions import run_scenario
from arhc.outputs import json_writer, write_atomic

sys.stderr = sys.stdout = open(snakemake.log[0], "w", buffering=1)

scenario, setting = snakemake.wildcards.scenario, snakemake.wildcards.setting
params = dict(snakemake.params.overrides)
for seed, out in zip(snakemake.params.seeds, snakemake.output, strict=True):
    result = run_scenario(scenario, setting, seed, params).result
    write_atomic(out, json_writer(result))
    print(f"{scenario} {setting} seed {seed}: wall {result['wall_s']:.2f} s -> {out}")
