# Readings (config `readings`): alternatives of what the paper leaves unstated, run beside the
# main grid on their own seeds (paired), their claims and deviating cells (report/readings.md).


wildcard_constraints:
    reading=one_of(READINGS),


# One rule per scenario a reading affects (`simulate_reading_<scenario>`): a rule's outputs are
# fixed patterns, and the scenarios have different settings.
for _scenario in sorted({scenario for reading in READINGS.values() for scenario in reading.scenarios}):
    _outputs, _params = reading_job(_scenario)

    rule:
        """One block of seeds of one (reading, scenario), every setting: one result JSON (and, for
        the scenarios whose claims read traces, one trace) per (setting, seed)."""
        name:
            f"simulate_reading_{_scenario.replace('-', '_')}"
        input:
            code=code("simulate.py"),
        output:
            **_outputs,
        log:
            run=f"logs/readings/{{reading}}/{_scenario}/block{{block}}.log",
            cpu=f"results/benchmarks/readings/{{reading}}/{_scenario}/block{{block}}.cpu",
        benchmark:
            f"results/benchmarks/readings/{{reading}}/{_scenario}/block{{block}}.tsv"
        wildcard_constraints:
            block=READING_BLOCKS.wildcard,
        priority: len(_params["settings"])  # the jobs of more settings (longer) first
        conda:
            CONDA_ENV
        threads: 1
        resources:
            runtime=5 * READING_BLOCKS.size * len(_params["settings"]) + 5,
        params:
            **_params,
        script:
            "../scripts/simulate.py"


rule aggregate_reading:
    """Tidy per-leg frame of one reading's scenario (its copy in report/data/ is committed, as the main grid's)."""
    input:
        runs=lambda wildcards: reading_runs(wildcards.reading, wildcards.scenario),
        code=code("aggregate.py"),
    output:
        legs="results/aggregate/readings/{reading}/{scenario}/legs.csv",
        timing="results/aggregate/readings/{reading}/{scenario}/timing.csv",
        params="results/aggregate/readings/{reading}/{scenario}/params.json",
    log:
        "logs/readings/{reading}/aggregate-{scenario}.log",
    benchmark:
        "results/benchmarks/readings/{reading}/aggregate-{scenario}.tsv"
    priority: 10  # a reading's aggregates and claims as soon as its runs are done, between other readings' runs
    conda:
        CONDA_ENV
    script:
        "../scripts/aggregate.py"


rule default_reading_claims:
    """The main grid's claims on one block of seeds: the default's side of every reading on them
    (computed once, not once per reading)."""
    input:
        legs=aggregate_files(SCENARIOS),
        timing=aggregate_files(SCENARIOS, "timing.csv"),
        fig04=FIG04_DATA,
        fig04_cap=FIG04_CAP_TIMES,
        paper=repo(config["paper_values"]),
        traces=[path for scenario in SCENARIOS for path in trace_files(scenario, KEPT_TRACE)],
        trace_results=[path for scenario in SCENARIOS for path in trace_files(scenario, KEPT_TRACE_RESULT)],
        code=code("default_claims.py"),
    output:
        "results/readings/default/seeds{span}.csv",
    log:
        "logs/readings/default/seeds{span}.log",
    benchmark:
        "results/benchmarks/readings/default/seeds{span}.tsv"
    wildcard_constraints:
        span=r"\d{4}-\d{4}",
    priority: 10
    conda:
        CONDA_ENV
    params:
        bootstrap=config["bootstrap"],
        thresholds=config["claims"],
    script:
        "../scripts/default_claims.py"


rule reading_claims:
    """Claims and deviating cells under one reading and under the default, on the reading's seeds."""
    input:
        default_claims=lambda wildcards: f"results/readings/default/seeds{readings_module.seed_span(READINGS[wildcards.reading].seeds)}.csv",
        legs=aggregate_files(SCENARIOS),
        timing=aggregate_files(SCENARIOS, "timing.csv"),
        params=[f"report/data/{scenario}/params.json" for scenario in SCENARIOS],
        reading_legs=lambda wildcards: reading_aggregates(wildcards.reading),
        reading_timing=lambda wildcards: reading_aggregates(wildcards.reading, "timing.csv"),
        reading_params=lambda wildcards: reading_aggregates(wildcards.reading, "params.json"),
        reading_traces=lambda wildcards: reading_traces(wildcards.reading),
        reading_trace_results=lambda wildcards: reading_traces(wildcards.reading, READING_RUN),
        fig04=FIG04_DATA,
        fig04_cap=FIG04_CAP_TIMES,
        paper=repo(config["paper_values"]),
        tolerances=repo(config["tolerances"]),
        traces=[path for scenario in SCENARIOS for path in trace_files(scenario, KEPT_TRACE)],
        trace_results=[path for scenario in SCENARIOS for path in trace_files(scenario, KEPT_TRACE_RESULT)],
        code=code("reading_claims.py"),
    output:
        verdicts="results/readings/{reading}/verdicts.csv",
        cells="results/readings/{reading}/cells.csv",
    log:
        "logs/readings/{reading}/claims.log",
    benchmark:
        "results/benchmarks/readings/{reading}/claims.tsv"
    priority: 10
    conda:
        CONDA_ENV
    params:
        scenarios=SCENARIOS,
        bootstrap=config["bootstrap"],
        thresholds=config["claims"],
    script:
        "../scripts/reading_claims.py"


