# Figures 4-13 (listed in arhc/report/manifest.py).  Figure rules read aggregates or traces only:
# restyling never re-simulates.  Every figure's caption comes from the manifest through the
# `heading` and `caption` params of ../report/figure.rst; the HTML report files each under its
# scenario with its number and title as labels.


rule bearings_only_example:
    """The data of Figure 4: information, its velocity and acceleration in the bearings-only
    example (Sec. III), and the closest-approach times; the figure and the claims read them."""
    input:
        code=code("bearings_only_example.py"),
    output:
        data=FIG04_DATA,
        cap_times=FIG04_CAP_TIMES,
    log:
        "logs/bearings_only_example.log",
    benchmark:
        "results/benchmarks/bearings_only_example.tsv"
    priority: 3  # no simulation input: early, so it never holds up the claims at the end
    conda:
        CONDA_ENV
    script:
        "../scripts/bearings_only_example.py"


rule fig04:
    """Figure 4: information, its velocity and acceleration in the bearings-only example."""
    input:
        data=FIG04_DATA,
        cap_times=FIG04_CAP_TIMES,
        code=code("figure.py", "arhc.report.figures.fig04"),
    output:
        report(
            "report/figures/fig04.png",
            caption="../report/figure.rst",
            category="Figures",
            **figure_report("fig04"),
        ),
    log:
        "logs/figures/fig04.log",
    benchmark:
        "results/benchmarks/figures/fig04.tsv"
    priority: 3
    conda:
        CONDA_ENV
    params:
        module="fig04",
        options={},
        dpi=config["figures"]["dpi"],
        heading=manifest.FIGURES["fig04"].heading,
        caption=figure_caption("fig04"),
    script:
        "../scripts/figure.py"


rule cost_compute_figure:
    """Figures 6-8: final trajectory cost vs total compute per setting, outbound and return."""
    input:
        legs=lambda wildcards: f"report/data/{COST_COMPUTE_FIGURES[wildcards.figure].scenario}/legs.csv",
        reading_legs=lambda wildcards: reading_beside(COST_COMPUTE_FIGURES[wildcards.figure].scenario),
        without_info_legs=lambda wildcards: without_info_legs(COST_COMPUTE_FIGURES[wildcards.figure].scenario),
        without_info_reading_legs=lambda wildcards: without_info_legs(
            COST_COMPUTE_FIGURES[wildcards.figure].scenario, reading=True
        ),
        code=code("figure.py", "arhc.report.figures.cost_compute"),
    output:
        report(
            "report/figures/{figure}.png",
            caption="../report/figure.rst",
            category="Figures",
            subcategory=lambda wildcards: figure_report(wildcards.figure)["subcategory"],
            labels=lambda wildcards: figure_report(wildcards.figure)["labels"],
        ),
    log:
        "logs/figures/{figure}.log",
    benchmark:
        "results/benchmarks/figures/{figure}.tsv"
    wildcard_constraints:
        figure=one_of(COST_COMPUTE_FIGURES),
    conda:
        CONDA_ENV
    params:
        module="cost_compute",
        options=lambda wildcards: {
            "title": COST_COMPUTE_FIGURES[wildcards.figure].title,
            "reading": config["figures"].get("reading_beside"),
        },
        dpi=config["figures"]["dpi"],
        heading=lambda wildcards: COST_COMPUTE_FIGURES[wildcards.figure].heading,
        caption=lambda wildcards: figure_caption(wildcards.figure),
    script:
        "../scripts/figure.py"


rule trace_figure:
    """Figures 5 and 9-13: drawn from the traced run(s) configured in `figures.<figure>`."""
    input:
        traces=lambda wildcards: traced_run(wildcards.figure),
        results=lambda wildcards: traced_run(wildcards.figure, KEPT_TRACE_RESULT),
        code=lambda wildcards: code("figure.py", f"arhc.report.figures.{wildcards.figure}"),
    output:
        report(
            "report/figures/{figure}.png",
            caption="../report/figure.rst",
            category="Figures",
            subcategory=lambda wildcards: figure_report(wildcards.figure)["subcategory"],
            labels=lambda wildcards: figure_report(wildcards.figure)["labels"],
        ),
    log:
        "logs/figures/{figure}.log",
    benchmark:
        "results/benchmarks/figures/{figure}.tsv"
    wildcard_constraints:
        figure=one_of(TRACE_FIGURES),
    conda:
        CONDA_ENV
    params:
        module=lambda wildcards: wildcards.figure,
        options=lambda wildcards: figure_options(wildcards.figure),
        dpi=config["figures"]["dpi"],
        heading=lambda wildcards: TRACE_FIGURES[wildcards.figure].heading,
        caption=lambda wildcards: figure_caption(wildcards.figure),
    script:
        "../scripts/figure.py"


rule figures:
    """Target: every figure."""
    input:
        expand("report/figures/{figure}.png", figure=FIGURES),
