# Tables 1-6 of the paper (arhc/manifest.py) beside its values, and a summary of every scenario's runs.

rule table:
    """One of Tables 1-6: regenerated cells (mean, median, 95% CI) beside the paper's values."""
    input:
        unpack(table_inputs),
        code=code("aggregate", "manifest"),
    output:
        csv=report("report/tables/{table}.csv", caption="../report/table.rst", category="Tables"),
        md="report/tables/{table}.md",
    params:
        scenarios=table_scenarios,
        bootstrap=config["bootstrap"],
        heading=lambda wildcards: manifest.TABLES[wildcards.table].heading,
    wildcard_constraints:
        table=one_of(manifest.TABLES),
    conda:
        CONDA_ENV
    log:
        "logs/tables/{table}.log",
    benchmark:
        "results/benchmarks/tables/{table}.tsv"
    script:
        "../scripts/table.py"


rule summary_table:
    """Every metric of one scenario per setting and leg (mean, median, 95% CI, counts)."""
    input:
        legs="results/aggregate/{scenario}/legs.csv",
        code=code("aggregate"),
    output:
        csv=report("report/tables/summary-{scenario}.csv", caption="../report/summary.rst", category="Tables"),
        md="report/tables/summary-{scenario}.md",
    params:
        bootstrap=config["bootstrap"],
    conda:
        CONDA_ENV
    log:
        "logs/tables/summary-{scenario}.log",
    benchmark:
        "results/benchmarks/tables/summary-{scenario}.tsv"
    script:
        "../scripts/summary_table.py"


rule tables:
    """Target: every table."""
    input:
        expand("report/tables/{table}.md", table=TABLES),
        expand("report/tables/summary-{scenario}.md", scenario=SCENARIOS),
