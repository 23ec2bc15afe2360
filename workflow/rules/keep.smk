# Copies of the simulation products the report is drawn from, kept in report/data/ and committed
# with a full run: the per-scenario aggregates, the traced runs (figures, trace claims) and the
# batch results of the same seeds (re-run check).  A copy is a shell rule with no code input, so
# on a fresh clone (no results/, no .snakemake metadata, checkout mtimes) its output is up to date
# and nothing upstream of it is planned: naming a figure, a table, report/index.md or the HTML
# report re-draws from the committed files and never re-simulates.  Re-simulating stays one flag
# away: `--forcerun simulate trace` (README, Rebuilding parts of the report).


rule keep_aggregate:
    """Committed copy of one scenario's aggregate (legs.csv or params.json)."""
    input:
        "results/aggregate/{scenario}/{name}",
    output:
        "report/data/{scenario}/{name}",
    log:
        "logs/keep/{scenario}/{name}.log",
    wildcard_constraints:
        name=r"legs\.csv|params\.json",
    conda:
        CONDA_ENV
    message:
        "keep {output}"
    shell:
        "cp {input} {output} 2> {log}"


rule keep_run:
    """Committed copy of one traced run's trace, its result, or the batch result of the same seed."""
    input:
        "results/{kind}/{scenario}/{setting}/seed{seed}.{ext}",
    output:
        "report/data/{kind}/{scenario}/{setting}/seed{seed}.{ext}",
    log:
        "logs/keep/{kind}/{scenario}/{setting}/seed{seed}.{ext}.log",
    wildcard_constraints:
        kind="runs|traces",
        ext="json|npz",
    conda:
        CONDA_ENV
    message:
        "keep {output}"
    shell:
        "cp {input} {output} 2> {log}"
