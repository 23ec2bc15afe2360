# Simulation: one job per (scenario, setting, block of seeds), plus re-runs with a trace.


rule scenario_params:
    """Parameter overrides of one scenario as a file for `arhc run --params` (re-running one seed alone).

    Not an input of the simulations (they take the same overrides as `params:`), so re-writing
    it never re-simulates.
    """
    output:
        "results/params/{scenario}.yaml",
    log:
        "logs/params/{scenario}.log",
    benchmark:
        "results/benchmarks/params/{scenario}.tsv"
    conda:
        CONDA_ENV
    params:
        overrides=lambda wildcards: config["scenarios"][wildcards.scenario]["params"],
    script:
        "../scripts/scenario_params.py"


rule simulate:
    """One block of seeds of one (scenario, setting): one result JSON per seed."""
    input:
        code=SIMULATION_CODE,
    output:
        expand("results/runs/{{scenario}}/{{setting}}/seed{{block}}{slot}.json", slot=SLOTS),
    log:
        "logs/simulate/{scenario}/{setting}/block{block}.log",
    benchmark:
        "results/benchmarks/simulate/{scenario}/{setting}/block{block}.tsv"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        runtime=lambda wildcards: 2 * config["batch_size"] + 5,
    params:
        overrides=lambda wildcards: config["scenarios"][wildcards.scenario]["params"],
        seeds=lambda wildcards: block_seeds(wildcards.block),
    script:
        "../scripts/simulate.py"


rule trace:
    """Re-run of one seed writing its trace (.npz) for figures; same result as the batch run."""
    input:
        code=SIMULATION_CODE,
    output:
        trace=TRACE,
        result=TRACE_RESULT,
    log:
        "logs/trace/{scenario}/{setting}/seed{seed}.log",
    benchmark:
        "results/benchmarks/trace/{scenario}/{setting}/seed{seed}.tsv"
    conda:
        CONDA_ENV
    threads: 1
    resources:
        runtime=10,
    params:
        overrides=lambda wildcards: config["scenarios"][wildcards.scenario]["params"],
    script:
        "../scripts/trace.py"
