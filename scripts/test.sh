#!/usr/bin/env bash
# Quick start 2: set up, run the unit tests (including the tolerance check of the committed
# report's tables and the workflow lint), then run the small pipeline end to end.
# The small pipeline (config/ci.yaml) writes to output/ci/ (its `output_dir`), never to the
# committed full-run report in report/; --forceall makes every run exercise every job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/.venv/bin:$PATH"
pytest -q -n auto "$@"   # pytest-xdist: one worker per core
snakemake --forceall --configfile config/ci.yaml
# runs are deterministic: the re-simulated seeds must equal the committed full run's exactly
python scripts/same_as_committed.py output/ci/report/data report/data
# the HTML report of the small pipeline, opened in headless Chromium (skips, with its reason, without one)
snakemake --configfile config/ci.yaml --report "$PWD/output/ci/report.html" --report-stylesheet "$PWD/workflow/report/report.css"   # workdir: output/ci
ARHC_HTML_REPORT=output/ci/report.html pytest -q -p no:xdist -rs tests/test_html_report.py
echo "small pipeline: OK (output/ci/report/index.md)"