rule readings_report:
    """report/readings.md: every claim under every reading, robust or not; the deviating cells."""
    input:
        verdicts=expand("results/readings/{reading}/verdicts.csv", reading=READINGS),
        cells=expand("results/readings/{reading}/cells.csv", reading=READINGS),
        claims="report/data/claims.csv",
        claims_timing="report/data/claims-timing.csv",
        legs=aggregate_files(SCENARIOS),
        reading_legs=[path for reading in READINGS for path in reading_aggregates(reading)],
        tables=expand("report/tables/{table}.csv", table=[t for t in readings_module.JUDGED_TABLES if t in TABLES]),
        timing_tables=expand(
            "report/tables/{table}-timing.csv", table=[t for t in readings_module.JUDGED_TABLES if t in TABLES]
        ),
        tolerances=repo(config["tolerances"]),
        paper=repo(config["paper_values"]),
        code=code("readings_report.py"),
    output:
        md="results/readings/report/readings.md",
        verdicts="results/readings/report/verdicts.csv",
        cells="results/readings/report/cells.csv",
        # Table 2's CPU-second cells under every reading: timing only
        timing_md="results/readings/report/readings-timing.md",
        cells_timing="results/readings/report/cells-timing.csv",
    log:
        "logs/readings/report.log",
    conda:
        CONDA_ENV
    params:
        section=config["readings"],
        readings=list(READINGS),
        seeds=READING_SEEDS,
    script:
        "../scripts/readings_report.py"


rule keep_reading_aggregate:
    """Committed copy of one reading's aggregate (a copy: up to date on a fresh clone, see keep.smk)."""
    input:
        "results/aggregate/readings/{reading}/{scenario}/{name}",
    output:
        "report/data/readings/{reading}/{scenario}/{name}",
    log:
        "logs/keep/readings/{reading}/{scenario}/{name}.log",
    wildcard_constraints:
        name=r"legs\.csv|timing\.csv|params\.json",
    localrule: True  # a one-line copy: on a cluster, not worth a queued job
    conda:
        CONDA_ENV
    message:
        "keep {output}"
    shell:
        "cp {input} {output} 2> {log}"


rule keep_readings_report:
    """Committed copies of the readings' section and its data (see keep.smk)."""
    input:
        md="results/readings/report/readings.md",
        verdicts="results/readings/report/verdicts.csv",
        cells="results/readings/report/cells.csv",
        timing_md="results/readings/report/readings-timing.md",
        cells_timing="results/readings/report/cells-timing.csv",
    output:
        md="report/readings.md",
        verdicts="report/data/readings/verdicts.csv",
        cells="report/data/readings/cells.csv",
        timing_md="report/readings-timing.md",
        cells_timing="report/data/readings/cells-timing.csv",
    log:
        "logs/keep/readings/report.log",
    localrule: True  # a one-line copy: on a cluster, not worth a queued job
    conda:
        CONDA_ENV
    message:
        "keep {output}"
    shell:
        "(cp {input.md} {output.md} && cp {input.verdicts} {output.verdicts} && cp {input.cells} {output.cells}"
        " && cp {input.timing_md} {output.timing_md} && cp {input.cells_timing} {output.cells_timing}) 2> {log}"


rule readings:
    """Target: every reading and its report section."""
    input:
        READING_PRODUCTS,


rule closest_reading:
    """Target, not part of the default run: the search for the combination of readings closest to the
    paper's Tables 2, 4 and 6 (config `closest`, docs/readings.md#the-closest-reading).  Writes every
    scored combination and the best one, which the Snakefile merges into the config as the reading
    `closest` (commit both files)."""
    input:
        code=code("closest_reading.py"),
        paper=repo(config["paper_values"]),
    output:
        log="report/data/closest_reading.csv",
        config="config/closest_reading.yaml",
    log:
        "logs/closest_reading.log",
    benchmark:
        "results/benchmarks/closest_reading.tsv"
    conda:
        CONDA_ENV
    threads: 2
    script:
        "../scripts/closest_reading.py"
