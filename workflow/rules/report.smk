# The generated reports: report/index.md (Markdown) and report/workflow.rst, the front page of
# Snakemake's HTML report (`snakemake --report report/report.html`, see the global `report:` in the Snakefile).


rule report_index:
    """report/index.md: every table and figure, assumptions, claims, versions, machine; and report/timing.md
    beside it (the run's date and job times, timing only)."""
    input:
        tables=expand("report/tables/{table}.md", table=TABLES),
        summaries=expand("report/tables/summary-{scenario}.md", scenario=SCENARIOS),
        figures=expand("report/figures/{figure}.png", figure=FIGURES),
        params=expand("report/data/{scenario}/params.json", scenario=SCENARIOS),
        claims="report/data/claims.csv",
        cells="report/data/compare/cells.csv",
        cells_timing="report/data/compare/cells-timing.csv",
        reruns="report/data/compare/reruns.csv",
        readings="report/data/readings/verdicts.csv",
        reading_cells="report/data/readings/cells.csv",
        legs=aggregate_files(SCENARIOS),
        reading_legs=[path for reading in READINGS for path in reading_aggregates(reading)],
        code=code("report.py"),
    output:
        index="report/index.md",
        # the run's date, its wall time and job times: timing only (markdown_report.timing_section)
        timing="report/timing.md",
    log:
        "logs/report.log",
    conda:
        CONDA_ENV
    params:
        config=config,
        benchmarks=benchmark_files(),
        reading_seeds=READING_SEEDS,
    message:
        "report -> {output}"
    script:
        "../scripts/report.py"


rule report_description:
    """report/workflow.rst: the short front page of `snakemake --report` (the answer, the tally, links)."""
    input:
        claims="report/data/claims.csv",
        cells="report/data/compare/cells.csv",
        cells_timing="report/data/compare/cells-timing.csv",
        reruns="report/data/compare/reruns.csv",
        readings="report/data/readings/verdicts.csv",
        code=code("report_rst.py"),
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


rule report_pages:
    """report/html/: the claims and the deviations as pages of the HTML report."""
    input:
        claims="report/data/claims.csv",
        cells="report/data/compare/cells.csv",
        cells_timing="report/data/compare/cells-timing.csv",
        reruns="report/data/compare/reruns.csv",
        code=code("report_pages.py"),
    output:
        claims=report(
            "report/html/claims.html",
            caption="../report/claims_page.rst",
            category="Claims",
            labels={"file": "every claim: verdict, the paper's sentence, the evidence"},
        ),
        deviations=report(
            "report/html/deviations.html",
            caption="../report/deviations.rst",
            category="Deviations",
            labels={"file": "cells that do not reproduce the paper, with reasons"},
        ),
    log:
        "logs/report_pages.log",
    conda:
        CONDA_ENV
    message:
        "pages of the HTML report -> report/html/"
    script:
        "../scripts/report_pages.py"


rule table_page:
    """report/html/<table>.html: one of Tables 1-6 beside the paper, a page of the HTML report."""
    input:
        table="report/tables/{table}.csv",
        code=code("table_page.py"),
    output:
        report(
            "report/html/{table}.html",
            caption="../report/table.rst",
            category="Tables",
            subcategory="Tables 1-6 beside the paper",
            labels=lambda wildcards: {"table": manifest.TABLES[wildcards.table].heading},
        ),
    log:
        "logs/report_pages/{table}.log",
    wildcard_constraints:
        table=one_of(manifest.TABLES),
    conda:
        CONDA_ENV
    params:
        heading=lambda wildcards: manifest.TABLES[wildcards.table].heading,
    message:
        "page of the HTML report -> {output}"
    script:
        "../scripts/table_page.py"
