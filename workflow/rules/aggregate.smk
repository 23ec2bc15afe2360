# Aggregation: every result JSON of a scenario -> one tidy frame (one row per run and leg), kept
# with the report (report/data/, copied by keep.smk): small, committed with a full run, and the
# reference CI compares the seeds it regenerates with.


rule aggregate:
    """Tidy per-leg frame of one scenario and the effective parameters of its settings."""
    input:
        runs=lambda wildcards: run_files(wildcards.scenario),
        code=code("aggregate.py"),
    output:
        legs="results/aggregate/{scenario}/legs.csv",
        timing="results/aggregate/{scenario}/timing.csv",  # the legs' CPU/wall seconds (aggregate.write_legs)
        params="results/aggregate/{scenario}/params.json",
    log:
        "logs/aggregate/{scenario}.log",
    benchmark:
        "results/benchmarks/aggregate/{scenario}.tsv"
    conda:
        CONDA_ENV
    script:
        "../scripts/aggregate.py"
