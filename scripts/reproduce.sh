#!/usr/bin/env bash
# Quick start 1: set up, then regenerate every table and figure of the paper (100 seeds) into report/.
# Without arguments the main grid (the paper's tables, figures and claims) comes first, then the
# readings and the report; arguments (targets, options) go to one Snakemake call.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH"
run() { snakemake --profile workflow/profiles/default -j2 "$@"; }
if (( $# )); then
    run "$@"
    exit
fi
# A 30 s rate-limit window for the two long calls: Snakemake re-plans once per window for every job
# finished so far (workflow/profiles/default/config.yaml), and a few hundred jobs finish here.  The
# Snakefile cancels the window's last timers when a call ends, so it exits at once.
long=(--max-jobs-per-timespan 3000/30s)
start=$SECONDS
run "${long[@]}" grid
echo "main grid (tables, figures, claims): $(( SECONDS - start )) s"
run "${long[@]}"
echo "whole pipeline (with the readings and report/index.md): $(( SECONDS - start )) s"
