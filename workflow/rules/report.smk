# The generated reports: report/index.md (Markdown) and report/workflow.rst, the front page of
# Snakemake's HTML report (`snakemake --report report/report.html`, see the global `report:` in the Snakefile).


rule report_index:
    """report/index.md: every table and figure, assumptions, claims, versions, machine, wall time."""
    input:
        tables=expand("report/tables/{table}.md", table=TABLES),
        summaries=expand("report/tables/summary-{scenario}.md", scenario=SCENARIOS),
        figures=expand("report/figures/{figure}.png", figure=FIGURES),
        params=expand("report/data/{scenario}/params.json", scenario=SCENARIOS),
        claims="report/data/claims.csv",
        cells="report/data/compare/cells.csv",
        reruns="report/data/compare/reruns.csv",
        readings="report/data/readings/verdicts.csv",
        reading_cells="report/data/readings/cells.csv",
        code=code(
            "report/markdown_report",
            "report/manifest",
            "report/paper_readings",
            "report/agreement",
            "report/answer",
            "report/tolerance",
        ),
    output:
        "report/index.md",
    log:
        "logs/report.log",
    conda:
        CONDA_ENV
    params:
        config=config,
        benchmarks=benchmark_files(),
    message:
        "report -> {output}"
    script:
        "../scripts/report.py"


rule report_description:
    """report/workflow.rst: front page of `snakemake --report` (claims, deviations, tables beside the paper)."""
    input:
        tables=expand("report/tables/{table}.csv", table=TABLES),
        claims="report/data/claims.csv",
        cells="report/data/compare/cells.csv",
        reruns="report/data/compare/reruns.csv",
        readings="report/data/readings/verdicts.csv",
        code=code(
            "report/html_report", "report/markdown_report", "report/manifest", "report/answer", "report/tolerance"
        ),
    output:
        "report/workflow.rst",
    log:
        "logs/report_description.log",
    conda:
        CONDA_ENV
    params:
        config=config,
    message:
        "front page of the HTML report -> {output}"
    script:
        "../scripts/report_rst.py"
