"""Test each claim of the paper on the regenerated data; one row per test and claim."""

import sys

from arhc.report import aggregate, claims
from arhc.report import checked_files

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
checked_files.expect_config(snakemake.config)  # legs frames are checked against the configured grid

evidence = claims.Evidence.load(
    legs=snakemake.input.legs,
    fig04=snakemake.input.fig04,
    fig04_cap=snakemake.input.fig04_cap,
    paper=snakemake.input.paper,
    traces=zip(snakemake.input.traces, snakemake.input.trace_results, strict=True),
)
verdicts = claims.evaluate(evidence, aggregate.Bootstrap(**snakemake.params.bootstrap), **snakemake.params.thresholds)
aggregate.write_split(verdicts, verdicts["role"] == claims.TIMING, snakemake.output[0], snakemake.output.timing)
