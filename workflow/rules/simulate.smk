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
        code=code("simulate.py"),
    output:
        GRID_BLOCKS.outputs(RUN),
    log:
        run="logs/simulate/{scenario}/{setting}/block{block}.log",
        cpu="results/benchmarks/simulate/{scenario}/{setting}/block{block}.cpu",
    benchmark:
        "results/benchmarks/simulate/{scenario}/{setting}/block{block}.tsv"
    wildcard_constraints:
        block=GRID_BLOCKS.wildcard,
    priority: simulation_priority
    conda:
        CONDA_ENV
    threads: 1
    resources:
        runtime=lambda wildcards: 2 * GRID_BLOCKS.size + 5,
    params:
        scenario=lambda wildcards: wildcards.scenario,
        settings=lambda wildcards: [wildcards.setting],
        overrides=lambda wildcards: config["scenarios"][wildcards.scenario]["params"],
        seeds=lambda wildcards: GRID_BLOCKS.seeds(wildcards.block),
    script:
        "../scripts/simulate.py"


rule trace:
    """Re-run of one block of seeds writing a trace (.npz) per seed for figures and claims; the
    same results as the batch runs (checked).  Only the configured seeds of a block are kept."""
    input:
        code=code("simulate.py"),
    output:
        traces=TRACE_BLOCKS.outputs(TRACE),
        runs=TRACE_BLOCKS.outputs(TRACE_RESULT),
    log:
        run="logs/trace/{scenario}/{setting}/block{block}.log",
        cpu="results/benchmarks/trace/{scenario}/{setting}/block{block}.cpu",
    benchmark:
        "results/benchmarks/trace/{scenario}/{setting}/block{block}.tsv"
    wildcard_constraints:
        block=TRACE_BLOCKS.wildcard,
    conda:
        CONDA_ENV
    threads: 1
    resources:
        runtime=lambda wildcards: 2 * TRACE_BLOCKS.size + 5,
    params:
        scenario=lambda wildcards: wildcards.scenario,
        settings=lambda wildcards: [wildcards.setting],
        overrides=lambda wildcards: config["scenarios"][wildcards.scenario]["params"],
        seeds=lambda wildcards: TRACE_BLOCKS.seeds(wildcards.block),
    script:
        "../scripts/simulate.py"
