#!/usr/bin/env bash
# Quick start 1: set up, then regenerate every table and figure of the paper (100 seeds) into report/.
# One Snakemake call on every core of the machine (profiles/default: `cores: all`): the main grid's
# simulations start first (the longest jobs; workflow/rules/common.smk, SIMULATION_PRIORITY), then
# the readings', and each reading's claims as soon as its runs are done.  (Two calls, the main grid
# first, made the first call judge the readings from their committed copies and the second judge
# them again: 23 claims jobs twice.)  Arguments go to Snakemake, e.g. `bash scripts/reproduce.sh -j 8`
# or `bash scripts/reproduce.sh --dry-run`; `snakemake grid` builds only what the main grid feeds.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH"
# A 30 s rate-limit window for this long call: Snakemake re-plans once per window for every job
# finished so far (profiles/default/config.yaml), and a few hundred jobs finish here.  The
# Snakefile cancels the window's last timers when the call ends, so it exits at once.
start=$SECONDS
snakemake --max-jobs-per-timespan 3000/30s "$@"
echo "whole pipeline (the main grid, the readings, report/index.md): $(( SECONDS - start )) s"
