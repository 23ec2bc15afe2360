# Comparison with the paper: tolerances of the tables, reproducibility of re-runs, claims.


rule compare:
    """Every table cell against the paper's value and its tolerance; re-runs against batch runs."""
    input:
        tables=expand("report/tables/{table}.csv", table=TABLES),
        timing_tables=expand("report/tables/{table}-timing.csv", table=TABLES),
        paper=repo(config["paper_values"]),
        tolerances=repo(config["tolerances"]),
        bands=repo(config["regression_bands"]),
        reruns=[rerun for rerun, _ in RERUNS],
        batch_runs=[batch for _, batch in RERUNS],
        code=code("compare.py"),
    output:
        cells=report(
            "report/data/compare/cells.csv",
            caption="../report/cells.rst",
            category="Comparison",
            labels={"file": "every table cell against the paper"},
        ),
        # the CPU-second cells: timing only (their tolerance kinds as in cells.csv)
        cells_timing="report/data/compare/cells-timing.csv",
        reruns="report/data/compare/reruns.csv",
    log:
        "logs/compare.log",
    benchmark:
        "results/benchmarks/compare.tsv"
    conda:
        CONDA_ENV
    message:
        "table cells against the paper, re-runs against batch runs -> {output.cells}"
    script:
        "../scripts/compare.py"


rule claims:
    """Each claim of the paper tested on the regenerated data (paired bootstrap over seeds)."""
    input:
        legs=aggregate_files(SCENARIOS),
        timing=aggregate_files(SCENARIOS, "timing.csv"),
        fig04=FIG04_DATA,
        fig04_cap=FIG04_CAP_TIMES,
        paper=repo(config["paper_values"]),
        traces=[path for scenario in SCENARIOS for path in trace_files(scenario, KEPT_TRACE)],
        trace_results=[path for scenario in SCENARIOS for path in trace_files(scenario, KEPT_TRACE_RESULT)],
        code=code("claims.py"),
    output:
        report(
            "report/data/claims.csv",
            caption="../report/claims.rst",
            category="Claims",
            labels={"file": "every claim and test"},
        ),
        # the timing tests (role timing, CPU seconds): timing only, they never decide a verdict
        timing="report/data/claims-timing.csv",
    log:
        "logs/claims.log",
    benchmark:
        "results/benchmarks/claims.tsv"
    priority: 1  # the longest job after the last simulation: before the tables and figures
    conda:
        CONDA_ENV
    params:
        bootstrap=config["bootstrap"],
        thresholds=config["claims"],
    message:
        "claims of the paper on the regenerated data -> {output}"
    script:
        "../scripts/claims.py"


rule check:
    """Target: fail, naming each cell, if a table cell is outside its tolerance or a re-run differs."""
    input:
        cells="report/data/compare/cells.csv",
        cells_timing="report/data/compare/cells-timing.csv",
        reruns="report/data/compare/reruns.csv",
        code=code("check.py"),
    output:
        "results/check.txt",
    log:
        "logs/check.log",
    conda:
        CONDA_ENV
    script:
        "../scripts/check.py"
