# Copies of the simulation products the report is drawn from, kept in report/data/ and committed
# with a full run: the per-scenario aggregates, the traced runs (figures, trace claims) and the
# batch results of the same seeds (re-run check), these without timing keys.  A copy is a shell rule with no code input, so
# on a fresh clone (no results/, no .snakemake metadata, checkout mtimes) its output is up to date
# and nothing upstream of it is planned: naming a figure, a table, report/index.md or the HTML
# report re-draws from the committed files and never re-simulates.  Re-simulating stays one flag
# away: `--forcerun simulate trace` (README, Rebuilding parts of the report).


rule keep_aggregate:
    """Committed copy of one scenario's aggregate (legs.csv or params.json)."""
    input:
        "results/aggregate/{scenario}/{name}",
    output:
        "report/data/{scenario}/{name}",
    log:
        "logs/keep/{scenario}/{name}.log",
    wildcard_constraints:
        name=r"legs\.csv|timing\.csv|params\.json",
    localrule: True  # a one-line copy: on a cluster, not worth a queued job
    conda:
        CONDA_ENV
    message:
        "keep {output}"
    shell:
        "cp {input} {output} 2> {log}"


import shlex
import sys

# One copy job per scenario (not per file: a job costs Snakemake ~0.2 s of CPU), so naming a
# figure after a re-simulation copies only its scenario's runs.
for scenario in config["traces"]:

    rule:
        name:
            f"keep_runs_{scenario}"
        input:
            [source for source, _ in kept_runs(scenario)],
        output:
            [copy for _, copy in kept_runs(scenario)],
        log:
            f"logs/keep/runs-{scenario}.log",
        localrule: True  # a one-line copy: on a cluster, not worth a queued job
        conda:
            CONDA_ENV
        message:
            f"keep the traced runs of {scenario}"
        shell:
            # the run results without their CPU and wall seconds (arhc.run_result.without_timing):
            # a second run of the same seeds leaves the committed copies as they are
            # (this Python: the Snakefile imports arhc, so it has the package, activated or not)
            shlex.quote(sys.executable) + " -m arhc.run_result keep {input} {output} 2> {log}"
