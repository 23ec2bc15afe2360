# Quick end-to-end check of the whole pipeline (every scenario and setting, every table, figure
# and claim) in a few minutes on 2 cores:
#   snakemake --configfile config/ci.yaml
#   snakemake check --configfile config/ci.yaml   (target first)
# Snakemake merges this file over config/config.yaml (mappings key by key, lists and scalars
# replaced), so every scenario and setting of the full configuration runs, with 2 seeds.
# Two seeds make every statistic noisy: most claims come out "inconclusive" and the tolerance
# check is not meaningful; use config/config.yaml for the reproduction.

run_label: "CI check (2 seeds per setting; not a reproduction)"

output_dir: output/ci   # never the repository itself: the committed full-run report stays untouched

seeds:
  first: 0
  count: 2

batch_size: {grid: 1, readings: 1, traces: 1}   # 2 seeds cannot fill a block of 10

readings:          # every reading on one seed (its quantity's own seed counts replaced too)
  seeds: {first: 0, count: 1}
  quantities:
    first-sight-range-prior: {seeds: {first: 0, count: 1}}
    bearing-noise: {seeds: {first: 0, count: 1}}
    control-horizon-clock: {seeds: {first: 0, count: 1}}
    replan-schedule: {seeds: {first: 0, count: 1}}
    closest-reading: {seeds: {first: 0, count: 1}}   # config/closest_reading.yaml's quantity

traces:            # one traced run per figure
  exploration: {seeds: [0]}
  intercept:   {seeds: [0]}
  standoff:    {seeds: [0]}

figures:
  dpi: 100

bootstrap:
  resamples: 1000
