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
start=$SECONDS
run grid
echo "main grid (tables, figures, claims): $(( SECONDS - start )) s"
run
echo "whole pipeline (with the readings and report/index.md): $(( SECONDS - start )) s"
