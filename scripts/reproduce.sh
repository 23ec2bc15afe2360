#!/usr/bin/env bash
# Quick start 1: set up, then regenerate every table and figure of the paper (100 seeds) into report/.
# The main grid (the paper's tables, figures and claims) comes first, then the readings and the
# report, on every core of the machine (profiles/default: `cores: all`).  Arguments go to both
# Snakemake calls, e.g. `bash scripts/reproduce.sh -j 8` or `bash scripts/reproduce.sh --dry-run`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH"
# A 30 s rate-limit window for the two long calls: Snakemake re-plans once per window for every job
# finished so far (profiles/default/config.yaml), and a few hundred jobs finish here.  The
# Snakefile cancels the window's last timers when a call ends, so it exits at once.
long=(--max-jobs-per-timespan 3000/30s)
start=$SECONDS
snakemake "${long[@]}" grid "$@"
echo "main grid (tables, figures, claims): $(( SECONDS - start )) s"
snakemake "${long[@]}" "$@"
echo "whole pipeline (with the readings and report/index.md): $(( SECONDS - start )) s"
