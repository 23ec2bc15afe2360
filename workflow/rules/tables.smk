# Tables 1-6 of the paper (arhc/report/manifest.py) beside its values, and a summary of every scenario's runs.


rule table:
    """One of Tables 1-6: regenerated cells (mean, median, 95% CI) beside the paper's values."""
    input:
        unpack(table_inputs),
        code=code("table.py"),
    output:
        csv=report(
            "report/tables/{table}.csv",
            caption="../report/table.rst",
            category="Tables",
            subcategory="Tables 1-6 as CSV",
            # one label: Snakemake turns a second label into a toggle (abstract_results.js)
            labels=lambda wildcards: {"table": f"Table {wildcards.table.removeprefix('table')} (CSV)"},
        ),
        md="report/tables/{table}.md",
        # the CPU-second cells (Table 2's comp_*): timing only (aggregate.write_table)
        timing_csv="report/tables/{table}-timing.csv",
        timing_md="report/tables/{table}-timing.md",
    log:
        "logs/tables/{table}.log",
    benchmark:
        "results/benchmarks/tables/{table}.tsv"
    wildcard_constraints:
        table=one_of(manifest.TABLES),
    conda:
        CONDA_ENV
    params:
        scenarios=table_scenarios,
        bootstrap=config["bootstrap"],
        heading=lambda wildcards: manifest.TABLES[wildcards.table].heading,
    script:
        "../scripts/table.py"


rule summary_table:
    """Every metric of one scenario per setting and leg (mean, median, 95% CI, counts)."""
    input:
        legs="report/data/{scenario}/legs.csv",
        timing="report/data/{scenario}/timing.csv",
        code=code("summary_table.py"),
    output:
        csv=report(
            "report/tables/summary-{scenario}.csv",
            caption="../report/summary.rst",
            category="Tables",
            subcategory="Runs per scenario",
            labels={"scenario": "{scenario}"},
        ),
        md="report/tables/summary-{scenario}.md",
        # the CPU and wall seconds of the runs: timing only (aggregate.write_summary)
        timing_csv="report/tables/summary-{scenario}-timing.csv",
        timing_md="report/tables/summary-{scenario}-timing.md",
    log:
        "logs/tables/summary-{scenario}.log",
    benchmark:
        "results/benchmarks/tables/summary-{scenario}.tsv"
    conda:
        CONDA_ENV
    params:
        bootstrap=config["bootstrap"],
    script:
        "../scripts/summary_table.py"


rule tables:
    """Target: every table."""
    input:
        expand("report/tables/{table}.md", table=TABLES),
        expand("report/tables/summary-{scenario}.md", scenario=SCENARIOS),
