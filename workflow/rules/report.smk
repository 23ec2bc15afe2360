# The generated report: report/index.md (also `snakemake --report report.html`).


rule report_index:
    """report/index.md: every table and figure, assumptions, claims, versions, machine, wall time."""
    input:
        tables=expand("report/tables/{table}.md", table=TABLES),
        summaries=expand("report/tables/summary-{scenario}.md", scenario=SCENARIOS),
        figures=expand("report/figures/{figure}.png", figure=FIGURES),
        params=expand("report/data/{scenario}/params.json", scenario=SCENARIOS),
        claims="results/claims.csv",
        cells="results/compare/cells.csv",
        reruns="results/compare/reruns.csv",
        readings="report/data/readings/verdicts.csv",
        code=code("reporting", "manifest", "readings"),
    output:
        "report/index.md",
    log:
        "logs/report.log",
    conda:
        CONDA_ENV
    params:
        config=config,
        benchmarks=benchmark_files(),
    script:
        "../scripts/report.py"
